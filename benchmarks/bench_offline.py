"""Benchmark of the offline COMRES reasoner against the baselines (issue 8).

Exploration: for every scale, ``--maps`` generated buildings x ``--starts`` start configurations
(the team clustered at the entrance, seeded per map and configuration); every planner present
(greedy, hungarian, racer, aep-dvc, comres with the offline backend) runs on the same maps, the
same starts and the same heading seeds. Reported: mean ± std steps to 95% coverage, the ratio to
greedy and to the best of hungarian / racer / aep-dvc, and the median coordination wall time.

Search: the paper's example prior, targets drawn from the reachable free cells where the prior
grounded on the ground truth (with the known corridor band) has weight >= 0.5; the offline
COMRES reasoner with the prior (view "vision+skeleton+prior"; frontiers are off in search, as in
the paper) against the same reasoner without it ("vision+skeleton"). Three references: the
oracle bound (shortest path to a viewpoint of the target, best heading), ``known-target``
(:class:`comres.benchmark.known_target.KnownTargetPlanner`: the same simulator, with the map
and the target known), what no planner that only has the prior can be expected to beat, and
``known-map`` (:class:`comres.benchmark.known_map.KnownMapPlanner`: the map and the region
known, not the target; a greedy heuristic, not an optimum).

Runs that hit the step limit count with the limit and are reported as censored.

Usage::

    python benchmarks/bench_offline.py [--scales small,medium,large] [--maps 10] [--starts 3]
        [--first-map 0] [--jobs 2] [--no-search] [--no-explore] [--planners greedy,...]
        [--out f.json] [--backend-options JSON] [--fov RADIANS] [--no-soft-penalties] [--t-h STEPS]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import defaultdict
from dataclasses import replace
from typing import Any

import numpy as np
from _cli import json_object, run_jobs  # benchmarks/ is on sys.path when run as a script

from comres.benchmark.protocols import PAPER_PRIOR

BASELINES = ("hungarian", "racer", "aep-dvc")


#: The in-simulator reference that knows the target (comres.benchmark.known_target).
KNOWN = "known-target"
#: The in-simulator reference that knows the map and the region, not the target
#: (comres.benchmark.known_map).
KNOWN_MAP = "known-map"
SEARCH_ROWS = ("comres+prior", "comres-noprior", KNOWN_MAP, KNOWN)


def scenario(
    scale: str, map_seed: int, start_seed: int, n_robots: int | None = None
) -> tuple[Any, list[tuple[int, int]]]:
    """The generated building and the entrance starts of one run (the scale's team size
    unless ``n_robots`` is given)."""
    from comres.world.generator import SCALE_ROBOTS, generate_building
    from comres.world.sampling import sample_starts

    world = generate_building(scale, map_seed)
    rng = np.random.default_rng([map_seed, start_seed, 7])
    starts = sample_starts(world, n_robots or SCALE_ROBOTS[scale], rng, mode="entrance")
    return world, starts


def search_target(
    world: Any, starts: list[tuple[int, int]], map_seed: int, start_seed: int
) -> tuple[tuple[int, int], np.ndarray]:
    """The search's target and the region it is drawn from: the cells where the paper's prior,
    grounded on the ground truth with the known corridor band, has weight >= 0.5."""
    from comres.reasoning.prior import ground_prior
    from comres.world.sampling import sample_target

    g = ground_prior(PAPER_PRIOR, world.ground_truth, starts, corridor_hint=world.corridor_rows)
    region = g.weights >= 0.5
    rng = np.random.default_rng([map_seed, start_seed, 11])
    return sample_target(world, rng, region=region, starts=starts), region


def _run(job: dict[str, Any]) -> dict[str, Any]:
    from comres.benchmark.known_map import KnownMapPlanner
    from comres.benchmark.known_target import KnownTargetPlanner
    from comres.benchmark.oracle import oracle_search_steps, target_visibility_mask
    from comres.perception.view import ViewSwitches
    from comres.planners.base import RobotSpec, TaskSpec
    from comres.planners.registry import make_planner
    from comres.simulation.config import DEFAULT_MAX_STEPS
    from comres.simulation.episode import EpisodeConfig, run_episode

    scale, m, s, name = job["scale"], job["map"], job["start"], job["planner"]
    world, starts = scenario(scale, m, s)
    seed = 1000 * m + s
    max_steps = DEFAULT_MAX_STEPS[scale]
    if job["task"] == "explore":
        task = TaskSpec(kind="explore")
        target = None
        if name == "comres":
            planner = make_planner(
                "comres", backend="offline", view="full", backend_options=job["bopts"]
            )
        else:
            planner = make_planner(name)
    else:
        task = TaskSpec(kind="search", prior=PAPER_PRIOR)
        target, region = search_target(world, starts, m, s)
        spec = RobotSpec() if job["fov"] is None else RobotSpec(fov=job["fov"])
        if name == KNOWN:
            planner = KnownTargetPlanner(world, target, sensor_range=spec.sensor_range)
        elif name == KNOWN_MAP:
            planner = KnownMapPlanner(world, region, sensor_range=spec.sensor_range, fov=spec.fov)
        else:
            prior_on = name == "comres+prior"
            view = ViewSwitches(vision=True, skeleton=True, prior=prior_on, frontiers=False)
            planner = make_planner(
                "comres", backend="offline", view=view, backend_options=job["bopts"]
            )
    cfg = EpisodeConfig(
        task=task, starts=tuple(starts), target=target, seed=seed, max_steps=max_steps
    )
    if job["fov"] is not None:  # the --fov diagnostic: the same team, another field of view
        cfg = replace(cfg, specs=tuple(RobotSpec(fov=job["fov"]) for _ in starts))
    if not job["soft_penalties"]:  # --no-soft-penalties: other robots are hard obstacles only
        cfg = replace(cfg, soft_penalties=False)
    if job["t_h"] is not None:  # --t-h: every planner coordinates at another period
        cfg = replace(cfg, t_h=job["t_h"])
    watch = None
    sensor_range = RobotSpec().sensor_range  # the oracle and the watch see as the robots do
    if target is not None:
        watch = _SearchWatch(
            target_visibility_mask(world, target, sensor_range),
            region,
            [tuple(map(int, p)) for p in starts],
        )
    t0 = time.perf_counter()
    res = run_episode(world, planner, cfg, observer=watch)
    planned = None
    if isinstance(planner, KnownMapPlanner) and target is not None:
        planned = planner.planned_time(target)  # what its first plan promised for the target
    return {
        **job,
        "planned": planned,
        "oracle": None
        if target is None
        else oracle_search_steps(world, starts, target, sensor_range=sensor_range),
        "in_view": None if watch is None else watch.first,
        "robot_steps": None if watch is None else watch.robot_steps,
        "on_backup": None if watch is None else watch.on_backup,
        "in_region": None if watch is None else watch.in_region,
        "detours": None if watch is None else watch.detours(world, cfg.t_h),
        "steps": int(res.steps),
        "success": bool(res.success),
        "coord_s": [float(x) for x in res.coordination_seconds],
        "wall_s": time.perf_counter() - t0,
    }


class _SearchWatch:
    """Where a search's steps go: the first step at which a robot stands where its sensor
    could see the target with the best heading (range and line of sight only; the rest of
    the search is the narrow field of view's share), the robot-steps spent on the backup
    controller (no waypoint left) and inside the likely region, and the path of the robot
    that got there first (for :meth:`detours`)."""

    def __init__(
        self, could_see: np.ndarray, region: np.ndarray, starts: list[tuple[int, int]]
    ) -> None:
        self.could_see = could_see
        self.region = region
        self.first: int | None = None
        self.finder: int | None = None
        self.robot_steps = self.on_backup = self.in_region = 0
        self.paths: list[list[tuple[int, int]]] = [[p] for p in starts]

    def on_step(self, sim: Any) -> None:
        for r in sim.robots:
            self.robot_steps += 1
            self.on_backup += bool(r.on_fallback or not r.waypoints)
            self.in_region += bool(self.region[r.position])
        if self.first is not None:
            return
        for r, path in zip(sim.robots, self.paths, strict=True):
            path.append(r.position)
        hit = [i for i, r in enumerate(sim.robots) if self.could_see[r.position]]
        if hit:
            self.first, self.finder = int(sim.step), hit[0]

    def detours(self, world: Any, t_h: int) -> dict[str, int] | None:
        """Steps between the oracle bound and :attr:`first`, by cause: ``head_start`` (the
        first robot there started that much farther from a cell that sees the target than the
        nearest robot did), then its moves that did not bring it one step closer (a move away
        costs two), by where it was: during the first coordination period (``first_plan``), in
        the corridor, inside the likely region, elsewhere. Distances are geodesic on the
        ground truth (8-connected, one top-speed-1 move each). None if no robot got there."""
        from comres.benchmark.oracle import geodesic_steps

        if self.finder is None:
            return None
        free = world.ground_truth == 0
        dist = geodesic_steps(
            free, [tuple(map(int, p)) for p in np.argwhere(self.could_see & free)]
        )
        path = self.paths[self.finder]
        out = {"head_start": int(dist[path[0]]) - min(int(dist[p[0]]) for p in self.paths)}
        out.update(first_plan=0, corridor=0, region=0, elsewhere=0)
        lo, hi = world.corridor_rows or (0, 0)
        for k in range(1, len(path)):
            lost = 1 + int(dist[path[k]]) - int(dist[path[k - 1]])
            here = path[k - 1]
            if k <= t_h:
                where = "first_plan"
            elif lo <= here[0] < hi:
                where = "corridor"
            else:
                where = "region" if self.region[here] else "elsewhere"
            out[where] += lost
        return out


def _summary(rows: list[dict[str, Any]]) -> tuple[float, float, int, float]:
    steps = np.array([r["steps"] for r in rows], float)
    censored = sum(not r["success"] for r in rows)
    coord = [c for r in rows for c in r["coord_s"]]
    med = float(np.median(coord)) if coord else float("nan")
    return float(steps.mean()), float(steps.std()), censored, med


def _ratio_line(mine: list[dict[str, Any]], theirs: list[dict[str, Any]], goal: float = 0.5) -> str:
    """The 95% interval of the ratio of mean steps, episodes paired by (map, start)."""
    from comres.benchmark.report_stats import ratio_interval_text

    b = {(r["map"], r["start"]): r["steps"] for r in theirs}
    if len(b) != len(theirs) or len({(r["map"], r["start"]) for r in mine}) != len(mine):
        raise ValueError("pairing by (map, start) needs one episode per scenario and planner")
    return ratio_interval_text(
        [r["steps"] for r in mine], [b[(r["map"], r["start"])] for r in mine], goal=goal
    )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scales", default="small,medium,large")
    ap.add_argument("--maps", type=int, default=10)
    ap.add_argument(
        "--first-map",
        type=int,
        default=0,
        help="seed of the first generated building (maps first-map .. first-map + maps - 1; "
        "e.g. 30 for a set held out from the default 0 .. 29)",
    )
    ap.add_argument("--starts", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--planners", default="greedy,hungarian,racer,aep-dvc,comres")
    ap.add_argument("--no-search", action="store_true")
    ap.add_argument("--no-explore", action="store_true")
    ap.add_argument("--out", default=None, help="write every episode row as JSON")
    ap.add_argument(
        "--backend-options",
        type=json_object,
        default={},
        help="offline reasoner options for every comres run, as a JSON object",
    )
    ap.add_argument(
        "--fov",
        type=float,
        default=None,
        help="field of view of every robot in radians (a diagnostic; default the spec's pi/3)",
    )
    ap.add_argument(
        "--no-soft-penalties",
        action="store_true",
        help="every episode without the reference's extra A* costs near other robots",
    )
    ap.add_argument(
        "--t-h",
        type=int,
        default=None,
        help="steps between coordination calls for every planner (a diagnostic; default the "
        "paper's 50)",
    )
    args = ap.parse_args(argv)
    if args.first_map < 0:
        raise SystemExit(f"--first-map must be >= 0, got {args.first_map}")
    if args.t_h is not None and args.t_h < 1:
        raise SystemExit(f"--t-h must be at least 1 step, got {args.t_h}")

    from comres.planners.registry import available_planners

    present = set(available_planners())
    planners = [p for p in args.planners.split(",") if p in present]
    missing = [p for p in args.planners.split(",") if p not in present]
    if missing:
        print(f"# planners not present (skipped): {', '.join(missing)}")
    scales = args.scales.split(",")
    bopts = args.backend_options
    jobs: list[dict[str, Any]] = []
    for scale in scales:
        for m in range(args.first_map, args.first_map + args.maps):
            for s in range(args.starts):
                base = {
                    "scale": scale,
                    "map": m,
                    "start": s,
                    "bopts": bopts,
                    "fov": args.fov,
                    "soft_penalties": not args.no_soft_penalties,
                    "t_h": args.t_h,
                }
                if not args.no_explore:
                    jobs += [{**base, "task": "explore", "planner": p} for p in planners]
                if not args.no_search:
                    jobs += [{**base, "task": "search", "planner": p} for p in SEARCH_ROWS]
    t0 = time.perf_counter()
    rows = run_jobs(_run, jobs, args.jobs)
    n = args.maps * args.starts
    cell: dict[tuple[str, str, str], list[dict[str, Any]]] = defaultdict(list)
    for r in rows:  # the rows of one table cell: (scale, task, planner)
        cell[(r["scale"], r["task"], r["planner"])].append(r)
    print(
        f"# {len(rows)} episodes, {n} runs per scale and planner, {time.perf_counter() - t0:.0f} s"
    )
    for scale in scales:
        print(f"\n## {scale}")
        if not args.no_explore:
            print("exploration (steps to 95% coverage):")
            stats = {}
            for p in planners:
                stats[p] = _summary(cell[(scale, "explore", p)])
                mean, std, cens, med = stats[p]
                print(
                    f"  {p:10s} {mean:7.1f} ± {std:5.1f}  censored {cens}  "
                    f"median coordination {med * 1000:7.1f} ms"
                )
            if "comres" in stats:
                c = stats["comres"][0]
                if "greedy" in stats:
                    g = stats["greedy"][0]
                    print(f"  comres vs greedy: {c / g:.3f} ({(1 - c / g) * 100:+.1f}% fewer)")
                    mine, theirs = (
                        cell[(scale, "explore", "comres")],
                        cell[(scale, "explore", "greedy")],
                    )
                    print(f"    {_ratio_line(mine, theirs, goal=1.0)}")
                best = [(stats[b][0], b) for b in BASELINES if b in stats]
                if best:
                    bm, bn = min(best)
                    print(
                        f"  comres vs best baseline ({bn}): {c / bm:.3f} "
                        f"({(1 - c / bm) * 100:+.1f}% fewer; goal >= 10%)"
                    )
                    theirs = cell[(scale, "explore", bn)]
                    print(
                        f"    {_ratio_line(cell[(scale, 'explore', 'comres')], theirs, goal=0.9)}"
                    )
        if not args.no_search:
            print("search with the paper's prior (steps until the target is seen):")
            st = {}
            for p in SEARCH_ROWS:
                st[p] = _summary(cell[(scale, "search", p)])
                mean, std, cens, _ = st[p]
                note = {
                    KNOWN: "  (reference: knows the map and the target)",
                    KNOWN_MAP: "  (reference: knows the map and the region, not the target)",
                }.get(p, "")
                print(f"  {p:15s} {mean:7.1f} ± {std:5.1f}  censored {cens}{note}")
            for p in ("comres+prior", "comres-noprior"):
                sel = cell[(scale, "search", p)]
                seen = np.array([r["steps"] for r in sel if r["in_view"] is not None], float)
                first = np.array([r["in_view"] for r in sel if r["in_view"] is not None], float)
                if len(first):
                    print(
                        f"  {p}: a robot first stands where it could see the target (any "
                        f"heading) at {first.mean():.1f}; the field of view costs "
                        f"{(seen - first).mean():.1f} more on average"
                    )
                n = sum(r["robot_steps"] for r in sel)
                if n:
                    backup = sum(r["on_backup"] for r in sel) / n
                    inside = sum(r["in_region"] for r in sel) / n
                    print(
                        f"  {p}: robot-steps on the backup controller {backup:.1%}, inside "
                        f"the likely region {inside:.1%}"
                    )
            for p in SEARCH_ROWS:
                det = [r["detours"] for r in cell[(scale, "search", p)] if r["detours"] is not None]
                if det:
                    avg = {k: float(np.mean([d[k] for d in det])) for k in det[0]}
                    print(
                        f"  {p}: to the first view, steps over the oracle bound: "
                        f"{avg['head_start']:.1f} by who got there (a farther start), "
                        f"detours {avg['first_plan']:.1f} in the first plan, "
                        f"{avg['corridor']:.1f} in the corridor, {avg['region']:.1f} in the "
                        f"likely region, {avg['elsewhere']:.1f} elsewhere"
                    )
            promised = [r["planned"] for r in cell[(scale, "search", KNOWN_MAP)]]
            if promised and all(p is not None for p in promised):
                steps = [r["steps"] for r in cell[(scale, "search", KNOWN_MAP)]]
                print(
                    f"  known-map: its first plan, followed exactly, would see the target at "
                    f"{np.mean(promised):.1f} on average; the episodes took {np.mean(steps):.1f}"
                )
            orc = np.array([r["oracle"] for r in cell[(scale, "search", KNOWN)]], float)
            k, km = st[KNOWN][0], st[KNOWN_MAP][0]
            print(f"  oracle bound    {orc.mean():7.1f} ± {orc.std():5.1f}")
            a, b = st["comres+prior"][0], st["comres-noprior"][0]
            print(f"  prior / no prior: {a / b:.3f} ({(1 - a / b) * 100:+.1f}% fewer; goal >= 50%)")
            ratio_text = _ratio_line(
                cell[(scale, "search", "comres+prior")], cell[(scale, "search", "comres-noprior")]
            )
            print(f"  {ratio_text}")
            print(
                f"  the goal needs <= {b / 2:.1f} with the prior; knowing the map takes "
                f"{km:.1f}, knowing the target {k:.1f}"
            )
    if args.out:
        with open(args.out, "w", encoding="utf-8") as fh:
            json.dump(rows, fh)
    return 0


if __name__ == "__main__":
    sys.exit(main())
