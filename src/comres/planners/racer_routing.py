"""Deterministic OR-Tools solvers for RACER: the pairwise CVRP and the open ATSP.

Both solvers stop on a *count*, never on a clock: the default local search is
``GREEDY_DESCENT`` (it ends at the first local optimum) with a ``solution_limit`` safety cap;
``GUIDED_LOCAL_SEARCH`` is available only together with a ``solution_limit``. OR-Tools' CP-based
LNS operators (which run under a per-neighbour ``lns_time_limit``) stay off. Arc costs come as
integer matrices (geodesic steps, bonuses already applied); negative arcs are shifted by one
constant per problem onto the arcs entering task nodes, which leaves the optimum unchanged
because every task node has exactly one incoming arc in any solution.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from ortools.constraint_solver import pywrapcp, routing_enums_pb2

__all__ = [
    "METAHEURISTICS",
    "greedy_open_path",
    "greedy_pair_split",
    "round_robin_pairs",
    "search_parameters",
    "solve_open_path",
    "solve_pair_cvrp",
]

METAHEURISTICS = {
    "greedy_descent": routing_enums_pb2.LocalSearchMetaheuristic.GREEDY_DESCENT,
    "guided_local_search": routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH,
}
_FIRST = {
    "path_cheapest_arc": routing_enums_pb2.FirstSolutionStrategy.PATH_CHEAPEST_ARC,
    "parallel_cheapest_insertion": (
        routing_enums_pb2.FirstSolutionStrategy.PARALLEL_CHEAPEST_INSERTION
    ),
}
_FORBIDDEN = 10**9  # arcs that no solution may use (fixed starts and ends make them moot)


def search_parameters(
    *,
    metaheuristic: str = "greedy_descent",
    solution_limit: int = 10_000,
    first_solution: str = "path_cheapest_arc",
) -> Any:
    """Routing search parameters with count limits only (no ``time_limit``).

    Parameters
    ----------
    metaheuristic : {"greedy_descent", "guided_local_search"}
    solution_limit : int
        Cap on solutions generated; required (>= 1) so GLS terminates without a clock.
    first_solution : {"path_cheapest_arc", "parallel_cheapest_insertion"}
    """
    if metaheuristic not in METAHEURISTICS:
        raise ValueError(
            f"metaheuristic must be one of {sorted(METAHEURISTICS)}, got {metaheuristic!r}"
        )
    if first_solution not in _FIRST:
        raise ValueError(f"first_solution must be one of {sorted(_FIRST)}, got {first_solution!r}")
    if int(solution_limit) != solution_limit or solution_limit < 1:
        raise ValueError(f"solution_limit must be a positive integer, got {solution_limit}")
    p = pywrapcp.DefaultRoutingSearchParameters()
    p.first_solution_strategy = _FIRST[first_solution]
    p.local_search_metaheuristic = METAHEURISTICS[metaheuristic]
    p.solution_limit = int(solution_limit)
    p.log_search = False
    ops = p.local_search_operators
    for name in ("use_path_lns", "use_full_path_lns", "use_tsp_lns", "use_inactive_lns"):
        setattr(ops, name, pywrapcp.BOOL_FALSE)
    return p


def _shift(arcs: np.ndarray) -> int:
    lo = int(arcs.min()) if arcs.size else 0
    return max(0, -lo)


def _route(routing: Any, manager: Any, solution: Any, vehicle: int) -> list[int]:
    out = []
    index = routing.Start(vehicle)
    while not routing.IsEnd(index):
        out.append(manager.IndexToNode(index))
        index = solution.Value(routing.NextVar(index))
    return out


def solve_pair_cvrp(
    start_cost: np.ndarray,
    cell_cost: np.ndarray,
    demand: np.ndarray,
    capacity: int,
    params: Any,
) -> tuple[list[int], list[int]] | None:
    """Split ``n`` cells between two robots as two open routes (RACER's ACVRP).

    Parameters
    ----------
    start_cost : (2, n) ndarray of int
        Cost of robot k's first move to cell g (bonuses applied, may be negative).
    cell_cost : (n, n) ndarray of int
        Cost of going from cell a to cell b (diagonal ignored).
    demand : (n,) ndarray of int
        Work per cell (counted unknown cells).
    capacity : int
        Capacity of each of the two vehicles.
    params
        :func:`search_parameters`.

    Returns
    -------
    (route_0, route_1) or None
        Cell indices in visiting order per robot; ``None`` when the solver found nothing.
    """
    n = int(cell_cost.shape[0])
    if start_cost.shape != (2, n) or cell_cost.shape != (n, n) or demand.shape != (n,):
        raise ValueError("start_cost must be (2, n), cell_cost (n, n) and demand (n,)")
    if (demand < 0).any() or capacity < 0:
        raise ValueError("demands and capacity must be non-negative")
    end = n + 2
    off = np.eye(n, dtype=bool)
    entering = np.concatenate([start_cost.ravel(), cell_cost[~off].ravel()])
    k = _shift(entering)
    m = np.full((n + 3, n + 3), _FORBIDDEN, dtype=np.int64)
    m[0:2, 2:end] = start_cost + k
    m[2:end, 2:end] = np.where(off, _FORBIDDEN, cell_cost + k)
    m[:end, end] = 0
    m[0, 1] = m[1, 0] = _FORBIDDEN
    np.fill_diagonal(m, 0)
    manager = pywrapcp.RoutingIndexManager(n + 3, 2, [0, 1], [end, end])
    routing = pywrapcp.RoutingModel(manager)
    transit = routing.RegisterTransitMatrix(m.tolist())
    routing.SetArcCostEvaluatorOfAllVehicles(transit)
    dem = [0, 0, *(int(d) for d in demand), 0]
    cb = routing.RegisterUnaryTransitVector(dem)
    routing.AddDimensionWithVehicleCapacity(cb, 0, [int(capacity)] * 2, True, "capacity")
    solution = routing.SolveWithParameters(params)
    if solution is None:
        return None
    r0 = [v - 2 for v in _route(routing, manager, solution, 0)[1:]]
    r1 = [v - 2 for v in _route(routing, manager, solution, 1)[1:]]
    return r0, r1


def greedy_pair_split(
    start_cost: np.ndarray, demand: np.ndarray, capacity: int
) -> tuple[list[int], list[int]]:
    """Deterministic fallback: cells in index order, each to the cheaper robot with room left."""
    routes: tuple[list[int], list[int]] = ([], [])
    load = [0, 0]
    for g in range(int(demand.shape[0])):
        pref = [0, 1] if start_cost[0, g] <= start_cost[1, g] else [1, 0]
        for r in pref:
            if load[r] + int(demand[g]) <= capacity:
                break
        else:
            r = int(np.argmin(load))
        routes[r].append(g)
        load[r] += int(demand[g])
    return routes


def solve_open_path(
    start_cost: np.ndarray,
    cost: np.ndarray,
    params: Any,
    end_cost: np.ndarray | None = None,
) -> list[int] | None:
    """Open ATSP: from a fixed start through all ``n`` points, optionally to a fixed end.

    Parameters
    ----------
    start_cost : (n,) ndarray of int
        Start → point costs.
    cost : (n, n) ndarray of int
        Point → point costs.
    params
        :func:`search_parameters`.
    end_cost : (n,) ndarray of int, optional
        Point → end costs; without it the path ends at whichever point is last.

    Returns
    -------
    list of int or None
        Point indices in visiting order; ``None`` when the solver found nothing.
    """
    n = int(cost.shape[0])
    if start_cost.shape != (n,) or cost.shape != (n, n):
        raise ValueError("start_cost must be (n,) and cost (n, n)")
    if end_cost is not None and end_cost.shape != (n,):
        raise ValueError("end_cost must be (n,)")
    if n <= 1:
        return list(range(n))
    off = np.eye(n, dtype=bool)
    k = _shift(np.concatenate([start_cost, cost[~off]]))
    end = n + 1
    m = np.full((n + 2, n + 2), _FORBIDDEN, dtype=np.int64)
    m[0, 1:end] = start_cost + k
    m[1:end, 1:end] = np.where(off, _FORBIDDEN, cost + k)
    if end_cost is None:
        m[1:end, end] = 0
    else:
        e = end_cost.astype(np.int64)
        m[1:end, end] = e - min(0, int(e.min()))
    np.fill_diagonal(m, 0)
    manager = pywrapcp.RoutingIndexManager(n + 2, 1, [0], [end])
    routing = pywrapcp.RoutingModel(manager)
    transit = routing.RegisterTransitMatrix(m.tolist())
    routing.SetArcCostEvaluatorOfAllVehicles(transit)
    solution = routing.SolveWithParameters(params)
    if solution is None:
        return None
    return [v - 1 for v in _route(routing, manager, solution, 0)[1:]]


def greedy_open_path(start_cost: np.ndarray, cost: np.ndarray) -> list[int]:
    """Deterministic fallback: nearest neighbour from the start (ties to the lower index)."""
    n = int(cost.shape[0])
    left = list(range(n))
    order: list[int] = []
    cur_cost = start_cost
    while left:
        j = left[int(np.argmin([cur_cost[i] for i in left]))]
        order.append(j)
        left.remove(j)
        cur_cost = cost[j]
    return order


def round_robin_pairs(n: int) -> list[list[tuple[int, int]]]:
    """Rounds of the circle method: every unordered pair of ``n`` robots exactly once.

    Robot 0 stays fixed, the others rotate; a bye when ``n`` is odd. Pairs are ``(lo, hi)``
    and sorted by ``lo`` within a round.
    """
    if n < 2:
        return []
    players: list[int | None] = list(range(n))
    if n % 2:
        players.append(None)
    m = len(players)
    rounds = []
    for _ in range(m - 1):
        pairs = []
        for k in range(m // 2):
            a, b = players[k], players[m - 1 - k]
            if a is not None and b is not None:
                pairs.append((min(a, b), max(a, b)))
        rounds.append(sorted(pairs))
        players = [players[0], players[-1], *players[1:-1]]
    return rounds
