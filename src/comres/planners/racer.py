"""RACER baseline (Zhou et al., T-RO 2023) on the 2-D grid: HGrid + pairwise CVRP + frontier ATSP.

A synchronous, deterministic adaptation of RACER's code (``SYSU-STAR/RACER``), as described in
``docs/baselines-racer.md``. At every coordination step (fused map):

1. update the two-level HGrid (:mod:`comres.planners.racer_hgrid`): counts, splits, relevance;
   split parents in a robot's list are replaced in place by their relevant children, irrelevant
   cells leave every list; at the first call robot 0 owns every relevant cell (RACER);
2. pair rounds: every unordered robot pair once, by the circle method; each pair re-solves a
   two-vehicle open CVRP over the union of both cell lists plus the *missed* cells (relevant, in
   no list), demand = counted unknown cells, capacity = ``capacity_ratio`` of the pair's demand
   (:mod:`comres.planners.racer_routing`); RACER's acceptance rule keeps the old split unless the
   new one is no longer;
3. every robot whose frontier-driving cells changed (or whose queue is empty) is planned: the
   frontier clusters whose representatives lie in its first ``k = 3`` cells (preset
   ``"paper"``, default) or in its first coarse cell after re-optimising its cell order by an
   open ATSP (preset ``"racer"``, RACER's code) are ordered by an open ATSP that ends at the
   next cell, and the ordered representatives become its waypoints.

Between coordination steps :meth:`RacerCoordinator.local_plan` repeats step 3 for a robot whose
queue ran empty, on that robot's own map, following its CVRP-assigned cell list. All solver limits
are counts (no clocks), inputs are canonical (robots ascending, cells and clusters by id), and no
randomness is used, so the same scenario gives the same episode on any machine.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import ortools

from comres.planners.base import (
    REACHED_DISTANCE,
    CoordinationInput,
    Coordinator,
    LocalInput,
    Plan,
    PlanDiagnostics,
    nearest_frontier_waypoint,
)
from comres.planners.racer_hgrid import (
    CellStats,
    HGrid,
    pairwise_steps,
    pairwise_steps_tcod,
)
from comres.planners.racer_routing import (
    greedy_open_path,
    greedy_pair_split,
    round_robin_pairs,
    search_parameters,
    solve_open_path,
    solve_pair_cvrp,
)
from comres.planners.registry import register
from comres.world.cells import Position

_ORTOOLS_VERSION = getattr(ortools, "__version__", "unknown")

#: Euclidean distance (cells) within which a waypoint counts as reached (simulator value).

__all__ = ["PRESETS", "RacerCoordinator", "round_robin_pairs"]

#: preset name -> (k_cells, reorder_each_cycle); ``k_cells=None`` = first coarse cell
PRESETS: dict[str, tuple[int | None, bool]] = {"racer": (None, True), "paper": (3, False)}


def _viewpoints(clusters: Any, here: Position) -> list[Position]:
    """One goal cell per frontier cluster, none within the reached distance of ``here``.

    The representative, or when it lies within :data:`REACHED_DISTANCE` (going there would not
    move the robot, and a robot that stands still never turns to see) the member cell farthest
    from ``here`` that is not. Clusters without such a cell are left out.
    """
    out: list[Position] = []
    lim = REACHED_DISTANCE**2
    for c in clusters:
        rep = (int(c.representative[0]), int(c.representative[1]))
        if (rep[0] - here[0]) ** 2 + (rep[1] - here[1]) ** 2 >= lim:
            out.append(rep)
            continue
        d2 = ((c.cells - np.asarray(here)) ** 2).sum(axis=1)
        k = int(np.argmax(d2))
        if d2[k] >= lim:
            out.append((int(c.cells[k, 0]), int(c.cells[k, 1])))
    return out


@dataclass
class _Table:
    """Geodesic step counts between a fixed set of points of one map."""

    index: dict[Position, int]
    dist: np.ndarray

    def d(self, a: Position, b: Position) -> int:
        return int(self.dist[self.index[a], self.index[b]])


@register("racer")
class RacerCoordinator(Coordinator):
    """RACER: HGrid decomposition, pairwise CVRP allocation, ATSP over frontier clusters.

    Parameters
    ----------
    preset : {"paper", "racer"}
        ``"paper"`` (default; the COMRES paper's description and the reference code): frontiers
        of the first ``k = 3`` cells of the CVRP order, no re-ordering between coordinations.
        ``"racer"`` (RACER's code): frontiers of the first coarse cell, cell order re-optimised
        by an open ATSP at every plan.
    cell_size : int
        Level-1 cell side in cells (10 = sensor range; RACER's ratio is about 1.1).
    k_cells : int, optional
        Override the preset's number of frontier cells (``None`` = the preset's: 3 cells of
        the CVRP order for ``"paper"``, the first coarse cell for ``"racer"``).
    reorder_each_cycle : bool, optional
        Override the preset's re-ordering.
    capacity_ratio : float
        Per-vehicle capacity as a share of the pair's demand (RACER 0.75).
    consistency_bonus : int, optional
        Bonus (steps) on keeping first/second cells; default ``cell_size`` (RACER −5 m at 5 m).
    metaheuristic : {"greedy_descent", "guided_local_search"}
    solution_limit : int
        OR-Tools solution cap (deterministic; no time limit is ever set).
    queue : {"tour", "first"}
        Waypoints = the whole frontier tour, or only its first stop.
    unknown_depth : int
        Count unknown cells within this BFS depth of a frontier (negative: all unknown).
    min_free_frac, min_unknown_frac : float
        Split and relevance thresholds (see :class:`~comres.planners.racer_hgrid.HGrid`).
    acceptance_bias : bool
        RACER's literal acceptance test even when the union holds missed cells.
    distances : {"bitset", "tcod"}
        Backend of the exact distance tables (identical results).
    """

    def __init__(
        self,
        *,
        preset: str = "paper",
        cell_size: int = 10,
        k_cells: int | None = None,
        reorder_each_cycle: bool | None = None,
        capacity_ratio: float = 0.75,
        consistency_bonus: int | None = None,
        metaheuristic: str = "greedy_descent",
        solution_limit: int = 10_000,
        queue: str = "tour",
        unknown_depth: int = 5,
        min_free_frac: float = 0.076,
        min_unknown_frac: float = 0.40,
        acceptance_bias: bool = False,
        distances: str = "bitset",
        replan: str = "changed",
    ) -> None:
        super().__init__()
        if preset not in PRESETS:
            raise ValueError(f"preset must be one of {sorted(PRESETS)}, got {preset!r}")
        if queue not in ("tour", "first"):
            raise ValueError(f"queue must be 'tour' or 'first', got {queue!r}")
        if replan not in ("changed", "all"):
            raise ValueError(f"replan must be 'changed' or 'all', got {replan!r}")
        self.replan = replan
        if distances not in ("bitset", "tcod"):
            raise ValueError(f"distances must be 'bitset' or 'tcod', got {distances!r}")
        if not (0 < capacity_ratio <= 1):
            raise ValueError(f"capacity_ratio must lie in (0, 1], got {capacity_ratio}")
        if k_cells is not None and k_cells < 1:
            raise ValueError(f"k_cells must be >= 1 or None, got {k_cells}")
        pk, pr = PRESETS[preset]
        self.preset = preset
        self.k_cells = pk if k_cells is None and preset == "paper" else k_cells
        self.reorder_each_cycle = pr if reorder_each_cycle is None else bool(reorder_each_cycle)
        self.cell_size = int(cell_size)
        self.capacity_ratio = float(capacity_ratio)
        self.bonus = self.cell_size if consistency_bonus is None else int(consistency_bonus)
        self.queue = queue
        self.acceptance_bias = bool(acceptance_bias)
        self._grid_opts = {
            "cell_size": self.cell_size,
            "min_free_frac": min_free_frac,
            "min_unknown_frac": min_unknown_frac,
            "unknown_depth": unknown_depth,
        }
        self._params = search_parameters(metaheuristic=metaheuristic, solution_limit=solution_limit)
        self._params_alt = search_parameters(
            metaheuristic=metaheuristic,
            solution_limit=solution_limit,
            first_solution="parallel_cheapest_insertion",
        )
        self._dist_fn = pairwise_steps if distances == "bitset" else pairwise_steps_tcod
        self._hgrid: HGrid | None = None
        self._lists: dict[int, list[int]] = {}
        self._prev: dict[int, tuple[frozenset[int], frozenset[int]]] = {}
        self._counts: dict[str, int] = {}

    # ------------------------------------------------------------------ lifecycle
    def reset(
        self, *, n_robots: int, shape: tuple[int, int], rng: np.random.Generator | int | None
    ) -> None:
        """Start an episode (RACER uses no randomness; ``rng`` is kept for the interface)."""
        super().reset(n_robots=n_robots, shape=shape, rng=rng)
        self._hgrid = None
        self._lists = {r: [] for r in range(n_robots)}
        self._prev = {}
        self._counts = {}

    @property
    def cell_lists(self) -> dict[int, list[int]]:
        """Each robot's current HGrid cell ids in visiting order (a copy)."""
        return {r: list(v) for r, v in self._lists.items()}

    @property
    def hgrid(self) -> HGrid | None:
        """The episode's HGrid (``None`` before the first plan)."""
        return self._hgrid

    def _count(self, key: str, k: int = 1) -> None:
        self._counts[key] = self._counts.get(key, 0) + k

    # ------------------------------------------------------------------ helpers
    def _refresh(self, cells: list[int], relevant: np.ndarray) -> list[int]:
        """Replace split parents in place by their relevant children; drop irrelevant cells."""
        hg = self._hgrid
        assert hg is not None
        out: list[int] = []
        seen: set[int] = set()
        for c in cells:
            if hg.active[c]:
                cand = [c] if relevant[c] else []
            elif hg.level[c] == 1:
                cand = [int(k) for k in hg.children[c] if relevant[k]]
            else:
                cand = []
            for k in cand:
                if k not in seen:
                    seen.add(k)
                    out.append(k)
        return out

    def _driving(self, cells: list[int]) -> tuple[list[int], list[int]]:
        """(frontier cells, second group): first coarse cell's members and the next one's.

        With ``k_cells`` set: the first ``k`` cells and the next cell.
        """
        hg = self._hgrid
        assert hg is not None
        if not cells:
            return [], []
        if self.k_cells is not None:
            return list(cells[: self.k_cells]), list(cells[self.k_cells : self.k_cells + 1])
        c0 = int(hg.coarse[cells[0]])
        first = [c for c in cells if hg.coarse[c] == c0]
        rest = [c for c in cells if hg.coarse[c] != c0]
        if not rest:
            return first, []
        c1 = int(hg.coarse[rest[0]])
        return first, [c for c in rest if hg.coarse[c] == c1]

    def _table(self, passable: np.ndarray, points: list[Position]) -> _Table:
        uniq = list(dict.fromkeys(points))
        dist = self._dist_fn(passable, np.asarray(uniq, dtype=np.int64).reshape(-1, 2))
        return _Table({p: i for i, p in enumerate(uniq)}, dist)

    def _path_cost(
        self, table: _Table, pos: Position, cells: list[int], anch: dict[int, Position]
    ) -> int:
        if not cells:
            return 0
        cost = table.d(pos, anch[cells[0]])
        for a, b in itertools.pairwise(cells):
            cost += table.d(anch[a], anch[b])
        return cost

    # ------------------------------------------------------------------ coordination
    def plan(self, inp: CoordinationInput) -> Plan:
        """Update the HGrid, run the pair rounds, plan robots whose allocation changed."""
        t0 = time.perf_counter()
        n = len(inp.robots)
        if self._hgrid is None or self._hgrid.shape != inp.shape:
            self._hgrid = HGrid(inp.shape, **self._grid_opts)  # type: ignore[arg-type]
            self._lists = {}
            self._prev = {}
            first_call = True
        else:
            first_call = False
        for r in range(n):
            self._lists.setdefault(r, [])
        hg = self._hgrid
        clusters = inp.frontiers
        reps = [c.representative for c in clusters]
        stats = hg.compute_stats(inp.global_map, np.asarray(reps).reshape(-1, 2))
        hg.apply_splits(stats)
        relevant = hg.relevant(stats)
        cells = [int(c) for c in np.flatnonzero(relevant)]
        if first_call:
            self._lists[0] = list(cells)
        else:
            claimed: set[int] = set()
            for r in range(n):  # refresh and make the lists disjoint (lower id keeps)
                lst = [c for c in self._refresh(self._lists[r], relevant) if c not in claimed]
                claimed.update(lst)
                self._lists[r] = lst
        before = {r: self._driving(self._lists[r])[0] for r in range(n)}
        owned = {c for r in range(n) for c in self._lists[r]}
        missed = [c for c in cells if c not in owned]
        anch = {c: hg.anchor(stats, c) for c in cells}
        pos = {r.id: (int(r.position[0]), int(r.position[1])) for r in inp.robots}
        views = [v for k in range(n) for v in _viewpoints(clusters, pos[k])]
        table = self._table(stats.passable, [*pos.values(), *anch.values(), *reps, *views])
        pairs = solved = accepted = 0
        for rnd in round_robin_pairs(n):
            for i, j in rnd:
                outcome = self._pair(i, j, missed, anch, stats, table, pos, first_call)
                pairs += outcome != "skip"
                solved += outcome in ("accepted", "rejected")
                accepted += outcome == "accepted"
        for c in missed:  # single robot, or left over: the robot nearest its anchor
            dists = [(table.d(pos[k], anch[c]), k) for k in range(n)]
            self._lists[min(dists)[1]].append(c)
        missed.clear()
        if n == 1 and not self.reorder_each_cycle and len(self._lists[0]) >= 2:
            # no pair ever forms: the one-vehicle CVRP is this open ATSP over the cells
            self._reorder(0, pos[0], anch, table)
        waypoints: dict[int, list[Position]] = {}
        for rs in inp.robots:
            r = rs.id
            changed = self._driving(self._lists[r])[0] != before[r]
            if first_call or changed or not rs.waypoints or self.replan == "all":
                waypoints[r] = self._plan_robot(r, pos[r], clusters, anch, table)
        diag = PlanDiagnostics(wall_seconds=time.perf_counter() - t0)
        diag.fallbacks = self._counts.pop("solver_fallbacks", 0)
        diag.notes.append(
            f"racer: cells={len(cells)} pairs={pairs} solved={solved} accepted={accepted} "
            f"planned={len(waypoints)} preset={self.preset} ortools={_ORTOOLS_VERSION}"
        )
        return Plan(waypoints=waypoints, diagnostics=diag)

    def _pair(
        self,
        i: int,
        j: int,
        missed: list[int],
        anch: dict[int, Position],
        stats: CellStats,
        table: _Table,
        pos: dict[int, Position],
        force: bool,
    ) -> str:
        """One pairwise CVRP between robots ``i < j``; returns what happened."""
        li, lj = self._lists[i], self._lists[j]
        had_missed = bool(missed)
        union = sorted({*li, *lj, *missed})
        if not union:
            return "skip"
        taken_missed = list(missed)
        missed.clear()
        if len(union) == 1:
            g = union[0]
            di, dj = table.d(pos[i], anch[g]), table.d(pos[j], anch[g])
            self._lists[i], self._lists[j] = ([g], []) if di <= dj else ([], [g])
            return "single"
        idx = [table.index[anch[c]] for c in union]
        cc = table.dist[np.ix_(idx, idx)].copy()
        sc = np.stack([table.dist[table.index[pos[k]], idx] for k in (i, j)]).copy()
        where = {c: t for t, c in enumerate(union)}
        for row, k in enumerate((i, j)):
            first, second = self._driving(self._lists[k])
            fi = [where[c] for c in first]
            se = [where[c] for c in second]
            sc[row, fi] -= self.bonus
            if fi and se:
                cc[np.ix_(fi, se)] -= self.bonus
        demand = stats.unknown[union].astype(np.int64)
        cap = max(int(self.capacity_ratio * int(demand.sum())), int(demand.max()))
        routes = solve_pair_cvrp(sc, cc, demand, cap, self._params)
        if routes is None:
            routes = solve_pair_cvrp(sc, cc, demand, cap, self._params_alt)
        if routes is None:
            self._count("solver_fallbacks")
            routes = greedy_pair_split(sc, demand, cap)
        new_i = [union[t] for t in routes[0]]
        new_j = [union[t] for t in routes[1]]
        ok = force or (had_missed and not self.acceptance_bias)
        if not ok:
            old = self._path_cost(table, pos[i], li, anch) + self._path_cost(
                table, pos[j], lj, anch
            )
            new = self._path_cost(table, pos[i], new_i, anch) + self._path_cost(
                table, pos[j], new_j, anch
            )
            ok = new <= old
        if ok:
            self._lists[i], self._lists[j] = new_i, new_j
            return "accepted"
        missed.extend(taken_missed)
        return "rejected"

    def _reorder(
        self, r: int, here: Position, anch: dict[int, Position], table: _Table
    ) -> list[int]:
        """Robot ``r``'s cells in open-ATSP order from ``here`` (RACER's grid tour).

        Sibling bonus on level-2 cells of one parent; hysteresis bonus on the last tour's first
        and second cells (RACER ``findGlobalTourOfGrid``, drone_num = 1).
        """
        hg = self._hgrid
        assert hg is not None
        order = self._lists[r]
        pf, ps = self._prev.get(r, (frozenset(), frozenset()))
        idx = [table.index[anch[c]] for c in order]
        start = table.dist[table.index[here], idx].copy()
        cost = table.dist[np.ix_(idx, idx)].copy()
        arr = np.asarray(order)
        start[np.isin(arr, list(pf))] -= self.bonus
        if pf and ps:
            cost[np.ix_(np.isin(arr, list(pf)), np.isin(arr, list(ps)))] -= self.bonus
        lvl2 = hg.level[arr] == 2
        sib = lvl2[:, None] & lvl2[None, :] & (hg.coarse[arr][:, None] == hg.coarse[arr][None])
        cost[sib] -= self.bonus
        sol = solve_open_path(start, cost, self._params)
        if sol is None:
            self._count("solver_fallbacks")
            sol = greedy_open_path(start, cost)
        self._lists[r] = [order[k] for k in sol]
        return self._lists[r]

    # ------------------------------------------------------------------ per-robot planning
    def _plan_robot(
        self,
        r: int,
        here: Position,
        clusters: Any,
        anch: dict[int, Position],
        table: _Table,
    ) -> list[Position]:
        """Order robot ``r``'s cells, pick its frontier set and order it (RACER §4–5)."""
        order = self._lists.get(r, [])
        reps = _viewpoints(clusters, here)
        if not reps:
            return []
        if not order:  # the shared nearest-frontier rule (Euclidean), not RACER's idling
            d2 = ((np.asarray(reps, dtype=float) - np.asarray(here, dtype=float)) ** 2).sum(1)
            return [reps[int(np.argmin(d2))]]
        hg = self._hgrid
        assert hg is not None
        if self.reorder_each_cycle and len(order) >= 2:
            order = self._reorder(r, here, anch, table)
        first, second = self._driving(order)
        self._prev[r] = (frozenset(first), frozenset(second))
        inside = hg.cell_of(np.asarray(reps).reshape(-1, 2), np.asarray(first))
        chosen = [k for k in range(len(reps)) if inside[k] >= 0]
        if not chosen:
            a0 = anch[order[0]]
            chosen = [min((table.d(a0, p), k) for k, p in enumerate(reps))[1]]
        pts = [reps[k] for k in chosen]
        idx = [table.index[p] for p in pts]
        start = table.dist[table.index[here], idx].copy()
        cost = table.dist[np.ix_(idx, idx)].copy()
        end = table.dist[table.index[anch[second[0]]], idx].copy() if second else None
        sol = solve_open_path(start, cost, self._params, end)
        if sol is None:
            self._count("solver_fallbacks")
            sol = greedy_open_path(start, cost)
        tour = [pts[k] for k in sol]
        return tour[:1] if self.queue == "first" else tour

    def local_plan(self, inp: LocalInput) -> list[Position]:
        """Between coordinations: follow the robot's cell list on its own map (RACER replan)."""
        r = inp.robot.id
        hg = self._hgrid
        if hg is None or not self._lists.get(r) or inp.own_map.shape != hg.shape:
            return nearest_frontier_waypoint(inp)
        clusters = inp.frontiers
        if not clusters:
            return []
        reps = [c.representative for c in clusters]
        stats = hg.compute_stats(inp.own_map, np.asarray(reps).reshape(-1, 2))
        hg.apply_splits(stats)
        relevant = hg.relevant(stats)
        self._lists[r] = self._refresh(self._lists[r], relevant)
        if not self._lists[r]:
            return nearest_frontier_waypoint(inp)
        anch = {c: hg.anchor(stats, c) for c in self._lists[r]}
        here = (int(inp.robot.position[0]), int(inp.robot.position[1]))
        views = _viewpoints(clusters, here)
        table = self._table(stats.passable, [here, *anch.values(), *views])
        return self._plan_robot(r, here, clusters, anch, table)
