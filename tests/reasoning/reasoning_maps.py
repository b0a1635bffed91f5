"""Hand-made maps for the reasoning and planner tests."""

from __future__ import annotations

import numpy as np

from comres.planners.base import CoordinationInput, RobotSpec, RobotState, TaskSpec
from comres.world.cells import FREE, OCCUPIED, UNKNOWN


def tiny_grid() -> np.ndarray:
    """20 x 30: known free band rows 1-8 (cols 1-21), unknown east part and south half.

    Walls: the border, row 9 except a door at (9, 15), an enclosed unknown pocket at (3, 11)
    inside a wall ring, a pillar at (6, 5).
    """
    g = np.full((20, 30), UNKNOWN, np.int8)
    g[1:9, 1:22] = FREE
    g[0, :] = OCCUPIED
    g[:, 0] = OCCUPIED
    g[9, :] = OCCUPIED
    g[9, 15] = FREE
    g[2:5, 10:13] = OCCUPIED
    g[3, 11] = UNKNOWN
    g[6, 5] = OCCUPIED
    return g


def tiny_input(
    kind: str = "explore", prior: str | None = None, positions: tuple = ((3, 3), (5, 19))
) -> CoordinationInput:
    robots = tuple(
        RobotState(id=i, position=p, heading=0.0, spec=RobotSpec()) for i, p in enumerate(positions)
    )
    return CoordinationInput(
        step=0,
        global_map=tiny_grid(),
        robots=robots,
        task=TaskSpec(kind=kind, prior=prior),  # type: ignore[arg-type]
        start_positions=tuple(positions),
    )
