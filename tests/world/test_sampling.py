"""Seeded start/target sampling and validation of user-given starts and targets."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from comres.world.mapfiles import load_map
from comres.world.sampling import sample_starts, sample_target, validate_starts, validate_target
from comres.world.world import World


def _two_rooms() -> World:
    arr = np.ones((20, 30), np.int64)
    arr[1:19, 1:14] = 0  # left room
    arr[1:19, 16:29] = 0  # right room
    arr[9:11, 14:16] = 0  # door
    arr[2:4, 2:4] = 1
    return World.from_array(arr, name="two_rooms", entrance=(10, 2))


def _island() -> World:
    arr = np.ones((12, 12), np.int64)
    arr[1:11, 1:6] = 0  # main region (50 cells)
    arr[4:6, 9:11] = 0  # an island (4 cells), separate
    return World.from_array(arr, name="island")


@pytest.mark.parametrize("n", [1, 2, 4, 6])
def test_entrance_starts_are_clustered_valid_and_seeded(n: int) -> None:
    w = _two_rooms()
    a = sample_starts(w, n, 7)
    assert a == sample_starts(w, n, np.random.default_rng(7))
    assert len(set(a)) == n
    validate_starts(w, a, d_safe=1.0)
    for p in a:
        assert w.reachable[p]
        # the team stays within a few cells of the entrance (anchor jitter + packing)
        assert abs(p[0] - 10) + abs(p[1] - 2) <= 4 + 2 * n
    pair = [np.hypot(p[0] - q[0], p[1] - q[1]) for i, p in enumerate(a) for q in a[i + 1 :]]
    assert all(d >= 2.0 for d in pair)
    assert len({tuple(sample_starts(w, n, s)) for s in range(8)}) > 1


def test_spread_starts_keep_separation_and_respect_d_safe() -> None:
    w = _two_rooms()
    a = sample_starts(w, 5, 3, mode="spread")
    pair = [np.hypot(p[0] - q[0], p[1] - q[1]) for i, p in enumerate(a) for q in a[i + 1 :]]
    assert min(pair) >= 5.0
    b = sample_starts(w, 3, 3, d_safe=4.5, min_separation=1.0)
    pair = [np.hypot(p[0] - q[0], p[1] - q[1]) for i, p in enumerate(b) for q in b[i + 1 :]]
    assert min(pair) >= 4.5


def test_start_errors() -> None:
    w = _island()
    with pytest.raises(ValueError, match="n_robots"):
        sample_starts(w, 0, 0)
    with pytest.raises(ValueError, match="unknown start mode"):
        sample_starts(w, 2, 0, mode="corner")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"entrance .* outside the kept"):
        sample_starts(w, 2, 0, entrance=(4, 9))
    with pytest.raises(ValueError, match="no room for 40 robots"):
        sample_starts(w, 40, 0)
    starts = sample_starts(w, 3, 1)
    assert all(w.reachable[p] for p in starts)  # never on the island


def test_validate_starts_messages() -> None:
    w = _island()
    with pytest.raises(ValueError, match=r"start 1 \(0, 0\) is inside a wall"):
        validate_starts(w, [(2, 2), (0, 0)])
    with pytest.raises(ValueError, match="outside the kept"):
        validate_starts(w, [(4, 9)])
    with pytest.raises(ValueError, match="outside the 12x12 map"):
        validate_starts(w, [(2, 2), (40, 3)])
    with pytest.raises(ValueError, match="share the cell"):
        validate_starts(w, [(2, 2), (2, 2)])
    with pytest.raises(ValueError, match="closer than d_safe 2"):
        validate_starts(w, [(2, 2), (3, 3)], d_safe=2.0)
    assert validate_starts(w, [(2, 2), (4, 4)], d_safe=2.0) == [(2, 2), (4, 4)]


def test_targets_on_reachable_cells_region_and_distance() -> None:
    w = _two_rooms()
    region = np.zeros(w.shape, bool)
    region[:, 16:] = True  # right room only
    starts = [(10, 2)]
    for s in range(20):
        t = sample_target(w, s, region=region, starts=starts, min_start_distance=8)
        assert w.reachable[t] and region[t] and t[1] >= 16
        validate_target(w, t)
    assert sample_target(w, 5) == sample_target(w, 5)
    with pytest.raises(ValueError, match="region contains no reachable"):
        sample_target(w, 0, region=~w.free)
    with pytest.raises(ValueError, match="region mask has shape"):
        sample_target(w, 0, region=np.ones((3, 3), bool))
    with pytest.raises(ValueError, match="no target cell at least 100"):
        sample_target(w, 0, starts=starts, min_start_distance=100)


def test_validate_target_messages() -> None:
    w = _island()
    with pytest.raises(ValueError, match="unreachable"):
        validate_target(w, (4, 9))
    assert validate_target(w, (0, 0)) == (0, 0)  # a wall next to free space is observable
    big = np.ones((12, 20), np.int64)
    big[1:5, 1:5] = 0
    wb = World.from_array(big)
    with pytest.raises(ValueError, match="unobservable"):
        validate_target(wb, (10, 15))
    with pytest.raises(ValueError, match="outside the 12x20 map"):
        validate_target(wb, (-1, 3))


def test_sampling_on_a_real_map() -> None:
    path = Path("/work/shared/maps/aws_small_house/map.yaml")
    if not path.is_file():
        pytest.skip(f"{path} is not present")
    w = load_map(path)
    starts = sample_starts(w, 6, 0)
    validate_starts(w, starts)
    t = sample_target(w, 0, starts=starts, min_start_distance=10)
    validate_target(w, t)
