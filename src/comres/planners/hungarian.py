"""Recursive Hungarian assignment of frontier clusters, registered as ``"hungarian"``.

The reference code's ``hungarian_strategy.py`` (reference-code.md §7, aep-dvc-greedy.md §7):
at every coordination step the fused map's frontier clusters are assigned to robots by repeated
``scipy.optimize.linear_sum_assignment`` on the still-unassigned clusters (each round gives every
robot at most one cluster, so every cluster ends with some robot, about F/R each); each robot
then visits its clusters' representatives in a short open-path order from its position.

Options
-------
costs : {"euclidean", "geodesic"}
    Robot-to-cluster and cluster-to-cluster cost: straight-line distance (reference) or
    8-connected shortest path (diagonal sqrt 2) over free and unknown cells of the fused map.
ordering : {"two_opt", "reference"}
    ``"two_opt"`` (default): nearest neighbour from the robot, then standard open-path 2-opt
    with the robot as the fixed start (the first visited cluster may change). ``"reference"``:
    the reference's non-standard 2-opt, which compares the wrong edges and never changes the
    first cluster (kept for reproduction only).

Off coordination steps robots finish their lists, then use the shared local rule.
"""

from __future__ import annotations

import math
import time
from typing import Literal

import numpy as np
from scipy.optimize import linear_sum_assignment

from comres.planners._grid import GridGraph
from comres.planners.base import CoordinationInput, Coordinator, Plan, PlanDiagnostics
from comres.planners.registry import register
from comres.world.cells import OCCUPIED, Position

__all__ = ["Hungarian", "recursive_assignment", "reference_two_opt", "two_opt_open"]

_BIG = 1e9


def recursive_assignment(cost: np.ndarray) -> list[list[int]]:
    """Assign every column to a row by repeated minimum-cost matchings.

    Parameters
    ----------
    cost : (R, F) ndarray of float
        Row = robot, column = cluster; ``inf`` entries are replaced by a large finite cost.

    Returns
    -------
    list of list of int
        Per row the columns it received, in the order of the rounds.
    """
    if cost.ndim != 2:
        raise ValueError(f"cost must be a 2-D matrix, got shape {cost.shape}")
    n_rows, n_cols = cost.shape
    out: list[list[int]] = [[] for _ in range(n_rows)]
    if n_rows == 0:
        return out
    c = np.where(np.isfinite(cost), cost, _BIG)
    left = np.arange(n_cols)
    while left.size:
        rows, cols = linear_sum_assignment(c[:, left])
        for r, k in zip(rows, cols, strict=True):
            out[int(r)].append(int(left[k]))
        left = np.delete(left, cols)
    return out


def _nearest_neighbour(d: np.ndarray) -> list[int]:
    """Greedy order over nodes 1..n of the ``(n+1, n+1)`` matrix ``d``, starting at node 0."""
    n = d.shape[0] - 1
    order: list[int] = []
    todo = set(range(1, n + 1))
    here = 0
    while todo:
        nxt = min(todo, key=lambda j: (d[here, j], j))
        order.append(nxt)
        todo.remove(nxt)
        here = nxt
    return order


def two_opt_open(d: np.ndarray, order: list[int], *, max_passes: int = 1000) -> list[int]:
    """Standard 2-opt of an open path that starts at the fixed node 0 and ends anywhere.

    Reversing ``route[i+1..j]`` of ``route = [0] + order`` replaces edges ``(i, i+1)`` and
    ``(j, j+1)`` by ``(i, j)`` and ``(i+1, j+1)``; the edge after the last node does not
    exist. First improvement, restart, at most ``max_passes`` improvements.
    """
    route = [0, *order]
    n = len(route)
    for _ in range(max_passes):
        improved = False
        for i in range(n - 2):
            for j in range(i + 2, n):
                a, b, c = route[i], route[i + 1], route[j]
                old = d[a, b]
                new = d[a, c]
                if j + 1 < n:
                    e = route[j + 1]
                    old += d[c, e]
                    new += d[b, e]
                if new < old - 1e-9:
                    route[i + 1 : j + 1] = route[i + 1 : j + 1][::-1]
                    improved = True
                    break
            if improved:
                break
        if not improved:
            break
    return route[1:]


def reference_two_opt(d: np.ndarray, order: list[int], *, max_passes: int = 1000) -> list[int]:
    """The reference code's 2-opt over the visiting order only (robot not part of the route).

    For ``i`` in ``0..n-2``, ``j`` in ``i+2..n-1``: reverse ``r[i+1..j]`` when
    ``d(r_i, r_j) + d(r_{i+1}, r_{j-1}) < d(r_i, r_{i+1}) + d(r_{j-1}, r_j)``. These are not the
    edges a reversal changes; kept only to reproduce the reference.
    """
    route = list(order)
    n = len(route)
    for _ in range(max_passes):
        improved = False
        for i in range(n - 1):
            for j in range(i + 2, n):
                ri, ri1, rj, rj1 = route[i], route[i + 1], route[j], route[j - 1]
                mid = 0.0 if i + 1 == j else d[ri1, rj1]
                if d[ri, rj] + mid < d[ri, ri1] + d[rj1, rj]:
                    route[i + 1 : j + 1] = route[i + 1 : j + 1][::-1]
                    improved = True
                    break
            if improved:
                break
        if not improved:
            break
    return route


@register("hungarian")
class Hungarian(Coordinator):
    """Recursive Hungarian assignment of frontier clusters with open-path ordering."""

    def __init__(
        self,
        *,
        costs: Literal["euclidean", "geodesic"] = "euclidean",
        ordering: Literal["two_opt", "reference"] = "two_opt",
    ) -> None:
        super().__init__()
        if costs not in ("euclidean", "geodesic"):
            raise ValueError(f"costs must be 'euclidean' or 'geodesic', got {costs!r}")
        if ordering not in ("two_opt", "reference"):
            raise ValueError(f"ordering must be 'two_opt' or 'reference', got {ordering!r}")
        self.costs = costs
        self.ordering = ordering

    def _cost_matrices(
        self, grid: np.ndarray, robots: list[Position], reps: list[Position]
    ) -> tuple[np.ndarray, np.ndarray]:
        """Robot-to-rep ``(R, F)`` and rep-to-rep ``(F, F)`` costs."""
        r = np.asarray(robots, dtype=np.float64).reshape(-1, 2)
        f = np.asarray(reps, dtype=np.float64).reshape(-1, 2)
        if self.costs == "euclidean":
            rf = np.linalg.norm(r[:, None] - f[None], axis=2)
            ff = np.linalg.norm(f[:, None] - f[None], axis=2)
            return rf, ff
        graph = GridGraph(grid != OCCUPIED, diagonal=math.sqrt(2.0))
        fi = np.asarray(reps, dtype=np.int64)
        d = graph.distances(list(robots) + list(reps))
        at = d[:, fi[:, 0], fi[:, 1]]
        ff = at[len(robots) :]
        ff = np.minimum(ff, ff.T)
        return at[: len(robots)], ff

    def plan(self, inp: CoordinationInput) -> Plan:
        """Assign every frontier cluster to a robot and order each robot's clusters."""
        t0 = time.perf_counter()
        clusters = inp.frontiers
        diag = PlanDiagnostics()
        if not clusters or not inp.robots:
            diag.wall_seconds = time.perf_counter() - t0
            return Plan(diagnostics=diag)
        reps = [c.representative for c in clusters]
        robots = [r.position for r in inp.robots]
        rf, ff = self._cost_matrices(inp.global_map, robots, reps)
        groups = recursive_assignment(rf)
        waypoints: dict[int, list[Position]] = {}
        for k, robot in enumerate(inp.robots):
            mine = groups[k]
            if not mine:
                continue
            # Node 0 = the robot, nodes 1..n = its clusters.
            n = len(mine)
            d = np.zeros((n + 1, n + 1))
            d[0, 1:] = rf[k, mine]
            d[1:, 0] = rf[k, mine]
            d[1:, 1:] = ff[np.ix_(mine, mine)]
            d = np.where(np.isfinite(d), d, _BIG)
            order = _nearest_neighbour(d)
            if self.ordering == "two_opt":
                order = two_opt_open(d, order)
            else:
                order = reference_two_opt(d, order)
            waypoints[robot.id] = [reps[mine[j - 1]] for j in order]
        diag.wall_seconds = time.perf_counter() - t0
        return Plan(waypoints=waypoints, diagnostics=diag)
