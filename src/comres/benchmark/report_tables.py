"""Table writers of the benchmark report: Markdown, LaTeX and CSV from :class:`GroupStats`."""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from comres.benchmark.report_stats import ORACLE, SCALE_ORDER, GroupStats, pool_moments

__all__ = [
    "FOOTNOTE",
    "MARK",
    "build_table",
    "detail_table",
    "footnote",
    "latex_table",
    "markdown_table",
    "ordered",
    "write_csv",
]


def _num(v: float, digits: int = 2) -> str:
    """``v`` with ``digits`` decimals, or "—" when it is NaN (undefined, e.g. a std of n < 2)."""
    return "—" if math.isnan(v) else f"{v:.{digits}f}"


def _ms(mean_s: float, std_s: float) -> str:
    """Seconds as milliseconds "mean ± std": 2 decimals, more below 1 ms (3 significant)."""
    if math.isnan(mean_s):
        return "—"
    m = 1000.0 * mean_s
    shown = float(f"{m:.3g}")  # the decimals of the rounded value: 0.99969 ms is "1.00"
    digits = 2 if shown <= 0 else min(6, max(2, 2 - math.floor(math.log10(shown))))
    return f"{m:.{digits}f} ± {_num(1000.0 * std_s, digits)}"


#: Marks a cell of fewer episodes than others of its task and scale, or with failed episodes.
MARK = "†"
FOOTNOTE = (
    f"{MARK} Incomplete cell: n = k of N, where N is the number of episodes the experiment "
    "defines for the cell (without its configuration: the most, stored plus failed, of any "
    "planner at this task and scale). The statistics are over the k episodes that ran; if the "
    "missing or failed ones are the hardest, the mean is too low."
)


def _fmt(st: GroupStats | None, digits: int = 2) -> str:
    if st is None:
        return "—"
    s = f"{_num(st.mean, digits)} ± {_num(st.std, digits)}" if st.n else "—"
    notes = []
    if st.incomplete:
        s += MARK
        failed = f", {st.n_failed} failed" if st.n_failed else ""
        notes.append(f"n = {st.n} of {st.n_max}{failed}")
    if st.censored:
        notes.append(f"{st.censored} cens.")
    return s + (f" ({'; '.join(notes)})" if notes else "")


def footnote(cells: Sequence[Sequence[GroupStats | None]]) -> str | None:
    """The table's footnote (:data:`FOOTNOTE`) when a cell is incomplete, else None."""
    return FOOTNOTE if any(c is not None and c.incomplete for row in cells for c in row) else None


def ordered(values: Sequence[str], order: dict[str, int]) -> list[str]:
    """Distinct values, those named in ``order`` first (by rank), the rest alphabetically."""
    return sorted(set(values), key=lambda v: (order.get(v, 99), v))


def build_table(
    stats: Sequence[GroupStats], layout: str, planners_order: Sequence[str]
) -> tuple[list[str], list[list[str]], list[list[GroupStats | None]]]:
    """Header, text rows and the stats behind each cell for one experiment's table."""
    idx = {(s.planner, s.task, s.scale): s for s in stats}
    scales = ordered([s.scale for s in stats], SCALE_ORDER)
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
            *([f"Comp. {sc} (ms)" for sc in scales] if len(scales) > 1 else ["Comp. (ms)"]),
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
        if layout == "table2":  # per scale, every cycle of the planner's tasks pooled
            for sc in scales:
                at = [idx.get((p, t, sc)) for t in tasks]
                m, sd, n = pool_moments(
                    (c.coord_mean, c.coord_std, c.n_cycles) for c in at if c and c.n_cycles
                )
                row.append(_ms(m, sd) if n else "—")
        text.append(row)
        cells.append(cs)
    return header, text, cells


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """A GitHub-flavoured Markdown table."""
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
        .replace(MARK, r"$^\dagger$")
    )


def latex_table(
    header: Sequence[str],
    rows: Sequence[Sequence[str]],
    cells: Sequence[Sequence[Any]],
    caption: str,
    note: str | None = None,
) -> str:
    """A LaTeX ``table`` (booktabs) of a layout table; the best mean per column in bold.

    Incomplete cells (:attr:`GroupStats.incomplete`) are never bold; ``note`` is printed
    under the table.
    """
    # Bold the best (lowest) mean of each column, ignoring the oracle row.
    best: dict[int, float] = {}
    for j in range(len(header) - 1):
        vals = [
            c[j].mean
            for i, c in enumerate(cells)
            if j < len(c)
            and c[j] is not None
            and rows[i][0] != ORACLE
            and not c[j].incomplete
            and not math.isnan(c[j].mean)
        ]
        if vals:
            best[j] = min(vals)
    body = []
    for i, r in enumerate(rows):
        out = [_latex_escape(r[0])]
        for j, txt in enumerate(r[1:]):
            c = cells[i][j] if j < len(cells[i]) else None
            t = _latex_escape(txt)
            # a censored mean is a lower bound: it is never shown as the best
            best_here = best.get(j) == c.mean if c is not None else False
            if (
                c is not None
                and r[0] != ORACLE
                and not c.incomplete
                and best_here
                and not c.censored
            ):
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
            *([r"\par\smallskip{\footnotesize " + _latex_escape(note) + "}"] if note else []),
            r"\end{table}",
            "",
        ]
    )


def write_csv(path: Path, header: Sequence[str], rows: Sequence[Sequence[Any]]) -> None:
    """Write a header and rows as UTF-8 CSV."""
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        w.writerows(rows)


def detail_table(stats: Sequence[GroupStats]) -> tuple[list[str], list[list[str]]]:
    """Header and rows of the details table: every statistic of every group."""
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
        "coord. (ms)",
    ]
    rows = []
    for s in sorted(
        stats,
        key=lambda s: (s.task, SCALE_ORDER.get(s.scale, 99), s.planner == ORACLE, s.planner),
    ):
        rows.append(
            [
                s.planner,
                s.task,
                s.scale,
                _n(s),
                f"{_num(s.mean)} ± {_num(s.std)}",
                "—" if math.isnan(s.ci_low) else f"[{s.ci_low:.1f}, {s.ci_high:.1f}]",
                _num(s.median, 1),
                "—" if math.isnan(s.success_rate) else f"{100 * s.success_rate:.0f}%",
                str(s.censored),
                f"{s.improvement_pct:+.1f}%" if not math.isnan(s.improvement_pct) else "—",
                str(s.n_pairs) if s.n_pairs else "—",
                _p(s.p_wilcoxon),
                _p(s.p_ttest),
                f"{s.oracle_ratio:.2f}" if not math.isnan(s.oracle_ratio) else "—",
                _ms(s.coord_mean, s.coord_std) if s.n_cycles else "—",
            ]
        )
    return header, rows


def _n(s: GroupStats) -> str:
    if not s.incomplete:
        return str(s.n)
    return f"{s.n} of {s.n_max}{MARK}" + (f" ({s.n_failed} failed)" if s.n_failed else "")


def _p(v: float) -> str:
    return "—" if math.isnan(v) else (f"{v:.2g}" if v >= 1e-4 else "<1e-4")
