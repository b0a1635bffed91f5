"""Built-in experiment protocols: ``paper``, ``fixed``, ``ablation`` and ``quick``.

``paper``
    Table I: 10 generated maps per scale x 10 start/target configurations, small / medium /
    large (2 / 4 / 6 robots), explore (coverage 0.95) and search with the paper's prior, targets
    drawn in the prior's region; every offline planner (those not installed are skipped).
``fixed``
    Table II: one medium map, one start configuration and target, each planner repeated 10
    times (repeats differ only by planner randomness); coordination seconds per cycle reported.
``ablation``
    Table III: the comres planner with the view presets vision, vision+skeleton,
    vision+skeleton+prior and full over the 10 x 10 medium scenarios, both tasks.
``quick``
    Tiny (one small map, two start configurations, short horizon), every registered planner,
    both tasks: for CI and smoke tests.

``comres bench NAME --dump-config`` prints a protocol as YAML to copy and edit.
"""

from __future__ import annotations

from typing import Any

from comres.benchmark.config import ExperimentConfig, parse_experiment
from comres.reasoning.prior import (
    PAPER_PRIOR,  # the paper's search prior (Sec. "Exploration and Search")
)

__all__ = ["PAPER_PRIOR", "PROTOCOLS", "builtin_protocol", "protocol_dict"]

#: Planners that run without a network, in the order of the tables.
OFFLINE_PLANNERS = ("comres", "racer", "aep-dvc", "hungarian", "burgard", "greedy")


PROTOCOLS = ("paper", "fixed", "ablation", "quick")


def _comres_entry(label: str = "comres", view: str | None = None) -> dict[str, Any]:
    """The comres planner on the offline backend.

    Without ``view`` it uses the planner's defaults: the full view, frontier annotations
    dropped in search (as the paper). With ``view`` (the ablation) the preset applies to both
    tasks, frontiers included in search when the preset has them (Table III's "Full" row).
    """
    options: dict[str, Any] = {"backend": "offline"}
    if view is not None:
        options["view"] = view
        options["frontiers_in_search"] = True
    return {"name": label, "planner": "comres", "options": options}


def _offline_planners() -> list[Any]:
    return [_comres_entry() if n == "comres" else n for n in OFFLINE_PLANNERS]


def _tasks() -> list[dict[str, Any]]:
    return [
        {"kind": "explore", "coverage_threshold": 0.95},
        {"kind": "search", "prior": PAPER_PRIOR, "target_region": "prior"},
    ]


def protocol_dict(name: str) -> dict[str, Any]:
    """The raw mapping of a built-in protocol (what an experiment file would hold)."""
    if name == "paper":
        return {
            "name": "paper",
            "layout": "table1",
            "description": "Table I: 3 scales x 10 maps x 10 start/target configurations",
            "maps": [
                {"scale": s, "generated": {"count": 10, "seed": 0}}
                for s in ("small", "medium", "large")
            ],
            "scenarios": {"starts_per_map": 10, "repeats": 1},
            "horizon": {"small": 1000, "medium": 1500, "large": 2000},
            "tasks": _tasks(),
            "planners": _offline_planners(),
            "baseline": "aep-dvc",
            "skip_missing_planners": True,
        }
    if name == "fixed":
        return {
            "name": "fixed",
            "layout": "table2",
            "description": "Table II: one medium scenario repeated 10 times per planner",
            "maps": [{"scale": "medium", "generated": {"seeds": [0]}}],
            "scenarios": {"starts_per_map": 1, "repeats": 10},
            "tasks": _tasks(),
            "planners": _offline_planners(),
            "baseline": "aep-dvc",
            "skip_missing_planners": True,
        }
    if name == "ablation":
        views = ("vision", "vision+skeleton", "vision+skeleton+prior", "full")
        return {
            "name": "ablation",
            "layout": "table3",
            "description": "Table III: comres view presets over 10 x 10 medium scenarios",
            "maps": [{"scale": "medium", "generated": {"count": 10, "seed": 0}}],
            "scenarios": {"starts_per_map": 10, "repeats": 1},
            "tasks": _tasks(),
            "planners": [_comres_entry(f"comres[{v}]", v) for v in views],
            "baseline": "comres[vision]",
        }
    if name == "quick":
        from comres.planners.registry import available_planners

        planners = _offline_planners()
        listed = set(OFFLINE_PLANNERS)
        planners += [n for n in available_planners() if n not in listed]
        return {
            "name": "quick",
            "layout": "table1",
            "description": "smoke test: one small map, two configurations, every planner",
            "maps": [{"scale": "small", "generated": {"seeds": [0]}, "horizon": 400}],
            "scenarios": {"starts_per_map": 2, "repeats": 1},
            "tasks": _tasks(),
            "planners": planners,
            "baseline": "greedy",
            "skip_missing_planners": True,
        }
    raise ValueError(f"unknown protocol {name!r}; built-in: {', '.join(PROTOCOLS)}")


def builtin_protocol(name: str) -> ExperimentConfig:
    """A built-in protocol, validated."""
    return parse_experiment(protocol_dict(name), source=f"protocol {name}")
