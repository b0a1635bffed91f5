"""Grid shortest paths on a robot's belief map (A* in libtcod's C code, via ``tcod.path``).

Costs follow the reference code, scaled by 3 to integers: entering a known free cell costs 3,
an unknown cell 6 (unknown is passable at twice the cost), a cell at Chebyshev distance 1 of
another robot +15 and at distance 2 +10 (the reference's 5 and 3.33). Cells within ``d_safe``
of another robot and occupied cells are impassable. Moves are 8-connected and a diagonal move
costs the same as a straight one (one move per step).
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache

import numpy as np
import tcod.path
from scipy import ndimage

from comres.world.cells import FREE, OCCUPIED, Position

__all__ = [
    "COST_FREE",
    "COST_UNKNOWN",
    "cost_grid",
    "distance_field",
    "find_path",
    "passable_components",
]

COST_FREE = 3
COST_UNKNOWN = 6
PENALTY_NEAR = (15, 10)  # Chebyshev distance 1, 2 from another robot


def cost_grid(
    belief: np.ndarray,
    others: Sequence[Position] = (),
    *,
    d_safe: float = 1.0,
    soft_penalty: bool = True,
) -> np.ndarray:
    """Entry-cost array ``(H, W)`` int32 for :func:`find_path`; 0 means impassable.

    Parameters
    ----------
    belief : (H, W) ndarray of int8
        The robot's belief map.
    others : sequence of (row, col)
        Other robots' current cells, treated as circular obstacles of radius ``d_safe``.
    """
    cost = np.where(belief == FREE, COST_FREE, COST_UNKNOWN).astype(np.int32)
    cost[belief == OCCUPIED] = 0
    if not others:
        return cost
    h, w = belief.shape
    reach = max(2, int(np.ceil(d_safe)))
    stencil = _stencil(reach, float(d_safe), soft_penalty)
    for r, c in others:
        r0, r1 = max(0, r - reach), min(h, r + reach + 1)
        c0, c1 = max(0, c - reach), min(w, c + reach + 1)
        pen = stencil[r0 - r + reach : r1 - r + reach, c0 - c + reach : c1 - c + reach]
        win = cost[r0:r1, c0:c1]
        win[...] = np.where((win > 0) & (pen >= 0), win + pen, 0)
    return cost


@lru_cache(maxsize=32)
def _stencil(reach: int, d_safe: float, soft: bool) -> np.ndarray:
    """Additive penalty around a robot; -1 marks impassable cells."""
    dr, dc = np.mgrid[-reach : reach + 1, -reach : reach + 1]
    cheb = np.maximum(np.abs(dr), np.abs(dc))
    pen = np.zeros(dr.shape, dtype=np.int32)
    if soft:
        pen[cheb == 1] = PENALTY_NEAR[0]
        pen[cheb == 2] = PENALTY_NEAR[1]
    pen[dr**2 + dc**2 < max(d_safe, 1.0) ** 2] = -1
    pen[reach, reach] = -1
    pen.setflags(write=False)
    return pen


def find_path(cost: np.ndarray, start: Position, goal: Position) -> list[Position] | None:
    """Cheapest 8-connected path from ``start`` to ``goal`` (both included), or None.

    The start cell's own cost is ignored; an impassable goal gives None.
    """
    h, w = cost.shape
    if not (0 <= goal[0] < h and 0 <= goal[1] < w):
        return None
    if start == goal:
        return [start]
    if cost[goal] == 0:
        return None
    graph = tcod.path.SimpleGraph(cost=cost, cardinal=1, diagonal=1, greed=COST_FREE)
    pf = tcod.path.Pathfinder(graph)
    pf.add_root(start)
    path = pf.path_to(goal)
    if len(path) < 2 or tuple(path[-1]) != tuple(goal):
        return None
    return [(int(r), int(c)) for r, c in path]


def distance_field(
    belief: np.ndarray,
    sources: Sequence[Position],
    *,
    unknown_passable: bool = True,
) -> np.ndarray:
    """Geodesic move-count distance from ``sources`` to every cell (8-connected, unit moves).

    Returns ``(H, W)`` int64 with ``-1`` where unreachable. Occupied cells are walls; unknown
    cells are passable when ``unknown_passable``.
    """
    passable = belief != OCCUPIED if unknown_passable else belief == FREE
    cost = passable.astype(np.int32)
    dist = np.full(belief.shape, np.iinfo(np.int32).max, dtype=np.int32)
    any_source = False
    for r, c in sources:
        if 0 <= r < belief.shape[0] and 0 <= c < belief.shape[1]:
            dist[r, c] = 0
            any_source = True
    if any_source:
        tcod.path.dijkstra2d(dist, cost, 1, 1, out=dist)
    out = dist.astype(np.int64)
    out[out == np.iinfo(np.int32).max] = -1
    return out


def passable_components(belief: np.ndarray, *, unknown_passable: bool = True) -> np.ndarray:
    """Labels ``(H, W)`` of the 8-connected components of passable cells (0 = wall).

    Two cells are mutually reachable exactly when they carry the same non-zero label.
    """
    passable = belief != OCCUPIED if unknown_passable else belief == FREE
    labels, _ = ndimage.label(passable, structure=np.ones((3, 3), bool))
    out: np.ndarray = labels
    return out
