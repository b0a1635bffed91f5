"""Offline reasoner speed per coordination call, at the paper's scales and beyond.

Runs one COMRES episode per case and keeps the coordination inputs it planned on (every
``T_H`` steps), then times ``plan()`` of a fresh offline COMRES planner on each of them
(``--repeats`` times, median). Prints per case the median and the maximum over the calls of
that median, in milliseconds, with the grid size and team. The real-map cases use larger
teams than the paper (up to 10 robots) on finer cells than the default.

    python benchmarks/bench_reasoner.py [--repeats 5] [--cases small medium large bwi2-10]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path
from typing import Any

from _machine import machine_line  # benchmarks/ is on sys.path when run as a script

from comres.benchmark.protocols import PAPER_PRIOR
from comres.planners.base import TaskSpec
from comres.planners.registry import make_planner
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.world.generator import SCALE_ROBOTS, generate_building
from comres.world.mapfiles import load_map
from comres.world.sampling import sample_starts

MAPS = Path(__file__).resolve().parents[2] / "shared" / "maps"

#: name -> (map: scale name or map file under ../shared/maps, cell size, robots, task)
CASES: dict[str, tuple[str, float, int, str]] = {
    "small": ("small", 0.0, SCALE_ROBOTS["small"], "explore"),
    "medium": ("medium", 0.0, SCALE_ROBOTS["medium"], "explore"),
    "large": ("large", 0.0, SCALE_ROBOTS["large"], "explore"),
    "large-search": ("large", 0.0, SCALE_ROBOTS["large"], "search"),
    "warehouse-8": ("navigation2/warehouse.yaml", 0.2, 8, "explore"),
    "bwi2-10": ("bwi_common/real_2/2.yaml", 0.2, 10, "explore"),
}


class _Keep:
    def __init__(self) -> None:
        self.inputs: list[Any] = []

    def on_plan(self, sim: Any, inp: Any, plan: Any) -> None:
        self.inputs.append(inp)


def _episode_inputs(case: str, max_steps: int) -> tuple[list[Any], str]:
    where, cell, n, task = CASES[case]
    starts = None
    if where in SCALE_ROBOTS:
        world = generate_building(where, 0)
    else:
        world = load_map(MAPS / where, cell_size=cell)
        starts = tuple(sample_starts(world, n, 0))
    spec = TaskSpec(kind=task, prior=PAPER_PRIOR if task == "search" else None)
    cfg = EpisodeConfig(task=spec, n_robots=n, seed=0, starts=starts, max_steps=max_steps)
    keep = _Keep()
    res = run_episode(world, make_planner("comres"), cfg, observer=keep)
    h, w = world.ground_truth.shape
    return keep.inputs, f"{h}x{w} cells, {n} robots, {task}, {res.steps} steps"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    ap.add_argument("--max-steps", type=int, default=3000)
    args = ap.parse_args()
    print(machine_line())
    for case in args.cases:
        inputs, what = _episode_inputs(case, args.max_steps)
        medians = []
        for inp in inputs:
            times = []
            for _ in range(args.repeats):
                planner = make_planner("comres")
                t0 = time.perf_counter()
                planner.plan(inp)
                times.append(time.perf_counter() - t0)
            medians.append(statistics.median(times))
        print(
            f"{case:13s} {what}: {len(inputs)} calls, median {1e3 * statistics.median(medians):.1f}"
            f" ms, max {1e3 * max(medians):.1f} ms per call (median of {args.repeats})"
        )


if __name__ == "__main__":
    main()
