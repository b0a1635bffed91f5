"""Field-of-view sensing with occlusion."""

from __future__ import annotations

import math

import numpy as np
import pytest

from comres.sensing.sensor import observe, ray_table


def _seen(walls: np.ndarray, pos: tuple[int, int], heading: float, **kw: float) -> np.ndarray:
    mask = np.zeros(walls.shape, bool)
    mask.ravel()[observe(walls, pos, heading, **kw)] = True
    return mask


def test_open_field_cone_and_range() -> None:
    walls = np.zeros((41, 41), bool)
    seen = _seen(walls, (20, 20), 0.0)
    rows, cols = np.nonzero(seen)
    d = np.hypot(rows - 20, cols - 20)
    assert d.max() <= 10
    ang = np.arctan2(rows - 20, cols - 20)
    outside_disc = d**2 > 4
    assert (np.abs(ang[outside_disc]) <= math.pi / 6 + 1e-9).all()
    assert seen[20, 30] and not seen[20, 31] and not seen[20, 10]


def test_heading_down_means_increasing_rows() -> None:
    walls = np.zeros((41, 41), bool)
    seen = _seen(walls, (20, 20), math.pi / 2)
    assert seen[30, 20] and not seen[10, 20]


def test_wall_occludes_but_is_marked() -> None:
    walls = np.zeros((30, 30), bool)
    walls[:, 18] = True
    seen = _seen(walls, (15, 12), 0.0)
    assert seen[15, 18], "the first wall cell is observed"
    assert not seen[15, 19:].any(), "nothing behind the wall"


def test_guaranteed_disc_sees_through_walls() -> None:
    walls = np.zeros((20, 20), bool)
    walls[10, :] = True
    seen = _seen(walls, (9, 9), 0.0)
    assert seen[11, 9], "radius-2 disc has no occlusion test"
    assert not seen[12, 9]


def test_border_clipping() -> None:
    walls = np.zeros((5, 5), bool)
    idx = observe(walls, (0, 0), math.pi)
    assert idx.min() >= 0 and idx.max() < 25


def test_sensor_range_below_one_cell_is_a_clear_error() -> None:
    with pytest.raises(ValueError, match="sensor_range must be a finite number of cells >= 1"):
        ray_table(0.9)
    seen = _seen(np.zeros((9, 9), bool), (4, 4), 0.0, sensor_range=1.0)
    assert seen[4, 5]  # the cell ahead (and the guaranteed disc)
