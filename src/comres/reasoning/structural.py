"""Global structural reasoning: one joint decision for all robots per coordination step.

This is the core of the offline reasoner (:mod:`comres.reasoning.offline`), kept free of the
backend plumbing so that it can be tested on hand-made maps. What the paper's Discussion says
the VLM does well, made explicit:

1. **Candidates** — where a robot could go next: the frontier cluster representatives when the
   view shows them; otherwise, as a model looking at the image would have to, the boundary
   between known free and unknown space cut into tiles of ``tile`` cells; with an informative
   prior, also the unknown cells of the likely region (tile centres).
2. **Value** of a candidate — the unknown mass in a window of half-size ``gain_radius`` around
   it, each unknown cell weighted by the grounded prior (``prior_floor + (1 - prior_floor) w``,
   so that without a prior it is plain exploration and with one the likely region dominates
   until it is seen, after which the robots sweep outward), plus the cluster size (larger
   frontier clusters first). In exploration (no informative prior) the radius is
   ``explore_gain_radius``: the near field, what one look from the candidate reveals.
3. **Regions** — candidates within geodesic distance ``group_radius`` of one another form one
   region (a room, a stretch of corridor, a branch of the skeleton): two robots are not sent to
   expand the same region unless it is worth it.
4. **Assignment** — ``scipy.optimize.linear_sum_assignment`` over robots x region slots with
   utility ``value * share_decay**k / (geodesic distance + cost_offset)`` (value per unit of
   path cost; slot ``k`` is the k-th robot in that region). Distances come from one geodesic
   distance field per robot (``tcod.path.dijkstra2d``, 8-connected, unknown passable at
   ``unknown_cost`` per move). Identical robots at one start get different regions: the
   symmetry is broken at step 0.
5. **Routing** — a region shared by several robots is split between them by a second
   assignment, and each robot's waypoints are ordered by geodesic distance from it (that is,
   along its branch), at most ``max_waypoints``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np
import tcod.path
from scipy import ndimage
from scipy.optimize import linear_sum_assignment

from comres.world.cells import FREE, OCCUPIED, UNKNOWN, Position

__all__ = [
    "Candidate",
    "StructuralConfig",
    "StructuralPlan",
    "geodesic_fields",
    "plan_structural",
]

_SCALE = 2  # integer costs: a free move costs 2, an unknown one 2 * unknown_cost


@dataclass(frozen=True)
class StructuralConfig:
    """Parameters of :func:`plan_structural` (cells unless stated)."""

    max_waypoints: int = 6
    gain_radius: int = 8
    explore_gain_radius: int = 4
    tile: int = 8
    group_radius: float = 12.0
    prior_floor: float = 0.05
    cost_offset: float = 30.0
    share_decay: float = 0.35
    unknown_cost: float = 1.0
    corridor_spacing: int = 16
    prior_reach: float = 12.0
    stale_radius: float = 2.5
    via_spacing: int = 25
    geodesic_gain: bool = True
    route_horizon: float = 0.0
    route_rounds: int = 3

    def __post_init__(self) -> None:
        if self.max_waypoints < 1:
            raise ValueError(f"max_waypoints must be >= 1, got {self.max_waypoints}")
        if self.gain_radius < 1 or self.explore_gain_radius < 1 or self.tile < 2:
            raise ValueError("gain_radius and explore_gain_radius must be >= 1 and tile >= 2")
        if not (0.0 <= self.prior_floor <= 1.0):
            raise ValueError(f"prior_floor must lie in [0, 1], got {self.prior_floor}")
        if not (0.0 < self.share_decay <= 1.0):
            raise ValueError(f"share_decay must lie in (0, 1], got {self.share_decay}")
        if self.unknown_cost < 1.0 or self.cost_offset <= 0 or self.group_radius <= 0:
            raise ValueError("unknown_cost must be >= 1, cost_offset and group_radius > 0")
        if self.route_horizon < 0 or self.route_rounds < 0:
            raise ValueError("route_horizon and route_rounds must be >= 0")


@dataclass(frozen=True)
class Candidate:
    """A place a robot could be sent to."""

    cell: Position
    value: float
    source: str  # "frontier", "boundary" or "prior"
    size: int = 0


@dataclass
class StructuralPlan:
    """The joint decision: ordered waypoints per robot id and what led to them."""

    waypoints: dict[int, list[Position]]
    candidates: list[Candidate] = field(default_factory=list)
    region_of: dict[int, int] = field(default_factory=dict)
    rationale: str = ""


def geodesic_fields(
    grid: np.ndarray, sources: Sequence[Position], *, unknown_cost: float = 1.5
) -> np.ndarray:
    """One geodesic distance field per source, ``(len(sources), H, W)`` float32 in moves.

    8-connected unit moves through non-occupied cells; entering an unknown cell costs
    ``unknown_cost``; ``inf`` where unreachable.
    """
    cost = np.where(grid == UNKNOWN, round(_SCALE * unknown_cost), _SCALE).astype(np.int32)
    cost[grid == OCCUPIED] = 0
    big = np.iinfo(np.int32).max
    out = np.empty((len(sources), *grid.shape), np.float32)
    for k, (r, c) in enumerate(sources):
        dist = np.full(grid.shape, big, np.int32)
        dist[r, c] = 0
        tcod.path.dijkstra2d(dist, cost, 1, 1, out=dist)
        f = dist.astype(np.float32) / _SCALE
        f[dist == big] = np.inf
        out[k] = f
    return out


def _box_sum(a: np.ndarray, radius: int) -> np.ndarray:
    size = 2 * radius + 1
    out: np.ndarray = ndimage.uniform_filter(a.astype(np.float64), size=size, mode="constant")
    return (out * size * size).astype(np.float32)


def _boundary(grid: np.ndarray) -> np.ndarray:
    unknown = grid == UNKNOWN
    near = np.zeros_like(unknown)
    near[1:, :] |= unknown[:-1, :]
    near[:-1, :] |= unknown[1:, :]
    near[:, 1:] |= unknown[:, :-1]
    near[:, :-1] |= unknown[:, 1:]
    out: np.ndarray = (grid == FREE) & near
    return out


def _tile_reps(mask: np.ndarray, tile: int) -> list[tuple[Position, int]]:
    """Per tile of ``tile`` x ``tile`` cells holding mask cells: the one nearest the tile's
    mask centroid (ties row-major) and the count."""
    rows, cols = np.nonzero(mask)
    if rows.size == 0:
        return []
    w_tiles = (mask.shape[1] + tile - 1) // tile
    key = (rows // tile) * w_tiles + cols // tile
    order = np.lexsort((cols, rows, key))
    rows, cols, key = rows[order], cols[order], key[order]
    starts = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    ends = np.r_[starts[1:], key.size]
    out = []
    for s, e in zip(starts, ends, strict=True):
        rr, cc = rows[s:e], cols[s:e]
        d2 = (rr - rr.mean()) ** 2 + (cc - cc.mean()) ** 2
        k = int(np.argmin(d2))
        out.append(((int(rr[k]), int(cc[k])), int(e - s)))
    return out


def _candidates(
    grid: np.ndarray,
    frontiers: Sequence[tuple[Position, int]] | None,
    weights: np.ndarray | None,
    reachable: np.ndarray,
    cfg: StructuralConfig,
    starts: Sequence[Position] = (),
) -> tuple[list[Candidate], np.ndarray]:
    if weights is None:  # exploration: the near field, what one look from there reveals
        cfg = replace(cfg, gain_radius=cfg.explore_gain_radius)
    unknown = grid == UNKNOWN
    w = np.ones(grid.shape, np.float32) if weights is None else weights.astype(np.float32)
    value_map = unknown * (cfg.prior_floor + (1.0 - cfg.prior_floor) * w)
    if weights is None:
        value_map = unknown.astype(np.float32)
    gain = _box_sum(value_map, cfg.gain_radius)
    cands: list[Candidate] = []
    if frontiers is not None:
        pts = [(p, s, "frontier") for p, s in frontiers]
    else:
        pts = [(p, s, "boundary") for p, s in _tile_reps(_boundary(grid), cfg.tile)]
    for p, size, src in pts:
        if reachable[p]:
            wp = 1.0 if weights is None else float(w[p])
            cands.append(Candidate(p, float(gain[p]) + size * wp, src, size))
    for p in _corridor_points(grid, starts, reachable, cfg.corridor_spacing):
        cands.append(Candidate(p, float(gain[p]), "corridor", 0))
    if weights is not None:
        # unknown cells of the likely region close to known free space or the corridor: where
        # rooms can be, not deep in the rock around the building
        anchor = grid == FREE
        if starts:
            from comres.reasoning.prior_layout import infer_layout

            anchor = anchor | infer_layout(grid, starts).corridor
        near = ndimage.distance_transform_edt(~anchor) <= cfg.prior_reach
        likely = unknown & reachable & (w >= 0.5) & near
        for p, n in _tile_reps(likely, max(cfg.tile, cfg.gain_radius)):
            cands.append(Candidate(p, float(gain[p]), "prior", n))
    if cfg.geodesic_gain:
        cands = _geodesic_gain(cands, grid, value_map, w if weights is not None else None, cfg)
    keep = [c for c in cands if c.value > 0]
    return keep, gain


def _geodesic_gain(
    cands: list[Candidate],
    grid: np.ndarray,
    value_map: np.ndarray,
    w: np.ndarray | None,
    cfg: StructuralConfig,
) -> list[Candidate]:
    """Recompute each candidate's value over the cells within geodesic distance
    ``gain_radius`` (through non-occupied cells) instead of the square window: unknown space
    behind a known wall (the rock around the building, a room seen from the wrong side) cannot
    be seen from the candidate."""
    rad = cfg.gain_radius
    h, w_ = grid.shape
    out = []
    for c in cands:
        r, q = c.cell
        r0, r1, c0, c1 = max(0, r - rad), min(h, r + rad + 1), max(0, q - rad), min(w_, q + rad + 1)
        f = geodesic_fields(grid[r0:r1, c0:c1], [(r - r0, q - c0)], unknown_cost=1.0)[0]
        gain = float(value_map[r0:r1, c0:c1][f <= rad].sum())
        size_term = 0.0
        if c.source in ("frontier", "boundary"):
            size_term = c.size * (1.0 if w is None else float(w[c.cell]))
        out.append(Candidate(c.cell, gain + size_term, c.source, c.size))
    return out


def _corridor_points(
    grid: np.ndarray, starts: Sequence[Position], reachable: np.ndarray, spacing: int
) -> list[Position]:
    """Unknown cells on the corridor's centre line beyond its known open end(s), every
    ``spacing`` cells: where a model reading the layout would send a robot "down the corridor".

    Only where the known corridor runs into unknown space (not into a wall).
    """
    from comres.reasoning.prior_layout import infer_layout

    if spacing < 1 or not starts:
        return []
    lay = infer_layout(grid, starts)
    lo, hi = lay.band
    line = (lo + hi - 1) // 2
    g = grid if lay.axis == "horizontal" else grid.T
    reach = reachable if lay.axis == "horizontal" else reachable.T
    if not (0 <= line < g.shape[0]):
        return []
    row = g[line]
    o = round(lay.origin)
    out: list[Position] = []
    for step in (1, -1):
        k = o
        while 0 <= k < row.size and row[k] == FREE:
            k += step
        if not (0 <= k < row.size) or row[k] != UNKNOWN:
            continue
        for j in range(k + step * (spacing // 2), -1 if step < 0 else row.size, step * spacing):
            if row[j] == UNKNOWN and reach[line, j]:
                out.append((line, j) if lay.axis == "horizontal" else (j, line))
    return out


def _add_via_points(
    out: dict[int, list[Position]],
    pos: Sequence[Position],
    ids: Sequence[int],
    grid: np.ndarray,
    starts: Sequence[Position],
    cfg: StructuralConfig,
) -> None:
    """Route long trips along the corridor: prepend centre-line cells every ``via_spacing``
    cells between a robot and a first waypoint far along the axis (A* on a robot's own map
    otherwise follows whatever it happened to see, rooms included)."""
    from comres.reasoning.prior_layout import infer_layout

    lay = infer_layout(grid, starts)
    lo, hi = lay.band
    line = (lo + hi - 1) // 2
    horiz = lay.axis == "horizontal"
    for rid, here in zip(ids, pos, strict=True):
        wps = out[rid]
        if not wps or wps[0] == here:
            continue
        a0, a1 = (here[1], wps[0][1]) if horiz else (here[0], wps[0][0])
        step = cfg.via_spacing if a1 > a0 else -cfg.via_spacing
        via: list[Position] = []
        far = abs(a1 - a0) > 1.5 * cfg.via_spacing
        for a in range(a0 + step, a1 - step // 2, step) if far else ():
            cell = (line, a) if horiz else (a, line)
            if grid[cell] != OCCUPIED:
                via.append(cell)
        if via:
            out[rid] = (via[: cfg.max_waypoints - 1] + wps)[: cfg.max_waypoints]


def _extend_routes(
    out: dict[int, list[Position]],
    pos: Sequence[Position],
    ids: Sequence[int],
    grid: np.ndarray,
    cands: list[Candidate],
    labels: np.ndarray,
    reg_value: np.ndarray,
    taken: set[int],
    cfg: StructuralConfig,
) -> None:
    """Chain further regions behind each robot's route until it is about ``route_horizon``
    moves long (off by default: measured worse, see docs/offline-reasoner.md).

    Each round is one more ``linear_sum_assignment`` of the robots whose routes are short over
    the regions nobody has yet, from the ends of their routes, with utility
    ``value / (route length + d_geo(end, region) + cost_offset)``.
    """
    cells = np.array([c.cell for c in cands])
    free = [r for r in range(reg_value.size) if r not in taken]
    length = np.zeros(len(ids))
    for k, (rid, here) in enumerate(zip(ids, pos, strict=True)):
        route = np.array([here] + [p for p in out[rid] if p != here], float)
        length[k] = float(np.hypot(*np.diff(route, axis=0).T).sum())
    for _ in range(cfg.route_rounds):
        active = [
            k
            for k, rid in enumerate(ids)
            if length[k] < cfg.route_horizon and len(out[rid]) < cfg.max_waypoints
        ]
        if not active or not free:
            return
        fields = geodesic_fields(
            grid, [out[ids[k]][-1] for k in active], unknown_cost=cfg.unknown_cost
        )
        d = fields[:, cells[:, 0], cells[:, 1]].astype(np.float64)  # (A, N)
        d_reg = np.stack([d[:, labels == r].min(axis=1) for r in free], axis=1)
        util = reg_value[free][None, :] / (length[active][:, None] + d_reg + cfg.cost_offset)
        util[~np.isfinite(util)] = 0.0
        rows, cols = linear_sum_assignment(util, maximize=True)
        used = []
        for a, j in zip(rows, cols, strict=True):
            if util[a, j] <= 0:
                continue
            k = active[a]
            idx = np.flatnonzero(labels == free[j])
            idx = idx[np.argsort(d[a, idx], kind="stable")]
            base = [p for p in out[ids[k]] if p != pos[k]]
            room = cfg.max_waypoints - len(base)
            out[ids[k]] = base + [cands[int(i)].cell for i in idx[:room]]
            length[k] += float(d[a, idx[0]])
            used.append(free[j])
        if not used:
            return
        free = [r for r in free if r not in used]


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


def plan_structural(
    grid: np.ndarray,
    robots: Sequence[tuple[int, Position]],
    *,
    frontiers: Sequence[tuple[Position, int]] | None = None,
    weights: np.ndarray | None = None,
    starts: Sequence[Position] = (),
    config: StructuralConfig | None = None,
) -> StructuralPlan:
    """Assign ordered waypoints to every robot in one joint decision.

    Parameters
    ----------
    grid : (H, W) ndarray of int8
        Fused belief map (ROS codes).
    robots : sequence of (id, (row, col))
    frontiers : sequence of ((row, col), size) or None
        Frontier cluster representatives and sizes when the view shows them; None derives
        candidates from the map itself.
    weights : (H, W) ndarray of float or None
        Grounded prior weights in [0, 1]; None (or uniform) for exploration.
    starts : sequence of (row, col)
        Where the robots started: the corridor through them is extrapolated into unknown
        space (``corridor_spacing``; 0 turns it off).
    config : StructuralConfig, optional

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
    dist = geodesic_fields(grid, pos, unknown_cost=cfg.unknown_cost)
    reachable = np.isfinite(dist).any(axis=0)
    cands, _ = _candidates(grid, frontiers, weights, reachable, cfg, starts)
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
    labels = _group(cands, grid, cfg)
    n_reg = int(labels.max()) + 1
    cells = np.array([c.cell for c in cands])
    values = np.array([c.value for c in cands], np.float64)
    d_rc = dist[:, cells[:, 0], cells[:, 1]].astype(np.float64)  # (M, N)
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
            if mine:
                out[ids[i]] = [cands[j].cell for j in mine[: cfg.max_waypoints]]
    if cfg.route_horizon > 0 and cfg.route_rounds > 0:
        _extend_routes(out, pos, ids, grid, cands, labels, reg_value, set(region_of.values()), cfg)
    if cfg.via_spacing > 0 and starts:
        _add_via_points(out, pos, ids, grid, starts, cfg)
    srcs = sorted({c.source for c in cands})
    rationale = f"{len(cands)} candidates ({', '.join(srcs)}) in {n_reg} regions; " + "; ".join(
        f"R{rid}->region {reg}" for rid, reg in sorted(region_of.items())
    )
    return StructuralPlan(out, cands, region_of, rationale)
