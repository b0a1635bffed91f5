"""Fine occupancy pixels to a coarse planning grid: thin-wall-keeping resampling and the
largest free region as a :class:`~comres.world.world.World` (used by
:mod:`comres.world.mapfiles`, whose docstring states the rules)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from scipy import ndimage

from comres.world.cells import FREE, OCCUPIED
from comres.world.world import World

__all__ = ["MAX_SIDE", "resample_blocked", "world_from_blocked"]

#: Default limit on the resampled grid side (cells); larger maps raise ``ValueError``.
MAX_SIDE = 1024


def resample_blocked(
    occupied: np.ndarray,
    factor: float,
    *,
    free: np.ndarray | None = None,
    blocked_fraction: float | None = None,
    min_free_fraction: float = 0.5,
    close_diagonals: bool = True,
) -> np.ndarray:
    """Downsample fine occupancy by ``factor`` pixels per cell, keeping thin walls.

    The coarse grid is anchored at the image's top-left corner and has
    ``ceil(H / factor) x ceil(W / factor)`` cells; pixels beyond the image count as unknown.
    A coarse cell is **blocked** when

    * at least ``k`` of its pixels are occupied (walls), with ``k = max(1, ceil(factor / 2))``
      by default (a 1-pixel wall crossing at least half of the cell blocks it; a few noise
      pixels do not) or ``k = max(1, ceil(blocked_fraction * n))`` for a cell of ``n`` pixels
      (``blocked_fraction=0`` means "any occupied pixel"); or
    * fewer than ``min_free_fraction * n`` of its pixels are free (mostly unknown: the outside
      of the building, unscanned space).

    With ``close_diagonals`` every 2x2 block whose only blocked cells are one diagonal pair gets
    one of its open cells closed (the one with more occupied pixels), repeated until no such
    block is left, so a diagonal wall stays a barrier for 8-connected motion. At
    ``factor == 1`` the input is returned unchanged (blocked = not free).

    Parameters
    ----------
    occupied : (H, W) ndarray of bool
        Wall pixels.
    factor : float
        Pixels per coarse cell side (``cell_size / resolution``), >= 1.
    free : (H, W) ndarray of bool, optional
        Free pixels (default: every pixel that is not occupied).

    Returns
    -------
    (ceil(H/factor), ceil(W/factor)) ndarray of bool
    """
    occ = np.asarray(occupied, dtype=bool)
    if occ.ndim != 2:
        raise ValueError(f"occupancy mask must be 2-D, got shape {occ.shape}")
    fr = ~occ if free is None else np.asarray(free, dtype=bool) & ~occ
    if fr.shape != occ.shape:
        raise ValueError(f"free mask shape {fr.shape} differs from occupied mask {occ.shape}")
    if not (factor >= 1.0 and math.isfinite(factor)):
        raise ValueError(f"resampling factor must be >= 1 pixel per cell, got {factor}")
    if blocked_fraction is not None and not (0.0 <= blocked_fraction <= 1.0):
        raise ValueError(f"blocked_fraction must lie in [0, 1], got {blocked_fraction}")
    if not (0.0 <= min_free_fraction <= 1.0):
        raise ValueError(f"min_free_fraction must lie in [0, 1], got {min_free_fraction}")
    if abs(factor - 1.0) < 1e-9:
        out1: np.ndarray = ~fr
        return out1
    h, w = occ.shape
    nh, nw = math.ceil(h / factor - 1e-9), math.ceil(w / factor - 1e-9)
    r_edges = np.floor(np.arange(nh) * factor + 1e-9).astype(np.int64)
    c_edges = np.floor(np.arange(nw) * factor + 1e-9).astype(np.int64)

    def _count(mask: np.ndarray) -> np.ndarray:
        m = mask.astype(np.int32)
        return np.add.reduceat(np.add.reduceat(m, r_edges, axis=0), c_edges, axis=1)

    occ_n = _count(occ)
    free_n = _count(fr)
    # nominal cell extents (the last row / column may reach beyond the image)
    r_nom = np.floor((np.arange(nh) + 1) * factor + 1e-9).astype(np.int64) - r_edges
    c_nom = np.floor((np.arange(nw) + 1) * factor + 1e-9).astype(np.int64) - c_edges
    n_all = np.outer(r_nom, c_nom)
    if blocked_fraction is None:
        k = np.full(occ_n.shape, max(1, math.ceil(factor / 2 - 1e-9)), dtype=np.int64)
    else:
        k = np.maximum(1, np.ceil(blocked_fraction * n_all - 1e-9)).astype(np.int64)
    out: np.ndarray = (occ_n >= k) | (free_n < min_free_fraction * n_all)
    if close_diagonals:
        out = _close_diagonal_gaps(out, occ_n)
    return out


def _close_diagonal_gaps(blocked: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """Close 2x2 checkerboard gaps (see :func:`resample_blocked`) until none is left.

    A closure can create a new gap next to it, so passes repeat until a pass finds none. Every
    pass blocks at least one open cell and never opens one, so at most ``H * W`` passes run.
    """
    b = np.array(blocked, dtype=bool)
    while True:
        a, bb = b[:-1, :-1], b[:-1, 1:]
        c, d = b[1:, :-1], b[1:, 1:]
        main = a & d & ~bb & ~c  # blocked on the main diagonal, open on the anti-diagonal
        anti = bb & c & ~a & ~d
        if not (main.any() or anti.any()):
            break
        wb, wc = weight[:-1, 1:], weight[1:, :-1]
        wa, wd = weight[:-1, :-1], weight[1:, 1:]
        r, cc = np.nonzero(main)
        pick_b = wb[r, cc] >= wc[r, cc]
        b[r[pick_b], cc[pick_b] + 1] = True
        b[r[~pick_b] + 1, cc[~pick_b]] = True
        r, cc = np.nonzero(anti)
        pick_a = wa[r, cc] >= wd[r, cc]
        b[r[pick_a], cc[pick_a]] = True
        b[r[~pick_a] + 1, cc[~pick_a] + 1] = True
    return b


def world_from_blocked(
    blocked: np.ndarray,
    *,
    name: str,
    cell_size: float,
    meta: dict[str, Any],
    crop: bool = True,
    max_side: int = MAX_SIDE,
) -> World:
    """Keep the largest 8-connected free region of a coarse mask and build the World.

    Other free components become wall; ``meta`` gains ``free_cells``, ``dropped_free_cells``,
    ``dropped_fraction``, ``free_components``, ``crop_offset`` (row, col of the kept window in the
    uncropped grid) and ``shape``. With ``crop`` the grid is cut to the kept region's bounding
    box plus a one-cell wall frame.
    """
    free = ~np.asarray(blocked, dtype=bool)
    h0, w0 = free.shape
    if max(h0, w0) > max_side:
        raise ValueError(
            f"map is too large for the cell size: {h0}x{w0} cells at {cell_size:g} m per cell "
            f"exceeds {max_side} cells per side; choose a larger cell size"
        )
    labels, n = ndimage.label(free, structure=np.ones((3, 3), bool))
    if n == 0:
        raise ValueError(f"map {name} has no free cells at {cell_size:g} m per cell")
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    keep = labels == int(np.argmax(sizes))
    total = int(free.sum())
    kept = int(keep.sum())
    r0, c0 = 0, 0
    if crop:
        rows = np.flatnonzero(keep.any(axis=1))
        cols = np.flatnonzero(keep.any(axis=0))
        r0, r1 = int(rows[0]) - 1, int(rows[-1]) + 2
        c0, c1 = int(cols[0]) - 1, int(cols[-1]) + 2
        keep = np.pad(keep, 1)[r0 + 1 : r1 + 1, c0 + 1 : c1 + 1]
    gt = np.where(keep, FREE, OCCUPIED).astype(np.int8)
    meta = dict(meta)
    meta.update(
        free_cells=kept,
        dropped_free_cells=total - kept,
        dropped_fraction=(total - kept) / total,
        free_components=int(n),
        crop_offset=[r0, c0],
        uncropped_shape=[h0, w0],
        shape=[int(gt.shape[0]), int(gt.shape[1])],
    )
    if "origin" in meta and "source_resolution" in meta:
        # origin of the coarse grid's lower-left corner after anchoring at the image top-left
        ox, oy, yaw = (float(v) for v in meta["origin"])
        img_h = float(meta.get("image_height_m", 0.0))
        top_y = oy + img_h
        meta["grid_origin"] = [ox + c0 * cell_size, top_y - (r0 + gt.shape[0]) * cell_size, yaw]
    return World(gt, name=name, resolution=float(cell_size), meta=meta)
