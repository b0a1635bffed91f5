"""The one small interface between the COMRES planner and whatever answers its queries.

A :class:`Backend` turns one :class:`ModelRequest` (the planner's view Z_t as prompt text, an
optional PNG map image, the JSON schema of the expected answer, and the same Z_t in structured
form) into one :class:`ModelResponse` (the raw answer text plus usage). Backends never parse or
validate plans and never retry: the planner does both, so every backend gets the same failure
handling (see :mod:`comres.planners.comres_vlm`).

Errors are classified by type:

* :class:`TransientBackendError` — transport failure, timeout, HTTP 429 or 5xx. Retried with
  backoff; ``retry_after`` carries a server hint in seconds when there was one.
* :class:`FatalBackendError` — anything a retry cannot fix (bad request, unsupported parameter).
  Its subclass :class:`BackendConfigError` (``stop_run`` set) marks configuration errors
  (authentication, permission, unknown model, replay miss): the planner re-raises those instead
  of quietly falling back for a whole benchmark.

A refusal or a content filter is not an exception: the backend returns a response whose
``finish_reason`` is ``"refusal"`` or ``"content_filter"``.

Backends are registered by name (:func:`register_backend`) and built with
:func:`make_backend`; the builtin modules are imported lazily, so a backend whose module or
optional dependency is missing simply is not listed.
"""

from __future__ import annotations

import importlib
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar, Literal, TypeVar

import numpy as np

if TYPE_CHECKING:
    from comres.perception.view import ViewSwitches
    from comres.planners.base import CoordinationInput

__all__ = [
    "Backend",
    "BackendCapabilities",
    "BackendConfigError",
    "BackendError",
    "FatalBackendError",
    "FinishReason",
    "ModelRequest",
    "ModelResponse",
    "TransientBackendError",
    "available_backends",
    "error_type",
    "make_backend",
    "register_backend",
]

FinishReason = Literal["stop", "length", "content_filter", "refusal"]
FINISH_REASONS: tuple[str, ...] = ("stop", "length", "content_filter", "refusal")


@dataclass(frozen=True, eq=False)
class ModelRequest:
    """One query of the central planner.

    Parameters
    ----------
    text : str
        The prompt text (:func:`comres.perception.prompt_text.build_prompt_text`), including the
        answer-format instruction.
    image_png : bytes or None
        The rendered map (:func:`comres.perception.render.render_map_png`), or ``None`` when
        vision is off.
    schema : dict
        JSON schema of the answer for this call (:func:`comres.reasoning.schema.answer_schema`).
    inp : CoordinationInput
        The same Z_t in structured form. Offline reasoners read it; VLM backends ignore it.
    switches : ViewSwitches
        Which inputs of Z_t are present.
    max_tokens : int
        Output token budget.
    temperature : float
        Sampling temperature.
    prior_weights : (H, W) ndarray of float or None
        Grounded prior weight map (higher = more likely), or ``None``.
    attempt : int
        1 for the first attempt of a coordination step, 2, 3, ... for re-asks.
    feedback : str or None
        Validation error of the previous attempt, to be shown to the model on a re-ask.
    previous_answer : str or None
        The previous attempt's raw answer, when ``feedback`` refers to it.
    """

    text: str
    image_png: bytes | None
    schema: dict[str, Any]
    inp: CoordinationInput
    switches: ViewSwitches
    max_tokens: int = 1024
    temperature: float = 0.2
    prior_weights: np.ndarray | None = None
    attempt: int = 1
    feedback: str | None = None
    previous_answer: str | None = None

    def __post_init__(self) -> None:
        if self.max_tokens < 1:
            raise ValueError(f"max_tokens must be >= 1, got {self.max_tokens}")
        if not (0.0 <= self.temperature <= 2.0):
            raise ValueError(f"temperature must lie in [0, 2], got {self.temperature}")
        if self.attempt < 1:
            raise ValueError(f"attempt must be >= 1, got {self.attempt}")


@dataclass
class ModelResponse:
    """One answer.

    Attributes
    ----------
    text : str
        The raw answer content ("" when there was none).
    finish_reason : str
        ``"stop"``, ``"length"`` (truncated by the token budget), ``"content_filter"`` or
        ``"refusal"``.
    tokens_in, tokens_out : int
        Usage as reported by the server (0 when unknown).
    latency_seconds : float
        Wall time of the call.
    refusal : str or None
        The model's refusal message, when it refused.
    model : str
        The model name the server reports.
    """

    text: str
    finish_reason: str = "stop"
    tokens_in: int = 0
    tokens_out: int = 0
    latency_seconds: float = 0.0
    refusal: str | None = None
    model: str = ""

    def __post_init__(self) -> None:
        if self.finish_reason not in FINISH_REASONS:
            raise ValueError(
                f"finish_reason must be one of {', '.join(FINISH_REASONS)}, "
                f"got {self.finish_reason!r}"
            )

    def to_dict(self) -> dict[str, Any]:
        """Plain-JSON form (used by cassettes)."""
        return {
            "text": self.text,
            "finish_reason": self.finish_reason,
            "tokens_in": self.tokens_in,
            "tokens_out": self.tokens_out,
            "latency_seconds": self.latency_seconds,
            "refusal": self.refusal,
            "model": self.model,
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> ModelResponse:
        """Inverse of :meth:`to_dict`."""
        return cls(
            text=str(d.get("text", "")),
            finish_reason=str(d.get("finish_reason", "stop")),
            tokens_in=int(d.get("tokens_in", 0)),
            tokens_out=int(d.get("tokens_out", 0)),
            latency_seconds=float(d.get("latency_seconds", 0.0)),
            refusal=d.get("refusal"),
            model=str(d.get("model", "")),
        )


@dataclass(frozen=True)
class BackendCapabilities:
    """What a backend really does with a request.

    Attributes
    ----------
    schema_enforcement : bool
        The server constrains decoding to the JSON schema (strict ``json_schema``).
    images : bool
        The backend looks at the image.
    name : str
        Human-readable name of the server kind (``"openai"``, ``"vllm"``, ...).
    """

    schema_enforcement: bool
    images: bool
    name: str


class BackendError(Exception):
    """A backend call failed. Messages never contain credentials.

    Attributes
    ----------
    recorded_type : str or None
        Type name of the original error when this one is replayed from a cassette.
    """

    recorded_type: str | None = None


def error_type(exc: BaseException) -> str:
    """Type name of ``exc`` for notes (a replayed error keeps the recorded one)."""
    return str(getattr(exc, "recorded_type", None) or type(exc).__name__)


class TransientBackendError(BackendError):
    """Transport failure, timeout, HTTP 429 or 5xx: worth retrying after a pause.

    Parameters
    ----------
    message : str
    retry_after : float or None
        Server-suggested wait in seconds, if any.
    kind : str
        ``"transport"``, ``"timeout"``, ``"rate_limit"`` or ``"server"``.
    """

    def __init__(
        self, message: str, *, retry_after: float | None = None, kind: str = "transport"
    ) -> None:
        super().__init__(message)
        self.retry_after = retry_after
        self.kind = kind


class FatalBackendError(BackendError):
    """A failure a retry cannot fix.

    Parameters
    ----------
    message : str
    stop_run : bool
        True for configuration errors (authentication, permission, unknown model): the planner
        raises these instead of falling back, so a benchmark never silently runs fallback-only.
    kind : str
        ``"bad_request"``, ``"auth"``, ``"not_found"``, ``"replay_miss"``, ...
    """

    def __init__(self, message: str, *, stop_run: bool = False, kind: str = "bad_request") -> None:
        super().__init__(message)
        self.stop_run = stop_run
        self.kind = kind


class BackendConfigError(FatalBackendError, ValueError):
    """A configuration error that stops the run: authentication, permission, unknown model,
    replay miss. Also a ``ValueError``, so the CLI prints it as one line (exit 2).
    """

    def __init__(self, message: str, *, kind: str = "auth") -> None:
        super().__init__(message, stop_run=True, kind=kind)


class Backend(ABC):
    """Answers :class:`ModelRequest` s. Subclasses set :attr:`name` and :attr:`capabilities`."""

    name: ClassVar[str] = ""
    capabilities: BackendCapabilities = BackendCapabilities(
        schema_enforcement=False, images=False, name="abstract"
    )

    @abstractmethod
    def complete(self, req: ModelRequest) -> ModelResponse:
        """Send one request and return the answer.

        Raises
        ------
        TransientBackendError
            When a retry may succeed.
        FatalBackendError
            When it cannot.
        """

    def describe(self) -> dict[str, Any]:
        """Credential-free description for logs and results (name, model, capabilities)."""
        return {
            "backend": self.name,
            "capabilities": {
                "schema_enforcement": self.capabilities.schema_enforcement,
                "images": self.capabilities.images,
                "name": self.capabilities.name,
            },
        }

    def close(self) -> None:  # noqa: B027 - optional hook, default no-op
        """Release resources (files, connections). Default: nothing."""

    def take_notes(self) -> list[str]:
        """Notes about the last call for the plan's diagnostics, then cleared. Default: none."""
        return []


_BACKENDS: dict[str, Callable[..., Backend]] = {}
_BUILTIN_MODULES = (
    "comres.reasoning.openai_backend",
    "comres.reasoning.replay",
    "comres.reasoning.offline",
)

B = TypeVar("B", bound=type[Backend])


def register_backend(name: str) -> Callable[[B], B]:
    """Class decorator: register a :class:`Backend` subclass under ``name``."""

    def deco(cls: B) -> B:
        if name in _BACKENDS and _BACKENDS[name] is not cls:
            raise ValueError(f"a backend named {name!r} is already registered")
        cls.name = name
        _BACKENDS[name] = cls
        return cls

    return deco


def _load_builtins() -> None:
    for mod in _BUILTIN_MODULES:
        try:
            importlib.import_module(mod)
        except ModuleNotFoundError as exc:  # not written yet, or its optional dependency missing
            if exc.name != mod and exc.name not in ("openai",):
                raise


def available_backends() -> list[str]:
    """Names of every registered backend, sorted."""
    _load_builtins()
    return sorted(_BACKENDS)


def make_backend(name: str, **options: Any) -> Backend:
    """Build the backend registered as ``name`` with keyword ``options``."""
    _load_builtins()
    if name not in _BACKENDS:
        raise ValueError(f"unknown backend {name!r}; available: {', '.join(sorted(_BACKENDS))}")
    return _BACKENDS[name](**options)
