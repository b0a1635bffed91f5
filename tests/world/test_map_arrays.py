"""Map arrays (``World.from_array``, ``.npy`` files): which shapes are accepted."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from comres.world.mapfiles import load_map, load_npy_map
from comres.world.world import World


def _plan() -> np.ndarray:
    """A 6 x 7 room (1 = wall) that is not symmetric, so a transposed read shows."""
    a = np.ones((6, 7), np.uint8)
    a[1:5, 1:6] = 0
    a[2, 3] = 1
    return a


@pytest.mark.parametrize("channels", [1, 3, 4])
def test_channel_last_arrays_whose_channels_agree(tmp_path: Path, channels: int) -> None:
    a = _plan()
    stack = np.repeat(a[..., None], channels, axis=2) * np.arange(1, channels + 1, dtype=np.uint8)
    w = World.from_array(stack)
    assert np.array_equal(w.free, a == 0)
    np.save(tmp_path / "a.npy", stack)
    assert np.array_equal(load_map(tmp_path / "a.npy").free, a == 0)
    assert np.array_equal(World.from_npy(tmp_path / "a.npy").free, a == 0)


def test_rgba_arrays_are_read_from_their_colour_not_their_alpha() -> None:
    """An image loaded as RGBA (opaque alpha 255 everywhere, black = free) is a map."""
    a = _plan()
    rgba = np.repeat((a * 255)[..., None], 4, axis=2).astype(np.uint8)
    rgba[..., 3] = 255
    assert np.array_equal(World.from_array(rgba).free, a == 0)


def test_channel_first_arrays_are_rejected(tmp_path: Path) -> None:
    stack = np.repeat(_plan()[None], 3, axis=0)  # (3, 6, 7): channel 0 used to be a 6 x 3 map
    with pytest.raises(ValueError, match=r"shape \(3, 6, 7\) is not \(H, W\) or \(H, W, C\)"):
        World.from_array(stack)
    np.save(tmp_path / "cf.npy", stack)
    with pytest.raises(ValueError, match=r"cf\.npy of shape \(3, 6, 7\)"):
        load_npy_map(tmp_path / "cf.npy")
    with pytest.raises(ValueError, match=r"cf\.npy of shape \(3, 6, 7\)"):
        World.from_npy(tmp_path / "cf.npy")


def test_channels_that_disagree_are_rejected(tmp_path: Path) -> None:
    # (3, 4, 4): used to "explore 100%" from a slice that was never the map
    rng = np.random.default_rng(0)
    arr = rng.integers(0, 2, size=(3, 4, 4))
    arr[0, 0] = [0, 1, 0, 1]
    with pytest.raises(ValueError, match=r"shape \(3, 4, 4\): its 4 channels disagree"):
        World.from_array(arr)
    np.save(tmp_path / "d.npy", arr)
    with pytest.raises(ValueError, match="channels disagree"):
        load_map(tmp_path / "d.npy")


@pytest.mark.parametrize("shape", [(5,), (2, 3, 4, 5), (0, 4), (4, 0, 3)])
def test_other_shapes_are_rejected(tmp_path: Path, shape: tuple[int, ...]) -> None:
    arr = np.zeros(shape, np.uint8)
    with pytest.raises(ValueError, match="map array"):
        World.from_array(arr)
    np.save(tmp_path / "s.npy", arr)
    with pytest.raises(ValueError, match=r"map array .*s\.npy"):
        load_npy_map(tmp_path / "s.npy")


def test_non_numeric_arrays_are_rejected() -> None:
    with pytest.raises(ValueError, match="must be numeric"):
        World.from_array(np.array([["a", "b"], ["c", "d"]]))
