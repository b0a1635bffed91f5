"""What ``comres run`` and ``comres render`` share about an episode's set-up: how a map file
is loaded and where the team starts and the target lies, so both show the same episode."""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence
from pathlib import Path

from comres.planners.base import RobotSpec
from comres.world.cells import Position
from comres.world.world import World

__all__ = ["load_map_world", "robot_spec", "starts_and_target", "team_specs"]

#: Cell size at which a ``.npy`` array is taken cell for cell.
DEFAULT_CELL_SIZE = 0.4


def robot_spec(text: str) -> RobotSpec:
    """A ``RANGE,FOV_DEG,VMAX,DSAFE`` option value as a :class:`RobotSpec`."""
    parts = text.replace(" ", "").split(",")
    if len(parts) != 4:
        raise argparse.ArgumentTypeError(f"expected RANGE,FOV_DEG,VMAX,DSAFE, got {text!r}")
    try:
        rng_, fov, vmax, dsafe = float(parts[0]), float(parts[1]), int(parts[2]), float(parts[3])
        return RobotSpec(sensor_range=rng_, fov=math.radians(fov), v_max=vmax, d_safe=dsafe)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"bad robot spec {text!r}: {exc}") from None


def team_specs(specs: Sequence[RobotSpec] | None, n: int | None) -> tuple[RobotSpec, ...] | None:
    """One spec per robot: a single ``--spec`` applies to all ``n`` robots; several are kept
    as given (the episode config checks that their count is the team size)."""
    if not specs:
        return None
    if len(specs) == 1 and n is not None:
        return tuple(specs) * n
    return tuple(specs)


def load_map_world(path: Path, cell_size: float = DEFAULT_CELL_SIZE) -> World:
    """The world in a map file (a ``.npy`` array at the default cell size: cell for cell).

    Says on stderr how much free space was dropped when only the largest region was kept.
    """
    if not path.exists():
        raise ValueError(f"map file {path} does not exist")
    if path.is_dir():
        raise ValueError(
            f"map {path} is a folder: give a map file (.yaml, .png, .pgm, .json, .npy)"
        )
    try:
        if path.suffix.lower() == ".npy" and cell_size == DEFAULT_CELL_SIZE:
            return World.from_npy(path)
        from comres.world.mapfiles import load_map

        world = load_map(path, cell_size=cell_size)
    except ValueError as exc:
        if str(path) in str(exc) or path.name in str(exc):
            raise
        raise ValueError(f"map file {path}: {exc}") from None
    meta = world.meta
    if "dropped_free_cells" in meta:
        print(
            f"map {path.name}: {world.shape[0]}x{world.shape[1]} cells at "
            f"{cell_size} m; kept the largest free region, dropped "
            f"{meta.get('dropped_fraction', 0.0):.1%} of the free cells",
            file=sys.stderr,
        )
    return world


def starts_and_target(
    world: World,
    n_robots: int,
    specs: Sequence[RobotSpec] | None,
    *,
    task: str,
    seed: int,
    starts: Sequence[Position] | None = None,
    target: Position | None = None,
) -> tuple[tuple[Position, ...] | None, Position | None]:
    """Start cells and search target of an episode (None: the simulator's default).

    Given values are kept. A world with an entrance (a generated building) leaves missing
    ones to the simulator: the team at the entrance and a seeded target in a room. A world
    without one (a map file) gets seeded starts around a random reachable cell, at least the
    team's largest safety distance apart, and for a search a seeded target farther than the
    largest sensor range from every start (so it is not seen at step 0).

    Parameters
    ----------
    world : World
    n_robots : int
        Team size.
    specs : sequence of RobotSpec, optional
        Per-robot specs (None: ``n_robots`` default specs; one spec applies to all).
    task : {"explore", "search"}
    seed : int
        The episode seed.
    starts, target : optional
        User-given cells.

    Returns
    -------
    (tuple of (row, col) or None, (row, col) or None)
    """
    chosen = tuple(starts) if starts is not None else None
    if chosen is not None or world.entrance is not None:
        return chosen, target
    from comres.world.sampling import sample_starts, sample_target

    team = list(specs) if specs else [RobotSpec()]
    chosen = tuple(sample_starts(world, n_robots, seed, d_safe=max(s.d_safe for s in team)))
    if task == "search" and target is None:
        reach = max(s.sensor_range for s in team)
        target = sample_target(world, seed, starts=chosen, min_start_distance=reach + 1)
    return chosen, target
