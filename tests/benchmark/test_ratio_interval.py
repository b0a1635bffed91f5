"""The paired bootstrap interval of a ratio of means (bench_offline's goal-3 line)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from comres.benchmark.report_stats import ratio_interval, ratio_interval_text


def _pairs(rng: np.random.Generator, n: int = 30) -> tuple[np.ndarray, np.ndarray]:
    """Search steps without a prior (lognormal, like the benchmark's) and with it: about half,
    strongly correlated within a pair (the same building, start and target)."""
    without = rng.lognormal(np.log(140.0), 0.3, n)
    with_prior = 0.5 * without * rng.lognormal(0.0, 0.1, n)
    return with_prior, without


def test_the_ratio_is_the_ratio_of_means_and_the_interval_brackets_it() -> None:
    a, b = _pairs(np.random.default_rng(1))
    ratio, lo, hi = ratio_interval(a, b, rng=3)
    assert ratio == pytest.approx(a.mean() / b.mean())
    assert lo < ratio < hi
    assert ratio_interval(a, b, rng=3) == (ratio, lo, hi)  # the same seed, the same interval


def test_the_interval_covers_the_true_ratio_about_as_often_as_it_claims() -> None:
    rng = np.random.default_rng(7)
    true = 0.5 * math.exp(0.1**2 / 2)  # E[with] / E[without] of _pairs
    hits = 0
    trials = 120
    for k in range(trials):
        a, b = _pairs(rng)
        _, lo, hi = ratio_interval(a, b, rng=k, resamples=999)
        hits += lo <= true <= hi
    assert 0.85 <= hits / trials <= 1.0


def test_pairing_narrows_the_interval() -> None:
    a, b = _pairs(np.random.default_rng(2))
    _, lo, hi = ratio_interval(a, b)
    shuffled = np.random.default_rng(0).permutation(b)
    _, lo_u, hi_u = ratio_interval(a, shuffled)
    assert (hi - lo) < 0.5 * (hi_u - lo_u)


def test_too_few_or_identical_pairs_give_no_interval() -> None:
    assert math.isnan(ratio_interval([1.0, 2.0], [2.0, 4.0])[1])
    ratio, lo, hi = ratio_interval([3.0] * 5, [6.0] * 5)
    assert ratio == 0.5 and math.isnan(lo) and math.isnan(hi)


@pytest.mark.parametrize(
    ("a", "b", "kwargs", "match"),
    [
        ([1.0, 2.0], [1.0], {}, "equal 1-D shapes"),
        ([1.0, 2.0, 3.0], [1.0, 2.0, 3.0], {"level": 1.5}, "level"),
        ([], [], {}, "at least one pair"),
        ([1.0, 2.0], [0.0, 0.0], {}, "non-zero mean"),
    ],
)
def test_bad_input_names_the_problem(a: list, b: list, kwargs: dict, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        ratio_interval(a, b, **kwargs)


def test_the_text_says_met_missed_or_undecided() -> None:
    a, b = _pairs(np.random.default_rng(1))
    assert ratio_interval_text(a, b, goal=0.9).endswith("goal met")
    assert ratio_interval_text(a, b, goal=0.2).endswith("goal missed")
    _, lo, hi = ratio_interval(a, b)
    assert ratio_interval_text(a, b, goal=(lo + hi) / 2).endswith("undecided on these runs")
    assert ratio_interval_text([1.0], [2.0]) == "no interval of the ratio on 1 pair"
