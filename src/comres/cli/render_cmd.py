"""``comres render``: write exactly what the model sees (map.png and prompt.txt) for a state.

The state at step N is reached by running the simulator with the ``greedy`` planner (or
``--planner``) for N steps from the seeded start; step 0 is the initial state after the first
sensing. The image and the text are built by the COMRES planner's own request builder
(``ComresPlanner.build_request``) with the chosen view preset, so they are what it sends: the
frontiers hidden in search, the prior grounded (weight overlay in the image, guidance in the
text; ``--no-grounding`` passes the prior verbatim only) and the answer limits at the end. The
last plan is drawn only with ``--plan``, as the planner's ``draw_last_plan`` option does.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from comres.cli.checks import check_min, check_output_dir, check_positive
from comres.cli.prior_args import add_prior_file_arguments, prior_regions_from_args
from comres.cli.scenario import (
    DEFAULT_CELL_SIZE,
    load_map_world,
    robot_spec,
    starts_and_target,
    team_specs,
)
from comres.perception.render import check_long_side
from comres.perception.view import ABLATIONS
from comres.planners.base import CoordinationInput, Plan, RobotSpec, TaskSpec
from comres.reasoning.prior import prior_alias
from comres.world.cells import Position
from comres.world.world import World

__all__ = [
    "load_world",
    "register",
    "simulate_to_step",
    "state_at_step",
]


def register(sub: Any) -> None:
    """Add the ``render`` sub-command."""
    p = sub.add_parser(
        "render",
        help="write the planner's view (map.png + prompt.txt) for a map, seed and step",
        description=(
            "Write exactly what the model sees (map.png, prompt.txt, view.json) for a map, seed, "
            "step and view preset. The state at step N comes from running the simulator with "
            "--planner (default greedy) for N steps; the last plan is drawn only with --plan; "
            "with a prior and a prior-enabled view the prior is grounded as the COMRES planner "
            "does it (overlay + guidance) unless --no-grounding."
        ),
    )
    src = p.add_mutually_exclusive_group()
    src.add_argument("--scale", choices=("small", "medium", "large"), default=None)
    src.add_argument("--map", type=Path, default=None, help="map file (.yaml, .npy, image, .json)")
    p.add_argument("--preset", choices=("reference", "paper"), default="reference")
    p.add_argument("--seed", type=int, default=0, help="map and start seed (default 0)")
    p.add_argument("--step", type=int, default=0, help="simulation step to show (default 0)")
    p.add_argument("--view", choices=tuple(ABLATIONS), default="full", help="ablation preset")
    p.add_argument("--task", choices=("explore", "search"), default="explore")
    p.add_argument("--prior", default=None, help="natural-language prior (Key Initial Information)")
    add_prior_file_arguments(p)
    p.add_argument("--robots", type=int, default=None, help="team size (default: the scale's)")
    p.add_argument(
        "--cell-size", type=float, default=0.4, help="metres per cell for map files (as run)"
    )
    p.add_argument(
        "--spec",
        action="append",
        type=robot_spec,
        default=None,
        metavar="RANGE,FOV_DEG,VMAX,DSAFE",
        help="robot spec, as for comres run (repeat once per robot; one applies to all)",
    )
    p.add_argument("--planner", default="greedy", help="planner that drives the run to --step")
    p.add_argument("--t-h", type=int, default=50, help="replanning horizon")
    p.add_argument("--long-side", type=int, default=768, help="map long side in pixels")
    p.add_argument("--palette", choices=("paper", "reference"), default="paper")
    plan_opt = p.add_mutually_exclusive_group()
    plan_opt.add_argument(
        "--plan",
        action="store_true",
        help="draw the last plan, as the planner's draw_last_plan option does (off by default)",
    )
    plan_opt.add_argument(
        "--no-plan", action="store_true", help="do not draw the last plan (the default)"
    )
    p.add_argument(
        "--no-grounding",
        action="store_true",
        help="pass the prior verbatim only (no grounded overlay or spatial guidance)",
    )
    p.add_argument("--out", type=Path, default=Path("render-out"), help="output directory")
    p.set_defaults(func=_run)


def load_world(
    scale: str | None,
    map_path: Path | None,
    seed: int,
    preset: str,
    cell_size: float = DEFAULT_CELL_SIZE,
) -> World:
    """A generated building of ``scale`` (default small) or the world in ``map_path`` (loaded
    as ``comres run`` loads it, at ``cell_size`` metres per cell)."""
    if map_path is not None:
        return load_map_world(map_path, cell_size)
    from comres.world.generator import generate_building

    return generate_building(scale or "small", seed, preset=preset)


class _LastPlan:
    def __init__(self) -> None:
        self.plan: Plan | None = None

    def on_plan(self, sim: Any, inp: CoordinationInput, plan: Plan) -> None:
        self.plan = Plan({k: list(v) for k, v in plan.waypoints.items()})


def simulate_to_step(
    world: World,
    step: int,
    *,
    task: TaskSpec | None = None,
    seed: int = 0,
    n_robots: int | None = None,
    planner: str = "greedy",
    t_h: int = 50,
    starts: Sequence[Position] | None = None,
    target: Position | None = None,
    specs: Sequence[RobotSpec] | None = None,
) -> tuple[Any, Plan | None]:
    """Run the simulator for ``step`` steps (fewer if the task completes first).

    ``starts`` and ``target`` default to the simulator's choice (see
    :func:`comres.cli.scenario.starts_and_target` for what ``comres run`` picks); ``specs``
    are the robots' specs (one per robot, or one for all; default specs when None).

    Returns
    -------
    (Simulator, Plan or None)
        The simulator after the run and the last plan it issued (None before the first).
    """
    if step < 0:
        raise ValueError(f"--step must be >= 0, got {step}")
    from comres.planners.registry import make_planner
    from comres.simulation.episode import EpisodeConfig, Simulator

    task = task or TaskSpec()
    if n_robots is None:
        meta_n = world.meta.get("robots") if world.meta else None
        n_robots = int(meta_n) if isinstance(meta_n, int) else None
    cfg = EpisodeConfig(
        task=task,
        n_robots=n_robots,
        seed=seed,
        t_h=t_h,
        max_steps=max(step, 1),
        starts=tuple(starts) if starts is not None else None,
        target=target,
        specs=team_specs(specs, n_robots),
    )
    sim = Simulator(world, make_planner(planner), cfg)
    last = _LastPlan()
    while sim.step < step and not sim.done():
        sim.advance(last)
    return sim, last.plan


def state_at_step(
    world: World,
    step: int,
    *,
    task: TaskSpec | None = None,
    seed: int = 0,
    n_robots: int | None = None,
    planner: str = "greedy",
    t_h: int = 50,
    starts: Sequence[Position] | None = None,
    target: Position | None = None,
    specs: Sequence[RobotSpec] | None = None,
) -> tuple[CoordinationInput, Plan | None]:
    """Run the simulator for ``step`` steps and return the planner input at that step.

    Returns
    -------
    (CoordinationInput, Plan or None)
        The input a coordinator would get at ``step`` (fused map, robot snapshots), and the
        last plan issued before it (None at step 0). Stops early when the task completes.
    """
    task = task or TaskSpec()
    sim, plan = simulate_to_step(
        world,
        step,
        task=task,
        seed=seed,
        n_robots=n_robots,
        planner=planner,
        t_h=t_h,
        starts=starts,
        target=target,
        specs=specs,
    )
    return sim.coordination_input(), plan


def _model_view(
    inp: CoordinationInput, plan: Plan | None, args: argparse.Namespace
) -> tuple[bytes, str]:
    """The image and text the COMRES planner would send for ``inp``, built by the planner
    itself (view preset, frontiers hidden in search, prior grounding, answer limits)."""
    from comres.planners.comres_vlm import ComresPlanner

    class _Verbatim(ComresPlanner):
        def _ground(self, *a: Any, **k: Any) -> tuple[None, None]:
            return None, None

    cls = _Verbatim if args.no_grounding else ComresPlanner
    planner = cls(
        view=args.view, long_side_px=args.long_side, palette=args.palette, draw_last_plan=args.plan
    )
    planner.last_plan = plan if args.plan else None
    notes: list[str] = []
    req = planner.build_request(inp, notes)
    for note in notes:
        print(f"note: {note}")
    if req.image_png is None:  # every preset shows the image; only a render error drops it
        raise ValueError("the map could not be rendered: " + "; ".join(notes))
    return req.image_png, req.text


def _run(args: argparse.Namespace) -> int:
    from comres.perception.render import compute_layout, estimate_image_tokens

    check_long_side(args.long_side, "--long-side")
    check_min("--seed", args.seed, 0)
    check_min("--robots", args.robots, 1)
    check_positive("--cell-size", args.cell_size)
    check_output_dir("--out", args.out)
    world = load_world(args.scale, args.map, args.seed, args.preset, args.cell_size)
    prior = prior_alias(args.prior)
    task = TaskSpec(kind=args.task, prior=prior, prior_regions=prior_regions_from_args(args))
    meta_n = world.meta.get("robots", 2)
    n = args.robots if args.robots is not None else int(meta_n)  # type: ignore[call-overload]
    if args.spec and len(args.spec) > 1 and args.robots is None:
        n = len(args.spec)
    specs = args.spec  # one for all or one per robot: simulate_to_step lays them out
    starts, target = starts_and_target(world, n, specs, task=args.task, seed=args.seed)
    inp, plan = state_at_step(
        world,
        args.step,
        task=task,
        seed=args.seed,
        n_robots=n,
        planner=args.planner,
        t_h=args.t_h,
        starts=starts,
        target=target,
        specs=specs,
    )
    png, text = _model_view(inp, plan, args)
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    (out / "map.png").write_bytes(png)
    (out / "prompt.txt").write_text(text, encoding="utf-8")
    lay = compute_layout(inp.shape, args.long_side)
    info = {
        "world": world.name,
        "step": inp.step,
        "view": args.view,
        "image_px": [lay.width, lay.height],
        "image_bytes": len(png),
        "image_tokens_high": estimate_image_tokens(lay.width, lay.height, "high"),
        "frontier_clusters": len(inp.frontiers),
    }
    (out / "view.json").write_text(json.dumps(info, indent=2) + "\n", encoding="utf-8")
    if inp.step < args.step:
        print(f"note: the task completed at step {inp.step}, before step {args.step}")
    print(
        f"wrote {out / 'map.png'} ({lay.width}x{lay.height} px, {len(png)} bytes, "
        f"~{info['image_tokens_high']} image tokens at detail high) and {out / 'prompt.txt'}"
    )
    return 0
