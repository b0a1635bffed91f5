"""A* on belief maps against a brute-force reference."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from comres.navigation.astar import COST_FREE, cost_grid, distance_field, find_path
from comres.world.cells import FREE, OCCUPIED, UNKNOWN


def _reference_cost(cost: np.ndarray, start: tuple[int, int], goal: tuple[int, int]) -> float:
    h, w = cost.shape
    rows, cols, vals = [], [], []
    for r in range(h):
        for c in range(w):
            for dr in (-1, 0, 1):
                for dc in (-1, 0, 1):
                    rr, cc = r + dr, c + dc
                    if (dr or dc) and 0 <= rr < h and 0 <= cc < w and cost[rr, cc] > 0:
                        rows.append(r * w + c)
                        cols.append(rr * w + cc)
                        vals.append(float(cost[rr, cc]))
    g = csr_matrix((vals, (rows, cols)), shape=(h * w, h * w))
    return float(dijkstra(g, indices=start[0] * w + start[1])[goal[0] * w + goal[1]])


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_path_cost_is_optimal(seed: int) -> None:
    rng = np.random.default_rng(seed)
    belief = rng.choice([FREE, UNKNOWN, OCCUPIED], p=[0.55, 0.25, 0.2], size=(12, 12))
    belief = belief.astype(np.int8)
    belief[0, 0] = belief[11, 11] = FREE
    cost = cost_grid(belief)
    path = find_path(cost, (0, 0), (11, 11))
    ref = _reference_cost(cost, (0, 0), (11, 11))
    if path is None:
        assert not np.isfinite(ref)
        return
    steps = np.abs(np.diff(np.array(path), axis=0))
    assert steps.max() <= 1
    got = sum(int(cost[p]) for p in path[1:])
    assert got == pytest.approx(ref)


def test_other_robots_block_and_unknown_costs_double() -> None:
    belief = np.zeros((5, 9), np.int8)
    belief[:, 4] = OCCUPIED
    belief[2, 4] = FREE  # one gap
    cost = cost_grid(belief, [(2, 4)])
    assert cost[2, 4] == 0
    assert find_path(cost, (2, 0), (2, 8)) is None
    free_cost = cost_grid(np.zeros((3, 3), np.int8))
    unk_cost = cost_grid(np.full((3, 3), UNKNOWN, np.int8))
    assert (unk_cost == 2 * free_cost).all() and free_cost[0, 0] == COST_FREE


def test_distance_field() -> None:
    belief = np.zeros((4, 6), np.int8)
    belief[:3, 2] = OCCUPIED
    d = distance_field(belief, [(0, 0)])
    assert d[0, 0] == 0 and d[0, 1] == 1
    assert d[0, 3] == 6  # around the wall through (3, 2)
    belief[3, 2] = OCCUPIED
    assert distance_field(belief, [(0, 0)])[0, 3] == -1
