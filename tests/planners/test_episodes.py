"""Every baseline finishes exploring each scale within a step budget and repeats per seed."""

from __future__ import annotations

import numpy as np
import pytest

from comres.planners.base import TaskSpec
from comres.planners.registry import make_planner
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.world.generator import generate_building

BUDGET = {"small": 400, "medium": 600, "large": 900}
PLANNERS = ["aep-dvc", "burgard", "hungarian"]


@pytest.mark.parametrize("scale", ["small", "medium", "large"])
@pytest.mark.parametrize("planner", PLANNERS)
def test_explores_each_scale_within_budget(planner: str, scale: str) -> None:
    world = generate_building(scale, np.random.default_rng(0))
    cfg = EpisodeConfig(task=TaskSpec(kind="explore"), max_steps=BUDGET[scale], seed=1)
    res = run_episode(world, make_planner(planner), cfg)
    assert res.success, f"{planner} {scale}: coverage {res.coverage:.3f} after {res.steps}"


@pytest.mark.parametrize("planner", PLANNERS)
def test_episode_is_deterministic_per_seed(planner: str) -> None:
    world = generate_building("small", np.random.default_rng(2))
    runs = []
    for _ in range(2):
        cfg = EpisodeConfig(task=TaskSpec(kind="explore"), max_steps=400, seed=3)
        res = run_episode(world, make_planner(planner), cfg)
        runs.append((res.steps, res.path_lengths, res.coverage_curve))
    assert runs[0] == runs[1]
