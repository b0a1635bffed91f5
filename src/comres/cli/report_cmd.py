"""``comres report``: tables and plots from a benchmark results database."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from comres.cli.checks import check_output_dir

__all__ = ["register"]


def register(sub: Any) -> None:
    """Add the ``report`` sub-command."""
    p = sub.add_parser(
        "report",
        help="write benchmark tables (Markdown, LaTeX, CSV) and plots from a results database",
        description=(
            "Read DB_OR_DIR (a results.sqlite file or the folder holding it) and write "
            "Table I/II/III layouts, per-group statistics with paired tests against a baseline, "
            "and coverage/step plots into OUT."
        ),
    )
    p.add_argument("db", metavar="DB_OR_DIR", type=Path, help="results.sqlite or its folder")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument(
        "--baseline",
        default=None,
        help="planner label for improvement %% and paired tests (default: the "
        "experiment's baseline)",
    )
    p.add_argument("--html", action="store_true", help="also write report.html")
    p.add_argument("--no-plots", action="store_true", help="tables only")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Execute ``comres report``."""
    from comres.benchmark.report import write_report

    check_output_dir("--out", args.out)
    files = write_report(
        args.db, args.out, baseline=args.baseline, html_page=args.html, plots=not args.no_plots
    )
    for f in files:
        print(f)
    return 0
