"""AEP + Dynamic Voronoi Cells (the paper's second baseline), registered as ``"aep-dvc"``.

AEP (Selin et al. 2019) picks the sampled free cell that maximises the utility
``s(x) = g(x) * exp(-lambda * c(x))`` of expected information gain ``g`` (unknown area visible in
the sensor's FoV, :mod:`comres.planners._aep_gain`) and travel cost ``c``. For several robots
the fused map is split into Dynamic Voronoi Cells (Cortés et al. 2004), recomputed at every
coordination step, and each robot samples only in its own cell. The structure and values follow
the paper authors' adaptation (aep-dvc-greedy.md §3-§4, preset ``"paper"``):

* DVC: geodesic, 8-connected unit steps through free and unknown cells, ties to the lower robot
  index, every robot owns its own cell, unreachable cells unowned (``voronoi="euclidean"``:
  straight-line distance, Cortés/Hu).
* Candidates: ``n_samples`` (80) distinct known-free cells of the robot's cell, drawn with a
  per-robot ``numpy`` generator spawned from the episode seed.
* Travel cost: 8-connected unit-step shortest path over known-free cells; candidates closer than
  ``min_cost`` (5) or unreachable are skipped; ``lambda`` = 0.08 per cell.
* Gain cache: every candidate with gain >= ``cache_threshold`` is kept (last ``cache_max`` = 200
  per robot); when no sampled candidate reaches ``g_zero`` the cache is re-scored on the current
  map inside the robot's cell.
* Fallbacks when the cell yields nothing: (1) the region cache; (2) optional
  (``global_cache_fallback``) the nearest cached node of any robot anywhere whose re-evaluated
  gain is >= ``g_zero``; (3) the nearest frontier representative (the shared local rule);
  (4) idle (empty list).
* One waypoint per robot per plan. Between coordination steps :meth:`AEPDVC.local_plan` picks a
  new AEP waypoint on the robot's **own** map inside the cell of the last coordination.

Deviations from the reference are listed in ``docs/baselines-aep-dvc.md``.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np

from comres.perception.frontiers import FrontierCluster
from comres.planners._aep_gain import GainKind, RayTable, gains, ray_table
from comres.planners._grid import GridGraph
from comres.planners.base import (
    CoordinationInput,
    Coordinator,
    LocalInput,
    Plan,
    PlanDiagnostics,
    RobotSpec,
    nearest_frontier_goal,
)
from comres.planners.registry import register
from comres.world.cells import FREE, OCCUPIED, Position

__all__ = ["AEPDVC", "Selection"]

VoronoiKind = Literal["geodesic", "euclidean"]
RecomputeKind = Literal["coordination", "every_plan"]


@dataclass(frozen=True, slots=True)
class Selection:
    """Outcome of one waypoint choice: the cell (or None) and which rule produced it.

    ``source`` is one of ``"aep"``, ``"cache"``, ``"global_cache"``, ``"frontier"``, ``"idle"``.
    """

    cell: Position | None
    source: str
    gain: float = 0.0


@register("aep-dvc")
class AEPDVC(Coordinator):
    """AEP sampled-candidate exploration restricted to Dynamic Voronoi Cells.

    Parameters
    ----------
    n_samples : int
        Candidates drawn per choice (reference wrapper: 80).
    lam : float
        Travel-cost weight lambda per cell (0.08).
    gain : {"reference", "area"}
        Gain estimator (see :mod:`comres.planners._aep_gain`).
    g_zero, cache_threshold : float, optional
        Minimum useful gain and cache threshold. Default: 5 and 10 for ``"reference"`` (out of
        a maximum of 20), ``0.25 * G_max`` and ``0.5 * G_max`` for ``"area"``.
    cache_max : int
        Cached nodes kept per robot (200).
    min_cost : float
        Candidates closer than this many steps are skipped (5).
    voronoi : {"geodesic", "euclidean"}
        Cell metric.
    global_cache_fallback : bool
        Enable fallback (2) (off by default, as the reference).
    frontier_fallback : bool
        Enable fallback (3) (on: the reference's robot falls back to its nearest frontier).
    recompute : {"coordination", "every_plan"}
        When cells are recomputed: at coordination steps only (reference), or also at every
        local plan, from the current positions on the robot's own map.
    count_in_region_only : bool
        Count only unknown cells inside the robot's own cell in the gain.
    """

    def __init__(
        self,
        *,
        n_samples: int = 80,
        lam: float = 0.08,
        gain: GainKind = "reference",
        g_zero: float | None = None,
        cache_threshold: float | None = None,
        cache_max: int = 200,
        min_cost: float = 5.0,
        voronoi: VoronoiKind = "geodesic",
        global_cache_fallback: bool = False,
        frontier_fallback: bool = True,
        recompute: RecomputeKind = "coordination",
        count_in_region_only: bool = False,
    ) -> None:
        super().__init__()
        if int(n_samples) != n_samples or n_samples < 1:
            raise ValueError(f"n_samples must be a positive integer, got {n_samples}")
        if not (lam >= 0 and math.isfinite(lam)):
            raise ValueError(f"lam must be a finite number >= 0, got {lam}")
        if gain not in ("reference", "area"):
            raise ValueError(f"gain must be 'reference' or 'area', got {gain!r}")
        if voronoi not in ("geodesic", "euclidean"):
            raise ValueError(f"voronoi must be 'geodesic' or 'euclidean', got {voronoi!r}")
        if recompute not in ("coordination", "every_plan"):
            raise ValueError(f"recompute must be 'coordination' or 'every_plan', got {recompute!r}")
        if int(cache_max) != cache_max or cache_max < 0:
            raise ValueError(f"cache_max must be an integer >= 0, got {cache_max}")
        if not min_cost >= 0:
            raise ValueError(f"min_cost must be >= 0, got {min_cost}")
        for label, val in (("g_zero", g_zero), ("cache_threshold", cache_threshold)):
            if val is not None and not (val >= 0 and math.isfinite(val)):
                raise ValueError(f"{label} must be a finite number >= 0, got {val}")
        self.n_samples = int(n_samples)
        self.lam = float(lam)
        self.gain_kind: GainKind = gain
        self._g_zero = g_zero
        self._cache_threshold = cache_threshold
        self.cache_max = int(cache_max)
        self.min_cost = float(min_cost)
        self.voronoi_kind: VoronoiKind = voronoi
        self.global_cache_fallback = bool(global_cache_fallback)
        self.frontier_fallback = bool(frontier_fallback)
        self.recompute: RecomputeKind = recompute
        self.count_in_region_only = bool(count_in_region_only)
        self._rngs: list[np.random.Generator] = []
        self._caches: list[np.ndarray] = []
        self._labels: np.ndarray | None = None

    # ------------------------------------------------------------------ episode state
    def reset(
        self, *, n_robots: int, shape: tuple[int, int], rng: np.random.Generator | int | None
    ) -> None:
        """Start an episode: per-robot generators spawned from ``rng``, empty caches."""
        super().reset(n_robots=n_robots, shape=shape, rng=rng)
        self._rngs = []
        self._caches = []
        self._labels = None
        self._ensure(n_robots)

    def _ensure(self, n: int) -> None:
        while len(self._rngs) < n:
            self._rngs.append(self.rng.spawn(1)[0])
            self._caches.append(np.zeros((0, 2), dtype=np.int64))

    def table(self, spec: RobotSpec) -> RayTable:
        """Ray table of a robot's sensor."""
        return ray_table(self.gain_kind, float(spec.sensor_range), float(spec.fov))

    def thresholds(self, spec: RobotSpec) -> tuple[float, float]:
        """``(g_zero, cache_threshold)`` for a robot's sensor."""
        if self.gain_kind == "reference":
            g0, gc = 5.0, 10.0
        else:
            g_max = self.table(spec).g_max
            g0, gc = 0.25 * g_max, 0.5 * g_max
        return (
            g0 if self._g_zero is None else self._g_zero,
            gc if self._cache_threshold is None else self._cache_threshold,
        )

    # ------------------------------------------------------------------ partition
    def partition(self, grid: np.ndarray, positions: list[Position]) -> np.ndarray:
        """Dynamic Voronoi cells of ``grid``: ``(H, W)`` owner index, -1 unowned."""
        if self.voronoi_kind == "geodesic":
            return GridGraph(grid != OCCUPIED).voronoi(positions)
        h, w = grid.shape
        rows, cols = np.mgrid[0:h, 0:w]
        pos = np.asarray(positions, dtype=np.int64)
        d2 = (rows[None] - pos[:, 0, None, None]) ** 2 + (cols[None] - pos[:, 1, None, None]) ** 2
        labels = np.argmin(d2, axis=0).astype(np.int64)
        labels[pos[:, 0], pos[:, 1]] = np.arange(len(positions))
        return labels

    # ------------------------------------------------------------------ coordination
    def plan(self, inp: CoordinationInput) -> Plan:
        """One AEP waypoint per robot inside its freshly computed Voronoi cell."""
        t0 = time.perf_counter()
        grid = inp.global_map
        n = len(inp.robots)
        if n == 0:
            return Plan(diagnostics=PlanDiagnostics(wall_seconds=time.perf_counter() - t0))
        self._ensure(max(n, max(r.id for r in inp.robots) + 1))
        positions = [r.position for r in inp.robots]
        labels = self.partition(grid, positions)
        ids = np.array([r.id for r in inp.robots], dtype=np.int64)
        self._labels = np.where(labels >= 0, ids[labels], -1)  # by robot id, for local_plan
        travel = GridGraph(grid == FREE).distances(positions)
        diag = PlanDiagnostics()
        waypoints: dict[int, list[Position]] = {}
        for k, robot in enumerate(inp.robots):
            region_all = labels == k
            g0, _ = self.thresholds(robot.spec)
            self._clean_cache(robot.id, grid, region_all, robot.spec, g0)
            sel = self._choose(
                robot.id, robot.spec, grid, region_all, region_all & (grid == FREE), travel[k]
            )
            sel = self._fallback(
                sel, robot.id, robot.spec, grid, travel[k], lambda: inp.frontiers, positions[k]
            )
            if sel.source not in ("aep", "cache"):
                diag.fallbacks += 1
                diag.notes.append(f"robot {robot.id}: {sel.source}")
            waypoints[robot.id] = [] if sel.cell is None else [sel.cell]
        diag.wall_seconds = time.perf_counter() - t0
        return Plan(waypoints=waypoints, diagnostics=diag)

    def local_plan(self, inp: LocalInput) -> list[Position]:
        """A new AEP waypoint on the robot's own map, inside its cell of the last coordination.

        With no cell yet, or no known-free cell of the own map inside it, the whole map is the
        region (reference behaviour).
        """
        robot = inp.robot
        self._ensure(robot.id + 1)
        grid = inp.own_map
        free = grid == FREE
        region_all: np.ndarray | None = None
        labels = self._labels
        if self.recompute == "every_plan" and robot.id <= len(inp.others):
            # ``others`` lists the other robots in id order; put this robot back at its index.
            seeds = list(inp.others)
            seeds.insert(robot.id, robot.position)
            labels = self.partition(grid, seeds)
        if labels is not None and labels.shape == grid.shape:
            region_all = labels == robot.id
            region_free = region_all & free
            if not region_free.any():
                region_all = None
        if region_all is None:
            region_all = grid != OCCUPIED
            region_free = free
        travel = GridGraph(free).distances([robot.position])[0]
        sel = self._choose(robot.id, robot.spec, grid, region_all, region_free, travel)
        sel = self._fallback(
            sel, robot.id, robot.spec, grid, travel, lambda: inp.frontiers, robot.position
        )
        return [] if sel.cell is None else [sel.cell]

    # ------------------------------------------------------------------ selection
    def _mask(self, region_all: np.ndarray) -> np.ndarray | None:
        return region_all if self.count_in_region_only else None

    def _clean_cache(
        self, rid: int, grid: np.ndarray, region_all: np.ndarray, spec: RobotSpec, g0: float
    ) -> None:
        cache = self._caches[rid]
        if cache.shape[0] == 0:
            return
        inside = region_all[cache[:, 0], cache[:, 1]]
        cache = cache[inside]
        g = gains(grid, cache, self.table(spec), self._mask(region_all))
        self._caches[rid] = cache[g >= g0]

    def _choose(
        self,
        rid: int,
        spec: RobotSpec,
        grid: np.ndarray,
        region_all: np.ndarray,
        region_free: np.ndarray,
        travel: np.ndarray,
    ) -> Selection:
        """AEP choice in the region, then the region-cache rescoring (fallback 1)."""
        table = self.table(spec)
        g0, gc = self.thresholds(spec)
        pool = np.flatnonzero(region_free)
        best_gain = -math.inf
        best: Position | None = None
        if pool.size:
            k = min(self.n_samples, int(pool.size))
            pick = self._rngs[rid].choice(pool, size=k, replace=False)
            cells = np.stack(np.unravel_index(pick, grid.shape), axis=1).astype(np.int64)
            g = gains(grid, cells, table, self._mask(region_all))
            if self.cache_max:
                cache = np.concatenate([self._caches[rid], cells[g >= gc]])
                self._caches[rid] = cache[-self.cache_max :]
            c = travel[cells[:, 0], cells[:, 1]]
            valid = np.isfinite(c) & (c >= self.min_cost)
            if valid.any():
                s = np.where(valid, g * np.exp(-self.lam * np.where(valid, c, 0.0)), -np.inf)
                b = int(np.argmax(s))  # first maximum: the reference's strict ">" scan
                best_gain = float(g[b])
                best = (int(cells[b, 0]), int(cells[b, 1]))
                if best_gain >= g0:
                    return Selection(best, "aep", best_gain)
        # Fallback (1): re-score the cache on the current map inside the region.
        cache = self._caches[rid]
        if cache.shape[0]:
            cache = cache[region_all[cache[:, 0], cache[:, 1]]]
            g = gains(grid, cache, table, self._mask(region_all))
            c = travel[cache[:, 0], cache[:, 1]]
            keep = (g >= g0) & np.isfinite(c) & (c >= self.min_cost)
            cache, g, c = cache[keep], g[keep], c[keep]
            order = np.argsort(-(g * np.exp(-self.lam * c)), kind="stable")[: self.cache_max]
            cache, g = cache[order], g[order]
            self._caches[rid] = cache
            if cache.shape[0] and g[0] > best_gain:
                return Selection((int(cache[0, 0]), int(cache[0, 1])), "cache", float(g[0]))
        return Selection(None, "none", best_gain)

    def _fallback(
        self,
        sel: Selection,
        rid: int,
        spec: RobotSpec,
        grid: np.ndarray,
        travel: np.ndarray,
        frontiers: Callable[[], tuple[FrontierCluster, ...]],
        here: Position,
    ) -> Selection:
        """Fallbacks (2) global cache, (3) nearest frontier, (4) idle."""
        if sel.cell is not None:
            return sel
        if self.global_cache_fallback:
            pts = [c for c in self._caches if c.shape[0]]
            if pts:
                allc = np.unique(np.concatenate(pts), axis=0)
                g0, _ = self.thresholds(spec)
                g = gains(grid, allc, self.table(spec))
                c = travel[allc[:, 0], allc[:, 1]]
                ok = (g >= g0) & np.isfinite(c)
                if ok.any():
                    b = int(np.argmin(np.where(ok, c, np.inf)))
                    return Selection(
                        (int(allc[b, 0]), int(allc[b, 1])), "global_cache", float(g[b])
                    )
        clusters = frontiers() if self.frontier_fallback else ()
        if clusters:  # computed only when needed: frontier extraction is the costly part
            goal = nearest_frontier_goal(clusters, (int(here[0]), int(here[1])))
            if goal is not None:
                return Selection(goal, "frontier")
        return Selection(None, "idle")
