"""``greedy``: claims by default (the stronger baseline), the uncoordinated rule on request."""

from __future__ import annotations

import numpy as np

from comres.planners.base import CoordinationInput, RobotSpec, RobotState
from comres.planners.greedy import GreedyPlanner
from comres.planners.registry import make_planner
from comres.world.cells import FREE, OCCUPIED, UNKNOWN


def _corridor() -> CoordinationInput:
    """Two robots near the left end of a corridor with unknown space at both ends."""
    g = np.full((12, 40), OCCUPIED, np.int8)
    g[4:8, 1:39] = FREE
    g[4:8, 1:4] = UNKNOWN
    g[4:8, 36:39] = UNKNOWN
    robots = (
        RobotState(0, (5, 8), 0.0, RobotSpec()),
        RobotState(1, (6, 9), 0.0, RobotSpec()),
    )
    return CoordinationInput(step=0, global_map=g, robots=robots)


def test_claims_send_the_second_robot_to_the_other_end() -> None:
    p = GreedyPlanner()
    p.reset(n_robots=2, shape=(12, 40), rng=0)
    wps = p.plan(_corridor()).waypoints
    assert wps[0][0][1] < 8 and wps[1][0][1] > 30


def test_uncoordinated_rule_sends_both_to_their_nearest() -> None:
    p = make_planner("greedy", coordinated=False)
    p.reset(n_robots=2, shape=(12, 40), rng=0)
    wps = p.plan(_corridor()).waypoints
    assert wps[0] == wps[1] and wps[0][0][1] < 8
