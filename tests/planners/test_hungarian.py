"""Hungarian baseline: recursive assignment, open-path 2-opt, episodes."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from comres.planners.base import CoordinationInput, RobotSpec, RobotState, TaskSpec
from comres.planners.hungarian import (
    Hungarian,
    recursive_assignment,
    reference_two_opt,
    two_opt_open,
)
from comres.planners.registry import make_planner
from comres.world.cells import FREE, OCCUPIED, UNKNOWN


def _path_len(d: np.ndarray, order: list[int]) -> float:
    route = [0, *order]
    return float(sum(d[a, b] for a, b in itertools.pairwise(route)))


def test_every_cluster_assigned_once_and_balanced() -> None:
    rng = np.random.default_rng(0)
    cost = rng.uniform(0, 10, size=(3, 11))
    groups = recursive_assignment(cost)
    flat = sorted(j for g in groups for j in g)
    assert flat == list(range(11))
    assert sorted(len(g) for g in groups) == [3, 4, 4]  # ceil/floor of F / R


def test_first_round_is_a_minimum_matching() -> None:
    cost = np.array([[1.0, 9.0, 5.0], [9.0, 1.0, 5.0]])
    groups = recursive_assignment(cost)
    assert groups[0][0] == 0 and groups[1][0] == 1


def test_two_opt_is_optimal_on_small_instances() -> None:
    rng = np.random.default_rng(3)
    for _ in range(20):
        pts = rng.uniform(0, 20, size=(7, 2))
        d = np.linalg.norm(pts[:, None] - pts[None], axis=2)
        start = list(range(1, 7))
        rng.shuffle(start)
        got = _path_len(d, two_opt_open(d, start))
        best = min(_path_len(d, list(p)) for p in itertools.permutations(range(1, 7)))
        # 2-opt is a local optimum: never worse than the start, usually optimal on 6 points
        assert got <= _path_len(d, start) + 1e-9
        assert got <= 1.25 * best


def test_two_opt_may_change_the_first_stop_but_reference_never_does() -> None:
    # Robot at 0; points on a line at 1, 2, 3 but given in order 2, 1, 3.
    pts = np.array([[0.0, 0.0], [0.0, 2.0], [0.0, 1.0], [0.0, 3.0]])
    d = np.linalg.norm(pts[:, None] - pts[None], axis=2)
    assert two_opt_open(d, [1, 2, 3]) == [2, 1, 3]
    assert reference_two_opt(d, [1, 2, 3])[0] == 1


def _input() -> CoordinationInput:
    g = np.full((30, 40), UNKNOWN, dtype=np.int8)
    g[10:20, 5:35] = FREE
    g[9, 5:35] = OCCUPIED
    g[20, 5:35] = OCCUPIED
    g.setflags(write=False)
    robots = tuple(
        RobotState(id=i, position=p, heading=0.0, spec=RobotSpec())
        for i, p in enumerate([(12, 6), (17, 33)])
    )
    return CoordinationInput(step=0, global_map=g, robots=robots, task=TaskSpec())


@pytest.mark.parametrize("costs", ["euclidean", "geodesic"])
@pytest.mark.parametrize("ordering", ["two_opt", "reference"])
def test_plan_covers_every_cluster(costs: str, ordering: str) -> None:
    inp = _input()
    p = make_planner("hungarian", costs=costs, ordering=ordering)
    p.reset(n_robots=2, shape=inp.shape, rng=0)
    plan = p.plan(inp)
    reps = sorted(c.representative for c in inp.frontiers)
    got = sorted(w for wps in plan.waypoints.values() for w in wps)
    assert got == reps
    # the left robot takes the left frontier first
    assert plan.waypoints[0][0][1] < 20 and plan.waypoints[1][0][1] > 20


def test_no_frontiers_means_no_change() -> None:
    g = np.zeros((10, 10), dtype=np.int8)
    robots = (RobotState(id=0, position=(5, 5), heading=0.0, spec=RobotSpec()),)
    plan = Hungarian().plan(CoordinationInput(step=0, global_map=g, robots=robots))
    assert plan.waypoints == {}


def test_bad_options_raise() -> None:
    with pytest.raises(ValueError, match="costs"):
        Hungarian(costs="manhattan")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="ordering"):
        Hungarian(ordering="3-opt")  # type: ignore[arg-type]


def test_reference_ordering_starts_at_the_nearest_assigned_cluster() -> None:
    base = _input()
    g = np.array(base.global_map)
    g[9, 5:35] = UNKNOWN  # the top wall unknown: a long frontier, several clusters per robot
    inp = CoordinationInput(step=0, global_map=g, robots=base.robots)
    assert len(inp.frontiers) >= 4
    p = Hungarian(ordering="reference")
    p.reset(n_robots=2, shape=inp.shape, rng=0)
    plan = p.plan(inp)
    for robot in inp.robots:
        wps = plan.waypoints[robot.id]
        assert len(wps) >= 2
        d = [np.hypot(r - robot.position[0], c - robot.position[1]) for r, c in wps]
        assert d[0] == min(d)
