"""The known-target reference policy: true shortest paths, bounded below by the oracle."""

from __future__ import annotations

import numpy as np
import pytest

from comres.benchmark.known_target import KnownTargetPlanner, shortest_path
from comres.benchmark.oracle import geodesic_steps, oracle_search_steps
from comres.planners.base import TaskSpec
from comres.planners.registry import make_planner
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.world.generator import generate_building
from comres.world.sampling import sample_starts, sample_target
from comres.world.world import World


def test_shortest_path_follows_the_field() -> None:
    walls = np.zeros((9, 12), bool)
    walls[0:7, 5] = True  # a wall with a gap at the bottom
    world = World.from_array(walls)
    dist = geodesic_steps(world.free, [(0, 11)])
    path = shortest_path(dist, (0, 0))
    assert len(path) == dist[0, 0]  # a shortest path, around the wall
    assert path[-1] == (0, 11)
    assert [int(dist[p]) for p in path] == list(range(len(path) - 1, -1, -1))
    assert shortest_path(dist, (0, 11)) == []


def test_shortest_path_unreachable_is_an_error() -> None:
    walls = np.zeros((5, 9), bool)
    walls[:, 4] = True
    world = World.from_array(walls)
    dist = geodesic_steps(world.free, [(2, 8)])
    with pytest.raises(ValueError, match="no path"):
        shortest_path(dist, (2, 0))


def test_known_target_is_near_the_oracle_and_beats_greedy() -> None:
    """Over a few generated scenarios the reference is never below the oracle bound, close to
    it on average, and faster than a planner that does not know the target."""
    known, oracle, greedy = [], [], []
    for seed in range(4):
        world = generate_building("small", seed)
        rng = np.random.default_rng(seed)
        starts = sample_starts(world, 2, rng, mode="entrance")
        target = sample_target(world, rng, starts=starts, min_start_distance=11)
        cfg = EpisodeConfig(
            task=TaskSpec(kind="search"), starts=tuple(starts), target=target, seed=seed
        )
        res = run_episode(world, KnownTargetPlanner(world, target), cfg)
        assert res.success
        bound = oracle_search_steps(world, starts, target)
        assert bound is not None and res.steps >= bound
        known.append(res.steps)
        oracle.append(bound)
        greedy.append(run_episode(world, make_planner("greedy"), cfg).steps)
    assert np.mean(known) <= np.mean(oracle) + 8
    assert np.mean(known) < np.mean(greedy)


def test_known_target_rejects_an_unseeable_target() -> None:
    walls = np.zeros((11, 11), bool)
    walls[3:8, 3:8] = True
    walls[5, 5] = False  # a free pocket inside two cells of wall: no reachable viewpoint
    world = World.from_array(walls)
    with pytest.raises(ValueError, match="cannot be seen"):
        KnownTargetPlanner(world, (5, 5))


@pytest.mark.parametrize("length", [1, 5, 10, 11, 13, 19])
def test_waypoints_end_on_the_viewpoint_then_the_target(length: int) -> None:
    from comres.planners.base import CoordinationInput, RobotSpec, RobotState

    walls = np.ones((3, length + 30), bool)
    walls[1, :] = False  # a one-cell-wide corridor: the path is the row itself
    world = World.from_array(walls)
    target = (1, length + 29)
    planner = KnownTargetPlanner(world, target, sensor_range=10.0, n_waypoints=4)
    start = (1, length + 29 - 10 - length)  # ``length`` moves from the nearest viewpoint
    robots = (RobotState(0, start, 0.0, RobotSpec()), RobotState(1, (1, 0), 0.0, RobotSpec()))
    inp = CoordinationInput(
        step=0, global_map=world.ground_truth, robots=robots, task=TaskSpec(kind="search")
    )
    wps = planner.plan(inp).waypoints
    assert wps[1] == []
    assert wps[0][-1] == target
    assert wps[0][-2] == (1, length + 19)  # the nearest cell that sees the target
    assert len(wps[0]) == min(4, length) + 1
