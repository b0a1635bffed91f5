"""Maps and fair scenarios: every planner sees the same maps, starts, headings and targets.

A *scenario* is one start configuration on one map: the robots' start cells and headings and,
for search, the target cell. Scenarios are drawn once per (map, start index) from a seed that
depends only on the experiment seed, the map id and the start index, never on the planner, so
every planner runs on identical inputs. Targets lie on reachable free cells (hence observable,
never inside walls) at a Euclidean distance of at least ``min_target_distance`` cells from every
start (default: the sensor range + 1, so no target is seen at spawn), and inside the prior's
region when the task says ``target_region: prior``.

Sampling uses :mod:`comres.world.sampling`. A text prior's region is the benchmark's own rule
(:func:`prior_region_mask`), kept apart from the planner's grounding; structured
``prior_regions`` go through :func:`comres.reasoning.prior.ground_prior`.
"""

from __future__ import annotations

import csv
import math
import re
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from comres.benchmark.config import ExperimentConfig, MapGroup, TaskEntry
from comres.benchmark.oracle import geodesic_steps, oracle_search_steps
from comres.world.cells import Position
from comres.world.world import World

__all__ = [
    "MapInstance",
    "Scenario",
    "build_scenarios",
    "load_maps",
    "prior_region_mask",
    "sample_scenario_target",
    "stable_seed",
    "task_region_mask",
]

_INF = np.iinfo(np.int32).max


@dataclass(frozen=True, eq=False)
class MapInstance:
    """One map of an experiment, with its group's team size and horizon."""

    map_id: str
    scale: str
    world: World
    n_robots: int
    horizon: int
    reference_starts: tuple[Position, ...] | None = None
    reference_targets: tuple[Position, ...] | None = None


@dataclass(frozen=True)
class Scenario:
    """One start configuration on one map (identical for every planner).

    ``target`` is the search target (None when the experiment has no search task);
    ``oracle_steps`` its ground-truth lower bound (see :mod:`comres.benchmark.oracle`).
    """

    map_id: str
    start: int
    seed: int
    starts: tuple[Position, ...]
    headings: tuple[float, ...]
    target: Position | None = None
    oracle_steps: int | None = None


def stable_seed(*parts: int | str) -> int:
    """A 63-bit seed from ints and strings, stable across processes and Python versions."""
    ints = [zlib.crc32(p.encode()) if isinstance(p, str) else int(p) for p in parts]
    return (
        int(np.random.SeedSequence(ints).generate_state(2, dtype=np.uint32).view(np.uint64)[0]) >> 1
    )


# --------------------------------------------------------------------------------------- maps
def load_maps(cfg: ExperimentConfig) -> list[MapInstance]:
    """Build or load every map of the experiment, in declaration order.

    Raises
    ------
    ValueError
        On an unreadable map file, a duplicate map id or a missing paper directory.
    """
    out: list[MapInstance] = []
    for group in cfg.maps:
        out.extend(_load_group(cfg, group))
    ids = [m.map_id for m in out]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ValueError(f"map ids must be unique across groups, repeated: {', '.join(dup)}")
    return out


def _load_group(cfg: ExperimentConfig, group: MapGroup) -> list[MapInstance]:
    horizon = cfg.horizon_for(group)
    if isinstance(cfg.team, list):
        n = len(cfg.team)
        if group.robots is not None and group.robots != n:
            raise ValueError(
                f"map group {group.scale!r} asks for {group.robots} robots but the team lists {n}"
            )
    else:
        n = group.n_robots()
    if group.generated is not None:
        from comres.world.generator import generate_building

        gen = group.generated
        return [
            MapInstance(
                f"{group.column}_{s}",
                group.column,
                generate_building(group.scale, np.random.default_rng(s), preset=gen.preset),
                n,
                horizon,
            )
            for s in gen.map_seeds()
        ]
    if group.files is not None:
        return [
            MapInstance(
                _map_id(group, Path(f).stem),
                group.column,
                _load_file(f, group.cell_size),
                n,
                horizon,
            )
            for f in group.files
        ]
    pd = group.paper()
    assert pd is not None  # guaranteed by MapGroup validation
    return _load_paper_dir(group, pd.path, pd.indices, pd.starts, pd.targets, n, horizon)


def _map_id(group: MapGroup, stem: str) -> str:
    """A map file's id: its stem, prefixed by the group's label when it has one (so the same
    file can serve two labelled groups, e.g. two team sizes)."""
    return f"{group.label}_{stem}" if group.label else stem


def _load_file(path: str, cell_size: float | None) -> World:
    p = Path(path)
    if not p.exists():
        raise ValueError(f"map file {p} does not exist")
    from comres.world.mapfiles import load_map

    return load_map(p) if cell_size is None else load_map(p, cell_size=cell_size)


def _read_yx(path: Path) -> tuple[Position, ...]:
    with path.open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        if reader.fieldnames is None or not {"y", "x"} <= set(reader.fieldnames):
            raise ValueError(f"{path} must have the header 'y,x' (row, col)")
        return tuple((int(float(r["y"])), int(float(r["x"]))) for r in reader)


def _load_paper_dir(
    group: MapGroup,
    path: str,
    indices: list[int] | None,
    starts_mode: str,
    targets_mode: str,
    n: int,
    horizon: int,
) -> list[MapInstance]:
    d = Path(path)
    if not d.is_dir():
        raise ValueError(f"paper map directory {d} does not exist")
    pat = re.compile(r"^generated_(?P<scale>[a-z]+)_map_(?P<i>\d+)\.npy$")
    matches = [(m, f) for f in sorted(d.iterdir()) if (m := pat.match(f.name)) is not None]
    if any(m["scale"] == group.scale for m, _ in matches):  # a folder may hold several scales
        matches = [(m, f) for m, f in matches if m["scale"] == group.scale]
    elif len({m["scale"] for m, _ in matches}) > 1:
        raise ValueError(
            f"{d} holds maps of several scales and none named {group.scale!r}; "
            "name the map group after one of them"
        )
    found = {int(m["i"]): f for m, f in matches}
    if not found:
        raise ValueError(f"{d} holds no generated_<scale>_map_<i>.npy files")
    wanted = sorted(found) if indices is None else indices
    missing = [i for i in wanted if i not in found]
    if missing:
        raise ValueError(f"{d} has no map index {', '.join(map(str, missing))}")
    ref_starts = ref_targets = None
    if starts_mode == "reference":
        ref_starts = _read_yx(d / "initial_pos.csv")
        if len(ref_starts) < n:
            raise ValueError(f"{d}/initial_pos.csv lists {len(ref_starts)} starts, need {n}")
        ref_starts = ref_starts[:n]
    if targets_mode == "reference":
        ref_targets = _read_yx(d / "interested_points.csv")
    out = []
    for i in wanted:
        f = found[i]
        world = World.from_npy(f, name=f.stem)
        out.append(
            MapInstance(
                _map_id(group, f.stem), group.column, world, n, horizon, ref_starts, ref_targets
            )
        )
    return out


# ----------------------------------------------------------------------------------- sampling
_SIDE_WORDS = {
    "bottom": ("bottom", "lower", "south", "southern"),
    "top": ("top", "upper", "north", "northern"),
}


def _check_prior_regions(cfg: ExperimentConfig, maps: Sequence[MapInstance]) -> None:
    """Every explicit structured-prior entry must weight some cell of every map, and every
    text prior must be understood: in a benchmark a box off the grid, a blank heat map or a
    sentence the grammar cannot read is an error, not a prior silently lost."""
    from comres.reasoning.prior import GroundedPrior, ground_prior

    def why(g: GroundedPrior) -> str:
        notes = g.layout.notes if g.layout is not None else ()
        return "; ".join(w for w in g.warnings if w not in notes)  # not "no start positions"

    for k, task in enumerate(cfg.tasks):
        texts = [(f"tasks.{k}.prior", task.prior)] if task.prior else []
        for j, e in enumerate(task.prior_regions):
            if "text" in e:
                texts.append((f"tasks.{k}.prior_regions.{j}", str(e["text"])))
                continue
            for m in maps:
                g = ground_prior([e], m.world.ground_truth, [])
                if g.source == "rejected":
                    raise ValueError(f"tasks.{k}.prior_regions.{j} on map {m.map_id}: {why(g)}")
        for where, text in texts if maps else []:  # the grammar reads words, not maps
            g = ground_prior(text, maps[0].world.ground_truth, [])
            if g.source == "rejected" and "not understood" in why(g):
                raise ValueError(f"{where} on map {maps[0].map_id}: {why(g)}")


def task_region_mask(world: World, task: TaskEntry, starts: Sequence[Position]) -> np.ndarray:
    """Reachable free cells a search task's prior names, ``(H, W)`` bool: the union of
    :func:`prior_region_mask` for its text (and every ``text`` entry of ``prior_regions``) and,
    for the explicit entries (box, polygon, heat map), the cells they weight at least 0.5. An
    empty result falls back to all reachable free cells."""
    from comres.reasoning.prior import ground_prior

    reach = world.reachable
    region = np.zeros(reach.shape, bool)
    texts = [task.prior] if task.prior else []
    texts += [str(e["text"]) for e in task.prior_regions if "text" in e]
    for text in texts:
        part = _text_rule(world, text, starts)
        if part is not None:
            region |= part
    explicit = [e for e in task.prior_regions if "text" not in e]
    if explicit:
        g = ground_prior(explicit, world.ground_truth, list(starts))
        if g.source == "structured":
            region |= reach & (g.weights >= 0.5)
    return region if region.any() else reach


def prior_region_mask(world: World, prior: str, starts: Sequence[Position]) -> np.ndarray:
    """Reachable free cells inside the region a prior names, ``(H, W)`` bool.

    A rule of the benchmark's own, deliberately independent of the prior grounding the COMRES
    planner uses (so the scenario cannot reward that grounding's quirks): "bottom"/"top" (and
    lower/upper, south/north) pick the rooms on that side of the corridor in the rendered
    orientation (row 0 at the top: bottom = larger rows); "deep"/"far" keeps the half of the
    building farthest (geodesic) from the starts; "room" restricts to rooms. Words combine by
    intersection. An empty result falls back to all reachable free cells.
    """
    region = _text_rule(world, prior, starts)
    return world.reachable if region is None else region


def _text_rule(world: World, prior: str, starts: Sequence[Position]) -> np.ndarray | None:
    """The region of :func:`prior_region_mask`, or None when the text names nothing the rule
    knows or the region is empty (no region of its own)."""
    reach = world.reachable
    words = set(re.findall(r"[a-z]+", prior.lower()))
    region = reach.copy()
    named = False
    rows = np.arange(world.shape[0])[:, None]
    for side, keys in _SIDE_WORDS.items():
        if words & set(keys):
            side_mask = _side_rooms(world, side)
            if side_mask is None:  # no room list: split at the corridor or the free-row median
                mid = _middle_row(world)
                side_mask = np.broadcast_to(
                    rows > mid if side == "bottom" else rows < mid, reach.shape
                )
            region &= side_mask
            named = True
    if words & {"room", "rooms"} and world.rooms:
        region &= _all_rooms(world)
        named = True
    if words & {"deep", "far", "farthest", "end"}:
        depth = geodesic_steps(reach, list(starts)).astype(np.float64)
        depth[depth == _INF] = np.nan
        cut = 0.5 * np.nanmax(depth)
        region &= np.nan_to_num(depth, nan=-1.0) >= cut
        named = True
    return region if named and region.any() else None


def _side_rooms(world: World, side: str) -> np.ndarray | None:
    rooms = [r for r in world.rooms if r.side == side]
    if not world.rooms:
        return None
    mask = np.zeros(world.shape, dtype=bool)
    for r in rooms:
        mask[r.row0 : r.row1, r.col0 : r.col1] = True
    return mask


def _all_rooms(world: World) -> np.ndarray:
    mask = np.zeros(world.shape, dtype=bool)
    for r in world.rooms:
        mask[r.row0 : r.row1, r.col0 : r.col1] = True
    return mask


def _middle_row(world: World) -> float:
    if world.corridor_rows is not None:
        return (world.corridor_rows[0] + world.corridor_rows[1] - 1) / 2
    return float(np.median(np.nonzero(world.reachable)[0]))


def sample_scenario_target(
    world: World,
    starts: Sequence[Position],
    rng: np.random.Generator,
    region: np.ndarray | None,
    min_distance: float,
) -> Position:
    """A scenario's search target: :func:`comres.world.sampling.sample_target` inside
    ``region`` (None: anywhere), at least ``min_distance`` from every start unless the region
    lies nearer than that (then only not on a start)."""
    from comres.world.sampling import sample_target

    try:
        return sample_target(
            world, rng, region=region, starts=starts, min_start_distance=min_distance
        )
    except ValueError:  # region too close to the starts: keep the region, drop the distance
        return sample_target(world, rng, region=region, starts=starts)


def build_scenarios(cfg: ExperimentConfig, maps: Sequence[MapInstance]) -> list[Scenario]:
    """Every (map, start) scenario of the experiment, independent of the planners.

    Starts and targets come from :mod:`comres.world.sampling` (starts clustered at the
    entrance or spread; targets on reachable free cells, at Euclidean distance greater than
    the sensor range from every start unless ``min_target_distance`` says otherwise), headings
    uniform in ``[-pi, pi)``, all from the scenario seed.
    """
    from comres.world.sampling import sample_starts

    _check_prior_regions(cfg, maps)
    search = next((t for t in cfg.tasks if t.kind == "search"), None)
    st = cfg.scenarios
    min_dist = _min_target_distance(cfg)
    out = []
    for m in maps:
        for k in range(st.starts_per_map):
            seed = stable_seed(cfg.seed, m.map_id, k)
            rng = np.random.default_rng(seed)
            if m.reference_starts is not None:
                starts = m.reference_starts
                _check_starts(m, starts)
            else:
                starts = tuple(
                    sample_starts(
                        m.world,
                        m.n_robots,
                        rng,
                        mode=st.start_mode,
                        d_safe=cfg.max_d_safe,
                        entrance_radius=st.entrance_radius,
                    )
                )
            headings = tuple(float(h) for h in rng.uniform(-math.pi, math.pi, size=len(starts)))
            target = oracle = None
            if search is not None:
                target = _target_for(m, search, starts, rng, k, min_dist)
                speeds = [t.v_max for t in cfg.team_specs(len(starts))]
                oracle = oracle_search_steps(
                    m.world, starts, target, sensor_range=cfg.max_sensor_range, speeds=speeds
                )
            out.append(Scenario(m.map_id, k, seed, tuple(starts), headings, target, oracle))
    return out


def _min_target_distance(cfg: ExperimentConfig) -> float:
    """Cells a sampled target keeps from every start: the setting, else sensor range + 1."""
    d = cfg.scenarios.min_target_distance
    return cfg.max_sensor_range + 1 if d is None else d


def near_target_warning(cfg: ExperimentConfig, scenarios: Sequence[Scenario]) -> str | None:
    """A warning when some search targets lie closer to a start than the distance rule asks
    (the target region is that near the starts, so the rule was relaxed, or the targets are
    the map's own) or are seen at spawn; None when every target keeps it."""
    min_dist = _min_target_distance(cfg)
    near = [
        s
        for s in scenarios
        if s.target is not None
        and (s.oracle_steps == 0 or min(math.dist(s.target, p) for p in s.starts) < min_dist - 1e-9)
    ]
    if not near:
        return None
    at_spawn = sum(s.oracle_steps == 0 for s in near)
    first = near[0]
    return (
        f"{len(near)} of {sum(s.target is not None for s in scenarios)} search targets lie "
        f"closer than {min_dist:g} cells to a start ({at_spawn} seen at spawn, so those searches"
        f" end at step 0), e.g. {first.map_id} start {first.start}: target {first.target}; "
        "the target region is that near the starts"
    )


def _check_starts(m: MapInstance, starts: Sequence[Position]) -> None:
    for p in starts:
        if not m.world.reachable[p]:
            raise ValueError(f"start {p} of map {m.map_id} is not a reachable free cell")


def _target_for(
    m: MapInstance,
    task: TaskEntry,
    starts: Sequence[Position],
    rng: np.random.Generator,
    k: int,
    min_dist: float,
) -> Position:
    if m.reference_targets is not None:
        ok = [p for p in m.reference_targets if m.world.observable[p]]
        if not ok:
            raise ValueError(f"map {m.map_id} has no observable interested point")
        return ok[k % len(ok)]
    region = None
    if task.target_region == "prior" and (task.prior or task.prior_regions):
        region = task_region_mask(m.world, task, starts)
    return sample_scenario_target(m.world, starts, rng, region, min_dist)
