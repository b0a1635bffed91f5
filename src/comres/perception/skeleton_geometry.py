"""Grid helpers of :mod:`comres.perception.skeleton`: the pruned skeleton pixel graph,
clearance, door-like pinches, and the geodesic attachment of frontier clusters to branches."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from comres.world.cells import OCCUPIED, Position

if TYPE_CHECKING:
    from comres.perception.frontiers import FrontierCluster

__all__ = [
    "attach_frontiers",
    "clearance_map",
    "pinched_cells",
    "pixel_neighbours",
    "pixel_pairs",
    "representative_cell",
]

_SQRT2 = math.sqrt(2.0)


def pixel_neighbours(p: Position, members: set[Position]) -> list[Position]:
    """Neighbours of cell ``p`` among ``members`` in the pruned 8-adjacency (see
    :func:`pixel_pairs`): orthogonal ones first, then diagonals not cut past a member."""
    r, c = p
    orth = [(r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)]
    out = [q for q in orth if q in members]
    for dr in (-1, 1):
        for dc in (-1, 1):
            q = (r + dr, c + dc)
            if q in members and (r + dr, c) not in members and (r, c + dc) not in members:
                out.append(q)
    return out


def pixel_pairs(skel: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Flat index pairs ``(p, q)`` of adjacent skeleton cells (pruned 8-adjacency) and weights."""
    h, w = skel.shape
    ps, qs, ws = [], [], []
    pad = np.zeros((h + 2, w + 2), dtype=bool)
    pad[1:-1, 1:-1] = skel
    core = pad[1:-1, 1:-1]
    flat = np.arange(h * w).reshape(h, w)
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        other = pad[1 + dr : 1 + dr + h, 1 + dc : 1 + dc + w]
        ok = core & other
        if dr and dc:
            ok &= ~pad[2 : 2 + h, 1 : 1 + w]  # (r+1, c)
            ok &= ~pad[1 : 1 + h, 1 + dc : 1 + dc + w]  # (r, c+dc)
        rr, cc = np.nonzero(ok)
        ps.append(flat[rr, cc])
        qs.append(flat[rr + dr, cc + dc])
        ws.append(np.full(rr.size, _SQRT2 if (dr and dc) else 1.0))
    return np.concatenate(ps), np.concatenate(qs), np.concatenate(ws)


def clearance_map(grid: np.ndarray) -> np.ndarray:
    """Euclidean distance in cells from every cell to the nearest OCCUPIED cell, ``(H, W)``
    float (``inf`` everywhere when there is no occupied cell)."""
    occ = grid == OCCUPIED
    if not occ.any():
        return np.full(grid.shape, np.inf)
    out: np.ndarray = ndimage.distance_transform_edt(~occ)
    return out


def pinched_cells(grid: np.ndarray, door_width: int) -> np.ndarray:
    """Cells pinched along a row or a column (opening <= door_width, passage open across)."""
    occ = grid == OCCUPIED
    h, w = grid.shape
    k = door_width
    pad = np.zeros((h + 2 * k, w + 2 * k), dtype=bool)
    pad[k:-k, k:-k] = occ

    def shifted(dr: int, dc: int) -> np.ndarray:
        return pad[k + dr : k + dr + h, k + dc : k + dc + w]

    out = np.zeros((h, w), dtype=bool)
    for axis, (ar, ac) in enumerate(((0, 1), (1, 0))):
        big = np.int64(10 * k)
        d_neg = np.full((h, w), big)
        d_pos = np.full((h, w), big)
        for i in range(k, 0, -1):
            d_neg = np.where(shifted(-ar * i, -ac * i), i, d_neg)
            d_pos = np.where(shifted(ar * i, ac * i), i, d_pos)
        narrow = (d_neg + d_pos - 1) <= k
        pr, pc = (1, 0) if axis == 0 else (0, 1)  # perpendicular direction
        open_across = ~shifted(pr, pc) & ~shifted(-pr, -pc)
        out |= narrow & open_across
    return out & ~occ


def representative_cell(cells: np.ndarray) -> Position:
    """The cell of ``cells`` ``(k, 2)`` nearest their mean (ties to the first listed)."""
    if cells.shape[0] == 1:
        return (int(cells[0, 0]), int(cells[0, 1]))
    mean = cells.mean(axis=0)
    k = int(np.argmin(((cells - mean) ** 2).sum(axis=1)))
    return (int(cells[k, 0]), int(cells[k, 1]))


def attach_frontiers(
    frontiers: Sequence[FrontierCluster],
    offset: tuple[int, int],
    branch_labels: np.ndarray,
    free: np.ndarray,
    n_b: int,
) -> tuple[dict[int, int], dict[int, float], list[list[int]]]:
    """Nearest branch of each representative: multi-source geodesic search, Euclidean fallback.

    ``branch_labels`` and ``free`` are the cropped arrays; ``offset`` is the crop's corner.
    """
    fb: dict[int, int] = {}
    fd: dict[int, float] = {}
    per_branch: list[list[int]] = [[] for _ in range(n_b)]
    if not frontiers:
        return fb, fd, per_branch
    if n_b == 0:
        for fc in frontiers:
            fb[fc.id] = -1
            fd[fc.id] = math.inf
        return fb, fd, per_branch
    h, w = free.shape
    reps = np.array([fc.representative for fc in frontiers], dtype=np.int64) - np.array(offset)
    if (reps < 0).any() or (reps[:, 0] >= h).any() or (reps[:, 1] >= w).any():
        raise ValueError("a frontier representative lies outside the known part of the grid")
    # 4-connected graph over free cells, unit weights.
    flat_free = np.flatnonzero(free.ravel())
    local = np.full(h * w, -1, dtype=np.int64)
    local[flat_free] = np.arange(flat_free.size)
    rr, cc = np.nonzero(free[:, :-1] & free[:, 1:])
    dr, dc = np.nonzero(free[:-1, :] & free[1:, :])
    ea = local[np.concatenate([rr * w + cc, dr * w + dc])]
    eb = local[np.concatenate([rr * w + cc + 1, (dr + 1) * w + dc])]
    n = flat_free.size
    graph = coo_matrix((np.ones(ea.size), (ea, eb)), shape=(n, n)).tocsr()
    src_flat = np.flatnonzero((branch_labels >= 0).ravel())
    dist, _, origin = dijkstra(
        graph,
        directed=False,
        indices=local[src_flat],
        unweighted=True,
        min_only=True,
        return_predecessors=True,
    )
    rep_local = local[reps[:, 0] * w + reps[:, 1]]
    safe = np.maximum(rep_local, 0)
    got_d = np.where(rep_local >= 0, dist[safe], np.inf)
    got_o = np.where(rep_local >= 0, origin[safe], -9999)
    src_rc = np.stack(np.divmod(src_flat, w), axis=1)
    for k, fc in enumerate(frontiers):
        if np.isfinite(got_d[k]) and got_o[k] >= 0:
            b = int(branch_labels.ravel()[int(flat_free[int(got_o[k])])])
            fd[fc.id] = float(got_d[k])
        else:  # not connected to any branch: nearest branch cell (Euclidean, first row-major)
            d2 = ((src_rc - reps[k]) ** 2).sum(axis=1)
            j = int(np.argmin(d2))
            b = int(branch_labels.ravel()[int(src_flat[j])])
            fd[fc.id] = float(math.sqrt(float(d2[j])))
        fb[fc.id] = b
        per_branch[b].append(fc.id)
    return fb, fd, per_branch
