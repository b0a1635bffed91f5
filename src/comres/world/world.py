"""The ground-truth world container: never seen by planners, only by the simulator, the sensor
and the metrics."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
from scipy import ndimage

from comres.world.cells import FREE, OCCUPIED, Position

__all__ = ["GUARANTEED_RADIUS", "Room", "World", "map_array_2d"]

#: Radius (cells) of the always-known disc around a robot (reference ``GUARANTEED_RADIUS``).
GUARANTEED_RADIUS = 2


@dataclass(frozen=True, slots=True)
class Room:
    """An axis-aligned room of a generated building: rows ``row0..row1-1``, cols ``col0..col1-1``.

    ``side`` is ``"top"`` (rows above the corridor, smaller row numbers) or ``"bottom"``.
    """

    row0: int
    col0: int
    row1: int
    col1: int
    side: str
    door_cols: tuple[int, int] = (0, 0)

    def contains(self, pos: Position) -> bool:
        """Whether ``pos`` lies inside the room."""
        return self.row0 <= pos[0] < self.row1 and self.col0 <= pos[1] < self.col1


def map_array_2d(arr: np.ndarray, what: str = "a map array") -> np.ndarray:
    """Check a 0-free / nonzero-wall array and return it as 2-D.

    Accepts ``(H, W)``, or ``(H, W, C)`` with ``C`` in {1, 3, 4} whose colour channels all
    agree on free (0) versus wall (nonzero; the 4th channel of RGBA is alpha and not read);
    channel 0 is returned. Channel-first ``(C, H, W)``
    arrays, channels that disagree, other ranks, empty and non-numeric arrays raise
    ``ValueError`` naming the shape (``what`` names the array in the message).
    """
    a = np.asarray(arr)
    if a.dtype != np.bool_ and not np.issubdtype(a.dtype, np.number):
        raise ValueError(f"{what} must be numeric, got dtype {a.dtype}")
    if a.ndim == 3:
        if a.shape[2] not in (1, 3, 4):
            raise ValueError(
                f"{what} of shape {a.shape} is not (H, W) or (H, W, C) with C in 1, 3, 4 "
                "channels (channel-first arrays are not accepted)"
            )
        free = a[..., :3] == 0  # RGBA: the alpha channel says nothing about walls
        if not (free == free[..., :1]).all():
            raise ValueError(
                f"{what} of shape {a.shape}: its {a.shape[2]} channels disagree on which "
                "cells are free (0); pass a 2-D array"
            )
        a = a[..., 0]
    if a.ndim != 2:
        raise ValueError(f"{what} must be 2-D (H, W) or (H, W, C), got shape {a.shape}")
    if a.size == 0:
        raise ValueError(f"{what} is empty, got shape {a.shape}")
    return a


def disc_offsets(radius: float) -> np.ndarray:
    """Offsets ``(k, 2)`` with ``dr**2 + dc**2 <= radius**2``."""
    r = int(np.floor(radius))
    dr, dc = np.mgrid[-r : r + 1, -r : r + 1]
    keep = dr**2 + dc**2 <= radius**2
    return np.stack([dr[keep], dc[keep]], axis=1)


@dataclass(frozen=True, eq=False)
class World:
    """Ground truth of one environment.

    Parameters
    ----------
    ground_truth : (H, W) ndarray of int8
        Only FREE (0) and OCCUPIED (100).
    name : str
        Human-readable id (scale and seed, or the map file).
    entrance : (row, col) or None
        Where a team starts by default (the corridor's entrance for generated buildings).
    corridor_rows : (row0, row1) or None
        Free rows ``row0..row1-1`` of the main corridor, when known.
    rooms : tuple of Room
        The rooms of a generated building (empty for loaded maps).
    resolution : float
        Metres per cell (informational).
    """

    ground_truth: np.ndarray
    name: str = "world"
    entrance: Position | None = None
    corridor_rows: tuple[int, int] | None = None
    rooms: tuple[Room, ...] = ()
    resolution: float = 1.0
    meta: dict[str, object] = field(default_factory=dict)

    def __post_init__(self) -> None:
        gt = self.ground_truth
        if gt.ndim != 2 or gt.dtype != np.int8:
            raise ValueError(f"ground truth must be a 2-D int8 array, got {gt.dtype} {gt.shape}")
        bad = ~np.isin(gt, (FREE, OCCUPIED))
        if bad.any():
            raise ValueError("ground truth may hold only FREE (0) and OCCUPIED (100) cells")
        if not (gt == FREE).any():
            raise ValueError("the map has no free cells")
        gt.setflags(write=False)

    @classmethod
    def from_array(cls, walls: np.ndarray, **kwargs: object) -> World:
        """Build from an array with 0 = free and anything else = wall (the reference format).

        2-D, or ``(H, W, C)`` with agreeing channels (see :func:`map_array_2d`).
        """
        arr = map_array_2d(walls)
        gt = np.where(arr == 0, FREE, OCCUPIED).astype(np.int8)
        return cls(gt, **kwargs)  # type: ignore[arg-type]

    @classmethod
    def from_npy(cls, path: str | Path, **kwargs: object) -> World:
        """Load a ``.npy`` array (0 free, 1 wall)."""
        p = Path(path)
        try:
            arr = np.load(p, allow_pickle=False)
        except (OSError, ValueError) as exc:
            raise ValueError(f"cannot read map array {p}: {exc}") from exc
        kwargs.setdefault("name", p.stem)
        return cls.from_array(map_array_2d(arr, f"map array {p}"), **kwargs)

    @property
    def shape(self) -> tuple[int, int]:
        """``(H, W)``."""
        return (int(self.ground_truth.shape[0]), int(self.ground_truth.shape[1]))

    @cached_property
    def free(self) -> np.ndarray:
        """``(H, W)`` bool, True on free cells."""
        out: np.ndarray = self.ground_truth == FREE
        return out

    @cached_property
    def reachable(self) -> np.ndarray:
        """Free cells in the 8-connected component of the entrance (else the largest one)."""
        labels, n = ndimage.label(self.free, structure=np.ones((3, 3), bool))
        if n == 1:
            out: np.ndarray = labels == 1
            return out
        if self.entrance is not None and labels[self.entrance] > 0:
            return labels == labels[self.entrance]
        sizes = np.bincount(labels.ravel())
        sizes[0] = 0
        return labels == int(np.argmax(sizes))

    @cached_property
    def observable(self) -> np.ndarray:
        """Cells the field-of-view sensor can observe from some reachable cell (G minus G_res).

        Rays pass only free cells and stop at the first wall, which is 8-adjacent to a free
        cell, so the observable set is the reachable free space dilated by one cell (3x3),
        clipped to the map. Walls deeper than that are seen only through the radius-2
        guaranteed disc while standing next to them; they are treated as part of G_res (see
        docs/deviations.md, D1).
        """
        out: np.ndarray = ndimage.binary_dilation(self.reachable, structure=np.ones((3, 3), bool))
        return out

    @cached_property
    def n_observable(self) -> int:
        """Number of observable cells (denominator of the paper's coverage)."""
        return int(self.observable.sum())

    @cached_property
    def n_reachable_free(self) -> int:
        """Number of reachable free cells (denominator of the reference coverage)."""
        return int(self.reachable.sum())
