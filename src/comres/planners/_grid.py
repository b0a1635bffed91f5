"""Grid shortest paths shared by the classic baselines (AEP+DVC, Hungarian, Burgard).

A :class:`GridGraph` compresses the passable cells of an ``(H, W)`` mask into an 8-connected
sparse graph and runs ``scipy.sparse.csgraph.dijkstra`` on it: one distance field on a 150 x 150
map costs about 2 ms on a slow core, and a multi-source Voronoi partition needs a single call.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import scipy.sparse as sp
from scipy.sparse import csgraph

from comres.world.cells import Position

__all__ = ["GridGraph"]

_OFFSETS8 = ((-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (-1, 1), (1, -1), (1, 1))
#: Per-robot tie-break offset in the Voronoi search (far below one step).
_TIE_EPS = 1e-6


class GridGraph:
    """8-connected graph over the passable cells of a grid.

    Parameters
    ----------
    passable : (H, W) ndarray of bool
        Cells a path may use.
    entry_cost : (H, W) ndarray of float, optional
        Cost factor of entering each cell (default 1 everywhere). A move ``a -> b`` costs
        ``step_length * entry_cost[b]``.
    diagonal : float
        Length of a diagonal step: 1 (unit-cost 8-connectivity, the reference's metric) or
        ``sqrt(2)`` (geometric length).
    """

    def __init__(
        self,
        passable: np.ndarray,
        *,
        entry_cost: np.ndarray | None = None,
        diagonal: float = 1.0,
    ) -> None:
        if passable.ndim != 2:
            raise ValueError(f"passable must be a 2-D mask, got shape {passable.shape}")
        if not diagonal > 0:
            raise ValueError(f"diagonal step length must be positive, got {diagonal}")
        self.passable = np.asarray(passable, dtype=bool)
        self.shape = (int(passable.shape[0]), int(passable.shape[1]))
        h, w = self.shape
        self.cells = np.flatnonzero(self.passable)
        self.node_of = np.full(h * w, -1, dtype=np.int64)
        self.node_of[self.cells] = np.arange(self.cells.size)
        n = int(self.cells.size)
        self.n_nodes = n
        # CSR built directly: row = node, up to 8 neighbours in a fixed order (no sorting).
        padded = np.full((h + 2, w + 2), -1, dtype=np.int64)
        padded[1:-1, 1:-1] = self.node_of.reshape(h, w)
        rows, cols = np.divmod(self.cells, w)
        nbs = np.empty((n, 8), dtype=np.int64)
        lengths = np.empty(8)
        for k, (dr, dc) in enumerate(_OFFSETS8):
            nbs[:, k] = padded[rows + 1 + dr, cols + 1 + dc]
            lengths[k] = diagonal if dr and dc else 1.0
        valid = nbs >= 0
        weights = np.broadcast_to(lengths, (n, 8))
        if entry_cost is not None:
            cost = np.asarray(entry_cost, dtype=np.float64).ravel()
            weights = weights * cost[self.cells[np.where(valid, nbs, 0)]]
        self._indptr = np.concatenate([[0], np.cumsum(valid.sum(axis=1))]).astype(np.int64)
        self._indices = nbs[valid]
        self._data = np.ascontiguousarray(weights[valid], dtype=np.float64)
        self.graph = sp.csr_matrix((self._data, self._indices, self._indptr), shape=(n, n))

    def _nodes(self, cells: Sequence[Position]) -> np.ndarray:
        h, w = self.shape
        arr = np.asarray(cells, dtype=np.int64).reshape(-1, 2)
        inside = (arr[:, 0] >= 0) & (arr[:, 0] < h) & (arr[:, 1] >= 0) & (arr[:, 1] < w)
        if not inside.all():
            raise ValueError(f"cells outside the {h}x{w} grid: {arr[~inside].tolist()}")
        nodes: np.ndarray = self.node_of[arr[:, 0] * w + arr[:, 1]]
        return nodes

    def distances(self, sources: Sequence[Position]) -> np.ndarray:
        """Shortest-path cost from each source to every cell.

        Returns
        -------
        (N, H, W) ndarray of float64
            ``inf`` where unreachable, off the passable set, or when the source itself is not
            passable.
        """
        h, w = self.shape
        nodes = self._nodes(sources)
        out = np.full((nodes.size, h * w), np.inf)
        ok = np.flatnonzero(nodes >= 0)
        if ok.size and self.n_nodes:
            d = csgraph.dijkstra(self.graph, directed=True, indices=nodes[ok])
            out[np.ix_(ok, self.cells)] = d
        return out.reshape(nodes.size, h, w)

    def voronoi(self, seeds: Sequence[Position]) -> np.ndarray:
        """Multi-source geodesic partition of the passable cells.

        Every passable cell goes to the seed with the shortest path; ties go to the lower seed
        index; a seed always owns its own cell (even when it is not passable); cells no seed
        reaches get -1.

        Returns
        -------
        (H, W) ndarray of int64
        """
        h, w = self.shape
        labels = np.full(h * w, -1, dtype=np.int64)
        nodes = self._nodes(seeds)
        ok = np.flatnonzero(nodes >= 0)
        if ok.size:
            # One virtual node per seed, joined to its cell by a tiny, index-increasing weight:
            # a single min-only Dijkstra then breaks equal-distance ties to the lower index.
            n = self.n_nodes
            k = ok.size
            virt = n + np.arange(k)
            eps = _TIE_EPS * (1.0 + np.arange(k))
            indptr = np.concatenate([self._indptr, self._indptr[-1] + np.arange(1, k + 1)])
            indices = np.concatenate([self._indices, nodes[ok]])
            data = np.concatenate([self._data, eps])
            g = sp.csr_matrix((data, indices, indptr), shape=(n + k, n + k))
            _, _, src = csgraph.dijkstra(
                g, directed=True, indices=virt, min_only=True, return_predecessors=True
            )
            src = src[:n]
            reached = src >= 0
            labels[self.cells[reached]] = ok[src[reached] - n]
        arr = np.asarray(seeds, dtype=np.int64).reshape(-1, 2)
        labels[arr[:, 0] * w + arr[:, 1]] = np.arange(arr.shape[0])
        return labels.reshape(h, w)
