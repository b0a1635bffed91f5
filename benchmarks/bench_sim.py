"""Simulator speed: full exploration episodes with the greedy planner.

Prints, per scale, the median wall time of a full episode over several runs (each a fresh
simulator on the same building and seed), the episode length, and robot-steps per second.

    python benchmarks/bench_sim.py [--runs 7] [--scales large]
"""

from __future__ import annotations

import argparse
import statistics
import time

from _machine import machine_line  # benchmarks/ is on sys.path when run as a script

from comres.planners.registry import make_planner
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.world.generator import SCALE_ROBOTS, generate_building


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--scales", nargs="+", default=["small", "medium", "large"])
    ap.add_argument("--map-seed", type=int, default=0)
    args = ap.parse_args()
    print(machine_line())
    for scale in args.scales:
        world = generate_building(scale, args.map_seed)
        n = SCALE_ROBOTS[scale]
        times, steps = [], 0
        for _ in range(args.runs):
            t0 = time.perf_counter()
            res = run_episode(world, make_planner("greedy"), EpisodeConfig(n_robots=n, seed=0))
            times.append(time.perf_counter() - t0)
            steps = res.steps
        med = statistics.median(times)
        print(
            f"{scale:6s} {n} robots: median {med:.3f} s per episode "
            f"(min {min(times):.3f}, max {max(times):.3f}, {args.runs} runs), "
            f"{steps} steps, success={res.success}, {n * steps / med:,.0f} robot-steps/s"
        )


if __name__ == "__main__":
    main()
