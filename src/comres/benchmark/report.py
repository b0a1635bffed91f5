"""Reports from a results database: tables (Markdown, LaTeX, CSV) and plots (matplotlib, Agg).

Statistics per (planner, task, scale), over every stored episode:

* **steps**: steps to success (coverage threshold reached, or target seen); a run that hit the
  horizon counts at the horizon and is reported as *censored* (so a mean with censored runs is a
  lower bound); mean ± sample std (ddof 1), 95% t confidence interval of the mean, median;
* success rate; censored count;
* improvement over a baseline: ``100 (mean_base - mean) / mean_base`` over the (map, start,
  repeat) triples both ran, with paired tests on those pairs (``scipy.stats.wilcoxon``,
  ``scipy.stats.ttest_rel``);
* search only: the oracle lower bound (:mod:`comres.benchmark.oracle`) as its own row and each
  planner's mean ratio steps / oracle (scenarios with oracle 0 excluded from the ratio);
* coordination seconds per replanning cycle (mean ± std over all cycles).

Table layouts: ``table1`` (planners x {explore, search} x scales, the paper's Table I),
``table2`` (explore, search and coordination seconds, Table II), ``table3`` (Table III: the same
as table1 with one column per task when there is one scale).
"""

from __future__ import annotations

import csv
import math
import warnings
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from comres.benchmark.store import ResultStore

__all__ = ["GroupStats", "summarize", "write_report"]

ORACLE = "oracle (lower bound)"
_SCALE_ORDER = {"small": 0, "medium": 1, "large": 2}


@dataclass
class GroupStats:
    """Statistics of one (experiment, planner, task, scale) group; see the module docstring."""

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


def _describe(x: np.ndarray) -> tuple[float, float, float, float, float]:
    from scipy import stats

    n = len(x)
    mean = float(x.mean())
    std = float(x.std(ddof=1)) if n > 1 else 0.0
    half = 0.0
    if n > 1 and std > 0:
        half = float(stats.t.ppf(0.975, n - 1)) * std / math.sqrt(n)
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
    cycles: dict[tuple[str, str], list[float]] | None = None,
) -> list[GroupStats]:
    """Group statistics of one experiment's episode rows (plus oracle rows for search)."""
    groups: dict[tuple[str, str, str, str], list[dict[str, Any]]] = defaultdict(list)
    for r in episodes:
        groups[(r["experiment"], r["planner"], r["task"], r["scale"])].append(r)
    oracle = {
        (s["experiment"], s["map"], s["start"]): s["oracle_steps"]
        for s in scenarios
        if s.get("oracle_steps") is not None
    }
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
            cyc = np.array(cycles.get((planner, scale), []), dtype=float)
            if len(cyc):
                st.coord_mean = float(cyc.mean())
                st.coord_std = float(cyc.std(ddof=1)) if len(cyc) > 1 else 0.0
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
        out.append(st)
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
            )
        )
    return out


# ------------------------------------------------------------------------------ tables
def _fmt(st: GroupStats | None, digits: int = 2) -> str:
    if st is None:
        return "—"
    s = f"{st.mean:.{digits}f} ± {st.std:.{digits}f}"
    if st.censored:
        s += f" ({st.censored} cens.)"
    return s


def _ordered(values: Sequence[str], order: dict[str, int]) -> list[str]:
    return sorted(set(values), key=lambda v: (order.get(v, 99), v))


def build_table(
    stats: Sequence[GroupStats], layout: str, planners_order: Sequence[str]
) -> tuple[list[str], list[list[str]], list[list[GroupStats | None]]]:
    """Header, text rows and the stats behind each cell for one experiment's table."""
    idx = {(s.planner, s.task, s.scale): s for s in stats}
    scales = _ordered([s.scale for s in stats], _SCALE_ORDER)
    tasks = [t for t in ("explore", "search") if any(s.task == t for s in stats)]
    rows_order = [p for p in planners_order if any(s.planner == p for s in stats)]
    rows_order += sorted({s.planner for s in stats} - set(rows_order) - {ORACLE})
    if any(s.planner == ORACLE for s in stats):
        rows_order.append(ORACLE)
    if layout == "table2":
        header = [
            "Method",
            *[
                f"{t.capitalize()} ({sc})" if len(scales) > 1 else t.capitalize()
                for t in tasks
                for sc in scales
            ],
            "Comp. (s)",
        ]
    else:
        header = [
            "Strategy" if layout == "table1" else "Configuration",
            *[
                f"{t.capitalize()} {sc}"
                if len(scales) > 1 or layout == "table1"
                else t.capitalize()
                for t in tasks
                for sc in scales
            ],
        ]
    text, cells = [], []
    for p in rows_order:
        cs = [idx.get((p, t, sc)) for t in tasks for sc in scales]
        row = [p, *[_fmt(c) for c in cs]]
        if layout == "table2":
            pooled = [c for c in cs if c is not None and c.n_cycles]
            row.append(f"{pooled[0].coord_mean:.3f} ± {pooled[0].coord_std:.3f}" if pooled else "—")
        text.append(row)
        cells.append(cs)
    return header, text, cells


def _markdown(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def _latex_escape(s: str) -> str:
    return (
        s.replace("\\", r"\textbackslash{}")
        .replace("&", r"\&")
        .replace("%", r"\%")
        .replace("_", r"\_")
        .replace("#", r"\#")
        .replace("±", r"$\pm$")
        .replace("—", "--")
    )


def _latex(
    header: Sequence[str],
    rows: Sequence[Sequence[str]],
    cells: Sequence[Sequence[Any]],
    caption: str,
) -> str:
    # Bold the best (lowest) mean of each column, ignoring the oracle row.
    best: dict[int, float] = {}
    for j in range(len(header) - 1):
        vals = [
            c[j].mean
            for i, c in enumerate(cells)
            if j < len(c) and c[j] is not None and rows[i][0] != ORACLE
        ]
        if vals:
            best[j] = min(vals)
    body = []
    for i, r in enumerate(rows):
        out = [_latex_escape(r[0])]
        for j, txt in enumerate(r[1:]):
            c = cells[i][j] if j < len(cells[i]) else None
            t = _latex_escape(txt)
            if c is not None and r[0] != ORACLE and best.get(j) == c.mean:
                t = r"\textbf{" + t + "}"
            out.append(t)
        body.append(" & ".join(out) + r" \\")
    cols = "l" + "c" * (len(header) - 1)
    return "\n".join(
        [
            r"\begin{table}[t]",
            r"\centering",
            rf"\caption{{{_latex_escape(caption)}}}",
            rf"\begin{{tabular}}{{{cols}}}",
            r"\toprule",
            " & ".join(rf"\textbf{{{_latex_escape(h)}}}" for h in header) + r" \\",
            r"\midrule",
            *body,
            r"\bottomrule",
            r"\end{tabular}",
            r"\end{table}",
            "",
        ]
    )


def _write_csv(path: Path, header: Sequence[str], rows: Sequence[Sequence[Any]]) -> None:
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        w.writerows(rows)


def _detail_table(stats: Sequence[GroupStats]) -> tuple[list[str], list[list[str]]]:
    header = [
        "planner",
        "task",
        "scale",
        "n",
        "mean ± std",
        "95% CI",
        "median",
        "success",
        "censored",
        "vs baseline",
        "pairs",
        "p (Wilcoxon)",
        "p (t)",
        "steps / oracle",
    ]
    rows = []
    for s in sorted(
        stats,
        key=lambda s: (s.task, _SCALE_ORDER.get(s.scale, 99), s.planner == ORACLE, s.planner),
    ):
        rows.append(
            [
                s.planner,
                s.task,
                s.scale,
                str(s.n),
                f"{s.mean:.2f} ± {s.std:.2f}",
                f"[{s.ci_low:.1f}, {s.ci_high:.1f}]",
                f"{s.median:.1f}",
                f"{100 * s.success_rate:.0f}%",
                str(s.censored),
                f"{s.improvement_pct:+.1f}%" if not math.isnan(s.improvement_pct) else "—",
                str(s.n_pairs) if s.n_pairs else "—",
                _p(s.p_wilcoxon),
                _p(s.p_ttest),
                f"{s.oracle_ratio:.2f}" if not math.isnan(s.oracle_ratio) else "—",
            ]
        )
    return header, rows


def _p(v: float) -> str:
    return "—" if math.isnan(v) else (f"{v:.2g}" if v >= 1e-4 else "<1e-4")


# ------------------------------------------------------------------------------ driver
def write_report(
    db_or_dir: str | Path,
    out: str | Path,
    *,
    baseline: str | None = None,
    html_page: bool = False,
    plots: bool = True,
) -> list[Path]:
    """Write tables, plots and (optionally) an HTML page for every experiment in a database.

    Returns
    -------
    list of Path
        Every file written; ``out/report.md`` is the index.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    store = ResultStore.open_existing(db_or_dir)
    written: list[Path] = []
    index = ["# comres benchmark report", ""]
    html_parts: list[tuple[str, str, list[Path]]] = []
    try:
        exps = store.experiments()
        if not exps:
            raise ValueError(f"{store.path} holds no experiment")
        for exp in exps:
            name, layout = exp["name"], exp["layout"]
            eps = store.episodes(name, with_result=True)
            if not eps:
                index += [f"## {name}", "", "no episodes stored yet", ""]
                continue
            sc = [{**s, "experiment": name} for s in store.scenarios(name)]
            cfg = exp["config"]
            order = (
                [p if isinstance(p, str) else p["name"] for p in cfg.get("planners", [])]
                if isinstance(cfg.get("planners"), list)
                else []
            )
            base = baseline or exp.get("baseline")
            if base is not None and not any(e["planner"] == base for e in eps):
                if baseline is not None:
                    raise ValueError(
                        f"baseline {baseline!r} has no episodes in {name!r}; "
                        f"planners: {', '.join(sorted({e['planner'] for e in eps}))}"
                    )
                base = None
            cycles: dict[tuple[str, str], list[float]] = defaultdict(list)
            for e in eps:
                cycles[(e["planner"], e["scale"])].extend(
                    (e.get("result") or {}).get("coordination_seconds", [])
                )
            stats = summarize(eps, sc, baseline=base, cycles=cycles)
            header, rows, cells = build_table(stats, layout, order)
            caption = {
                "table1": "Average completion time (timesteps), mean ± std",
                "table2": "Fixed scenario: steps and coordination seconds per cycle",
                "table3": "Ablation of the planner's view: steps, mean ± std",
            }[layout]
            md = _markdown(header, rows)
            (out / f"{name}.md").write_text(md, encoding="utf-8")
            (out / f"{name}.tex").write_text(_latex(header, rows, cells, caption), encoding="utf-8")
            _write_csv(out / f"{name}.csv", header, rows)
            dh, drows = _detail_table(stats)
            _write_csv(
                out / f"{name}_summary.csv",
                [*asdict(stats[0]).keys()],
                [list(asdict(s).values()) for s in stats],
            )
            _write_csv(
                out / f"{name}_episodes.csv",
                [k for k in eps[0] if k != "result"],
                [[v for k, v in e.items() if k != "result"] for e in eps],
            )
            written += [
                out / f"{name}{s}" for s in (".md", ".tex", ".csv", "_summary.csv", "_episodes.csv")
            ]
            figs = []
            if plots:
                from comres.viz.report_plots import plot_benchmark

                drawn = order or sorted({e["planner"] for e in eps})
                figs = plot_benchmark(
                    out,
                    name,
                    eps,
                    [p for p in drawn if any(e["planner"] == p for e in eps)],
                    _ordered([e["scale"] for e in eps], _SCALE_ORDER),
                )
            written += figs
            fails = store.failures(name)
            codes = store.code_versions(name)
            n_cens = sum(e["censored"] for e in eps)
            notes = [
                f"{len(eps)} episodes; {n_cens} censored (horizon reached; counted at the "
                f"horizon, so their means are lower bounds); {len(fails)} failed with an error "
                "(not in the table; rerun with --resume).",
                "± is one sample standard deviation over episodes; the oracle row is the "
                "ground-truth lower bound on search steps (map known in advance).",
                f"Code: {'; '.join(codes) or 'unknown'}"
                + (" (more than one version wrote these rows)" if len(codes) > 1 else "."),
            ]
            if base:
                notes.append(
                    f"Improvements and paired tests against `{base}` over identical "
                    "(map, start, repeat) triples."
                )
            section = [
                f"## {name} ({layout})",
                "",
                caption + ".",
                "",
                md,
                *notes,
                "",
                "### Details",
                "",
                _markdown(dh, drows),
            ]
            html_parts.append((f"{name} ({layout})", "\n".join(section[2:]), figs))
            section += [f"![{f.stem}]({f.name})" for f in figs]
            index += [*section, ""]
    finally:
        store.close()
    (out / "report.md").write_text("\n".join(index) + "\n", encoding="utf-8")
    written.insert(0, out / "report.md")
    if html_page:
        written.append(_write_html(out, html_parts))
    return written


def _write_html(out: Path, parts: Sequence[tuple[str, str, list[Path]]]) -> Path:
    """One self-contained page (:func:`comres.viz.html_report.write_report_page`)."""
    from comres.viz.html_report import write_report_page

    sections = [
        {"title": n, "markdown": md, "images": [f.name for f in figs]} for n, md, figs in parts
    ]
    return write_report_page(out / "report.html", sections, title="comres benchmark report")
