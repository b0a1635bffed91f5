"""Record an episode and replay it as an animated GIF / MP4 or a self-contained HTML page.

:class:`EpisodeRecorder` is a simulator ``observer`` (``on_start``, ``on_step``, ``on_plan``)
storing compact frames: every robot's cell per step, the step at which each cell first became
known to the team (the union of all robots' knowledge, so any frame's known map is one
comparison), and per coordination step the validated plan, the frontier representatives, the
skeleton the planner saw, the prior weight map and, for COMRES, every model call's exact image,
prompt and answer when the plan carries them.

    >>> rec = EpisodeRecorder()
    >>> result = run_episode(world, planner, config, observer=rec)   # doctest: +SKIP
    >>> write_replay(rec, "out/")                                     # doctest: +SKIP
    [PosixPath('out/replay.html'), PosixPath('out/replay.gif')]

Grid positions are ``(row, col)``, row 0 at the top, in every output.
"""

from __future__ import annotations

import base64
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from comres.viz.replay_frames import (
    ROBOT_COLOURS,
    mp4_available,
    render_frame,
    write_gif,
    write_mp4,
)
from comres.world.cells import UNKNOWN, Position

__all__ = [
    "ROBOT_COLOURS",
    "EpisodeRecorder",
    "ModelCall",
    "PlanRecord",
    "mp4_available",
    "render_frame",
    "write_gif",
    "write_mp4",
    "write_replay",
]

_CALL_ATTRS = ("model_calls_log", "calls", "exchanges", "model_exchanges", "vlm_calls", "records")


@dataclass
class ModelCall:
    """One model query of a coordination step, exactly as sent and received."""

    step: int
    attempt: int = 1
    image_png: bytes | None = None
    prompt: str = ""
    answer: str = ""

    def to_json(self) -> dict[str, Any]:
        """Plain-JSON form with the image as a ``data:`` URL."""
        img = None
        if self.image_png:
            img = "data:image/png;base64," + base64.b64encode(self.image_png).decode("ascii")
        return {"attempt": self.attempt, "image": img, "prompt": self.prompt, "answer": self.answer}


@dataclass
class PlanRecord:
    """What one coordination step decided and saw."""

    step: int
    waypoints: dict[int, list[Position]]
    frontiers: list[tuple[int, int, int]]  # representative row, col and cluster size
    skeleton: np.ndarray  # flat int32 indices of skeleton cells
    diagnostics: dict[str, Any] = field(default_factory=dict)
    calls: list[ModelCall] = field(default_factory=list)
    prior_weights: np.ndarray | None = None  # (H, W) uint8, 255 = most likely


def _as_png(image: Any) -> bytes | None:
    """Accept PNG bytes, a base64 / data-URL string, an array or a PIL image."""
    if image is None:
        return None
    if isinstance(image, bytes | bytearray | memoryview):
        return bytes(image)
    if isinstance(image, str):
        data = image.split(",", 1)[1] if image.startswith("data:") else image
        try:
            return base64.b64decode(data, validate=True)
        except ValueError:
            return None
    import io

    from PIL import Image

    try:
        pil = image if isinstance(image, Image.Image) else Image.fromarray(np.asarray(image))
        buf = io.BytesIO()
        pil.save(buf, format="PNG")
        return buf.getvalue()
    except (TypeError, ValueError, OSError):
        return None


def _get(obj: Any, *names: str) -> Any:
    for n in names:
        if isinstance(obj, dict) and n in obj:
            return obj[n]
        if not isinstance(obj, dict) and hasattr(obj, n):
            return getattr(obj, n)
    return None


def _extract_calls(plan: Any, step: int) -> list[ModelCall]:
    """Find model calls on a plan or its diagnostics, whatever shape the planner used.

    Accepted: a list under one of :data:`_CALL_ATTRS` whose items are dicts / objects with
    image (``image_png``/``image``), prompt (``prompt``/``text``) and answer
    (``answer``/``response``/``raw``), or ``(request, response)`` pairs of the backend types.
    """
    out: list[ModelCall] = []
    for holder in (plan, getattr(plan, "diagnostics", None)):
        if holder is None:
            continue
        for attr in _CALL_ATTRS:
            items = _get(holder, attr)
            if not isinstance(items, list | tuple):
                continue
            for k, item in enumerate(items):
                if isinstance(item, tuple | list) and len(item) == 2:
                    req, resp = item
                    image, prompt = _get(req, "image_png", "image"), _get(req, "text", "prompt")
                    answer = _get(resp, "text", "answer")
                    attempt = _get(req, "attempt") or k + 1
                else:
                    image = _get(item, "image_png", "image")
                    prompt = _get(item, "prompt", "text")
                    answer = _get(item, "answer", "response", "raw")
                    attempt = _get(item, "attempt") or k + 1
                    req = _get(item, "request")
                    if req is not None and prompt is None:
                        image, prompt = _get(req, "image_png", "image"), _get(req, "text")
                    if not isinstance(answer, str):
                        answer = _get(answer, "text") if answer is not None else None
                out.append(
                    ModelCall(
                        step=step,
                        attempt=int(attempt) if isinstance(attempt, int) else k + 1,
                        image_png=_as_png(image),
                        prompt=prompt if isinstance(prompt, str) else "",
                        answer=answer if isinstance(answer, str) else "",
                    )
                )
            if out:
                return out
    return out


def _current_request(planner: Any, inp: Any) -> Any:
    """The COMRES planner's request of this coordination step (``last_request``), if any."""
    req = getattr(planner, "last_request", None)
    if req is None:
        return None
    rinp = getattr(req, "inp", None)
    if rinp is inp or getattr(rinp, "step", None) == getattr(inp, "step", -1):
        return req
    return None


def _calls_from_planner(planner: Any, inp: Any, step: int) -> list[ModelCall]:
    """Model calls the COMRES planner kept (``last_request`` + ``last_attempts``).

    The first attempt's image and prompt are exact; a re-ask sends the same image and prompt
    followed by the previous answer and the feedback, shown after separator lines.
    """
    req = _current_request(planner, inp)
    attempts = getattr(planner, "last_attempts", None)
    if req is None or not isinstance(attempts, list | tuple) or not attempts:
        return []
    image = _as_png(_get(req, "image_png"))
    text = _get(req, "text")
    prompt = text if isinstance(text, str) else ""
    out: list[ModelCall] = []
    prev_detail = ""
    for k, a in enumerate(attempts):
        attempt = _get(a, "attempt")
        attempt = int(attempt) if isinstance(attempt, int) else k + 1
        shown = prompt
        if attempt > 1 and prev_detail:
            shown = f"{prompt}\n\n----- re-ask feedback -----\n{prev_detail}"
        answer = _get(a, "answer")
        out.append(
            ModelCall(step, attempt, image, shown, answer if isinstance(answer, str) else "")
        )
        detail = _get(a, "detail")
        prev_detail = detail if isinstance(detail, str) else ""
    return out


class EpisodeRecorder:
    """Simulator observer that stores compact replay frames (see the module docstring).

    Parameters
    ----------
    prior_weights : (H, W) ndarray of float, optional
        A prior weight map to show (otherwise taken from the plan or grounded from the task).
    record_skeleton : bool
        Store the skeleton of the fused map at every coordination step.
    """

    def __init__(
        self, *, prior_weights: np.ndarray | None = None, record_skeleton: bool = True
    ) -> None:
        self.record_skeleton = record_skeleton
        self._prior_given = prior_weights
        self.ground_truth: np.ndarray | None = None
        self.first_known: np.ndarray | None = None
        self.positions: list[np.ndarray] = []
        self.coverage: list[float] = []
        self.plans: list[PlanRecord] = []
        self.extra_calls: list[ModelCall] = []
        self.meta: dict[str, Any] = {}
        self.target: Position | None = None
        self.starts: list[Position] = []
        self.prior_weights: np.ndarray | None = None

    # -- observer protocol -----------------------------------------------------------------
    def on_start(self, sim: Any) -> None:
        """Store the ground truth, starts, target and frame 0."""
        world = sim.world
        self.ground_truth = np.array(world.ground_truth, dtype=np.int8)
        self.first_known = np.full(world.shape, -1, dtype=np.int32)
        cfg = getattr(sim, "config", None)
        task = getattr(cfg, "task", None)
        planner = getattr(sim, "planner", None)
        self.meta = {
            "world": str(getattr(world, "name", "world")),
            "resolution": float(getattr(world, "resolution", 1.0)),
            "planner": str(getattr(planner, "name", "") or type(planner).__name__),
            "task": str(getattr(task, "kind", "explore")),
            "prior": getattr(task, "prior", None),
            "prior_regions": [
                str(r.get("name", f"region {k}")) if isinstance(r, dict) else str(r)
                for k, r in enumerate(getattr(task, "prior_regions", ()) or ())
            ],
            "n_robots": len(sim.robots),
            "t_h": int(getattr(cfg, "t_h", 0) or 0),
            "seed": getattr(cfg, "seed", None),
        }
        target = getattr(sim, "target", None)
        self.target = (int(target[0]), int(target[1])) if target is not None else None
        self.starts = [(int(r.position[0]), int(r.position[1])) for r in sim.robots]
        if self._prior_given is not None:
            self.prior_weights = _quantise(self._prior_given, world.shape)
        self.positions, self.coverage, self.plans = [], [], []
        self._snapshot(sim)

    def on_step(self, sim: Any) -> None:
        """Store robot cells and newly known cells after a step."""
        if self.first_known is None:
            self.on_start(sim)
            return
        self._snapshot(sim)

    def on_plan(self, sim: Any, inp: Any, plan: Any) -> None:
        """Store the (validated) plan and what the planner saw."""
        if self.first_known is None:
            self.on_start(sim)
        step = int(getattr(inp, "step", getattr(sim, "step", 0)))
        grid = np.asarray(inp.global_map)
        try:
            frontiers = [
                (int(f.representative[0]), int(f.representative[1]), int(f.size))
                for f in inp.frontiers
            ]
        except (AttributeError, TypeError, ValueError):
            frontiers = []
        skel = np.zeros(0, np.int32)
        if self.record_skeleton:
            try:
                skel = np.flatnonzero(np.asarray(inp.skeleton)).astype(np.int32)
            except (AttributeError, TypeError, ValueError):
                skel = np.zeros(0, np.int32)
        waypoints = {
            int(k): [(int(p[0]), int(p[1])) for p in v]
            for k, v in dict(getattr(plan, "waypoints", {}) or {}).items()
        }
        diag = getattr(plan, "diagnostics", None)
        diag_d: dict[str, Any] = {}
        if diag is not None and hasattr(diag, "to_dict"):
            diag_d = dict(diag.to_dict())
        calls = _extract_calls(plan, step) or _calls_from_planner(
            getattr(sim, "planner", None), inp, step
        )
        calls += [c for c in self.extra_calls if c.step == step]
        if not calls and diag_d.get("answer"):
            calls = [ModelCall(step=step, answer=str(diag_d["answer"]))]
        weights = self._plan_prior(plan, inp, grid, getattr(sim, "planner", None))
        self.plans.append(
            PlanRecord(step, waypoints, frontiers, skel, _jsonable(diag_d), calls, weights)
        )

    def record_call(
        self, step: int, *, image_png: bytes | None, prompt: str, answer: str, attempt: int = 1
    ) -> None:
        """Let a planner report a model call explicitly (shown with the plan of ``step``)."""
        call = ModelCall(step, attempt, image_png, prompt, answer)
        for p in self.plans:
            if p.step == step:
                p.calls.append(call)
                return
        self.extra_calls.append(call)

    # -- helpers ---------------------------------------------------------------------------
    def _snapshot(self, sim: Any) -> None:
        assert self.first_known is not None
        frame = len(self.positions)
        self.positions.append(
            np.array([[r.position[0], r.position[1]] for r in sim.robots], dtype=np.int16)
        )
        known = np.asarray(sim.known_union, dtype=bool)
        new = known & (self.first_known < 0)
        self.first_known[new] = frame
        cov = getattr(sim, "coverage", None)
        self.coverage.append(float(cov) if isinstance(cov, int | float) else float("nan"))

    def _plan_prior(self, plan: Any, inp: Any, grid: np.ndarray, planner: Any) -> np.ndarray | None:
        req = _current_request(planner, inp)
        for holder in (plan, getattr(plan, "diagnostics", None), req):
            w = _get(holder, "prior_weights", "weight_map") if holder is not None else None
            if w is not None:
                return _quantise(w, grid.shape)
        task = getattr(inp, "task", None)
        if task is None or not (getattr(task, "prior", None) or getattr(task, "prior_regions", ())):
            return None
        try:
            from comres.reasoning.prior import ground_task_prior

            g = ground_task_prior(task, grid, tuple(getattr(inp, "start_positions", ())))
        except Exception:  # a display aid must never break a run
            return None
        return _quantise(g.weights, grid.shape) if g.informative else None

    @property
    def n_frames(self) -> int:
        """Number of recorded frames (steps + 1)."""
        return len(self.positions)

    def positions_array(self) -> np.ndarray:
        """``(T, n, 2)`` int16 robot cells per frame."""
        if not self.positions:
            return np.zeros((0, 0, 2), np.int16)
        return np.stack(self.positions)

    def known_map(self, frame: int) -> np.ndarray:
        """The team's known map at ``frame``: ground-truth values where known, else UNKNOWN."""
        if self.ground_truth is None or self.first_known is None:
            raise ValueError("the recorder holds no episode (on_start was never called)")
        known = (self.first_known >= 0) & (self.first_known <= frame)
        return np.where(known, self.ground_truth, UNKNOWN).astype(np.int8)

    def plan_at(self, frame: int) -> PlanRecord | None:
        """The latest plan made at or before ``frame``."""
        best = None
        for p in self.plans:
            if p.step <= frame:
                best = p
        return best

    def all_calls(self) -> list[ModelCall]:
        """Every model call in step order."""
        return [c for p in self.plans for c in p.calls]


def _quantise(w: Any, shape: tuple[int, int]) -> np.ndarray | None:
    arr = np.asarray(w, dtype=np.float64)
    if arr.shape != tuple(shape) or not np.isfinite(arr).all():
        return None
    lo, hi = float(arr.min()), float(arr.max())
    if hi <= lo:
        return None
    return np.rint(255 * (arr - lo) / (hi - lo)).astype(np.uint8)


def _jsonable(d: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in d.items():
        if isinstance(v, str | int | float | bool) or v is None:
            out[k] = v
        elif isinstance(v, list | tuple):
            out[k] = [x if isinstance(x, str | int | float | bool) else str(x) for x in v]
        else:
            out[k] = str(v)
    return out


def write_replay(
    rec: EpisodeRecorder,
    out_dir: str | Path,
    *,
    formats: Sequence[str] | None = None,
    stem: str = "replay",
) -> list[Path]:
    """Write the replay files into ``out_dir`` (created if missing) and return their paths.

    ``formats`` is any of ``"html"``, ``"gif"``, ``"mp4"``; the default writes HTML and GIF,
    plus MP4 when :func:`mp4_available`. Asking for ``"mp4"`` explicitly without a plugin raises
    ``ValueError`` (one line, with the install hint).
    """
    from comres.viz.replay_html import write_html

    if rec.n_frames == 0:
        raise ValueError("nothing to replay: the recorder saw no episode")
    fmts = list(formats) if formats is not None else ["html", "gif"]
    if formats is None and mp4_available():
        fmts.append("mp4")
    bad = [f for f in fmts if f not in ("html", "gif", "mp4")]
    if bad:
        raise ValueError(f"unknown replay format(s) {', '.join(bad)} (use html, gif, mp4)")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths: list[Path] = []
    for f in fmts:
        target = out / f"{stem}.{f}"
        if f == "html":
            paths.append(write_html(rec, target))
        elif f == "gif":
            paths.append(write_gif(rec, target))
        else:
            paths.append(write_mp4(rec, target))
    return paths
