"""Validation and repair of a parsed plan against the fused map, and the per-robot fallback.

Every waypoint is checked before execution (paper: "the local controller further rejects
infeasible or unreachable waypoints"); a bad one is repaired or dropped and counted:

=================  ===========================================================================
check              action
=================  ===========================================================================
unknown robot id   the entry is dropped (only that robot's entry)
out of the grid    overshoot <= ``snap_radius``: clipped to the border, then checked as below;
                   larger: dropped (a note flags answers whose swapped axes would be in bounds)
occupied           snapped to the nearest cell within ``snap_radius`` (Euclidean) that is not
                   occupied and is reachable, preferring unknown cells; none: dropped
unreachable        (on the fused map with unknown passable, 8-connected from the robot's cell)
                   snapped like an occupied cell; none: dropped
at the robot       leading waypoints closer than 1.5 cells dropped (reached at once)
repeated           repeats within a robot's list dropped
over K             the list is cut to ``max_waypoints``
across robots      an exact duplicate is removed from the higher-id robot's list
=================  ===========================================================================

Known-free waypoints are legal (the prompt asks for unknown space); their number is recorded.
A robot left without any waypoint falls back to the nearest frontier cluster representative of
the fused map (Euclidean), preferring one no other robot is heading to; with no reachable
frontier the robot gets an empty list and the simulator's local rule takes over.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from scipy import ndimage

from comres.planners.base import REACHED_DISTANCE
from comres.world.cells import OCCUPIED, UNKNOWN, Position

if TYPE_CHECKING:
    from comres.planners.base import CoordinationInput
    from comres.reasoning.parsing import ParsedAnswer

__all__ = ["RepairCounts", "ValidatedPlan", "nearest_frontier_fallback", "summary", "validate_plan"]

_EIGHT = np.ones((3, 3), dtype=bool)
_REACHED = REACHED_DISTANCE


@dataclass
class RepairCounts:
    """What validation changed, by kind. ``repairs`` and ``dropped`` are the totals."""

    syntax: int = 0
    coerced: int = 0
    renamed_ids: int = 0
    clipped: int = 0
    occupied_snapped: int = 0
    unreachable_snapped: int = 0
    unreadable: int = 0
    unknown_robot: int = 0
    out_of_grid: int = 0
    occupied_dropped: int = 0
    unreachable_dropped: int = 0
    at_robot: int = 0
    repeated: int = 0
    over_limit: int = 0
    duplicate_across: int = 0
    unknown_frontier: int = 0
    known_free: int = 0

    @property
    def repairs(self) -> int:
        """Items changed but kept (syntax, numbers, ids, clipped or snapped waypoints)."""
        return (
            self.syntax
            + self.coerced
            + self.renamed_ids
            + self.clipped
            + self.occupied_snapped
            + self.unreachable_snapped
        )

    @property
    def dropped(self) -> int:
        """Items discarded (waypoints, robot entries, frontier ids)."""
        return (
            self.unreadable
            + self.unknown_robot
            + self.out_of_grid
            + self.occupied_dropped
            + self.unreachable_dropped
            + self.at_robot
            + self.repeated
            + self.over_limit
            + self.duplicate_across
            + self.unknown_frontier
        )

    def to_dict(self) -> dict[str, int]:
        """Plain-JSON form with the totals."""
        d = asdict(self)
        d["repairs"] = self.repairs
        d["dropped"] = self.dropped
        return d


@dataclass
class ValidatedPlan:
    """The executable plan.

    Attributes
    ----------
    waypoints : dict int -> list of (row, col)
        One entry per robot of the team (an empty list: nothing valid and no frontier).
    fallback_robots : list of int
        Robots whose waypoints come from the nearest-frontier fallback.
    counts : RepairCounts
    notes : list of str
    """

    waypoints: dict[int, list[Position]] = field(default_factory=dict)
    fallback_robots: list[int] = field(default_factory=list)
    counts: RepairCounts = field(default_factory=RepairCounts)
    notes: list[str] = field(default_factory=list)


class _Grid:
    """Per-plan cache of the checks on one fused map."""

    def __init__(self, grid: np.ndarray, snap_radius: int) -> None:
        self.grid = grid
        self.h, self.w = grid.shape
        self.labels, _ = ndimage.label(grid != OCCUPIED, structure=_EIGHT)
        r = int(snap_radius)
        dr, dc = np.mgrid[-r : r + 1, -r : r + 1]
        d2 = dr**2 + dc**2
        keep = (d2 <= r * r) & (d2 > 0)
        order = np.lexsort((dc[keep], dr[keep], d2[keep]))
        self.offsets = np.stack([dr[keep][order], dc[keep][order]], axis=1)
        self.offset_d2 = d2[keep][order]

    def inside(self, r: int, c: int) -> bool:
        return 0 <= r < self.h and 0 <= c < self.w

    def ok(self, r: int, c: int, label: int) -> bool:
        return bool(self.labels[r, c] == label) and label > 0

    def snap(self, r: int, c: int, label: int) -> Position | None:
        """Nearest cell around (r, c) in component ``label``; unknown preferred at equal range."""
        cand = self.offsets + np.array([r, c])
        inb = (cand[:, 0] >= 0) & (cand[:, 0] < self.h) & (cand[:, 1] >= 0) & (cand[:, 1] < self.w)
        cand, d2 = cand[inb], self.offset_d2[inb]
        good = self.labels[cand[:, 0], cand[:, 1]] == label
        if label <= 0 or not good.any():
            return None
        cand, d2 = cand[good], d2[good]
        unknown = self.grid[cand[:, 0], cand[:, 1]] == UNKNOWN
        best = int(np.lexsort((~unknown, d2))[0])  # stable: row-major order among ties
        return (int(cand[best, 0]), int(cand[best, 1]))


def _check_robot(
    rid: int,
    raw: list[tuple[int, int]],
    pos: Position,
    g: _Grid,
    counts: RepairCounts,
    notes: list[str],
    snap_radius: int,
) -> list[Position]:
    label = int(g.labels[pos])
    out: list[Position] = []
    for r, c in raw:
        if not g.inside(r, c):
            rr, cc = min(max(r, 0), g.h - 1), min(max(c, 0), g.w - 1)
            if max(abs(rr - r), abs(cc - c)) <= snap_radius:
                counts.clipped += 1
                r, c = rr, cc
            else:
                counts.out_of_grid += 1
                hint = " (in bounds with row and col swapped)" if g.inside(c, r) else ""
                notes.append(f"robot {rid}: dropped out-of-grid waypoint ({r}, {c}){hint}")
                continue
        if not g.ok(r, c, label):
            occupied = bool(g.grid[r, c] == OCCUPIED)
            snapped = g.snap(r, c, label)
            if snapped is None:
                if occupied:
                    counts.occupied_dropped += 1
                else:
                    counts.unreachable_dropped += 1
                kind = "occupied" if occupied else "unreachable"
                notes.append(f"robot {rid}: dropped {kind} waypoint ({r}, {c})")
                continue
            if occupied:
                counts.occupied_snapped += 1
            else:
                counts.unreachable_snapped += 1
            r, c = snapped
        if not out and (r - pos[0]) ** 2 + (c - pos[1]) ** 2 < _REACHED**2:
            counts.at_robot += 1  # would count as reached at once
            continue
        if (r, c) in out:  # a robot never needs to visit one cell twice
            counts.repeated += 1
            continue
        out.append((r, c))
    return out


def nearest_frontier_fallback(
    inp: CoordinationInput, robot_ids: list[int], claimed: set[Position]
) -> dict[int, list[Position]]:
    """Per robot the nearest reachable frontier representative of the fused map.

    Representatives closer than 1.5 cells (reached at once) are skipped. Robots are served in
    id order; a representative already ``claimed`` (by another robot's
    plan or an earlier fallback) is used only when no unclaimed one is reachable. ``claimed``
    is updated in place. A robot with no reachable frontier gets ``[]``.
    """
    out: dict[int, list[Position]] = {}
    clusters = inp.frontiers
    if not clusters:
        return {rid: [] for rid in robot_ids}
    labels, _ = ndimage.label(inp.global_map != OCCUPIED, structure=_EIGHT)
    reps = np.array([c.representative for c in clusters], dtype=np.int64)
    rep_labels = labels[reps[:, 0], reps[:, 1]]
    by_id = {r.id: r for r in inp.robots}
    for rid in robot_ids:
        pos = by_id[rid].position
        reach = rep_labels == labels[pos]
        if not reach.any():
            out[rid] = []
            continue
        d2 = ((reps - np.asarray(pos)) ** 2).sum(axis=1).astype(float)
        reach &= d2 >= _REACHED**2
        if not reach.any():
            out[rid] = []
            continue
        d2[~reach] = np.inf
        free = np.array([tuple(p) not in claimed for p in reps.tolist()])
        pick_from = d2.copy()
        if (free & reach).any():
            pick_from[~free] = np.inf
        best = int(np.argmin(pick_from))
        rep = (int(reps[best, 0]), int(reps[best, 1]))
        claimed.add(rep)
        out[rid] = [rep]
    return out


def validate_plan(
    parsed: ParsedAnswer | None,
    inp: CoordinationInput,
    *,
    max_waypoints: int = 8,
    snap_radius: int = 2,
    fallback: bool = True,
) -> ValidatedPlan:
    """Check and repair every waypoint of ``parsed``; fall back per robot where none is left.

    Parameters
    ----------
    parsed : ParsedAnswer or None
        The model's answer; ``None`` when no valid answer came (every robot falls back).
    inp : CoordinationInput
        Supplies the fused map, robot positions and frontier clusters.
    max_waypoints : int
        K; longer lists are cut.
    snap_radius : int
        Largest repair distance in cells (clipping and snapping).
    fallback : bool
        Give robots without a valid waypoint the nearest frontier (else an empty list).

    Returns
    -------
    ValidatedPlan
    """
    if max_waypoints < 1:
        raise ValueError(f"max_waypoints must be >= 1, got {max_waypoints}")
    if snap_radius < 0:
        raise ValueError(f"snap_radius must be >= 0, got {snap_radius}")
    res = ValidatedPlan()
    counts, notes = res.counts, res.notes
    team = {r.id: r for r in inp.robots}
    g = _Grid(inp.global_map, snap_radius)
    per_robot: dict[int, list[Position]] = {}
    if parsed is not None:
        counts.syntax += parsed.repaired_syntax
        counts.coerced += parsed.coerced
        counts.renamed_ids += parsed.renamed_ids
        counts.unreadable += parsed.dropped
        reps = {c.id: c.representative for c in inp.frontiers}
        for rid in sorted(parsed.waypoints):
            raw = list(parsed.waypoints[rid])
            fids = parsed.frontier_ids.get(rid, [])
            if rid not in team:
                counts.unknown_robot += 1
                notes.append(f"dropped plan for unknown robot id {rid}")
                continue
            for f in fids:
                if f in reps:
                    raw.append(reps[f])
                else:
                    counts.unknown_frontier += 1
                    notes.append(f"robot {rid}: dropped unknown frontier id {f}")
            wps = _check_robot(rid, raw, team[rid].position, g, counts, notes, snap_radius)
            if len(wps) > max_waypoints:
                counts.over_limit += len(wps) - max_waypoints
                wps = wps[:max_waypoints]
            per_robot[rid] = wps
        seen: set[Position] = set()
        for rid in sorted(per_robot):
            kept = []
            for p in per_robot[rid]:
                if p in seen:
                    counts.duplicate_across += 1
                    continue
                kept.append(p)
            seen.update(kept)
            per_robot[rid] = kept
    for wps in per_robot.values():
        counts.known_free += sum(1 for r, c in wps if inp.global_map[r, c] != UNKNOWN)
    empty = [rid for rid in sorted(team) if not per_robot.get(rid)]
    res.waypoints = {rid: per_robot.get(rid, []) for rid in sorted(team)}
    if empty and fallback:
        claimed = {p for wps in per_robot.values() for p in wps}
        fb = nearest_frontier_fallback(inp, empty, claimed)
        for rid in empty:
            res.waypoints[rid] = fb[rid]
            if fb[rid]:
                res.fallback_robots.append(rid)
            else:
                notes.append(f"robot {rid}: no valid waypoint and no reachable frontier")
    return res


def summary(counts: RepairCounts) -> dict[str, Any]:
    """Non-zero counters only, for compact diagnostics notes."""
    return {k: v for k, v in counts.to_dict().items() if v}
