"""Joint routing: every robot's ordered waypoints from one min-max team routing problem.

The structural reasoner's candidates (frontier clusters, corridor continuation, likely-region
cells) become the customers of a prize-collecting multi-vehicle routing problem solved with
OR-Tools: one open route per robot from its position, geodesic travel costs, a candidate may
be skipped at a penalty proportional to its value, and the longest route is penalised
(``span_weight``) so that the workload is balanced and two robots never expand the same
place. Each robot's waypoints are the first K stops of its route, in order: the route *is*
the order along its branch.

Deterministic: the search stops on a solution count, never on a clock (as RACER's solvers,
:mod:`comres.planners.racer_routing`).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from ortools.constraint_solver import pywrapcp, routing_enums_pb2

from comres.reasoning.structural_config import PAPER_PERIOD, pairwise_geodesic, point_distances

if TYPE_CHECKING:
    from comres.reasoning.structural_config import Candidate, StructuralConfig
    from comres.world.cells import Position

__all__ = ["plan_tours", "solve_team_routes"]

_FORBIDDEN = 10**9
_SCALE = 10  # integer costs: tenths of a move


def solve_team_routes(
    start_cost: np.ndarray,
    cost: np.ndarray,
    prize: np.ndarray,
    *,
    span_weight: float = 1.0,
    horizon: float | None = None,
    solution_limit: int = 200,
) -> list[list[int]]:
    """Open routes for ``M`` robots over ``N`` optional stops.

    Parameters
    ----------
    start_cost : (M, N) ndarray of float
        Geodesic moves from robot m to stop n (``inf``: unreachable).
    cost : (N, N) ndarray of float
        Geodesic moves between stops (``inf``: unreachable).
    prize : (N,) ndarray of float
        Penalty, in moves, for leaving a stop out of every route.
    span_weight : float
        Weight of the longest route's length in the objective (min-max balance).
    horizon : float or None
        Longest route allowed, in moves (None: no limit).
    solution_limit : int
        Solutions the local search may generate (count limit, for reproducibility).

    Returns
    -------
    list of list of int
        Stop indices in visiting order, one list per robot.
    """
    m, n = start_cost.shape
    if cost.shape != (n, n) or prize.shape != (n,):
        raise ValueError("start_cost must be (M, N), cost (N, N) and prize (N,)")
    if m == 0 or n == 0:
        return [[] for _ in range(m)]
    size = m + n + 1
    end = m + n

    def ints(a: np.ndarray) -> np.ndarray:
        out = np.where(np.isfinite(a), np.round(a * _SCALE), _FORBIDDEN)
        return np.minimum(out, _FORBIDDEN).astype(np.int64)

    mat = np.full((size, size), _FORBIDDEN, np.int64)
    mat[:m, m:end] = ints(start_cost)
    mat[m:end, m:end] = ints(cost)
    mat[:end, end] = 0
    np.fill_diagonal(mat, 0)
    manager = pywrapcp.RoutingIndexManager(size, m, list(range(m)), [end] * m)
    routing = pywrapcp.RoutingModel(manager)
    moves = routing.RegisterTransitMatrix(mat.tolist())
    cap = _FORBIDDEN if horizon is None else round(horizon * _SCALE)
    routing.AddDimension(moves, 0, cap, True, "moves")
    # objective in hundredths so that the span weight can be fractional
    routing.GetDimensionOrDie("moves").SetGlobalSpanCostCoefficient(round(span_weight * 100))
    arc = np.where(mat >= _FORBIDDEN, _FORBIDDEN, mat * 100)
    routing.SetArcCostEvaluatorOfAllVehicles(routing.RegisterTransitMatrix(arc.tolist()))
    for j in range(n):
        pen = round(max(0.0, float(prize[j])) * _SCALE * 100)
        routing.AddDisjunction([manager.NodeToIndex(m + j)], pen)
    p = pywrapcp.DefaultRoutingSearchParameters()
    p.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PARALLEL_CHEAPEST_INSERTION
    p.local_search_metaheuristic = routing_enums_pb2.LocalSearchMetaheuristic.GREEDY_DESCENT
    p.solution_limit = int(solution_limit)
    ops = p.local_search_operators
    for name in ("use_path_lns", "use_full_path_lns", "use_tsp_lns", "use_inactive_lns"):
        setattr(ops, name, pywrapcp.BOOL_FALSE)
    sol = routing.SolveWithParameters(p)
    routes: list[list[int]] = [[] for _ in range(m)]
    if sol is None:
        return routes
    for v in range(m):
        idx = sol.Value(routing.NextVar(routing.Start(v)))
        while not routing.IsEnd(idx):
            routes[v].append(manager.IndexToNode(idx) - m)
            idx = sol.Value(routing.NextVar(idx))
    return routes


def plan_tours(
    cands: list[Candidate],
    robots: Sequence[Position],
    grid: np.ndarray,
    cfg: StructuralConfig,
) -> tuple[list[Candidate], list[list[int]], str]:
    """The ``"tours"`` joint decision over the ``tour_candidates`` most valuable candidates.

    Parameters
    ----------
    cands : list of Candidate
    robots : sequence of (row, col)
        Where the robots stand, in route order.
    grid : (H, W) ndarray of int8
    cfg : StructuralConfig

    Returns
    -------
    (candidates, routes, note)
        The candidates kept, one route of candidate indices per robot and a rationale.
        A robot the routing leaves idle gets the best candidate (value per path cost) that no
        route visits and that lies away from every planned stop, so that the per-robot
        fallback does not send it after a teammate.
    """
    order = sorted(range(len(cands)), key=lambda j: (-cands[j].value, cands[j].cell))
    keep = order[: cfg.tour_candidates]
    cands = [cands[j] for j in keep]
    cells = np.array([c.cell for c in cands])
    # no route is longer than the horizon, so neither is any leg of it; the limit is the
    # capacity the solver enforces on its integer costs (a leg it would round down to the
    # horizon must stay finite)
    # "auto" is resolved by the caller that knows the period (OfflineReasoner); called
    # directly, the horizon of the paper's period
    horizon = cfg.horizon_for(PAPER_PERIOD, len(robots)) or None
    limit = None if horizon is None else (round(horizon * _SCALE) + 0.5) / _SCALE
    d_rc = point_distances(grid, robots, cells, unknown_cost=cfg.unknown_cost, limit=limit)
    cc = pairwise_geodesic(grid, cells, unknown_cost=cfg.unknown_cost, limit=limit)
    values = np.array([c.value for c in cands], np.float64)
    routes = solve_team_routes(
        d_rc,
        cc,
        cfg.tour_prize * values,
        span_weight=cfg.tour_span,
        horizon=horizon,
        solution_limit=cfg.tour_solutions,
    )
    used = {j for r in routes for j in r}
    idle = [k for k, r in enumerate(routes) if not r]
    if idle:  # an idle robot may be sent beyond the horizon: its costs without the limit
        d_rc[idle] = point_distances(
            grid, [robots[k] for k in idle], cells, unknown_cost=cfg.unknown_cost
        )
    for k in idle:
        util = values / (d_rc[k] + cfg.cost_offset)
        util[~np.isfinite(util)] = -1.0
        if used:
            stops = cells[sorted(used)]
            gap = np.hypot(*(cells[:, None, :] - stops[None, :, :]).transpose(2, 0, 1)).min(axis=1)
            util[gap < cfg.group_radius / 2] = -1.0
        j = int(np.argmax(util))
        if util[j] > 0:
            routes[k] = [j]
            used.add(j)
    lengths = [
        float(d_rc[k, r[0]] + sum(cc[a, b] for a, b in itertools.pairwise(r))) if r else 0.0
        for k, r in enumerate(routes)
    ]
    note = "routes of " + ", ".join(
        f"{len(r)} stops/{x:.0f} moves" for r, x in zip(routes, lengths, strict=True)
    )
    return cands, routes, note
