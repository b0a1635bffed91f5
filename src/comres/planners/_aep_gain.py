"""Expected information gain of candidate cells for AEP (2-D), vectorised over candidates.

Two estimators (aep-dvc-greedy.md):

``"reference"``
    The paper authors' adaptation: 9 rays at ``2 pi k / 9``, each sampled at ``t = 0..R`` with
    step 1 (cell = round-half-even of the sample's absolute position ``row0 + t sin(theta)``,
    ``col0 + t cos(theta)``, as the reference code rounds), stopped at the map edge or the
    first occupied cell; a ray's value is the number of unknown cells it meets (a cell met on
    consecutive samples counts once). The gain is the best cyclic sum over
    ``round(fov / 2 pi * 9)`` adjacent rays (2 for the 60 degree FoV).
``"area"``
    AEP's cubature in 2-D: rays every 5 degrees, samples ``r_j = j * 0.5`` for ``r_j < R``, each
    weighted by the exact annular-sector area ``((r_j + dr)^2 - r_j^2) / 2 * dtheta``; the gain
    is the unknown area (cells^2) in the best-yaw FoV window. An all-unknown map gives ~ 311 for
    R = 10 over 360 degrees (pi R^2 = 314.2; the missing disc of radius 1 is the robot's cell).

Both stop at occupied cells and pass through free and unknown cells.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np

from comres.world.cells import OCCUPIED, UNKNOWN

__all__ = ["GainKind", "RayTable", "gains", "ray_table"]

GainKind = Literal["reference", "area"]


@dataclass(frozen=True, eq=False)
class RayTable:
    """Precomputed ray samples.

    Attributes
    ----------
    offsets : (n_rays, n_samples, 2) ndarray of int64
        ``(d_row, d_col)`` of every sample relative to the candidate.
    weights : (n_rays, n_samples) ndarray of float64
        Value of an unknown sample (0 for repeats of the previous sample's cell).
    window : int
        Number of adjacent rays in the field of view.
    g_max : float
        Largest possible gain (all samples unknown in the best window).
    steps : (n_rays, n_samples, 2) ndarray of float64 or None
        ``t * (sin theta, cos theta)`` when samples are rounded at their absolute position
        (``"reference"``: the rounding of a half then depends on the candidate's cell, and so
        do the repeats), else None (``offsets`` and ``weights`` hold for every cell).
    """

    offsets: np.ndarray
    weights: np.ndarray
    window: int
    g_max: float
    steps: np.ndarray | None = None


@lru_cache(maxsize=32)
def ray_table(kind: GainKind, sensor_range: float, fov: float) -> RayTable:
    """Build (and cache) the ray table for one estimator and sensor.

    Parameters
    ----------
    kind : {"reference", "area"}
    sensor_range : float
        Range in cells.
    fov : float
        Field of view in radians.
    """
    if not sensor_range > 0:
        raise ValueError(f"sensor_range must be positive, got {sensor_range}")
    if not 0 < fov <= 2 * math.pi:
        raise ValueError(f"fov must lie in (0, 2*pi], got {fov}")
    theta: np.ndarray
    if kind == "reference":
        n_rays = 9
        theta = 2 * math.pi * np.arange(n_rays) / n_rays
        t = np.arange(math.floor(sensor_range) + 1, dtype=np.float64)
        weights_base = np.ones((n_rays, t.size))
        window = max(1, round(fov / (2 * math.pi) * n_rays))
    elif kind == "area":
        dtheta = math.radians(5.0)
        n_rays = round(2 * math.pi / dtheta)
        theta = dtheta * np.arange(n_rays)
        dr = 0.5
        t = np.arange(0.0, sensor_range, dr)
        area = ((t + dr) ** 2 - t**2) / 2 * dtheta
        weights_base = np.broadcast_to(area, (n_rays, t.size)).copy()
        window = max(1, round(fov / dtheta))
    else:
        raise ValueError(f"gain must be 'reference' or 'area', got {kind!r}")
    # the sines and cosines of the reference code (math, not numpy: the same last bit)
    sin = np.array([math.sin(float(a)) for a in theta])
    cos = np.array([math.cos(float(a)) for a in theta])
    steps = np.stack([t[None, :] * sin[:, None], t[None, :] * cos[:, None]], axis=2)
    d_row = np.rint(steps[..., 0]).astype(np.int64)
    d_col = np.rint(steps[..., 1]).astype(np.int64)
    offsets = np.stack([d_row, d_col], axis=2)
    weights = weights_base
    if kind == "reference":
        repeat = np.zeros(d_row.shape, dtype=bool)
        repeat[:, 1:] = (d_row[:, 1:] == d_row[:, :-1]) & (d_col[:, 1:] == d_col[:, :-1])
        repeat[:, 0] = True  # t = 0 is the candidate itself, a free cell
        weights = np.where(repeat, 0.0, weights_base)
    per_ray = weights.sum(axis=1)
    g_max = float(_window_max(per_ray[None, :], min(window, n_rays))[0])
    offsets.setflags(write=False)
    weights.setflags(write=False)
    steps.setflags(write=False)
    return RayTable(
        offsets=offsets,
        weights=weights,
        window=min(window, n_rays),
        g_max=g_max,
        steps=steps if kind == "reference" else None,
    )


def _window_max(per_ray: np.ndarray, window: int) -> np.ndarray:
    """Best cyclic sum of ``window`` adjacent columns of ``per_ray`` (N, n_rays) -> (N,)."""
    total = per_ray.copy()
    for k in range(1, window):
        total += np.roll(per_ray, -k, axis=1)
    out: np.ndarray = total.max(axis=1)
    return out


def gains(
    grid: np.ndarray,
    cells: np.ndarray,
    table: RayTable,
    count_mask: np.ndarray | None = None,
) -> np.ndarray:
    """Expected information gain of each candidate cell.

    Parameters
    ----------
    grid : (H, W) ndarray of int8
        Belief map (ROS codes).
    cells : (N, 2) array of int
        Candidate ``(row, col)`` cells.
    table : RayTable
    count_mask : (H, W) ndarray of bool, optional
        Count only unknown cells inside this mask (rays still pass outside it).

    Returns
    -------
    (N,) ndarray of float64
    """
    cells = np.asarray(cells, dtype=np.int64).reshape(-1, 2)
    if cells.shape[0] == 0:
        return np.zeros(0)
    h, w = grid.shape
    weights = table.weights[None]
    if table.steps is None:
        rr = cells[:, 0, None, None] + table.offsets[None, :, :, 0]
        cc = cells[:, 1, None, None] + table.offsets[None, :, :, 1]
    else:  # round the absolute sample, then count a cell met on consecutive samples once
        rr = np.rint(cells[:, 0, None, None] + table.steps[None, :, :, 0]).astype(np.int64)
        cc = np.rint(cells[:, 1, None, None] + table.steps[None, :, :, 1]).astype(np.int64)
        repeat = np.ones(rr.shape, dtype=bool)  # t = 0 is the candidate itself
        repeat[..., 1:] = (rr[..., 1:] == rr[..., :-1]) & (cc[..., 1:] == cc[..., :-1])
        weights = np.where(repeat, 0.0, 1.0)
    inside = (rr >= 0) & (rr < h) & (cc >= 0) & (cc < w)
    rr = np.clip(rr, 0, h - 1)
    cc = np.clip(cc, 0, w - 1)
    vals = grid[rr, cc]
    alive = np.logical_and.accumulate(inside & (vals != OCCUPIED), axis=2)
    hit = alive & (vals == UNKNOWN)
    if count_mask is not None:
        hit &= count_mask[rr, cc]
    per_ray = (hit * weights).sum(axis=2)
    return _window_max(per_ray, table.window)
