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
    assert len(path) == dist[0, 0]
    assert path[-1] == (0, 11)
    assert all(world.free[p] for p in path)
    steps = np.abs(np.diff(np.array([(0, 0), *path]), axis=0))
    assert steps.max() == 1  # 8-connected moves
    assert shortest_path(dist, (0, 11)) == []


def test_shortest_path_unreachable_is_an_error() -> None:
    walls = np.zeros((5, 9), bool)
    walls[:, 4] = True
    world = World.from_array(walls)
    dist = geodesic_steps(world.free, [(2, 8)])
    with pytest.raises(ValueError, match="no path"):
        shortest_path(dist, (2, 0))


def test_known_target_is_near_the_oracle_and_beats_the_prior() -> None:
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
