"""Coarse resampling details: diagonal-gap closing runs until no 2x2 checkerboard is left."""

from __future__ import annotations

import numpy as np

from comres.world.rasterize import _close_diagonal_gaps, resample_blocked


def _checkerboards(b: np.ndarray) -> int:
    """Number of 2x2 blocks whose blocked cells are exactly one diagonal pair."""
    a, bb, c, d = b[:-1, :-1], b[:-1, 1:], b[1:, :-1], b[1:, 1:]
    return int(((a & d & ~bb & ~c) | (bb & c & ~a & ~d)).sum())


def test_closing_a_gap_that_opens_a_new_one_keeps_going() -> None:
    # found by review: four passes left the checkerboard [[0 1], [1 0]] at rows 0-1, cols 4-5
    blk = np.array(
        [
            [1, 1, 1, 1, 0, 1],
            [1, 0, 0, 1, 0, 0],
            [0, 0, 1, 0, 0, 1],
            [1, 0, 1, 1, 0, 0],
            [1, 0, 0, 0, 0, 1],
            [0, 1, 0, 0, 1, 0],
        ],
        bool,
    )
    out = _close_diagonal_gaps(blk, np.zeros(blk.shape, int))
    assert _checkerboards(out) == 0
    assert not (blk & ~out).any()  # only cells are added, none opened


def test_random_masks_end_without_diagonal_gaps() -> None:
    # 2 of these 200 masks kept a gap under the old four-pass limit
    for seed in range(200):
        rng = np.random.default_rng(seed)
        blk = rng.random((40, 40)) < rng.uniform(0.2, 0.6)
        weight = rng.integers(0, 5, size=blk.shape)
        before = blk.copy()
        out = _close_diagonal_gaps(blk, weight)
        assert _checkerboards(out) == 0, seed
        assert not (before & ~out).any()  # never opens a blocked cell
        assert np.array_equal(blk, before)  # the input is not modified


def test_resample_blocked_leaves_no_diagonal_gap() -> None:
    rng = np.random.default_rng(7)
    occ = rng.random((120, 90)) < 0.04  # speckled walls, many near-diagonal gaps
    coarse = resample_blocked(occ, 4.0, blocked_fraction=0.0)
    assert _checkerboards(coarse) == 0
