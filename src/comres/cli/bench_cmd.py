"""``comres bench``: run a built-in protocol or an experiment file into an output folder."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from comres.cli.checks import check_output_dir

__all__ = ["register"]


def register(sub: Any) -> None:
    """Add the ``bench`` sub-command."""
    p = sub.add_parser(
        "bench",
        help="run a benchmark protocol (paper, fixed, ablation, quick) or an experiment file",
        description=(
            "Run every episode of an experiment and store one row per episode in "
            "OUT/results.sqlite. Built-in protocols: paper (Table I), fixed (Table II), "
            "ablation (Table III), quick (smoke test). A killed run continues with --resume."
        ),
    )
    p.add_argument(
        "experiment",
        metavar="PROTOCOL_OR_FILE",
        help="built-in protocol name or a .yaml/.yml/.toml experiment file",
    )
    p.add_argument("--out", type=Path, help="output folder (required unless --dump-config)")
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        help="local processes (default: CPU count; 1 = serial in this process)",
    )
    p.add_argument(
        "--executor",
        choices=("local", "ray"),
        default="local",
        help="local process pool (default) or Ray (optional extra comres[ray])",
    )
    p.add_argument("--address", default=None, help="Ray cluster address (with --executor ray)")
    p.add_argument("--resume", action="store_true", help="skip episodes already stored in OUT")
    p.add_argument(
        "--planners",
        default=None,
        help="comma-separated planner labels to run (default: all of the experiment)",
    )
    p.add_argument("--logs", action="store_true", help="also write a JSON-lines log per episode")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--no-report", action="store_true", help="do not write the report afterwards")
    p.add_argument(
        "--dump-config", action="store_true", help="print the experiment as YAML and exit"
    )
    p.set_defaults(func=run)


def load(spec: str) -> Any:
    """A built-in protocol by name, else an experiment file."""
    from comres.benchmark.config import load_experiment
    from comres.benchmark.protocols import PROTOCOLS, builtin_protocol

    if spec in PROTOCOLS:
        return builtin_protocol(spec)
    path = Path(spec)
    if not path.exists():
        raise ValueError(
            f"{spec!r} is neither a built-in protocol ({', '.join(PROTOCOLS)}) nor a file"
        )
    return load_experiment(path)


def run(args: argparse.Namespace) -> int:
    """Execute ``comres bench``."""
    import yaml

    from comres.benchmark.executor import run_experiment

    cfg = load(args.experiment)
    if args.dump_config:
        sys.stdout.write(yaml.safe_dump(cfg.model_dump(mode="json"), sort_keys=False))
        return 0
    if args.out is None:
        raise ValueError("--out DIR is required")
    check_output_dir("--out", args.out)
    planners = [s.strip() for s in args.planners.split(",") if s.strip()] if args.planners else None
    summary = run_experiment(
        cfg,
        args.out,
        workers=args.workers,
        executor=args.executor,
        address=args.address,
        resume=args.resume,
        planners=planners,
        progress=False if args.no_progress else None,
        logs=args.logs,
    )
    if summary.skipped_planners:
        print(f"skipped (not installed): {', '.join(summary.skipped_planners)}", file=sys.stderr)
    print(
        f"{cfg.name}: {summary.done} episodes run, {summary.skipped} already stored, "
        f"{summary.failed} failed, {summary.seconds:.1f} s wall -> {summary.db_path}"
    )
    if not args.no_report:
        from comres.benchmark.report import write_report

        files = write_report(summary.db_path, args.out)
        table = args.out / f"{cfg.name}.md"
        if table.exists():
            print(table.read_text(encoding="utf-8"))
        print(f"report: {files[0]}")
    return 1 if summary.failed else 0
