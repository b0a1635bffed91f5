"""Field-of-view sensing with occlusion, plus the always-known disc around a robot.

The sensor of robot i at cell p with heading h observes every cell q with
``0.5 <= |q - p| <= d_det`` whose bearing ``atan2(dr, dc)`` lies within ``fov / 2`` of ``h``
and whose Bresenham line from p meets no wall before q (q itself may be the wall, which is then
marked occupied). Cells within radius 2 (``dr**2 + dc**2 <= 4``) are always known, with no
occlusion test, as in the reference code. Everything is vectorised over precomputed rays.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from skimage.draw import line as draw_line

from comres.world.world import GUARANTEED_RADIUS, disc_offsets

__all__ = ["RayTable", "observe", "ray_table"]


@dataclass(frozen=True, eq=False)
class RayTable:
    """Precomputed rays for one sensor range.

    Attributes
    ----------
    targets : (K, 2) int64
        Target offsets ``(dr, dc)``.
    angles : (K,) float64
        Bearing of each target, ``atan2(dr, dc)`` in radians.
    cells : (K, L, 2) int64
        Line cells from the robot (excluded) to the target (included), padded with the target.
    before : (K, L) bool
        True on line cells strictly before the target.
    disc : (D, 2) int64
        The guaranteed-disc offsets.
    """

    targets: np.ndarray
    angles: np.ndarray
    cells: np.ndarray
    before: np.ndarray
    disc: np.ndarray


@lru_cache(maxsize=16)
def ray_table(sensor_range: float) -> RayTable:
    """Rays for ``sensor_range`` (cells, finite and >= 1), cached."""
    if not (sensor_range >= 1 and np.isfinite(sensor_range)):
        raise ValueError(f"sensor_range must be a finite number of cells >= 1, got {sensor_range}")
    r = int(np.floor(sensor_range))
    dr, dc = np.mgrid[-r : r + 1, -r : r + 1]
    dist = np.hypot(dr, dc)
    keep = (dist >= 0.5) & (dist <= sensor_range)
    targets = np.stack([dr[keep], dc[keep]], axis=1).astype(np.int64)
    lines = []
    for tr, tc in targets:
        rr, cc = draw_line(0, 0, int(tr), int(tc))
        lines.append(np.stack([rr[1:], cc[1:]], axis=1))
    longest = max(len(x) for x in lines)
    cells = np.empty((len(lines), longest, 2), dtype=np.int64)
    before = np.zeros((len(lines), longest), dtype=bool)
    for k, ln in enumerate(lines):
        cells[k, : len(ln)] = ln
        cells[k, len(ln) :] = ln[-1]
        before[k, : len(ln) - 1] = True
    angles = np.arctan2(targets[:, 0], targets[:, 1]).astype(np.float64)
    return RayTable(targets, angles, cells, before, disc_offsets(GUARANTEED_RADIUS))


_CONES: dict[tuple[float, float, float], tuple[np.ndarray, np.ndarray]] = {}


def _cone(
    table: RayTable, sensor_range: float, heading: float, fov: float
) -> tuple[np.ndarray, np.ndarray]:
    """Rays inside the field of view (cached per heading: moves give only 8 headings)."""
    key = (sensor_range, heading, fov)
    hit = _CONES.get(key)
    if hit is None:
        diff = np.abs((table.angles - heading + np.pi) % (2 * np.pi) - np.pi)
        sel = diff <= fov / 2 + 1e-9
        hit = (table.cells[sel], table.before[sel])
        if len(_CONES) > 4096:
            _CONES.clear()
        _CONES[key] = hit
    return hit


def observe(
    walls: np.ndarray,
    position: tuple[int, int],
    heading: float,
    *,
    sensor_range: float = 10.0,
    fov: float = np.pi / 3,
) -> np.ndarray:
    """Flat indices of the cells observed from ``position`` with ``heading``.

    Parameters
    ----------
    walls : (H, W) ndarray of bool
        Ground-truth walls.
    position : (row, col)
    heading : float
        Radians, ``atan2(d_row, d_col)``.
    sensor_range, fov : float
        Range in cells and full field of view in radians.

    Returns
    -------
    (N,) ndarray of intp
        Unique flat indices (row-major) of every observed cell.
    """
    h, w = walls.shape
    table = ray_table(float(sensor_range))
    r0, c0 = position
    cells_sel, before_sel = _cone(table, float(sensor_range), float(heading), float(fov))
    rows = cells_sel[..., 0] + r0
    cols = cells_sel[..., 1] + c0
    inside = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
    blocking = ~inside
    blocking[inside] = walls[rows[inside], cols[inside]]
    blocked = (blocking & before_sel).any(axis=1)
    tgt_r, tgt_c = rows[:, -1], cols[:, -1]
    ok = ~blocked & inside[:, -1]
    fov_idx = tgt_r[ok] * w + tgt_c[ok]
    dr = table.disc[:, 0] + r0
    dc = table.disc[:, 1] + c0
    din = (dr >= 0) & (dr < h) & (dc >= 0) & (dc < w)
    disc_idx = dr[din] * w + dc[din]
    out: np.ndarray = np.unique(np.concatenate([disc_idx, fov_idx, [r0 * w + c0]]))
    return out
