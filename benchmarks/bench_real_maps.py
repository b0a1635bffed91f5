"""Every registered planner explores every real building map in ../shared/maps at 0.4 m.

Usage::

    python benchmarks/bench_real_maps.py [--maps DIR] [--cell-size 0.4] [--robots 2,4]
        [--planners greedy,racer] [--seeds 0,1,2] [--max-steps 4000] [--only warehouse,real_1]
        [--t-h 50] [--backend-options JSON]

Prints one line per (map, planner, team size): median steps to the paper's 95 % coverage over
the seeds (and every seed's steps), the final coverage, success count and the median wall time
per episode. ``--t-h`` replans every N steps instead of 50; ``--backend-options`` are the
offline reasoner's options for comres (e.g. ``{"tour_horizon": 60}``). Starts are
sampled clustered at a seeded entrance (``comres.world.sampling.sample_starts``). The map
loading time is printed per map (median of 3 loads).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

from _cli import json_object  # benchmarks/ is on sys.path when run as a script

from comres.planners.base import TaskSpec
from comres.planners.registry import available_planners, make_planner
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.world.mapfiles import load_map
from comres.world.sampling import sample_starts

DEFAULT_MAPS = Path(__file__).resolve().parents[2] / "shared" / "maps"
# offline reasoner for COMRES (no network, no key); other planners take no options
PLANNER_OPTIONS = {"comres": {"backend": "offline"}}


def map_files(root: Path) -> list[Path]:
    """Every map_server YAML under ``root`` whose image exists (empty folders are skipped)."""
    out = []
    for y in sorted(root.rglob("*.yaml")):
        text = y.read_text(encoding="utf-8", errors="replace")
        img = next(
            (ln.split(":", 1)[1].strip() for ln in text.splitlines() if ln.startswith("image:")), ""
        )
        if img and (y.parent / img).is_file():
            out.append(y)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", type=Path, default=DEFAULT_MAPS)
    ap.add_argument("--cell-size", type=float, default=0.4)
    ap.add_argument("--robots", default="2,4")
    ap.add_argument("--planners", default=",".join(available_planners()))
    ap.add_argument("--seeds", default="0,1,2")
    ap.add_argument("--max-steps", type=int, default=4000)
    ap.add_argument(
        "--only", default="", help="comma-separated parts of map paths to run (e.g. warehouse)"
    )
    ap.add_argument("--t-h", type=int, default=50, help="steps between coordination calls")
    ap.add_argument(
        "--backend-options",
        type=json_object,
        default={},
        help="offline reasoner options for comres, as a JSON object",
    )
    args = ap.parse_args(argv)
    if args.t_h < 1:
        raise SystemExit(f"--t-h must be at least 1 step, got {args.t_h}")
    bopts = args.backend_options
    files = map_files(args.maps)
    if args.only:
        wanted = [w for w in args.only.split(",") if w]
        files = [f for f in files if any(w in str(f.relative_to(args.maps)) for w in wanted)]
    if not files:
        print(f"no maps under {args.maps}", file=sys.stderr)
        return 1
    planners = [p for p in args.planners.split(",") if p]
    seeds = [int(s) for s in args.seeds.split(",")]
    teams = [int(n) for n in args.robots.split(",")]
    print(
        f"{'map':28s} {'cells':>9s} {'planner':10s} {'n':>2s} {'steps(med)':>10s} "
        f"{'coverage':>8s} {'ok':>5s} {'s/episode':>9s}"
    )
    for f in files:
        times = []
        for _ in range(3):
            t0 = time.perf_counter()
            world = load_map(f, cell_size=args.cell_size)
            times.append(time.perf_counter() - t0)
        name = str(f.relative_to(args.maps))
        print(
            f"# {name}: {world.shape[0]}x{world.shape[1]} cells, {world.meta['free_cells']} free, "
            f"dropped {100 * world.meta['dropped_fraction']:.1f}% of free cells, "
            f"load {statistics.median(times):.3f} s"
        )
        for planner in planners:
            for n in teams:
                steps, covs, walls, ok = [], [], [], 0
                for seed in seeds:
                    starts = sample_starts(world, n, seed)
                    cfg = EpisodeConfig(
                        task=TaskSpec("explore"),
                        n_robots=n,
                        starts=starts,
                        seed=seed,
                        max_steps=args.max_steps,
                        t_h=args.t_h,
                    )
                    opts = dict(PLANNER_OPTIONS.get(planner, {}))
                    if planner == "comres" and bopts:
                        opts["backend_options"] = bopts
                    t0 = time.perf_counter()
                    res = run_episode(world, make_planner(planner, **opts), cfg)
                    walls.append(time.perf_counter() - t0)
                    steps.append(res.steps)
                    covs.append(res.coverage)
                    ok += int(res.success)
                print(
                    f"{name:28s} {world.shape[0]:>4d}x{world.shape[1]:<4d} {planner:10s} {n:>2d} "
                    f"{statistics.median(steps):>10.0f} {min(covs):>8.3f} "
                    f"{ok:>2d}/{len(seeds):<2d} "
                    f"{statistics.median(walls):>9.2f}  steps {steps}",
                    flush=True,
                )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
