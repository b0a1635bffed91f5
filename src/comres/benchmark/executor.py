"""Running an experiment: serial, a local process pool, or Ray; results go to the store.

Jobs are built in the parent from the experiment, its maps and scenarios (so every planner
gets the same starts, headings and targets) and carry only plain data plus a map id; the maps
themselves reach each worker once (pool initializer, or ``ray.put``). Each episode is seeded
from (experiment seed, map, start, repeat) only, so serial, pool and Ray runs produce the
same rows apart from wall-time columns (:data:`comres.benchmark.store.TIMING_COLUMNS`).

Ray is optional (``pip install 'comres[ray]'``) and imported only for ``executor="ray"``.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from comres.benchmark.config import ExperimentConfig, PlannerEntry, TaskEntry
from comres.benchmark.runners import run_pool, run_ray, run_serial
from comres.benchmark.scenarios import (
    MapInstance,
    Scenario,
    build_scenarios,
    load_maps,
    near_target_warning,
    stable_seed,
)
from comres.benchmark.store import ResultStore
from comres.reasoning.redact import redact
from comres.world.world import World

if TYPE_CHECKING:
    from comres.simulation.episode import EpisodeConfig

__all__ = [
    "EpisodeJob",
    "RunSummary",
    "episode_config",
    "make_jobs",
    "run_experiment",
    "run_job",
]

#: File name of the results database inside an output folder.
DB_NAME = "results.sqlite"


@dataclass(frozen=True)
class EpisodeJob:
    """Everything one episode needs except the world (referenced by ``map_id``)."""

    experiment: str
    planner: str
    planner_name: str
    options: dict[str, Any]
    task: dict[str, Any]
    map_id: str
    scale: str
    start: int
    repeat: int
    seed: int
    starts: tuple[tuple[int, int], ...]
    headings: tuple[float, ...]
    target: tuple[int, int] | None
    horizon: int
    t_h: int
    c_max: int
    n_robots: int
    team: tuple[dict[str, Any], ...]
    soft_penalties: bool = True
    log_dir: str | None = None
    cost: float = field(default=1.0, compare=False)

    @property
    def key(self) -> tuple[Any, ...]:
        """``(experiment, planner, task, map, start, repeat)``."""
        return (
            self.experiment,
            self.planner,
            self.task["kind"],
            self.map_id,
            self.start,
            self.repeat,
        )


@dataclass
class RunSummary:
    """What a call of :func:`run_experiment` did."""

    total: int
    skipped: int
    done: int
    failed: int
    seconds: float
    skipped_planners: list[str]
    db_path: Path


def make_jobs(
    cfg: ExperimentConfig,
    maps: Sequence[MapInstance],
    scenarios: Sequence[Scenario],
    planners: Sequence[PlannerEntry],
    *,
    log_dir: str | None = None,
) -> list[EpisodeJob]:
    """Every episode of the experiment, largest maps first (better load balance)."""
    by_id = {m.map_id: m for m in maps}
    jobs = []
    for task in cfg.tasks:
        for p in planners:
            if p.tasks is not None and task.kind not in p.tasks:
                continue
            opts = p.options_for(task.kind)
            for sc in scenarios:
                m = by_id[sc.map_id]
                for rep in range(cfg.scenarios.repeats):
                    jobs.append(
                        EpisodeJob(
                            experiment=cfg.name,
                            planner=p.name,
                            planner_name=p.registry_name,
                            options=opts,
                            task=task.model_dump(),
                            map_id=m.map_id,
                            scale=m.scale,
                            start=sc.start,
                            repeat=rep,
                            seed=stable_seed(cfg.seed, m.map_id, sc.start, rep),
                            starts=sc.starts,
                            headings=sc.headings,
                            target=sc.target if task.kind == "search" else None,
                            horizon=m.horizon,
                            t_h=cfg.t_h,
                            c_max=cfg.c_max,
                            n_robots=m.n_robots,
                            team=tuple(t.model_dump() for t in cfg.team_specs(m.n_robots)),
                            soft_penalties=cfg.soft_penalties,
                            log_dir=log_dir,
                            cost=float(m.world.n_reachable_free * m.n_robots),
                        )
                    )
    jobs.sort(key=lambda j: -j.cost)
    return jobs


def episode_config(job: EpisodeJob) -> EpisodeConfig:
    """The simulator configuration of one job (task, team, starts, headings, target, seed)."""
    from comres.planners.base import RobotSpec, TaskSpec
    from comres.simulation.episode import EpisodeConfig

    task = TaskEntry.model_validate(job.task)
    return EpisodeConfig(
        task=TaskSpec(
            kind=task.kind,
            prior=task.prior if task.kind == "search" else None,
            prior_regions=tuple(task.prior_regions) if task.kind == "search" else (),
            coverage_threshold=task.coverage_threshold,
        ),
        n_robots=job.n_robots,
        specs=tuple(RobotSpec(**t) for t in job.team),
        t_h=job.t_h,
        max_steps=job.horizon,
        starts=tuple(tuple(p) for p in job.starts),  # type: ignore[misc]
        headings=tuple(job.headings),
        target=tuple(job.target) if job.target is not None else None,  # type: ignore[arg-type]
        seed=job.seed,
        coverage=task.coverage,
        c_max=job.c_max,
        soft_penalties=job.soft_penalties,
    )


def run_job(job: EpisodeJob, world: World) -> dict[str, Any]:
    """Run one episode and return its store row (raises on planner or simulator errors)."""
    from comres.planners.registry import make_planner
    from comres.simulation.episode import run_episode

    config = episode_config(job)
    episode = f"{job.planner}__{job.task['kind']}__{job.map_id}__{job.start}__{job.repeat}"
    options = dict(job.options)
    if options.get("cassette"):  # one cassette per episode: workers never share a file
        base = Path(str(options["cassette"]))
        options["cassette"] = str(base.with_name(f"{base.stem}__{episode}{base.suffix}"))
    planner = make_planner(job.planner_name, **options)
    log_path = None
    if job.log_dir:
        Path(job.log_dir).mkdir(parents=True, exist_ok=True)
        log_path = Path(job.log_dir) / f"{episode}.jsonl"
    try:
        res = run_episode(world, planner, config, log_path=log_path)
    finally:
        close = getattr(planner, "close", None)
        if callable(close):
            close()
    d = res.to_dict()
    cs = list(res.coordination_seconds)
    paths = list(res.path_lengths)
    return {
        "experiment": job.experiment,
        "planner": job.planner,
        "task": job.task["kind"],
        "map": job.map_id,
        "start": job.start,
        "repeat": job.repeat,
        "scale": job.scale,
        "planner_name": job.planner_name,
        "seed": job.seed,
        "n_robots": job.n_robots,
        "success": int(bool(res.success)),
        "censored": int(not res.success),
        "steps": int(res.steps),
        "horizon": job.horizon,
        "coverage": float(res.coverage),
        "coverage_reference": float(res.coverage_reference),
        "path_total": float(sum(paths)),
        "path_max": float(max(paths)) if paths else 0.0,
        "n_coordination": len(cs),
        "coordination_seconds_mean": float(sum(cs) / len(cs)) if cs else 0.0,
        "coordination_seconds_max": float(max(cs)) if cs else 0.0,
        "model_calls": int(res.model_calls),
        "retries": int(res.retries),
        "repairs": int(res.repairs),
        "fallbacks": int(res.fallbacks),
        "plan_fallbacks": int(res.plan_fallbacks),
        "dropped_waypoints": int(res.dropped_waypoints),
        "wall_seconds": float(res.wall_seconds),
        "result": d,
    }


# ------------------------------------------------------------------------ experiment
def resolve_planners(
    cfg: ExperimentConfig, only: Iterable[str] | None = None
) -> tuple[list[PlannerEntry], list[str]]:
    """Planner entries to run and the labels skipped because their planner is not installed.

    Raises
    ------
    ValueError
        When a planner is missing and the experiment does not allow skipping.
    """
    from comres.planners.registry import available_planners

    if only:
        cfg = cfg.with_planners(list(only))
    avail = set(available_planners())
    entries = cfg.planner_entries()
    missing = [e for e in entries if e.registry_name not in avail]
    if missing and not cfg.skip_missing_planners:
        raise ValueError(
            "planners not available: "
            + ", ".join(f"{e.name} ({e.registry_name})" for e in missing)
            + f"; registered: {', '.join(sorted(avail)) or 'none'}"
        )
    return [e for e in entries if e.registry_name in avail], [e.name for e in missing]


def check_planner_options(cfg: ExperimentConfig, entries: Sequence[PlannerEntry]) -> None:
    """Build every planner once per task with its options, before any episode runs.

    Raises
    ------
    ValueError
        Naming the planner entry and task whose options the planner refuses (an unknown
        option, a bad view, a missing API key), so a typo is a user error and not a failure
        of every episode. A recording cassette is left out of the check (each episode records
        its own file); entries that replay one are checked when their episodes run (each
        replays its own file, which need not exist yet).
    """
    from comres.planners.registry import make_planner

    for entry in entries:
        for task in cfg.tasks:
            options = entry.options_for(task.kind)
            if options.get("cassette"):
                replays = options.get("cassette_mode") == "replay" or (
                    options.get("backend") == "replay" and options.get("cassette_mode") is None
                )
                if replays:
                    continue
                options = {k: v for k, v in options.items() if k != "cassette"}
            try:
                make_planner(entry.registry_name, **options)
            except (TypeError, ValueError) as exc:
                raise ValueError(
                    f"planner {entry.name!r} ({task.kind}): bad options {redact(options)}: {exc}"
                ) from None


def run_experiment(
    cfg: ExperimentConfig,
    out: str | Path,
    *,
    workers: int | None = None,
    executor: str = "local",
    address: str | None = None,
    resume: bool = False,
    planners: Iterable[str] | None = None,
    progress: bool | None = None,
    logs: bool = False,
    max_episodes: int | None = None,
) -> RunSummary:
    """Run (or continue) an experiment into ``out/results.sqlite``.

    Parameters
    ----------
    cfg : ExperimentConfig
    out : path
        Output folder (created).
    workers : int, optional
        Processes for the local pool; 1 runs serially in this process; default: CPU count.
    executor : {"local", "ray"}
    address : str, optional
        Ray cluster address (``ray://host:10001`` or ``auto``); default: a local Ray instance.
    resume : bool
        Skip episodes already stored; without it an experiment with stored episodes is refused.
    planners : iterable of str, optional
        Only these planner labels (or registry names).
    progress : bool or None
        Progress bar: True always, False never, None only on a terminal.
    logs : bool
        Also write a JSON-lines log per episode under ``out/logs/``.
    max_episodes : int, optional
        Stop after this many new episodes (for tests and smoke runs).
    """
    if executor not in ("local", "ray"):
        raise ValueError(f"unknown executor {executor!r}; choose local or ray")
    if workers is not None and workers < 1:
        raise ValueError(f"--workers must be >= 1, got {workers}")
    t0 = time.perf_counter()
    out = Path(out)
    entries, skipped_planners = resolve_planners(cfg, planners)
    if not entries:
        raise ValueError("no planner of the experiment is available")
    check_planner_options(cfg, entries)
    out.mkdir(parents=True, exist_ok=True)
    maps = load_maps(cfg)
    scenarios = build_scenarios(cfg, maps)
    near = near_target_warning(cfg, scenarios)
    if near:
        print(f"warning: {near}", file=sys.stderr)
    db_path = out / DB_NAME
    store = ResultStore(db_path)
    try:
        warning = store.register_experiment(
            cfg.name,
            redact(cfg.model_dump(mode="json")),
            cfg.config_hash(),
            cfg.layout,
            cfg.baseline,
            resume=resume,
            legacy_hash=cfg.legacy_config_hash(),
        )
        if warning:
            print(f"warning: {warning}", file=sys.stderr)
        by_id = {m.map_id: m for m in maps}
        store.save_scenarios(cfg.name, (_scenario_row(s, by_id[s.map_id]) for s in scenarios))
        jobs = make_jobs(cfg, maps, scenarios, entries, log_dir=str(out / "logs") if logs else None)
        done = store.done_keys(cfg.name)
        todo = [j for j in jobs if j.key[1:] not in done]
        if max_episodes is not None:
            todo = todo[:max_episodes]
        counts = {"done": 0, "failed": 0}
        bar = _progress_bar(len(todo), cfg.name, progress)

        def sink(rec: dict[str, Any]) -> None:
            if rec["ok"]:
                store.add_episode(rec["row"])
                counts["done"] += 1
            else:
                store.add_failure(rec["key"], rec["error"], rec.get("traceback"))
                counts["failed"] += 1
                print(f"episode {rec['key']} failed: {rec['error']}", file=sys.stderr)
            if bar is not None:
                bar.update(1)
                bar.set_postfix(failed=counts["failed"], refresh=False)

        worlds = {m.map_id: m.world for m in maps if any(j.map_id == m.map_id for j in todo)}
        n = workers if workers is not None else (os.cpu_count() or 1)
        try:
            if executor == "ray":
                run_ray(todo, worlds, sink, address, workers)
            elif n == 1 or len(todo) <= 1:
                run_serial(todo, worlds, sink)
            else:
                run_pool(todo, worlds, sink, min(n, len(todo)))
        finally:
            if bar is not None:
                bar.close()
        return RunSummary(
            total=len(jobs),
            skipped=len(jobs) - len(todo),
            done=counts["done"],
            failed=counts["failed"],
            seconds=time.perf_counter() - t0,
            skipped_planners=skipped_planners,
            db_path=db_path,
        )
    finally:
        store.close()


def _scenario_row(s: Scenario, m: MapInstance) -> dict[str, Any]:
    d = asdict(s)
    return {
        "map": s.map_id,
        "start": s.start,
        "scale": m.scale,
        "seed": s.seed,
        "n_robots": m.n_robots,
        "horizon": m.horizon,
        "starts": [list(p) for p in d["starts"]],
        "headings": list(d["headings"]),
        "target": list(s.target) if s.target is not None else None,
        "oracle_steps": s.oracle_steps,
    }


def _progress_bar(total: int, name: str, enabled: bool | None) -> Any:
    if enabled is False or total == 0:
        return None
    from tqdm import tqdm

    return tqdm(
        total=total,
        desc=name,
        unit="ep",
        disable=None if enabled is None else False,
        dynamic_ncols=True,
        smoothing=0.05,
    )
