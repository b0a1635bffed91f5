"""Command-line pieces the benchmark scripts share."""

from __future__ import annotations

import argparse
import json
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np


def json_object(text: str) -> dict[str, Any]:
    """An argparse ``type``: a JSON object (e.g. ``--backend-options '{"tour_horizon": 60}'``).

    Raises
    ------
    argparse.ArgumentTypeError
        When ``text`` is not JSON or not an object; argparse names the option and exits.
    """
    try:
        value = json.loads(text)
    except json.JSONDecodeError as exc:
        raise argparse.ArgumentTypeError(f"not JSON ({exc}): {text!r}") from None
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError(f"must be a JSON object, got {text!r}")
    return value


def run_jobs(fn: Callable[[Any], dict[str, Any]], jobs: list[Any], n_jobs: int) -> list[Any]:
    """``fn`` over ``jobs`` in order, in a pool of ``n_jobs`` processes when more than one."""
    if n_jobs > 1:
        with ProcessPoolExecutor(n_jobs) as pool:
            return list(pool.map(fn, jobs, chunksize=2))
    return [fn(j) for j in jobs]


def paired_se(d: np.ndarray) -> float:
    """Standard error of the mean of paired differences ``d`` (NaN for fewer than two)."""
    return float(d.std(ddof=1) / np.sqrt(len(d))) if len(d) > 1 else float("nan")


def finish(rows: list[dict[str, Any]], t0: float, out: str | None) -> int:
    """Print the episode count and the wall time since ``t0``; write ``rows`` to ``out``."""
    print(f"# {len(rows)} episodes, {time.perf_counter() - t0:.0f} s")
    if out:
        with open(out, "w") as fh:
            json.dump(rows, fh)
    return 0
