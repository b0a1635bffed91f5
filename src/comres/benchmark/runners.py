"""Where an experiment's episodes run: in this process, a local process pool, or Ray.

Each runner hands every finished episode to ``sink`` as a record: ``{"ok": True, "row": ...,
"key": ...}`` or, when the episode raised, ``{"ok": False, "key": ..., "error": ...,
"traceback": ...}`` (one episode's failure never stops the benchmark). The maps reach each
worker once (pool initializer, or ``ray.put``).
"""

from __future__ import annotations

import traceback
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from typing import TYPE_CHECKING, Any

from comres.world.world import World

if TYPE_CHECKING:
    from comres.benchmark.executor import EpisodeJob

__all__ = ["run_pool", "run_ray", "run_serial"]


def _safe_run(job: EpisodeJob, world: World) -> dict[str, Any]:
    """:func:`~comres.benchmark.executor.run_job`, turning an exception into an error record."""
    from comres.benchmark.executor import run_job  # the executor imports this module

    try:
        return {"ok": True, "row": run_job(job, world), "key": job.key}
    except Exception as exc:  # an episode's failure must not stop the benchmark
        return {
            "ok": False,
            "key": job.key,
            "error": f"{type(exc).__name__}: {exc}",
            "traceback": traceback.format_exc(),
        }


_WORLDS: dict[str, World] = {}


def _init_worker(worlds: dict[str, World]) -> None:
    _WORLDS.clear()
    _WORLDS.update(worlds)


def _pool_task(job: EpisodeJob) -> dict[str, Any]:
    return _safe_run(job, _WORLDS[job.map_id])


def run_serial(
    jobs: Sequence[EpisodeJob], worlds: dict[str, World], sink: Callable[[dict[str, Any]], None]
) -> None:
    for job in jobs:
        sink(_safe_run(job, worlds[job.map_id]))


def run_pool(
    jobs: Sequence[EpisodeJob],
    worlds: dict[str, World],
    sink: Callable[[dict[str, Any]], None],
    workers: int,
) -> None:
    # At most 2 jobs per worker in flight: a kill loses little and results arrive in order.
    pool = ProcessPoolExecutor(max_workers=workers, initializer=_init_worker, initargs=(worlds,))
    pending: set[Future[dict[str, Any]]] = set()
    it = iter(jobs)
    try:
        for job in it:
            pending.add(pool.submit(_pool_task, job))
            if len(pending) >= 2 * workers:
                break
        while pending:
            finished, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in finished:
                sink(fut.result())
                nxt = next(it, None)
                if nxt is not None:
                    pending.add(pool.submit(_pool_task, nxt))
    except BaseException:  # interrupted: drop what is in flight, never wait for it
        for fut in pending:
            fut.cancel()
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown(wait=True)


def _ray_task(job: EpisodeJob, worlds: dict[str, World]) -> dict[str, Any]:
    return _safe_run(job, worlds[job.map_id])


def run_ray(
    jobs: Sequence[EpisodeJob],
    worlds: dict[str, World],
    sink: Callable[[dict[str, Any]], None],
    address: str | None,
    workers: int | None,
) -> None:
    try:
        import ray
    except ImportError:
        raise ValueError(
            "--executor ray needs Ray, which is not installed: pip install 'comres[ray]' "
            "(or use the default local executor)"
        ) from None
    if not ray.is_initialized():
        kwargs: dict[str, Any] = {"ignore_reinit_error": True, "log_to_driver": False}
        if address:
            kwargs["address"] = address
        elif workers:
            kwargs["num_cpus"] = workers
        ray.init(**kwargs)
    remote = ray.remote(num_cpus=1)(_ray_task)
    ref = ray.put(worlds)
    pending = [remote.remote(job, ref) for job in jobs]
    try:
        while pending:
            finished, pending = ray.wait(pending, num_returns=1)
            for r in finished:
                sink(ray.get(r))
    finally:
        for r in pending:
            ray.cancel(r)
