"""Search with the paper's prior on every real building map, against the same search without it.

Usage::

    python benchmarks/bench_real_prior.py [--maps DIR] [--robots 4] [--seeds 0,1,2,3,4]
        [--prior TEXT] [--jobs 2] [--max-steps 2000]

Per (map, seed): the starts ``comres run`` would sample for that seed
(``comres.cli.scenario.starts_and_target``), a target drawn inside the prior's region by the
benchmark's own rule (``comres run --target-in-prior``), then the offline COMRES reasoner with
and without the prior from the same starts to the same target. Prints one line per episode
pair (where the target was drawn: ``prior`` or, when the rule names nothing narrower on that
map, ``whole``; steps with / without the prior; the ``comres run`` prior warnings), then per
map the mean steps and the share of steps the prior saves. Step counts are deterministic.
"""

from __future__ import annotations

import argparse
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_real_maps import DEFAULT_MAPS, map_files

from comres.benchmark.protocols import PAPER_PRIOR
from comres.cli.prior_check import prior_messages, target_in_prior
from comres.cli.scenario import starts_and_target
from comres.planners.base import TaskSpec
from comres.planners.registry import make_planner
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.world.mapfiles import load_map


def _pair(job: tuple[str, int, int, str, int]) -> dict[str, Any]:
    path, seed, n, prior, max_steps = job
    world = load_map(path)
    starts, _ = starts_and_target(world, n, None, task="explore", seed=seed)  # comres run's
    if starts is None:  # a map file has no entrance, so comres run always samples them
        raise ValueError(f"{path}: no start cells sampled")
    with_prior = TaskSpec("search", prior=prior)
    target, narrower = target_in_prior(world, with_prior, starts, None, seed)
    warnings = sum("warning" in line for line in prior_messages(with_prior, world, starts))
    row: dict[str, Any] = {"map": path, "seed": seed, "target": target, "warnings": warnings}
    row["region"] = "prior" if narrower else "whole"
    for key, task in (("prior", with_prior), ("noprior", TaskSpec("search"))):
        cfg = EpisodeConfig(
            task=task, starts=tuple(starts), target=target, seed=seed, max_steps=max_steps
        )
        res = run_episode(world, make_planner("comres", backend="offline"), cfg)
        row[key] = res.steps
        row[f"{key}_ok"] = res.success
    return row


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", type=Path, default=DEFAULT_MAPS)
    ap.add_argument("--robots", type=int, default=4)
    ap.add_argument("--seeds", default="0,1,2,3,4")
    ap.add_argument("--prior", default=PAPER_PRIOR)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--max-steps", type=int, default=2000)
    args = ap.parse_args(argv)
    files = map_files(args.maps)
    if not files:
        print(f"no maps under {args.maps}", file=sys.stderr)
        return 1
    seeds = [int(s) for s in args.seeds.split(",")]
    jobs = [(str(f), s, args.robots, args.prior, args.max_steps) for f in files for s in seeds]
    with ProcessPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        rows = list(pool.map(_pair, jobs))
    print(f"# prior: {args.prior!r}; {args.robots} robots; limit {args.max_steps} steps")
    print(
        f"{'map':32} {'seed':>4} {'target':>10} {'drawn in':>8} {'prior':>6} {'no prior':>8} "
        f"{'warn':>4}"
    )
    for r in rows:
        name = str(Path(r["map"]).relative_to(args.maps))
        mark = "" if r["prior_ok"] and r["noprior_ok"] else "  (step limit)"
        tgt = f"{r['target'][0]},{r['target'][1]}"
        print(
            f"{name:32} {r['seed']:>4} {tgt:>10} {r['region']:>8} {r['prior']:>6} "
            f"{r['noprior']:>8} {r['warnings']:>4}{mark}"
        )
    print(f"\n{'map':32} {'prior':>8} {'no prior':>9} {'fewer':>7} {'drawn in the prior':>19}")
    for f in files:
        mine = [r for r in rows if r["map"] == str(f)]
        a = float(np.mean([r["prior"] for r in mine]))
        b = float(np.mean([r["noprior"] for r in mine]))
        name = str(f.relative_to(args.maps))
        inside = sum(r["region"] == "prior" for r in mine)
        print(f"{name:32} {a:>8.1f} {b:>9.1f} {1 - a / b:>7.1%} {inside:>12} of {len(mine)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
