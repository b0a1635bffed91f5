"""Topological skeleton of the known free space and its graph (paper: "Topological Skeleton
Analysis").

The skeleton is the Zhang–Suen thinning of ``grid == FREE`` (scikit-image). The graph is built on
the skeleton's *pixel graph*: 8-adjacency between skeleton cells, except that a diagonal step is
dropped when one of the two cells it cuts past is also a skeleton cell (the orthogonal path
already joins them; this keeps staircase lines from looking like junctions).

- **Junctions**: 8-connected groups of skeleton cells with pixel degree >= 3 (one node per group).
- **End points**: skeleton cells with pixel degree 1; **isolated** cells (degree 0) are nodes of
  their own with no branch.
- **Branches**: connected components of the remaining skeleton cells; each joins the nodes it
  touches (two for an ordinary branch, one for a loop back to the same junction, none for a
  closed cycle). ``length`` is the polyline length in cells (1 per orthogonal, sqrt(2) per
  diagonal step), including the steps onto the junctions it joins.
- **Clearance**: Euclidean distance (cells) from a cell to the nearest OCCUPIED cell (unknown
  space does not count as an obstacle, so a door into unexplored space still reads as narrow).
- **Door-like narrowings** ("doors"): skeleton cells that are pinched along a row or a column (an
  occupied cell on both sides, opening at most ``door_width`` cells, the perpendicular
  neighbours not occupied) and whose clearance is at most ``narrow_ratio`` times the largest
  clearance within ``neighbourhood`` cells. 8-connected door cells form one door, represented by
  its narrowest cell (ties row-major).
- **Room entrances**: junctions that contain a door cell or that end a branch passing through a
  door (the junction where the way into a room, or between rooms, leaves the skeleton). In the
  generated buildings, where every room hangs off the corridor or a neighbour through a door,
  most junctions qualify; :attr:`SkeletonBranch.doors` tells which branch leads through which
  door, and :attr:`SkeletonNode.doors` which doors make a junction an entrance.
- **Frontier attachment**: each frontier cluster hangs off the branch nearest its representative
  by geodesic distance (4-connected unit steps through FREE cells, one multi-source Dijkstra
  search from every branch cell; ties go to whichever source the solver settles first,
  deterministically); clusters not connected to any branch fall back to the nearest branch cell
  by Euclidean distance.

Everything is computed on the bounding box of the known cells plus one cell (exact, because all
other cells are unknown); :attr:`SkeletonGraph.clearance` is ``inf`` outside that box.

Ids: nodes are numbered junctions first, then end points, then isolated cells, each in
row-major order of their first cell; branches in row-major order of their first cell.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from skimage.morphology import skeletonize

from comres.perception.skeleton_geometry import (
    attach_frontiers,
    clearance_map,
    pinched_cells,
    pixel_neighbours,
    pixel_pairs,
    representative_cell,
)
from comres.world.cells import FREE, UNKNOWN, Position

if TYPE_CHECKING:
    from comres.perception.frontiers import FrontierCluster

__all__ = [
    "SkeletonBranch",
    "SkeletonGraph",
    "SkeletonNode",
    "build_skeleton_graph",
    "skeletonize_free",
]

NodeKind = Literal["junction", "end", "isolated"]
_SQRT2 = math.sqrt(2.0)
_EIGHT = np.ones((3, 3), dtype=bool)


def skeletonize_free(grid: np.ndarray) -> np.ndarray:
    """Zhang–Suen skeleton of ``grid == FREE``; ``(H, W)`` bool."""
    if grid.ndim != 2:
        raise ValueError(f"grid must be 2-D, got shape {grid.shape}")
    out: np.ndarray = skeletonize(grid == FREE)
    return out


@dataclass(frozen=True, eq=False)
class SkeletonNode:
    """A junction, end point or isolated skeleton cell.

    Attributes
    ----------
    id : int
    kind : {"junction", "end", "isolated"}
    cells : (k, 2) ndarray of int64
        Skeleton cells of the node (several for a thick junction), row-major.
    position : (row, col)
        The node cell nearest the mean of ``cells`` (ties row-major).
    clearance : float
        Clearance at ``position`` in cells.
    branches : tuple of int
        Ids of the branches that touch the node.
    is_entrance : bool
        Whether the junction is a room entrance (see the module notes).
    doors : tuple of (row, col)
        The doors that make it an entrance.
    """

    id: int
    kind: NodeKind
    cells: np.ndarray
    position: Position
    clearance: float
    branches: tuple[int, ...] = ()
    is_entrance: bool = False
    doors: tuple[Position, ...] = ()


@dataclass(frozen=True, eq=False)
class SkeletonBranch:
    """A chain of skeleton cells between nodes.

    Attributes
    ----------
    id : int
    cells : (n, 2) ndarray of int64
        Cells of the branch, row-major (use :meth:`SkeletonGraph.ordered_cells` for a walk).
    nodes : tuple of int
        Node ids it joins (sorted; length 2, 1 for a loop, 0 for a closed cycle).
    length : float
        Polyline length in cells, including the steps onto its junctions.
    min_clearance : float
        Smallest clearance along the branch, in cells.
    doors : tuple of (row, col)
        Doors the branch passes through.
    frontiers : tuple of int
        Ids of the frontier clusters that hang off this branch.
    """

    id: int
    cells: np.ndarray
    nodes: tuple[int, ...]
    length: float
    min_clearance: float
    doors: tuple[Position, ...] = ()
    frontiers: tuple[int, ...] = ()


@dataclass(frozen=True, eq=False)
class SkeletonGraph:
    """The skeleton as a graph of nodes and branches (see the module notes).

    Attributes
    ----------
    skeleton : (H, W) bool
    nodes, branches : tuples ordered by id
    node_labels, branch_labels : (H, W) int32
        Node / branch id of every skeleton cell, -1 elsewhere.
    clearance : (H, W) float
        Distance to the nearest occupied cell, in cells.
    doors : tuple of (row, col)
        Representative cell of every door-like narrowing.
    frontier_branch : dict of int to int
        Cluster id -> branch id (-1 when the skeleton has no branch).
    frontier_distance : dict of int to float
        Cluster id -> distance from the representative to that branch, in cells (geodesic
        4-connected steps, or Euclidean for the fallback).
    """

    skeleton: np.ndarray
    nodes: tuple[SkeletonNode, ...]
    branches: tuple[SkeletonBranch, ...]
    node_labels: np.ndarray
    branch_labels: np.ndarray
    clearance: np.ndarray
    doors: tuple[Position, ...]
    frontier_branch: dict[int, int] = field(default_factory=dict)
    frontier_distance: dict[int, float] = field(default_factory=dict)

    @property
    def junctions(self) -> tuple[SkeletonNode, ...]:
        """Nodes of kind ``junction``."""
        return tuple(n for n in self.nodes if n.kind == "junction")

    @property
    def end_points(self) -> tuple[SkeletonNode, ...]:
        """Nodes of kind ``end``."""
        return tuple(n for n in self.nodes if n.kind == "end")

    @property
    def entrances(self) -> tuple[SkeletonNode, ...]:
        """Junctions flagged as room entrances."""
        return tuple(n for n in self.nodes if n.is_entrance)

    def branch_at(self, pos: Position) -> int:
        """Branch id of skeleton cell ``pos`` (-1 if it is not a branch cell)."""
        return int(self.branch_labels[pos])

    def ordered_cells(self, branch_id: int) -> np.ndarray:
        """The cells of a branch as a walk from one end to the other, ``(n, 2)`` int64.

        The walk starts at the cell next to the lower node id (or at an end point) and follows
        the pixel graph; for a closed cycle it starts at the first row-major cell.
        """
        br = self.branches[branch_id]
        cells = [(int(r), int(c)) for r, c in br.cells]
        if len(cells) <= 1:
            return br.cells.copy()
        members = set(cells)
        nbrs = {p: pixel_neighbours(p, members) for p in cells}
        ends = [p for p in cells if len(nbrs[p]) <= 1]
        if ends and br.nodes:
            first = self.nodes[br.nodes[0]]
            ncells = {(int(r), int(c)) for r, c in first.cells}
            touching = [p for p in ends if p in ncells or pixel_neighbours(p, ncells)]
            start = touching[0] if touching else ends[0]
        else:
            start = ends[0] if ends else cells[0]
        walk = [start]
        seen = {start}
        while True:
            nxt = [q for q in nbrs[walk[-1]] if q not in seen]
            if not nxt:
                break
            walk.append(nxt[0])
            seen.add(nxt[0])
        walk.extend(p for p in cells if p not in seen)
        return np.asarray(walk, dtype=np.int64)

    def to_networkx(self) -> Any:
        """A ``networkx.MultiGraph``: nodes carry ``kind, position, clearance, is_entrance``;
        edges (one per branch with two nodes or a loop, key = branch id) carry ``branch,
        length, frontiers, doors``."""
        import networkx as nx

        g = nx.MultiGraph()
        for n in self.nodes:
            g.add_node(
                n.id,
                kind=n.kind,
                position=n.position,
                clearance=n.clearance,
                is_entrance=n.is_entrance,
            )
        for b in self.branches:
            if not b.nodes:
                continue
            u, v = (b.nodes[0], b.nodes[-1])
            g.add_edge(
                u, v, key=b.id, branch=b.id, length=b.length, frontiers=b.frontiers, doors=b.doors
            )
        return g


def build_skeleton_graph(
    skeleton: np.ndarray,
    grid: np.ndarray,
    frontiers: Sequence[FrontierCluster] = (),
    *,
    door_width: int = 3,
    narrow_ratio: float = 0.5,
    neighbourhood: int = 5,
) -> SkeletonGraph:
    """Build the skeleton graph (see the module notes for every definition).

    Parameters
    ----------
    skeleton : (H, W) bool
        Skeleton cells (usually :func:`skeletonize_free` of ``grid``); only FREE cells count.
    grid : (H, W) int8
        The belief map it was computed from.
    frontiers : sequence of FrontierCluster
        Clusters to attach to branches.
    door_width : int
        Widest opening, in cells, that still counts as a door.
    narrow_ratio : float
        A door cell's clearance is at most this fraction of the neighbourhood's largest.
    neighbourhood : int
        Half-size in cells of the square neighbourhood of that comparison.

    Returns
    -------
    SkeletonGraph
    """
    if skeleton.shape != grid.shape or grid.ndim != 2:
        raise ValueError(
            f"skeleton {skeleton.shape} and grid {grid.shape} must be equal 2-D shapes"
        )
    if door_width < 1 or neighbourhood < 1 or not (0 < narrow_ratio <= 1):
        raise ValueError("door_width and neighbourhood must be >= 1 and narrow_ratio in (0, 1]")
    full_h, full_w = grid.shape
    known = grid != UNKNOWN
    if not known.any():
        return _empty_graph(grid.shape, frontiers)
    # Work on the bounding box of the known cells plus one cell: every occupied, free and
    # skeleton cell lies inside, and cells outside are unknown, so the results are exact.
    k_rows = np.flatnonzero(known.any(axis=1))
    k_cols = np.flatnonzero(known.any(axis=0))
    r0, r1 = max(0, int(k_rows[0]) - 1), min(full_h, int(k_rows[-1]) + 2)
    c0, c1 = max(0, int(k_cols[0]) - 1), min(full_w, int(k_cols[-1]) + 2)
    grid = grid[r0:r1, c0:c1]
    h, w = grid.shape
    free = grid == FREE
    skel = np.asarray(skeleton, dtype=bool)[r0:r1, c0:c1] & free
    clearance = clearance_map(grid)
    node_labels = np.full((h, w), -1, dtype=np.int32)
    branch_labels = np.full((h, w), -1, dtype=np.int32)

    p, q, wts = pixel_pairs(skel)
    n_cells = h * w
    degree = np.bincount(p, minlength=n_cells) + np.bincount(q, minlength=n_cells)
    degree = degree.reshape(h, w)
    junction_px = skel & (degree >= 3)
    end_px = skel & (degree == 1)
    iso_px = skel & (degree == 0)

    # Nodes: junction groups, then end points, then isolated cells (row-major within each).
    jlab, n_j = ndimage.label(junction_px, structure=_EIGHT)
    node_cells: list[np.ndarray] = []
    node_kinds: list[NodeKind] = []
    if n_j:
        jr, jc = np.nonzero(jlab)
        jl = jlab[jr, jc] - 1
        order = np.argsort(jl, kind="stable")
        jr, jc, jl = jr[order], jc[order], jl[order]
        splits = np.flatnonzero(np.diff(jl)) + 1
        groups = np.split(np.stack([jr, jc], axis=1).astype(np.int64), splits)
        firsts = [int(g[0, 0]) * w + int(g[0, 1]) for g in groups]
        for k in np.argsort(firsts, kind="stable"):
            node_cells.append(groups[int(k)])
            node_kinds.append("junction")
    for mask, kind in ((end_px, "end"), (iso_px, "isolated")):
        rr, cc = np.nonzero(mask)
        for r, c in zip(rr.tolist(), cc.tolist(), strict=True):
            node_cells.append(np.array([[r, c]], dtype=np.int64))
            node_kinds.append(kind)  # type: ignore[arg-type]
    for i, cells in enumerate(node_cells):
        node_labels[cells[:, 0], cells[:, 1]] = i

    # Branches: components of non-junction skeleton cells under the pruned pixel graph.
    bmask = skel & ~junction_px & ~iso_px
    bflat = np.flatnonzero(bmask.ravel())
    n_b = 0
    if bflat.size:
        local = np.full(n_cells, -1, dtype=np.int64)
        local[bflat] = np.arange(bflat.size)
        inside = (local[p] >= 0) & (local[q] >= 0)
        adj = coo_matrix(
            (np.ones(int(inside.sum())), (local[p[inside]], local[q[inside]])),
            shape=(bflat.size, bflat.size),
        )
        n_b, comp = connected_components(adj, directed=False)
        # Renumber components by their first (row-major) cell: bflat is sorted already.
        first_seen = np.full(n_b, -1, dtype=np.int64)
        first_seen[comp[::-1]] = np.arange(bflat.size)[::-1]
        rank = np.empty(n_b, dtype=np.int64)
        rank[np.argsort(first_seen, kind="stable")] = np.arange(n_b)
        comp = rank[comp]
        branch_labels.ravel()[bflat] = comp

    bl = branch_labels.ravel()
    nl = node_labels.ravel()
    # Branch lengths and branch-node contacts.
    lengths = np.zeros(n_b)
    if n_b:
        same = (bl[p] >= 0) & (bl[p] == bl[q])
        np.add.at(lengths, bl[p[same]], wts[same])
        cross_a = (bl[p] >= 0) & (bl[q] < 0) & (nl[q] >= 0)
        cross_b = (bl[q] >= 0) & (bl[p] < 0) & (nl[p] >= 0)
        cb = np.concatenate([bl[p[cross_a]], bl[q[cross_b]]])
        cn = np.concatenate([nl[q[cross_a]], nl[p[cross_b]]])
        cw = np.concatenate([wts[cross_a], wts[cross_b]])
        np.add.at(lengths, cb, cw)
        end_flat = np.flatnonzero(end_px.ravel())
        cb = np.concatenate([cb, bl[end_flat]])
        cn = np.concatenate([cn, nl[end_flat]])
    else:
        cb = cn = np.zeros(0, dtype=np.int64)
    contacts = np.unique(np.stack([cb, cn], axis=1), axis=0) if cb.size else np.zeros((0, 2), int)
    branch_nodes: list[list[int]] = [[] for _ in range(n_b)]
    node_branches: list[list[int]] = [[] for _ in node_cells]
    for b, n in contacts.tolist():
        branch_nodes[b].append(n)
        node_branches[n].append(b)

    # Doors.
    pinched = pinched_cells(grid, door_width)
    fin = np.where(free, clearance, 0.0)
    fin = np.where(np.isfinite(fin), fin, 0.0)
    local_max = ndimage.maximum_filter(fin, size=2 * neighbourhood + 1, mode="constant")
    door_px = skel & pinched & (clearance <= narrow_ratio * local_max)
    dlab, n_d = ndimage.label(door_px, structure=_EIGHT)
    door_of_label: list[Position] = []
    if n_d:
        dr_, dc_ = np.nonzero(dlab)
        dl = dlab[dr_, dc_]
        cl = clearance[dr_, dc_]
        order = np.lexsort((dr_ * w + dc_, cl, dl))
        door_first = order[np.r_[True, np.diff(dl[order]) != 0]]
        # by label 1..n_d, in full-grid coordinates
        door_of_label = [(int(dr_[k]) + r0, int(dc_[k]) + c0) for k in door_first]
    doors_sorted = tuple(sorted(door_of_label))
    branch_doors: list[set[Position]] = [set() for _ in range(n_b)]
    node_doors: list[set[Position]] = [set() for _ in node_cells]
    if n_d:
        dr_, dc_ = np.nonzero(dlab)
        for r, c, lab in zip(dr_.tolist(), dc_.tolist(), dlab[dr_, dc_].tolist(), strict=True):
            door = door_of_label[lab - 1]
            b = int(branch_labels[r, c])
            if b >= 0:
                branch_doors[b].add(door)
            n = int(node_labels[r, c])
            if n >= 0 and node_kinds[n] == "junction":
                node_doors[n].add(door)
    for b in range(n_b):
        if branch_doors[b]:
            for n in branch_nodes[b]:
                if node_kinds[n] == "junction":
                    node_doors[n].update(branch_doors[b])

    # Frontier attachment.
    frontier_branch, frontier_distance, branch_fronts = attach_frontiers(
        frontiers, (r0, c0), branch_labels, free, n_b
    )
    off = np.array([r0, c0], dtype=np.int64)

    b_rows, b_cols = np.nonzero(branch_labels >= 0)
    b_ids = branch_labels[b_rows, b_cols]
    order = np.argsort(b_ids, kind="stable")
    b_rows, b_cols, b_ids = b_rows[order], b_cols[order], b_ids[order]
    splits = np.flatnonzero(np.diff(b_ids)) + 1
    b_cells = np.stack([b_rows + r0, b_cols + c0], axis=1).astype(np.int64)
    b_groups = np.split(b_cells, splits) if n_b else []
    min_clear_arr = np.full(n_b, np.inf)
    np.minimum.at(min_clear_arr, b_ids, clearance[b_rows, b_cols])
    min_clear = min_clear_arr.tolist()
    length_list = lengths.tolist()
    branches = tuple(
        SkeletonBranch(
            id=b,
            cells=b_groups[b],
            nodes=tuple(sorted(branch_nodes[b])),
            length=length_list[b],
            min_clearance=min_clear[b],
            doors=tuple(sorted(branch_doors[b])),
            frontiers=tuple(branch_fronts[b]),
        )
        for b in range(n_b)
    )
    nodes = []
    for i, cells in enumerate(node_cells):
        pos = representative_cell(cells)
        nodes.append(
            SkeletonNode(
                id=i,
                kind=node_kinds[i],
                cells=cells + off,
                position=(pos[0] + r0, pos[1] + c0),
                clearance=float(clearance[pos]),
                branches=tuple(sorted(node_branches[i])),
                is_entrance=bool(node_doors[i]),
                doors=tuple(sorted(node_doors[i])),
            )
        )

    def full(a: np.ndarray, fill: Any) -> np.ndarray:
        out = np.full((full_h, full_w), fill, dtype=a.dtype)
        out[r0:r1, c0:c1] = a
        return out

    return SkeletonGraph(
        skeleton=full(skel, False),
        nodes=tuple(nodes),
        branches=branches,
        node_labels=full(node_labels, -1),
        branch_labels=full(branch_labels, -1),
        clearance=full(clearance, np.inf),
        doors=doors_sorted,
        frontier_branch=frontier_branch,
        frontier_distance=frontier_distance,
    )


def _empty_graph(shape: tuple[int, ...], frontiers: Sequence[FrontierCluster]) -> SkeletonGraph:
    h, w = int(shape[0]), int(shape[1])
    return SkeletonGraph(
        skeleton=np.zeros((h, w), dtype=bool),
        nodes=(),
        branches=(),
        node_labels=np.full((h, w), -1, dtype=np.int32),
        branch_labels=np.full((h, w), -1, dtype=np.int32),
        clearance=np.full((h, w), np.inf),
        doors=(),
        frontier_branch={fc.id: -1 for fc in frontiers},
        frontier_distance={fc.id: math.inf for fc in frontiers},
    )
