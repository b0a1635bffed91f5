"""RACER's hierarchical grid (HGrid) on an occupancy grid, and exact grid distances.

The HGrid follows RACER's ``uniform_grid.cpp`` / ``hgrid.cpp`` (see ``docs/baselines-racer.md``):
exactly two levels; level 1 tiles the map with ``n = ceil(len / cell_size)`` cells per axis at
integer boundaries ``round(k * len / n)``; every level-1 cell has exactly four level-2 children
(its halves on both axes). Ids: level 1 row-major ``0 .. N1-1``; level 2 ``N1 + fine_id`` with the
fine grid ``(2 n_r) x (2 n_c)`` row-major. A level-1 cell *splits* (becomes inactive, its four
children active) once it holds more than ``min_free`` known-free cells; level-2 cells never split.
A cell is *relevant* when it holds at least ``min_unknown`` counted unknown cells or a frontier
cluster representative.

Distances are exact geodesic step counts on an 8-connected grid with unit move cost through
FREE and UNKNOWN cells (RACER's optimistic A*), OCCUPIED impassable, diagonal moves allowed
between corner-touching walls (as the simulator's motion model). :func:`pairwise_steps` runs one
breadth-first wave from *all* points at once, keeping the set of sources that reached a cell as
a bit set (64 sources per ``uint64`` word), so the cost grows with the longest distance, not
with the number of points.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from comres.perception.frontiers import frontier_mask
from comres.world.cells import FREE, OCCUPIED, UNKNOWN, Position

__all__ = [
    "UNREACHABLE",
    "CellStats",
    "HGrid",
    "explorable_unknown",
    "pairwise_steps",
    "pairwise_steps_tcod",
]

#: Distance (steps) reported between points that cannot reach each other.
UNREACHABLE = 1_000_000

_ALL_BITS = np.uint64(0xFFFFFFFFFFFFFFFF)


def _check_points(passable: np.ndarray, points: np.ndarray) -> np.ndarray:
    if passable.ndim != 2:
        raise ValueError(f"passable must be a 2-D mask, got shape {passable.shape}")
    pts = np.asarray(points, dtype=np.int64).reshape(-1, 2)
    h, w = passable.shape
    inside = (pts[:, 0] >= 0) & (pts[:, 0] < h) & (pts[:, 1] >= 0) & (pts[:, 1] < w)
    if not inside.all():
        raise ValueError(f"points must lie inside the {h}x{w} grid")
    return pts


def pairwise_steps(passable: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Geodesic step counts between every pair of ``points``.

    Parameters
    ----------
    passable : (H, W) ndarray of bool
        Cells a robot may enter. The points themselves are always treated as passable.
    points : (N, 2) array_like of int
        ``(row, col)`` cells; duplicates allowed.

    Returns
    -------
    (N, N) ndarray of int64
        ``D[i, j]`` = fewest 8-connected unit moves from point i to point j through passable
        cells; :data:`UNREACHABLE` when there is no path. Symmetric, zero diagonal.
    """
    pts = _check_points(passable, points)
    k = int(pts.shape[0])
    dist = np.full((k, k), UNREACHABLE, dtype=np.int64)
    if k == 0:
        return dist
    h, w = passable.shape
    nw = (k + 63) // 64
    mask = passable.astype(bool, copy=True)
    mask[pts[:, 0], pts[:, 1]] = True
    pm = np.where(mask, _ALL_BITS, np.uint64(0))
    reached = np.zeros((nw, h, w), dtype=np.uint64)
    for i in range(k):
        reached[i // 64, pts[i, 0], pts[i, 1]] |= np.uint64(1) << np.uint64(i % 64)
    tr, tc = pts[:, 0], pts[:, 1]
    found = np.zeros((k, k), dtype=bool)  # found[target, source]

    def record(bits: np.ndarray, t: int) -> None:
        # bits: (nw, k) words of sources newly reaching each target
        # explicit little-endian words, so bit i of word w is source 64 w + i on any machine
        words = np.ascontiguousarray(bits.T).astype("<u8", copy=False)
        by = words.view(np.uint8).reshape(k, nw * 8)
        new = np.unpackbits(by, axis=1, bitorder="little")[:, :k].astype(bool) & ~found
        if new.any():
            found[new] = True
            dist.T[new] = t

    record(reached[:, tr, tc], 0)
    grown = np.empty_like(reached)
    tmp = np.empty_like(reached)
    t = 0
    while not found.all():
        t += 1
        np.copyto(grown, reached)
        grown[:, 1:, :] |= reached[:, :-1, :]
        grown[:, :-1, :] |= reached[:, 1:, :]
        np.copyto(tmp, grown)
        grown[:, :, 1:] |= tmp[:, :, :-1]
        grown[:, :, :-1] |= tmp[:, :, 1:]
        grown &= pm
        at_targets = grown[:, tr, tc] ^ reached[:, tr, tc]
        if at_targets.any():
            record(at_targets, t)
        if np.array_equal(grown, reached):
            break
        reached, grown = grown, reached
    return dist


def pairwise_steps_tcod(passable: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Same result as :func:`pairwise_steps`, one ``tcod.path.dijkstra2d`` field per point.

    Slower for many points; kept as an independent cross-check and as an option.
    """
    import tcod.path

    pts = _check_points(passable, points)
    k = int(pts.shape[0])
    out = np.full((k, k), UNREACHABLE, dtype=np.int64)
    mask = passable.astype(bool, copy=True)
    if k:
        mask[pts[:, 0], pts[:, 1]] = True
    cost = mask.astype(np.int32)
    big = np.iinfo(np.int32).max
    for i in range(k):
        field = np.full(mask.shape, big, dtype=np.int32)
        field[pts[i, 0], pts[i, 1]] = 0
        tcod.path.dijkstra2d(field, cost, 1, 1, out=field)
        row = field[pts[:, 0], pts[:, 1]].astype(np.int64)
        row[row == big] = UNREACHABLE
        out[i] = row
    return out


def explorable_unknown(grid: np.ndarray, depth: int = 5) -> np.ndarray:
    """UNKNOWN cells within 8-connected distance ``depth`` (through UNKNOWN) of a frontier cell.

    Parameters
    ----------
    grid : (H, W) ndarray of int8
        Belief map (ROS codes).
    depth : int
        BFS depth in cells; ``depth < 0`` counts every UNKNOWN cell (RACER's literal count).

    Returns
    -------
    (H, W) ndarray of bool
    """
    unknown = grid == UNKNOWN
    if depth < 0:
        return unknown
    seeds = frontier_mask(grid)
    if depth == 0 or not seeds.any():
        return np.zeros_like(unknown)
    grown = ndimage.binary_dilation(
        seeds, structure=np.ones((3, 3), dtype=bool), iterations=depth, mask=unknown | seeds
    )
    out: np.ndarray = grown & unknown
    return out


@dataclass(frozen=True, eq=False)
class CellStats:
    """Per-cell counts of one map, for every HGrid cell (active or not).

    Attributes
    ----------
    unknown : (N,) ndarray of int64
        Counted unknown cells (see ``unknown_mode``).
    free : (N,) ndarray of int64
        Known-free cells.
    reps : (N,) ndarray of int64
        Frontier cluster representatives inside the cell.
    centroid : (N, 2) ndarray of float
        Mean ``(row, col)`` of the counted unknown cells; the geometric centre when none.
    passable : (H, W) ndarray of bool
        Cells that are not OCCUPIED in the map the stats came from.
    """

    unknown: np.ndarray
    free: np.ndarray
    reps: np.ndarray
    centroid: np.ndarray
    passable: np.ndarray


def _integral(mask: np.ndarray) -> np.ndarray:
    s = np.zeros((mask.shape[0] + 1, mask.shape[1] + 1), dtype=np.float64)
    s[1:, 1:] = np.cumsum(np.cumsum(mask, axis=0, dtype=np.float64), axis=1)
    return s


class HGrid:
    """Two-level RACER HGrid over an ``(H, W)`` map.

    Parameters
    ----------
    shape : (H, W)
        Map shape in cells.
    cell_size : int
        Nominal level-1 cell side in cells (default 10 = the sensor range).
    min_free_frac : float
        Split when known free > ``ceil(min_free_frac * area)`` of a level-1 cell.
    min_unknown_frac : float
        Relevant when counted unknown >= ``ceil(min_unknown_frac * (cell_size / 2) ** 2)``.
    unknown_depth : int
        Depth of :func:`explorable_unknown`; negative counts all unknown cells.
    """

    def __init__(
        self,
        shape: tuple[int, int],
        *,
        cell_size: int = 10,
        min_free_frac: float = 0.076,
        min_unknown_frac: float = 0.40,
        unknown_depth: int = 5,
    ) -> None:
        h, w = int(shape[0]), int(shape[1])
        if h < 1 or w < 1:
            raise ValueError(f"shape must be positive, got {shape}")
        if int(cell_size) != cell_size or cell_size < 2:
            raise ValueError(f"cell_size must be an integer >= 2, got {cell_size}")
        if not (0 <= min_free_frac <= 1 and 0 <= min_unknown_frac <= 4):
            raise ValueError("min_free_frac must lie in [0, 1] and min_unknown_frac in [0, 4]")
        self.shape = (h, w)
        self.cell_size = int(cell_size)
        self.unknown_depth = int(unknown_depth)
        n_r, n_c = math.ceil(h / cell_size), math.ceil(w / cell_size)
        self.n1_rows, self.n1_cols = n_r, n_c
        rb = [(2 * k * h + n_r) // (2 * n_r) for k in range(n_r + 1)]
        cb = [(2 * k * w + n_c) // (2 * n_c) for k in range(n_c + 1)]
        # fine boundaries: each coarse interval split at its midpoint
        frb = [v for i in range(n_r) for v in (rb[i], (rb[i] + rb[i + 1] + 1) // 2)] + [h]
        fcb = [v for j in range(n_c) for v in (cb[j], (cb[j] + cb[j + 1] + 1) // 2)] + [w]
        self.n1 = n_r * n_c
        n2 = 4 * self.n1
        self.n_cells = self.n1 + n2
        i1, j1 = np.divmod(np.arange(self.n1), n_c)
        i2, j2 = np.divmod(np.arange(n2), 2 * n_c)
        rb_a, cb_a, frb_a, fcb_a = map(np.asarray, (rb, cb, frb, fcb))
        self.r0 = np.concatenate([rb_a[i1], frb_a[i2]]).astype(np.int64)
        self.r1 = np.concatenate([rb_a[i1 + 1], frb_a[i2 + 1]]).astype(np.int64)
        self.c0 = np.concatenate([cb_a[j1], fcb_a[j2]]).astype(np.int64)
        self.c1 = np.concatenate([cb_a[j1 + 1], fcb_a[j2 + 1]]).astype(np.int64)
        self.level = np.concatenate([np.ones(self.n1, np.int64), np.full(n2, 2, np.int64)])
        #: level-1 ancestor of every cell (itself for level 1)
        self.coarse = np.concatenate([np.arange(self.n1), (i2 // 2) * n_c + j2 // 2])
        self.children = np.empty((self.n1, 4), dtype=np.int64)
        for a, (di, dj) in enumerate(((0, 0), (0, 1), (1, 0), (1, 1))):
            self.children[:, a] = self.n1 + (2 * i1 + di) * (2 * n_c) + (2 * j1 + dj)
        self.area = (self.r1 - self.r0) * (self.c1 - self.c0)
        self.min_free = np.ceil(min_free_frac * self.area).astype(np.int64)
        self.min_unknown = math.ceil(min_unknown_frac * (cell_size / 2) ** 2)
        self.active = np.zeros(self.n_cells, dtype=bool)
        self.active[: self.n1] = True
        # only non-degenerate cells take part (a 1-row map has empty fine halves)
        self._valid = self.area > 0

    # ------------------------------------------------------------------ statistics
    def compute_stats(self, grid: np.ndarray, reps: np.ndarray) -> CellStats:
        """Count unknown / free cells and representatives of every cell on ``grid``.

        Parameters
        ----------
        grid : (H, W) ndarray of int8
        reps : (K, 2) array_like of int
            Frontier cluster representatives ``(row, col)``.
        """
        if grid.shape != self.shape:
            raise ValueError(f"grid shape {grid.shape} does not match the HGrid {self.shape}")
        unk = explorable_unknown(grid, self.unknown_depth)
        rows, cols = np.indices(self.shape)
        s_u = _integral(unk)
        s_ur = _integral(np.where(unk, rows, 0))
        s_uc = _integral(np.where(unk, cols, 0))
        s_f = _integral(grid == FREE)
        rep_mask = np.zeros(self.shape, dtype=np.float64)
        rp = np.asarray(reps, dtype=np.int64).reshape(-1, 2)
        if rp.size:
            np.add.at(rep_mask, (rp[:, 0], rp[:, 1]), 1.0)
        s_r = _integral(rep_mask)

        def box(s: np.ndarray) -> np.ndarray:
            out: np.ndarray = (
                s[self.r1, self.c1]
                - s[self.r0, self.c1]
                - s[self.r1, self.c0]
                + s[self.r0, self.c0]
            )
            return out

        n_unk = np.rint(box(s_u)).astype(np.int64)
        safe = np.maximum(n_unk, 1)
        centre = np.stack([(self.r0 + self.r1 - 1) / 2.0, (self.c0 + self.c1 - 1) / 2.0], axis=1)
        cent = np.stack([box(s_ur) / safe, box(s_uc) / safe], axis=1)
        cent = np.where((n_unk > 0)[:, None], cent, centre)
        return CellStats(
            unknown=n_unk,
            free=np.rint(box(s_f)).astype(np.int64),
            reps=np.rint(box(s_r)).astype(np.int64),
            centroid=cent,
            passable=grid != OCCUPIED,
        )

    def apply_splits(self, stats: CellStats) -> list[int]:
        """Split every active level-1 cell with more than ``min_free`` known-free cells.

        Returns the ids of the cells split now, ascending.
        """
        lvl1 = self.active[: self.n1] & (stats.free[: self.n1] > self.min_free[: self.n1])
        split = np.flatnonzero(lvl1)
        if split.size:
            self.active[split] = False
            kids = self.children[split].ravel()
            self.active[kids[self._valid[kids]]] = True
        return [int(c) for c in split]

    def relevant(self, stats: CellStats) -> np.ndarray:
        """``(N,)`` bool: active cells with enough unknown or a representative inside."""
        out: np.ndarray = (
            self.active & self._valid & ((stats.unknown >= self.min_unknown) | (stats.reps > 0))
        )
        return out

    def anchor(self, stats: CellStats, cell: int) -> Position:
        """The passable cell of ``cell`` nearest its unknown centroid (ties row-major).

        Falls back to the clamped centroid when the cell holds no passable cell.
        """
        r0, r1, c0, c1 = (int(v[cell]) for v in (self.r0, self.r1, self.c0, self.c1))
        sub = stats.passable[r0:r1, c0:c1]
        cr, cc = stats.centroid[cell]
        if not sub.any():
            return (min(max(round(cr), r0), r1 - 1), min(max(round(cc), c0), c1 - 1))
        rr, cc_ = np.nonzero(sub)
        d2 = (rr + r0 - cr) ** 2 + (cc_ + c0 - cc) ** 2
        k = int(np.argmin(d2))
        return (int(rr[k] + r0), int(cc_[k] + c0))

    def cell_of(self, points: np.ndarray, cells: np.ndarray) -> np.ndarray:
        """For each point, the index into ``cells`` of the cell containing it, else -1."""
        pts = np.asarray(points, dtype=np.int64).reshape(-1, 2)
        cl = np.asarray(cells, dtype=np.int64)
        if not pts.size or not cl.size:
            return np.full(pts.shape[0], -1, dtype=np.int64)
        inside = (
            (pts[:, None, 0] >= self.r0[cl][None])
            & (pts[:, None, 0] < self.r1[cl][None])
            & (pts[:, None, 1] >= self.c0[cl][None])
            & (pts[:, None, 1] < self.c1[cl][None])
        )
        idx = np.where(inside.any(axis=1), inside.argmax(axis=1), -1)
        return idx.astype(np.int64)
