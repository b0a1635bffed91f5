"""The one interface every coordinator implements (COMRES, baselines and user planners).

A coordinator is called with a :class:`CoordinationInput` at step 0 and every ``t_h`` steps and
returns a :class:`Plan`: per robot an ordered list of ``(row, col)`` waypoints. Between plans,
when a robot's queue is empty, the simulator calls :meth:`Coordinator.local_plan` with that
robot's *own* map (default: the nearest frontier cluster's representative, as the paper's local
backup controller). Planners read maps, never the ground truth.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any, ClassVar, Literal

import numpy as np

from comres.world.cells import Position

if TYPE_CHECKING:
    from comres.perception.frontiers import FrontierCluster
    from comres.perception.skeleton import SkeletonGraph

#: Euclidean distance (cells) within which a waypoint counts as reached (reference value).
REACHED_DISTANCE = 1.5

__all__ = [
    "REACHED_DISTANCE",
    "CoordinationInput",
    "Coordinator",
    "LocalInput",
    "Plan",
    "PlanDiagnostics",
    "RobotSpec",
    "RobotState",
    "TaskSpec",
    "frontier_goal",
    "nearest_frontier_goal",
    "nearest_frontier_waypoint",
]

TaskKind = Literal["explore", "search"]


@dataclass(frozen=True, slots=True)
class RobotSpec:
    """Physical parameters of one robot; a team may mix specs.

    Parameters
    ----------
    sensor_range : float
        Detection range d_det in cells, >= 1 (a shorter range reaches no neighbour cell).
    fov : float
        Angular field of view in radians, centred on the heading.
    v_max : int
        Cells moved per step at most (8-connected moves).
    d_safe : float
        Minimum Euclidean distance in cells to every other robot.
    """

    sensor_range: float = 10.0
    fov: float = math.pi / 3
    v_max: int = 1
    d_safe: float = 1.0

    def __post_init__(self) -> None:
        if not (self.sensor_range >= 1 and math.isfinite(self.sensor_range)):
            raise ValueError(
                f"sensor_range must be a finite number of cells >= 1, got {self.sensor_range}"
            )
        if not (0 < self.fov <= 2 * math.pi):
            raise ValueError(f"fov must lie in (0, 2*pi] radians, got {self.fov}")
        if int(self.v_max) != self.v_max or self.v_max < 1:
            raise ValueError(f"v_max must be a whole number of cells >= 1, got {self.v_max}")
        if not (self.d_safe >= 0 and math.isfinite(self.d_safe)):
            raise ValueError(f"d_safe must be >= 0, got {self.d_safe}")


@dataclass(frozen=True, slots=True)
class RobotState:
    """What a planner may know about one robot (a snapshot, never the live object).

    ``heading`` is ``atan2(d_row, d_col)`` of the last move in radians: 0 points to +col,
    +pi/2 to +row (down in every rendered image).
    """

    id: int
    position: Position
    heading: float
    spec: RobotSpec
    waypoints: tuple[Position, ...] = ()
    path_length: float = 0.0


@dataclass(frozen=True, slots=True)
class TaskSpec:
    """The mission: ``explore`` to a coverage threshold, or ``search`` for a hidden target.

    ``prior`` is the optional natural-language Key Initial Information; ``prior_regions`` an
    optional structured prior (see :mod:`comres.reasoning.prior`). The target itself is never
    part of the task a planner sees.
    """

    kind: TaskKind = "explore"
    prior: str | None = None
    coverage_threshold: float = 0.95
    prior_regions: tuple[dict[str, Any], ...] = ()

    def __post_init__(self) -> None:
        if self.kind not in ("explore", "search"):
            raise ValueError(f"task must be 'explore' or 'search', got {self.kind!r}")
        if not (0 < self.coverage_threshold <= 1):
            raise ValueError(
                f"coverage_threshold must lie in (0, 1], got {self.coverage_threshold}"
            )


@dataclass(frozen=True, eq=False)
class CoordinationInput:
    """Everything a coordinator sees at one coordination step.

    Parameters
    ----------
    step : int
        Simulation step (0, t_h, 2 t_h, ...).
    global_map : (H, W) ndarray of int8
        The fused belief map (ROS codes), read-only.
    robots : tuple of RobotState
        Every robot, in id order.
    task : TaskSpec
    t_h : int
        Replanning horizon in steps.
    c_max : int
        Geodesic limit of frontier clustering in cells.
    start_positions : tuple of (row, col)
        Where each robot started (used to ground "deep"/"near the entrance" priors).
    previous_frontiers : tuple of FrontierCluster
        The clusters of the previous coordination step; a cluster that overlaps (or lies
        near) an old one keeps its id, so ids read sensibly across a log. Ids are then not
        list positions: always look clusters up by ``id``.

    Frontier clusters and the skeleton are computed on first use and cached.
    """

    step: int
    global_map: np.ndarray
    robots: tuple[RobotState, ...]
    task: TaskSpec = field(default_factory=TaskSpec)
    t_h: int = 50
    c_max: int = 10
    start_positions: tuple[Position, ...] = ()
    previous_frontiers: tuple[FrontierCluster, ...] = ()

    def __post_init__(self) -> None:
        if self.global_map.ndim != 2 or self.global_map.dtype != np.int8:
            raise ValueError(
                f"global_map must be a 2-D int8 array, got {self.global_map.dtype} "
                f"{self.global_map.shape}"
            )

    @property
    def shape(self) -> tuple[int, int]:
        """Grid shape ``(H, W)``."""
        return (int(self.global_map.shape[0]), int(self.global_map.shape[1]))

    @cached_property
    def frontiers(self) -> tuple[FrontierCluster, ...]:
        """Frontier clusters of the fused map (see :mod:`comres.perception.frontiers`)."""
        from comres.perception.frontiers import extract_frontier_clusters

        previous = list(self.previous_frontiers) or None
        return tuple(
            extract_frontier_clusters(self.global_map, c_max=self.c_max, previous=previous)
        )

    @cached_property
    def skeleton(self) -> np.ndarray:
        """Zhang–Suen skeleton of the known free space, ``(H, W)`` bool."""
        from comres.perception.skeleton import skeletonize_free

        return skeletonize_free(self.global_map)

    @cached_property
    def skeleton_graph(self) -> SkeletonGraph:
        """Junctions, end points and branches of :attr:`skeleton`."""
        from comres.perception.skeleton import build_skeleton_graph

        return build_skeleton_graph(self.skeleton, self.global_map, self.frontiers)


@dataclass(frozen=True, eq=False)
class LocalInput:
    """What the local rule sees for one robot whose queue ran empty between plans.

    ``own_map`` is the robot's own belief map (not the fused one); ``others`` the other robots'
    current cells.
    """

    step: int
    robot: RobotState
    own_map: np.ndarray
    others: tuple[Position, ...]
    task: TaskSpec
    c_max: int = 10

    @cached_property
    def frontiers(self) -> tuple[FrontierCluster, ...]:
        """Frontier clusters of the robot's own map."""
        from comres.perception.frontiers import extract_frontier_clusters

        return tuple(extract_frontier_clusters(self.own_map, c_max=self.c_max))


@dataclass
class PlanDiagnostics:
    """How a plan came about; summed over an episode into the result."""

    wall_seconds: float = 0.0
    model_calls: int = 0
    attempts: int = 0
    retries: int = 0
    repairs: int = 0
    dropped: int = 0
    fallbacks: int = 0
    tokens_in: int = 0
    tokens_out: int = 0
    latency_seconds: float = 0.0
    answer: str | None = None
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        """Plain-JSON form."""
        return {
            "wall_seconds": self.wall_seconds,
            "model_calls": self.model_calls,
            "attempts": self.attempts,
            "retries": self.retries,
            "repairs": self.repairs,
            "dropped": self.dropped,
            "fallbacks": self.fallbacks,
            "tokens_in": self.tokens_in,
            "tokens_out": self.tokens_out,
            "latency_seconds": self.latency_seconds,
            "answer": self.answer,
            "notes": list(self.notes),
        }


@dataclass
class Plan:
    """Per robot an ordered waypoint list.

    A robot id absent from ``waypoints`` keeps its current queue; an empty list clears it (the
    robot then uses the local rule).
    """

    waypoints: dict[int, list[Position]] = field(default_factory=dict)
    diagnostics: PlanDiagnostics = field(default_factory=PlanDiagnostics)


class Coordinator(ABC):
    """Base class of every planner. Subclasses set :attr:`name` and implement :meth:`plan`.

    Register a subclass with :func:`comres.planners.registry.register` so the CLI and the
    benchmark find it by name.
    """

    name: ClassVar[str] = ""

    def __init__(self) -> None:
        self.rng: np.random.Generator = np.random.default_rng(0)
        self.n_robots = 0
        self.shape: tuple[int, int] = (0, 0)

    def reset(
        self, *, n_robots: int, shape: tuple[int, int], rng: np.random.Generator | int | None
    ) -> None:
        """Start a new episode; ``rng`` seeds every random choice the planner makes."""
        self.rng = np.random.default_rng(rng)
        self.n_robots = n_robots
        self.shape = shape

    @abstractmethod
    def plan(self, inp: CoordinationInput) -> Plan:
        """Return waypoints for the robots at a coordination step."""

    def local_plan(self, inp: LocalInput) -> list[Position]:
        """Waypoints for one robot with an empty queue between plans (own map only).

        The default is the paper's local backup controller: the frontier cluster of the robot's
        own map whose representative is nearest (Euclidean), ties to the lower cluster id.
        A representative within the reached distance (1.5 cells) is replaced by the cluster's
        farthest cell (see :func:`frontier_goal`): going there would not move the robot.
        """
        return nearest_frontier_waypoint(inp)


def frontier_goal(cluster: FrontierCluster, here: Position) -> Position | None:
    """Where to send a robot at ``here`` for ``cluster``.

    The representative, unless it lies within the reached distance (going there would not move
    the robot); then the member cell farthest from the robot, if that one is beyond it.
    """
    r, c = cluster.representative
    if (r - here[0]) ** 2 + (c - here[1]) ** 2 >= REACHED_DISTANCE**2:
        return (int(r), int(c))
    d2 = ((cluster.cells - np.asarray(here)) ** 2).sum(axis=1)
    k = int(np.argmax(d2))
    if d2[k] < REACHED_DISTANCE**2:
        return None
    return (int(cluster.cells[k, 0]), int(cluster.cells[k, 1]))


def nearest_frontier_goal(clusters: Sequence[FrontierCluster], here: Position) -> Position | None:
    """The :func:`frontier_goal` nearest to ``here`` (Euclidean) over ``clusters``, or None."""
    best: Position | None = None
    best_d2 = np.inf
    for cluster in clusters:
        goal = frontier_goal(cluster, here)
        if goal is None:
            continue
        d2 = (goal[0] - here[0]) ** 2 + (goal[1] - here[1]) ** 2
        if d2 < best_d2:
            best, best_d2 = goal, d2
    return best


def nearest_frontier_waypoint(inp: LocalInput) -> list[Position]:
    """The paper's backup controller on ``inp.own_map``: ``[nearest frontier goal]`` or ``[]``."""
    goal = nearest_frontier_goal(inp.frontiers, inp.robot.position)
    return [] if goal is None else [goal]
