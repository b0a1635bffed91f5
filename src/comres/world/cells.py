"""Occupancy cell codes (ROS ``nav_msgs/OccupancyGrid``) shared by every module.

A belief map is an ``(H, W)`` ``numpy.int8`` array holding :data:`UNKNOWN`, :data:`FREE` or
:data:`OCCUPIED`; a ground truth holds only :data:`FREE` and :data:`OCCUPIED`.
"""

from __future__ import annotations

from enum import IntEnum

import numpy as np

__all__ = ["FREE", "OCCUPIED", "UNKNOWN", "CellCode", "Position", "new_unknown_map"]


class CellCode(IntEnum):
    """The three cell states, with the ROS occupancy values."""

    UNKNOWN = -1
    FREE = 0
    OCCUPIED = 100


UNKNOWN = np.int8(CellCode.UNKNOWN)
FREE = np.int8(CellCode.FREE)
OCCUPIED = np.int8(CellCode.OCCUPIED)

#: A grid position ``(row, col)``; row 0 is the top row.
Position = tuple[int, int]


def new_unknown_map(shape: tuple[int, int]) -> np.ndarray:
    """Return an all-unknown belief map of ``shape`` (``(H, W)`` int8)."""
    return np.full(shape, UNKNOWN, dtype=np.int8)
