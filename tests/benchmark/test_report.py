"""Benchmark report: statistics, failed episodes, coordination seconds, table text and plots."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from comres.benchmark.report import ORACLE, build_table, summarize
from comres.benchmark.report_tables import detail_table


def _row(planner: str, task: str, start: int, steps: int, scale: str = "medium") -> dict:
    return {
        "experiment": "x",
        "planner": planner,
        "task": task,
        "scale": scale,
        "map": "m",
        "start": start,
        "repeat": 0,
        "steps": steps,
        "success": 1,
        "censored": 0,
    }


def _scn(n: int, scale: str = "medium", oracle: int = 40) -> list[dict[str, Any]]:
    return [
        {"experiment": "x", "map": "m", "start": i, "scale": scale, "oracle_steps": oracle}
        for i in range(n)
    ]


# ------------------------------------------------------------------- n < 2: no spread
def test_a_single_episode_has_no_std_and_no_interval() -> None:
    stats = summarize([_row("a", "search", 0, 46)], _scn(1))
    by = {s.planner: s for s in stats}
    for s in (by["a"], by[ORACLE]):
        assert s.n == 1 and math.isnan(s.std)
        assert math.isnan(s.ci_low) and math.isnan(s.ci_high)
    _, rows, _ = build_table(stats, "table1", ["a"])
    assert rows[0][1] == "46.00 ± —" and rows[1][1] == "40.00 ± —"
    _, drows = detail_table(stats)
    assert all(r[4].endswith("± —") and r[5] == "—" for r in drows)


def test_two_equal_episodes_keep_a_zero_std() -> None:
    stats = summarize([_row("a", "explore", 0, 50), _row("a", "explore", 1, 50)])
    assert stats[0].std == 0.0 and stats[0].ci_low == stats[0].ci_high == 50.0
    _, rows, _ = build_table(stats, "table1", ["a"])
    assert rows[0][1] == "50.00 ± 0.00"


def test_coverage_band_is_the_sample_std(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.axes import Axes

    from comres.viz.report_plots import plot_benchmark

    bands: list[tuple[np.ndarray, np.ndarray]] = []
    orig = Axes.fill_between

    def spy(self: Axes, x: Any, y1: Any, y2: Any = 0, **kw: Any) -> Any:
        bands.append((np.asarray(y1), np.asarray(y2)))
        return orig(self, x, y1, y2, **kw)

    monkeypatch.setattr(Axes, "fill_between", spy)
    curves = [[0.1, 0.3, 0.5], [0.2, 0.5, 0.6], [0.3, 0.4, 0.9]]
    eps = [
        {**_row("a", "explore", i, 3), "result": {"coverage_curve": c}}
        for i, c in enumerate(curves)
    ]
    eps.append({**_row("b", "explore", 0, 3), "result": {"coverage_curve": [0.2, 0.4]}})
    plot_benchmark(tmp_path, "x", eps, ["a", "b"], ["medium"])
    assert len(bands) == 1  # one curve: no band
    grid = np.array(curves)
    m, s = grid.mean(axis=0), grid.std(axis=0, ddof=1)
    np.testing.assert_allclose(bands[0][0], np.clip(m - s, 0, 1))
    np.testing.assert_allclose(bands[0][1], np.clip(m + s, 0, 1))
