"""Frontier cells and clusters: definition, border rule, c_max, representative, stable ids."""

from __future__ import annotations

import numpy as np
import pytest

from comres.perception.frontiers import (
    FrontierTracker,
    extract_frontier_clusters,
    frontier_mask,
)
from comres.world.cells import FREE, OCCUPIED, UNKNOWN


def _reference_clusters(grid: np.ndarray, c_max: int) -> list[list[tuple[int, int]]]:
    """Plain-Python transcription of the reference algorithm (reference-code.md §3)."""
    from collections import deque

    h, w = grid.shape
    fm = frontier_mask(grid)
    labelled = np.zeros_like(fm)
    out = []
    for r in range(h):
        for c in range(w):
            if not fm[r, c] or labelled[r, c]:
                continue
            labelled[r, c] = True
            members = [(r, c)]
            seen = {(r, c)}
            queue = deque([((r, c), 0)])
            while queue:
                (y, x), d = queue.popleft()
                for ny, nx in ((y - 1, x), (y + 1, x), (y, x - 1), (y, x + 1)):
                    nd = d + 1
                    if not (0 <= ny < h and 0 <= nx < w) or (ny, nx) in seen or nd > c_max:
                        continue
                    if grid[ny, nx] != FREE:
                        continue
                    seen.add((ny, nx))
                    if fm[ny, nx] and not labelled[ny, nx]:
                        labelled[ny, nx] = True
                        members.append((ny, nx))
                    queue.append(((ny, nx), nd))
            out.append(sorted(members))
    return out


def test_frontier_definition_four_neighbours_only() -> None:
    g = np.full((5, 5), FREE, dtype=np.int8)
    g[2, 2] = UNKNOWN
    fm = frontier_mask(g)
    assert set(zip(*np.nonzero(fm), strict=True)) == {(1, 2), (3, 2), (2, 1), (2, 3)}
    g[0, 0] = UNKNOWN  # corner unknown: its 4-neighbours become frontiers, diagonals do not
    fm = frontier_mask(g)
    assert fm[0, 1] and fm[1, 0] and not fm[1, 1]
    # occupied and unknown cells are never frontiers
    g[1, 2] = OCCUPIED
    assert not frontier_mask(g)[1, 2]
    assert not frontier_mask(g)[2, 2]


def test_border_is_not_unknown() -> None:
    g = np.full((4, 6), FREE, dtype=np.int8)
    assert not frontier_mask(g).any()  # cells on the border are not frontiers for that
    assert extract_frontier_clusters(g) == []


def test_c_max_splits_a_long_frontier() -> None:
    g = np.full((3, 40), UNKNOWN, dtype=np.int8)
    g[1, :] = FREE  # a 1-cell corridor, every cell a frontier
    for c_max, n in ((10, 4), (5, 7), (0, 40), (39, 1)):
        clusters = extract_frontier_clusters(g, c_max=c_max)
        assert len(clusters) == n, c_max
        assert sum(c.size for c in clusters) == 40
        # seeds are row-major, each cluster spans at most c_max + 1 cells from its seed
        for c in clusters:
            assert c.cells[:, 1].max() - c.cells[:, 1].min() <= c_max
    first = extract_frontier_clusters(g, c_max=10)[0]
    assert first.cells[:, 1].tolist() == list(range(11))
    assert first.centroid == (1.0, 5.0)
    assert first.representative == (1, 5)


def test_geodesic_not_euclidean() -> None:
    # Two frontier cells 2 apart across a wall, 12 steps apart through free space.
    g = np.full((9, 9), OCCUPIED, dtype=np.int8)
    g[1:8, 1] = FREE
    g[1:8, 3] = FREE
    g[7, 1:4] = FREE
    g[0, 1] = UNKNOWN
    g[0, 3] = UNKNOWN
    assert len(extract_frontier_clusters(g, c_max=10)) == 2
    assert len(extract_frontier_clusters(g, c_max=16)) == 1


def test_representative_ties_and_order() -> None:
    g = np.full((4, 4), UNKNOWN, dtype=np.int8)
    g[1, 1:3] = FREE  # two cells, centroid between them: tie -> first row-major
    (c,) = extract_frontier_clusters(g)
    assert c.representative == (1, 1)
    assert c.cells.tolist() == [[1, 1], [1, 2]]
    assert c.size == 2


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("c_max", [0, 3, 10])
def test_matches_reference_transcription(seed: int, c_max: int) -> None:
    rng = np.random.default_rng(seed)
    g = rng.choice(
        np.array([UNKNOWN, FREE, OCCUPIED], dtype=np.int8), size=(24, 31), p=[0.3, 0.6, 0.1]
    )
    got = extract_frontier_clusters(g, c_max=c_max)
    want = _reference_clusters(g, c_max)
    assert [sorted(map(tuple, c.cells.tolist())) for c in got] == want
    assert [c.id for c in got] == list(range(len(want)))


def test_bad_input() -> None:
    with pytest.raises(ValueError, match="c_max"):
        extract_frontier_clusters(np.zeros((3, 3), np.int8), c_max=-1)
    with pytest.raises(ValueError, match="2-D"):
        extract_frontier_clusters(np.zeros(3, np.int8))


def _strip(width: int) -> np.ndarray:
    g = np.full((12, 60), UNKNOWN, dtype=np.int8)
    g[4:8, :width] = FREE
    g[3, :width] = OCCUPIED
    g[8, :width] = OCCUPIED
    return g


def test_ids_carried_over() -> None:
    # Two rooms' worth of frontier: a room above (new) appears before the corridor's end.
    g1 = _strip(20)
    first = extract_frontier_clusters(g1)
    assert [c.id for c in first] == [0]
    g2 = _strip(24)
    g2[0:3, 5:9] = FREE  # a patch seen above the wall: its frontier is row-major first
    g2[3, 5:9] = FREE
    plain = extract_frontier_clusters(g2)
    end_plain = [c for c in plain if c.representative[1] > 15]
    assert end_plain[0].id != 0  # without carry-over the corridor end is renumbered
    carried = extract_frontier_clusters(g2, previous=first)
    end = [c for c in carried if c.representative[1] > 15]
    assert [c.id for c in end] == [0]  # moved 4 cells, no shared cells: matched by distance
    others = [c.id for c in carried if c.representative[1] <= 15]
    assert others and min(others) == 1  # fresh ids continue after the previous maximum
    assert [c.id for c in carried] == sorted(c.id for c in carried)
    # identical membership either way
    assert sorted(c.size for c in carried) == sorted(c.size for c in plain)


def test_ids_by_overlap_and_tracker() -> None:
    g = np.full((20, 40), UNKNOWN, dtype=np.int8)
    g[8:12, 0:36] = FREE  # open strip: frontiers along both long sides and the end
    tracker = FrontierTracker()
    a = tracker.update(g)
    g2 = g.copy()
    g2[1:4, 20:26] = FREE  # a patch seen above, cut off by unknown: its clusters come first
    b = tracker.update(g2)
    plain = extract_frontier_clusters(g2)
    old = {frozenset(map(tuple, c.cells.tolist())): c.id for c in a}
    same_b = [(c.id, old[k]) for c in b if (k := frozenset(map(tuple, c.cells.tolist()))) in old]
    same_p = [
        (c.id, old[k]) for c in plain if (k := frozenset(map(tuple, c.cells.tolist()))) in old
    ]
    assert len(same_b) >= 3
    assert all(new == prev for new, prev in same_b)  # unchanged clusters keep their ids
    assert any(new != prev for new, prev in same_p)  # ... which plain numbering does not
    far = FrontierTracker()
    far.update(_strip(10))
    moved = far.update(_strip(40))  # 30 cells away: beyond c_max, a fresh id
    assert [c.id for c in moved] == [1]
    with pytest.raises(ValueError, match="reset"):
        far.update(np.zeros((3, 3), np.int8))
    far.reset()
    assert [c.id for c in far.update(_strip(40))] == [0]
