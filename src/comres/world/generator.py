"""Generator of the paper's building family: one corridor with a row of rooms on each side.

Layout rules (measured on the authors' 33 reference maps, reference-code.md §9):

- one horizontal corridor of full-width free rows, open at both borders;
- on each side a row of axis-aligned rooms behind a 1-cell wall, flush with it;
- each room has one 2-cell door onto the corridor at its centre
  (first door column = room_col0 + floor(w / 2) - 1);
- rooms on a side are separated by 3-cell walls; the first room starts at column 2 and the
  last ends at least 3 cells before the right border;
- about 55% of neighbouring room pairs are joined by a 2-cell inner opening through the divider,
  about ``min(h_a, h_b) / 2 - 1`` rows from the corridor-side edge;
- everything else is wall. The free space is one connected component.

Two presets: ``"reference"`` (the reference code's square arrays 60/100/150) and ``"paper"``
(the paper's stated sizes, read as footprints: 30x60, 60x120, 80x150 rows x cols).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from comres.world.cells import FREE, OCCUPIED
from comres.world.world import Room, World

__all__ = ["SCALES", "SCALE_ROBOTS", "ScaleParams", "generate_building"]


@dataclass(frozen=True, slots=True)
class ScaleParams:
    """Parameters of one building scale (all in cells)."""

    shape: tuple[int, int]
    corridor_width: int
    room_size: tuple[int, int]
    rooms_per_side: tuple[int, int]
    robots: int
    opening_probability: float = 0.55


SCALES: dict[str, dict[str, ScaleParams]] = {
    "reference": {
        "small": ScaleParams((60, 60), 6, (6, 10), (4, 5), 2),
        "medium": ScaleParams((100, 100), 10, (6, 13), (6, 8), 4),
        "large": ScaleParams((150, 150), 20, (6, 18), (8, 10), 6),
    },
    "paper": {
        "small": ScaleParams((30, 60), 6, (6, 10), (4, 5), 2),
        "medium": ScaleParams((60, 120), 10, (6, 13), (6, 8), 4),
        "large": ScaleParams((80, 150), 20, (6, 18), (8, 10), 6),
    },
}

#: Team size per scale, as in the paper.
SCALE_ROBOTS = {"small": 2, "medium": 4, "large": 6}


def _room_widths(params: ScaleParams, width: int, rng: np.random.Generator) -> list[int]:
    lo, hi = params.room_size
    n = int(rng.integers(params.rooms_per_side[0], params.rooms_per_side[1] + 1))
    while n >= 1:
        budget = width - 2 - 3 - 3 * (n - 1)  # start at col 2, >= 3 cells before the border
        if n * lo <= budget:
            widths = rng.integers(lo, hi + 1, size=n)
            while widths.sum() > budget:
                widths[int(np.argmax(widths))] -= 1
            return [int(x) for x in widths]
        n -= 1
    raise ValueError(f"a building {width} cells wide cannot hold a room of width {lo}")


def generate_building(
    scale: str,
    rng: np.random.Generator | int | None = None,
    *,
    preset: str = "reference",
) -> World:
    """Generate one building of the paper's family.

    Parameters
    ----------
    scale : {"small", "medium", "large"}
    rng : numpy Generator or int seed
    preset : {"reference", "paper"}
        Array sizes of the reference maps (square) or of the paper's text.

    Returns
    -------
    World
        With ``entrance`` at the corridor's left end, ``corridor_rows`` and ``rooms`` set.
    """
    if preset not in SCALES:
        raise ValueError(f"unknown preset {preset!r}; choose one of {', '.join(SCALES)}")
    if scale not in SCALES[preset]:
        raise ValueError(f"unknown scale {scale!r}; choose one of {', '.join(SCALES[preset])}")
    gen = np.random.default_rng(rng)
    params = SCALES[preset][scale]
    h, w = params.shape
    lo, hi = params.room_size
    grid = np.full((h, w), OCCUPIED, dtype=np.int8)
    cw = params.corridor_width
    c0 = (h - cw) // 2
    c1 = c0 + cw  # corridor rows c0 .. c1-1
    grid[c0:c1, :] = FREE
    max_room_h = min(hi, c0 - 1 - 1, h - (c1 + 1) - 1)
    if max_room_h < lo:
        raise ValueError(f"the {scale} {preset} array is too small for rooms of height {lo}")
    rooms: list[Room] = []
    openings = 0
    for side in ("top", "bottom"):
        widths = _room_widths(params, w, gen)
        heights = gen.integers(lo, max_room_h + 1, size=len(widths))
        col = 2
        side_rooms: list[Room] = []
        for rw, rh in zip(widths, heights, strict=True):
            if side == "top":
                r1 = c0 - 1
                r0 = r1 - int(rh)
                door_row = c0 - 1
            else:
                r0 = c1 + 1
                r1 = r0 + int(rh)
                door_row = c1
            grid[r0:r1, col : col + rw] = FREE
            d0 = col + rw // 2 - 1
            grid[door_row, d0 : d0 + 2] = FREE
            side_rooms.append(Room(r0, col, r1, col + rw, side, (d0, d0 + 1)))
            col += rw + 3
        for a, b in itertools.pairwise(side_rooms):
            if gen.random() >= params.opening_probability:
                continue
            ha, hb = a.row1 - a.row0, b.row1 - b.row0
            offset = max(0, min(ha, hb) // 2 - 1)
            if side == "top":
                o1 = c0 - 1 - offset
                o0 = o1 - 2
            else:
                o0 = c1 + 1 + offset
                o1 = o0 + 2
            grid[o0:o1, a.col1 : b.col0] = FREE
            openings += 1
        rooms.extend(side_rooms)
    _, n = ndimage.label(grid == FREE, structure=np.ones((3, 3), bool))
    if n != 1:  # cannot happen with these rules; fail loudly rather than hand out a bad map
        raise RuntimeError(f"generated building has {n} free components")
    mid = (c0 + c1) // 2
    return World(
        grid,
        name=f"{scale}-{preset}" + (f"-{rng}" if isinstance(rng, int | np.integer) else ""),
        entrance=(mid, 2),
        corridor_rows=(c0, c1),
        rooms=tuple(rooms),
        meta={"scale": scale, "preset": preset, "openings": openings, "robots": params.robots},
    )
