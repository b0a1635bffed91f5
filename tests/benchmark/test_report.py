"""Benchmark report: statistics, failed episodes, coordination seconds, table text and plots."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from comres.benchmark.report import ORACLE, build_table, summarize
from comres.benchmark.report_stats import expected_episodes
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


# ------------------------------------------------------------- coordination seconds
def _store(tmp_path: Path, layout: str, planners: list[str], scales: list[str], n: int) -> Any:
    """A results database with one experiment ``x``: ``n`` scenarios per scale, no episode."""
    from comres.benchmark.store import ResultStore

    st = ResultStore(tmp_path / "db" / "results.sqlite")
    st.register_experiment("x", {"planners": planners}, "h", layout, None, resume=False)
    st.save_scenarios(
        "x",
        [
            {
                "map": f"m-{sc}",
                "start": i,
                "scale": sc,
                "seed": i,
                "n_robots": 2,
                "horizon": 500,
                "starts": [[0, 0]],
                "headings": [0.0],
                "target": [5, 5],
                "oracle_steps": 20 + i,
            }
            for sc in scales
            for i in range(n)
        ],
    )
    return st


def _add(st: Any, planner: str, task: str, scale: str, start: int, steps: int, **res: Any) -> None:
    st.add_episode(
        {
            **_row(planner, task, start, steps, scale),
            "map": f"m-{scale}",
            "planner_name": planner,
            "seed": start,
            "n_robots": 2,
            "horizon": 500,
            "result": res or None,
        }
    )


def _summary(path: Path) -> dict[tuple[str, str, str], dict[str, str]]:
    import csv

    with path.open(encoding="utf-8") as fh:
        return {(r["planner"], r["task"], r["scale"]): r for r in csv.DictReader(fh)}


def test_coordination_seconds_are_kept_apart_per_task(tmp_path: Path) -> None:
    from comres.benchmark.report import write_report

    st = _store(tmp_path, "table2", ["a"], ["medium"], 2)
    for i in range(2):
        _add(st, "a", "explore", "medium", i, 100, coordination_seconds=[0.010, 0.030])
        _add(st, "a", "search", "medium", i, 50, coordination_seconds=[0.002])
    st.close()
    write_report(tmp_path / "db", tmp_path / "r", plots=False)
    rows = _summary(tmp_path / "r" / "x_summary.csv")
    assert float(rows[("a", "explore", "medium")]["coord_mean"]) == pytest.approx(0.020)
    assert rows[("a", "explore", "medium")]["n_cycles"] == "4"
    assert float(rows[("a", "search", "medium")]["coord_mean"]) == pytest.approx(0.002)
    assert rows[("a", "search", "medium")]["n_cycles"] == "2"
    assert float(rows[("a", "search", "medium")]["coord_std"]) == 0.0
    report = (tmp_path / "r" / "report.md").read_text(encoding="utf-8")
    assert "| a | explore | medium |" in report and "| 20.00 ± 11.55 |" in report
    assert "| 2.00 ± 0.00 |" in report
    # Table II pools both tasks' cycles: [10, 30, 10, 30, 2, 2] ms.
    pooled = np.array([10, 30, 10, 30, 2, 2], dtype=float)
    md = (tmp_path / "r" / "x.md").read_text(encoding="utf-8")
    assert f"| {pooled.mean():.2f} ± {pooled.std(ddof=1):.2f} |" in md


def test_table2_has_one_computation_column_per_scale() -> None:
    eps = [
        _row("a", t, i, 100 + i, sc)
        for t in ("explore", "search")
        for sc in ("small", "large")
        for i in range(2)
    ]
    cycles = {
        ("a", "explore", "small"): [0.0001, 0.0003],
        ("a", "search", "small"): [0.0002],
        ("a", "explore", "large"): [0.5, 0.7],
    }
    stats = summarize(eps, cycles=cycles)
    header, rows, _ = build_table(stats, "table2", ["a"])
    assert header[-2:] == ["Comp. small (ms)", "Comp. large (ms)"]
    # sub-millisecond: three significant digits, not 0.000 ± 0.000
    assert rows[0][-2] == "0.200 ± 0.100"
    assert rows[0][-1] == "600.00 ± 141.42"
    one = {
        s.task: s
        for s in summarize(eps, cycles={("a", "search", "small"): [0.1]})
        if s.scale == "small"
    }
    assert one["search"].n_cycles == 1 and math.isnan(one["search"].coord_std)
    assert one["explore"].n_cycles == 0
    small = [e for e in eps if e["scale"] == "small"]
    stats = summarize(small, cycles={("a", "explore", "small"): [0.1]})
    header, rows, _ = build_table(stats, "table2", ["a"])
    assert header[-1] == "Comp. (ms)" and rows[0][-1] == "100.00 ± —"


# ------------------------------------------------------------------ failed episodes
def test_failures_are_one_row_per_episode_with_the_latest_error(tmp_path: Path) -> None:
    st = _store(tmp_path, "table1", ["a"], ["medium"], 3)
    key = ("x", "a", "search", "m-medium", 0, 0)
    for i in range(3):  # a first run and two --resume retries, failing each time
        st.add_failure(key, f"error {i}", "tb")
    st.add_failure(("x", "a", "search", "m-medium", 1, 0), "flaky", None)
    _add(st, "a", "search", "medium", 1, 50)  # ... which succeeded on the retry
    st.add_failure(("x", "a", "explore", "m-medium", 2, 0), "once", None)
    fails = st.failures("x")
    st.close()
    assert [(f["task"], f["start"], f["error"], f["attempts"]) for f in fails] == [
        ("explore", 2, "once", 1),
        ("search", 0, "error 2", 3),
    ]


def _fail(planner: str, task: str, start: int) -> dict[str, Any]:
    return {
        "experiment": "x",
        "planner": planner,
        "task": task,
        "map": "m",
        "start": start,
        "repeat": 0,
        "error": "boom",
    }


def test_a_cell_with_failed_episodes_says_so() -> None:
    # "b" raised on its two longest search episodes: its mean alone would look best.
    eps = [_row("a", "search", i, s) for i, s in enumerate((60, 70, 80, 200))]
    eps += [_row("b", "search", i, s) for i, s in enumerate((50, 55))]
    eps += [_row(p, "explore", i, 100 + i) for p in ("a", "b") for i in range(4)]
    fails = [_fail("b", "search", 2), _fail("b", "search", 3), _fail("b", "search", 3)]
    stats = summarize(eps, _scn(4), baseline="a", failures=fails)
    by = {(s.planner, s.task): s for s in stats}
    b = by[("b", "search")]
    assert (b.n, b.n_failed, b.n_max) == (2, 2, 4) and b.incomplete
    assert (by[("a", "search")].n_failed, by[("a", "search")].n_max) == (0, 4)
    assert not by[("a", "search")].incomplete and not by[("b", "explore")].incomplete
    assert not by[(ORACLE, "search")].incomplete
    # Paired comparison and oracle ratio: only the scenarios both sides have.
    assert b.n_pairs == 2
    assert b.improvement_pct == pytest.approx(100 * (65 - 52.5) / 65)
    assert b.oracle_ratio == pytest.approx((50 / 40 + 55 / 40) / 2)
    header, rows, cells = build_table(stats, "table1", ["a", "b"])
    assert rows[1][2] == "52.50 ± 3.54† (n = 2 of 4, 2 failed)"
    assert rows[0][2] == f"102.50 ± {np.std([60, 70, 80, 200], ddof=1):.2f}"
    assert rows[1][1] == "101.50 ± 1.29"
    from comres.benchmark.report_tables import footnote, latex_table

    assert footnote(cells) is not None and footnote(cells[:1]) is None
    tex = latex_table(header, rows, cells, "c", note=footnote(cells))
    assert r"52.50 $\pm$ 3.54$^\dagger$ (n = 2 of 4, 2 failed)" in tex
    assert r"\textbf{52.50" not in tex and r"\textbf{102.50" in tex  # never bold an incomplete cell
    _, drows = detail_table(stats)
    assert [r[3] for r in drows if r[0] == "b" and r[1] == "search"] == ["2 of 4† (2 failed)"]


def test_a_cell_with_fewer_episodes_says_so_and_one_with_only_failures_shows() -> None:
    eps = [_row("a", "explore", i, 100 + i) for i in range(3)]
    eps += [_row("b", "explore", i, 100 + i) for i in range(2)]  # run interrupted, no failure
    stats = summarize(eps, failures=[_fail("c", "explore", i) for i in range(3)])
    _, rows, _ = build_table(stats, "table1", ["a", "b", "c"])
    assert rows[0][1] == "101.00 ± 1.00"
    assert rows[1][1] == "100.50 ± 0.71† (n = 2 of 3)"
    assert rows[2][1] == "—† (n = 0 of 3, 3 failed)"
    _, drows = detail_table(stats)
    assert [r[3:8] for r in drows if r[0] == "c"] == [
        ["0 of 3† (3 failed)", "— ± —", "—", "—", "—"]
    ]


def test_the_experiments_own_count_is_n_and_an_empty_cell_of_a_planner_that_ran_shows() -> None:
    """A run stopped early: every planner has the same 2 of 4 episodes, one planner none at
    small; the counts come from the configuration, not from the most any planner has."""
    cfg = {
        "tasks": [{"kind": "explore"}],
        "planners": [{"name": "a"}, {"name": "b", "tasks": ["explore"]}, {"name": "c"}],
        "scenarios": {"repeats": 2},
    }
    scn = _scn(2) + [{**x, "start": x["start"] + 2, "scale": "small"} for x in _scn(1)]
    expected = expected_episodes(cfg, scn)
    assert expected[("a", "explore", "medium")] == 4 and expected[("b", "explore", "small")] == 2
    eps = [_row(p, "explore", i, 100 + i) for p in "ab" for i in range(2)]
    eps.append(_row("a", "explore", 2, 90, scale="small"))
    stats = summarize(eps, scn, expected=expected)
    _, rows, _ = build_table(stats, "table1", ["a", "b", "c"])
    assert [r[0] for r in rows] == ["a", "b"]  # c never ran: not listed as if it had
    assert rows[0][1:] == ["90.00 ± —† (n = 1 of 2)", "100.50 ± 0.71† (n = 2 of 4)"]
    assert rows[1][1] == "—† (n = 0 of 2)"  # b ran elsewhere, nothing at small yet


def test_a_censored_mean_is_never_bold_and_small_times_keep_three_digits() -> None:
    from comres.benchmark.report_tables import _ms, latex_table

    eps = [_row("a", "explore", i, 138) for i in range(2)]
    eps += [{**_row("b", "explore", i, 140), "success": 0, "censored": 1} for i in range(2)]
    eps += [{**_row("c", "explore", i, 130), "success": 0, "censored": 1} for i in range(2)]
    stats = summarize(eps)
    header, rows, cells = build_table(stats, "table1", ["a", "b", "c"])
    tex = latex_table(header, rows, cells, "t", None)
    assert r"\textbf{138" not in tex and r"\textbf{130" not in tex  # c's 130 is a lower bound
    only_a = [e for e in eps if e["planner"] != "c"]
    h2, r2, c2 = build_table(summarize(only_a), "table1", ["a", "b"])
    assert r"\textbf{138.00" in latex_table(h2, r2, c2, "t", None)
    assert _ms(0.00099969, 0.00042) == "1.00 ± 0.42" and _ms(0.0123456, 0.001) == "12.35 ± 1.00"


def test_report_marks_failed_cells_and_counts_each_episode_once(tmp_path: Path) -> None:
    import csv

    from comres.benchmark.report import write_report

    st = _store(tmp_path, "table1", ["a", "b"], ["medium"], 3)
    for i in range(3):
        _add(st, "a", "explore", "medium", i, 100 + 10 * i)
    _add(st, "b", "explore", "medium", 0, 90)
    for _ in range(3):  # two episodes of b, each tried three times (two --resume retries)
        for i in (1, 2):
            st.add_failure(("x", "b", "explore", "m-medium", i, 0), f"RuntimeError: {i}", None)
    st.close()
    write_report(tmp_path / "db", tmp_path / "r", plots=False)
    r = tmp_path / "r"
    md = (r / "x.md").read_text(encoding="utf-8")
    assert "| b | 90.00 ± —† (n = 1 of 3, 2 failed) |" in md and "\n† " in md
    assert "| a | 110.00 ± 10.00 |" in md
    report = (r / "report.md").read_text(encoding="utf-8")
    assert "2 failed with an error" in report and "6 failed" not in report
    assert "b / explore / medium: 2 failed (6 attempts); latest error: RuntimeError: 2" in report
    assert "$^\\dagger$" in (r / "x.tex").read_text(encoding="utf-8")
    with (r / "x.csv").open(encoding="utf-8") as fh:
        assert "90.00 ± —† (n = 1 of 3, 2 failed)" in [c for row in csv.reader(fh) for c in row]
    rows = _summary(r / "x_summary.csv")
    assert (
        rows[("b", "explore", "medium")]["n"],
        rows[("b", "explore", "medium")]["n_failed"],
    ) == (
        "1",
        "2",
    )
    assert rows[("a", "explore", "medium")]["n_failed"] == "0"
