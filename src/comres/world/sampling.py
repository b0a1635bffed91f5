"""Seeded start and target sampling on any :class:`~comres.world.world.World`, and validation of
user-given starts and targets.

Starts are either **clustered** at an entrance, as in the paper and the reference (the whole
team within a few cells of one another at the building's entrance), or **spread** over the
reachable free space (pairwise at least ``min_separation`` apart, as the reference's random
spawner). Targets lie on reachable free cells (always observable), optionally inside a region
mask, and away from the starts so that a search does not end at step 0.

Every function takes ``rng`` (a :class:`numpy.random.Generator` or a seed); there is no global
random state. Positions are ``(row, col)`` with row 0 at the top.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Sequence
from typing import Literal

import numpy as np

from comres.world.cells import Position
from comres.world.world import World

__all__ = [
    "sample_starts",
    "sample_target",
    "validate_starts",
    "validate_target",
]

StartMode = Literal["entrance", "spread"]
_NEIGHBOURS = ((-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1))


def _rng(rng: np.random.Generator | int | None) -> np.random.Generator:
    return rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)


def _bfs_order(
    mask: np.ndarray, seed: Position, limit: int | None = None, max_depth: int | None = None
) -> list[Position]:
    """Cells of ``mask`` in 8-connected BFS order from ``seed``.

    At most ``limit`` cells, and only those at most ``max_depth`` moves away.
    """
    h, w = mask.shape
    seen = np.zeros_like(mask, dtype=bool)
    seen[seed] = True
    order: list[Position] = []
    queue: deque[tuple[int, int, int]] = deque([(seed[0], seed[1], 0)])
    while queue:
        r, c, depth = queue.popleft()
        order.append((r, c))
        if limit is not None and len(order) >= limit:
            break
        if max_depth is not None and depth >= max_depth:
            continue
        for dr, dc in _NEIGHBOURS:
            rr, cc = r + dr, c + dc
            if 0 <= rr < h and 0 <= cc < w and mask[rr, cc] and not seen[rr, cc]:
                seen[rr, cc] = True
                queue.append((rr, cc, depth + 1))
    return order


def _far_enough(cell: Position, placed: Sequence[Position], min_sep: float) -> bool:
    return all((cell[0] - p[0]) ** 2 + (cell[1] - p[1]) ** 2 >= min_sep**2 for p in placed)


def sample_starts(
    world: World,
    n_robots: int,
    rng: np.random.Generator | int | None = None,
    *,
    mode: StartMode = "entrance",
    entrance: Position | None = None,
    d_safe: float = 1.0,
    min_separation: float | None = None,
    entrance_radius: int = 4,
) -> list[Position]:
    """Sample ``n_robots`` distinct start cells on the world's reachable free space.

    Parameters
    ----------
    world : World
    n_robots : int
        Team size (>= 1).
    rng : numpy.random.Generator or int, optional
    mode : {"entrance", "spread"}
        ``"entrance"``: pick an anchor among the reachable free cells within ``entrance_radius``
        steps (8-connected) of the entrance, then place the team on the nearest cells in BFS
        order from the anchor, pairwise at least ``min_separation`` apart (default
        ``max(2, d_safe)``: the reference's fixed starts are 2–3 cells apart). The entrance is
        ``entrance``, else ``world.entrance``, else a random reachable free cell (a loaded map
        has no known entrance). ``"spread"``: uniform random reachable free cells pairwise at
        least ``min_separation`` apart (default ``max(5, d_safe)``, the reference spawner).
    d_safe : float
        Safety distance in cells; starts are never closer.
    min_separation : float, optional
        Minimum Euclidean distance between two starts in cells.
    entrance_radius : int
        Geodesic jitter of the anchor around the entrance in cells.

    Returns
    -------
    list of (row, col)

    Raises
    ------
    ValueError
        Bad count or mode, an entrance outside the reachable free space, or no room for the team.
    """
    if int(n_robots) != n_robots or n_robots < 1:
        raise ValueError(f"n_robots must be a whole number >= 1, got {n_robots}")
    n = int(n_robots)
    if mode not in ("entrance", "spread"):
        raise ValueError(f"unknown start mode {mode!r} (use 'entrance' or 'spread')")
    if entrance_radius < 0:
        raise ValueError(f"entrance_radius must be >= 0, got {entrance_radius}")
    gen = _rng(rng)
    reach = world.reachable
    cells = np.argwhere(reach)
    if mode == "spread":
        sep = max(5.0, d_safe) if min_separation is None else max(min_separation, d_safe)
        return _spread(cells, n, sep, gen)
    sep = max(2.0, d_safe) if min_separation is None else max(min_separation, d_safe)
    given = entrance if entrance is not None else world.entrance
    if given is None:
        pick = cells[int(gen.integers(len(cells)))]
        ent: Position = (int(pick[0]), int(pick[1]))
    else:
        ent = (int(given[0]), int(given[1]))
        _check_cell(world, ent, "entrance")
    area = max(64, n * int(np.ceil(sep + 1)) ** 2 * 4)
    candidates = _bfs_order(reach, ent, max_depth=entrance_radius)
    anchor = candidates[int(gen.integers(len(candidates)))]
    placed: list[Position] = []
    for cell in _bfs_order(reach, anchor, limit=area):
        if _far_enough(cell, placed, sep):
            placed.append(cell)
            if len(placed) == n:
                return placed
    # the neighbourhood was too small: continue over the whole region
    for cell in _bfs_order(reach, anchor):
        if cell not in placed and _far_enough(cell, placed, sep):
            placed.append(cell)
            if len(placed) == n:
                return placed
    raise ValueError(
        f"no room for {n} robots {sep:g} cells apart in the reachable region of {world.name}"
    )


def _spread(cells: np.ndarray, n: int, sep: float, gen: np.random.Generator) -> list[Position]:
    order = gen.permutation(len(cells))
    placed: list[Position] = []
    for idx in order[: max(5000, 4 * n)]:
        cell = (int(cells[idx, 0]), int(cells[idx, 1]))
        if _far_enough(cell, placed, sep):
            placed.append(cell)
            if len(placed) == n:
                return placed
    raise ValueError(f"cannot spread {n} robots {sep:g} cells apart over the reachable region")


def sample_target(
    world: World,
    rng: np.random.Generator | int | None = None,
    *,
    region: np.ndarray | None = None,
    starts: Sequence[Position] = (),
    min_start_distance: float = 0.0,
) -> Position:
    """Sample a search target on a reachable free cell (hence observable).

    Parameters
    ----------
    world : World
    rng : numpy.random.Generator or int, optional
    region : (H, W) ndarray of bool, optional
        Restrict the target to this mask (e.g. the region a prior names).
    starts : sequence of (row, col)
        Start cells; the target is never on one.
    min_start_distance : float
        Minimum Euclidean distance in cells from every start (0 = only not on a start).

    Raises
    ------
    ValueError
        A region of the wrong shape, or no candidate cell left.
    """
    gen = _rng(rng)
    cand = world.reachable.copy()
    if region is not None:
        reg = np.asarray(region, dtype=bool)
        if reg.shape != world.shape:
            raise ValueError(f"region mask has shape {reg.shape}, the map is {world.shape}")
        cand &= reg
        if not cand.any():
            raise ValueError("the target region contains no reachable free cell")
    if starts:
        rr, cc = np.indices(world.shape)
        for r, c in starts:
            d2 = (rr - r) ** 2 + (cc - c) ** 2
            cand &= d2 >= max(min_start_distance**2, 1e-9)
    cells = np.argwhere(cand)
    if len(cells) == 0:
        raise ValueError(
            f"no target cell at least {min_start_distance:g} cells from the starts"
            + (" inside the region" if region is not None else "")
        )
    r, c = cells[int(gen.integers(len(cells)))]
    return (int(r), int(c))


def _check_cell(world: World, cell: Position, what: str) -> None:
    r, c = cell
    h, w = world.shape
    if not (0 <= r < h and 0 <= c < w):
        raise ValueError(f"{what} {cell} lies outside the {h}x{w} map")
    if not world.free[r, c]:
        raise ValueError(f"{what} {cell} is inside a wall")
    if not world.reachable[r, c]:
        raise ValueError(f"{what} {cell} lies outside the kept (reachable) free region")


def validate_starts(
    world: World, starts: Sequence[Sequence[int]], *, d_safe: float | Sequence[float] = 1.0
) -> list[Position]:
    """Check user-given starts; returns them as ``(row, col)`` int tuples.

    Each start must lie in the map, on a free cell of the kept (reachable) region, on its own
    cell, and at least ``d_safe`` from every other start (per robot: the larger of the pair).

    Raises
    ------
    ValueError
        Naming the first bad start.
    """
    out: list[Position] = []
    for i, s in enumerate(starts):
        if len(s) != 2:
            raise ValueError(f"start {i} must be (row, col), got {tuple(s)!r}")
        if any(int(v) != v for v in s):
            raise ValueError(f"start {i} must hold whole cell indices, got {tuple(s)!r}")
        out.append((int(s[0]), int(s[1])))
    if not out:
        raise ValueError("no start positions given")
    ds = [float(d_safe)] * len(out) if isinstance(d_safe, int | float) else list(d_safe)
    if len(ds) != len(out):
        raise ValueError(f"{len(ds)} d_safe values for {len(out)} starts")
    for i, cell in enumerate(out):
        _check_cell(world, cell, f"start {i}")
    for i in range(len(out)):
        for j in range(i + 1, len(out)):
            a, b = out[i], out[j]
            if a == b:
                raise ValueError(f"starts {i} and {j} share the cell {a}")
            dist = float(np.hypot(a[0] - b[0], a[1] - b[1]))
            if dist < max(ds[i], ds[j]):
                raise ValueError(
                    f"starts {i} {a} and {j} {b} are {dist:.2f} cells apart, closer than "
                    f"d_safe {max(ds[i], ds[j]):g}"
                )
    return out


def validate_target(world: World, target: Sequence[int]) -> Position:
    """Check a user-given target; returns it as a ``(row, col)`` int tuple.

    A free target must be reachable; a wall target must be observable (a reachable free cell
    within the always-known disc), else the search could never succeed.

    Raises
    ------
    ValueError
        Outside the map, an unreachable free cell or an unobservable wall cell.
    """
    if len(target) != 2 or any(int(v) != v for v in target):
        raise ValueError(f"target must be (row, col) cell indices, got {tuple(target)!r}")
    cell = (int(target[0]), int(target[1]))
    h, w = world.shape
    if not (0 <= cell[0] < h and 0 <= cell[1] < w):
        raise ValueError(f"target {cell} lies outside the {h}x{w} map")
    if world.free[cell] and not world.reachable[cell]:
        raise ValueError(f"target {cell} is unreachable (free but outside the kept region)")
    if not world.observable[cell]:
        raise ValueError(f"target {cell} is unobservable (inside a wall, away from free space)")
    return cell
