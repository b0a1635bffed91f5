"""Every registered planner finishes exploring the smallest real building map at 0.4 m.

The larger maps are covered by ``benchmarks/bench_real_maps.py`` (too slow for the test suite),
except one episode each of greedy and hungarian on bwi real_2 (the D14 livelock, about 1 s each).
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


REAL_2 = Path("/work/shared/maps/bwi_common/real_2/2.yaml")


@pytest.mark.parametrize(
    ("planner", "seed"), [("greedy", 0), ("hungarian", 0), ("hungarian", 1), ("hungarian", 5)]
)
def test_nearest_frontier_planners_finish_bwi_real_2(planner: str, seed: int) -> None:
    """The livelock that D14 mends: on this map, seed 0, a robot of each went back and forth
    between two frontiers whose unknown neighbours it never saw (4000 steps at 69% and 93%);
    with seeds 1 and 5 hungarian kept re-sending a robot to such a frontier at the head of
    its ordered list (4000 steps at 86% and 84%) until the look was taken at every reached
    waypoint, not only the last."""
    if not REAL_2.is_file():
        pytest.skip(f"{REAL_2} is not present")
    world = load_map(REAL_2)
    cfg = EpisodeConfig(
        task=TaskSpec("explore"),
        n_robots=2,
        starts=sample_starts(world, 2, seed),
        seed=seed,
        max_steps=4000,
    )
    res = run_episode(world, make_planner(planner), cfg)
    assert res.success, f"{planner} stopped at coverage {res.coverage:.3f} after {res.steps} steps"
