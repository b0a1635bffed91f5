"""Shared types of the structural reasoner: its parameters, candidates, plans and the
geodesic distance fields every step of it measures with."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import tcod.path

from comres.navigation.astar import passable_components
from comres.world.cells import OCCUPIED, UNKNOWN, Position

__all__ = [
    "AUTO_TOUR_HORIZON",
    "JOINT_METHODS",
    "PAPER_PERIOD",
    "VIA_LANES",
    "WAYPOINT_ORDERS",
    "Candidate",
    "StructuralConfig",
    "StructuralPlan",
    "geodesic_fields",
    "known_crop",
    "pairwise_geodesic",
    "point_distances",
    "reachable_from",
]

_SCALE = 2  # integer costs: a free move costs 2, an unknown one 2 * unknown_cost

#: How the joint decision is made: "tours" (team routing), "assignment" (regions and
#: linear_sum_assignment) or "auto" (tours in exploration, assignment with a prior).
JOINT_METHODS = ("auto", "tours", "assignment")
#: Where the corridor via points lie: "off" (all on the centre line), "on" (one lane per robot
#: across the band, in the order of the robots' positions) or "prior" (lanes with an
#: informative prior only, the centre line in exploration).
VIA_LANES = ("off", "on", "prior")
#: How a robot's waypoints in its region are ordered ("assignment"): "chain" (from the nearest
#: one on, each next the nearest to the last) or "distance" (by the moves from the robot).
WAYPOINT_ORDERS = ("chain", "distance")
#: The tours' horizon (moves) of ``tour_horizon="auto"`` at the paper's period T_H = 50 and
#: above, and for exploration teams of one or two robots at every period.
AUTO_TOUR_HORIZON = 60.0
#: The paper's coordination period T_H (steps): from it on, "auto" is AUTO_TOUR_HORIZON.
PAPER_PERIOD = 50


@dataclass(frozen=True)
class StructuralConfig:
    """Parameters of :func:`comres.reasoning.structural.plan_structural` (cells unless
    stated); docs/offline-reasoner.md gives each one's meaning and the measurements behind the
    defaults."""

    max_waypoints: int = 6
    joint: str = "auto"
    # candidates and their value
    gain_radius: int = 8
    explore_gain_radius: int = 4
    gain_model: str = "visible"
    view_range: float = 7.0
    geodesic_gain: bool = True
    tile: int = 8
    prior_floor: float = 0.05
    prior_reach: float = 12.0
    hidden_radius: float = 20.0
    corridor_spacing: int = 6
    skeleton_tips: bool = True
    tip_radius: int = 3
    stale_radius: float = 2.5
    unknown_cost: float = 1.0
    via_spacing: int = 25
    via_lanes: str = "prior"
    via_detour: float = 1.5
    # joint routing ("tours")
    tour_prize: float = 0.3
    tour_span: float = 1.0
    tour_horizon: float | str = "auto"
    tour_candidates: int = 40
    tour_solutions: int = 200
    # region assignment ("assignment")
    group_radius: float = 12.0
    cost_offset: float = 30.0
    share_decay: float = 0.35
    waypoint_order: str = "chain"

    def joint_method(self, informative_prior: bool) -> str:
        """The joint decision ``joint`` names: "auto" is "assignment" with an informative
        (non-uniform) prior and "tours" without one."""
        if self.joint != "auto":
            return self.joint
        return "assignment" if informative_prior else "tours"

    def horizon_for(self, t_h: int, n_robots: int, explore: bool = True) -> float:
        """The tours' horizon in moves (0 = none) for a team of ``n_robots`` replanned every
        ``t_h`` steps: ``tour_horizon`` when it is a number. "auto" is
        :data:`AUTO_TOUR_HORIZON` (60) at T_H >= 50; below, where only the first leg of each
        route is driven before the next plan, it is T_H + 10, at least 20, for a search
        (without an informative prior, the tours) and for an exploration by three or more
        robots; teams of two explore with 60 (docs/offline-reasoner.md, *The coordination
        period T_H*)."""
        if not isinstance(self.tour_horizon, str):
            return float(self.tour_horizon)
        if t_h >= PAPER_PERIOD or (explore and n_robots < 3):
            return AUTO_TOUR_HORIZON
        return float(min(AUTO_TOUR_HORIZON, max(20, t_h + 10)))

    def __post_init__(self) -> None:
        if self.max_waypoints < 1:
            raise ValueError(f"max_waypoints must be >= 1, got {self.max_waypoints}")
        if self.joint not in JOINT_METHODS:
            raise ValueError(f"joint must be one of {JOINT_METHODS}, got {self.joint!r}")
        if self.gain_model not in ("visible", "geodesic"):
            raise ValueError(f"gain_model must be visible or geodesic, got {self.gain_model!r}")
        if self.gain_radius < 1 or self.explore_gain_radius < 1 or self.tile < 2:
            raise ValueError("gain_radius and explore_gain_radius must be >= 1 and tile >= 2")
        if self.view_range < 1 or self.tip_radius < 0:
            raise ValueError("view_range must be >= 1 and tip_radius >= 0")
        if not (self.hidden_radius == 0 or 1.0 <= self.hidden_radius <= 50.0):
            raise ValueError(
                f"hidden_radius must be 0 (off) or in [1, 50] cells, got {self.hidden_radius}"
            )
        if not (0.0 <= self.prior_floor <= 1.0):
            raise ValueError(f"prior_floor must lie in [0, 1], got {self.prior_floor}")
        if not (0.0 < self.share_decay <= 1.0):
            raise ValueError(f"share_decay must lie in (0, 1], got {self.share_decay}")
        if self.unknown_cost < 1.0 or self.cost_offset <= 0 or self.group_radius <= 0:
            raise ValueError("unknown_cost must be >= 1, cost_offset and group_radius > 0")
        if not (self.via_detour == 0 or self.via_detour >= 1):
            raise ValueError(f"via_detour must be 0 (off) or >= 1, got {self.via_detour}")
        if isinstance(self.tour_horizon, str):
            if self.tour_horizon != "auto":
                raise ValueError(
                    f"tour_horizon must be 'auto' or a number >= 0, got {self.tour_horizon!r}"
                )
        elif self.tour_horizon < 0:
            raise ValueError(f"tour_horizon must be 'auto' or >= 0, got {self.tour_horizon}")
        if self.tour_prize < 0 or self.tour_span < 0:
            raise ValueError("tour_prize and tour_span must be >= 0")
        if self.waypoint_order not in WAYPOINT_ORDERS:
            raise ValueError(
                f"waypoint_order must be one of {WAYPOINT_ORDERS}, got {self.waypoint_order!r}"
            )
        if self.via_lanes not in VIA_LANES:
            raise ValueError(f"via_lanes must be one of {VIA_LANES}, got {self.via_lanes!r}")
        if self.tour_candidates < 1 or self.tour_solutions < 1:
            raise ValueError("tour_candidates and tour_solutions must be >= 1")


@dataclass(frozen=True)
class Candidate:
    """A place a robot could be sent to.

    ``source`` is one of "frontier", "boundary", "corridor", "skeleton" or "prior".
    """

    cell: Position
    value: float
    source: str
    size: int = 0


@dataclass
class StructuralPlan:
    """The joint decision: ordered waypoints per robot id and what led to them."""

    waypoints: dict[int, list[Position]]
    candidates: list[Candidate] = field(default_factory=list)
    region_of: dict[int, int] = field(default_factory=dict)
    rationale: str = ""


def geodesic_fields(
    grid: np.ndarray, sources: Sequence[Position], *, unknown_cost: float = 1.5
) -> np.ndarray:
    """One geodesic distance field per source, ``(len(sources), H, W)`` float32 in moves.

    8-connected unit moves through non-occupied cells; entering an unknown cell costs
    ``unknown_cost``; ``inf`` where unreachable.
    """
    cost = np.where(grid == UNKNOWN, round(_SCALE * unknown_cost), _SCALE).astype(np.int32)
    cost[grid == OCCUPIED] = 0
    big = np.iinfo(np.int32).max
    out = np.empty((len(sources), *grid.shape), np.float32)
    for k, (r, c) in enumerate(sources):
        dist = np.full(grid.shape, big, np.int32)
        dist[r, c] = 0
        tcod.path.dijkstra2d(dist, cost, 1, 1, out=dist)
        f = dist.astype(np.float32) / _SCALE
        f[dist == big] = np.inf
        out[k] = f
    return out


def reachable_from(grid: np.ndarray, sources: Sequence[Position]) -> np.ndarray:
    """``(H, W)`` bool: the cells some source reaches, where :func:`geodesic_fields` is
    finite (8-connected moves through cells that are not occupied), found by labelling."""
    labels = passable_components(grid)
    src = np.asarray(sources, dtype=np.int64).reshape(-1, 2)
    out: np.ndarray = np.isin(labels, labels[src[:, 0], src[:, 1]]) & (labels > 0)
    return out


def known_crop(grid: np.ndarray, points: np.ndarray) -> tuple[int, int, int, int]:
    """``(r0, c0, r1, c1)``: the bounding box of the known cells and ``points`` ``(N, 2)``
    plus one cell, clipped to the grid.

    Geodesic distances between cells of this box are the same on the box as on the whole
    grid: every cell outside it is unknown, so clamping a path's cells into the box (which
    keeps each step a unit or diagonal move, or no move) gives a path through cells of the
    same cost that is no longer.
    """
    known = grid != UNKNOWN
    rows, cols = np.flatnonzero(known.any(axis=1)), np.flatnonzero(known.any(axis=0))
    lo, hi = points.min(axis=0), points.max(axis=0)
    if rows.size:  # the known cells' extent, without listing every known cell
        lo = np.minimum(lo, (rows[0], cols[0]))
        hi = np.maximum(hi, (rows[-1], cols[-1]))
    h, w = grid.shape
    r0, c0 = np.maximum(lo - 1, 0)
    r1, c1 = np.minimum(hi + 2, (h, w))
    return int(r0), int(c0), int(r1), int(c1)


def point_distances(
    grid: np.ndarray,
    sources: Sequence[Position] | np.ndarray,
    points: Sequence[Position] | np.ndarray,
    *,
    unknown_cost: float = 1.5,
    limit: float | None = None,
) -> np.ndarray:
    """Geodesic moves from every source to every point, ``(S, N)`` float64 (``inf``:
    unreachable), exactly as :func:`geodesic_fields` on the whole grid gives them, computed
    on :func:`known_crop` of the sources and points (a fraction of the grid while most of it
    is unknown).

    With ``limit`` (moves), distances above it are ``inf`` and the others exact: every move
    costs at least 1 (``unknown_cost >= 1``), so a path of at most ``limit`` moves stays
    within Chebyshev distance ``limit`` of its source, and each source's field is computed on
    that window of the crop only (a team routing with a route-length horizon needs no
    longer leg).
    """
    src = np.asarray(sources, dtype=np.int64).reshape(-1, 2)
    pts = np.asarray(points, dtype=np.int64).reshape(-1, 2)
    if src.shape[0] == 0 or pts.shape[0] == 0:
        return np.zeros((src.shape[0], pts.shape[0]))
    r0, c0, r1, c1 = known_crop(grid, np.vstack([src, pts]))
    if limit is None:
        fields = geodesic_fields(
            grid[r0:r1, c0:c1],
            [(int(r) - r0, int(c) - c0) for r, c in src],
            unknown_cost=unknown_cost,
        )
        out: np.ndarray = fields[:, pts[:, 0] - r0, pts[:, 1] - c0].astype(np.float64)
        return out
    if unknown_cost < 1.0:
        raise ValueError(f"a distance limit needs unknown_cost >= 1, got {unknown_cost}")
    reach = int(np.floor(limit))
    out = np.full((len(src), len(pts)), np.inf)
    for i, (r, c) in enumerate(src):
        wr0, wc0 = max(r0, r - reach), max(c0, c - reach)
        wr1, wc1 = min(r1, r + reach + 1), min(c1, c + reach + 1)
        inside = np.flatnonzero(
            (pts[:, 0] >= wr0) & (pts[:, 0] < wr1) & (pts[:, 1] >= wc0) & (pts[:, 1] < wc1)
        )
        f = geodesic_fields(
            grid[wr0:wr1, wc0:wc1], [(int(r) - wr0, int(c) - wc0)], unknown_cost=unknown_cost
        )[0]
        d = f[pts[inside, 0] - wr0, pts[inside, 1] - wc0].astype(np.float64)
        d[d > limit] = np.inf
        out[i, inside] = d
    return out


def pairwise_geodesic(
    grid: np.ndarray,
    points: Sequence[Position] | np.ndarray,
    *,
    unknown_cost: float = 1.5,
    limit: float | None = None,
) -> np.ndarray:
    """Geodesic moves between every pair of ``points``, ``(N, N)`` float64 (``inf``:
    unreachable or, with ``limit``, farther than it), as :func:`point_distances` gives them."""
    pts = np.asarray(points, dtype=np.int64).reshape(-1, 2)
    if pts.shape[0] == 0:
        return np.zeros((0, 0))
    return point_distances(grid, pts, pts, unknown_cost=unknown_cost, limit=limit)
