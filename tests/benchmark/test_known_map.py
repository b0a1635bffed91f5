"""The known-map reference: viewpoints on the true map, the region covered early, no target."""

from __future__ import annotations

import numpy as np
import pytest

from comres.benchmark.known_map import KnownMapPlanner
from comres.benchmark.oracle import oracle_search_steps
from comres.planners.base import CoordinationInput, RobotSpec, RobotState, TaskSpec
from comres.planners.registry import make_planner
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.world.cells import UNKNOWN
from comres.world.generator import generate_building
from comres.world.sampling import sample_starts, sample_target
from comres.world.world import World


def _two_rooms() -> tuple[World, np.ndarray]:
    """A corridor (row 6) with a room hanging below each end; the region is both rooms."""
    walls = np.ones((14, 41), bool)
    walls[5:8, 1:40] = False  # corridor
    walls[9:13, 1:8] = False  # left room
    walls[9:13, 33:40] = False  # right room
    walls[8, 4] = walls[8, 36] = False  # their doors
    world = World.from_array(walls)
    region = np.zeros(world.shape, bool)
    region[9:13, 1:8] = region[9:13, 33:40] = True
    return world, region


def _input(world: World, positions: list[tuple[int, int]], known: np.ndarray) -> CoordinationInput:
    robots = tuple(RobotState(i, p, 0.0, RobotSpec()) for i, p in enumerate(positions))
    return CoordinationInput(
        step=0, global_map=known, robots=robots, task=TaskSpec(kind="search"), c_max=10
    )


def test_the_team_splits_between_the_two_rooms() -> None:
    world, region = _two_rooms()
    planner = KnownMapPlanner(world, region)
    unknown = np.full(world.shape, UNKNOWN, np.int8)
    wps = planner.plan(_input(world, [(6, 13), (6, 15)], unknown)).waypoints
    first_room = {rid: next(p for p in v if region[p]) for rid, v in wps.items()}
    assert set(first_room) == {0, 1}
    cols = sorted(c for _, c in first_room.values())
    assert cols[0] < 12 and cols[1] > 28  # one robot per room, not both to the same one
    for v in wps.values():
        assert len(v) <= 10
        assert all(world.reachable[p] for p in v)


def test_nothing_to_do_once_the_region_is_seen() -> None:
    world, region = _two_rooms()
    planner = KnownMapPlanner(world, region)
    wps = planner.plan(_input(world, [(6, 19), (6, 21)], world.ground_truth)).waypoints
    assert wps == {0: [], 1: []}


def test_bad_arguments_are_named() -> None:
    world, region = _two_rooms()
    with pytest.raises(ValueError, match="region has shape"):
        KnownMapPlanner(world, region[:, :-1])
    with pytest.raises(ValueError, match="no reachable cell"):
        KnownMapPlanner(world, np.zeros(world.shape, bool))
    with pytest.raises(ValueError, match="stride"):
        KnownMapPlanner(world, region, stride=0)


def test_known_map_finds_region_targets_faster_than_greedy() -> None:
    """On generated buildings, with targets in a prior region, knowing the map and the region
    beats a planner that knows neither, and no run beats the oracle bound."""
    known, greedy = [], []
    for seed in range(4):
        world = generate_building("small", seed)
        rng = np.random.default_rng(seed)
        starts = sample_starts(world, 2, rng, mode="entrance")
        cols = np.indices(world.shape)[1]
        region = world.reachable & (cols > world.shape[1] // 2)
        target = sample_target(world, rng, region=region, starts=starts)
        cfg = EpisodeConfig(
            task=TaskSpec(kind="search"), starts=tuple(starts), target=target, seed=seed
        )
        planner = KnownMapPlanner(world, region)
        assert planner.planned_time(target) is None  # no plan yet
        res = run_episode(world, planner, cfg)
        assert res.success
        bound = oracle_search_steps(world, starts, target)
        assert bound is not None and res.steps >= bound
        # the first plan cannot promise to see the target before the shortest path allows
        promised = planner.planned_time(target)
        assert promised is not None and promised >= bound
        known.append(res.steps)
        greedy.append(run_episode(world, make_planner("greedy"), cfg).steps)
    assert np.mean(known) < np.mean(greedy)


def test_the_first_plan_promises_a_time_for_every_region_cell() -> None:
    world, region = _two_rooms()
    planner = KnownMapPlanner(world, region)
    unknown = np.full(world.shape, UNKNOWN, np.int8)
    planner.plan(_input(world, [(6, 13), (6, 15)], unknown))
    first = planner.first_plan_times
    assert first is not None
    left, right = planner.planned_time((10, 4)), planner.planned_time((10, 36))
    assert left is not None and right is not None
    assert 0 < left < right < 40  # the near room is seen first, both within the plan
    assert planner.planned_time((6, 20)) is None  # the corridor is not in the region
    planner.plan(_input(world, [(10, 4), (10, 36)], world.ground_truth))
    assert planner.first_plan_times is first  # later plans do not overwrite the first


def test_a_new_episode_forgets_the_first_plan() -> None:
    world, region = _two_rooms()
    planner = KnownMapPlanner(world, region)
    planner.plan(_input(world, [(6, 13), (6, 15)], np.full(world.shape, UNKNOWN, np.int8)))
    assert planner.planned_time((10, 4)) is not None
    planner.reset(n_robots=2, shape=world.shape, rng=0)
    assert planner.first_plan_times is None and planner.planned_time((10, 4)) is None
