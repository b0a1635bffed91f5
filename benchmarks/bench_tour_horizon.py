"""The offline reasoner's tour horizon at short coordination periods, on held-out buildings.

For every case ``scale:robots:task:T_H`` the offline COMRES reasoner runs on ``--maps``
generated buildings from ``--first-map`` on (default 30 to 59, buildings that no default was
read from) x ``--starts`` entrance start configurations, twice: with ``tour_horizon`` 60 (the
horizon chosen for the paper's T_H = 50) and with the short-period horizon T_H + 10, at least
20 and at most 60. ``tour_horizon: "auto"`` (the default) picks the second below T_H = 50
for a search and for an exploration by three or more robots, and 60 otherwise
(docs/offline-reasoner.md, *The coordination period T_H*); the exploring teams of two are here
to show why they keep 60.
A search is bench_offline.py's: the paper's prior, a target drawn in its region, and the
reasoner without the prior (``vision+skeleton``), which plans the same tours as exploration.

Printed per case: both means, the paired difference per episode (mean ± standard error), how
many episodes the short horizon made faster, and the horizon "auto" chooses.

Usage::

    python benchmarks/bench_tour_horizon.py [--cases medium:4:explore:10,...] [--first-map 30]
        [--maps 30] [--starts 3] [--jobs 2] [--out rows.json]
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np
from _cli import finish, paired_se, run_jobs  # benchmarks/ is on sys.path
from bench_offline import PAPER_PRIOR, scenario, search_target

DEFAULT_CASES = (
    "medium:4:explore:10,large:6:explore:10,small:2:explore:10,"
    "small:3:explore:10,small:4:explore:10,medium:3:explore:10,medium:2:explore:10,"
    "medium:4:explore:25,large:6:explore:25,small:2:explore:25,"
    "medium:4:explore:40,large:6:explore:40,"
    "medium:4:explore:5,large:6:explore:5,"
    "medium:4:search:10,large:6:search:10"
)
LONG = 60.0


def short_horizon(t_h: int) -> float:
    """The short-period horizon the "auto" rule uses: T_H + 10 moves, clipped to [20, 60]."""
    return float(min(LONG, max(20, t_h + 10)))


def parse_case(text: str) -> tuple[str, int, str, int]:
    """``scale:robots:task:T_H`` -> (scale, robots, task, T_H); ValueError naming the case."""
    from comres.world.generator import SCALE_ROBOTS

    parts = text.split(":")
    if len(parts) != 4:
        raise ValueError(f"a case is scale:robots:task:T_H, got {text!r}")
    scale, n, task, t_h = parts
    if scale not in SCALE_ROBOTS or task not in ("explore", "search"):
        raise ValueError(f"unknown scale or task in case {text!r}")
    if not (n.isdigit() and t_h.isdigit()) or int(n) < 1 or int(t_h) < 1:
        raise ValueError(f"robots and T_H must be positive integers in case {text!r}")
    return scale, int(n), task, int(t_h)


def _run(job: tuple[str, int, str, int, float, int, int]) -> dict[str, Any]:
    from comres.perception.view import ViewSwitches
    from comres.planners.base import TaskSpec
    from comres.planners.registry import make_planner
    from comres.simulation.config import DEFAULT_MAX_STEPS
    from comres.simulation.episode import EpisodeConfig, run_episode

    scale, n, task, t_h, horizon, m, s = job
    world, starts = scenario(scale, m, s, n_robots=n)
    target = None
    view: Any = "full"
    spec = TaskSpec(kind="explore")
    if task == "search":  # bench_offline.py's search, the reasoner without the prior
        spec = TaskSpec(kind="search", prior=PAPER_PRIOR)
        target, _ = search_target(world, starts, m, s)
        view = ViewSwitches(vision=True, skeleton=True, prior=False, frontiers=False)
    planner = make_planner(
        "comres", backend="offline", view=view, backend_options={"tour_horizon": horizon}
    )
    cfg = EpisodeConfig(
        task=spec,
        starts=tuple(starts),
        target=target,
        seed=1000 * m + s,
        max_steps=DEFAULT_MAX_STEPS[scale],
        t_h=t_h,
    )
    res = run_episode(world, planner, cfg)
    keys = ("scale", "robots", "task", "t_h", "horizon", "map", "start")
    return {**dict(zip(keys, job, strict=True)), "steps": int(res.steps), "ok": bool(res.success)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cases", default=DEFAULT_CASES, help="comma-separated scale:robots:task:T_H")
    ap.add_argument("--first-map", type=int, default=30)
    ap.add_argument("--maps", type=int, default=30)
    ap.add_argument("--starts", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--out", default=None, help="write every episode row as JSON")
    args = ap.parse_args(argv)
    try:
        cases = [parse_case(c) for c in args.cases.split(",") if c]
    except ValueError as exc:
        raise SystemExit(f"--cases: {exc}") from None
    if args.first_map < 0 or args.maps < 1 or args.starts < 1:
        raise SystemExit("--first-map must be >= 0, --maps and --starts >= 1")

    from comres.reasoning.structural_config import StructuralConfig

    scenarios = [
        (m, s)
        for m in range(args.first_map, args.first_map + args.maps)
        for s in range(args.starts)
    ]
    rows: list[dict[str, Any]] = []
    t0 = time.perf_counter()
    print(f"# maps {scenarios[0][0]}..{scenarios[-1][0]} x {args.starts} starts")
    for scale, n, task, t_h in cases:
        short = short_horizon(t_h)
        jobs = [(scale, n, task, t_h, h, m, s) for m, s in scenarios for h in (LONG, short)]
        got = run_jobs(_run, jobs, args.jobs)
        rows += got
        steps = {(r["horizon"], r["map"], r["start"]): r["steps"] for r in got}
        a = np.array([steps[(LONG, m, s)] for m, s in scenarios], float)
        b = np.array([steps[(short, m, s)] for m, s in scenarios], float)
        d = b - a
        se = paired_se(d)
        auto = StructuralConfig().horizon_for(t_h, n, explore=task == "explore")
        print(
            f"{scale:6s} {n} robots {task:7s} T_H {t_h:3d}: horizon 60 {a.mean():6.1f}, "
            f"{short:g} {b.mean():6.1f}, per episode {d.mean():+5.1f} ± {se:.1f} "
            f"(faster in {int((d < 0).sum())}/{len(d)}), censored {sum(not r['ok'] for r in got)}"
            f"; auto picks {auto:g}",
            flush=True,
        )
    return finish(rows, t0, args.out)


if __name__ == "__main__":
    raise SystemExit(main())
