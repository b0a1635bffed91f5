"""Frontier cells and frontier clusters (paper: "Frontier Cluster Detection").

A frontier is a FREE cell with at least one UNKNOWN 4-neighbour (cells beyond the border do not
count). Clusters follow the reference code: frontier cells are scanned in row-major order; each
still-unlabelled frontier cell seeds a new cluster, which takes every unlabelled frontier cell
within free-space geodesic distance ``c_max`` (4-connected BFS through FREE cells) of the seed.
Cluster ids are therefore assigned in row-major order of their seed cells: 0, 1, 2, ...
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from comres.world.cells import FREE, UNKNOWN, Position

__all__ = ["FrontierCluster", "extract_frontier_clusters", "frontier_mask"]

_CROSS = ndimage.generate_binary_structure(2, 1)


@dataclass(frozen=True, eq=False)
class FrontierCluster:
    """One frontier cluster.

    Attributes
    ----------
    id : int
        Cluster id (row-major seed order).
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


def extract_frontier_clusters(grid: np.ndarray, *, c_max: int = 10) -> list[FrontierCluster]:
    """Cluster the frontier cells of ``grid``.

    Parameters
    ----------
    grid : (H, W) ndarray of int8
        Belief map with ROS codes.
    c_max : int
        Geodesic distance limit from the seed, in cells (4-connected steps through FREE cells).

    Returns
    -------
    list of FrontierCluster
        Ordered by id.
    """
    if c_max < 0:
        raise ValueError(f"c_max must be >= 0, got {c_max}")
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
    return clusters
