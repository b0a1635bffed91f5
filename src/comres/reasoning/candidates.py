"""Where the structural reasoner could send a robot, and what each place is worth.

Candidates: frontier cluster representatives (when the view shows them) or boundary tiles
(when it does not: what a model looking at the image has to do), corridor continuation
points, skeleton branch tips (when the skeleton is shown and the frontier list is not) and,
with an informative prior, unknown cells of the likely region. Values: in exploration the
unknown cells one all-round look from the candidate would reveal (``gain_model="visible"``),
with a prior the prior-weighted unknown mass within geodesic distance ``gain_radius``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np
from scipy import ndimage

from comres.perception.frontiers import frontier_mask
from comres.reasoning.prior_layout import Layout, infer_layout
from comres.reasoning.structural_config import Candidate, StructuralConfig, geodesic_fields
from comres.world.cells import FREE, OCCUPIED, UNKNOWN, Position

__all__ = ["build_candidates", "corridor_points", "move_off_robots", "skeleton_tips"]


def _box_sum(a: np.ndarray, radius: int) -> np.ndarray:
    size = 2 * radius + 1
    out: np.ndarray = ndimage.uniform_filter(a.astype(np.float64), size=size, mode="constant")
    return (out * size * size).astype(np.float32)


def _tile_reps(mask: np.ndarray, tile: int) -> list[tuple[Position, int]]:
    """Per tile of ``tile`` x ``tile`` cells holding mask cells: the one nearest the tile's
    mask centroid (ties row-major) and the count."""
    rows, cols = np.nonzero(mask)
    if rows.size == 0:
        return []
    w_tiles = (mask.shape[1] + tile - 1) // tile
    key = (rows // tile) * w_tiles + cols // tile
    order = np.lexsort((cols, rows, key))
    rows, cols, key = rows[order], cols[order], key[order]
    starts = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    ends = np.r_[starts[1:], key.size]
    out = []
    for s, e in zip(starts, ends, strict=True):
        rr, cc = rows[s:e], cols[s:e]
        d2 = (rr - rr.mean()) ** 2 + (cc - cc.mean()) ** 2
        k = int(np.argmin(d2))
        out.append(((int(rr[k]), int(cc[k])), int(e - s)))
    return out


def build_candidates(
    grid: np.ndarray,
    frontiers: Sequence[tuple[Position, int]] | None,
    weights: np.ndarray | None,
    reachable: np.ndarray,
    cfg: StructuralConfig,
    starts: Sequence[Position] = (),
    skeleton_ends: Sequence[Position] | None = None,
    layout: Layout | None = None,
) -> list[Candidate]:
    """Every candidate with its value (those worth nothing are left out).

    Parameters
    ----------
    grid : (H, W) ndarray of int8
    frontiers : sequence of ((row, col), size) or None
        None: boundary tiles instead.
    weights : (H, W) ndarray of float32 or None
        Informative prior weights, or None in exploration.
    reachable : (H, W) bool
        Cells some robot can reach (unknown passable).
    cfg : StructuralConfig
    starts : sequence of (row, col)
        For the corridor continuation.
    skeleton_ends : sequence of (row, col) or None
        Skeleton end points (tips next to unknown space become candidates).
    layout : Layout or None
        ``infer_layout(grid, starts)`` when the caller has it (read from ``starts`` else).
    """
    if weights is None:  # exploration: the near field, what one look from there reveals
        cfg = replace(cfg, gain_radius=cfg.explore_gain_radius)
    unknown = grid == UNKNOWN
    w = np.ones(grid.shape, np.float32) if weights is None else weights.astype(np.float32)
    if weights is None:
        value_map = unknown.astype(np.float32)
    else:
        value_map = unknown * (cfg.prior_floor + (1.0 - cfg.prior_floor) * w)
    # places first (value 0), then one value model for all of them
    cands: list[Candidate] = []
    if frontiers is not None:
        pts = [(p, s, "frontier") for p, s in frontiers]
    else:
        pts = [(p, s, "boundary") for p, s in _tile_reps(frontier_mask(grid), cfg.tile)]
    cands += [Candidate(p, 0.0, src, size) for p, size, src in pts if reachable[p]]
    if layout is None and starts:
        layout = infer_layout(grid, starts)
    for p in corridor_points(grid, starts, reachable, cfg.corridor_spacing, layout):
        cands.append(Candidate(p, 0.0, "corridor", 0))
    if skeleton_ends:
        have = np.array([c.cell for c in cands], float).reshape(-1, 2)
        for p in skeleton_tips(grid, skeleton_ends, reachable, cfg.tip_radius):
            if not have.size or np.hypot(*(have - p).T).min() >= cfg.tip_radius:
                cands.append(Candidate(p, 0.0, "skeleton", 0))
    if weights is not None:
        # unknown cells of the likely region close to known free space or the corridor: where
        # rooms can be, not deep in the rock around the building
        anchor = grid == FREE
        if layout is not None:
            anchor = anchor | layout.corridor
        near = ndimage.distance_transform_edt(~anchor) <= cfg.prior_reach
        likely = unknown & reachable & (w >= 0.5) & near
        reps = _tile_reps(likely, max(cfg.tile, cfg.gain_radius))
        if cfg.hidden_radius > 0 and reps:
            keep = _not_hidden([p for p, _ in reps], grid, cfg.hidden_radius)
            reps = [rep for rep, k in zip(reps, keep, strict=True) if k]
        for p, n in reps:
            cands.append(Candidate(p, 0.0, "prior", n))
    wp = w if weights is not None else None
    if cfg.gain_model == "visible" and weights is None:
        cands = _visible_gain(cands, grid, cfg.view_range)
    elif cfg.geodesic_gain:
        cands = _geodesic_gain(cands, grid, value_map, wp, cfg)
    else:
        cands = _box_gain(cands, value_map, wp, cfg.gain_radius)
    return [c for c in cands if c.value > 0]


def _size_term(c: Candidate, w: np.ndarray | None) -> float:
    """Larger frontier clusters (boundary tiles) first, weighted by the prior at the cell."""
    if c.source not in ("frontier", "boundary"):
        return 0.0
    return c.size * (1.0 if w is None else float(w[c.cell]))


def _box_gain(
    cands: list[Candidate], value_map: np.ndarray, w: np.ndarray | None, radius: int
) -> list[Candidate]:
    """Each candidate's value: the unknown mass in the square window of half-size ``radius``
    (``geodesic_gain=False``), plus the cluster size."""
    gain = _box_sum(value_map, radius)
    return [
        Candidate(c.cell, float(gain[c.cell]) + _size_term(c, w), c.source, c.size) for c in cands
    ]


def skeleton_tips(
    grid: np.ndarray, ends: Sequence[Position], reachable: np.ndarray, radius: int
) -> list[Position]:
    """Skeleton end points within ``radius`` cells of unknown space: where a branch of the
    free space runs into the unexplored (a corridor's open end, a room seen through its
    door)."""
    unknown = grid == UNKNOWN
    if not ends or not unknown.any():
        return []
    near_unknown = ndimage.distance_transform_edt(~unknown) <= radius
    out = []
    for p in ends:
        q = (int(p[0]), int(p[1]))
        if near_unknown[q] and reachable[q]:
            out.append(q)
    return out


def _codes(grid: np.ndarray, q: np.ndarray) -> np.ndarray:
    """The code of every cell ``q`` ``(..., 2)``; OCCUPIED outside the grid."""
    h, w = grid.shape
    inb = (q[..., 0] >= 0) & (q[..., 0] < h) & (q[..., 1] >= 0) & (q[..., 1] < w)
    got = grid[np.clip(q[..., 0], 0, h - 1), np.clip(q[..., 1], 0, w - 1)]
    return np.where(inb, got, OCCUPIED)


def _ray_view(
    cells: Sequence[Position], grid: np.ndarray, radius: float
) -> tuple[np.ndarray, np.ndarray]:
    """What an all-round look from each cell meets: the code of every cell in the disc of
    ``radius`` and whether a known wall hides it (unknown cells are see-through).

    Returns
    -------
    codes : (N, K) ndarray of int8
        Cell code per ray target; OCCUPIED outside the grid.
    hidden : (N, K) ndarray of bool
        A known-occupied (or out-of-grid) cell lies on the line before the target.
    """
    from comres.sensing.sensor import ray_table

    rays = ray_table(radius)
    pts = np.asarray(cells, np.int64).reshape(-1, 2)
    on_rays = _codes(grid, pts[:, None, None, :] + rays.cells[None])
    hidden = ((on_rays == OCCUPIED) & rays.before[None]).any(axis=2)
    return _codes(grid, pts[:, None, :] + rays.targets[None]), hidden


def _not_hidden(cells: Sequence[Position], grid: np.ndarray, radius: float) -> np.ndarray:
    """``(N,)`` bool: False where known free cells lie within ``radius`` of the cell but known
    walls hide it from every one of them (rock behind a wall whose inside no sensor sees).

    Only the rays that end on a known free cell are traced (:func:`_ray_view` traces all).
    """
    from comres.sensing.sensor import ray_table

    rays = ray_table(radius)
    pts = np.asarray(cells, np.int64).reshape(-1, 2)
    free = _codes(grid, pts[:, None, :] + rays.targets[None]) == FREE
    which, ray = np.nonzero(free)
    on_rays = _codes(grid, pts[which][:, None, :] + rays.cells[ray])
    seen = ~((on_rays == OCCUPIED) & rays.before[ray]).any(axis=1)
    sees_free = np.bincount(which[seen], minlength=len(pts)) > 0
    return ~free.any(axis=1) | sees_free


def _visible_gain(cands: list[Candidate], grid: np.ndarray, view_range: float) -> list[Candidate]:
    """Each candidate's value: the unknown cells one all-round look from it would reveal
    (rays of ``view_range`` cells, stopped by known walls, unknown cells see-through), plus the
    cluster size."""
    if not cands:
        return cands
    codes, hidden = _ray_view([c.cell for c in cands], grid, view_range)
    seen = (~hidden & (codes == UNKNOWN)).sum(axis=1)
    return [
        Candidate(c.cell, float(n) + _size_term(c, None), c.source, c.size)
        for c, n in zip(cands, seen, strict=True)
    ]


def _geodesic_gain(
    cands: list[Candidate],
    grid: np.ndarray,
    value_map: np.ndarray,
    w: np.ndarray | None,
    cfg: StructuralConfig,
) -> list[Candidate]:
    """Recompute each candidate's value over the cells within geodesic distance
    ``gain_radius`` (through non-occupied cells) instead of the square window: unknown space
    behind a known wall (the rock around the building, a room seen from the wrong side) cannot
    be seen from the candidate."""
    rad = cfg.gain_radius
    h, w_ = grid.shape
    out = []
    for c in cands:
        r, q = c.cell
        r0, r1, c0, c1 = max(0, r - rad), min(h, r + rad + 1), max(0, q - rad), min(w_, q + rad + 1)
        f = geodesic_fields(grid[r0:r1, c0:c1], [(r - r0, q - c0)], unknown_cost=1.0)[0]
        gain = float(value_map[r0:r1, c0:c1][f <= rad].sum())
        out.append(Candidate(c.cell, gain + _size_term(c, w), c.source, c.size))
    return out


def corridor_points(
    grid: np.ndarray,
    starts: Sequence[Position],
    reachable: np.ndarray,
    spacing: int,
    layout: Layout | None = None,
) -> list[Position]:
    """Unknown cells on the corridor's centre line beyond its known open end(s), every
    ``spacing`` cells: where a model reading the layout would send a robot "down the corridor".

    Only where the known corridor runs into unknown space (not into a wall). While the band is
    only a guess (step 0: a sensor cone), the line is the row (column) of the band or of a
    start whose free run from the starts reaches farthest into unknown space.
    """
    if spacing < 1 or not starts:
        return []
    lay = infer_layout(grid, starts) if layout is None else layout
    lo, hi = lay.band
    horiz = lay.axis == "horizontal"
    g = grid if horiz else grid.T
    reach = reachable if horiz else reachable.T
    o = round(lay.origin)
    lines = [(lo + hi - 1) // 2]
    if lay.source != "map":
        cross = [p[0] if horiz else p[1] for p in starts]
        lines += [k for k in (*range(lo, hi), *cross) if k not in lines]
    best: tuple[int, int, list[tuple[int, int]]] = (-1, 0, [])  # (run length, line, ends)
    for line in lines:
        if not (0 <= line < g.shape[0]) or not (0 <= o < g.shape[1]) or g[line, o] != FREE:
            continue
        row = g[line]
        ends, run = [], 0
        for step in (1, -1):
            k = o
            while 0 <= k < row.size and row[k] == FREE:
                k += step
            run += abs(k - o)
            if 0 <= k < row.size and row[k] == UNKNOWN:
                ends.append((k, step))
        if ends and run > best[0]:
            best = (run, line, ends)
        if lay.source == "map":
            break
    out: list[Position] = []
    _, line, ends = best
    for k, step in ends:
        for j in range(k + step * (spacing // 2), -1 if step < 0 else g.shape[1], step * spacing):
            if g[line, j] == UNKNOWN and reach[line, j]:
                out.append((line, j) if horiz else (j, line))
    return out


def move_off_robots(
    frontiers: Sequence[tuple[Position, int] | tuple[Position, int, np.ndarray]],
    pos: Sequence[Position],
    radius: float,
) -> list[tuple[Position, int]]:
    """A cluster whose representative lies within ``radius`` of a robot is represented by its
    member cell farthest from the robots instead (when its cells are given and that one is
    beyond ``radius``): at step 0 every cluster is at the robots' feet."""
    here = np.array(pos, float).reshape(-1, 2)
    out = []
    for f in frontiers:
        p, size = f[0], f[1]
        cells = f[2] if len(f) > 2 else None
        if cells is not None and len(cells) and np.hypot(*(here - p).T).min() < radius:
            cells = np.asarray(cells, float)
            d = np.hypot(cells[:, None, 0] - here[None, :, 0], cells[:, None, 1] - here[None, :, 1])
            k = int(np.argmax(d.min(axis=1)))
            if d[k].min() >= radius:
                p = (int(cells[k, 0]), int(cells[k, 1]))
        out.append((p, size))
    return out
