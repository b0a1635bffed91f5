"""Oracle bounds computed from the ground truth (never available to a planner).

For search, :func:`oracle_search_steps` is the fewest steps after which *any* robot of the team
could see the target if the map were known in advance: a geodesic distance (8-connected moves,
diagonals included, other robots ignored) from each start cell to the nearest cell from which
the sensor observes the target with the best possible heading, divided by that robot's top
speed (moves per step) and rounded up.
Every planner's search steps are bounded below by it, so results are reported as ratios to it.

The sensor model is the simulator's (:mod:`comres.sensing.sensor`): a cell ``q`` is observed
from ``p`` when ``0.5 <= |q - p| <= d_det`` and the Bresenham line from ``p`` meets no wall
before ``q``, or when ``|q - p| <= 2`` (the guaranteed disc). The heading is taken as the one
pointing at the target, so the field of view never hides it (a lower bound).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import tcod.path

from comres.sensing.sensor import ray_table
from comres.world.cells import Position
from comres.world.world import GUARANTEED_RADIUS, World

__all__ = ["geodesic_steps", "oracle_search_steps", "target_visibility_mask"]

_INF = np.iinfo(np.int32).max


def geodesic_steps(free: np.ndarray, sources: Sequence[Position]) -> np.ndarray:
    """Fewest 8-connected moves from the nearest source to every free cell.

    Parameters
    ----------
    free : (H, W) ndarray of bool
        Traversable cells.
    sources : sequence of (row, col)
        Start cells (must be free).

    Returns
    -------
    (H, W) ndarray of int32
        Steps; ``np.iinfo(np.int32).max`` where unreachable (and on walls).
    """
    if free.ndim != 2:
        raise ValueError(f"free must be a 2-D mask, got shape {free.shape}")
    if not sources:
        raise ValueError("geodesic_steps needs at least one source cell")
    dist = np.full(free.shape, _INF, dtype=np.int32)
    h, w = free.shape
    for r, c in sources:
        if not (0 <= r < h and 0 <= c < w) or not free[r, c]:
            raise ValueError(f"source cell {(r, c)} is not a free cell of the map")
        dist[r, c] = 0
    cost = free.astype(np.int32)
    out: np.ndarray = tcod.path.dijkstra2d(dist, cost, 1, 1, out=dist)
    return out


def target_visibility_mask(world: World, target: Position, sensor_range: float) -> np.ndarray:
    """Cells from which the sensor could observe ``target`` (best heading).

    Parameters
    ----------
    world : World
        Ground truth.
    target : (row, col)
    sensor_range : float
        Detection range in cells.

    Returns
    -------
    (H, W) ndarray of bool
        True on every free viewpoint (walls excluded: a robot never stands on one).
    """
    walls = ~world.free
    h, w = walls.shape
    tr, tc = target
    if not (0 <= tr < h and 0 <= tc < w):
        raise ValueError(f"target {target} lies outside the {h}x{w} map")
    offsets, lines, before = _rays(float(sensor_range))
    # Viewer p = target - offset; the ray from p runs through p + line[k] up to the target.
    viewers = np.array([tr, tc]) - offsets
    cells = viewers[:, None, :] + lines
    rr, cc = cells[..., 0], cells[..., 1]
    inside = (rr >= 0) & (rr < h) & (cc >= 0) & (cc < w)
    blocking = ~inside
    blocking[inside] = walls[rr[inside], cc[inside]]
    clear = ~(blocking & before).any(axis=1)
    vr, vc = viewers[:, 0], viewers[:, 1]
    vin = (vr >= 0) & (vr < h) & (vc >= 0) & (vc < w)
    ok = clear & vin
    mask = np.zeros((h, w), dtype=bool)
    mask[vr[ok], vc[ok]] = True
    rad = GUARANTEED_RADIUS
    dr, dc = np.mgrid[-rad : rad + 1, -rad : rad + 1]
    keep = dr**2 + dc**2 <= rad**2
    pr, pc = dr[keep] + tr, dc[keep] + tc
    pin = (pr >= 0) & (pr < h) & (pc >= 0) & (pc < w)
    mask[pr[pin], pc[pin]] = True
    mask[tr, tc] = True
    mask &= world.free
    return mask


def _rays(sensor_range: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(offsets (K,2), line cells (K,L,2), before (K,L))`` of the simulator's sensor."""
    table = ray_table(sensor_range)
    return table.targets, table.cells, table.before


def oracle_search_steps(
    world: World,
    starts: Sequence[Position],
    target: Position,
    *,
    sensor_range: float = 10.0,
    speeds: int | Sequence[int] = 1,
) -> int | None:
    """Oracle lower bound on search steps (ground truth used; see the module docstring).

    Parameters
    ----------
    world : World
    starts : sequence of (row, col)
    target : (row, col)
    sensor_range : float
        The team's largest sensor range (cells).
    speeds : int or sequence of int
        Top speed (moves per step) of every robot, or one for all.

    Returns
    -------
    int or None
        Fewest steps, 0 when a robot sees the target at spawn; ``None`` if no start can ever
        reach a viewpoint of the target.
    """
    v = [int(speeds)] * len(starts) if isinstance(speeds, int | np.integer) else list(speeds)
    if len(v) != len(starts) or min(v, default=1) < 1:
        raise ValueError(f"speeds must be one positive int per start, got {speeds!r}")
    vis = target_visibility_mask(world, target, sensor_range)
    if not vis.any():
        return None
    best: int | None = None
    for speed in sorted(set(v)):
        group = [p for p, s in zip(starts, v, strict=True) if s == speed]
        moves = int(geodesic_steps(world.free, group)[vis].min())
        if moves != _INF:
            steps = -(-moves // speed)
            best = steps if best is None else min(best, steps)
    return best
