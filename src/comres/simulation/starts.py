"""Default start cells and search targets (seeded)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from comres.navigation.astar import distance_field
from comres.planners.base import RobotSpec
from comres.world.cells import FREE, Position
from comres.world.world import World

__all__ = ["default_starts", "default_target", "episode_default_target", "team_default_starts"]


def default_starts(world: World, n: int, *, min_gap: float = 2.0) -> list[Position]:
    """The team clustered at the world's entrance, as in the paper.

    Cells are taken in order of geodesic distance from the entrance (ties row-major), each at
    least ``min_gap`` cells (Euclidean) from those already taken. Deterministic.
    """
    if n < 1:
        raise ValueError(f"a team needs at least one robot, got {n}")
    entrance = world.entrance
    if entrance is None or not world.reachable[entrance]:
        cols = np.nonzero(world.reachable.any(axis=0))[0]
        c = int(cols[0])
        rows = np.nonzero(world.reachable[:, c])[0]
        entrance = (int(rows[len(rows) // 2]), c)
    belief = np.where(world.reachable, FREE, np.int8(100)).astype(np.int8)
    dist = distance_field(belief, [entrance], unknown_passable=False)
    flat = np.flatnonzero(dist.ravel() >= 0)
    order = flat[np.argsort(dist.ravel()[flat], kind="stable")]
    w = world.shape[1]
    chosen: list[Position] = []
    for f in order:
        p = (int(f // w), int(f % w))
        if all((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 >= min_gap**2 for q in chosen):
            chosen.append(p)
            if len(chosen) == n:
                return chosen
    raise ValueError(f"cannot place {n} robots {min_gap} cells apart in the reachable space")


def default_target(
    world: World,
    rng: np.random.Generator,
    *,
    starts: Sequence[Position] = (),
    min_distance: float = 0.0,
) -> Position:
    """A seeded reachable free cell, inside a room when the world knows its rooms.

    Cells closer than ``min_distance`` (Euclidean, cells) to every start are avoided when any
    other cell qualifies, so the target is not seen from the start.
    """
    mask = world.reachable.copy()
    if world.rooms:
        in_room = np.zeros_like(mask)
        for room in world.rooms:
            in_room[room.row0 : room.row1, room.col0 : room.col1] = True
        if (mask & in_room).any():
            mask &= in_room
    if starts and min_distance > 0:
        rows, cols = np.indices(mask.shape)
        far = np.ones_like(mask)
        for r, c in starts:
            far &= (rows - r) ** 2 + (cols - c) ** 2 >= min_distance**2
        if (mask & far).any():
            mask &= far
    cells = np.flatnonzero(mask.ravel())
    f = int(rng.choice(cells))
    return (f // world.shape[1], f % world.shape[1])


def team_default_starts(world: World, specs: Sequence[RobotSpec]) -> list[Position]:
    """The start cells of an episode without given ones: :func:`default_starts` for the team,
    at least the team's largest safety distance (and 2 cells) apart."""
    return default_starts(world, len(specs), min_gap=max(2.0, max(s.d_safe for s in specs)))


def episode_default_target(
    world: World, seed: int, starts: Sequence[Position], specs: Sequence[RobotSpec]
) -> Position:
    """The search target of an episode without a given one: :func:`default_target` drawn
    with the episode seed's target stream, farther than the team's largest sensor range
    from every start when it can be (what :class:`~comres.simulation.episode.Simulator`
    uses, so a caller can know the target before the episode)."""
    rng = np.random.default_rng(np.random.SeedSequence(seed).spawn(3)[1])
    reach = max(s.sensor_range for s in specs)
    return default_target(world, rng, starts=starts, min_distance=reach + 1)
