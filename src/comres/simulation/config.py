"""Episode configuration and result records."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any, Literal

from comres.planners.base import RobotSpec, TaskSpec
from comres.world.cells import Position

__all__ = ["DEFAULT_MAX_STEPS", "EpisodeConfig", "EpisodeResult"]

#: Step limits per scale (the paper's earlier LLM-MCoX version: 1000 / 1500 / 2000).
DEFAULT_MAX_STEPS = {"small": 1000, "medium": 1500, "large": 2000}


@dataclass(frozen=True)
class EpisodeConfig:
    """How one episode runs.

    Parameters
    ----------
    task : TaskSpec
    n_robots : int or None
        Team size; None takes ``len(specs)``, ``len(starts)`` or the world's default.
    specs : tuple of RobotSpec or None
        Per-robot specs (heterogeneous teams); None gives ``n_robots`` default specs.
    t_h : int
        Replanning horizon (steps between coordination calls).
    max_steps : int
        Step limit; reaching it without success marks failure.
    starts : tuple of (row, col) or None
        Start cells; None clusters the team at the world's entrance.
    headings : tuple of float or None
        Start headings (finite radians); None draws them from ``seed``.
    target : (row, col) or None
        Search target; None draws an observable free cell (inside a room when rooms are known).
    seed : int
        Seeds headings, the default target and the planner.
    coverage : {"paper", "reference"}
        Completion metric for exploration: known cells over observable cells (paper), or known
        free over reachable free cells (reference code).
    share_maps : bool
        Overwrite every robot's map with the fused map at coordination steps (reference).
    plan_latency : {"none", "wall"}
        "none": the simulation waits for the planner (the paper counts steps that way);
        "wall": a plan is applied ``ceil(wall_seconds / step_seconds)`` steps after it was
        requested, while robots keep moving on their queues and the backup controller.
    step_seconds : float
        Wall seconds one step stands for in ``plan_latency="wall"`` mode.
    c_max : int
        Frontier clustering limit (cells).
    soft_penalties : bool
        The reference's extra A* entry costs of 5 and 3.33 moves at Chebyshev distance 1 and
        2 from another robot (True, the default), or other robots as hard obstacles of radius
        ``d_safe`` only, as the paper's text has it (False; docs/deviations.md, D11).
    """

    task: TaskSpec = field(default_factory=TaskSpec)
    n_robots: int | None = None
    specs: tuple[RobotSpec, ...] | None = None
    t_h: int = 50
    max_steps: int = 2000
    starts: tuple[Position, ...] | None = None
    headings: tuple[float, ...] | None = None
    target: Position | None = None
    seed: int = 0
    coverage: Literal["paper", "reference"] = "paper"
    share_maps: bool = True
    plan_latency: Literal["none", "wall"] = "none"
    step_seconds: float = 1.0
    c_max: int = 10
    soft_penalties: bool = True

    def __post_init__(self) -> None:
        if self.t_h < 1:
            raise ValueError(f"t_h must be >= 1 step, got {self.t_h}")
        if self.max_steps < 1:
            raise ValueError(f"max_steps must be >= 1, got {self.max_steps}")
        if self.n_robots is not None and self.n_robots < 1:
            raise ValueError(f"n_robots must be >= 1, got {self.n_robots}")
        if self.coverage not in ("paper", "reference"):
            raise ValueError(f"coverage must be 'paper' or 'reference', got {self.coverage!r}")
        if self.plan_latency not in ("none", "wall"):
            raise ValueError(f"plan_latency must be 'none' or 'wall', got {self.plan_latency!r}")
        if not (self.step_seconds > 0 and math.isfinite(self.step_seconds)):
            raise ValueError(f"step_seconds must be > 0, got {self.step_seconds}")
        if self.target is not None and not _is_cell(self.target):
            raise ValueError(f"target must be a (row, col) pair of integers, got {self.target!r}")
        for i, p in enumerate(self.starts or ()):
            if not _is_cell(p):
                raise ValueError(f"start {i} must be a (row, col) pair of integers, got {p!r}")
        if self.headings is not None:
            for i, h in enumerate(self.headings):
                if not _finite_number(h):
                    raise ValueError(
                        f"start heading {i} must be a finite number of radians, got {h!r}"
                    )
        sizes = {
            name: len(v)
            for name, v in (
                ("specs", self.specs),
                ("starts", self.starts),
                ("headings", self.headings),
            )
            if v is not None
        }
        if self.n_robots is not None:
            sizes["n_robots"] = self.n_robots
        if len(set(sizes.values())) > 1:
            raise ValueError(f"team sizes disagree: {sizes}")

    def to_dict(self) -> dict[str, Any]:
        """Plain-JSON form (enough to rerun the episode on the same world)."""
        d = asdict(self)
        d["task"] = asdict(self.task)
        return d


@dataclass
class EpisodeResult:
    """Everything needed to report and redo one episode."""

    task: str
    planner: str
    world: str
    n_robots: int
    seed: int
    success: bool
    steps: int
    coverage: float
    coverage_reference: float
    coverage_curve: list[float]
    path_lengths: list[float]
    coordination_seconds: list[float]
    starts: list[Position]
    target: Position | None
    model_calls: int = 0
    tokens_in: int = 0
    tokens_out: int = 0
    retries: int = 0
    repairs: int = 0
    plan_fallbacks: int = 0
    fallbacks: int = 0
    dropped_waypoints: int = 0
    wall_seconds: float = 0.0
    config: dict[str, Any] = field(default_factory=dict)

    @property
    def coordination_seconds_mean(self) -> float:
        """Mean wall seconds per coordination call (0 when none)."""
        cs = self.coordination_seconds
        return float(sum(cs) / len(cs)) if cs else 0.0

    def to_dict(self) -> dict[str, Any]:
        """Plain-JSON form."""
        d = asdict(self)
        d["coordination_seconds_mean"] = self.coordination_seconds_mean
        d["starts"] = [list(p) for p in self.starts]
        d["target"] = list(self.target) if self.target is not None else None
        return d


def _is_cell(p: object) -> bool:
    """Whether ``p`` is a pair of integers (Python or numpy, not bool)."""
    import numbers

    try:
        pair: tuple[object, ...] = tuple(p)  # type: ignore[arg-type]
    except TypeError:
        return False
    return len(pair) == 2 and all(
        isinstance(v, numbers.Integral) and not isinstance(v, bool) for v in pair
    )


def _finite_number(v: object) -> bool:
    """Whether ``v`` converts to a finite float (NaN, inf and non-numbers do not)."""
    try:
        return math.isfinite(float(v))  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return False
