"""Targets that break the start-distance rule are said, never kept quiet."""

from __future__ import annotations

import pytest

from comres.benchmark.config import parse_experiment
from comres.benchmark.protocols import builtin_protocol
from comres.benchmark.scenarios import build_scenarios, load_maps, near_target_warning
from comres.reasoning.prior import PAPER_PRIOR


def _near(box: list[int]) -> dict:
    return {
        "name": "near",
        "maps": [{"scale": "small", "generated": {"seeds": [0]}, "horizon": 50}],
        "scenarios": {"starts_per_map": 3},
        "tasks": [{"kind": "search", "prior_regions": [{"box": box}], "target_region": "prior"}],
        "planners": ["greedy"],
    }


def test_a_region_next_to_the_starts_gives_a_warning_naming_a_scenario() -> None:
    cfg = parse_experiment(_near([24, 0, 36, 14]))  # the entrance rooms, around the starts
    msg = near_target_warning(cfg, build_scenarios(cfg, load_maps(cfg)))
    assert msg is not None and "closer than 11 cells" in msg and "small_0 start" in msg


def test_no_warning_when_every_target_keeps_the_rule() -> None:
    cfg = builtin_protocol("quick")
    assert near_target_warning(cfg, build_scenarios(cfg, load_maps(cfg))) is None


def _text(prior: str) -> dict:
    data = _near([0, 0, 1, 1])
    data["tasks"] = [{"kind": "search", "prior": prior, "target_region": "prior"}]
    return data


def test_a_text_prior_the_grammar_cannot_read_is_an_error_naming_the_task() -> None:
    cfg = parse_experiment(_text("banana quantum"))
    maps = load_maps(cfg)
    with pytest.raises(ValueError, match=r"tasks\.0\.prior on map small_0: prior 'banana"):
        build_scenarios(cfg, maps)


def test_paper_names_the_papers_prior_in_an_experiment_file() -> None:
    cfg = parse_experiment(_text("paper"))
    assert cfg.tasks[0].prior == PAPER_PRIOR
    assert build_scenarios(cfg, load_maps(cfg))
