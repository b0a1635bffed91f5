"""The structured-prior flags that ``comres run`` and ``comres render`` share."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

__all__ = ["add_prior_file_arguments", "prior_regions_from_args"]


def add_prior_file_arguments(p: argparse.ArgumentParser) -> None:
    """``--prior-regions FILE`` and ``--prior-heatmap IMAGE``."""
    p.add_argument(
        "--prior-regions",
        type=Path,
        default=None,
        metavar="FILE",
        help="structured prior: a JSON/YAML list of regions (box, polygon, heatmap, text; "
        "each with an optional weight), combined with --prior",
    )
    p.add_argument(
        "--prior-heatmap",
        type=Path,
        default=None,
        metavar="IMAGE",
        help="structured prior: a grey heat-map image or .npy covering the grid (row 0 = top; "
        "brighter = more likely, black = 0)",
    )


def prior_regions_from_args(args: argparse.Namespace) -> tuple[dict[str, Any], ...]:
    """``TaskSpec.prior_regions`` from the two flags (a bad file raises ``ValueError``)."""
    from comres.reasoning.prior_files import load_prior_regions, read_heatmap

    regions: tuple[dict[str, Any], ...] = ()
    if args.prior_regions is not None:
        regions = load_prior_regions(args.prior_regions)  # reads its heat maps too
    if args.prior_heatmap is not None:
        read_heatmap(args.prior_heatmap)  # missing or unreadable: an error, not a lost prior
        hm = str(args.prior_heatmap.resolve())
        regions = (*regions, {"name": args.prior_heatmap.name, "heatmap": hm})
    return regions
