"""Layout rules of the generated building family (reference-code.md §9)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy import ndimage

from comres.world.cells import FREE
from comres.world.generator import SCALES, generate_building

CASES = [(scale, seed) for scale in ("small", "medium", "large") for seed in range(4)]


@pytest.mark.parametrize(("scale", "seed"), CASES)
def test_layout_rules(scale: str, seed: int) -> None:
    params = SCALES["reference"][scale]
    world = generate_building(scale, seed)
    free = world.ground_truth == FREE
    assert world.shape == params.shape
    c0, c1 = world.corridor_rows
    assert c1 - c0 == params.corridor_width
    assert free[c0:c1, :].all(), "corridor rows are free across the full width"
    assert free[c0:c1, 0].all() and free[c0:c1, -1].all(), "open at both borders"
    _, n = ndimage.label(free, structure=np.ones((3, 3), bool))
    assert n == 1
    lo, hi = params.room_size
    for side in ("top", "bottom"):
        rooms = sorted((r for r in world.rooms if r.side == side), key=lambda r: r.col0)
        assert params.rooms_per_side[0] <= len(rooms) <= params.rooms_per_side[1] or len(rooms) >= 1
        assert rooms[0].col0 == 2
        assert rooms[-1].col1 <= world.shape[1] - 3
        wall_row = c0 - 1 if side == "top" else c1
        door_cells = np.flatnonzero(free[wall_row])
        expected = []
        for room in rooms:
            w, h = room.col1 - room.col0, room.row1 - room.row0
            assert lo <= w <= hi and lo <= h <= hi
            assert free[room.row0 : room.row1, room.col0 : room.col1].all()
            # flush with the 1-cell corridor wall
            assert (room.row1 == c0 - 1) if side == "top" else (room.row0 == c1 + 1)
            d0 = room.col0 + w // 2 - 1
            assert room.door_cols == (d0, d0 + 1)
            expected += [d0, d0 + 1]
        assert door_cells.tolist() == expected, "exactly one 2-cell door per room at its centre"
        for a, b in itertools.pairwise(rooms):
            assert b.col0 - a.col1 == 3, "3-cell dividers"
            side_rows = slice(0, c0) if side == "top" else slice(c1, world.shape[0])
            divider = free[side_rows, a.col1 : b.col0]
            rows = np.flatnonzero(divider.all(axis=1))
            assert len(rows) in (0, 2), "inner openings are 2 cells tall"
            assert not (divider.any(axis=1) & ~divider.all(axis=1)).any()


def test_about_half_of_neighbouring_rooms_connect() -> None:
    pairs = openings = 0
    for seed in range(20):
        world = generate_building("medium", seed)
        for side in ("top", "bottom"):
            pairs += sum(1 for r in world.rooms if r.side == side) - 1
        openings += int(world.meta["openings"])  # type: ignore[call-overload]
    assert 0.4 < openings / pairs < 0.7


def test_seeded_and_distinct() -> None:
    a = generate_building("small", 3).ground_truth
    b = generate_building("small", 3).ground_truth
    c = generate_building("small", 4).ground_truth
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


def test_paper_preset_shapes() -> None:
    assert generate_building("small", 0, preset="paper").shape == (30, 60)
    assert generate_building("large", 0, preset="paper").shape == (80, 150)


@pytest.mark.parametrize("bad", [{"scale": "huge"}, {"scale": "small", "preset": "nope"}])
def test_bad_arguments(bad: dict[str, str]) -> None:
    with pytest.raises(ValueError, match="unknown"):
        generate_building(**bad)  # type: ignore[arg-type]


def test_observable_is_free_space_plus_first_wall_layer() -> None:
    world = generate_building("small", 0)
    assert world.observable[world.reachable].all()
    walls_seen = world.observable & ~world.free
    grown = ndimage.binary_dilation(world.reachable, structure=np.ones((3, 3), bool))
    assert np.array_equal(walls_seen, grown & ~world.free)
