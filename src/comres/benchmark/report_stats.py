"""Statistics of a benchmark's episodes per (experiment, planner, task, scale).

See :mod:`comres.benchmark.report` for what each statistic is; :func:`summarize` computes them
and :mod:`comres.benchmark.report_tables` prints them.
"""

from __future__ import annotations

import math
import warnings
from collections import Counter, defaultdict
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from comres.benchmark.store import KEY_COLUMNS

__all__ = [
    "ORACLE",
    "SCALE_ORDER",
    "GroupStats",
    "coordination_cycles",
    "expected_episodes",
    "pool_moments",
    "ratio_interval",
    "ratio_interval_text",
    "summarize",
]

ORACLE = "oracle (lower bound)"
SCALE_ORDER = {"small": 0, "medium": 1, "large": 2}


@dataclass
class GroupStats:
    """Statistics of one (experiment, planner, task, scale) group.

    ``n`` counts the stored episodes the statistics are over, ``n_failed`` the episodes of the
    group still failing with an error, ``n_max`` the most episodes (stored plus failed) of any
    planner's group of the same (experiment, task, scale). std and the interval are NaN when
    n < 2; a group with failures only has n = 0 and NaN statistics.
    """

    experiment: str
    planner: str
    task: str
    scale: str
    n: int
    mean: float
    std: float
    ci_low: float
    ci_high: float
    median: float
    success_rate: float
    censored: int
    coord_mean: float = math.nan
    coord_std: float = math.nan
    n_cycles: int = 0
    baseline: str | None = None
    improvement_pct: float = math.nan
    n_pairs: int = 0
    p_wilcoxon: float = math.nan
    p_ttest: float = math.nan
    oracle_ratio: float = math.nan
    n_failed: int = 0
    n_max: int = 0

    @property
    def incomplete(self) -> bool:
        """Fewer episodes than another planner's group of the same task and scale, or failures."""
        return self.n < self.n_max or self.n_failed > 0


def _describe(x: np.ndarray) -> tuple[float, float, float, float, float]:
    """Mean, sample std, 95% t interval and median; std and interval are NaN when n < 2."""
    from scipy import stats

    n = len(x)
    mean = float(x.mean())
    if n < 2:
        return mean, math.nan, math.nan, math.nan, float(np.median(x))
    std = float(x.std(ddof=1))
    half = float(stats.t.ppf(0.975, n - 1)) * std / math.sqrt(n) if std > 0 else 0.0
    return mean, std, mean - half, mean + half, float(np.median(x))


def _paired(a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    """p-values (Wilcoxon, paired t) for a vs b; NaN when undefined."""
    from scipy import stats

    d = a - b
    if len(d) < 2 or not np.any(d != 0):
        return math.nan, math.nan
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            pw = float(stats.wilcoxon(a, b).pvalue)
        except ValueError:
            pw = math.nan
        pt = float(stats.ttest_rel(a, b).pvalue) if np.std(d) > 0 else math.nan
    return pw, pt


def summarize(
    episodes: Sequence[dict[str, Any]],
    scenarios: Sequence[dict[str, Any]] = (),
    *,
    baseline: str | None = None,
    cycles: Mapping[tuple[str, str, str], Sequence[float]] | None = None,
    failures: Sequence[dict[str, Any]] = (),
    expected: Mapping[tuple[str, str, str], int] | None = None,
) -> list[GroupStats]:
    """Group statistics of one experiment's episode rows (plus oracle rows for search).

    Parameters
    ----------
    episodes : sequence of dict
        Episode rows of one experiment (``planner``, ``task``, ``scale``, ``map``, ``start``,
        ``repeat``, ``steps``, ``success``, ``censored``).
    scenarios : sequence of dict
        Scenario rows (``experiment``, ``map``, ``start``, ``scale``, ``oracle_steps``).
    baseline : str, optional
        Planner the improvements and paired tests compare against.
    cycles : mapping, optional
        Coordination seconds of every cycle per (planner, task, scale)
        (:func:`coordination_cycles`).
    failures : sequence of dict
        Episodes that raised (``experiment``, ``planner``, ``task``, ``map``, ``start``,
        ``repeat``; :meth:`~comres.benchmark.store.ResultStore.failures`). Each key counts once
        and not at all when it also has an episode row; the scale comes from the scenarios.
    expected : mapping, optional
        Episodes the experiment defines per (planner, task, scale)
        (:func:`expected_episodes`): a cell's N, and an empty cell of a planner that ran
        elsewhere in the experiment is reported with n = 0.
    """
    groups: dict[tuple[str, str, str, str], list[dict[str, Any]]] = defaultdict(list)
    for r in episodes:
        groups[(r["experiment"], r["planner"], r["task"], r["scale"])].append(r)
    oracle = {
        (s["experiment"], s["map"], s["start"]): s["oracle_steps"]
        for s in scenarios
        if s.get("oracle_steps") is not None
    }
    failed = _failed_keys(episodes, scenarios, failures)
    out = []
    for (exp, planner, task, scale), rows in groups.items():
        steps = np.array([r["steps"] for r in rows], dtype=float)
        mean, std, lo, hi, med = _describe(steps)
        st = GroupStats(
            exp,
            planner,
            task,
            scale,
            len(rows),
            mean,
            std,
            lo,
            hi,
            med,
            float(np.mean([r["success"] for r in rows])),
            int(sum(r["censored"] for r in rows)),
        )
        if cycles is not None:
            cyc = np.array(cycles.get((planner, task, scale), []), dtype=float)
            if len(cyc):
                st.coord_mean = float(cyc.mean())
                st.coord_std = float(cyc.std(ddof=1)) if len(cyc) > 1 else math.nan
                st.n_cycles = len(cyc)
        if task == "search":
            ratios = [
                r["steps"] / o
                for r in rows
                if (o := oracle.get((exp, r["map"], r["start"]))) is not None and o > 0
            ]
            if ratios:
                st.oracle_ratio = float(np.mean(ratios))
        if baseline is not None and baseline != planner and (exp, baseline, task, scale) in groups:
            base = {
                (r["map"], r["start"], r["repeat"]): r["steps"]
                for r in groups[(exp, baseline, task, scale)]
            }
            pairs = [
                (base[k], r["steps"])
                for r in rows
                if (k := (r["map"], r["start"], r["repeat"])) in base
            ]
            if pairs:
                b, a = (np.array(v, dtype=float) for v in zip(*pairs, strict=True))
                st.baseline, st.n_pairs = baseline, len(pairs)
                st.improvement_pct = (
                    float(100.0 * (b.mean() - a.mean()) / b.mean()) if b.mean() else math.nan
                )
                st.p_wilcoxon, st.p_ttest = _paired(a, b)
        st.n_failed = len(failed.get((exp, planner, task, scale), ()))
        out.append(st)
    nan = math.nan
    for (exp, planner, task, scale), keys in failed.items():
        if (exp, planner, task, scale) not in groups:  # every episode of the group raised
            out.append(GroupStats(exp, planner, task, scale, 0, nan, nan, nan, nan, nan, nan, 0))
            out[-1].n_failed = len(keys)
    if expected:
        exp = out[0].experiment if out else ""
        ran = {st.planner for st in out}
        have = {(st.planner, st.task, st.scale) for st in out}
        for planner, task, scale in sorted(set(expected) - have):
            if planner in ran:  # ran elsewhere in the experiment, nothing here yet
                out.append(
                    GroupStats(exp, planner, task, scale, 0, nan, nan, nan, nan, nan, nan, 0)
                )
    most: dict[tuple[str, str, str], int] = defaultdict(int)
    for st in out:
        k = (st.experiment, st.task, st.scale)
        most[k] = max(most[k], st.n + st.n_failed)
    for st in out:
        defined = (expected or {}).get((st.planner, st.task, st.scale), 0)
        st.n_max = (
            max(defined, st.n + st.n_failed) if defined else most[st.experiment, st.task, st.scale]
        )
    # Oracle rows for search: one value per scenario.
    by_scale: dict[tuple[str, str], list[int]] = defaultdict(list)
    for s in scenarios:
        if s.get("oracle_steps") is not None and any(
            k[0] == s["experiment"] and k[2] == "search" and k[3] == s["scale"] for k in groups
        ):
            by_scale[(s["experiment"], s["scale"])].append(int(s["oracle_steps"]))
    for (exp, scale), vals in by_scale.items():
        x = np.array(vals, dtype=float)
        mean, std, lo, hi, med = _describe(x)
        out.append(
            GroupStats(
                exp,
                ORACLE,
                "search",
                scale,
                len(x),
                mean,
                std,
                lo,
                hi,
                med,
                1.0,
                0,
                oracle_ratio=1.0,
                n_max=len(x),
            )
        )
    return out


def expected_episodes(
    config: Mapping[str, Any], scenarios: Sequence[Mapping[str, Any]]
) -> dict[tuple[str, str, str], int]:
    """Episodes an experiment's stored configuration defines per (planner label, task kind,
    scale): its scenarios of that scale times the repeats, for every task the planner runs."""
    repeats = int((config.get("scenarios") or {}).get("repeats", 1))
    per_scale = Counter(str(s["scale"]) for s in scenarios)
    out: dict[tuple[str, str, str], int] = defaultdict(int)
    for task in config.get("tasks") or []:
        for p in config.get("planners") or []:
            name = p if isinstance(p, str) else str(p.get("name"))
            only = None if isinstance(p, str) else p.get("tasks")
            if only is None or task["kind"] in only:
                for scale, n in per_scale.items():
                    out[(name, str(task["kind"]), scale)] += n * repeats
    return dict(out)


def _failed_keys(
    episodes: Sequence[dict[str, Any]],
    scenarios: Sequence[dict[str, Any]],
    failures: Sequence[dict[str, Any]],
) -> dict[tuple[str, str, str, str], set[tuple[Any, ...]]]:
    """(map, start, repeat) of the failed episodes per (experiment, planner, task, scale)."""
    scale = {(s["experiment"], s["map"], s["start"]): s["scale"] for s in scenarios}
    for r in episodes:
        scale.setdefault((r["experiment"], r["map"], r["start"]), r["scale"])
    stored = {tuple(r[k] for k in KEY_COLUMNS) for r in episodes}
    out: dict[tuple[str, str, str, str], set[tuple[Any, ...]]] = defaultdict(set)
    for f in failures:
        sc = scale.get((f["experiment"], f["map"], f["start"]))
        if sc is not None and tuple(f[k] for k in KEY_COLUMNS) not in stored:
            out[(f["experiment"], f["planner"], f["task"], sc)].add(
                (f["map"], f["start"], f["repeat"])
            )
    return out


def coordination_cycles(
    episodes: Iterable[dict[str, Any]],
) -> dict[tuple[str, str, str], list[float]]:
    """Coordination seconds of every cycle per (planner, task, scale), from the full results."""
    out: dict[tuple[str, str, str], list[float]] = defaultdict(list)
    for e in episodes:
        out[(e["planner"], e["task"], e["scale"])].extend(
            (e.get("result") or {}).get("coordination_seconds", [])
        )
    return out


def pool_moments(parts: Iterable[tuple[float, float, int]]) -> tuple[float, float, int]:
    """Mean, sample std (ddof 1) and count of the union of groups given as (mean, std, n).

    The std is NaN when the union has fewer than 2 values; a group of one value (std NaN)
    adds nothing to the within-group sum of squares.
    """
    ps = [(m, s, n) for m, s, n in parts if n > 0]
    total = sum(n for _, _, n in ps)
    if total == 0:
        return math.nan, math.nan, 0
    mean = sum(m * n for m, _, n in ps) / total
    if total < 2:
        return mean, math.nan, total
    ss = sum((n - 1) * s * s for _, s, n in ps if n > 1)
    ss += sum(n * (m - mean) ** 2 for m, _, n in ps)
    return mean, math.sqrt(ss / (total - 1)), total


def ratio_interval(
    a: Sequence[float],
    b: Sequence[float],
    *,
    rng: np.random.Generator | int = 0,
    level: float = 0.95,
    resamples: int = 9999,
) -> tuple[float, float, float]:
    """Ratio of means ``mean(a) / mean(b)`` of paired samples and its bootstrap interval.

    Parameters
    ----------
    a, b : sequence of float, length n
        Paired values: ``a[i]`` and ``b[i]`` come from the same scenario (map, start, target).
    rng : numpy Generator or int seed
        The resampling's random source (the same seed gives the same interval).
    level : float
        Confidence level of the interval, in (0, 1).
    resamples : int
        Bootstrap resamples of the n pairs (scipy's BCa method).

    Returns
    -------
    (ratio, low, high) : tuple of float
        The interval is NaN when fewer than 3 pairs or all pairs alike leave it undefined.
    """
    from scipy import stats

    x, y = np.asarray(a, float), np.asarray(b, float)
    if x.shape != y.shape or x.ndim != 1:
        raise ValueError(f"paired samples need equal 1-D shapes, got {x.shape} and {y.shape}")
    if not 0.0 < level < 1.0:
        raise ValueError(f"level must lie in (0, 1), got {level}")
    if len(x) == 0 or y.mean() == 0:
        raise ValueError("the ratio needs at least one pair and a non-zero mean of b")
    ratio = float(x.mean() / y.mean())
    if len(x) < 3 or (np.ptp(x) == 0 and np.ptp(y) == 0):
        return ratio, math.nan, math.nan

    def stat(u: np.ndarray, v: np.ndarray, axis: int = -1) -> np.ndarray:
        return np.asarray(u.mean(axis=axis) / v.mean(axis=axis))

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # BCa warns on degenerate resamples; NaN says it
        res = stats.bootstrap(
            (x, y),
            stat,
            paired=True,
            vectorized=True,
            n_resamples=resamples,
            confidence_level=level,
            method="BCa",
            random_state=np.random.default_rng(rng),
        )
    ci = res.confidence_interval
    return ratio, float(ci.low), float(ci.high)


def ratio_interval_text(a: Sequence[float], b: Sequence[float], goal: float = 0.5) -> str:
    """One line on the 95% interval of ``mean(a) / mean(b)`` (paired) against a goal ratio:
    met when the whole interval lies below ``goal``, missed when it lies above."""
    n = len(a)
    _, lo, hi = ratio_interval(a, b)
    if math.isnan(lo):
        return f"no interval of the ratio on {n} pair{'' if n == 1 else 's'}"
    verdict = "met" if hi < goal else "missed" if lo > goal else "undecided on these runs"
    return (
        f"95% interval of the ratio (paired bootstrap, {n} pairs): {lo:.3f} to {hi:.3f}, "
        f"i.e. {(1 - hi) * 100:.1f} to {(1 - lo) * 100:.1f}% fewer; goal {verdict}"
    )
