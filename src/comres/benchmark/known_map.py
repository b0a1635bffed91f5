"""An in-simulator reference for search with a prior: a team that knows the map, not the target.

:class:`~comres.benchmark.known_target.KnownTargetPlanner` knows where the target is; a planner
that only has the prior cannot be expected to match it. :class:`KnownMapPlanner` sits between
the two: it knows the building (the ground truth) and the region the target was drawn from,
but not the target. At every coordination step it plans, for the whole team, a sequence of
viewpoints (cell and heading) that sees the region's still-unknown cells early: a greedy
minimum-latency rule, the robot that is free first takes the viewpoint with the most unseen
region cells per move, counting what it sees on the way there with the same field-of-view
sensor the simulator uses. The waypoints are the true shortest path's cells, so A* on a
robot's partial map does not wander.

It is a heuristic, not an optimum: a better searcher that knows the map could do better. What
it measures is how much of the gap between the prior-only planner and the known-target
reference is the unknown map and how much is the unknown target (``bench_search_bounds.py``
and ``bench_offline.py`` print it). It reads the ground truth, so it is never registered as a
planner.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
from scipy import ndimage, sparse

from comres.benchmark.known_target import shortest_path
from comres.benchmark.oracle import geodesic_steps
from comres.planners.base import CoordinationInput, Coordinator, Plan
from comres.sensing.sensor import observe
from comres.world.cells import UNKNOWN, Position
from comres.world.world import World

__all__ = ["KnownMapPlanner"]

_INF = np.iinfo(np.int32).max
#: The eight headings a move can leave a robot with, as (d_row, d_col).
_DIRS = ((0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1))


class KnownMapPlanner(Coordinator):
    """Greedy minimum-latency coverage of the target region on the known map.

    Parameters
    ----------
    world : World
        Ground truth.
    region : (H, W) ndarray of bool
        Cells the target may be on (the benchmark's sampling region).
    sensor_range, fov : float
        The team's sensor (cells, radians).
    stride : int
        Viewpoints are the reachable cells on a lattice of this spacing (plus the region's).
    horizon : int
        Moves planned ahead per robot and coordination step.
    path_spacing : int
        One path cell every this many moves becomes a waypoint.
    offsets : tuple of float
        Each is added to a viewpoint's moves in its score (unseen cells / (moves + offset));
        one greedy plan is made per offset and the one with the least expected time to see a
        region cell is kept (a small offset favours near views, a large one big ones).
    look_ahead : int
        A last waypoint this many cells straight on from each viewpoint (0: none). A robot
        counts a waypoint as reached from a neighbouring cell, so without it a robot often
        turns off before it faces the viewpoint's way.

    Raises
    ------
    ValueError
        When the region holds no reachable cell, or a parameter is out of range.
    """

    name = "known-map"

    def __init__(
        self,
        world: World,
        region: np.ndarray,
        *,
        sensor_range: float = 10.0,
        fov: float = math.pi / 3,
        stride: int = 2,
        horizon: int = 400,
        path_spacing: int = 5,
        offsets: tuple[float, ...] = (0.0, 2.0, 5.0, 10.0, 20.0),
        look_ahead: int = 3,
    ) -> None:
        super().__init__()
        region = np.asarray(region, bool)
        if region.shape != world.shape:
            raise ValueError(f"region has shape {region.shape}, the map {world.shape}")
        if stride < 1 or horizon < 1 or path_spacing < 1 or look_ahead < 0:
            raise ValueError("stride, horizon and path_spacing must be >= 1, look_ahead >= 0")
        if not offsets or min(offsets) < 0:
            raise ValueError(f"offsets must be a non-empty tuple of values >= 0, got {offsets}")
        cells = np.argwhere(region & world.reachable)
        if not len(cells):
            raise ValueError("the region holds no reachable cell")
        self.world = world
        self.horizon = int(horizon)
        self.path_spacing = int(path_spacing)
        self.offsets = tuple(float(x) for x in offsets)
        self.look_ahead = int(look_ahead)
        self._walls = ~world.free
        self._sensor = (float(sensor_range), float(fov))
        h, w = world.shape
        self._region_cells = cells
        self._index = np.full(h * w, -1, np.int64)  # flat cell -> region column
        self._index[cells[:, 0] * w + cells[:, 1]] = np.arange(len(cells))
        rows, cols = np.indices(world.shape)
        lattice = (rows % stride == 0) & (cols % stride == 0)
        # a cell farther than the sensor range from every region cell sees none of them
        reach = 2 * math.ceil(sensor_range) + 1
        near = ndimage.maximum_filter(region & world.reachable, size=reach)
        vps = np.argwhere(world.reachable & (lattice | region) & near)
        self._vps, self._vis = self._visibility(vps)
        self._dirs = np.array(_DIRS, np.int64)[self._vps[:, 2]]  # (V, 2) heading of each
        #: (R,) planned moves until each region cell is seen, of the first plan made
        self.first_plan_times: np.ndarray | None = None

    def _seen(self, cell: Position, heading: float) -> np.ndarray:
        """Region columns one look from ``cell`` with ``heading`` observes."""
        rng_, fov = self._sensor
        idx = self._index[observe(self._walls, cell, heading, sensor_range=rng_, fov=fov)]
        return idx[idx >= 0]

    def _visibility(self, vps: np.ndarray) -> tuple[np.ndarray, sparse.csr_matrix]:
        """Viewpoints with a free approach cell, as ``(cell, heading index)`` rows ``(V, 3)``,
        and their region coverage, a ``(V, R)`` 0/1 sparse matrix."""
        free = self.world.reachable
        h, w = free.shape
        keep: list[tuple[int, int, int]] = []
        rows: list[np.ndarray] = []
        for r, c in vps:
            for k, (dr, dc) in enumerate(_DIRS):
                ur, uc = r - dr, c - dc  # the cell a robot arrives from to face (dr, dc)
                if not (0 <= ur < h and 0 <= uc < w and free[ur, uc]):
                    continue
                seen = self._seen((int(r), int(c)), math.atan2(dr, dc))
                if seen.size:
                    keep.append((int(r), int(c), k))
                    rows.append(seen)
        n_reg = len(self._region_cells)
        if not keep:
            return np.zeros((0, 3), np.int64), sparse.csr_matrix((0, n_reg))
        indptr = np.cumsum([0] + [len(x) for x in rows])
        data = np.ones(indptr[-1], np.float64)
        vis = sparse.csr_matrix((data, np.concatenate(rows), indptr), shape=(len(keep), n_reg))
        return np.array(keep, np.int64), vis

    def _look_ahead(self, cell: Position, dr: int, dc: int, path: list[Position]) -> int:
        """Append the cell ``look_ahead`` cells straight on from the viewpoint to ``path`` when
        the straight line there is free; returns how many cells were appended (0 or 1)."""
        if self.look_ahead == 0:
            return 0
        h, w = self.world.shape
        for k in range(1, self.look_ahead + 1):
            r, c = cell[0] + k * dr, cell[1] + k * dc
            if not (0 <= r < h and 0 <= c < w and self.world.reachable[r, c]):
                return 0
        path.append((cell[0] + self.look_ahead * dr, cell[1] + self.look_ahead * dc))
        return 1

    def plan(self, inp: CoordinationInput) -> Plan:
        """Viewpoint sequences for every robot over the next ``horizon`` moves: the greedy
        plan, for each of ``offsets``, with the least expected time to see a region cell.

        A robot with nothing left to see gets no waypoints (the local rule takes it).
        """
        fields: dict[Position, np.ndarray] = {}  # the plans share their distance fields
        best = min((self._greedy(inp, off, fields) for off in self.offsets), key=lambda x: x[0])
        if self.first_plan_times is None:
            self.first_plan_times = best[2]
        cap = max(1, int(inp.c_max))
        return Plan(waypoints={i: v[:cap] for i, v in best[1].items()})

    def reset(
        self, *, n_robots: int, shape: tuple[int, int], rng: np.random.Generator | int | None
    ) -> None:
        """Start a new episode: the next plan is the first again."""
        super().reset(n_robots=n_robots, shape=shape, rng=rng)
        self.first_plan_times = None

    def planned_time(self, cell: Position) -> float | None:
        """Moves after the first plan at which that plan, followed exactly (the true shortest
        paths, every look with its planned heading, no other robot in the way), sees ``cell``;
        ``inf`` when it never does, None when ``cell`` is not a reachable region cell or no
        plan was made yet. A diagnostic: what the plan promises, against what the episode
        then takes."""
        if self.first_plan_times is None:
            return None
        k = int(self._index[int(cell[0]) * self.world.shape[1] + int(cell[1])])
        if k < 0:
            return None
        t = float(self.first_plan_times[k])
        return math.inf if t >= 2.0 * self.horizon else t

    def _greedy(
        self, inp: CoordinationInput, offset: float, fields: dict[Position, np.ndarray]
    ) -> tuple[float, dict[int, list[Position]], np.ndarray]:
        """One greedy plan, its expected latency (mean moves until a still-unknown region
        cell is seen; cells the plan never sees count twice the horizon) and the planned moves
        per region cell. ``fields`` caches the geodesic distance field from each cell a robot
        plans from."""
        g = inp.global_map
        rc = self._region_cells
        unseen = g[rc[:, 0], rc[:, 1]] == UNKNOWN
        left = unseen.astype(np.float64)
        when = np.full(len(rc), 2.0 * self.horizon)
        robots = sorted(inp.robots, key=lambda r: r.id)
        clock = {r.id: 0 for r in robots}
        where = {r.id: (int(r.position[0]), int(r.position[1])) for r in robots}
        wps: dict[int, list[Position]] = {r.id: [] for r in robots}
        active = {r.id for r in robots}
        vr, vc = self._vps[:, 0], self._vps[:, 1]
        dr, dc = self._dirs[:, 0], self._dirs[:, 1]
        while active and left.any():
            rid = min(active, key=lambda i: (clock[i], i))
            if where[rid] not in fields:
                fields[where[rid]] = geodesic_steps(self.world.free, [where[rid]])
            dist = fields[where[rid]]
            moves = dist[vr - dr, vc - dc].astype(np.float64) + 1.0
            gain = self._vis @ left
            score = np.where((moves < _INF) & (gain > 0), gain / (moves + offset), -1.0)
            j = int(np.argmax(score))
            if score[j] <= 0 or clock[rid] + moves[j] > self.horizon:
                active.discard(rid)
                continue
            goal = (int(vr[j] - dr[j]), int(vc[j] - dc[j]))
            # the true shortest path from the robot to the approach cell, then the viewpoint
            path = [*shortest_path(dist, goal)[::-1], goal, (int(vr[j]), int(vc[j]))]
            tail = 2 + self._look_ahead(path[-1], int(dr[j]), int(dc[j]), path)
            t = clock[rid]
            for a, b in itertools.pairwise(path):
                t += max(abs(b[0] - a[0]), abs(b[1] - a[1]))
                cols = self._seen(b, math.atan2(b[0] - a[0], b[1] - a[1]))
                cols = cols[left[cols] > 0]
                left[cols] = 0.0
                when[cols] = t
            step = self.path_spacing
            for p in (*path[step : len(path) - tail : step], *path[-tail:]):
                if not wps[rid] or wps[rid][-1] != p:
                    wps[rid].append(p)
            clock[rid] = t
            where[rid] = path[-1]
        latency = float(when[unseen].mean()) if unseen.any() else 0.0
        when[~unseen] = 0.0  # seen before the plan
        return latency, wps, when
