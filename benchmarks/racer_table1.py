"""RACER on the paper's three scales, compared with the paper's Table I.

For each scale: 10 generated buildings (map seeds 0..9) x ``--starts`` episode seeds each
(headings and, for search, the target cell come from the episode seed; the team starts at the
corridor entrance; search targets are drawn from the region of the paper's prior "deep in the
corridor and within the bottom rooms" unless ``--targets uniform``). Prints mean ± std of the
completion steps per scale and task, the share of episodes that finished within the horizon,
the gap to the paper's RACER row, and the median coordination seconds per call.

Usage: python benchmarks/racer_table1.py [--starts 3] [--planner racer] [--tasks explore search]
       [--option key=value ...]
"""

from __future__ import annotations

import argparse
import ast
import statistics

import numpy as np

from comres.benchmark.oracle import geodesic_steps
from comres.benchmark.protocols import PAPER_PRIOR
from comres.benchmark.scenarios import prior_region_mask
from comres.planners.base import TaskSpec
from comres.planners.registry import make_planner
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.simulation.starts import default_starts
from comres.world.generator import SCALE_ROBOTS, generate_building
from comres.world.world import World

PAPER = {  # Table I, RACER row: mean ± std steps
    ("explore", "small"): (181.25, 28.70),
    ("explore", "medium"): (254.12, 26.52),
    ("explore", "large"): (368.02, 33.09),
    ("search", "small"): (164.73, 35.87),
    ("search", "medium"): (244.73, 31.89),
    ("search", "large"): (370.80, 43.05),
}


def prior_target(world: World, n_robots: int, seed: int, deep: float = 0.5) -> tuple[int, int]:
    """A target cell drawn uniformly from the region the paper's search prior names.

    RACER ignores the prior; the target is placed there so that search runs are comparable to the
    paper's, whose targets lay deep in the corridor in the bottom rooms. ``deep`` keeps only cells
    at least that fraction of the largest geodesic distance from the starts (the region rule
    itself keeps the far half; the reference's interested points all lie near the far end).
    """
    starts = default_starts(world, n_robots, min_gap=2.0)
    region = prior_region_mask(world, PAPER_PRIOR, starts)
    depth = geodesic_steps(world.reachable, list(starts)).astype(np.float64)
    depth[~world.reachable] = np.nan
    deep_mask = np.nan_to_num(depth, nan=-1.0) >= deep * np.nanmax(depth)
    cells = np.argwhere(region & deep_mask)
    if not len(cells):
        cells = np.argwhere(region)
    r, c = cells[np.random.default_rng(seed).integers(len(cells))]
    return (int(r), int(c))


def far_target(world: World, seed: int) -> tuple[int, int]:
    """A free cell of the quarter of rooms farthest from the entrance (both sides).

    The same rule as ``benchmarks/bench_baselines.py`` (kept identical so that the baselines are
    compared on the same targets): it emulates the reference's "interested points".
    """
    rooms = sorted(world.rooms, key=lambda rm: -(rm.col0 + rm.col1))
    if not rooms:
        raise ValueError(f"{world.name}: far-end targets need a generated building with rooms")
    mask = np.zeros(world.shape, dtype=bool)
    for room in rooms[: max(2, len(rooms) // 4)]:
        mask[room.row0 : room.row1, room.col0 : room.col1] = True
    cells = np.argwhere(mask & world.reachable)
    r, c = cells[np.random.default_rng(seed).integers(cells.shape[0])]
    return (int(r), int(c))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--starts", type=int, default=3)
    ap.add_argument("--maps", type=int, default=10)
    ap.add_argument("--planner", default="racer")
    ap.add_argument("--tasks", nargs="+", default=["explore", "search"])
    ap.add_argument("--scales", nargs="+", default=["small", "medium", "large"])
    ap.add_argument("--max-steps", type=int, default=1500)
    ap.add_argument("--option", action="append", default=[], help="planner option key=value")
    ap.add_argument(
        "--targets",
        choices=["prior", "far", "uniform"],
        default="prior",
        help="search targets: the paper's prior region (default), the far-end quarter of rooms "
        "(bench_baselines.py's rule) or the simulator's default",
    )
    ap.add_argument(
        "--deep", type=float, default=0.5, help="prior targets at >= this share of the max depth"
    )
    args = ap.parse_args()
    opts = {k: ast.literal_eval(v) for k, v in (o.split("=", 1) for o in args.option)}
    print(f"planner {args.planner} {opts}; {args.maps} maps x {args.starts} starts per scale")
    for task in args.tasks:
        for scale in args.scales:
            steps, ok, calls = [], 0, []
            for m in range(args.maps):
                world = generate_building(scale, np.random.default_rng(m))
                for s in range(args.starts):
                    seed = 1000 * m + s
                    target = None
                    if task == "search" and args.targets == "prior":
                        target = prior_target(world, SCALE_ROBOTS[scale], seed, args.deep)
                    elif task == "search" and args.targets == "far":
                        target = far_target(world, seed)
                    cfg = EpisodeConfig(
                        task=TaskSpec(task),
                        n_robots=SCALE_ROBOTS[scale],
                        seed=seed,
                        max_steps=args.max_steps,
                        target=target,
                    )
                    res = run_episode(world, make_planner(args.planner, **opts), cfg)
                    steps.append(res.steps)
                    ok += res.success
                    calls += res.coordination_seconds
            mean, std = statistics.fmean(steps), statistics.pstdev(steps)
            pm, ps = PAPER[(task, scale)]
            med = statistics.median(calls)
            print(
                f"{task:8s} {scale:6s} n={len(steps):3d} done={ok}/{len(steps)} "
                f"steps {mean:7.2f} ± {std:6.2f}  paper {pm:7.2f} ± {ps:5.2f}  "
                f"gap {100 * (mean - pm) / pm:+6.1f}%  coord median {med:.4f} s",
                flush=True,
            )


if __name__ == "__main__":
    main()
