"""Coordinated greedy exploration with utility discounting (Burgard et al. 2005), ``"burgard"``.

Algorithm 1 of Burgard, Moors, Stachniss and Schneider, "Coordinated multi-robot exploration"
(IEEE T-RO 21(3), 2005), on the ternary grid (aep-dvc-greedy.md §5):

* Targets: frontier cells (every k-th when there are more than ``max_targets``), or the
  frontier cluster representatives with ``targets="clusters"``.
* Cost ``V[i, t]``: shortest path from robot ``i`` over free and unknown cells, a step costing
  its geometric length (1 or sqrt 2) times ``1 + k_unknown * P(occ)`` of the entered cell, with
  ``P(occ)`` = 0 for free and 0.5 for unknown (k_unknown = 2: unknown steps cost double, as in
  the navigator). ``V`` is divided by its largest finite value so it is on the utility's
  [0, 1] scale (the literal ``sqrt(d) * P(occ)`` is 0 on free cells and would reduce the method
  to nearest-frontier).
* Utility: every target starts at ``U = 1``; repeatedly the pair (robot without a target,
  target) maximising ``U[t] - beta * V[i, t]`` is assigned and every target ``t'`` loses
  ``P(|t - t'|) = 1 - |t - t'| / max_range`` (0 beyond ``max_range`` = the sensor range).
* Local rule (``replan="robot"``): a robot whose queue ran empty is reassigned alone, on its own
  map, with the utilities discounted by the other robots' current targets.

With fewer targets than robots several robots can get the same target (faithful; noted in the
diagnostics).
"""

from __future__ import annotations

import math
import time
from typing import Literal

import numpy as np

from comres.perception.frontiers import FrontierCluster, frontier_mask
from comres.planners._grid import GridGraph
from comres.planners.base import (
    REACHED_DISTANCE,
    CoordinationInput,
    Coordinator,
    LocalInput,
    Plan,
    PlanDiagnostics,
)
from comres.planners.registry import register
from comres.world.cells import OCCUPIED, UNKNOWN, Position

__all__ = ["REACHED", "Burgard", "discount", "greedy_assignment"]

#: A waypoint closer than this (Euclidean, cells) counts as reached in the simulator.
REACHED = REACHED_DISTANCE  # the simulator's reached test


def discount(targets: np.ndarray, chosen: np.ndarray, max_range: float) -> np.ndarray:
    """Utility loss ``P(|t - chosen|)`` of every target, ``(T,)``, linear in the distance."""
    d = np.linalg.norm(targets.astype(np.float64) - chosen.astype(np.float64), axis=1)
    out: np.ndarray = np.where(d < max_range, 1.0 - d / max_range, 0.0)
    return out


def greedy_assignment(
    cost: np.ndarray,
    targets: np.ndarray,
    *,
    beta: float,
    max_range: float,
    utility: np.ndarray | None = None,
    robots: list[int] | None = None,
) -> dict[int, int]:
    """Burgard's Algorithm 1.

    Parameters
    ----------
    cost : (R, T) ndarray of float
        Normalised travel cost, ``inf`` where a target is unreachable for a robot.
    targets : (T, 2) ndarray
        Target cells (for the discount).
    beta : float
        Weight of cost against utility.
    max_range : float
        Discount radius (cells).
    utility : (T,) ndarray, optional
        Starting utilities (default 1).
    robots : list of int, optional
        Rows to assign (default all).

    Returns
    -------
    dict
        Row -> target index, for every row that can reach some target.
    """
    n_rows, n_t = cost.shape
    u = np.ones(n_t) if utility is None else utility.astype(np.float64).copy()
    todo = list(range(n_rows)) if robots is None else list(robots)
    out: dict[int, int] = {}
    while todo and n_t:
        sub = u[None, :] - beta * cost[todo]
        sub = np.where(np.isfinite(cost[todo]), sub, -np.inf)
        flat = int(np.argmax(sub))
        k, t = divmod(flat, n_t)
        if not np.isfinite(sub[k, t]):
            break
        out[todo[k]] = t
        u -= discount(targets, targets[t], max_range)
        del todo[k]
    return out


@register("burgard")
class Burgard(Coordinator):
    """Coordinated greedy frontier assignment with utility discounting.

    Parameters
    ----------
    beta : float
        Cost weight (1).
    k_unknown : float
        Extra cost factor of unknown cells: a step into an unknown cell costs ``1 + k * 0.5``.
    targets : {"cells", "clusters"}
        Frontier cells (paper) or cluster representatives.
    max_targets : int
        Frontier cells are subsampled (every k-th, row-major) above this many.
    max_range : float, optional
        Discount radius; default the largest sensor range of the team.
    margin : int
        Cost paths may leave the bounding box of the known cells by at most this many cells
        (a speed-up; the unknown far outside the known area never offers a shorter path in
        practice).
    """

    def __init__(
        self,
        *,
        beta: float = 1.0,
        k_unknown: float = 2.0,
        targets: Literal["cells", "clusters"] = "cells",
        max_targets: int = 400,
        max_range: float | None = None,
        margin: int = 10,
    ) -> None:
        super().__init__()
        if not (beta >= 0 and math.isfinite(beta)):
            raise ValueError(f"beta must be a finite number >= 0, got {beta}")
        if not (k_unknown >= 0 and math.isfinite(k_unknown)):
            raise ValueError(f"k_unknown must be a finite number >= 0, got {k_unknown}")
        if targets not in ("cells", "clusters"):
            raise ValueError(f"targets must be 'cells' or 'clusters', got {targets!r}")
        if int(max_targets) != max_targets or max_targets < 1:
            raise ValueError(f"max_targets must be a positive integer, got {max_targets}")
        if max_range is not None and not max_range > 0:
            raise ValueError(f"max_range must be positive, got {max_range}")
        self.beta = float(beta)
        self.k_unknown = float(k_unknown)
        self.targets = targets
        self.max_targets = int(max_targets)
        if int(margin) != margin or margin < 0:
            raise ValueError(f"margin must be an integer >= 0, got {margin}")
        self.max_range = max_range
        self.margin = int(margin)
        self._current: dict[int, Position] = {}
        self._banned: set[Position] = set()

    def reset(
        self, *, n_robots: int, shape: tuple[int, int], rng: np.random.Generator | int | None
    ) -> None:
        """Start an episode (forget the current targets)."""
        super().reset(n_robots=n_robots, shape=shape, rng=rng)
        self._current = {}
        self._banned = set()

    def _targets(self, grid: np.ndarray, clusters: tuple[FrontierCluster, ...]) -> np.ndarray:
        if self.targets == "clusters":
            cells = np.array([c.representative for c in clusters], dtype=np.int64).reshape(-1, 2)
        else:
            cells = np.argwhere(frontier_mask(grid))
        if self._banned and cells.size:
            ban = np.array(sorted(self._banned), dtype=np.int64)
            w = grid.shape[1]
            cells = cells[~np.isin(cells[:, 0] * w + cells[:, 1], ban[:, 0] * w + ban[:, 1])]
        if self.targets == "clusters":
            return cells
        if cells.shape[0] > self.max_targets:
            cells = cells[:: math.ceil(cells.shape[0] / self.max_targets)]
        return cells.astype(np.int64)

    def _costs(self, grid: np.ndarray, sources: list[Position], targets: np.ndarray) -> np.ndarray:
        entry = np.where(grid == UNKNOWN, 1.0 + 0.5 * self.k_unknown, 1.0)
        passable = grid != OCCUPIED
        known = np.argwhere(grid != UNKNOWN)
        if known.size:  # paths may leave the known area by at most ``margin`` cells
            m = self.margin
            lo = np.maximum(known.min(axis=0) - m, 0)
            hi = known.max(axis=0) + m + 1
            box = np.zeros_like(passable)
            box[lo[0] : hi[0], lo[1] : hi[1]] = True
            passable &= box
        graph = GridGraph(passable, entry_cost=entry, diagonal=math.sqrt(2.0))
        d = graph.distances(sources)
        out: np.ndarray = d[:, targets[:, 0], targets[:, 1]]
        # A target the robot already "reaches" (Euclidean < 1.5, the simulator's test) would be
        # consumed without a move or a new observation: skip it.
        src = np.asarray(sources, dtype=np.float64).reshape(-1, 2)
        near = np.linalg.norm(src[:, None] - targets[None].astype(np.float64), axis=2) < REACHED
        out[near] = np.inf
        return out

    @staticmethod
    def _normalise(v: np.ndarray) -> np.ndarray:
        finite = np.isfinite(v)
        top = float(v[finite].max()) if finite.any() else 0.0
        return v / top if top > 0 else v

    def _range(self, specs_range: list[float]) -> float:
        return self.max_range if self.max_range is not None else max(specs_range)

    def plan(self, inp: CoordinationInput) -> Plan:
        """Assign every robot one frontier target on the fused map."""
        t0 = time.perf_counter()
        diag = PlanDiagnostics()
        grid = inp.global_map
        targets = self._targets(grid, inp.frontiers)
        waypoints: dict[int, list[Position]] = {}
        if targets.shape[0] and inp.robots:
            v = self._normalise(self._costs(grid, [r.position for r in inp.robots], targets))
            rng_ = self._range([r.spec.sensor_range for r in inp.robots])
            got = greedy_assignment(v, targets, beta=self.beta, max_range=rng_)
            for k, t in got.items():
                rid = inp.robots[k].id
                cell = (int(targets[t, 0]), int(targets[t, 1]))
                waypoints[rid] = [cell]
                self._current[rid] = cell
            if len(set(got.values())) < len(got):
                diag.notes.append("several robots share a target (fewer targets than robots)")
        diag.wall_seconds = time.perf_counter() - t0
        return Plan(waypoints=waypoints, diagnostics=diag)

    def local_plan(self, inp: LocalInput) -> list[Position]:
        """Reassign only this robot on its own map, discounting the others' current targets."""
        grid = inp.own_map
        rid = inp.robot.id
        prev = self._current.pop(rid, None)
        if (
            prev is not None
            and math.dist(prev, inp.robot.position) < REACHED
            and bool(frontier_mask(grid)[prev])
        ):
            # Reached, yet still a frontier: its unknown neighbour is out of the robot's sight
            # from where it stopped. Yamauchi marks such targets inaccessible; so do we.
            self._banned.add((int(prev[0]), int(prev[1])))
        targets = self._targets(grid, inp.frontiers)
        if targets.shape[0] == 0:
            return []
        v = self._normalise(self._costs(grid, [inp.robot.position], targets))
        rng_ = self._range([inp.robot.spec.sensor_range])
        u = np.ones(targets.shape[0])
        for other, cell in self._current.items():
            if other != rid:
                u -= discount(targets, np.asarray(cell), rng_)
        got = greedy_assignment(v, targets, beta=self.beta, max_range=rng_, utility=u)
        if 0 not in got:
            return []
        cell = (int(targets[got[0], 0]), int(targets[got[0], 1]))
        self._current[rid] = cell
        return [cell]
