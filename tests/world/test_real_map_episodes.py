"""Every registered planner finishes exploring the smallest real building map at 0.4 m.

The larger maps are covered by ``benchmarks/bench_real_maps.py`` (too slow for the test suite).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from comres.planners.base import TaskSpec
from comres.planners.registry import available_planners, make_planner
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.world.mapfiles import load_map
from comres.world.sampling import sample_starts
from comres.world.world import World

SMALLEST = Path("/work/shared/maps/aws_small_house/map.yaml")
OPTIONS = {"comres": {"backend": "offline"}}


@pytest.fixture(scope="module")
def house() -> World:
    if not SMALLEST.is_file():
        pytest.skip(f"{SMALLEST} is not present")
    return load_map(SMALLEST)


@pytest.mark.parametrize("planner", available_planners())
def test_planner_explores_the_small_house(house: World, planner: str) -> None:
    starts = sample_starts(house, 2, 0)
    cfg = EpisodeConfig(task=TaskSpec("explore"), n_robots=2, starts=starts, seed=0, max_steps=1500)
    res = run_episode(house, make_planner(planner, **OPTIONS.get(planner, {})), cfg)
    assert res.success, f"{planner} stopped at coverage {res.coverage:.3f} after {res.steps} steps"
    assert res.coverage >= 0.95
    assert res.steps < 1500
