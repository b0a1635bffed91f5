"""ROS ``map_server`` files without ROS: YAML sidecars, pixel → occupancy, saving, and the
``nav_msgs/OccupancyGrid`` row order.

comres grids are ``grid[row, col]`` with row 0 = the image's **top** row; an
``OccupancyGrid.data`` array starts at the lower-left cell, so converting between the two is a
vertical flip (:func:`to_occupancy_grid_data`, :func:`from_occupancy_grid_data`). Rules follow
ROS 1 map_server and nav2 (see ``docs/maps.md``): each map's own thresholds, strict ``>``/``<``
by default, ``inclusive=True`` for the current nav2 loader, the three modes trinary/scale/raw.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
from PIL import Image, UnidentifiedImageError

from comres.world.cells import FREE, OCCUPIED, UNKNOWN

__all__ = [
    "MapMode",
    "MapYaml",
    "from_occupancy_grid_data",
    "load_map_server",
    "pixels_to_occupancy",
    "read_image_grey",
    "read_map_yaml",
    "save_map_server",
    "to_occupancy_grid_data",
]

MapMode = Literal["trinary", "scale", "raw"]
_MODES = ("trinary", "scale", "raw")


@dataclass(frozen=True, slots=True)
class MapYaml:
    """The fields of a map_server YAML sidecar (``image`` resolved against the YAML's folder)."""

    image: Path
    resolution: float
    origin: tuple[float, float, float]
    negate: bool
    occupied_thresh: float
    free_thresh: float
    mode: MapMode = "trinary"


# --------------------------------------------------------------------------------------------
# reading
# --------------------------------------------------------------------------------------------
def read_map_yaml(path: str | Path) -> MapYaml:
    """Parse and check a map_server YAML file.

    Raises
    ------
    ValueError
        Unreadable file, missing or malformed field, unknown mode, thresholds out of order.
    """
    import yaml

    p = Path(path)
    try:
        doc = yaml.safe_load(p.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise ValueError(f"cannot read map YAML {p}: {_one_line(exc)}") from exc
    if not isinstance(doc, dict):
        raise ValueError(f"map YAML {p} is not a mapping of fields")
    missing = [k for k in ("image", "resolution") if k not in doc]
    if missing:
        raise ValueError(f"map YAML {p} lacks the field(s) {', '.join(missing)}")
    image = Path(str(doc["image"]))
    if not image.is_absolute():
        image = p.parent / image
    res = _number(doc["resolution"], "resolution", p)
    if not res > 0:
        raise ValueError(f"map YAML {p}: resolution must be > 0 m/pixel, got {res}")
    origin_raw = doc.get("origin", [0.0, 0.0, 0.0])
    if not isinstance(origin_raw, list | tuple) or len(origin_raw) != 3:
        raise ValueError(f"map YAML {p}: origin must be [x, y, yaw], got {origin_raw!r}")
    ox, oy, oyaw = (_number(v, "origin", p) for v in origin_raw)
    negate_raw = doc.get("negate", 0)
    if negate_raw in (0, 1, True, False):
        negate = bool(negate_raw)
    else:
        raise ValueError(f"map YAML {p}: negate must be 0 or 1, got {negate_raw!r}")
    occ = _number(doc.get("occupied_thresh", 0.65), "occupied_thresh", p)
    free = _number(doc.get("free_thresh", 0.196), "free_thresh", p)
    if not (0.0 <= free <= occ <= 1.0):
        raise ValueError(
            f"map YAML {p}: need 0 <= free_thresh <= occupied_thresh <= 1, got {free} / {occ}"
        )
    mode = str(doc.get("mode", "trinary")).strip().lower()
    if mode not in _MODES:
        raise ValueError(f"map YAML {p}: unknown mode {mode!r} (use trinary, scale or raw)")
    return MapYaml(image, res, (ox, oy, oyaw), negate, occ, free, mode)  # type: ignore[arg-type]


def read_image_grey(path: str | Path) -> tuple[np.ndarray, np.ndarray | None]:
    """Read an image as grey values.

    Returns
    -------
    grey : (H, W) ndarray of float64
        Mean of the colour channels (R, G, B, or the single grey channel), 0..255; 16-bit
        grey images (mode ``I;16*`` or ``I``) are scaled by 255 / 65535 whatever their values.
    alpha : (H, W) ndarray of uint8 or None
        The alpha channel when the image has one.
    """
    p = Path(path)
    try:
        with Image.open(p) as im:
            im.load()
            img = im.copy()
    except (OSError, UnidentifiedImageError, ValueError) as exc:
        raise ValueError(f"cannot read map image {p}: {_one_line(exc)}") from exc
    if img.mode == "P":
        img = img.convert("RGBA" if "transparency" in img.info else "RGB")
    elif img.mode == "1":
        img = img.convert("L")
    elif img.mode.startswith("I;16") or img.mode == "I":
        # the bit depth comes from the mode, never from the values: 16-bit images (Pillow opens
        # 16-bit PNG/TIFF as I;16 and PGM with maxval > 255 as I, scaled to 0..65535) span
        # 0..65535, so a dark 16-bit map stays dark
        arr16 = np.asarray(img, dtype=np.float64)
        if arr16.size and (arr16.min() < 0 or arr16.max() > 65535):
            raise ValueError(
                f"cannot read map image {p}: mode {img.mode} pixel values outside 0..65535 "
                "(only 8- and 16-bit grey images are supported)"
            )
        return arr16 * 255.0 / 65535.0, None
    elif img.mode == "F":
        raise ValueError(
            f"cannot read map image {p}: floating-point pixels (mode F) have no defined grey "
            "range; save the map as an 8- or 16-bit image"
        )
    arr = np.asarray(img)
    if arr.ndim == 2:
        return arr.astype(np.float64), None
    if img.mode in ("LA", "RGBA", "PA"):
        colour, alpha = arr[..., :-1], arr[..., -1].astype(np.uint8)
    else:
        colour, alpha = arr, None
    return colour.astype(np.float64).mean(axis=2), alpha


def pixels_to_occupancy(
    grey: np.ndarray,
    *,
    alpha: np.ndarray | None = None,
    mode: str = "trinary",
    negate: bool = False,
    occupied_thresh: float = 0.65,
    free_thresh: float = 0.196,
    inclusive: bool = False,
) -> np.ndarray:
    """Turn grey pixel values into ROS occupancy values, as map_server does.

    Parameters
    ----------
    grey : (H, W) ndarray
        Grey value x per pixel, 0..255.
    alpha : (H, W) ndarray of uint8, optional
        Alpha channel. Strict (ROS 1) rules: only ``scale`` mode marks transparent pixels
        (alpha 0) unknown; inclusive (current nav2) rules: any alpha < 255 is unknown.
    mode : {"trinary", "scale", "raw"}
    negate : bool
        ``p = x / 255`` instead of ``(255 - x) / 255``; in raw mode ``x`` becomes ``255 - x``.
    occupied_thresh, free_thresh : float
        Thresholds on p (0..1).
    inclusive : bool
        ``p >= occ`` / ``p <= free`` (current nav2) instead of the strict ``>`` / ``<`` of ROS 1
        and the classic nav2 loader. Inclusive comparisons are made in float32 as nav2 does.

    Returns
    -------
    (H, W) ndarray of int8
        -1 unknown, 0 free, 100 occupied; scale mode gives 1..99 between the thresholds, raw
        mode gives x where 0 <= x <= 100.
    """
    if mode not in _MODES:
        raise ValueError(f"unknown map mode {mode!r} (use trinary, scale or raw)")
    x = np.asarray(grey, dtype=np.float64)
    if negate:
        x = 255.0 - x
    out = np.full(x.shape, UNKNOWN, dtype=np.int8)
    if mode == "raw":
        xr = np.rint(x)
        ok = (xr >= 0) & (xr <= 100)
        out[ok] = xr[ok].astype(np.int8)
        return out
    p = (255.0 - x) / 255.0
    if inclusive:
        p32 = p.astype(np.float32)
        occ = p32 >= np.float32(occupied_thresh)
        free = (p32 <= np.float32(free_thresh)) & ~occ
    else:
        occ = p > occupied_thresh
        free = (p < free_thresh) & ~occ
    out[occ] = OCCUPIED
    out[free] = FREE
    if mode == "scale":
        mid = ~occ & ~free
        span = max(occupied_thresh - free_thresh, 1e-12)
        ratio = (p[mid] - free_thresh) / span
        vals = np.rint(100.0 * ratio) if inclusive else np.rint(99.0 * ratio)
        out[mid] = np.clip(vals, 1, 99).astype(np.int8)
    if alpha is not None:
        a = np.asarray(alpha)
        if inclusive:
            out[a < 255] = UNKNOWN
        elif mode == "scale":
            out[a == 0] = UNKNOWN
    return out


def load_map_server(path: str | Path, *, inclusive: bool = False) -> tuple[np.ndarray, MapYaml]:
    """Read a map_server YAML + image pair into an occupancy grid (row 0 = image top).

    Returns
    -------
    grid : (H, W) ndarray of int8
        ROS values (see :func:`pixels_to_occupancy`), image orientation.
    info : MapYaml
    """
    info = read_map_yaml(path)
    if not info.image.is_file():
        raise ValueError(f"map image {info.image} named by {path} does not exist")
    grey, alpha = read_image_grey(info.image)
    grid = pixels_to_occupancy(
        grey,
        alpha=alpha,
        mode=info.mode,
        negate=info.negate,
        occupied_thresh=info.occupied_thresh,
        free_thresh=info.free_thresh,
        inclusive=inclusive,
    )
    return grid, info


def save_map_server(
    grid: np.ndarray,
    yaml_path: str | Path,
    *,
    resolution: float,
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0),
    occupied_thresh: float = 0.65,
    free_thresh: float = 0.196,
) -> Path:
    """Write ``grid`` (row 0 = top) as a trinary map_server pair, the way nav2 saves.

    Unknown becomes 205, values ``<= free_thresh * 100`` become 254, values
    ``>= occupied_thresh * 100`` become 0, everything else 205. The image is a PGM next to the
    YAML with the same stem. Returns the YAML path.
    """
    g = np.asarray(grid)
    if g.ndim != 2:
        raise ValueError(f"grid must be 2-D, got shape {g.shape}")
    yp = Path(yaml_path)
    img = np.full(g.shape, 205, dtype=np.uint8)
    known = g >= 0
    img[known & (g <= free_thresh * 100)] = 254
    img[known & (g >= occupied_thresh * 100)] = 0
    img_path = yp.with_suffix(".pgm")
    Image.fromarray(img, mode="L").save(img_path)
    text = (
        f"image: {img_path.name}\nmode: trinary\nresolution: {resolution}\n"
        f"origin: [{origin[0]}, {origin[1]}, {origin[2]}]\nnegate: 0\n"
        f"occupied_thresh: {occupied_thresh}\nfree_thresh: {free_thresh}\n"
    )
    yp.write_text(text, encoding="utf-8")
    return yp


def to_occupancy_grid_data(grid: np.ndarray) -> np.ndarray:
    """Flatten a grid (row 0 = top) into ROS ``OccupancyGrid.data`` order (row 0 = bottom)."""
    return np.ascontiguousarray(np.flipud(np.asarray(grid, dtype=np.int8))).ravel()


def from_occupancy_grid_data(data: np.ndarray, width: int, height: int) -> np.ndarray:
    """Inverse of :func:`to_occupancy_grid_data`: ``(height, width)`` int8 with row 0 = top."""
    arr = np.asarray(data, dtype=np.int8)
    if arr.size != width * height:
        raise ValueError(f"OccupancyGrid data has {arr.size} cells, expected {width}x{height}")
    return np.flipud(arr.reshape(height, width)).copy()


# --------------------------------------------------------------------------------------------
def _number(v: object, field_name: str, p: Path) -> float:
    if isinstance(v, bool) or not isinstance(v, int | float):
        raise ValueError(f"map YAML {p}: {field_name} must be a number, got {v!r}")
    f = float(v)
    if not math.isfinite(f):
        raise ValueError(f"map YAML {p}: {field_name} must be finite, got {v!r}")
    return f


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__
