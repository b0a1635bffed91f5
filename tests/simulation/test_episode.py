"""Episode loop details: schedule, plan validation, latency mode, heterogeneous teams."""

from __future__ import annotations

import pytest

from comres.planners.base import CoordinationInput, Coordinator, Plan, RobotSpec, TaskSpec
from comres.simulation.episode import EpisodeConfig, Simulator, run_episode
from comres.world.generator import generate_building


class Scripted(Coordinator):
    """Sends every robot to fixed waypoints and records when it was called."""

    name = "scripted"

    def __init__(self, waypoints: dict[int, list[tuple[int, int]]], sleep: float = 0.0) -> None:
        super().__init__()
        self.waypoints = waypoints
        self.calls: list[int] = []
        self.sleep = sleep

    def plan(self, inp: CoordinationInput) -> Plan:
        import time

        self.calls.append(inp.step)
        if self.sleep:
            time.sleep(self.sleep)
        return Plan(waypoints={k: list(v) for k, v in self.waypoints.items()})


def test_coordination_at_zero_then_every_t_h() -> None:
    world = generate_building("small", 0)
    planner = Scripted({})
    run_episode(world, planner, EpisodeConfig(max_steps=61, t_h=20))
    assert planner.calls == [0, 20, 40, 60]


def test_invalid_waypoints_are_dropped_and_counted() -> None:
    world = generate_building("small", 0)
    # (26, 0) is a wall inside robot 1's radius-2 disc at the start (28, 0)
    planner = Scripted({0: [(-1, 5), (26, 0), (30, 20)], 7: [(30, 20)], 1: [(30, 25)]})
    sim = Simulator(world, planner, EpisodeConfig(max_steps=5, starts=((30, 2), (28, 0))))
    sim.advance()
    assert sim.plan_totals["dropped"] == 3  # out of grid, known wall, unknown robot 7
    assert sim.robots[0].waypoints == [(30, 20)] or sim.robots[0].waypoints == []
    assert sim.robots[1].waypoints in ([(30, 25)], [])


def test_wall_latency_mode_applies_plans_later() -> None:
    world = generate_building("small", 0)
    planner = Scripted({0: [(30, 40)]}, sleep=0.05)
    cfg = EpisodeConfig(max_steps=10, plan_latency="wall", step_seconds=0.01)
    sim = Simulator(world, planner, cfg)
    sim.advance()
    assert sim._pending and sim.robots[0].waypoints != [(30, 40)]
    for _ in range(8):
        sim.advance()
    assert not sim._pending


def test_heterogeneous_team_runs() -> None:
    world = generate_building("small", 1)
    specs = (RobotSpec(v_max=2), RobotSpec(sensor_range=6.0, fov=1.5, d_safe=1.5))
    from comres.planners.registry import make_planner

    res = run_episode(world, make_planner("greedy"), EpisodeConfig(specs=specs, seed=3))
    assert res.success and res.n_robots == 2


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"t_h": 0}, "t_h"),
        ({"n_robots": 2, "starts": ((30, 2),)}, "disagree"),
        ({"coverage": "both"}, "coverage"),
    ],
)
def test_bad_config(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        EpisodeConfig(**kwargs)  # type: ignore[arg-type]


def test_starts_too_close_are_rejected() -> None:
    world = generate_building("small", 0)
    cfg = EpisodeConfig(starts=((30, 2), (30, 3)), specs=(RobotSpec(d_safe=2.0), RobotSpec()))
    with pytest.raises(ValueError, match="safety distance"):
        Simulator(world, Scripted({}), cfg)


def test_search_target_must_be_observable() -> None:
    world = generate_building("small", 0)
    cfg = EpisodeConfig(task=TaskSpec("search"), target=(0, 0))
    with pytest.raises(ValueError, match="never be observed"):
        Simulator(world, Scripted({}), cfg)
