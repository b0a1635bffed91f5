"""Structured priors from files: region lists (JSON or YAML) and heat-map images.

A region file holds the structured form of :func:`comres.reasoning.prior.ground_prior`, either a
list of entries or a mapping with a ``regions`` list::

    regions:
      - {name: kitchen, box: [40, 10, 52, 30], weight: 1.0}      # rows 40..51, cols 10..29
      - {polygon: [[20, 50], [20, 70], [35, 60]], weight: 0.6}
      - {text: the far end of the corridor, weight: 0.5}
      - {heatmap: likely.png, weight: 0.8}                       # relative to this file

A ``heatmap`` entry names an image (PNG, PGM, JPEG, ...: grey levels, or colour averaged over
its channels) or a ``.npy`` array, drawn in the grid's orientation (row 0 = the top row, as the
map image); it is resized to the grid and scaled to ``[0, 1]`` by its maximum. In Python the
entry may hold the array itself.

Errors in the file itself (missing, unparsable, not a list of mappings) raise ``ValueError``
naming the file. A bad entry is only a warning when the prior is grounded (nothing is lost).
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import yaml

__all__ = ["load_prior_regions", "read_heatmap"]

_ARRAY_SUFFIXES = (".npy",)


def read_heatmap(source: Any) -> np.ndarray:
    """A heat map as a float64 array, ``(h, w)`` or ``(h, w, c)``.

    Parameters
    ----------
    source : str, Path, ndarray or nested sequence
        An image file (anything Pillow reads), a ``.npy`` file, or the values themselves.

    Raises
    ------
    ValueError
        The file does not exist or cannot be read as an image or array.
    """
    if isinstance(source, str | Path):
        p = Path(source).expanduser()
        if not p.is_file():
            raise ValueError(f"heat-map file {p} does not exist")
        if p.suffix.lower() in _ARRAY_SUFFIXES:
            try:
                return np.asarray(np.load(p, allow_pickle=False), dtype=np.float64)
            except (OSError, ValueError) as exc:
                raise ValueError(f"cannot read heat-map array {p}: {exc}") from None
        from PIL import Image, UnidentifiedImageError

        try:
            with Image.open(p) as opened:
                keep = opened.mode in ("L", "I", "I;16", "F", "RGB", "RGBA", "LA")
                arr = np.asarray(opened if keep else opened.convert("RGBA"), dtype=np.float64)
        except (OSError, UnidentifiedImageError) as exc:
            raise ValueError(f"cannot read heat-map image {p}: {exc}") from None
        if arr.ndim == 3 and arr.shape[2] in (2, 4):  # alpha is not heat
            arr = arr[..., : arr.shape[2] - 1]
        return arr
    try:
        return np.asarray(source, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"heat map is not numeric: {exc}") from None


def load_prior_regions(path: str | Path) -> tuple[dict[str, Any], ...]:
    """Read a region file (``.json``, ``.yaml`` or ``.yml``) into ``TaskSpec.prior_regions``.

    Relative ``heatmap`` paths are made absolute against the file's directory.

    Raises
    ------
    ValueError
        The file is missing, cannot be parsed, or is not a list of mappings (or a mapping with
        a ``regions`` list).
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
    except (UnicodeDecodeError, json.JSONDecodeError, yaml.YAMLError) as exc:
        raise ValueError(f"cannot parse prior region file {p}: {exc}") from None
    if isinstance(data, Mapping):
        if "regions" not in data:
            raise ValueError(f"prior region file {p}: a mapping needs a 'regions' list")
        data = data["regions"]
    if not isinstance(data, list) or not data:
        raise ValueError(f"prior region file {p}: expected a non-empty list of regions")
    out = []
    for k, entry in enumerate(data):
        if not isinstance(entry, Mapping):
            raise ValueError(f"prior region file {p}: entry {k} is not a mapping: {entry!r}")
        e = dict(entry)
        hm = e.get("heatmap")
        if isinstance(hm, str) and not Path(hm).expanduser().is_absolute():
            e["heatmap"] = str((p.parent / hm).resolve())
        out.append(e)
    return tuple(out)
