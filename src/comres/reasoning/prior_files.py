"""Structured priors from files: region lists (JSON or YAML) and heat maps.

A region file holds the structured form of :func:`comres.reasoning.prior.ground_prior`, either a
list of entries or a mapping with a ``regions`` list::

    regions:
      - {name: kitchen, box: [40, 10, 52, 30], weight: 1.0}      # rows 40..51, cols 10..29
      - {polygon: [[20, 50], [20, 70], [35, 60]], weight: 0.6}
      - {text: the far end of the corridor, weight: 0.5}
      - {heatmap: likely.png, weight: 0.8}                       # relative to this file

Every entry has exactly one of ``box``, ``polygon``, ``heatmap`` or ``text``, and optionally
``name`` and ``weight`` (in ``[0, 1]``, default 1); any other key is an error (a typo such as
``wieght`` would otherwise be a silent weight of 1).

A heat map is an image (anything Pillow reads) or a ``.npy`` array that covers exactly the
grid, row 0 at the top (as the map image, without the rendered title and axes): **brighter =
more likely, black = 0**. It is resized to the grid (a larger image is max-pooled first, so a
thin stroke survives) and scaled to ``[0, 1]`` by its maximum. Colour is read as brightness
(the mean of red, green and blue, with a warning: a colour map such as *jet* does not survive
that); an alpha channel multiplies the brightness. In Python an entry may hold the array.

Errors in a file (missing, unparsable, not a list of well-formed entries) raise ``ValueError``
naming the file; when a prior is grounded, a bad entry is a warning and is skipped.
"""

from __future__ import annotations

import json
import math
import numbers
from collections.abc import Mapping
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import yaml

__all__ = [
    "REGION_KINDS",
    "check_region_entry",
    "heatmap_field",
    "heatmap_weights",
    "load_prior_regions",
    "read_heatmap",
    "yaml_problem",
]

#: The keys that say what a structured prior entry is; each entry has exactly one.
REGION_KINDS = ("box", "polygon", "heatmap", "text")
_KEYS = {*REGION_KINDS, "name", "weight"}


def check_region_entry(entry: Any, *, files_only: bool = False) -> None:
    """Raise ``ValueError`` saying what is wrong with one structured prior entry.

    ``files_only``: a heat map must be a file path (experiment and region files), not an
    array.
    """
    if not isinstance(entry, Mapping):
        raise ValueError(f"not a mapping: {entry!r}")
    kinds = [k for k in REGION_KINDS if k in entry]
    if len(kinds) != 1:
        raise ValueError(f"needs exactly one of box, polygon, heatmap or text, got {sorted(entry)}")
    unknown = sorted(set(entry) - _KEYS)
    if unknown:
        raise ValueError(f"unknown key(s) {unknown}; allowed: {sorted(_KEYS)}")
    weight = entry.get("weight", 1.0)
    if (
        isinstance(weight, bool)
        or not isinstance(weight, numbers.Real)
        or not 0 <= float(weight) <= 1
    ):
        raise ValueError(f"weight must be a number in [0, 1], got {weight!r}")
    value = entry[kinds[0]]
    if kinds[0] == "box":
        if not _numbers(value, 4):
            raise ValueError(f"box must be [r0, c0, r1, c1], got {value!r}")
    elif kinds[0] == "polygon":
        if not (isinstance(value, list | tuple | np.ndarray) and len(value) >= 3) or not all(
            _numbers(p, 2) for p in value
        ):
            raise ValueError(f"polygon must be at least 3 [row, col] vertices, got {value!r}")
    elif kinds[0] == "text":
        if not isinstance(value, str) or not value.strip():
            raise ValueError(f"text must be a non-empty string, got {value!r}")
    elif files_only and not isinstance(value, str | Path):
        raise ValueError("heatmap must be a file path (image or .npy)")


def _numbers(value: Any, n: int) -> bool:
    return (
        isinstance(value, list | tuple | np.ndarray)
        and len(value) == n
        and all(isinstance(v, numbers.Real) and not isinstance(v, bool) for v in value)
        and all(math.isfinite(v) for v in value)
    )


def read_heatmap(source: Any) -> np.ndarray:
    """A heat map as a float64 array, ``(h, w)`` or ``(h, w, c)`` (an alpha channel kept last).

    Parameters
    ----------
    source : str, Path, ndarray or nested sequence
        An image file (anything Pillow reads; the EXIF orientation is applied), a ``.npy``
        file, or the values themselves. Files are read once per content (path, size and
        modification time), not once per coordination step.

    Raises
    ------
    ValueError
        The file does not exist or cannot be read as an image or a numeric array.
    """
    if isinstance(source, str | Path):
        return _read_file(*_file_key(source))
    try:
        return np.asarray(source, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"heat map is not numeric: {exc}") from None


def heatmap_field(source: Any, shape: tuple[int, int]) -> tuple[np.ndarray | None, list[str]]:
    """:func:`heatmap_weights` of :func:`read_heatmap` ``(source)``; for a file, computed once
    per content and grid shape (a planner grounds its prior at every coordination step, and
    resizing a large image is the costly part). The weights may be read-only."""
    if isinstance(source, str | Path):
        weights, warnings = _file_field(*_file_key(source), shape)
        return weights, list(warnings)
    return heatmap_weights(read_heatmap(source), shape)


def _file_key(source: str | Path) -> tuple[str, int, int]:
    """(resolved path, modification time, size) of a heat-map file: its cache key."""
    p = Path(source).expanduser().resolve()
    try:
        st = p.stat()
    except OSError:
        raise ValueError(f"heat-map file {p} does not exist") from None
    if not p.is_file():
        raise ValueError(f"heat-map file {p} is not a file")
    return str(p), st.st_mtime_ns, st.st_size


@lru_cache(maxsize=16)
def _file_field(
    path: str, mtime_ns: int, size: int, shape: tuple[int, int]
) -> tuple[np.ndarray | None, tuple[str, ...]]:
    weights, warnings = heatmap_weights(_read_file(path, mtime_ns, size), shape)
    if weights is not None:
        weights.setflags(write=False)  # shared by every caller of the cache
    return weights, tuple(warnings)


@lru_cache(maxsize=16)
def _read_file(path: str, mtime_ns: int, size: int) -> np.ndarray:
    p = Path(path)
    if p.suffix.lower() == ".npy":
        try:
            arr = np.asarray(np.load(p, allow_pickle=False), dtype=np.float64)
        except (OSError, TypeError, ValueError) as exc:
            raise ValueError(f"cannot read heat-map array {p}: {exc}") from None
    else:
        from PIL import Image, ImageOps, UnidentifiedImageError

        try:
            with Image.open(p) as opened:
                im = ImageOps.exif_transpose(opened) or opened
                mode = im.mode
                keep = mode.startswith(("I", "F")) or mode in ("L", "LA", "RGB", "RGBA")
                arr = np.asarray(im if keep else im.convert("RGBA"), dtype=np.float64)
        except (OSError, UnidentifiedImageError, ValueError) as exc:
            raise ValueError(f"cannot read heat-map image {p}: {exc}") from None
    arr.setflags(write=False)  # shared by every caller of the cache
    return arr


def heatmap_weights(arr: np.ndarray, shape: tuple[int, int]) -> tuple[np.ndarray | None, list[str]]:
    """Weights in ``[0, 1]`` of shape ``shape`` from a heat map, and warnings.

    ``(h, w)`` values, or ``(h, w, c)``: 1 or 3 channels are brightness or colour, 2 or 4 end
    in alpha, which multiplies the brightness. None (with the reason) when the map says
    nothing: not 2-D, NaN or infinite values, all zero, or the same value everywhere.
    """
    a = np.asarray(arr, dtype=np.float64)
    warnings: list[str] = []
    if a.ndim == 3 and a.shape[2] in (1, 2, 3, 4):  # channels last, as images are
        alpha = a[..., -1] if a.shape[2] in (2, 4) else None
        colour = a[..., :-1] if alpha is not None else a[..., :3]
        if colour.shape[2] >= 3 and np.isfinite(colour).all():
            spread = float((colour.max(axis=2) - colour.min(axis=2)).max())
            if spread > 0.1 * max(float(colour.max() - colour.min()), 1e-12):
                warnings.append(
                    "heat map is in colour; read as brightness (the mean of red, green and "
                    "blue): draw it in grey, brighter = more likely"
                )
        a = colour.mean(axis=2)
        if alpha is not None and np.isfinite(alpha).all() and alpha.max() > alpha.min():
            a = a * (alpha / alpha.max())
    if a.ndim != 2 or a.size == 0:
        return None, [
            f"a heat-map prior must be a 2-D array, or (h, w, c) with 1 to 4 channels last "
            f"(an image), got shape {np.shape(arr)}"
        ]
    if not np.isfinite(a).all():
        return None, ["heat-map prior contains NaN or infinite values; using uniform weights"]
    if (a < 0).any():
        warnings.append("heat-map prior has negative values; clipped to 0")
        a = np.clip(a, 0, None)
    if a.shape != shape:
        ratio = (a.shape[1] / a.shape[0]) / (shape[1] / shape[0])
        if abs(ratio - 1) > 0.05:
            warnings.append(
                f"heat map is {a.shape[0]}x{a.shape[1]} and the grid {shape[0]}x{shape[1]}: "
                "stretched to fit (it must cover exactly the grid)"
            )
        a = _resize(a, shape)
    peak, low = float(a.max()), float(a.min())
    if peak <= 0:
        return None, [*warnings, "heat-map prior is all zero; using uniform weights"]
    if peak == low:
        return None, [*warnings, "heat-map prior is the same everywhere; using uniform weights"]
    return (a / peak).astype(np.float32), warnings


def _resize(a: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Bilinear resize to ``shape``; a map at least twice as large is max-pooled first, so
    a stroke thinner than a grid cell is not averaged away."""
    from skimage.measure import block_reduce
    from skimage.transform import resize

    fy, fx = a.shape[0] // shape[0], a.shape[1] // shape[1]
    if fy >= 2 or fx >= 2:
        a = block_reduce(a, (max(fy, 1), max(fx, 1)), np.max)
    if a.shape == shape:
        return a
    out: np.ndarray = resize(a, shape, order=1, mode="edge", anti_aliasing=False)
    return out


def yaml_problem(exc: yaml.YAMLError) -> str:
    """A PyYAML error in one line: the problem and where (PyYAML's own text spans lines)."""
    problem = getattr(exc, "problem", None)
    mark = getattr(exc, "problem_mark", None)
    if not problem:
        return " ".join(str(exc).split())
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
    return f"{problem}{where}"


def load_prior_regions(path: str | Path) -> tuple[dict[str, Any], ...]:
    """Read a region file (``.json``, ``.yaml`` or ``.yml``) into ``TaskSpec.prior_regions``.

    Relative ``heatmap`` paths are made absolute against the file's directory, and every
    heat map is read once here, so a missing or unreadable one is an error now.

    Raises
    ------
    ValueError
        The file is missing or cannot be parsed, it is not a list of entries (or a mapping
        with a ``regions`` list), or an entry is malformed (see :func:`check_region_entry`).
    """
    p = Path(path).expanduser()
    if not p.is_file():
        raise ValueError(f"prior region file {p} does not exist")
    suffix = p.suffix.lower()
    if suffix not in (".json", ".yaml", ".yml"):
        raise ValueError(f"prior region file {p} must end in .json, .yaml or .yml")
    try:
        text = p.read_text(encoding="utf-8")
        data: Any = json.loads(text) if suffix == ".json" else yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ValueError(f"cannot parse prior region file {p}: {yaml_problem(exc)}") from None
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ValueError(f"cannot parse prior region file {p}: {exc}") from None
    if isinstance(data, Mapping):
        if "regions" not in data:
            raise ValueError(f"prior region file {p}: a mapping needs a 'regions' list")
        data = data["regions"]
    if not isinstance(data, list) or not data:
        raise ValueError(f"prior region file {p}: expected a non-empty list of regions")
    out = []
    for k, entry in enumerate(data):
        try:
            check_region_entry(entry, files_only=True)
        except ValueError as exc:
            raise ValueError(f"prior region file {p}: entry {k}: {exc}") from None
        e = dict(entry)
        hm = e.get("heatmap")
        if isinstance(hm, str):
            if not Path(hm).expanduser().is_absolute():
                e["heatmap"] = str((p.parent / hm).resolve())
            try:
                read_heatmap(e["heatmap"])
            except ValueError as exc:
                raise ValueError(f"prior region file {p}: entry {k}: {exc}") from None
        out.append(e)
    return tuple(out)
