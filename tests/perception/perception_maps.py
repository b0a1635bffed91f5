"""Hand-made maps and planner inputs for the perception tests (no simulator needed)."""

from __future__ import annotations

import math

import numpy as np

from comres.planners.base import CoordinationInput, RobotSpec, RobotState, TaskSpec
from comres.world.cells import FREE, OCCUPIED, UNKNOWN


def building(h: int = 40, w: int = 60) -> np.ndarray:
    """A corridor (rows 18..23) with two rooms above and one below, each behind a 2-cell door."""
    g = np.full((h, w), OCCUPIED, dtype=np.int8)
    g[18:24, 1 : w - 1] = FREE  # corridor
    g[8:17, 3:15] = FREE  # room A (top), wall row 17
    g[17, 8:10] = FREE  # door A
    g[8:17, 18:30] = FREE  # room B (top)
    g[17, 23:25] = FREE  # door B
    g[25:35, 10:25] = FREE  # room C (bottom), wall row 24
    g[24, 16:18] = FREE  # door C
    return g


def partial(gt: np.ndarray, max_col: int) -> np.ndarray:
    """Known = free cells left of ``max_col`` plus their 8-neighbours; the rest unknown."""
    free = gt == FREE
    seen = free.copy()
    seen[:, max_col:] = False
    grown = seen.copy()
    grown[1:, :] |= seen[:-1, :]
    grown[:-1, :] |= seen[1:, :]
    grown[:, 1:] |= seen[:, :-1]
    grown[:, :-1] |= seen[:, 1:]
    grown[1:, 1:] |= seen[:-1, :-1]
    grown[:-1, :-1] |= seen[1:, 1:]
    grown[1:, :-1] |= seen[:-1, 1:]
    grown[:-1, 1:] |= seen[1:, :-1]
    return np.where(grown, gt, UNKNOWN).astype(np.int8)


def make_input(
    grid: np.ndarray,
    positions: list[tuple[int, int]],
    *,
    kind: str = "explore",
    prior: str | None = None,
    step: int = 0,
) -> CoordinationInput:
    robots = tuple(
        RobotState(id=i, position=p, heading=i * math.pi / 2, spec=RobotSpec())
        for i, p in enumerate(positions)
    )
    return CoordinationInput(
        step=step,
        global_map=grid,
        robots=robots,
        task=TaskSpec(kind=kind, prior=prior),  # type: ignore[arg-type]
    )
