"""Episode loop details: schedule, plan validation, latency mode, heterogeneous teams."""

from __future__ import annotations

import math

import numpy as np
import pytest

from comres.planners.base import CoordinationInput, Coordinator, Plan, RobotSpec, TaskSpec
from comres.simulation.episode import EpisodeConfig, Simulator, run_episode
from comres.simulation.robot import Robot
from comres.world.cells import FREE, OCCUPIED
from comres.world.generator import generate_building
from comres.world.world import World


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
        ({"headings": (0.0, float("nan"))}, "start heading 1 must be a finite number"),
        ({"headings": (float("inf"),)}, "start heading 0 must be a finite number"),
        ({"headings": (-float("inf"), 0.0)}, "start heading 0 must be a finite number"),
        ({"headings": ("north",)}, "start heading 0 must be a finite number"),
        ({"target": ((30, 40), True)}, "target must be a \\(row, col\\) pair of integers"),
        ({"target": (30.0, 40)}, "target must be a \\(row, col\\) pair"),
        ({"target": (30, 40, 1)}, "target must be a \\(row, col\\) pair"),
        ({"starts": ((30, 2), (28, True))}, "start 1 must be a \\(row, col\\) pair"),
    ],
)
def test_bad_config(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        EpisodeConfig(**kwargs)  # type: ignore[arg-type]


def test_numpy_headings_are_accepted() -> None:
    cfg = EpisodeConfig(headings=(np.float32(0.5), np.int64(1)))  # type: ignore[arg-type]
    assert cfg.headings is not None


@pytest.mark.parametrize("bad", [0.9, 0.5, 0.0, -1.0, float("nan"), float("inf")])
def test_sensor_range_below_one_cell_is_rejected(bad: float) -> None:
    # 0.9 used to pass and then crash in the sensor with "max() arg is an empty sequence"
    with pytest.raises(ValueError, match="sensor_range must be a finite number of cells >= 1"):
        RobotSpec(sensor_range=bad)


def test_sensor_range_of_one_cell_runs() -> None:
    world = generate_building("small", 0)
    cfg = EpisodeConfig(specs=(RobotSpec(sensor_range=1.0),) * 2, max_steps=5, seed=1)
    from comres.planners.registry import make_planner

    res = run_episode(world, make_planner("greedy"), cfg)
    assert res.steps == 5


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


def test_diagonals_never_cross_in_either_order() -> None:
    import numpy as np

    from comres.simulation.motion import Mover

    walls = np.zeros((4, 4), bool)
    # (start, next cell, far goal) for the robot that moves first and for the other one
    cases = (
        (((2, 1), (1, 2), (0, 3)), ((1, 1), (2, 2), (3, 3))),
        (((1, 2), (2, 1), (3, 0)), ((1, 1), (2, 2), (3, 3))),
    )
    for first, second in cases:
        robots = []
        for rid, (start, nxt, goal) in enumerate((first, second)):
            robot = Robot.spawn(rid, start, 0.0, RobotSpec(), (4, 4))
            robot.local_map[...] = 0
            robot.waypoints, robot.path, robot.path_goal = [goal], [start, nxt], goal
            robots.append(robot)
        a, b = robots
        mover = Mover(walls, lambda robot: None)
        mover.begin_step()
        mover.advance(a, [b])
        assert a.position == first[1]
        mover.advance(b, [a])
        assert b.position == second[0], "the second robot may not cross the first's diagonal"


@pytest.mark.parametrize("soft", [True, False])
def test_the_soft_penalties_near_another_robot_can_be_switched_off(soft: bool) -> None:
    """Past a teammate standing in a corridor two cells wide, the short way runs beside it
    and a loop through a second corridor is about seven moves longer: the reference's extra
    costs near robots make the A* path take the loop, and without them the short way."""
    from comres.simulation.motion import Mover

    walls = np.ones((8, 14), bool)
    walls[1:3, 1:13] = False  # the corridor the robots are in, rows 1-2
    walls[6, 1:13] = False  # a second corridor ...
    walls[1:7, 1] = walls[1:7, 12] = False  # ... joined to it at both ends
    mover = Mover(walls, lambda robot: None, soft_penalties=soft)
    passer = Robot.spawn(0, (2, 1), 0.0, RobotSpec(), walls.shape)
    standing = Robot.spawn(1, (1, 6), 0.0, RobotSpec(), walls.shape)
    for robot in (passer, standing):
        robot.local_map[...] = np.where(walls, OCCUPIED, FREE)
    passer.waypoints = [(2, 12)]
    mover.begin_step()
    mover.advance(passer, [standing])
    loop = any(r == 6 for r, _ in passer.path)
    assert loop is soft, passer.path
    sim = Simulator(generate_building("small", 0), Scripted({}), EpisodeConfig(soft_penalties=soft))
    assert sim.mover.soft_penalties is soft


def test_a_dropped_wall_waypoint_does_not_cost_the_move() -> None:
    world = generate_building("small", 0)
    sim = Simulator(world, Scripted({}), EpisodeConfig(max_steps=5, starts=((30, 2), (28, 0))))
    sim.advance()
    robot = sim.robots[1]
    robot.set_waypoints([(26, 0), (30, 20)])  # (26, 0) is a known wall
    before = robot.position
    sim.mover.begin_step()
    sim.mover.advance(robot, [sim.robots[0]])
    assert robot.position != before and robot.waypoints == [(30, 20)]


def test_an_older_plan_never_overrides_a_newer_one() -> None:
    world = generate_building("small", 0)
    sim = Simulator(world, Scripted({}), EpisodeConfig(max_steps=5, plan_latency="wall"))
    old = Plan(waypoints={0: [(30, 10)]})
    new = Plan(waypoints={0: [(30, 20)]})
    sim._pending = [(3, 2, new), (4, 0, old)]
    sim.step = 4
    sim._apply_due_plans()
    assert sim.robots[0].waypoints == [(30, 20)]


def test_fast_robots_do_not_pass_through_each_other_within_a_step() -> None:
    """Two robots with v_max 2 whose shortest paths cross at (4, 4): they move in lockstep,
    so the second one may not take (4, 4) at its first move while the first stands there
    (before, the first made both its moves, then the second went through (4, 4))."""

    class Fixed(Coordinator):
        name = "fixed"

        def plan(self, inp: object) -> Plan:
            return Plan({0: [(2, 4)], 1: [(5, 1)]})

        def local_plan(self, inp: object) -> list:
            return []

    arr = np.ones((7, 7), int)
    arr[1:6, 1:6] = 0
    cfg = EpisodeConfig(
        specs=(RobotSpec(v_max=2),) * 2, starts=((5, 5), (3, 5)), headings=(0.0, 0.0)
    )
    sim = Simulator(World.from_array(arr), Fixed(), cfg)
    moves: list[tuple[int, tuple[int, int]]] = []
    sense = sim.mover.on_move
    sim.mover.on_move = lambda robot: (moves.append((robot.id, robot.position)), sense(robot))
    sim.advance()
    assert [rid for rid, _ in moves] == [0, 1, 0, 1]  # first moves of both, then second moves
    assert moves[0] == (0, (4, 4)) and moves[1][1] != (4, 4)
    assert all(p != (4, 4) for rid, p in moves if rid == 1)


class _ThenLocal(Coordinator):
    """One waypoint from the plan, then one from the local controller."""

    name = "then-local"

    def __init__(self, planned: tuple[int, int], local: tuple[int, int]) -> None:
        super().__init__()
        self.planned, self.local = planned, local
        self.local_calls = 0

    def plan(self, inp: object) -> Plan:
        return Plan({0: [self.planned]})

    def local_plan(self, inp: object) -> list:
        self.local_calls += 1
        return [self.local]


@pytest.mark.parametrize("v_max", [1, 2])
def test_a_robot_that_reaches_its_last_waypoint_moves_on_in_the_same_step(v_max: int) -> None:
    """Reaching the last waypoint hands the robot to the local controller before its next
    move, as in the reference; it used to find its queue empty only inside the move and stand
    still (turning in place) for one step at every arrival."""
    arr = np.ones((5, 30), int)
    arr[1:4, 1:29] = 0
    planner = _ThenLocal(planned=(2, 5), local=(2, 20))
    cfg = EpisodeConfig(
        specs=(RobotSpec(v_max=v_max),), starts=((2, 1),), headings=(0.0,), max_steps=50
    )
    sim = Simulator(World.from_array(arr), planner, cfg)
    cols = [sim.robots[0].position[1]]
    while sim.robots[0].position[1] < 19:
        sim.advance()
        cols.append(sim.robots[0].position[1])
    steps = np.diff(cols)
    assert planner.local_calls == 1
    assert (steps == v_max).all(), f"columns per step {cols}"


def _one_robot_facing_west_in_a_room(planner: Coordinator) -> tuple[Simulator, Robot]:
    """A 9 x 9 room walled in, one robot at (4, 4) facing west (pi)."""
    arr = np.ones((11, 11), int)
    arr[1:10, 1:10] = 0
    cfg = EpisodeConfig(starts=((4, 4),), headings=(math.pi,), max_steps=10)
    sim = Simulator(World.from_array(arr), planner, cfg)
    return sim, sim.robots[0]


def test_a_robot_that_reaches_a_goal_still_beside_unknown_turns_to_look_at_it() -> None:
    """Reaching its last waypoint diagonally while cells beside it are still unknown (out of
    the radius-2 disc and of the view), the robot spends the step facing them and sensing
    (D14), instead of moving on; without it a robot could be sent back and forth between two
    frontiers it never sees (observed on bwi real_2)."""
    planner = _ThenLocal(planned=(5, 5), local=(2, 2))
    sim, robot = _one_robot_facing_west_in_a_room(planner)
    assert robot.local_map[6, 5] == -1 and robot.local_map[5, 6] == -1  # sqrt(5) away, behind
    sim.advance()  # the plan's waypoint (5, 5) is a diagonal neighbour: reached at once
    assert robot.position == (4, 4) and planner.local_calls == 0
    assert robot.heading == pytest.approx(math.pi / 4)  # facing (5.5, 5.5), their mean
    assert robot.local_map[6, 5] == 0 and robot.local_map[5, 6] == 0
    sim.advance()  # nothing unknown left beside the goal: the local controller, and a move
    assert planner.local_calls == 1 and robot.position == (3, 3)


class _TwoWaypoints(Coordinator):
    """One plan of two waypoints; the local controller is never wanted."""

    name = "two-waypoints"

    def __init__(self, first: tuple[int, int], second: tuple[int, int]) -> None:
        super().__init__()
        self.first, self.second = first, second

    def plan(self, inp: object) -> Plan:
        return Plan({0: [self.first, self.second]})


def test_a_robot_looks_at_an_earlier_waypoint_of_its_queue_too() -> None:
    """The look of D14 is taken at every reached waypoint, not only the last: a planner that
    queues a frontier before others (hungarian's ordered lists) otherwise re-sends a robot to
    it at every coordination step, forever (4 of 10 seeds on bwi real_2 at 2 robots)."""
    planner = _TwoWaypoints(first=(5, 5), second=(2, 2))
    sim, robot = _one_robot_facing_west_in_a_room(planner)
    assert robot.local_map[6, 5] == -1 and robot.local_map[5, 6] == -1
    sim.advance()  # (5, 5) reached at once, diagonally, with unknown cells beside it
    assert robot.position == (4, 4) and robot.heading == pytest.approx(math.pi / 4)
    assert robot.local_map[6, 5] == 0 and robot.local_map[5, 6] == 0
    assert robot.waypoints == [(2, 2)]
    sim.advance()  # then on to the second waypoint
    assert robot.position == (3, 3)


def test_a_look_that_reveals_nothing_costs_no_step() -> None:
    """With a sensor too short to reach the unknown cell beside the goal, the robot does not
    stand still for a look that shows nothing: it asks the local controller and moves."""
    arr = np.ones((11, 11), int)
    arr[1:10, 1:10] = 0
    planner = _ThenLocal(planned=(5, 5), local=(2, 2))
    cfg = EpisodeConfig(
        specs=(RobotSpec(sensor_range=1.0),), starts=((4, 4),), headings=(math.pi,), max_steps=5
    )
    sim = Simulator(World.from_array(arr), planner, cfg)
    robot = sim.robots[0]
    assert robot.local_map[6, 5] == -1
    sim.advance()
    assert planner.local_calls == 1 and robot.position == (3, 3)
