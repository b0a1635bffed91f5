"""The search with a prior, phrased in other words: how much the wording costs (issue 8).

bench_offline.py's search (the paper's prior, a target drawn where that prior, grounded on the
ground truth, has weight >= 0.5; the offline reasoner with the view ``vision+skeleton+prior``)
is run with other priors in place of the paper's sentence, on the same maps, starts and
targets: paraphrases of it (the same region in other words, some through the grammar's
negation, hands and "past the middle"), priors that say less (a side only, a depth only), two
places unranked and ranked ("..., then ...") either way round, and a wrong one. The reasoner
without a prior is the reference a prior must beat.

Printed per scale and prior: the mean ± std steps until the target is seen, the paired
difference per episode to the paper's wording, or to the row ``--versus`` names (mean ±
standard error), and how the prior grounds on the ground truth with the known corridor band
(the mean share of the target region it covers and of its own free cells that lie in the
target region, or "rejected"). The reasoner grounds the prior on its own map at every call,
so the search can differ where these shares agree.

Usage::

    python benchmarks/bench_prior_phrasings.py [--scales small,medium,large] [--maps 10]
        [--starts 3] [--first-map 0] [--jobs 2] [--priors "text|text|..."]
        [--backend-options JSON] [--versus NAME] [--out rows.json]
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np
from _cli import finish, json_object, paired_se, run_jobs  # benchmarks/ is on sys.path
from bench_offline import PAPER_PRIOR, scenario, search_target

#: Name -> prior; "" is the reasoner without a prior (view ``vision+skeleton``).
PRIORS: dict[str, str] = {
    "paper": PAPER_PRIOR,
    "reordered": "in one of the bottom rooms, deep along the corridor",
    "short": "the bottom rooms far down the corridor",
    "compass": "south of the hallway, far from the entrance",
    "past the middle": "in the lower rooms past the middle of the corridor",
    "hand": "the rooms on the right of the corridor, deep",
    "negations": "not in the corridor and not in the top rooms, nowhere near the entrance",
    "far end only": "bottom rooms at the far end of the hallway",
    "side only": "in the bottom rooms",
    "depth only": "deep in the corridor",
    # two places, unranked and ranked either way round (the target in the first one)
    "either side": "the deep bottom rooms or the deep top rooms",
    "ranked": "the deep bottom rooms first, then the deep top rooms",
    "ranked wrong": "the deep top rooms first, then the deep bottom rooms",
    "wrong": "in the top rooms near the entrance",
    "no prior": "",
}


def grounding(
    text: str, world: Any, starts: list[tuple[int, int]], region: np.ndarray
) -> tuple[float, float | None] | None:
    """How ``text`` grounds on the ground truth (with the known corridor band) against the
    target region: the share of the region's cells it covers and the share of its own free
    cells that lie in the region (weights >= 0.5; None when it names no free cell); None when
    it is rejected (uniform)."""
    from comres.reasoning.prior import ground_prior

    g = ground_prior(text, world.ground_truth, starts, corridor_hint=world.corridor_rows)
    if not g.informative:
        return None
    free = world.ground_truth == 0
    mine = (g.weights >= 0.5) & free
    inside = int((region & mine).sum())
    own = int(mine.sum())  # 0 where the words name no free cell of this building
    return inside / max(1, int((region & free).sum())), inside / own if own else None


def _run(job: tuple[str, str, int, int, dict[str, Any]]) -> dict[str, Any]:
    from comres.perception.view import ViewSwitches
    from comres.planners.base import TaskSpec
    from comres.planners.registry import make_planner
    from comres.simulation.config import DEFAULT_MAX_STEPS
    from comres.simulation.episode import EpisodeConfig, run_episode

    scale, name, m, s, bopts = job
    text = PRIORS.get(name, name)
    world, starts = scenario(scale, m, s)
    target, region = search_target(world, starts, m, s)
    view = ViewSwitches(vision=True, skeleton=True, prior=bool(text), frontiers=False)
    planner = make_planner("comres", backend="offline", view=view, backend_options=bopts)
    cfg = EpisodeConfig(
        task=TaskSpec(kind="search", prior=text or None),
        starts=tuple(starts),
        target=target,
        seed=1000 * m + s,
        max_steps=DEFAULT_MAX_STEPS[scale],
    )
    res = run_episode(world, planner, cfg)
    return {
        "scale": scale,
        "prior": name,
        "text": text,
        "map": m,
        "start": s,
        "steps": int(res.steps),
        "ok": bool(res.success),
        "grounding": grounding(text, world, starts, region) if text else None,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scales", default="small,medium,large")
    ap.add_argument("--maps", type=int, default=10)
    ap.add_argument("--starts", type=int, default=3)
    ap.add_argument("--first-map", type=int, default=0)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument(
        "--priors",
        default=None,
        help="'|'-separated names of the built-in priors or texts (default: all built-in)",
    )
    ap.add_argument(
        "--backend-options",
        type=json_object,
        default={},
        help="JSON object of offline-reasoner options for every row",
    )
    ap.add_argument(
        "--versus",
        default="paper",
        help="name of the row the paired differences are taken to (default: paper)",
    )
    ap.add_argument("--out", default=None, help="write every episode row as JSON")
    args = ap.parse_args(argv)
    if args.first_map < 0 or args.maps < 1 or args.starts < 1:
        raise SystemExit("--first-map must be >= 0, --maps and --starts >= 1")
    names = list(PRIORS) if args.priors is None else [p.strip() for p in args.priors.split("|")]
    if args.versus not in names:
        names.insert(0, args.versus)  # the reference of the paired differences
    scales = [s for s in args.scales.split(",") if s]
    from comres.world.generator import SCALE_ROBOTS

    bad = [s for s in scales if s not in SCALE_ROBOTS]
    if bad:
        raise SystemExit(f"--scales: unknown scale {bad[0]!r}")
    runs = [
        (m, s)
        for m in range(args.first_map, args.first_map + args.maps)
        for s in range(args.starts)
    ]
    t0 = time.perf_counter()
    rows: list[dict[str, Any]] = []
    print(f"# maps {runs[0][0]}..{runs[-1][0]} x {args.starts} starts, {len(runs)} runs per row")
    for scale in scales:
        jobs = [(scale, n, m, s, args.backend_options) for n in names for m, s in runs]
        got = run_jobs(_run, jobs, args.jobs)
        rows += got
        steps = {(r["prior"], r["map"], r["start"]): r["steps"] for r in got}
        ref = np.array([steps[(args.versus, m, s)] for m, s in runs], float)
        print(f"## {scale} ({SCALE_ROBOTS[scale]} robots)")
        for n in names:
            mine = [r for r in got if r["prior"] == n]
            a = np.array([steps[(n, m, s)] for m, s in runs], float)
            d = a - ref
            se = paired_se(d)
            g = [r["grounding"] for r in mine if r["grounding"] is not None]
            if not PRIORS.get(n, n):
                how = "no prior"
            elif not g:
                how = "rejected"
            else:
                cover = np.mean([c for c, _ in g])
                own = [x for _, x in g if x is not None]
                how = f"covers {100 * cover:.0f}% of the region"
                if own:
                    how += f", {100 * np.mean(own):.0f}% of it inside"
                if len(own) < len(g):
                    how += f"; names no free cell in {len(g) - len(own)} runs"
                if len(g) < len(mine):
                    how += f"; rejected in {len(mine) - len(g)} runs"
            print(
                f"  {n:16s} {a.mean():6.1f} ± {a.std():5.1f}  vs {args.versus} {d.mean():+6.1f} ± "
                f"{se:4.1f}"
                f"  censored {sum(not r['ok'] for r in mine)}  [{how}]",
                flush=True,
            )
    return finish(rows, t0, args.out)


if __name__ == "__main__":
    raise SystemExit(main())
