"""Frontier cells and frontier clusters (paper: "Frontier Cluster Detection").

A frontier is a FREE cell with at least one UNKNOWN 4-neighbour (cells beyond the border do not
count). Clusters follow the reference code: frontier cells are scanned in row-major order; each
still-unlabelled frontier cell seeds a new cluster, which takes every unlabelled frontier cell
within free-space geodesic distance ``c_max`` (4-connected BFS through FREE cells) of the seed.

Cluster ids
-----------
Without ``previous`` (the default, and what :attr:`CoordinationInput.frontiers` uses), ids are
``0, 1, 2, ...`` in row-major order of the seed cells, as in the reference. Such ids renumber
whenever a cluster appears or vanishes above another one, so a log of several calls is hard to
follow. Pass the clusters of the previous call as ``previous`` (or use
:class:`FrontierTracker`) to keep ids stable:

1. a new cluster inherits the id of the previous cluster it shares most cells with (pairs taken
   in order of decreasing overlap, then new row-major seed order, then lower old id; each old id
   is used once);
2. a still-unmatched new cluster inherits the id of the nearest unused previous cluster whose
   representative lies within ``c_max`` cells (Euclidean) of its own (ties to the lower old id);
3. the rest get fresh ids ``max(previous ids) + 1, ...`` in row-major seed order.

The returned list is always ordered by id. Cluster membership never depends on ``previous``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
from scipy import ndimage

from comres.world.cells import FREE, UNKNOWN, Position

__all__ = ["FrontierCluster", "FrontierTracker", "extract_frontier_clusters", "frontier_mask"]

_CROSS = ndimage.generate_binary_structure(2, 1)


@dataclass(frozen=True, eq=False)
class FrontierCluster:
    """One frontier cluster.

    Attributes
    ----------
    id : int
        Cluster id (row-major seed order unless ids are carried over; see the module notes).
    cells : (N, 2) ndarray of int64
        Member cells ``(row, col)``, row-major.
    centroid : tuple of float
        Mean ``(row, col)`` of the cells.
    representative : (row, col)
        The member cell nearest the centroid (ties to the first row-major).
    """

    id: int
    cells: np.ndarray
    centroid: tuple[float, float]
    representative: Position

    @property
    def size(self) -> int:
        """Number of frontier cells."""
        return int(self.cells.shape[0])


def frontier_mask(grid: np.ndarray) -> np.ndarray:
    """Boolean ``(H, W)`` mask of frontier cells of a belief ``grid`` (int8, ROS codes)."""
    if grid.ndim != 2:
        raise ValueError(f"grid must be 2-D, got shape {grid.shape}")
    unknown = grid == UNKNOWN
    near_unknown = np.zeros_like(unknown)
    near_unknown[1:, :] |= unknown[:-1, :]
    near_unknown[:-1, :] |= unknown[1:, :]
    near_unknown[:, 1:] |= unknown[:, :-1]
    near_unknown[:, :-1] |= unknown[:, 1:]
    result: np.ndarray = (grid == FREE) & near_unknown
    return result


def extract_frontier_clusters(
    grid: np.ndarray,
    *,
    c_max: int = 10,
    previous: Sequence[FrontierCluster] | None = None,
) -> list[FrontierCluster]:
    """Cluster the frontier cells of ``grid``.

    Parameters
    ----------
    grid : (H, W) ndarray of int8
        Belief map with ROS codes.
    c_max : int
        Geodesic distance limit from the seed, in cells (4-connected steps through FREE cells).
    previous : sequence of FrontierCluster, optional
        Clusters of an earlier call on the same grid shape; ids are carried over (module notes).

    Returns
    -------
    list of FrontierCluster
        Ordered by id.
    """
    if grid.ndim != 2:
        raise ValueError(f"grid must be 2-D, got shape {grid.shape}")
    if int(c_max) != c_max or c_max < 0:
        raise ValueError(f"c_max must be a whole number >= 0, got {c_max}")
    c_max = int(c_max)
    fmask = frontier_mask(grid)
    if not fmask.any():
        return []
    free = grid == FREE
    unlabelled = fmask.copy()
    h, w = grid.shape
    clusters: list[FrontierCluster] = []
    for flat in np.flatnonzero(fmask).tolist():
        r, c = divmod(flat, w)
        if not unlabelled[r, c]:
            continue
        r0, r1 = max(0, r - c_max), min(h, r + c_max + 1)
        c0, c1 = max(0, c - c_max), min(w, c + c_max + 1)
        seed = np.zeros((r1 - r0, c1 - c0), dtype=bool)
        seed[r - r0, c - c0] = True
        # c_max steps of 4-connected BFS through free cells = masked binary dilation
        if c_max > 0:
            seed = ndimage.binary_dilation(
                seed, structure=_CROSS, iterations=c_max, mask=free[r0:r1, c0:c1]
            )
        window = unlabelled[r0:r1, c0:c1]
        rows, cols = np.nonzero(seed & window)
        window[rows, cols] = False
        rows += r0
        cols += c0
        n = rows.size
        cr, cc = float(rows.sum()) / n, float(cols.sum()) / n
        k = int(np.argmin((rows - cr) ** 2 + (cols - cc) ** 2))
        clusters.append(
            FrontierCluster(
                id=len(clusters),
                cells=np.column_stack((rows, cols)).astype(np.int64),
                centroid=(cr, cc),
                representative=(int(rows[k]), int(cols[k])),
            )
        )
    if previous:
        clusters = _carry_ids(clusters, previous, grid.shape, c_max)
    return clusters


def _carry_ids(
    clusters: list[FrontierCluster],
    previous: Sequence[FrontierCluster],
    shape: tuple[int, ...],
    c_max: int,
) -> list[FrontierCluster]:
    """Re-number ``clusters`` (ids = list positions) so ids persist from ``previous``."""
    h, w = int(shape[0]), int(shape[1])
    prev_ids = np.array([p.id for p in previous], dtype=np.int64)
    if len(set(prev_ids.tolist())) != prev_ids.size:
        raise ValueError("previous clusters must have distinct ids")
    prev_label = np.full(h * w, -1, dtype=np.int64)
    for k, p in enumerate(previous):
        cells = np.asarray(p.cells, dtype=np.int64).reshape(-1, 2)
        inside = (cells[:, 0] >= 0) & (cells[:, 0] < h) & (cells[:, 1] >= 0) & (cells[:, 1] < w)
        cells = cells[inside]
        prev_label[cells[:, 0] * w + cells[:, 1]] = k
    new_idx = (
        np.concatenate([np.full(c.size, i, dtype=np.int64) for i, c in enumerate(clusters)])
        if clusters
        else np.zeros(0, dtype=np.int64)
    )
    flat = (
        np.concatenate([c.cells[:, 0] * w + c.cells[:, 1] for c in clusters])
        if clusters
        else np.zeros(0, dtype=np.int64)
    )
    old_k = prev_label[flat]
    hit = old_k >= 0
    assigned: dict[int, int] = {}
    used: set[int] = set()
    if hit.any():
        pairs, counts = np.unique(
            np.stack([new_idx[hit], old_k[hit]], axis=1), axis=0, return_counts=True
        )
        order = np.lexsort((prev_ids[pairs[:, 1]], pairs[:, 0], -counts))
        for i, k in pairs[order].tolist():
            if i in assigned or k in used:
                continue
            assigned[i] = int(prev_ids[k])
            used.add(k)
    prev_reps = np.array([p.representative for p in previous], dtype=float)
    for i, c in enumerate(clusters):
        if i in assigned:
            continue
        d2 = ((prev_reps - np.asarray(c.representative, dtype=float)) ** 2).sum(axis=1)
        d2[list(used)] = np.inf
        d2[d2 > c_max**2] = np.inf
        if np.isfinite(d2).any():
            best = np.flatnonzero(d2 == d2.min())
            k = int(best[np.argmin(prev_ids[best])])
            assigned[i] = int(prev_ids[k])
            used.add(k)
    fresh = int(prev_ids.max()) + 1
    out = []
    for i, c in enumerate(clusters):
        if i in assigned:
            new_id = assigned[i]
        else:
            new_id, fresh = fresh, fresh + 1
        out.append(replace(c, id=new_id))
    out.sort(key=lambda c: c.id)
    return out


class FrontierTracker:
    """Frontier clusters with ids kept stable between calls (see the module notes).

    Examples
    --------
    >>> tracker = FrontierTracker(c_max=10)
    >>> clusters = tracker.update(grid)  # doctest: +SKIP
    """

    def __init__(self, *, c_max: int = 10) -> None:
        self.c_max = c_max
        self.previous: list[FrontierCluster] = []
        self._shape: tuple[int, ...] | None = None

    def reset(self) -> None:
        """Forget the previous clusters (ids restart at 0)."""
        self.previous = []
        self._shape = None

    def update(self, grid: np.ndarray) -> list[FrontierCluster]:
        """Clusters of ``grid`` with ids carried over from the previous call."""
        if self._shape is not None and grid.shape != self._shape:
            raise ValueError(f"grid shape changed from {self._shape} to {grid.shape}; call reset()")
        out = extract_frontier_clusters(grid, c_max=self.c_max, previous=self.previous or None)
        self.previous = out
        self._shape = grid.shape
        return out
