"""Load building maps from files into a :class:`~comres.world.world.World`.

Supported inputs (see ``docs/maps.md`` for the rules and pitfalls):

* ROS ``map_server`` pairs: a YAML sidecar (``image``, ``resolution``, ``origin``, ``negate``,
  ``occupied_thresh``, ``free_thresh``, optional ``mode`` trinary / scale / raw) and its image;
* plain images (PNG, PGM, BMP, ...) with black walls and white free space;
* ``.npy`` arrays (0 free, anything else wall), already at the cell size unless told otherwise;
* HouseExpo JSON floor plans (one closed contour of free space in metres).

Every loader turns pixels into occupancy with the map's own thresholds, treats everything that
is not clearly free (walls, unknown, the outside of the building, pixels beyond the image) as
wall, resamples to ``cell_size`` metres per cell with a rule that keeps thin walls, keeps the
largest 8-connected free region and reports in ``World.meta`` how much free space was dropped.

Grid convention: ``grid[row, col]`` with row 0 = the image's **top** row. A map_server image is
therefore the vertical flip of the ROS ``OccupancyGrid.data`` array (see
:func:`to_occupancy_grid_data`). With yaw 0 the centre of cell ``(row, col)`` lies at
``x = origin_x + (col + 0.5) * res``, ``y = origin_y + (H - 1 - row + 0.5) * res``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, cast

import numpy as np

from comres.world.cells import FREE, OCCUPIED, UNKNOWN, Position
from comres.world.map_server import (
    MapYaml,
    _one_line,
    from_occupancy_grid_data,
    load_map_server,
    pixels_to_occupancy,
    read_image_grey,
    read_map_yaml,
    save_map_server,
    to_occupancy_grid_data,
)
from comres.world.rasterize import MAX_SIDE, resample_blocked, world_from_blocked
from comres.world.world import World, map_array_2d

__all__ = [
    "DEFAULT_CELL_SIZE",
    "IMAGE_SUFFIXES",
    "MapYaml",
    "cell_at_xy",
    "cell_center_xy",
    "from_occupancy_grid_data",
    "load_houseexpo",
    "load_image_map",
    "load_map",
    "load_map_server",
    "load_npy_map",
    "pixels_to_occupancy",
    "read_image_grey",
    "read_map_yaml",
    "resample_blocked",
    "save_map_server",
    "to_occupancy_grid_data",
    "world_from_blocked",
]

#: Default planning cell size in metres.
DEFAULT_CELL_SIZE = 0.4
#: Suffixes read as plain images.
IMAGE_SUFFIXES = (".png", ".pgm", ".ppm", ".pbm", ".bmp", ".gif", ".tif", ".tiff", ".jpg", ".jpeg")


def cell_center_xy(world: World, cell: Position) -> tuple[float, float]:
    """Map-frame ``(x, y)`` in metres of a cell centre of a loaded map (yaw ignored)."""
    origin = world.meta.get("grid_origin")
    if not isinstance(origin, list | tuple):
        raise ValueError(f"world {world.name} has no map-frame origin (not loaded from a map file)")
    h = world.shape[0]
    res = world.resolution
    return (
        float(origin[0]) + (cell[1] + 0.5) * res,
        float(origin[1]) + (h - 1 - cell[0] + 0.5) * res,
    )


def cell_at_xy(world: World, xy: tuple[float, float]) -> Position:
    """The ``(row, col)`` of a loaded map whose cell contains map-frame ``(x, y)`` metres.

    Inverse of :func:`cell_center_xy` (yaw ignored); raises ``ValueError`` outside the grid.
    """
    origin = world.meta.get("grid_origin")
    if not isinstance(origin, list | tuple):
        raise ValueError(f"world {world.name} has no map-frame origin (not loaded from a map file)")
    h, w = world.shape
    res = world.resolution
    col = math.floor((xy[0] - float(origin[0])) / res)
    row = h - 1 - math.floor((xy[1] - float(origin[1])) / res)
    if not (0 <= row < h and 0 <= col < w):
        raise ValueError(f"point {xy} lies outside the {h}x{w} map {world.name}")
    return (row, col)


# --------------------------------------------------------------------------------------------
# loaders
# --------------------------------------------------------------------------------------------
def _check_cell_size(cell_size: float, resolution: float, source: Path) -> float:
    if not (cell_size > 0 and math.isfinite(cell_size)):
        raise ValueError(f"cell size must be a positive number of metres, got {cell_size}")
    if not (resolution > 0 and math.isfinite(resolution)):
        raise ValueError(f"map resolution must be a positive number of metres, got {resolution}")
    factor = cell_size / resolution
    if factor < 1.0 - 1e-9:
        raise ValueError(
            f"cell size {cell_size:g} m is finer than the resolution of {source} "
            f"({resolution:g} m per pixel); choose a cell size >= {resolution:g}"
        )
    return max(factor, 1.0)


def _finish(
    grid_free: np.ndarray,
    grid_occ: np.ndarray,
    *,
    source: Path,
    fmt: str,
    resolution: float,
    meta: dict[str, Any],
    cell_size: float = DEFAULT_CELL_SIZE,
    blocked_fraction: float | None = None,
    min_free_fraction: float = 0.5,
    close_diagonals: bool = True,
    crop: bool = True,
    max_side: int = MAX_SIDE,
) -> World:
    factor = _check_cell_size(cell_size, resolution, source)
    h, w = grid_free.shape
    nh, nw = math.ceil(h / factor - 1e-9), math.ceil(w / factor - 1e-9)
    if max(nh, nw) > max_side:
        raise ValueError(
            f"map {source.name} is too large for the cell size: {nh}x{nw} cells at "
            f"{cell_size:g} m per cell exceeds {max_side} cells per side; choose a larger cell size"
        )
    if not grid_free.any():
        raise ValueError(f"map {source} has no free cells")
    coarse = resample_blocked(
        grid_occ,
        factor,
        free=grid_free,
        blocked_fraction=blocked_fraction,
        min_free_fraction=min_free_fraction,
        close_diagonals=close_diagonals,
    )
    meta = {
        "source": str(source),
        "format": fmt,
        "source_resolution": float(resolution),
        "cell_size": float(cell_size),
        "image_shape": [int(h), int(w)],
        "image_height_m": float(h * resolution),
        "blocked_fraction": blocked_fraction,
        "min_free_fraction": min_free_fraction,
        "close_diagonals": close_diagonals,
        **meta,
    }
    # "map.yaml" says little: name generic stems after their folder
    name = source.parent.name if source.stem.lower() in ("map", "maps") else source.stem
    return world_from_blocked(
        coarse,
        name=name or source.stem,
        cell_size=cell_size,
        meta=meta,
        crop=crop,
        max_side=max_side,
    )


def load_map(
    path: str | Path,
    *,
    cell_size: float = DEFAULT_CELL_SIZE,
    resolution: float | None = None,
    inclusive: bool = False,
    blocked_fraction: float | None = None,
    min_free_fraction: float = 0.5,
    close_diagonals: bool = True,
    crop: bool | None = None,
    max_side: int = MAX_SIDE,
) -> World:
    """Load any supported map file into a World at ``cell_size`` metres per cell.

    Parameters
    ----------
    path : str or Path
        ``.yaml``/``.yml`` (map_server), ``.npy``, ``.json`` (HouseExpo) or an image.
    cell_size : float
        Metres per planning cell (default 0.4).
    resolution : float, optional
        Metres per pixel for plain images (default 0.05) and ``.npy`` arrays (default: the
        array is already at ``cell_size``); ignored for map_server and HouseExpo files.
    inclusive : bool
        map_server thresholds with ``>=``/``<=`` (current nav2) instead of ``>``/``<`` (ROS 1).
    blocked_fraction, min_free_fraction, close_diagonals
        See :func:`~comres.world.rasterize.resample_blocked`.
    crop : bool, optional
        Cut the grid to the kept free region plus a one-cell wall frame. Default: crop,
        except a ``.npy`` array loaded at its own cell size (its coordinates are kept).
    max_side : int
        Largest allowed grid side in cells.

    Returns
    -------
    World
        ``resolution`` = ``cell_size``; ``meta`` describes the source and what was dropped.
    """
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"cannot read map {p}: no such file")
    suffix = p.suffix.lower()
    opts: dict[str, Any] = dict(
        cell_size=cell_size,
        blocked_fraction=blocked_fraction,
        min_free_fraction=min_free_fraction,
        close_diagonals=close_diagonals,
        crop=crop,
        max_side=max_side,
    )
    if crop is None:
        at_own_size = suffix == ".npy" and (
            resolution is None or abs(resolution - cell_size) <= 1e-12
        )
        opts["crop"] = not at_own_size
    if suffix in (".yaml", ".yml"):
        return _load_map_server_world(p, inclusive=inclusive, **opts)
    if suffix == ".npy":
        return load_npy_map(p, resolution=resolution, **opts)
    if suffix == ".json":
        return load_houseexpo(p, **opts)
    if suffix in IMAGE_SUFFIXES:
        return load_image_map(p, resolution=0.05 if resolution is None else resolution, **opts)
    raise ValueError(
        f"cannot read map {p}: unknown file type {suffix!r} "
        "(use a map_server .yaml, an image, .npy or HouseExpo .json)"
    )


def _load_map_server_world(p: Path, *, inclusive: bool, **opts: Any) -> World:
    grid, info = load_map_server(p, inclusive=inclusive)
    free = grid == FREE
    meta = {
        "origin": list(info.origin),
        "mode": info.mode,
        "negate": info.negate,
        "occupied_thresh": info.occupied_thresh,
        "free_thresh": info.free_thresh,
        "inclusive": inclusive,
        "image": str(info.image),
    }
    return _finish(
        free,
        grid == OCCUPIED,
        source=p,
        fmt="map_server",
        resolution=info.resolution,
        meta=meta,
        **opts,
    )


def load_image_map(
    path: str | Path,
    *,
    resolution: float = 0.05,
    occupied_thresh: float = 0.65,
    free_thresh: float = 0.196,
    negate: bool = False,
    **opts: Any,
) -> World:
    """Load a plain image (black walls, white free) at ``resolution`` metres per pixel.

    Pixels follow the map_server trinary rule with the ROS defaults (0.65 / 0.196): only grey
    values above about 205 are free; unknown greys and transparent pixels are walls.
    """
    p = Path(path)
    grey, alpha = read_image_grey(p)
    grid = pixels_to_occupancy(
        grey, negate=negate, occupied_thresh=occupied_thresh, free_thresh=free_thresh
    )
    if alpha is not None:
        grid[alpha < 255] = UNKNOWN
    meta = {"origin": [0.0, 0.0, 0.0], "free_thresh": free_thresh, "negate": negate}
    return _finish(
        grid == FREE,
        grid == OCCUPIED,
        source=p,
        fmt="image",
        resolution=resolution,
        meta=meta,
        **opts,
    )


def load_npy_map(
    path: str | Path,
    *,
    resolution: float | None = None,
    cell_size: float | None = None,
    crop: bool = False,
    **opts: Any,
) -> World:
    """Load a ``.npy`` array (0 free, anything else wall; 2-D or (H, W, C), see ``map_array_2d``).

    Without ``resolution`` the array is taken to be at the cell size already (no resampling).
    Not cropped by default, so cell coordinates match the array's.
    """
    p = Path(path)
    try:
        arr = np.load(p, allow_pickle=False)
    except (OSError, ValueError) as exc:
        raise ValueError(f"cannot read map array {p}: {_one_line(exc)}") from exc
    arr = map_array_2d(arr, f"map array {p}")
    if resolution is None:
        resolution = DEFAULT_CELL_SIZE if cell_size is None else cell_size
    if cell_size is None:
        cell_size = resolution
    meta = {"origin": [0.0, 0.0, 0.0]}
    arr_free = np.asarray(arr) == 0
    return _finish(
        arr_free,
        ~arr_free,
        source=p,
        fmt="npy",
        resolution=resolution,
        cell_size=cell_size,
        crop=crop,
        meta=meta,
        **opts,
    )


def load_houseexpo(path: str | Path, *, pixel_size: float = 0.0625, **opts: Any) -> World:
    """Load a HouseExpo JSON floor plan.

    The contour ``verts`` (metres) is filled at ``pixel_size`` m per pixel (the official reader's
    16 px/m), its edges are drawn as walls so that folded-back contours become thin walls, the
    outside is wall, and a one-pixel wall border is added; then the mask is resampled like any
    other map. Image x = column; the rows are flipped so that row 0 holds the largest y, as
    for map_server images (the official reader draws y = row, a mirror image), hence
    :func:`cell_center_xy` gives HouseExpo metres. Room boxes are kept as labels in
    ``meta["room_boxes"]`` (cell coordinates ``[row0, col0, row1, col1]``, exclusive ends,
    clipped to the grid).
    """
    from skimage.draw import line, polygon

    p = Path(path)
    try:
        doc = json.loads(p.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ValueError(f"cannot read HouseExpo file {p}: {_one_line(exc)}") from exc
    verts_raw = doc.get("verts") if isinstance(doc, dict) else None
    try:
        verts = np.asarray(verts_raw, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"HouseExpo file {p}: verts must be a list of [x, y] pairs") from exc
    if verts.ndim != 2 or verts.shape[1] != 2 or len(verts) < 3 or not np.isfinite(verts).all():
        raise ValueError(f"HouseExpo file {p}: verts must hold at least 3 finite [x, y] pairs")
    if not pixel_size > 0:
        raise ValueError(f"pixel_size must be > 0 m, got {pixel_size}")
    lo = verts.min(axis=0)
    pix = np.floor((verts - lo) / pixel_size).astype(np.int64) + 1
    w = int(pix[:, 0].max()) + 2
    h = int(pix[:, 1].max()) + 2
    cell_size = float(opts.get("cell_size", DEFAULT_CELL_SIZE))
    max_side = int(opts.get("max_side", MAX_SIDE))
    if max(h, w) * pixel_size / cell_size > max_side:
        raise ValueError(
            f"map {p.name} is too large for the cell size: {h * pixel_size:.1f} x "
            f"{w * pixel_size:.1f} m at {cell_size:g} m per cell exceeds {max_side} cells per side"
        )
    free = np.zeros((h, w), dtype=bool)
    wall = np.zeros((h, w), dtype=bool)
    rr, cc = polygon(pix[:, 1], pix[:, 0], shape=(h, w))
    free[rr, cc] = True
    nxt = np.roll(pix, -1, axis=0)
    for (x0, y0), (x1, y1) in zip(pix.tolist(), nxt.tolist(), strict=True):
        lr, lc = line(y0, x0, y1, x1)
        wall[lr, lc] = True
    free &= ~wall
    # y grows upwards: row 0 = the largest y (the map_server convention)
    free, wall = free[::-1], wall[::-1]
    boxes: list[dict[str, Any]] = []
    rooms = doc.get("room_category", {})
    factor = cell_size / pixel_size
    if isinstance(rooms, dict):
        for cat, items in rooms.items():
            for box in items if isinstance(items, list) else []:
                if not (isinstance(box, list | tuple) and len(box) == 4):
                    continue
                x1, y1, x2, y2 = (float(v) for v in box)
                # pixel edge u (from y = lo - pixel_size upwards) lies at row edge h - u
                boxes.append(
                    {
                        "category": str(cat).lower(),
                        "box_px": [
                            h - ((max(y1, y2) - lo[1]) / pixel_size + 1),
                            (min(x1, x2) - lo[0]) / pixel_size + 1,
                            h - ((min(y1, y2) - lo[1]) / pixel_size + 1),
                            (max(x1, x2) - lo[0]) / pixel_size + 1,
                        ],
                    }
                )
    meta = {
        "origin": [float(lo[0]) - pixel_size, float(lo[1]) - pixel_size, 0.0],
        "house_id": str(doc.get("id", p.stem)),
        "room_num": doc.get("room_num"),
        "flip": "vertical (row 0 = largest y, as map_server)",
    }
    world = _finish(free, wall, source=p, fmt="houseexpo", resolution=pixel_size, meta=meta, **opts)
    offset = cast(list[int], world.meta["crop_offset"])
    r0, c0 = int(offset[0]), int(offset[1])
    hh, ww = world.shape
    out_boxes = []
    for b in boxes:
        br0, bc0, br1, bc1 = (v / factor for v in b["box_px"])
        box = [
            max(0, math.floor(br0) - r0),
            max(0, math.floor(bc0) - c0),
            min(hh, math.ceil(br1) - r0),
            min(ww, math.ceil(bc1) - c0),
        ]
        if box[0] < box[2] and box[1] < box[3]:
            out_boxes.append({"category": b["category"], "box": box})
    world.meta["room_boxes"] = out_boxes
    return world
