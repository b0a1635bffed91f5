"""Benchmark figures (matplotlib, Agg backend): coverage curves and step distributions, as
written by :func:`comres.benchmark.report.write_report`."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["plot_benchmark"]


def plot_benchmark(
    out: Path,
    exp: str,
    eps: Sequence[dict[str, Any]],
    planners: Sequence[str],
    scales: Sequence[str],
) -> list[Path]:
    """Coverage curves (mean ± sample std per planner) and step box plots per task and scale.

    Parameters
    ----------
    out : Path
        Directory the PNG files are written to (``{exp}_coverage_{task}.png``,
        ``{exp}_steps_{task}.png``).
    exp : str
        Experiment name, the files' prefix.
    eps : sequence of dict
        Stored episodes (``planner``, ``task``, ``scale``, ``steps``, ``result``).
    planners, scales : sequence of str
        Drawing order.

    Returns
    -------
    list of Path
        The files written.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []
    for task in ("explore", "search"):
        teps = [e for e in eps if e["task"] == task]
        if not teps:
            continue
        fig, axes = plt.subplots(1, len(scales), figsize=(5 * len(scales), 3.6), squeeze=False)
        for ax, sc in zip(axes[0], scales, strict=True):
            for p in planners:
                curves = [
                    e["result"]["coverage_curve"]
                    for e in teps
                    if e["planner"] == p and e["scale"] == sc and e.get("result")
                ]
                curves = [c for c in curves if c]
                if not curves:
                    continue
                n = max(len(c) for c in curves)
                grid = np.array([np.pad(c, (0, n - len(c)), mode="edge") for c in curves])
                m, x = grid.mean(axis=0), np.arange(n)
                ax.plot(x, m, label=p, lw=1.4)
                if len(curves) > 1:  # sample std (ddof 1), as in the tables; none for one curve
                    s = grid.std(axis=0, ddof=1)
                    ax.fill_between(x, np.clip(m - s, 0, 1), np.clip(m + s, 0, 1), alpha=0.2)
            ax.set_title(f"{task}, {sc}")
            ax.set_xlabel("step")
            ax.set_ylabel("coverage (observable cells known)")
            ax.set_ylim(0, 1.02)
            ax.grid(alpha=0.3)
        axes[0][-1].legend(fontsize=7, loc="lower right")
        fig.tight_layout()
        f = out / f"{exp}_coverage_{task}.png"
        fig.savefig(f, dpi=110)
        plt.close(fig)
        files.append(f)
        fig, axes = plt.subplots(1, len(scales), figsize=(5 * len(scales), 3.6), squeeze=False)
        for ax, sc in zip(axes[0], scales, strict=True):
            data = [
                [e["steps"] for e in teps if e["planner"] == p and e["scale"] == sc]
                for p in planners
            ]
            keep = [(p, d) for p, d in zip(planners, data, strict=True) if d]
            if keep:
                ax.boxplot([d for _, d in keep], showmeans=True)
                ax.set_xticks(
                    range(1, len(keep) + 1),
                    [p for p, _ in keep],
                    rotation=30,
                    ha="right",
                    fontsize=7,
                )
            ax.set_title(f"{task} steps, {sc}")
            ax.set_ylabel("steps")
            ax.grid(alpha=0.3, axis="y")
        fig.tight_layout()
        f = out / f"{exp}_steps_{task}.png"
        fig.savefig(f, dpi=110)
        plt.close(fig)
        files.append(f)
    return files
