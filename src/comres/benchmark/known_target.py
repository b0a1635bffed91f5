"""An in-simulator reference for search: a team that knows the map and the target.

The oracle bound (:mod:`comres.benchmark.oracle`) is the shortest path to a viewpoint of the
target with the best heading. No robot in the simulator can reach it exactly: it moves by A* on
its own partial map, looks through a field of view, and keeps its distance from teammates.
:class:`KnownTargetPlanner` is what a planner that *knew* where the target was would do in
the same simulator: at every coordination step the robot nearest a viewpoint (geodesic, on the
ground truth) is given the true shortest path there as waypoints, then the target itself (so
that it faces it); the other robots get no waypoints and follow the local backup rule.

It reads the ground truth, so it is never registered as a planner. What it measures is the
cost of the simulator itself: a search policy that only has a prior cannot be expected to do
better on average (``benchmarks/bench_search_bounds.py`` prints both figures).
"""

from __future__ import annotations

import numpy as np
import tcod.path

from comres.benchmark.oracle import geodesic_steps, target_visibility_mask
from comres.planners.base import CoordinationInput, Coordinator, Plan
from comres.world.cells import Position
from comres.world.world import World

__all__ = ["KnownTargetPlanner", "shortest_path"]

_INF = np.iinfo(np.int32).max


def shortest_path(dist: np.ndarray, start: Position) -> list[Position]:
    """Descend a geodesic distance field from ``start`` to a cell at distance 0
    (``tcod.path.hillclimb2d``, 8-connected).

    Parameters
    ----------
    dist : (H, W) ndarray of int32
        Moves to the goal set (:func:`~comres.benchmark.oracle.geodesic_steps`).
    start : (row, col)

    Returns
    -------
    list of (row, col)
        The cells after ``start``, the last one in the goal set; ``[]`` when ``start`` is in
        it.

    Raises
    ------
    ValueError
        When the goal set cannot be reached from ``start``.
    """
    cur = (int(start[0]), int(start[1]))
    if dist[cur] == _INF:
        raise ValueError(f"no path from {cur} to the goal set")
    path = tcod.path.hillclimb2d(dist, cur, True, True)
    return [(int(r), int(c)) for r, c in path[1:]]


class KnownTargetPlanner(Coordinator):
    """The nearest robot follows the true shortest path to a viewpoint of the target.

    Parameters
    ----------
    world : World
        Ground truth.
    target : (row, col)
    sensor_range : float
        Detection range in cells (the team's).
    n_waypoints : int
        Path cells handed to the robot per plan, evenly spaced and ending on the viewpoint;
        the target itself follows them (so that the robot faces it).

    Raises
    ------
    ValueError
        When no reachable cell sees the target, or ``n_waypoints < 1``.
    """

    name = "known-target"

    def __init__(
        self, world: World, target: Position, sensor_range: float = 10.0, n_waypoints: int = 6
    ) -> None:
        super().__init__()
        if n_waypoints < 1:
            raise ValueError(f"n_waypoints must be >= 1, got {n_waypoints}")
        vis = target_visibility_mask(world, target, sensor_range) & world.reachable
        if not vis.any():
            raise ValueError(f"target {target} cannot be seen from any reachable cell")
        self.target = (int(target[0]), int(target[1]))
        self.n_waypoints = int(n_waypoints)
        self._dist = geodesic_steps(world.free, [(int(r), int(c)) for r, c in np.argwhere(vis)])

    def plan(self, inp: CoordinationInput) -> Plan:
        """Waypoints along the nearest robot's path, then the target; nothing for the others.

        A team that cannot reach any viewpoint gets an empty plan (the local rule for all).
        """
        best = min(inp.robots, key=lambda r: (int(self._dist[r.position]), r.id))
        if self._dist[best.position] == _INF:
            return Plan()
        path = shortest_path(self._dist, best.position)
        n = len(path)
        k = min(self.n_waypoints, n)
        wps = [*(path[(i + 1) * n // k - 1] for i in range(k)), self.target]
        return Plan(waypoints={r.id: (wps if r.id == best.id else []) for r in inp.robots})
