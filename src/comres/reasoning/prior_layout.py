"""The building layout a prior is grounded against (corridor band, depth, sides, region types)
and the fields of a prior's terms on it.

See :mod:`comres.reasoning.prior` for the conventions. Everything here is derived from the
(partially known) belief grid and the robots' start cells, never from the ground truth, unless a
caller passes a known corridor band as a hint (the target sampler does, from ``World``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any, Literal

import numpy as np
from scipy import ndimage

from comres.navigation.astar import passable_components
from comres.world.cells import FREE, OCCUPIED, UNKNOWN, Position

__all__ = ["Layout", "infer_layout", "pool_field", "positive_field", "ramp", "type_field"]

Axis = Literal["horizontal", "vertical"]


def ramp(x: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """0 below ``lo``, 1 above ``hi``, linear in between (float32)."""
    out: np.ndarray = np.clip((np.asarray(x, np.float32) - lo) / (hi - lo), 0.0, 1.0)
    return out.astype(np.float32)


@dataclass(frozen=True, eq=False)
class Layout:
    """Corridor axis and band, depth origin and the grid they were read from.

    Attributes
    ----------
    grid : (H, W) ndarray of int8
    axis : {"horizontal", "vertical"}
        Direction the corridor runs in ("horizontal" = along the columns).
    band : (lo, hi)
        Cross-axis extent of the corridor: rows ``lo..hi-1`` (horizontal) or cols (vertical).
    origin : float
        Along-axis coordinate of the starts' centroid (col for horizontal).
    source : {"hint", "map", "geometry"}
    notes : tuple of str
        Warnings about how the layout was guessed.
    """

    grid: np.ndarray
    axis: Axis
    band: tuple[int, int]
    origin: float
    source: str
    notes: tuple[str, ...] = ()

    @property
    def shape(self) -> tuple[int, int]:
        """``(H, W)``."""
        return (int(self.grid.shape[0]), int(self.grid.shape[1]))

    @property
    def perpendicular_sides(self) -> tuple[str, str]:
        """The sides across the corridor (rooms lie there)."""
        return ("top", "bottom") if self.axis == "horizontal" else ("left", "right")

    @cached_property
    def along(self) -> np.ndarray:
        """``(H, W)`` along-axis coordinate (col for a horizontal corridor)."""
        rows, cols = np.indices(self.shape, dtype=np.float32)
        return cols if self.axis == "horizontal" else rows

    @cached_property
    def cross(self) -> np.ndarray:
        """``(H, W)`` cross-axis coordinate (row for a horizontal corridor)."""
        rows, cols = np.indices(self.shape, dtype=np.float32)
        return rows if self.axis == "horizontal" else cols

    @property
    def length(self) -> int:
        """Number of cells along the axis."""
        return self.shape[1] if self.axis == "horizontal" else self.shape[0]

    @cached_property
    def depth(self) -> np.ndarray:
        """``(H, W)`` float32 in [0, 1]: distance along the axis from the starts, scaled by the
        farther grid border."""
        reach = max(self.origin, self.length - 1 - self.origin, 1.0)
        out: np.ndarray = np.clip(np.abs(self.along - self.origin) / reach, 0, 1)
        return out.astype(np.float32)

    @cached_property
    def corridor(self) -> np.ndarray:
        """``(H, W)`` bool: the corridor band."""
        lo, hi = self.band
        out: np.ndarray = (self.cross >= lo) & (self.cross < hi)
        return out

    @cached_property
    def possible(self) -> np.ndarray:
        """``(H, W)`` bool: cells a target can still be on: the known free cells and the unknown
        ones connected to them (unknown space sealed off by known walls is out of reach)."""
        labels = passable_components(self.grid)  # what the robots' A* can reach, unknown passable
        ids = np.unique(labels[self.grid == FREE])
        out: np.ndarray = np.isin(labels, ids[ids > 0])
        return out if out.any() else self.grid != OCCUPIED

    @cached_property
    def room_span(self) -> tuple[float, float]:
        """Along-axis extent of the possible cells off the corridor (where rooms can be)."""
        along = self.along[self.possible & ~self.corridor]
        if along.size == 0:
            return 0.0, float(self.length - 1)
        return float(along.min()), float(along.max())

    def depth_field(self, word: str, within: np.ndarray | None = None) -> np.ndarray:
        """Fuzzy membership of a depth word: deep, far (end), mid(dle), near (the entrance),
        front (the nearer half, "before the middle"). The far end is that of the possible
        cells of ``within`` (``(H, W)`` bool, the region the word qualifies) when given: "the
        last rooms" are the last ones wherever the rooms stop. "last" is the single last room:
        see :meth:`last_room`."""
        if word == "last":
            return self.last_room(within)
        d = self.depth
        if word == "far" and within is not None:
            # the corridor's end and the rooms' are each where that part stops: "the far end"
            # of the rooms and the corridor is the last rooms and the corridor's end (rooms
            # end before the corridor does: measured together, the last rooms were not quite
            # at "the far end", and "skip the far end" left part of them)
            support = within & self.possible
            d = d.copy()
            for part in (self.corridor, ~self.corridor):
                inside = support & part
                top = float(d[inside].max()) if inside.any() else 0.0
                if top > 0.0:
                    d[part] = np.clip(d[part] / top, 0.0, 1.0)
        if word == "deep":  # the farther half: membership 0.5 at half the depth
            return ramp(d, 0.4, 0.6)
        if word == "front":
            return 1.0 - ramp(d, 0.4, 0.6)
        if word == "far":
            return ramp(d, 0.7, 0.85)
        if word == "mid":
            return 1.0 - ramp(np.abs(d - 0.5), 0.15, 0.3)
        if word == "near":
            return 1.0 - ramp(d, 0.2, 0.4)
        raise ValueError(f"unknown depth word {word!r}")

    def last_room(self, within: np.ndarray | None = None) -> np.ndarray:
        """``(H, W)`` float32: "the last room" of ``within`` (the region it qualifies, or
        every possible cell): the room, a connected part of the possible cells off the
        corridor, whose deepest cell is the deepest (rooms on both sides at that depth are
        each one), and the far end of the corridor's part of ``within``. A room not yet seen
        whole may be joined to unknown space: it is then that space too."""
        region = self.possible if within is None else within & self.possible
        far = self.depth_field("far", region)
        rooms = region & ~self.corridor
        labels, n = ndimage.label(rooms)
        if n == 0:
            return far
        deepest = ndimage.maximum(self.depth, labels, index=np.arange(1, n + 1))
        # (a few cells of slack: two rooms facing each other across the corridor)
        last = np.flatnonzero(deepest >= deepest.max() - 3.0 / max(self.length, 1)) + 1
        out = np.where(self.corridor, far, np.isin(labels, last))
        return out.astype(np.float32)

    def hand_side(self, hand: str) -> str | None:
        """The side (top, bottom, left, right) on the ``hand`` ("left" / "right") of someone
        walking down the corridor from the starts. Across a vertical corridor left and right
        are sides already; along a horizontal one the walker faces the far end, and with the
        starts in the middle third of the corridor, where both ends are deep, there is no
        answer (None)."""
        if hand not in ("left", "right"):
            raise ValueError(f"unknown hand {hand!r}")
        if self.axis == "vertical":
            return hand
        near_end = min(self.origin, self.length - 1 - self.origin)
        if near_end > self.length / 3:
            return None
        east = self.origin < (self.length - 1) / 2  # walking towards higher columns
        left, right = ("top", "bottom") if east else ("bottom", "top")
        return left if hand == "left" else right

    def end_terms(self, side: str) -> tuple[str, ...]:
        """The prior terms of the corridor's end on ``side`` ("the west end of the hallway"):
        ``("D:near",)`` for the starts' own end, the far depth on that side for the other
        (the side picks one end when the starts are in the middle); a side across the
        corridor is that side."""
        if side not in ("top", "bottom", "left", "right"):
            raise ValueError(f"unknown side {side!r}")
        if side in self.perpendicular_sides:
            return (f"S:{side}",)
        end = 0.0 if side in ("left", "top") else float(self.length - 1)
        reach = max(self.origin, self.length - 1 - self.origin, 1.0)
        share = abs(end - self.origin) / reach
        if share < 0.5:
            return ("D:near",)
        return ("D:far" if share >= 0.85 else "D:deep", f"S:{side}")

    def side_field(self, side: str, *, in_corridor: bool = False) -> np.ndarray:
        """Membership of a side; across the axis: beyond the band (its half when
        ``in_corridor``); along the axis: that half of the grid."""
        if side in self.perpendicular_sides:
            lo, hi = self.band
            low_side = side in ("top", "left")
            cut = (lo + hi) / 2.0 if in_corridor else (lo if low_side else hi)
            m = self.cross < cut if low_side else self.cross >= cut
            return m.astype(np.float32)
        if side not in ("top", "bottom", "left", "right"):
            raise ValueError(f"unknown side {side!r}")
        n = self.shape[0] if side in ("top", "bottom") else self.shape[1]
        rows, cols = np.indices(self.shape, dtype=np.float32)
        coord = (rows if side in ("top", "bottom") else cols) / max(n - 1, 1)
        high = ramp(coord, 0.45, 0.55)
        return high if side in ("bottom", "right") else 1.0 - high

    def describe(self) -> str:
        """One line in (row, col) words."""
        lo, hi = self.band
        how = {"hint": "given", "map": "read from the map", "geometry": "guessed from geometry"}
        if self.axis == "horizontal":
            return (
                f"corridor = rows {lo}-{hi - 1} running left-right ({how[self.source]}); depth "
                f"grows along the columns away from the robots' start near col {self.origin:.0f}"
            )
        return (
            f"corridor = cols {lo}-{hi - 1} running top-bottom ({how[self.source]}); depth "
            f"grows along the rows away from the robots' start near row {self.origin:.0f}"
        )


def _run(line: np.ndarray, i: int) -> tuple[int, int, bool]:
    """Free run of a 1-D belief line containing index ``i``: (lo, hi, closed by walls/border)."""
    blocked = np.flatnonzero(line != FREE)
    before = blocked[blocked < i]
    after = blocked[blocked > i]
    lo = int(before[-1]) + 1 if before.size else 0
    hi = int(after[0]) if after.size else len(line)
    closed_lo = lo == 0 or line[lo - 1] == OCCUPIED
    closed_hi = hi == len(line) or line[hi] == OCCUPIED
    return lo, hi, bool(closed_lo and closed_hi)


def _parse_hint(hint: Any) -> tuple[Axis, int, int]:
    if isinstance(hint, Mapping):
        axis = hint.get("axis", "horizontal")
        lo, hi = hint.get("band", hint.get("rows", (None, None)))
        vals = (axis, lo, hi)
    elif isinstance(hint, Sequence) and len(hint) == 2:
        vals = ("horizontal", hint[0], hint[1])
    elif isinstance(hint, Sequence) and len(hint) == 3:
        vals = (hint[0], hint[1], hint[2])
    else:
        raise ValueError(f"corridor_hint must be (row0, row1) or (axis, lo, hi), got {hint!r}")
    axis, lo, hi = vals
    if axis not in ("horizontal", "vertical") or lo is None or hi is None or int(hi) <= int(lo):
        raise ValueError(f"corridor_hint must be (row0, row1) or (axis, lo, hi), got {hint!r}")
    return axis, int(lo), int(hi)


def _band_from_map(grid: np.ndarray, axis: Axis, rs: int, cs: int) -> tuple[int, int] | None:
    g = grid if axis == "horizontal" else grid.T
    r, c = (rs, cs) if axis == "horizontal" else (cs, rs)
    if g[r, c] != FREE:
        return None
    c_lo, c_hi, _ = _run(g[r, :], c)
    runs = [_run(g[:, k], r) for k in range(c_lo, c_hi)]
    closed = [(lo, hi) for lo, hi, ok in runs if ok]
    if closed:
        arr = np.array(closed)
        return int(np.median(arr[:, 0])), int(np.median(arr[:, 1]))
    return None


def _run_lengths(free: np.ndarray, axis: int) -> np.ndarray:
    """``(H, W)`` length of the free run through every cell along ``axis`` (0 = down the
    rows, 1 = along the columns); 0 off ``free``."""
    structure = np.zeros((3, 3), bool)
    structure[1, :] = axis == 1
    structure[:, 1] = axis == 0
    structure[1, 1] = True
    labels, _ = ndimage.label(free, structure=structure)
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    out: np.ndarray = sizes[labels]
    return out


def _seed_from_runs(
    grid: np.ndarray, pts: np.ndarray, radius: int, min_run: int
) -> tuple[int, int, Axis] | None:
    """The cell near the starts on the longest free run, and that run's direction.

    Several robots at an entrance often straddle a doorway, where the run through the median
    start is the way into a room, not the corridor. Among the known free cells within
    ``radius`` (Chebyshev) of any start, the corridor is the longest straight free run; it is
    trusted once it is at least ``min_run`` cells (longer than one sensor cone) and twice the
    longest run across it, measured on the free space eroded by one cell.
    """
    # eroded once: a doorway (two cells wide) no longer joins a room to the corridor, so
    # aligned doors do not make a long run across it
    free = ndimage.binary_erosion(grid == FREE, structure=np.ones((3, 3), bool))
    near = np.zeros_like(free)
    for r, c in np.round(pts).astype(int):
        near[max(0, r - radius) : r + radius + 1, max(0, c - radius) : c + radius + 1] = True
    cand = free & near
    if not cand.any():
        return None
    along_c = np.where(cand, _run_lengths(free, 1), 0)
    along_r = np.where(cand, _run_lengths(free, 0), 0)
    best_h, best_v = int(along_c.max()), int(along_r.max())
    if best_h >= max(min_run, 2 * best_v):
        axis: Axis = "horizontal"
        runs = along_c
    elif best_v >= max(min_run, 2 * best_h):
        axis = "vertical"
        runs = along_r
    else:
        return None
    rows, cols = np.nonzero(runs == runs.max())
    cen = pts.mean(axis=0)
    k = int(np.argmin((rows - cen[0]) ** 2 + (cols - cen[1]) ** 2))
    return int(rows[k]), int(cols[k]), axis


def infer_layout(grid: np.ndarray, starts: Sequence[Position], corridor_hint: Any = None) -> Layout:
    """Corridor axis and band through the starts (see the module docstring of ``prior``).

    Raises
    ------
    ValueError
        A start outside the grid or a malformed ``corridor_hint``.
    """
    h, w = int(grid.shape[0]), int(grid.shape[1])
    notes: list[str] = []
    pts = np.array(starts, dtype=float).reshape(-1, 2)
    if pts.size and ((pts < 0).any() or (pts[:, 0] >= h).any() or (pts[:, 1] >= w).any()):
        raise ValueError(f"start positions {list(starts)} lie outside the {h}x{w} grid")
    if not pts.size:
        notes.append("no start positions given: depth is measured from the grid centre")
        pts = np.array([[(h - 1) / 2.0, (w - 1) / 2.0]])
    rs, cs = round(float(np.median(pts[:, 0]))), round(float(np.median(pts[:, 1])))
    cen_r, cen_c = float(pts[:, 0].mean()), float(pts[:, 1].mean())
    axis: Axis
    if corridor_hint is not None:
        axis, lo, hi = _parse_hint(corridor_hint)
        origin = cen_c if axis == "horizontal" else cen_r
        return Layout(grid, axis, (lo, hi), origin, "hint", tuple(notes))
    axis_m: Axis | None = None
    seed = _seed_from_runs(grid, pts, radius=5, min_run=12)
    if seed is not None:
        rs, cs, axis_m = seed
    # without evidence from the map the corridor runs towards the farther grid border
    geometry_axis: Axis = (
        "horizontal" if max(cen_c, w - 1 - cen_c) >= max(cen_r, h - 1 - cen_r) else "vertical"
    )
    axis = geometry_axis if axis_m is None else axis_m
    band = _band_from_map(grid, axis, rs, cs)
    if axis_m is not None and band is None:
        # a long run with no walls across it is only where the sensor cones pointed (a wide
        # corridor seen across at step 0): walls across the other axis are better evidence,
        # and without any walls the geometry decides
        other: Axis = "vertical" if axis_m == "horizontal" else "horizontal"
        across = _band_from_map(grid, other, rs, cs)
        n_other = h if other == "horizontal" else w
        if across is not None and across[0] > 0 and across[1] < n_other:  # walls, not borders
            axis, axis_m, band = other, other, across
        else:
            axis_m = None
            axis = geometry_axis
    source = "map" if (band is not None and axis_m is not None) else "geometry"
    cross_pts = pts[:, 0] if axis == "horizontal" else pts[:, 1]
    if band is None:
        # Nothing closed by walls yet: the known free run across the starts, at least +-2.
        g = grid if axis == "horizontal" else grid.T
        r, c = (rs, cs) if axis == "horizontal" else (cs, rs)
        lo, hi = (r - 2, r + 3)
        if g[r, c] == FREE:
            run_lo, run_hi, _ = _run(g[:, c], r)
            lo, hi = min(lo, run_lo), max(hi, run_hi)
        band = (lo, hi)
    n_cross = h if axis == "horizontal" else w
    lo, hi = band
    if source != "map":  # a guessed band holds the starts; one read off walls stays as read
        lo, hi = min(lo, int(cross_pts.min())), max(hi, int(cross_pts.max()) + 1)
    lo, hi = max(0, lo), min(n_cross, hi)
    origin = cen_c if axis == "horizontal" else cen_r
    return Layout(grid, axis, (lo, hi), origin, source, tuple(notes))


def _dead_ends(lay: Layout) -> np.ndarray:
    """1 on known dead-end areas (off-corridor free components with one opening to the
    corridor and no frontier), 0.5 on unknown off-corridor cells (possible dead ends)."""
    grid = lay.grid
    free = grid == FREE
    unknown = grid == UNKNOWN
    off = free & ~lay.corridor
    out = np.where(unknown & ~lay.corridor, 0.5, 0.0).astype(np.float32)
    labels, n = ndimage.label(off)
    if n == 0:
        return out
    cross4 = ndimage.generate_binary_structure(2, 1)
    near_unknown = ndimage.binary_dilation(unknown, structure=cross4)
    has_frontier = np.bincount(labels[near_unknown & off], minlength=n + 1) > 0
    contact = free & lay.corridor & ndimage.binary_dilation(off, structure=cross4)
    seg, n_seg = ndimage.label(contact, structure=np.ones((3, 3), bool))
    owner = ndimage.maximum_filter(labels, size=3)
    pairs = np.unique(np.stack([seg[contact], owner[contact]], axis=1), axis=0)
    openings = np.bincount(pairs[:, 1], minlength=n + 1) if n_seg else np.zeros(n + 1, int)
    dead = (openings == 1) & ~has_frontier
    dead[0] = False
    out[dead[labels]] = 1.0
    return out


def type_field(name: str, lay: Layout) -> np.ndarray:
    """Membership of a region type: corridor, rooms, corners, deadends."""
    if name == "corridor":
        return lay.corridor.astype(np.float32)
    if name == "rooms":
        return (~lay.corridor).astype(np.float32)
    if name == "corners":  # the ends of where rooms can be, not of the grid
        lo, hi = lay.room_span
        a = (lay.along - lo) / max(hi - lo, 1.0)
        ends = np.maximum(1.0 - ramp(a, 0.15, 0.25), ramp(a, 0.75, 0.85))
        return (ends * (~lay.corridor)).astype(np.float32)
    if name == "deadends":
        return _dead_ends(lay)
    raise ValueError(f"unknown region type {name!r}")


def pool_field(terms: list[str], lay: Layout, within: np.ndarray | None = None) -> np.ndarray:
    """``(H, W)`` float32 fuzzy field of one pooled set of terms (the rules are in
    :mod:`comres.reasoning.prior`); a far end is that of the region the terms name, cut to
    ``within`` ((H, W) bool) when given."""
    where = [t[1:] for t in terms if t.startswith("@")]
    if where:  # a corridor's locator: the stretch of the corridor alongside those rooms
        own = pool_field([t for t in terms if not t.startswith("@")], lay)
        beside = lay.along[pool_field(where, lay) >= 0.5]
        return own * np.isin(lay.along, beside).astype(np.float32)
    base = {t[2:] for t in terms if t in ("T:corridor", "T:rooms")}
    quals = {t[2:] for t in terms if t in ("T:corners", "T:deadends")}
    sides = {t[2:] for t in terms if t.startswith("S:")}
    perp = sides & set(lay.perpendicular_sides)
    if not base and not quals and ("F:depth" in terms or ("F:rel" in terms and not perp)):
        base = {"corridor"}
    out = np.ones(lay.shape, np.float32)
    if base:
        out *= np.maximum.reduce([type_field(b, lay) for b in sorted(base)])
    for q in sorted(quals):
        out *= type_field(q, lay)
    in_corr = base == {"corridor"}
    if perp:
        out *= np.maximum.reduce([lay.side_field(s, in_corridor=in_corr) for s in sorted(perp)])
    # the far end is that of the rooms or corridor named, not of a half of the grid: "the rooms
    # on the left at the end" starting at the left end names nothing
    region = out > 0 if within is None else (out > 0) & within
    par = sides - perp
    if par:
        out *= np.maximum.reduce([lay.side_field(s, in_corridor=in_corr) for s in sorted(par)])
    depths = sorted({t[2:] for t in terms if t.startswith("D:")})
    if depths:
        out *= np.maximum.reduce([lay.depth_field(d, region) for d in depths])
    return out


def positive_field(items: list[list[str]], lay: Layout) -> np.ndarray:
    """The field of a group's positive items (their terms each): one pool of all their terms,
    except that items naming a region type each ("the corridor and the bottom rooms") are
    alternatives, every one with the group's other items as shared qualifiers."""
    if not items:
        return np.ones(lay.shape, np.float32)
    typed = [t for t in items if any(x.startswith("T:") for x in t)]
    if len(typed) < 2:
        return pool_field([x for t in items for x in t], lay)
    shared = [x for t in items if t not in typed for x in t]
    # what follows the last type word qualifies the whole list: "rooms and corners at the
    # bottom", "the corridor and the rooms near the far end"
    last = typed[-1]
    # (a corridor's locator, "@" terms, belongs to its corridor: "the bottom rooms and the
    # corridor near the far rooms" is all the bottom rooms)
    cut = max(k for k, x in enumerate(last) if x.startswith(("T:", "@"))) + 1
    tail = last[cut:]
    typed[-1] = last[:cut]

    def qualified(t: list[str]) -> list[str]:
        # ... but not an item that says its own depth or side: "the top rooms near the
        # entrance and the bottom rooms at the far end" keeps the top rooms near it
        own = {x[:2] for x in t if x.startswith(("D:", "S:"))}
        if t is typed[-1]:
            own = set()
        drop = own | ({"F:"} if "D:" in own else set())
        if "T:corridor" in t and "T:rooms" not in t:
            drop.add("S:")  # "the passage and the offices on its north side": theirs only
        return t + shared + [x for x in tail if x[:2] not in drop]

    return np.maximum.reduce([pool_field(qualified(t), lay) for t in typed])
