"""``comres``: one model query plans every robot (the paper's COMRES-VLM coordinator).

At each coordination step the planner builds Z_t — the rendered map
(:func:`comres.perception.render.render_map_png`) and the prompt text
(:func:`comres.perception.prompt_text.build_prompt_text`) for the task, with the grounded prior
(:func:`comres.reasoning.prior.ground_task_prior`) as an overlay and as spatial guidance —
sends ONE request with a per-call JSON schema (:mod:`comres.reasoning.schema`) to a backend
(:mod:`comres.reasoning.backend`), parses the answer tolerantly
(:mod:`comres.reasoning.parsing`), validates and repairs every waypoint
(:mod:`comres.reasoning.validate`) and gives each robot left without a valid waypoint the
nearest frontier.

Failure handling by class (at most ``1 + retries`` backend calls per coordination step, the
paper's "retried up to three times" with ``retries=3``):

===============================  ===========================================================
class                            response
===============================  ===========================================================
empty / invalid JSON / schema    re-ask with the previous answer and the validation error
truncated (finish "length")      re-ask; the token budget is doubled once (up to
                                 ``max_token_budget``, 4096)
transport, timeout, 429, 5xx     wait (``Retry-After`` or 1, 2, 4 ... s, at most 8 s), retry
refusal, content filter          no retry; fallback
bad request (400)                no retry; fallback
auth, permission, unknown model  raised (``on_config_error="raise"``), so a benchmark never
                                 silently runs fallback-only; ``"fallback"`` continues
any other exception of a backend recorded; fallback (an episode never crashes on an answer)
===============================  ===========================================================
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from comres.perception.view import ViewSwitches
from comres.planners.base import CoordinationInput, Coordinator, Plan, PlanDiagnostics
from comres.planners.comres_attempts import AttemptRecord, Outcome
from comres.planners.registry import register
from comres.reasoning.backend import (
    Backend,
    FatalBackendError,
    ModelRequest,
    ModelResponse,
    TransientBackendError,
    error_type,
    make_backend,
)
from comres.reasoning.parsing import AnswerFormatError, parse_answer
from comres.reasoning.redact import scrub
from comres.reasoning.replay import png_size
from comres.reasoning.schema import DEFAULT_MAX_WAYPOINTS, answer_instruction, answer_schema
from comres.reasoning.validate import summary, validate_plan

__all__ = ["AttemptRecord", "ComresPlanner"]

#: Largest token budget the truncation rule raises to.
MAX_TOKEN_BUDGET = 4096
_ANSWER_NOTE_CHARS = 600


@register("comres")
class ComresPlanner(Coordinator):
    """The COMRES coordinator.

    Parameters
    ----------
    backend : str or Backend
        Registered backend name (``"offline"``, ``"openai"``, ``"replay"``) or an instance.
    model : str or None
        Model name for model backends (``openai`` default ``gpt-4o``).
    base_url : str or None
        OpenAI-compatible server URL (``openai``).
    api_key_env : str or None
        Environment variable holding the API key (``openai``; default ``OPENAI_API_KEY``).
    temperature : float
        Sampling temperature (paper: 0.2).
    max_tokens : int
        Output token budget (paper: 1024).
    image_detail : {"high", "low", "auto"}
        Image detail (reference: high).
    timeout : float
        Seconds per HTTP request (``openai``).
    view : str or ViewSwitches
        Preset name of :data:`comres.perception.view.ABLATIONS` or switches (default full).
    cassette : str or Path or None
        JSON-lines cassette: recorded to (any live backend) or replayed from (``backend="replay"``).
    cassette_mode : {"record", "replay"} or None
        Default: ``replay`` for the replay backend, ``record`` otherwise.
    long_side_px : int
        Long side of the rendered map area in pixels (768: detail-high tiles, vlm-practice §7).
    retries : int
        Re-queries after the first attempt (paper: up to three).
    max_waypoints : int
        K, the most waypoints per robot (schema and validator).
    frontier_ids : bool
        Ablation: let the model name frontier cluster ids instead of coordinates.
    frontiers_in_search : bool
        Keep the frontier list in search runs (the paper turns it off there).
    snap_radius : int
        Largest repair distance in cells.
    on_config_error : {"raise", "fallback"}
        What an authentication / unknown-model / replay-miss error does.
    draw_last_plan : bool
        Ablation (the reference's removed plan memory): draw the previous plan in the image.
    palette : {"paper", "reference"}
        Cell colours of the image (paper: greyscale base map).
    max_token_budget : int
        Ceiling of the once-only budget raise after a truncated answer (``max_tokens``
        disables the raise).
    backoff_base, backoff_cap : float
        Transient-error wait ``min(cap, base * 2**(k-1))`` seconds unless the server says.
    sleep : callable
        Wait function (injectable so tests do not wait).
    backend_options : dict or None
        Extra keyword options for the backend constructor.
    """

    def __init__(
        self,
        *,
        backend: str | Backend = "offline",
        model: str | None = None,
        base_url: str | None = None,
        api_key_env: str | None = None,
        temperature: float = 0.2,
        max_tokens: int = 1024,
        image_detail: str = "high",
        timeout: float = 60.0,
        view: str | ViewSwitches = "full",
        cassette: str | Path | None = None,
        cassette_mode: str | None = None,
        long_side_px: int = 768,
        retries: int = 3,
        max_waypoints: int = DEFAULT_MAX_WAYPOINTS,
        frontier_ids: bool = False,
        frontiers_in_search: bool = False,
        snap_radius: int = 2,
        on_config_error: str = "raise",
        draw_last_plan: bool = False,
        palette: str = "paper",
        max_token_budget: int = MAX_TOKEN_BUDGET,
        backoff_base: float = 1.0,
        backoff_cap: float = 8.0,
        sleep: Callable[[float], None] = time.sleep,
        backend_options: dict[str, Any] | None = None,
    ) -> None:
        super().__init__()
        if not (0.0 <= temperature <= 2.0):
            raise ValueError(f"temperature must lie in [0, 2], got {temperature}")
        if max_tokens < 1:
            raise ValueError(f"max_tokens must be >= 1, got {max_tokens}")
        if retries < 0:
            raise ValueError(f"retries must be >= 0, got {retries}")
        from comres.perception.render import check_long_side

        check_long_side(long_side_px, "long_side_px")
        if on_config_error not in ("raise", "fallback"):
            raise ValueError(f"on_config_error must be raise or fallback, got {on_config_error!r}")
        if backoff_base < 0 or backoff_cap < 0:
            raise ValueError("backoff_base and backoff_cap must be >= 0 seconds")
        self.switches = view if isinstance(view, ViewSwitches) else ViewSwitches.named(view)
        self.temperature = float(temperature)
        self.max_tokens = int(max_tokens)
        self.long_side_px = int(long_side_px)
        self.retries = int(retries)
        self.max_waypoints = int(max_waypoints)
        self.frontier_ids = bool(frontier_ids)
        self.frontiers_in_search = bool(frontiers_in_search)
        self.snap_radius = int(snap_radius)
        self.on_config_error = on_config_error
        self.draw_last_plan = bool(draw_last_plan)
        self.max_token_budget = int(max_token_budget)
        if palette not in ("paper", "reference"):
            raise ValueError(f"palette must be paper or reference, got {palette!r}")
        self.palette = palette
        self.backoff_base = float(backoff_base)
        self.backoff_cap = float(backoff_cap)
        self.sleep = sleep
        self.backend = self._build_backend(
            backend,
            model=model,
            base_url=base_url,
            api_key_env=api_key_env,
            image_detail=image_detail,
            timeout=timeout,
            cassette=cassette,
            cassette_mode=cassette_mode,
            extra=dict(backend_options or {}),
        )
        self.last_plan: Plan | None = None
        self.last_attempts: list[AttemptRecord] = []
        self.last_request: ModelRequest | None = None

    # -- construction ---------------------------------------------------------------------
    @staticmethod
    def _build_backend(
        backend: str | Backend,
        *,
        model: str | None,
        base_url: str | None,
        api_key_env: str | None,
        image_detail: str,
        timeout: float,
        cassette: str | Path | None,
        cassette_mode: str | None,
        extra: dict[str, Any],
    ) -> Backend:
        name = backend if isinstance(backend, str) else backend.name
        mode = cassette_mode or ("replay" if name == "replay" else "record")
        if mode not in ("record", "replay"):
            raise ValueError(f"cassette_mode must be record or replay, got {cassette_mode!r}")
        if mode == "replay":
            if cassette is None:
                raise ValueError("replaying needs a cassette path (cassette=...)")
            from comres.reasoning.replay import ReplayBackend

            return ReplayBackend(cassette)
        if isinstance(backend, Backend):
            inner = backend
        else:
            opts = dict(extra)
            if name == "openai":
                opts.setdefault("image_detail", image_detail)
                opts.setdefault("timeout", timeout)
                if model:
                    opts["model"] = model
                if base_url:
                    opts["base_url"] = base_url
                if api_key_env:
                    opts["api_key_env"] = api_key_env
            inner = make_backend(name, **opts)
        if cassette is not None:
            from comres.reasoning.replay import RecordingBackend

            return RecordingBackend(inner, cassette)
        return inner

    def describe(self) -> dict[str, Any]:
        """Credential-free configuration for results and logs."""
        sw = self.switches
        return {
            "planner": "comres",
            "backend": self.backend.describe(),
            "view": {
                "vision": sw.vision,
                "skeleton": sw.skeleton,
                "prior": sw.prior,
                "frontiers": sw.frontiers,
            },
            "temperature": self.temperature,
            "max_tokens": self.max_tokens,
            "max_token_budget": self.max_token_budget,
            "long_side_px": self.long_side_px,
            "retries": self.retries,
            "max_waypoints": self.max_waypoints,
            "frontier_ids": self.frontier_ids,
            "draw_last_plan": self.draw_last_plan,
            "palette": self.palette,
        }

    def reset(
        self, *, n_robots: int, shape: tuple[int, int], rng: np.random.Generator | int | None
    ) -> None:
        """Start a new episode."""
        super().reset(n_robots=n_robots, shape=shape, rng=rng)
        self.last_plan = None
        self.last_attempts = []

    def close(self) -> None:
        """Release the backend (cassette files, HTTP connections)."""
        self.backend.close()

    # -- Z_t ------------------------------------------------------------------------------
    def _view_for(self, inp: CoordinationInput) -> ViewSwitches:
        sw = self.switches
        if inp.task.kind == "search" and not self.frontiers_in_search and sw.frontiers:
            sw = replace(sw, frontiers=False)
        return sw

    def _ground(
        self, inp: CoordinationInput, sw: ViewSwitches, notes: list[str]
    ) -> tuple[np.ndarray | None, str | None]:
        task = inp.task
        if not sw.prior or not ((task.prior or "").strip() or task.prior_regions):
            return None, None
        try:
            from comres.reasoning.prior import ground_task_prior
        except ImportError:
            return None, None
        starts = inp.start_positions or tuple(r.position for r in inp.robots)
        try:
            g = ground_task_prior(task, inp.global_map, starts)
        except Exception as exc:  # grounding must never stop a plan
            notes.append(f"prior grounding failed: {type(exc).__name__}: {exc}")
            return None, None
        notes.extend(f"prior: {w}" for w in g.warnings)
        weights = g.weights if g.informative else None
        return weights, (g.guidance_text or None)

    def build_request(self, inp: CoordinationInput, notes: list[str] | None = None) -> ModelRequest:
        """The first-attempt request for ``inp`` (image, text, schema, grounded prior)."""
        from comres.perception.prompt_text import build_prompt_text
        from comres.perception.render import render_map_png

        notes = [] if notes is None else notes
        sw = self._view_for(inp)
        last_plan = self.last_plan if self.draw_last_plan else None
        weights, guidance = self._ground(inp, sw, notes)
        image: bytes | None = None
        if sw.vision:
            try:
                image = render_map_png(
                    inp,
                    sw,
                    long_side_px=self.long_side_px,
                    prior_weights=weights,
                    plan=last_plan,
                    palette=self.palette,
                )
            except Exception as exc:  # the reference sends the text alone on a render error
                notes.append(f"render failed, sending text only: {type(exc).__name__}: {exc}")
        fids = [c.id for c in inp.frontiers] if (self.frontier_ids and sw.frontiers) else None
        schema = answer_schema(
            [r.id for r in inp.robots],
            inp.shape,
            max_waypoints=self.max_waypoints,
            frontier_ids=fids,
        )
        text = build_prompt_text(
            inp,
            sw,
            prior_guidance=guidance,
            prior_overlay=image is not None and weights is not None,
            plan_drawn=image is not None and last_plan is not None and bool(last_plan.waypoints),
        )
        text = text.rstrip("\n") + "\n" + answer_instruction(schema) + "\n"
        return ModelRequest(
            text=text,
            image_png=image,
            schema=schema,
            inp=inp,
            switches=sw,
            max_tokens=self.max_tokens,
            temperature=self.temperature,
            prior_weights=weights,
        )

    # -- the query loop -------------------------------------------------------------------
    def _wait(self, k: int, exc: TransientBackendError) -> float:
        if exc.retry_after is not None:
            delay = min(self.backoff_cap, max(0.0, float(exc.retry_after)))
        else:
            delay = min(self.backoff_cap, self.backoff_base * 2 ** (k - 1))
        # A replayed error reports the recorded wait but does not sleep: it already happened.
        if delay > 0 and getattr(self.backend, "name", "") != "replay":
            self.sleep(delay)
        return delay

    def _query(self, first: ModelRequest) -> Outcome:
        out = Outcome()
        req = first
        budget_raised = False
        n_transient = 0
        for attempt in range(1, self.retries + 2):
            req = replace(req, attempt=attempt)
            rec = AttemptRecord(attempt=attempt, outcome="error", max_tokens=req.max_tokens)
            out.attempts.append(rec)
            last = attempt == self.retries + 1
            t0 = time.perf_counter()
            try:
                resp: ModelResponse = self.backend.complete(req)
            except TransientBackendError as exc:
                rec.outcome, rec.detail = "transient", f"{exc.kind}: {scrub(str(exc))}"
                rec.latency_seconds = time.perf_counter() - t0
                n_transient += 1
                if not last:
                    rec.waited_seconds = self._wait(n_transient, exc)
                continue
            except FatalBackendError as exc:
                rec.outcome, rec.detail = "fatal", f"{exc.kind}: {scrub(str(exc))}"
                rec.latency_seconds = time.perf_counter() - t0
                if exc.stop_run and self.on_config_error == "raise":
                    raise
                break
            except Exception as exc:  # a broken backend must not crash the episode
                rec.outcome, rec.detail = "error", f"{error_type(exc)}: {scrub(str(exc))}"
                rec.latency_seconds = time.perf_counter() - t0
                break
            finally:
                rec.backend_notes = self.backend.take_notes()
            rec.tokens_in, rec.tokens_out = int(resp.tokens_in), int(resp.tokens_out)
            rec.latency_seconds = float(resp.latency_seconds) or (time.perf_counter() - t0)
            rec.answer = resp.text
            rec.model = resp.model
            if resp.finish_reason in ("refusal", "content_filter"):
                rec.outcome = resp.finish_reason
                rec.detail = (resp.refusal or "")[:200]
                break
            if resp.finish_reason == "length":
                rec.outcome = "truncated"
                feedback = (
                    "the answer was cut off at the token limit; answer with the JSON object only, "
                    "no explanation, and fewer waypoints if needed."
                )
                new_budget = req.max_tokens
                if not budget_raised:
                    budget_raised = True
                    new_budget = max(req.max_tokens, min(self.max_token_budget, 2 * req.max_tokens))
                    rec.detail = f"token budget {req.max_tokens} -> {new_budget}"
                req = replace(
                    req, max_tokens=new_budget, feedback=feedback, previous_answer=resp.text or None
                )
                continue
            try:
                parsed = parse_answer(resp.text)
            except RecursionError:  # absurdly nested JSON: treat as invalid, never crash
                rec.outcome, rec.detail = "invalid", "answer nested too deeply to parse"
                req = replace(req, feedback=rec.detail, previous_answer=None)
                continue
            except AnswerFormatError as exc:
                rec.outcome, rec.detail = "invalid", str(exc)
                req = replace(req, feedback=str(exc), previous_answer=resp.text or None)
                continue
            except Exception as exc:  # a parser bug must not crash the episode either
                rec.outcome = "invalid"
                rec.detail = f"the answer could not be parsed ({type(exc).__name__}: {exc})"[:300]
                req = replace(req, feedback=rec.detail, previous_answer=resp.text or None)
                continue
            rec.outcome = "ok"
            out.parsed = parsed
            break
        return out

    # -- Coordinator ----------------------------------------------------------------------
    def plan(self, inp: CoordinationInput) -> Plan:
        """Query the backend once (plus re-asks) and return a validated plan for every robot."""
        t0 = time.perf_counter()
        diag = PlanDiagnostics()
        if not inp.frontiers:
            diag.notes.append("no frontier clusters: model not called")
            diag.wall_seconds = time.perf_counter() - t0
            plan = Plan(diagnostics=diag)
            self.last_plan, self.last_attempts = plan, []
            return plan
        try:
            req = self.build_request(inp, diag.notes)
        except Exception as exc:  # never crash an episode on the view; fall back and say so
            diag.notes.append(f"building the request failed: {type(exc).__name__}: {exc}")
            outcome = Outcome()
        else:
            self.last_request = req
            if req.image_png is not None:
                size = png_size(req.image_png)
                dims = f"{size[0]} x {size[1]} px, " if size else ""
                diag.notes.append(f"image: {dims}{len(req.image_png)} bytes")
            outcome = self._query(req)
        self.last_attempts = outcome.attempts
        calls = len(outcome.attempts)
        diag.model_calls = calls
        diag.attempts = calls
        diag.retries = max(0, calls - 1)
        diag.tokens_in = sum(a.tokens_in for a in outcome.attempts)
        diag.tokens_out = sum(a.tokens_out for a in outcome.attempts)
        diag.latency_seconds = sum(a.latency_seconds for a in outcome.attempts)
        answered = [a for a in outcome.attempts if a.answer is not None]
        diag.answer = answered[-1].answer if answered else None
        for a in outcome.attempts:
            diag.notes.append(a.note())
            diag.notes.extend(f"attempt {a.attempt}: {n}" for n in a.backend_notes)
            if a.answer is not None and a is not answered[-1]:
                diag.notes.append(f"attempt {a.attempt} answer: {a.answer[:_ANSWER_NOTE_CHARS]}")
        if outcome.parsed is not None:
            diag.notes.extend(outcome.parsed.notes)
        else:
            diag.notes.append("no valid answer: nearest-frontier fallback for every robot")
        validated = validate_plan(
            outcome.parsed,
            inp,
            max_waypoints=self.max_waypoints,
            snap_radius=self.snap_radius,
        )
        diag.repairs = validated.counts.repairs
        diag.dropped = validated.counts.dropped
        diag.fallbacks = len(validated.fallback_robots)
        diag.notes.extend(validated.notes)
        counts = summary(validated.counts)
        if counts:
            diag.notes.append(
                "validation: " + ", ".join(f"{k}={v}" for k, v in sorted(counts.items()))
            )
        if validated.fallback_robots:
            diag.notes.append(
                "fallback to nearest frontier for robots "
                + ", ".join(map(str, validated.fallback_robots))
            )
        diag.wall_seconds = time.perf_counter() - t0
        plan = Plan(waypoints=validated.waypoints, diagnostics=diag)
        self.last_plan = plan
        return plan
