"""The skeleton graph: junctions, end points, branches, doors, entrances, frontier attachment."""

from __future__ import annotations

import math

import numpy as np
import pytest
from perception_maps import building, make_input, partial

from comres.perception.frontiers import extract_frontier_clusters
from comres.perception.skeleton import build_skeleton_graph, skeletonize_free
from comres.world.cells import FREE, OCCUPIED, UNKNOWN


def _lines(shape: tuple[int, int], cells: list[tuple[int, int]]) -> tuple[np.ndarray, np.ndarray]:
    """A skeleton made of ``cells`` inside an all-free grid."""
    skel = np.zeros(shape, dtype=bool)
    for r, c in cells:
        skel[r, c] = True
    return skel, np.full(shape, FREE, dtype=np.int8)


def test_skeleton_is_thin_and_free() -> None:
    gt = building()
    sk = skeletonize_free(gt)
    assert sk.dtype == bool
    assert not (sk & (gt != FREE)).any()
    # one cell wide: no 2x2 block of skeleton cells
    blocks = sk[:-1, :-1] & sk[1:, :-1] & sk[:-1, 1:] & sk[1:, 1:]
    assert not blocks.any()
    with pytest.raises(ValueError, match="2-D"):
        skeletonize_free(np.zeros(5, dtype=np.int8))


def test_plus_shape() -> None:
    cells = [(5, c) for c in range(1, 10)] + [(r, 5) for r in range(1, 10) if r != 5]
    skel, grid = _lines((11, 11), cells)
    g = build_skeleton_graph(skel, grid)
    assert [n.kind for n in g.nodes] == ["junction"] + ["end"] * 4
    j = g.nodes[0]
    assert j.position == (5, 5)
    assert len(g.branches) == 4
    assert j.branches == (0, 1, 2, 3)
    for b in g.branches:
        assert b.nodes[0] == 0 and len(b.nodes) == 2
        assert b.length == pytest.approx(4.0)  # 3 steps inside + 1 onto the junction
    assert {n.position for n in g.end_points} == {(1, 5), (9, 5), (5, 1), (5, 9)}
    nx_graph = g.to_networkx()
    assert nx_graph.number_of_nodes() == 5
    assert nx_graph.number_of_edges() == 4


def test_straight_and_staircase_lines_have_no_junction() -> None:
    line = [(3, c) for c in range(2, 12)]
    g = build_skeleton_graph(*_lines((8, 14), line))
    assert [n.kind for n in g.nodes] == ["end", "end"]
    assert len(g.branches) == 1
    assert g.branches[0].length == pytest.approx(9.0)
    # 4-connected staircase: the corner cells have three 8-neighbours but are no junctions
    stair = [(1, 1), (1, 2), (2, 2), (2, 3), (3, 3), (3, 4), (4, 4)]
    g = build_skeleton_graph(*_lines((6, 6), stair))
    assert not g.junctions
    assert len(g.branches) == 1
    assert g.branches[0].length == pytest.approx(6.0)
    walk = g.ordered_cells(0)
    steps = np.abs(np.diff(walk, axis=0)).max(axis=1)
    assert walk.shape == (7, 2)
    assert (steps == 1).all()
    # diagonal line: sqrt(2) per step
    diag = [(k, k) for k in range(1, 6)]
    g = build_skeleton_graph(*_lines((7, 7), diag))
    assert g.branches[0].length == pytest.approx(4 * math.sqrt(2))


def test_closed_ring_and_isolated_cell() -> None:
    ring = [(1, c) for c in range(1, 6)] + [(5, c) for c in range(1, 6)]
    ring += [(r, 1) for r in range(2, 5)] + [(r, 5) for r in range(2, 5)]
    skel, grid = _lines((9, 9), [*ring, (7, 7)])
    g = build_skeleton_graph(skel, grid)
    assert [n.kind for n in g.nodes] == ["isolated"]
    assert len(g.branches) == 1
    assert g.branches[0].nodes == ()
    assert g.branches[0].length == pytest.approx(16.0)
    assert g.node_labels[7, 7] == 0
    assert g.branch_labels[7, 7] == -1


def test_doors_and_room_entrances() -> None:
    gt = building()
    inp = make_input(gt, [(20, 3)])
    g = inp.skeleton_graph
    # the three 2-cell doors of the test building, one narrowing each
    assert len(g.doors) == 3
    door_rows = sorted({d[0] for d in g.doors})
    assert door_rows == [17, 24]
    for d in g.doors:
        assert gt[d] == FREE
        assert g.clearance[d] <= 1.5
    entrances = g.entrances
    assert entrances
    # every door branch ends at entrance junctions on both sides
    for b in g.branches:
        if b.doors:
            js = [n for n in b.nodes if g.nodes[n].kind == "junction"]
            assert js
            assert all(g.nodes[n].is_entrance for n in js)
    # the corridor's long branch towards the open end has no door
    far = g.branch_at((20, 50))
    assert far >= 0 and not g.branches[far].doors


def test_no_doors_in_open_space() -> None:
    grid = np.full((30, 30), OCCUPIED, dtype=np.int8)
    grid[5:25, 5:25] = FREE
    g = build_skeleton_graph(skeletonize_free(grid), grid)
    assert g.doors == ()
    assert not g.entrances


def test_frontier_attachment_is_geodesic() -> None:
    # An upper corridor (rows 2..4) and a lower room (rows 6..14) joined by a door at (5, 10).
    # The frontier cell (6, 20) is 3 cells (Euclidean) from the corridor's skeleton but hangs
    # off the room's branch, 6 steps away through free space.
    grid = np.full((17, 23), OCCUPIED, dtype=np.int8)
    grid[2:5, 1:21] = FREE
    grid[5, 10] = FREE
    grid[6:15, 1:21] = FREE
    grid[6, 21] = UNKNOWN
    cells = [(3, c) for c in range(1, 21)] + [(12, c) for c in range(1, 21)]
    cells += [(r, 10) for r in range(4, 12)]
    skel = np.zeros(grid.shape, dtype=bool)
    for rc in cells:
        skel[rc] = True
    fr = extract_frontier_clusters(grid)
    assert [fc.representative for fc in fr] == [(6, 20)]
    g = build_skeleton_graph(skel, grid, fr)
    assert len(g.junctions) == 2
    b = g.frontier_branch[0]
    assert b == g.branch_at((12, 15))
    assert g.branches[b].frontiers == (0,)
    assert g.frontier_distance[0] == 6.0
    assert g.branches[g.branch_at((3, 15))].frontiers == ()
    # the door at (5, 10) makes both junctions room entrances
    assert g.doors == ((5, 10),)
    assert {n.position for n in g.entrances} == {(3, 10), (12, 10)}


def test_frontiers_without_branches() -> None:
    grid = np.full((5, 5), UNKNOWN, dtype=np.int8)
    grid[2, 2] = FREE
    fr = extract_frontier_clusters(grid)
    g = build_skeleton_graph(skeletonize_free(grid), grid, fr)
    assert g.frontier_branch == {0: -1}
    assert g.frontier_distance[0] == math.inf


def test_partial_map_attachment_and_determinism() -> None:
    gt = building()
    inp = make_input(partial(gt, 35), [(20, 3)])
    g1 = inp.skeleton_graph
    g2 = build_skeleton_graph(inp.skeleton, inp.global_map, inp.frontiers)
    assert [n.position for n in g1.nodes] == [n.position for n in g2.nodes]
    assert [b.cells.tolist() for b in g1.branches] == [b.cells.tolist() for b in g2.branches]
    assert g1.frontier_branch == g2.frontier_branch
    assert set(g1.frontier_branch) == {fc.id for fc in inp.frontiers}
    # node ids: junctions first, then end points, each row-major
    kinds = [n.kind for n in g1.nodes]
    assert kinds == sorted(kinds, key=["junction", "end", "isolated"].index)
    firsts = [tuple(n.cells[0]) for n in g1.nodes if n.kind == "end"]
    assert firsts == sorted(firsts)
    # labels agree with the objects
    for b in g1.branches:
        assert (g1.branch_labels[b.cells[:, 0], b.cells[:, 1]] == b.id).all()


def test_bad_input() -> None:
    with pytest.raises(ValueError, match="shapes"):
        build_skeleton_graph(np.zeros((3, 3), bool), np.zeros((4, 4), np.int8))
    with pytest.raises(ValueError, match="narrow_ratio"):
        build_skeleton_graph(np.zeros((3, 3), bool), np.zeros((3, 3), np.int8), narrow_ratio=2)


@pytest.mark.parametrize("seed", range(8))
def test_graph_invariants_on_random_maps(seed: int) -> None:
    rng = np.random.default_rng(seed)
    codes = np.array([UNKNOWN, FREE, OCCUPIED], dtype=np.int8)
    grid = rng.choice(codes, size=(30, 40), p=[0.15, 0.7, 0.15])
    fr = extract_frontier_clusters(grid)
    skel = skeletonize_free(grid)
    g = build_skeleton_graph(skel, grid, fr)
    # every skeleton cell belongs to exactly one node or one branch (junction cells to nodes)
    in_node = g.node_labels >= 0
    in_branch = g.branch_labels >= 0
    assert np.array_equal(in_node | in_branch, g.skeleton)
    end_cells = {n.position for n in g.end_points}
    both = {(int(r), int(c)) for r, c in zip(*np.nonzero(in_node & in_branch), strict=True)}
    assert both == end_cells  # only end points are both a node and a branch cell
    for b in g.branches:
        assert len(b.nodes) <= 2
        assert b.length >= 0
        for n in b.nodes:
            assert b.id in g.nodes[n].branches
    for n in g.nodes:
        for b in n.branches:
            assert n.id in g.branches[b].nodes
        if n.kind == "end":
            assert len(n.branches) == 1
        if n.kind == "isolated":
            assert n.branches == ()
    # every cluster is attached, and listed by exactly the branch it is attached to
    listed = sorted(f for b in g.branches for f in b.frontiers)
    assert listed == sorted(c.id for c in fr if g.frontier_branch[c.id] >= 0)
    assert set(g.frontier_branch) == {c.id for c in fr}


def test_frontier_cut_off_from_branches_falls_back_to_euclidean() -> None:
    grid = np.full((7, 20), OCCUPIED, dtype=np.int8)
    grid[3, 1:11] = FREE
    grid[3, 14] = FREE  # a pocket seen through a gap, not connected through free space
    grid[2, 14] = UNKNOWN
    skel = np.zeros(grid.shape, dtype=bool)
    skel[3, 1:11] = True
    fr = extract_frontier_clusters(grid)
    assert [fc.representative for fc in fr] == [(3, 14)]
    g = build_skeleton_graph(skel, grid, fr)
    assert g.frontier_branch == {0: 0}
    assert g.frontier_distance[0] == pytest.approx(4.0)
