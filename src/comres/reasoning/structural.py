"""Global structural reasoning: one joint decision for all robots per coordination step.

This is the core of the offline reasoner (:mod:`comres.reasoning.offline`), kept free of the
backend plumbing so that it can be tested on hand-made maps. What the paper's Discussion says
the VLM does well, made explicit (docs/offline-reasoner.md has the measurements):

1. **Candidates** (:mod:`comres.reasoning.candidates`) — frontier cluster representatives or,
   without the frontier list, boundary tiles and the tips of skeleton branches that run into
   unknown space; the corridor's continuation into unknown space ("down the corridor": the
   early symmetry breaking); with an informative prior, the unknown cells of the likely region.
2. **Value** — what one look from the candidate reveals (exploration), or the prior-weighted
   unknown mass near it (search with a prior: the likely region dominates until it is seen,
   then the robots sweep outward).
3. **Joint decision**, one of:

   - ``"tours"`` (:mod:`comres.reasoning.tours`, the default in exploration): a min-max,
     prize-collecting team routing problem over all candidates, solved with OR-Tools. Each
     robot gets an open route of at most ``tour_horizon`` moves from its position
     (:meth:`StructuralConfig.horizon_for`: "auto" follows the period T_H); a candidate
     can be left out at a penalty of ``tour_prize * value``; the longest route is penalised
     (``tour_span``), so the work is balanced and two robots do not expand the same region.
     The waypoints are the route's first stops, in order along it.
   - ``"assignment"`` (the default with a prior): candidates within geodesic ``group_radius``
     of each other form a region; ``scipy.optimize.linear_sum_assignment`` over robots x
     region slots with utility ``value * share_decay**k / (d_geo + cost_offset)`` (value per
     unit of path cost; slot ``k`` is the k-th robot in that region); a shared region is split
     by a second assignment; each robot's waypoints start at its nearest one and go on as a
     nearest-neighbour chain (``waypoint_order``), so it sweeps its region without zigzags.

4. **Via points** — long trips along the corridor get centre-line cells in front (A* on a
   robot's own map otherwise follows whatever the robot happened to see); with a prior, one
   lane per robot across the corridor instead (``via_lanes``), so a team travelling to a
   distant region does not converge on one line and push itself apart.

Distances come from one geodesic distance field per robot (``tcod.path.dijkstra2d``,
8-connected, unknown passable at ``unknown_cost`` per move). Identical robots at one start get
different routes: the symmetry is broken at step 0.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.optimize import linear_sum_assignment

from comres.planners.racer_routing import greedy_open_path
from comres.reasoning.candidates import build_candidates, move_off_robots
from comres.reasoning.prior_layout import Layout, infer_layout
from comres.reasoning.structural_config import (
    Candidate,
    StructuralConfig,
    StructuralPlan,
    geodesic_fields,
    point_distances,
    reachable_from,
)
from comres.world.cells import OCCUPIED, Position

__all__ = [
    "Candidate",
    "StructuralConfig",
    "StructuralPlan",
    "geodesic_fields",
    "nearest_neighbour_chain",
    "plan_structural",
]


def plan_structural(
    grid: np.ndarray,
    robots: Sequence[tuple[int, Position]],
    *,
    frontiers: Sequence[tuple[Position, int] | tuple[Position, int, np.ndarray]] | None = None,
    weights: np.ndarray | None = None,
    starts: Sequence[Position] = (),
    config: StructuralConfig | None = None,
    skeleton_ends: Sequence[Position] | None = None,
) -> StructuralPlan:
    """Assign ordered waypoints to every robot in one joint decision.

    Parameters
    ----------
    grid : (H, W) ndarray of int8
        Fused belief map (ROS codes).
    robots : sequence of (id, (row, col))
    frontiers : sequence of ((row, col), size) or ((row, col), size, cells) or None
        Frontier clusters (representative, size and optionally the ``(k, 2)`` member cells)
        when the view shows them; None derives candidates from the map itself.
    weights : (H, W) ndarray of float or None
        Grounded prior weights in [0, 1]; None (or uniform) for exploration.
    starts : sequence of (row, col)
        Where the robots started: the corridor through them is extrapolated into unknown
        space (``corridor_spacing``; 0 turns it off).
    config : StructuralConfig, optional
    skeleton_ends : sequence of (row, col) or None
        End points of the skeleton graph when the view shows the skeleton; the ones next to
        unknown space become candidates while the frontier list is not shown.

    Returns
    -------
    StructuralPlan
        Every robot id gets at least one waypoint; a robot with nothing useful to do gets its
        own cell (which the validator drops, handing the robot to the fallback).
    """
    cfg = config or StructuralConfig()
    if grid.ndim != 2:
        raise ValueError(f"grid must be 2-D, got shape {grid.shape}")
    if weights is not None:
        weights = np.asarray(weights, np.float32)
        if weights.shape != grid.shape:
            raise ValueError(f"prior weights have shape {weights.shape}, the map {grid.shape}")
        if float(weights.min()) == float(weights.max()):
            weights = None
    ids = [int(i) for i, _ in robots]
    pos = [(int(p[0]), int(p[1])) for _, p in robots]
    if not ids:
        return StructuralPlan({}, rationale="no robots")
    reachable = reachable_from(grid, pos)
    shown = None if frontiers is None else move_off_robots(frontiers, pos, cfg.stale_radius)
    # with the frontier list shown the tips add nothing but clutter (measured worse)
    tips = skeleton_ends if cfg.skeleton_tips and shown is None else None
    # the corridor layout is read once: candidates, corridor points and via points share it
    layout = infer_layout(grid, starts) if starts else None
    cands = build_candidates(grid, shown, weights, reachable, cfg, starts, tips, layout)
    # a boundary a robot already stands at and still did not clear is not observable from
    # there (a wall cell just outside the guaranteed disc): do not send it back
    here = np.array(pos, float)
    cands = [
        c
        for c in cands
        if c.source in ("prior", "corridor")
        or np.hypot(*(here - np.array(c.cell, float)).T).min() >= cfg.stale_radius
    ]
    out: dict[int, list[Position]] = {i: [p] for i, p in zip(ids, pos, strict=True)}
    if not cands:
        return StructuralPlan(out, [], {}, "nothing left to explore")
    joint = cfg.joint_method(informative_prior=weights is not None)
    if joint == "tours":
        from comres.reasoning.tours import plan_tours

        cands, routes, note = plan_tours(cands, pos, grid, cfg)
        region_of: dict[int, int] = {}
        for k, r in enumerate(routes):
            if r:
                out[ids[k]] = [cands[j].cell for j in r[: cfg.max_waypoints]]
                region_of[ids[k]] = k
    else:
        # path costs are needed at the candidates only: measured on the known part of the map
        d_rc = point_distances(grid, pos, [c.cell for c in cands], unknown_cost=cfg.unknown_cost)
        region_of, note = _assign_regions(out, ids, d_rc, cands, grid, cfg)
    if cfg.via_spacing > 0 and layout is not None:
        lanes = cfg.via_lanes == "on" or (cfg.via_lanes == "prior" and weights is not None)
        _add_via_points(out, pos, ids, grid, layout, cfg, lanes)
    srcs = sorted({c.source for c in cands})
    return StructuralPlan(
        out, cands, region_of, f"{len(cands)} candidates ({', '.join(srcs)}); {note}"
    )


def _assign_regions(
    out: dict[int, list[Position]],
    ids: Sequence[int],
    d_rc: np.ndarray,
    cands: list[Candidate],
    grid: np.ndarray,
    cfg: StructuralConfig,
) -> tuple[dict[int, int], str]:
    """The ``"assignment"`` joint decision; fills ``out`` and returns robot id -> region.

    ``d_rc`` is ``(M, N)``: moves from every robot to every candidate."""
    labels = _group(cands, grid, cfg)
    n_reg = int(labels.max()) + 1
    values = np.array([c.value for c in cands], np.float64)
    reg_value = np.bincount(labels, weights=values, minlength=n_reg)
    d_reg = np.full((len(ids), n_reg), np.inf)
    for r in range(n_reg):
        d_reg[:, r] = d_rc[:, labels == r].min(axis=1)
    m = len(ids)
    slots = np.repeat(np.arange(n_reg), m)
    slot_rank = np.tile(np.arange(m), n_reg)
    util = reg_value[slots][None, :] * cfg.share_decay ** slot_rank[None, :]
    util = util / (d_reg[:, slots] + cfg.cost_offset)
    util[~np.isfinite(util)] = 0.0
    rows, cols = linear_sum_assignment(util, maximize=True)
    region_of: dict[int, int] = {}
    members: dict[int, list[int]] = {}
    for i, s in zip(rows, cols, strict=True):
        if util[i, s] <= 0:
            continue
        region_of[ids[i]] = int(slots[s])
        members.setdefault(int(slots[s]), []).append(int(i))
    for reg, robots_in in members.items():
        idx = np.flatnonzero(labels == reg)
        if len(robots_in) == 1:
            owner = {int(j): robots_in[0] for j in idx}
        else:
            # give every sharing robot its nearest distinct candidate, the rest to the nearest
            sub = d_rc[np.ix_(np.asarray(robots_in), idx)]
            rr, cc = linear_sum_assignment(np.where(np.isfinite(sub), sub, 1e9))
            owner = {int(idx[c]): robots_in[r] for r, c in zip(rr, cc, strict=True)}
            for j in idx:
                if int(j) not in owner:
                    owner[int(j)] = robots_in[int(np.argmin(d_rc[robots_in, j]))]
        for i in robots_in:
            mine = [j for j, o in owner.items() if o == i and np.isfinite(d_rc[i, j])]
            mine.sort(key=lambda j: (d_rc[i, j], cands[j].cell))
            if cfg.waypoint_order == "chain":
                mine = [mine[k] for k in nearest_neighbour_chain([cands[j].cell for j in mine])]
            if mine:
                out[ids[i]] = [cands[j].cell for j in mine[: cfg.max_waypoints]]
    note = f"{n_reg} regions; " + "; ".join(
        f"R{rid}->region {reg}" for rid, reg in sorted(region_of.items())
    )
    return region_of, note


def nearest_neighbour_chain(cells: Sequence[Position]) -> list[int]:
    """Visiting order of ``cells`` as a nearest-neighbour chain from the first one.

    Each next cell is the nearest unvisited one to the last (Chebyshev distance: moves
    between the cells on an open grid); ties go to the earlier cell in ``cells``.

    Parameters
    ----------
    cells : sequence of (row, col)

    Returns
    -------
    list of int
        A permutation of ``range(len(cells))`` starting with 0.
    """
    n = len(cells)
    if n <= 2:
        return list(range(n))
    pts = np.asarray(cells, np.int64).reshape(n, 2)
    d = np.abs(pts[:, None, :] - pts[None, :, :]).max(axis=2)
    start = np.arange(n)  # the first cell is where the chain starts
    return greedy_open_path(start, d)


def _group(cands: list[Candidate], grid: np.ndarray, cfg: StructuralConfig) -> np.ndarray:
    """Region label per candidate by leader clustering: candidates in decreasing value; each
    joins the first leader within geodesic distance ``group_radius``, else leads a new region
    (so a region never chains across the map)."""
    n = len(cands)
    if n <= 1:
        return np.zeros(n, int)
    pts = np.array([c.cell for c in cands])
    rad = int(np.ceil(cfg.group_radius))
    h, w = grid.shape
    d_eu = np.hypot(pts[:, None, 0] - pts[None, :, 0], pts[:, None, 1] - pts[None, :, 1])
    close = np.zeros((n, n), bool)
    for i, (r, c) in enumerate(pts):
        near = np.flatnonzero(d_eu[i] <= cfg.group_radius)
        r0, r1, c0, c1 = max(0, r - rad), min(h, r + rad + 1), max(0, c - rad), min(w, c + rad + 1)
        f = geodesic_fields(grid[r0:r1, c0:c1], [(r - r0, c - c0)], unknown_cost=cfg.unknown_cost)
        close[i, near] = f[0, pts[near, 0] - r0, pts[near, 1] - c0] <= cfg.group_radius
    order = sorted(range(n), key=lambda j: (-cands[j].value, cands[j].cell))
    labels = np.full(n, -1, int)
    leaders: list[int] = []
    for j in order:
        hit = next((k for k, ld in enumerate(leaders) if close[ld, j]), None)
        if hit is None:
            leaders.append(j)
            hit = len(leaders) - 1
        labels[j] = hit
    return labels


def _add_via_points(
    out: dict[int, list[Position]],
    pos: Sequence[Position],
    ids: Sequence[int],
    grid: np.ndarray,
    lay: Layout,
    cfg: StructuralConfig,
    lanes: bool = False,
) -> None:
    """Route long trips along the corridor: prepend centre-line cells every ``via_spacing``
    cells between a robot and a first waypoint far along the axis (A* on a robot's own map
    otherwise follows whatever it happened to see, rooms included). With ``lanes`` each
    robot gets its own line across the band instead, in the order of the robots' positions
    (``StructuralConfig.via_lanes``)."""
    lo, hi = lay.band
    line = (lo + hi - 1) // 2
    horiz = lay.axis == "horizontal"
    lane = {rid: line for rid in ids}
    if lanes and len(ids) > 1 and hi - lo >= 4:
        # one lane per robot across the band, in the order of where the robots are, so a team
        # travelling together does not converge on one line and push itself apart
        lat = 0 if horiz else 1
        order = sorted(range(len(ids)), key=lambda k: (pos[k][lat], ids[k]))
        rows = np.rint(np.linspace(lo + 1, hi - 2, len(ids))).astype(int)
        lane = {ids[k]: int(rows[j]) for j, k in enumerate(order)}
    # the validator drops a waypoint two robots share: each robot gets its own via cells
    taken = {p for wps in out.values() for p in wps}
    for rid, here in zip(ids, pos, strict=True):
        wps = out[rid]
        if not wps or wps[0] == here:
            continue
        a0, a1 = (here[1], wps[0][1]) if horiz else (here[0], wps[0][0])
        step = cfg.via_spacing if a1 > a0 else -cfg.via_spacing
        via: list[Position] = []
        far = abs(a1 - a0) > 1.5 * cfg.via_spacing
        for a in range(a0 + step, a1 - step // 2, step) if far else ():
            cell = _lane_cell(grid, lane[rid], a, horiz, taken)
            if cell is None:
                continue
            # a band that is no corridor here (a wall across it, known): the hop would send
            # the robot round the building and the next plan back; A* takes the trip from here
            if cfg.via_detour and not _short_hop(grid, via[-1] if via else here, cell, cfg):
                break
            via.append(cell)
            taken.add(cell)
        if via:
            out[rid] = (via[: cfg.max_waypoints - 1] + wps)[: cfg.max_waypoints]


def _lane_cell(
    grid: np.ndarray, line: int, a: int, horiz: bool, taken: set[Position]
) -> Position | None:
    """The cell of ``line`` at along-axis ``a`` (or up to 3 cells either way) that is not
    known to be occupied and no robot has yet, or None."""
    n_along = grid.shape[1] if horiz else grid.shape[0]
    for b in (a, a + 1, a - 1, a + 2, a - 2, a + 3, a - 3):
        cell = (line, b) if horiz else (b, line)
        if 0 <= b < n_along and grid[cell] != OCCUPIED and cell not in taken:
            return cell
    return None


def _short_hop(grid: np.ndarray, a: Position, b: Position, cfg: StructuralConfig) -> bool:
    """Whether ``b`` is reachable from ``a`` within ``via_detour`` times their Chebyshev
    distance plus 2 moves (unit moves through cells not known to be occupied, unknown ones
    included whatever ``unknown_cost`` is), inside the box round the two cells widened by
    ``max(4, via_spacing // 2)`` (paths leaving it count as too long)."""
    far = max(abs(a[0] - b[0]), abs(a[1] - b[1]))
    m = max(4, cfg.via_spacing // 2)
    h, w = grid.shape
    r0, r1 = max(0, min(a[0], b[0]) - m), min(h, max(a[0], b[0]) + m + 1)
    c0, c1 = max(0, min(a[1], b[1]) - m), min(w, max(a[1], b[1]) + m + 1)
    f = geodesic_fields(grid[r0:r1, c0:c1], [(a[0] - r0, a[1] - c0)], unknown_cost=1.0)
    return bool(f[0, b[0] - r0, b[1] - c0] <= cfg.via_detour * far + 2)
