"""Reports from a results database: tables (Markdown, LaTeX, CSV) and plots (matplotlib, Agg).

Statistics per (planner, task, scale), over every stored episode:

* **steps**: steps to success (coverage threshold reached, or target seen); a run that hit the
  horizon counts at the horizon and is reported as *censored* (so a mean with censored runs is a
  lower bound); mean ± sample std (ddof 1), 95% t confidence interval of the mean, median;
  std and interval are undefined (NaN, printed "—") when n < 2;
* n, the episodes still failing with an error (latest attempt per episode) and N, the most
  episodes (stored plus failed) of any planner at the same task and scale; a cell with n < N
  or failures is marked † with "n = k of N, j failed";
* success rate; censored count;
* improvement over a baseline: ``100 (mean_base - mean) / mean_base`` over the (map, start,
  repeat) triples both ran, with paired tests on those pairs (``scipy.stats.wilcoxon``,
  ``scipy.stats.ttest_rel``);
* search only: the oracle lower bound (:mod:`comres.benchmark.oracle`) as its own row and each
  planner's mean ratio steps / oracle (scenarios with oracle 0 excluded from the ratio);
* coordination seconds per replanning cycle (mean ± std over the group's cycles); Table II
  pools a planner's tasks per scale and prints milliseconds.

Table layouts: ``table1`` (planners x {explore, search} x scales, the paper's Table I),
``table2`` (explore, search and coordination seconds, Table II), ``table3`` (Table III: the same
as table1 with one column per task when there is one scale).

The statistics live in :mod:`comres.benchmark.report_stats`, the table writers in
:mod:`comres.benchmark.report_tables`; this module reads the database and writes the files.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

from comres.benchmark.report_stats import (
    ORACLE,
    SCALE_ORDER,
    GroupStats,
    coordination_cycles,
    expected_episodes,
    summarize,
)
from comres.benchmark.report_tables import (
    MARK,
    build_table,
    detail_table,
    footnote,
    latex_table,
    markdown_table,
    ordered,
    write_csv,
)
from comres.benchmark.store import ResultStore

__all__ = ["ORACLE", "GroupStats", "build_table", "summarize", "write_report"]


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
    store = ResultStore.open_existing(db_or_dir)  # first: a bad database leaves no folder
    written: list[Path] = []
    index = ["# comres benchmark report", ""]
    html_parts: list[tuple[str, str, list[Path]]] = []
    created = not out.exists()
    try:
        out.mkdir(parents=True, exist_ok=True)
        exps = store.experiments()
        if not exps:
            raise ValueError(f"{store.path} holds no experiment")
        for exp in exps:
            name, layout = exp["name"], exp["layout"]
            eps = store.episodes(name, with_result=True)
            if not eps:
                n_failed = len(store.failures(name))
                failed = f"; {n_failed} failed with an error" if n_failed else ""
                index += [f"## {name}", "", f"no episodes stored yet{failed}", ""]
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
            fails = store.failures(name)
            expected = expected_episodes(cfg, sc)
            stats = summarize(
                eps,
                sc,
                baseline=base,
                cycles=coordination_cycles(eps),
                failures=fails,
                expected=expected,
            )
            header, rows, cells = build_table(stats, layout, order)
            caption = {
                "table1": "Average completion time (timesteps), mean ± std",
                "table2": "Fixed scenario: steps and coordination milliseconds per cycle",
                "table3": "Ablation of the planner's view: steps, mean ± std",
            }[layout]
            note = footnote(cells)
            md = markdown_table(header, rows) + (f"\n{note}\n" if note else "")
            (out / f"{name}.md").write_text(md, encoding="utf-8")
            (out / f"{name}.tex").write_text(
                latex_table(header, rows, cells, caption, note), encoding="utf-8"
            )
            write_csv(out / f"{name}.csv", header, rows)
            dh, drows = detail_table(stats)
            write_csv(
                out / f"{name}_summary.csv",
                [*asdict(stats[0]).keys()],
                [list(asdict(s).values()) for s in stats],
            )
            write_csv(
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
                    ordered([e["scale"] for e in eps], SCALE_ORDER),
                )
            written += figs
            codes = store.code_versions(name)
            n_cens = sum(e["censored"] for e in eps)
            notes = [
                f"{len(eps)} episodes; {n_cens} censored (horizon reached; counted at the "
                f"horizon, so their means are lower bounds); {len(fails)} failed with an error "
                + (
                    f"(not in the means, their cells are marked {MARK}; rerun with --resume)."
                    if fails
                    else "(not in the table; rerun with --resume)."
                ),
                "± is one sample standard deviation over episodes"
                + (" (— where n < 2: undefined)" if any(s.n < 2 for s in stats) else "")
                + "; the oracle row is the ground-truth lower bound on search steps (map known "
                "in advance).",
                f"Code: {'; '.join(codes) or 'unknown'}"
                + (" (more than one version wrote these rows)" if len(codes) > 1 else "."),
            ]
            ran = {e["planner"] for e in eps} | {f["planner"] for f in fails}
            planned = sum(n for (p, _, _), n in expected.items() if p in ran)
            missing = planned - len(eps) - sum(s.n_failed for s in stats)
            if missing > 0:
                notes.append(
                    f"{missing} of the {planned} episodes the experiment defines for these "
                    f"planners are not stored yet (their cells are marked {MARK}; rerun with "
                    "--resume)."
                )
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
                *(["", *_failure_lines(fails, sc)] if fails else []),
                "",
                "### Details",
                "",
                markdown_table(dh, drows),
            ]
            html_parts.append((f"{name} ({layout})", "\n".join(section[2:]), figs))
            section += [f"![{f.stem}]({f.name})" for f in figs]
            index += [*section, ""]
    except BaseException:
        if created and out.is_dir() and not any(out.iterdir()):
            out.rmdir()  # a report refused (a bad --baseline) leaves no empty folder behind
        raise
    finally:
        store.close()
    (out / "report.md").write_text("\n".join(index) + "\n", encoding="utf-8")
    written.insert(0, out / "report.md")
    if html_page:
        written.append(_write_html(out, html_parts))
    return written


def _failure_lines(
    fails: Sequence[dict[str, Any]], scenarios: Sequence[dict[str, Any]]
) -> list[str]:
    """One Markdown list item per (planner, task, scale) with failed episodes."""
    scale = {(s["map"], s["start"]): s["scale"] for s in scenarios}
    cells: dict[tuple[str, str, str], list[dict[str, Any]]] = defaultdict(list)
    for f in fails:
        cells[(f["planner"], f["task"], scale.get((f["map"], f["start"]), "?"))].append(f)
    lines = []
    for (planner, task, sc), fs in sorted(cells.items()):
        last = max(fs, key=lambda f: f["created"])
        error = (last["error"].strip().splitlines() or [""])[0][:200]
        attempts = sum(f.get("attempts", 1) for f in fs)
        lines.append(
            f"- {planner} / {task} / {sc}: {len(fs)} failed ({attempts} attempts); "
            f"latest error: {error}"
        )
    return lines


def _write_html(out: Path, parts: Sequence[tuple[str, str, list[Path]]]) -> Path:
    """One self-contained page (:func:`comres.viz.html_report.write_report_page`)."""
    from comres.viz.html_report import write_report_page

    sections = [
        {"title": n, "markdown": md, "images": [f.name for f in figs]} for n, md, figs in parts
    ]
    return write_report_page(out / "report.html", sections, title="comres benchmark report")
