"""Burgard coordinated greedy: discounting, cost scale, local rule, episodes."""

from __future__ import annotations

import numpy as np
import pytest

from comres.planners.base import CoordinationInput, LocalInput, RobotSpec, RobotState, TaskSpec
from comres.planners.burgard import Burgard, discount, greedy_assignment
from comres.planners.registry import make_planner
from comres.world.cells import FREE, OCCUPIED, UNKNOWN


def test_discount_is_linear_within_range() -> None:
    t = np.array([[0, 0], [0, 5], [0, 10], [0, 20]])
    assert discount(t, np.array([0, 0]), 10.0).tolist() == [1.0, 0.5, 0.0, 0.0]


def test_discount_separates_two_robots_at_one_cluster() -> None:
    # Two robots side by side; targets: a tight cluster near them and one far away.
    targets = np.array([[0, 10], [0, 11], [0, 12], [0, 40]])
    cost = np.array([[0.2, 0.22, 0.24, 1.0], [0.21, 0.23, 0.25, 0.99]])
    got = greedy_assignment(cost, targets, beta=1.0, max_range=10.0)
    assert got[0] in (0, 1, 2)
    assert got[1] == 3  # the cluster lost its utility to robot 0


def test_large_beta_reduces_to_nearest() -> None:
    targets = np.array([[0, 10], [0, 11], [0, 12], [0, 40]])
    cost = np.array([[0.2, 0.22, 0.24, 1.0], [0.21, 0.23, 0.25, 0.99]])
    got = greedy_assignment(cost, targets, beta=1e6, max_range=10.0)
    assert got == {0: 0, 1: 0}  # both go to their own nearest target


def test_unreachable_targets_are_never_assigned() -> None:
    targets = np.array([[0, 0], [0, 30]])
    cost = np.array([[np.inf, 0.5]])
    assert greedy_assignment(cost, targets, beta=1.0, max_range=10.0) == {0: 1}
    assert greedy_assignment(np.full((1, 2), np.inf), targets, beta=1.0, max_range=10.0) == {}


def _input() -> CoordinationInput:
    g = np.full((30, 60), UNKNOWN, dtype=np.int8)
    g[10:20, 5:50] = FREE
    g[9, 5:50] = OCCUPIED
    g[20, 5:50] = OCCUPIED
    g[10:20, 50] = OCCUPIED
    g[14:16, 50] = FREE  # a door to the unknown at the right
    g[10:20, 5] = OCCUPIED
    g[10:12, 5] = FREE  # and one at the left
    g.setflags(write=False)
    robots = tuple(
        RobotState(id=i, position=p, heading=0.0, spec=RobotSpec())
        for i, p in enumerate([(14, 25), (15, 25)])
    )
    return CoordinationInput(step=0, global_map=g, robots=robots, task=TaskSpec())


@pytest.mark.parametrize("targets", ["cells", "clusters"])
def test_neighbouring_robots_take_different_frontiers(targets: str) -> None:
    inp = _input()
    p = make_planner("burgard", targets=targets)
    p.reset(n_robots=2, shape=inp.shape, rng=0)
    plan = p.plan(inp)
    (a,), (b,) = plan.waypoints[0], plan.waypoints[1]
    assert {a[1] < 25, b[1] < 25} == {True, False}  # one goes left, one right
    assert inp.global_map[a] == FREE and inp.global_map[b] == FREE


def test_local_plan_avoids_the_other_robots_target() -> None:
    inp = _input()
    p = Burgard()
    p.reset(n_robots=2, shape=inp.shape, rng=0)
    plan = p.plan(inp)
    other = plan.waypoints[1][0]
    local = LocalInput(
        step=3,
        robot=inp.robots[0],
        own_map=np.array(inp.global_map),
        others=(inp.robots[1].position,),
        task=TaskSpec(),
    )
    (wp,) = p.local_plan(local)
    assert abs(wp[1] - other[1]) > 10


def test_targets_the_robot_already_reaches_are_skipped() -> None:
    g = np.full((10, 10), FREE, dtype=np.int8)
    g[0, :] = UNKNOWN
    g[:, 9] = OCCUPIED
    robots = (RobotState(id=0, position=(1, 1), heading=0.0, spec=RobotSpec()),)
    inp = CoordinationInput(step=0, global_map=g, robots=robots)
    p = Burgard()
    p.reset(n_robots=1, shape=g.shape, rng=0)
    (wp,) = p.plan(inp).waypoints[0]
    assert np.hypot(wp[0] - 1, wp[1] - 1) >= 1.5


def test_bad_options_raise() -> None:
    with pytest.raises(ValueError, match="targets"):
        Burgard(targets="rooms")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="beta"):
        Burgard(beta=-1)


def test_a_reached_target_that_stays_a_frontier_is_banned() -> None:
    # Frontier cells along row 1 (row 0 unknown). The robot was sent to (1, 5), stopped
    # diagonally next to it at (2, 4) and still sees it as a frontier: it is never chosen again.
    g = np.full((8, 12), FREE, dtype=np.int8)
    g[0, :] = UNKNOWN
    robot = RobotState(id=0, position=(2, 4), heading=0.0, spec=RobotSpec())
    p = Burgard()
    p.reset(n_robots=1, shape=g.shape, rng=0)
    p._current[0] = (1, 5)
    local = LocalInput(step=7, robot=robot, own_map=g, others=(), task=TaskSpec())
    (wp,) = p.local_plan(local)
    assert wp != (1, 5)
    assert (1, 5) in p._banned
    # From (3, 5) the banned cell would be the unique nearest target (distance 2).
    below = RobotState(id=0, position=(3, 5), heading=0.0, spec=RobotSpec())
    inp = CoordinationInput(step=50, global_map=g, robots=(below,))
    fresh = Burgard()
    fresh.reset(n_robots=1, shape=g.shape, rng=0)
    assert fresh.plan(inp).waypoints[0] == [(1, 5)]
    assert p.plan(inp).waypoints[0] != [(1, 5)]
