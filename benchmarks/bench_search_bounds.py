"""Search references on the paper protocol's scenarios (Table I): what knowing the target buys.

For every search scenario of the built-in ``paper`` protocol (10 maps x 10 start/target
configurations per scale, targets in the paper prior's region) it prints the oracle bound (the
shortest path to a viewpoint of the target with the best heading, see
:mod:`comres.benchmark.oracle`) and the steps of
:class:`comres.benchmark.known_target.KnownTargetPlanner` (the same simulator, with the map and
the target known: the nearest robot follows the true shortest path). A planner that only has
the prior cannot be expected to beat the second figure on average. Between the two sits
:class:`comres.benchmark.known_map.KnownMapPlanner`: the map and the target's region known,
not the target (greedy minimum-latency viewpoints over the region). Unless ``--no-comres`` is
given it also runs the offline COMRES reasoner on the same scenarios with the prior (view
``vision+skeleton+prior``, Table I's comres search cell) and without it (``vision+skeleton``,
the same reasoner: exploration), and prints the ratio (issue 8's goal: at least 50% fewer).
A third comres row, ``comres+region``, gives the same reasoner the region the target was drawn
from as a structured heat-map prior instead of the text (its cells and the walls around them:
the mask dilated by one cell): what a perfect grounding of the text would buy.

Usage::

    python benchmarks/bench_search_bounds.py [--scales small,medium,large] [--jobs 2]
        [--no-comres] [--limit N] [--backend-options JSON]
"""

from __future__ import annotations

import argparse
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from typing import Any

import numpy as np
from _cli import json_object  # benchmarks/ is on sys.path when run as a script
from scipy import ndimage

_WORLDS: dict[str, Any] = {}
KNOWN = "known-target"
KNOWN_MAP = "known-map"
REFERENCES = (KNOWN_MAP, KNOWN)
#: comres on the same scenarios: with the paper's prior, and the same reasoner without it.
COMRES = {"comres+prior": "vision+skeleton+prior", "comres-noprior": "vision+skeleton"}
#: comres with the target's region itself as the prior (a heat map), not the text.
COMRES_REGION = "comres+region"


def _init(worlds: dict[str, Any]) -> None:
    _WORLDS.update(worlds)


def region_as_prior(config: Any, region: np.ndarray) -> Any:
    """``config`` with its task's prior replaced by ``region`` (its cells and the walls around
    them: the mask dilated by one cell) as a structured heat-map prior, and no text."""
    heat = ndimage.binary_dilation(region).astype(np.float32)
    task = replace(config.task, prior=None, prior_regions=({"name": "region", "heatmap": heat},))
    return replace(config, task=task)


def _run(job: Any) -> tuple[str, str, int, int, int]:
    from comres.benchmark.config import TaskEntry
    from comres.benchmark.executor import episode_config, run_job
    from comres.benchmark.known_map import KnownMapPlanner
    from comres.benchmark.known_target import KnownTargetPlanner
    from comres.benchmark.scenarios import task_region_mask
    from comres.planners.base import Coordinator
    from comres.planners.registry import make_planner
    from comres.simulation.episode import run_episode

    world = _WORLDS[job.map_id]
    if job.planner not in (*REFERENCES, COMRES_REGION):
        row = run_job(job, world)
        return job.planner, job.map_id, job.start, int(row["steps"]), int(row["success"])
    sensor_range = min(float(t.get("sensor_range", 10.0)) for t in job.team)
    config = episode_config(job)
    planner: Coordinator
    if job.planner == KNOWN:
        planner = KnownTargetPlanner(world, tuple(job.target), sensor_range=sensor_range)
    else:  # both need the region the scenario drew the target from
        region = task_region_mask(world, TaskEntry.model_validate(job.task), job.starts)
        if job.planner == KNOWN_MAP:
            planner = KnownMapPlanner(world, region, sensor_range=sensor_range)
        else:
            config = region_as_prior(config, region)
            planner = make_planner(job.planner_name, **job.options)
    res = run_episode(world, planner, config)
    return job.planner, job.map_id, job.start, int(res.steps), int(res.success)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scales", default="small,medium,large")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--no-comres", action="store_true", help="only the references")
    ap.add_argument("--limit", type=int, default=None, help="first N scenarios per scale only")
    ap.add_argument(
        "--backend-options",
        type=json_object,
        default={},
        help="offline reasoner options for every comres row, as a JSON object",
    )
    args = ap.parse_args(argv)
    comres_opts: dict[str, Any] = {"backend": "offline"}
    if args.backend_options:
        comres_opts["backend_options"] = args.backend_options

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
        scen = build_scenarios(cfg, maps)[: args.limit]
        entries = [
            PlannerEntry.model_validate({"name": name, "planner": "greedy"}) for name in REFERENCES
        ]
        if not args.no_comres:
            entries += [
                PlannerEntry.model_validate(
                    {"name": name, "planner": "comres", "options": {**comres_opts, "view": view}}
                )
                for name, view in COMRES.items()
            ]
            # run by _run itself: the task's prior becomes the region as a heat map
            region_view = {**comres_opts, "view": COMRES["comres+prior"]}
            entries.append(
                PlannerEntry.model_validate(
                    {"name": COMRES_REGION, "planner": "comres", "options": region_view}
                )
            )
        jobs = make_jobs(cfg, maps, scen, entries)
        worlds = {m.map_id: m.world for m in maps}
        if args.jobs > 1:
            with ProcessPoolExecutor(args.jobs, initializer=_init, initargs=(worlds,)) as pool:
                rows = list(pool.map(_run, jobs, chunksize=2))
        else:
            _init(worlds)
            rows = [_run(j) for j in jobs]
        oracle = {(s.map_id, s.start): s.oracle_steps for s in scen}
        orc = np.array([oracle[(s.map_id, s.start)] for s in scen], float)
        print(f"{scale} (n={len(scen)}):")
        print(f"  oracle bound     {orc.mean():7.2f} ± {orc.std(ddof=1):6.2f}")
        means = {}
        for name in [*REFERENCES, *([] if args.no_comres else [*COMRES, COMRES_REGION])]:
            sel = [r for r in rows if r[0] == name]
            steps = np.array([r[3] for r in sel], float)
            means[name] = steps.mean()
            censored = sum(1 - r[4] for r in sel)
            print(
                f"  {name:15s}  {steps.mean():7.2f} ± {steps.std(ddof=1):6.2f}  "
                f"(x{steps.mean() / orc.mean():.3f} the bound; censored {censored})"
            )
        if not args.no_comres:
            from comres.benchmark.report_stats import ratio_interval_text

            a, b = means["comres+prior"], means["comres-noprior"]
            without = {(r[1], r[2]): r[3] for r in rows if r[0] == "comres-noprior"}
            mine = [r for r in rows if r[0] == "comres+prior"]
            if len(without) != len(mine) or len({(r[1], r[2]) for r in mine}) != len(mine):
                raise ValueError("pairing by (map, start) needs one episode per scenario and row")
            ratio_text = ratio_interval_text(
                [r[3] for r in mine], [without[(r[1], r[2])] for r in mine]
            )
            print(
                f"  prior / no prior: {a / b:.3f} ({(1 - a / b) * 100:+.1f}% fewer; goal >= 50%, "
                f"i.e. <= {b / 2:.2f}; knowing the map takes {means[KNOWN_MAP]:.2f}, "
                f"knowing the target {means[KNOWN]:.2f}; the region itself as the prior "
                f"{means[COMRES_REGION]:.2f})"
            )
            print(f"  {ratio_text}")
    print(f"# {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
