"""Search references on the paper protocol's scenarios (Table I): what knowing the target buys.

For every search scenario of the built-in ``paper`` protocol (10 maps x 10 start/target
configurations per scale, targets in the paper prior's region) it prints the oracle bound (the
shortest path to a viewpoint of the target with the best heading, see
:mod:`comres.benchmark.oracle`) and the steps of
:class:`comres.benchmark.known_target.KnownTargetPlanner` (the same simulator, with the map and
the target known: the nearest robot follows the true shortest path). A planner that only has
the prior cannot be expected to beat the second figure on average.

Usage::

    python benchmarks/bench_search_bounds.py [--scales small,medium,large] [--jobs 2]
"""

from __future__ import annotations

import argparse
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

_WORLDS: dict[str, Any] = {}


def _init(worlds: dict[str, Any]) -> None:
    _WORLDS.update(worlds)


def _run(job: Any) -> tuple[str, int, int, int]:
    from comres.benchmark.executor import episode_config
    from comres.benchmark.known_target import KnownTargetPlanner
    from comres.simulation.episode import run_episode

    world = _WORLDS[job.map_id]
    sensor_range = min(float(t.get("sensor_range", 10.0)) for t in job.team)
    planner = KnownTargetPlanner(world, tuple(job.target), sensor_range=sensor_range)
    res = run_episode(world, planner, episode_config(job))
    return job.map_id, job.start, int(res.steps), int(res.success)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scales", default="small,medium,large")
    ap.add_argument("--jobs", type=int, default=1)
    args = ap.parse_args(argv)

    from comres.benchmark.config import PlannerEntry
    from comres.benchmark.executor import make_jobs
    from comres.benchmark.protocols import builtin_protocol
    from comres.benchmark.scenarios import build_scenarios, load_maps

    t0 = time.perf_counter()
    for scale in args.scales.split(","):
        cfg = builtin_protocol("paper")
        cfg = cfg.model_copy(
            update={
                "maps": [m for m in cfg.maps if m.scale == scale],
                "tasks": [t for t in cfg.tasks if t.kind == "search"],
            }
        )
        if not cfg.maps:
            raise SystemExit(f"unknown scale {scale!r}")
        maps = load_maps(cfg)
        scen = build_scenarios(cfg, maps)
        entry = PlannerEntry.model_validate({"name": "known-target", "planner": "greedy"})
        jobs = make_jobs(cfg, maps, scen, [entry])
        worlds = {m.map_id: m.world for m in maps}
        if args.jobs > 1:
            with ProcessPoolExecutor(args.jobs, initializer=_init, initargs=(worlds,)) as pool:
                rows = list(pool.map(_run, jobs, chunksize=4))
        else:
            _init(worlds)
            rows = [_run(j) for j in jobs]
        oracle = {(s.map_id, s.start): s.oracle_steps for s in scen}
        steps = np.array([r[2] for r in rows], float)
        orc = np.array([oracle[(r[0], r[1])] for r in rows], float)
        fails = sum(1 - r[3] for r in rows)
        print(
            f"{scale:6s} n={len(rows)}  oracle bound {orc.mean():6.2f} ± {orc.std(ddof=1):5.2f}  "
            f"known target {steps.mean():6.2f} ± {steps.std(ddof=1):5.2f}  "
            f"(x{steps.mean() / orc.mean():.3f} the bound; censored {fails})"
        )
    print(f"# {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
