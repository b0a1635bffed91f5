"""RACER coordination cost per call on a large map (150 x 150, 6 robots).

Runs full exploration episodes on generated large buildings and prints, per episode, the
number of steps and the median / 90th percentile / maximum wall seconds of one coordination
call (HGrid update, pair rounds, planning of the robots whose allocation changed), then the
median over all calls. Wall times depend on the machine; the episode itself does not (the
solvers are count-limited), which the script checks by running the first episode twice.

Usage: python benchmarks/bench_racer.py [--episodes 3] [--scale large]
"""

from __future__ import annotations

import argparse
import statistics

import numpy as np
import ortools
from _machine import machine_line  # benchmarks/ is on sys.path when run as a script

from comres.planners.base import TaskSpec
from comres.planners.racer import RacerCoordinator
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.world.generator import SCALE_ROBOTS, generate_building


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=3)
    ap.add_argument("--scale", default="large", choices=sorted(SCALE_ROBOTS))
    ap.add_argument("--max-steps", type=int, default=1500)
    args = ap.parse_args()
    print(f"{machine_line()}, ortools {ortools.__version__}")
    all_calls: list[float] = []
    first_steps = None
    for seed in range(args.episodes):
        world = generate_building(args.scale, np.random.default_rng(seed))
        cfg = EpisodeConfig(
            task=TaskSpec("explore"),
            n_robots=SCALE_ROBOTS[args.scale],
            seed=seed,
            max_steps=args.max_steps,
        )
        res = run_episode(world, RacerCoordinator(), cfg)
        calls = res.coordination_seconds
        all_calls += calls
        q = np.quantile(calls, [0.5, 0.9])
        print(
            f"{world.shape[0]}x{world.shape[1]} seed {seed}: steps {res.steps} "
            f"success {res.success} calls {len(calls)} median {q[0]:.4f} s p90 {q[1]:.4f} s "
            f"max {max(calls):.4f} s"
        )
        if seed == 0:
            first_steps = (res.steps, res.path_lengths)
    again = run_episode(
        generate_building(args.scale, np.random.default_rng(0)),
        RacerCoordinator(),
        EpisodeConfig(
            task=TaskSpec("explore"),
            n_robots=SCALE_ROBOTS[args.scale],
            seed=0,
            max_steps=args.max_steps,
        ),
    )
    same = (again.steps, again.path_lengths) == first_steps
    print(
        f"median coordination seconds per call over {len(all_calls)} calls: "
        f"{statistics.median(all_calls):.4f} s (mean {statistics.fmean(all_calls):.4f} s, "
        f"max {max(all_calls):.4f} s)"
    )
    print(f"seed 0 repeated: identical episode = {same}")


if __name__ == "__main__":
    main()
