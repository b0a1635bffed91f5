"""``comres run``: one episode on a generated building or a map file."""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

from comres.cli.checks import check_min, check_output_dir, check_positive
from comres.cli.prior_args import add_prior_file_arguments, prior_regions_from_args
from comres.cli.prior_check import prior_messages, target_in_prior, team, team_starts
from comres.cli.scenario import load_map_world, robot_spec, starts_and_target, team_specs
from comres.planners.base import TaskSpec
from comres.planners.registry import available_planners, make_planner
from comres.reasoning.prior import PAPER_PRIOR, prior_alias
from comres.reasoning.redact import redact
from comres.simulation.config import DEFAULT_MAX_STEPS, EpisodeConfig, EpisodeResult
from comres.world.cells import Position
from comres.world.generator import SCALE_ROBOTS, SCALES, generate_building
from comres.world.world import World

__all__ = ["load_world", "parse_cell", "register"]

DEFAULT_PLANNER = "comres"


def parse_cell(text: str) -> tuple[int, int]:
    """Parse ``"ROW,COL"`` into ``(row, col)``."""
    parts = text.replace(" ", "").split(",")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"expected ROW,COL, got {text!r}")
    try:
        return (int(parts[0]), int(parts[1]))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected two integers ROW,COL, got {text!r}") from None


def _planner_option(text: str) -> tuple[str, Any]:
    if "=" not in text:
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE, got {text!r}")
    key, value = text.split("=", 1)
    try:
        parsed: Any = json.loads(value)
    except json.JSONDecodeError:
        parsed = value
    return key.strip().replace("-", "_"), parsed


def register(sub: Any) -> None:
    """Add the ``run`` sub-command."""
    p = sub.add_parser(
        "run",
        help="run one exploration or search episode",
        description="Run one episode and print a one-line summary (or --json). Positions are "
        "(row, col) with row 0 at the top of the map.",
    )
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scale", choices=sorted(SCALE_ROBOTS), default="small")
    where.add_argument(
        "--map",
        type=Path,
        help="map file: .npy (0 free / 1 wall), map_server .yaml, PNG/PGM image or HouseExpo .json",
    )
    p.add_argument(
        "--preset",
        choices=sorted(SCALES),
        default="reference",
        help="generated array sizes: the reference code's or the paper's",
    )
    p.add_argument(
        "--map-seed",
        type=int,
        default=None,
        help="seed of the generated building (default: --seed)",
    )
    p.add_argument("--cell-size", type=float, default=0.4, help="metres per cell for map files")
    p.add_argument("--robots", type=int, default=None, help="team size (default: 2/4/6 by scale)")
    p.add_argument(
        "--spec",
        type=robot_spec,
        action="append",
        default=None,
        metavar="RANGE,FOV_DEG,VMAX,DSAFE",
        help="robot spec (repeat once per robot for a heterogeneous team; one "
        "value applies to all); default 10,60,1,1",
    )
    p.add_argument("--task", choices=("explore", "search"), default="explore")
    p.add_argument(
        "--planner",
        default=DEFAULT_PLANNER,
        help="registered planner name (see `comres run --list-planners`)",
    )
    p.add_argument("--list-planners", action="store_true", help="print planner names and exit")
    p.add_argument("--backend", default=None, help="comres planner: offline | openai | replay")
    p.add_argument("--model", default=None, help="comres planner: model name (default gpt-4o)")
    p.add_argument("--base-url", default=None, help="comres planner: OpenAI-compatible base URL")
    p.add_argument(
        "--api-key-env",
        default=None,
        help="comres planner: environment variable holding the API key (default "
        "OPENAI_API_KEY); keys are never taken from the command line",
    )
    p.add_argument(
        "--retries", type=int, default=None, help="comres planner: re-asks after the first try"
    )
    p.add_argument("--image-detail", choices=("low", "high", "auto"), default=None)
    p.add_argument(
        "--view",
        default=None,
        help="comres planner: vision | vision+skeleton | vision+skeleton+prior | full",
    )
    p.add_argument(
        "--cassette",
        type=Path,
        default=None,
        help="comres planner: record to / replay from this JSON-lines cassette",
    )
    p.add_argument(
        "--planner-opt",
        action="append",
        type=_planner_option,
        default=[],
        metavar="KEY=VALUE",
        help="extra planner option (JSON values), repeatable",
    )
    p.add_argument(
        "--prior",
        default=None,
        help=f"natural-language prior (Key Initial Information); 'paper' uses {PAPER_PRIOR!r}",
    )
    add_prior_file_arguments(p)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--t-h", type=int, default=50, help="steps between coordination calls (T_H; default 50)"
    )
    p.add_argument(
        "--max-steps",
        type=int,
        default=None,
        help="step limit (default 1000 / 1500 / 2000 by scale)",
    )
    p.add_argument(
        "--start",
        type=parse_cell,
        action="append",
        default=None,
        metavar="ROW,COL",
        help="start cell, repeatable (default: at the entrance)",
    )
    p.add_argument(
        "--target",
        type=parse_cell,
        default=None,
        metavar="ROW,COL",
        help="search target (default: a seeded free cell in a room)",
    )
    p.add_argument(
        "--target-in-prior",
        action="store_true",
        help="draw the search target (seeded) inside the region the prior names, by the "
        "benchmark's own rule (its 'target_region: prior')",
    )
    p.add_argument("--coverage", choices=("paper", "reference"), default="paper")
    p.add_argument(
        "--plan-latency",
        choices=("none", "wall"),
        default="none",
        help="'wall': plans arrive after their wall time while robots keep moving",
    )
    p.add_argument("--step-seconds", type=float, default=1.0)
    p.add_argument(
        "--no-soft-penalties",
        action="store_true",
        help="other robots are hard obstacles only in A* (the paper's text), without the "
        "reference's extra costs near them",
    )
    p.add_argument(
        "--out", type=Path, default=None, help="folder for result.json and episode.jsonl"
    )
    p.add_argument(
        "--replay",
        type=Path,
        default=None,
        help="folder for the replay (GIF and self-contained HTML)",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=run)


def _map_label(path: Path) -> str:
    """A map's name for the summary: the file stem, or its folder's name when the stem says
    nothing (``aws_small_house/map.yaml`` is "aws_small_house")."""
    generic = {"map", "maps", "occupancy", "grid", "floor", "floorplan"}
    if path.stem.lower() in generic and path.resolve().parent.name:
        return path.resolve().parent.name
    return path.stem


def load_world(args: argparse.Namespace) -> tuple[World, str]:
    """The world named by ``--map`` or ``--scale`` and a label for it."""
    if args.map is not None:
        return load_map_world(args.map, args.cell_size), _map_label(args.map)
    seed = args.seed if args.map_seed is None else args.map_seed
    return generate_building(args.scale, seed, preset=args.preset), args.scale


def _planner_options(args: argparse.Namespace) -> dict[str, Any]:
    opts: dict[str, Any] = dict(args.planner_opt)
    for key in (
        "backend",
        "model",
        "base_url",
        "api_key_env",
        "retries",
        "image_detail",
        "view",
        "cassette",
    ):
        value = getattr(args, key)
        if value is not None:
            if args.planner != "comres":
                raise ValueError(f"--{key.replace('_', '-')} applies to the comres planner only")
            opts[key] = str(value) if isinstance(value, Path) else value
    return opts


def _say(line: str) -> None:
    if line:
        print(line, file=sys.stderr)


def _target_in_prior(
    config: EpisodeConfig, world: World, cells: list[Position], seed: int
) -> Position:
    """``--target-in-prior``: the seeded target inside the prior's region (a note when the
    region is the whole map, so the target is drawn anywhere)."""
    target, narrower = target_in_prior(world, config.task, cells, config.specs, seed)
    if not narrower:
        _say(
            "comres run: --target-in-prior: the prior's region by the benchmark's rule is the "
            "whole reachable map here (its words name nothing narrower), so the target is "
            "drawn anywhere"
        )
    return target


def _say_what_the_prior_means(
    args: argparse.Namespace, config: EpisodeConfig, world: World, cells: list[Position], n: int
) -> None:
    """How the prior was understood and what it means on the ground truth; for a search,
    whether the target (the given, drawn or the simulator's default one) lies outside it."""
    from comres.simulation.starts import episode_default_target

    target = None
    if args.task == "search":
        target = config.target or episode_default_target(
            world, config.seed, cells, team(n, config.specs)
        )
    for line in prior_messages(
        config.task, world, cells, target=target, drawn_in_prior=args.target_in_prior
    ):
        _say(line)


def _check_target_in_prior(
    args: argparse.Namespace, prior: str | None, regions: tuple[dict[str, Any], ...]
) -> None:
    if args.task != "search":
        raise ValueError("--target-in-prior applies to --task search only")
    if args.target is not None:
        raise ValueError("--target-in-prior draws the target; do not give --target as well")
    if not (prior or regions):
        raise ValueError("--target-in-prior needs a prior (--prior, --prior-regions, ...)")


def _explored(result: Any, metric: str) -> str:
    """The summary's coverage: the metric completion was judged on, named when not the paper's."""
    if metric == "reference":
        return f"explored {result.coverage_reference:.1%} (reference metric)"
    return f"explored {result.coverage:.1%}"


def run(args: argparse.Namespace) -> int:
    """Run the episode; exit 0 on success, 1 when the step limit was reached."""
    if args.list_planners:
        print("\n".join(available_planners()))
        return 0
    for flag, value in (("--robots", args.robots), ("--max-steps", args.max_steps)):
        check_min(flag, value, 1)
    check_min("--seed", args.seed, 0)
    check_min("--map-seed", args.map_seed, 0)
    check_positive("--cell-size", args.cell_size)
    check_positive("--step-seconds", args.step_seconds)
    check_output_dir("--out", args.out)
    check_output_dir("--replay", args.replay)
    world, label = load_world(args)
    names = available_planners()
    if args.planner not in names:
        raise ValueError(f"unknown planner {args.planner!r}; available: {', '.join(names)}")
    planner = make_planner(args.planner, **_planner_options(args))  # options are re-listed below
    prior = prior_alias(args.prior)
    regions = prior_regions_from_args(args)
    n: int = args.robots if args.robots is not None else (len(args.start) if args.start else 0)
    if args.spec and len(args.spec) > 1:
        n = n or len(args.spec)
    if not n:
        default = int(world.meta.get("robots", 2))  # type: ignore[call-overload]
        n = SCALE_ROBOTS.get(label, default) if args.map is None else default
    # a map file's defaults never come from its name (a folder called "large" is no scale)
    max_steps = args.max_steps
    if max_steps is None:
        max_steps = DEFAULT_MAX_STEPS.get(label, 2000) if args.map is None else 2000
    specs = team_specs(args.spec, n)
    starts, target = starts_and_target(
        world,
        n,
        specs,
        task=args.task,
        seed=args.seed,
        starts=tuple(args.start) if args.start else None,
        target=args.target,
    )
    config = EpisodeConfig(
        task=TaskSpec(kind=args.task, prior=prior, prior_regions=regions),
        n_robots=n,
        specs=specs,
        t_h=args.t_h,
        max_steps=max_steps,
        starts=starts,
        target=target,
        seed=args.seed,
        coverage=args.coverage,
        plan_latency=args.plan_latency,
        step_seconds=args.step_seconds,
        soft_penalties=not args.no_soft_penalties,
    )
    if args.target_in_prior:
        _check_target_in_prior(args, prior, regions)
    if args.target is not None and args.task != "search":
        raise ValueError("--target applies to --task search only")
    if args.backend in (None, "offline", "replay"):  # these read no model, URL or detail
        unused = [f for f in ("model", "base_url", "image_detail") if getattr(args, f) is not None]
        if unused:
            flags = ", ".join("--" + f.replace("_", "-") for f in unused)
            _say(f"comres run: note: {flags} not used by the {args.backend or 'offline'} backend")
    if prior or regions:
        cells = team_starts(world, n, config.specs, config.starts)
        if args.target_in_prior:
            config = replace(config, target=_target_in_prior(config, world, cells, args.seed))
        _say_what_the_prior_means(args, config, world, cells, n)
    if args.plan_latency == "wall" and (args.backend == "replay" or args.cassette):
        print(
            "note: --plan-latency wall delays each plan by the planning time measured now, not"
            " by the recorded one, so a replayed episode can differ from its recording (and"
            " miss the cassette); record and replay with --plan-latency none to compare",
            file=sys.stderr,
        )
    from comres.simulation.episode import run_episode

    observer = None
    if args.replay is not None:
        from comres.viz.replay import EpisodeRecorder

        observer = EpisodeRecorder()
    log_path = None
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        log_path = args.out / "episode.jsonl"
    bar = None
    if not args.no_progress and sys.stderr.isatty():
        from tqdm import tqdm

        bar = tqdm(
            total=max_steps,
            desc=f"{args.planner} {args.task}",
            unit="step",
            file=sys.stderr,
            leave=False,
        )

    def progress(sim: Any) -> None:
        if bar is not None:
            bar.update(1)
            bar.set_postfix(coverage=f"{sim.coverage:.2f}")

    try:
        result = run_episode(
            world, planner, config, observer=observer, log_path=log_path, progress=progress
        )
    finally:
        if bar is not None:
            bar.close()
    summary = result.to_dict()
    summary.update(
        {
            "scale": label if args.map is None else None,
            "map": str(args.map or ""),
            "robots": result.n_robots,
            "map_seed": (args.seed if args.map_seed is None else args.map_seed)
            if args.map is None
            else None,
            "preset": args.preset if args.map is None else None,
            "cell_size": args.cell_size if args.map is not None else None,
            # what `comres run` needs to redo the episode (secrets taken out: keys come from
            # the environment, and a password in a --base-url is not written down)
            "planner_options": redact(_planner_options(args)),
            "prior": prior,
            "prior_regions": [dict(r) for r in regions],
        }
    )
    if args.out is not None:
        (args.out / "result.json").write_text(json.dumps(summary, indent=1, default=str) + "\n")
    if observer is not None:
        from comres.viz.replay import write_replay

        for path in write_replay(observer, args.replay):
            print(f"replay written: {path}", file=sys.stderr)
    if args.json:
        keys = (
            "task",
            "planner",
            "scale",
            "map",
            "robots",
            "seed",
            "success",
            "steps",
            "coverage",
            "coverage_reference",
            "coordination_seconds_mean",
            "fallbacks",
            "plan_fallbacks",
            "model_calls",
            "tokens_in",
            "tokens_out",
            "retries",
            "repairs",
            "dropped_waypoints",
            "path_lengths",
            "target",
            "starts",
            "wall_seconds",
        )
        print(json.dumps({k: summary[k] for k in keys}))
    else:
        state = "done" if result.success else "NOT done (step limit)"
        if args.task == "search":
            what = "found the target" if result.success else "the target not found"
        else:
            what = _explored(result, args.coverage)
        print(
            f"{args.planner} on {label} with {result.n_robots} robot"
            f"{'' if result.n_robots == 1 else 's'}, seed {args.seed}: "
            f"{state} in {result.steps} steps, {what}; {_coordination_text(result)}, "
            f"{result.fallbacks} backup-controller waypoints"
        )
    return 0 if result.success else 1


def _coordination_text(result: EpisodeResult) -> str:
    """The coordination calls' wall time: median and the slowest (the first call also pays
    one-time imports and caches, so a mean of a short episode's few calls says little)."""
    cs = result.coordination_seconds
    if not cs:
        return "no coordination call"
    med, slowest = statistics.median(cs) * 1000, max(cs) * 1000
    calls = "call" if len(cs) == 1 else "calls"
    return f"coordination {med:.1f} ms median over {len(cs)} {calls} (slowest {slowest:.1f} ms)"
