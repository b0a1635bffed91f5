"""Map groups that share a table column share its team size and horizon; labels split them."""

from __future__ import annotations

import pytest

from comres.benchmark.config import parse_experiment
from comres.benchmark.scenarios import build_scenarios, load_maps


def _study(groups: list[dict]) -> dict:
    return {
        "name": "teams",
        "maps": groups,
        "scenarios": {"starts_per_map": 1},
        "tasks": [{"kind": "explore"}],
        "planners": ["greedy"],
    }


def test_two_team_sizes_under_one_column_are_refused() -> None:
    groups = [
        {"scale": "small", "generated": {"seeds": [0]}},
        {"scale": "small", "generated": {"seeds": [1]}, "robots": 4},
    ]
    with pytest.raises(ValueError, match=r"maps\.0 and maps\.1 share the column 'small'.*label"):
        parse_experiment(_study(groups))
    with pytest.raises(ValueError, match="horizon"):
        parse_experiment(_study([groups[0], {**groups[0], "horizon": 7}]))


def test_labels_give_each_team_its_own_column_and_map_ids() -> None:
    cfg = parse_experiment(
        _study(
            [
                {"scale": "small", "generated": {"seeds": [0]}},
                {"scale": "small", "label": "small-4", "generated": {"seeds": [0]}, "robots": 4},
            ]
        )
    )
    maps = load_maps(cfg)
    assert [(m.map_id, m.scale, m.n_robots) for m in maps] == [
        ("small_0", "small", 2),
        ("small-4_0", "small-4", 4),
    ]
    assert (maps[0].world.ground_truth == maps[1].world.ground_truth).all()  # one building
    assert [len(s.starts) for s in build_scenarios(cfg, maps)] == [2, 4]


def test_groups_that_agree_may_share_a_column() -> None:
    cfg = parse_experiment(
        _study(
            [
                {"scale": "small", "generated": {"seeds": [0]}},
                {"scale": "small", "generated": {"seeds": [1]}},
            ]
        )
    )
    assert [m.scale for m in load_maps(cfg)] == ["small", "small"]


def test_a_labelled_file_group_has_its_own_map_ids(tmp_path) -> None:
    import numpy as np

    walls = np.ones((20, 20), np.uint8)
    walls[1:19, 1:19] = 0
    np.save(tmp_path / "office.npy", walls)
    office = {"scale": "office", "files": [str(tmp_path / "office.npy")], "robots": 2}
    cfg = parse_experiment(_study([office, {**office, "robots": 4, "label": "office-4"}]))
    assert [(m.map_id, m.scale, m.n_robots) for m in load_maps(cfg)] == [
        ("office", "office", 2),
        ("office-4_office", "office-4", 4),
    ]
