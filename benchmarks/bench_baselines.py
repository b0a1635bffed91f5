"""AEP+DVC, Hungarian and Burgard on the paper's three scales, compared with Table I.

Two figures per planner:

1. Coordination seconds per call on a large generated map (150 x 150) with 6 robots: the
   median over every coordination call of ``--timing-runs`` explore episodes (per team, one
   ``plan()`` call covers all robots; wall time measured by the simulator).
2. Mean ± std completion steps per scale and task over ``--maps`` generated buildings x
   ``--starts`` episode seeds (30 runs per scale by default; the same maps and seeds for every
   planner, as ``benchmarks/racer_table1.py``), the share that finished within the horizon, and
   for AEP+DVC the gap to the paper's Table I row.

Usage: python benchmarks/bench_baselines.py [--planners aep-dvc hungarian burgard]
       [--maps 10] [--starts 3] [--tasks explore search] [--coverage paper|reference]
       [--option planner:key=value ...]
"""

from __future__ import annotations

import argparse
import ast
import statistics
import time

import numpy as np
from _machine import machine_line  # benchmarks/ is on sys.path when run as a script

from comres.planners.base import TaskSpec
from comres.planners.registry import make_planner
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.world.generator import SCALE_ROBOTS, generate_building
from comres.world.world import World

PAPER_AEP = {  # Table I, AEP+DVC row: mean ± std steps
    ("explore", "small"): (171.81, 22.75),
    ("explore", "medium"): (248.08, 23.65),
    ("explore", "large"): (359.85, 29.15),
    ("search", "small"): (160.0, float("nan")),
    ("search", "medium"): (244.0, float("nan")),
    ("search", "large"): (366.0, float("nan")),
}


def _options(raw: list[str]) -> dict[str, dict[str, object]]:
    """``planner:key=value`` items; a value that is no Python literal is a plain string."""
    out: dict[str, dict[str, object]] = {}
    for item in raw:
        name, sep, kv = item.partition(":")
        k, eq, v = kv.partition("=")
        if not (sep and eq and name and k):
            raise SystemExit(f"--option {item!r}: expected planner:key=value")
        try:
            value: object = ast.literal_eval(v)
        except (ValueError, SyntaxError, TypeError):  # TypeError: e.g. {[1]: 2}
            value = v
        out.setdefault(name, {})[k] = value
    return out


def far_target(world: World, seed: int) -> tuple[int, int]:
    """A free cell of the quarter of rooms farthest from the entrance, drawn from ``seed``.

    Emulates the reference's "interested points", which all lie in rooms near the far end of
    the corridor from the entrance (reference-code.md §9).
    """
    rooms = sorted(world.rooms, key=lambda rm: -(rm.col0 + rm.col1))
    if not rooms:
        raise ValueError(f"{world.name}: far-end targets need a generated building with rooms")
    mask = np.zeros(world.shape, dtype=bool)
    for room in rooms[: max(2, len(rooms) // 4)]:  # the quarter of rooms farthest along
        mask[room.row0 : room.row1, room.col0 : room.col1] = True
    cells = np.argwhere(mask & world.reachable)
    r, c = cells[np.random.default_rng(seed).integers(cells.shape[0])]
    return (int(r), int(c))


def timing(name: str, opts: dict[str, object], runs: int) -> tuple[float, float, int]:
    """Median and 90th percentile of the per-call coordination seconds (large, 6 robots)."""
    calls: list[float] = []
    for k in range(runs):
        world = generate_building("large", np.random.default_rng(100 + k))
        cfg = EpisodeConfig(task=TaskSpec("explore"), n_robots=6, seed=k, max_steps=1500)
        calls += run_episode(world, make_planner(name, **opts), cfg).coordination_seconds
    return statistics.median(calls), float(np.percentile(calls, 90)), len(calls)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--planners", nargs="+", default=["aep-dvc", "hungarian", "burgard"])
    ap.add_argument("--maps", type=int, default=10)
    ap.add_argument("--starts", type=int, default=3)
    ap.add_argument("--tasks", nargs="+", default=["explore", "search"])
    ap.add_argument("--scales", nargs="+", default=["small", "medium", "large"])
    ap.add_argument("--max-steps", type=int, default=1500)
    ap.add_argument("--coverage", choices=["paper", "reference"], default="paper")
    ap.add_argument("--timing-runs", type=int, default=3)
    ap.add_argument(
        "--targets",
        choices=["default", "far"],
        default="default",
        help="search targets: the simulator's default (a free cell in any room) or far-end rooms",
    )
    ap.add_argument("--skip-steps", action="store_true", help="only the timing figure")
    ap.add_argument("--skip-timing", action="store_true", help="only the step figures")
    ap.add_argument(
        "--option",
        action="append",
        default=[],
        help="planner:key=value (a Python literal, else the text as a string)",
    )
    args = ap.parse_args()
    options = _options(args.option)
    print(machine_line())
    print(
        f"{args.maps} maps x {args.starts} starts per scale, coverage={args.coverage}, "
        f"search targets={args.targets}"
    )
    for name in [] if args.skip_timing else args.planners:
        opts = options.get(name, {})
        med, p90, n = timing(name, opts, args.timing_runs)
        print(
            f"{name} {opts}: coordination per call (large, 6 robots): median {med:.4f} s, "
            f"p90 {p90:.4f} s over {n} calls",
            flush=True,
        )
    if args.skip_steps:
        return
    for name in args.planners:
        opts = options.get(name, {})
        for task in args.tasks:
            for scale in args.scales:
                t0 = time.perf_counter()
                steps: list[int] = []
                ok = 0
                for m in range(args.maps):
                    world = generate_building(scale, np.random.default_rng(m))
                    for s in range(args.starts):
                        seed = 1000 * m + s
                        target = None
                        if task == "search" and args.targets == "far":
                            target = far_target(world, seed)
                        cfg = EpisodeConfig(
                            task=TaskSpec(task),
                            n_robots=SCALE_ROBOTS[scale],
                            seed=seed,
                            max_steps=args.max_steps,
                            coverage=args.coverage,
                            target=target,
                        )
                        res = run_episode(world, make_planner(name, **opts), cfg)
                        steps.append(res.steps)
                        ok += res.success
                mean, std = statistics.fmean(steps), statistics.pstdev(steps)
                line = (
                    f"{name:10s} {task:8s} {scale:6s} n={len(steps):3d} done={ok}/{len(steps)} "
                    f"steps {mean:7.2f} ± {std:6.2f}"
                )
                if name == "aep-dvc":
                    pm, _ = PAPER_AEP[(task, scale)]
                    line += f"  paper {pm:7.2f}  gap {100 * (mean - pm) / pm:+6.1f}%"
                print(f"{line}  ({time.perf_counter() - t0:.0f} s)", flush=True)


if __name__ == "__main__":
    main()
