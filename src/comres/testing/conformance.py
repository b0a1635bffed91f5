"""Conformance check that every coordinator (built-in or user-written) must pass.

>>> from comres.testing.conformance import check_planner
>>> check_planner("greedy")            # doctest: +SKIP
>>> check_planner(lambda: MyPlanner())  # doctest: +SKIP

:func:`check_planner` raises :class:`ConformanceError` (a ``ValueError``) with a message that
names the planner, the scenario and the rule broken. It checks that the planner

1. returns a :class:`~comres.planners.base.Plan` whose keys are known robot ids and whose
   waypoints are ``(row, col)`` pairs of integers inside the map, and a list of such pairs from
   ``local_plan``; diagnostics with a finite, non-negative ``wall_seconds``;
2. never modifies its inputs (maps are handed over read-only and compared afterwards);
3. handles a map with no frontiers at all, a single robot, and the first call at step 0;
4. is deterministic: two fresh instances reset with the same seed give the same waypoints;
5. never reads the ground truth: an episode on a world whose cells far from every robot's
   path (beyond sensor range + 2, so they can affect neither sensing nor motion) are flipped
   (free <-> occupied) follows exactly the same trajectories (needs the simulator,
   :mod:`comres.simulation.episode`; skipped with ``episodes=False``).

The scenarios are small hand-made buildings so the whole check runs in about a second for the
classic planners.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import ndimage

from comres.planners.base import (
    CoordinationInput,
    Coordinator,
    LocalInput,
    Plan,
    PlanDiagnostics,
    RobotSpec,
    RobotState,
    TaskSpec,
)
from comres.world.cells import FREE, OCCUPIED, UNKNOWN, Position

__all__ = ["ConformanceError", "building_map", "check_planner"]

PlannerFactory = Callable[[], Coordinator]


class ConformanceError(ValueError):
    """A coordinator broke one of the rules of :func:`check_planner`."""


def building_map(n_rooms: int = 3) -> np.ndarray:
    """A small ground truth: a corridor (rows 13..16) with ``n_rooms`` rooms on each side.

    Returns ``(30, 3 + 15 * n_rooms)`` int8 with FREE / OCCUPIED only (30 x 48 for three rooms);
    rooms are 9 x 13 with 2-cell doors, and the two left rooms on each side are joined by an
    inner opening.
    """
    if n_rooms < 2:
        raise ValueError(f"n_rooms must be >= 2, got {n_rooms}")
    width = 3 + 15 * n_rooms
    gt = np.full((30, width), OCCUPIED, dtype=np.int8)
    gt[13:17, 1 : width - 1] = FREE
    for c0 in range(2, width - 13, 15):
        gt[3:12, c0 : c0 + 13] = FREE  # top room, wall row 12
        gt[18:27, c0 : c0 + 13] = FREE  # bottom room, wall row 17
        door = c0 + 6
        gt[12, door : door + 2] = FREE
        gt[17, door : door + 2] = FREE
    gt[6:8, 15:17] = FREE  # inner openings between the left rooms
    gt[22:24, 15:17] = FREE
    return gt


@dataclass(frozen=True)
class _Scenario:
    label: str
    step: int
    belief: np.ndarray
    robots: tuple[RobotState, ...]


def _reveal(gt: np.ndarray, mask: np.ndarray) -> np.ndarray:
    out = np.full(gt.shape, UNKNOWN, dtype=np.int8)
    out[mask] = gt[mask]
    return out


def _states(positions: Sequence[Position]) -> tuple[RobotState, ...]:
    return tuple(
        RobotState(id=i, position=p, heading=0.0, spec=RobotSpec()) for i, p in enumerate(positions)
    )


def _scenarios(gt: np.ndarray) -> list[_Scenario]:
    h, w = gt.shape
    rows, cols = np.mgrid[0:h, 0:w]
    team = [(14, 2), (15, 4), (14, 6)]
    disc = np.zeros(gt.shape, dtype=bool)
    for r, c in team:
        disc |= (rows - r) ** 2 + (cols - c) ** 2 <= 16
    later = [(14, 12), (15, 20), (20, 8)]
    last = [(14, 30), (8, 24), (22, 38)]
    return [
        _Scenario("step 0, three robots, little known", 0, _reveal(gt, disc), _states(team)),
        _Scenario("step 25, three robots", 25, _reveal(gt, cols < 18), _states(later)),
        _Scenario("step 50, three robots", 50, _reveal(gt, cols < 34), _states(last)),
        _Scenario("single robot", 0, _reveal(gt, cols < 18), _states([(14, 10)])),
        _Scenario("no frontiers (map fully known)", 75, gt.copy(), _states([(14, 5), (15, 40)])),
    ]


def _name(make: PlannerFactory) -> str:
    return str(getattr(make, "__name__", "planner"))


def _fail(who: str, where: str, what: str) -> ConformanceError:
    return ConformanceError(f"planner {who!r} ({where}): {what}")


def _is_int(x: Any) -> bool:
    return isinstance(x, int | np.integer) and not isinstance(x, bool | np.bool_)


def _check_waypoints(
    who: str, where: str, rid: int, wps: Any, shape: tuple[int, int]
) -> list[Position]:
    if not isinstance(wps, list | tuple):
        raise _fail(
            who, where, f"waypoints of robot {rid} must be a list, got {type(wps).__name__}"
        )
    h, w = shape
    out: list[Position] = []
    for wp in wps:
        if not (isinstance(wp, tuple | list) and len(wp) == 2 and all(_is_int(v) for v in wp)):
            raise _fail(who, where, f"waypoint {wp!r} of robot {rid} is not a (row, col) int pair")
        r, c = int(wp[0]), int(wp[1])
        if not (0 <= r < h and 0 <= c < w):
            raise _fail(
                who, where, f"waypoint {(r, c)} of robot {rid} lies outside the {h}x{w} map"
            )
        out.append((r, c))
    return out


def _check_plan(
    who: str, where: str, plan: Any, inp: CoordinationInput
) -> dict[int, list[Position]]:
    if not isinstance(plan, Plan):
        raise _fail(who, where, f"plan() must return a Plan, got {type(plan).__name__}")
    if not isinstance(plan.waypoints, dict):
        raise _fail(who, where, "Plan.waypoints must be a dict {robot id: [(row, col), ...]}")
    if not isinstance(plan.diagnostics, PlanDiagnostics):
        raise _fail(who, where, "Plan.diagnostics must be a PlanDiagnostics")
    ws = plan.diagnostics.wall_seconds
    if not (isinstance(ws, int | float) and math.isfinite(ws) and ws >= 0):
        raise _fail(who, where, f"diagnostics.wall_seconds must be finite and >= 0, got {ws!r}")
    ids = {r.id for r in inp.robots}
    out: dict[int, list[Position]] = {}
    for rid, wps in plan.waypoints.items():
        if not _is_int(rid) or int(rid) not in ids:
            raise _fail(who, where, f"plan names robot {rid!r}; known robots are {sorted(ids)}")
        out[int(rid)] = _check_waypoints(who, where, int(rid), wps, inp.shape)
    return out


def _frozen(a: np.ndarray) -> np.ndarray:
    b = a.copy()
    b.setflags(write=False)
    return b


def _drive(who: str, planner: Coordinator, seed: int, gt: np.ndarray) -> list[Any]:
    """Run every scenario through ``plan`` and ``local_plan``; return what came out."""
    trace: list[Any] = []
    scen = _scenarios(gt)
    planner.reset(n_robots=3, shape=gt.shape, rng=seed)
    for sc in scen:
        if len(sc.robots) != 3:  # a new episode for a different team size
            planner.reset(n_robots=len(sc.robots), shape=gt.shape, rng=seed)
        where = sc.label
        belief = _frozen(sc.belief)
        inp = CoordinationInput(step=sc.step, global_map=belief, robots=sc.robots, task=TaskSpec())
        try:
            plan = planner.plan(inp)
        except ValueError as exc:
            if "read-only" in str(exc):
                raise _fail(who, where, "plan() wrote into its input map") from exc
            raise _fail(who, where, f"plan() raised {type(exc).__name__}: {exc}") from exc
        except Exception as exc:
            raise _fail(who, where, f"plan() raised {type(exc).__name__}: {exc}") from exc
        if not np.array_equal(belief, sc.belief):
            raise _fail(who, where, "plan() modified its input map")
        trace.append(_check_plan(who, where, plan, inp))
        for robot in sc.robots:
            own = _frozen(sc.belief)
            local = LocalInput(
                step=sc.step + 1,
                robot=robot,
                own_map=own,
                others=tuple(o.position for o in sc.robots if o.id != robot.id),
                task=TaskSpec(),
            )
            lw = f"{where}, local_plan of robot {robot.id}"
            try:
                wps = planner.local_plan(local)
            except Exception as exc:
                raise _fail(who, lw, f"local_plan() raised {type(exc).__name__}: {exc}") from exc
            if not np.array_equal(own, sc.belief):
                raise _fail(who, lw, "local_plan() modified its input map")
            trace.append(_check_waypoints(who, lw, robot.id, wps, gt.shape))
    return trace


def _trajectories(
    who: str, make: PlannerFactory, gt: np.ndarray, seed: int, steps: int
) -> tuple[list[list[Position]], np.ndarray]:
    """Robot positions after every step, and which cells some robot ever occupied."""
    from comres.simulation.episode import EpisodeConfig, run_episode
    from comres.world.world import World

    # the entrance pins the reachable region to the starts' one: flipped far walls can form a
    # larger free region, which the world would otherwise take as its reachable space
    world = World(gt, name="conformance", entrance=(14, 2))
    traj: list[list[Position]] = []

    visited = np.zeros(gt.shape, dtype=bool)
    visited[14, 2] = visited[15, 5] = True

    class _Rec:
        def on_step(self, sim: Any) -> None:
            pos = [(int(r.position[0]), int(r.position[1])) for r in sim.robots]
            traj.append(pos)
            for p in pos:
                visited[p] = True

    rec = _Rec()
    cfg = EpisodeConfig(
        task=TaskSpec(kind="explore", coverage_threshold=1.0),
        t_h=20,
        max_steps=steps,
        starts=((14, 2), (15, 5)),
        headings=(0.0, 0.0),
        seed=seed,
    )
    try:
        run_episode(world, make(), cfg, observer=rec)
    except Exception as exc:
        raise _fail(who, "episode", f"the episode raised {type(exc).__name__}: {exc}") from exc
    return traj, visited


def check_planner(
    name_or_factory: str | PlannerFactory,
    *,
    rng: int = 0,
    episodes: bool = True,
    episode_steps: int = 40,
) -> None:
    """Check that a coordinator follows the planner contract; raise on the first violation.

    Parameters
    ----------
    name_or_factory : str or callable
        A registered planner name (built with default options) or a zero-argument callable
        returning a fresh :class:`~comres.planners.base.Coordinator`.
    rng : int
        Seed handed to ``reset``.
    episodes : bool
        Also run the ground-truth independence check through the simulator.
    episode_steps : int
        Length of those episodes.

    Raises
    ------
    ConformanceError
        Naming the planner, the scenario and the broken rule.
    """
    if isinstance(name_or_factory, str):
        from comres.planners.registry import make_planner

        name = name_or_factory

        def make() -> Coordinator:
            return make_planner(name)

        who = name
    elif callable(name_or_factory):
        make = name_or_factory
        who = _name(make)
    else:
        raise ConformanceError(f"expected a planner name or factory, got {name_or_factory!r}")
    first = make()
    if not isinstance(first, Coordinator):
        raise _fail(who, "construction", f"expected a Coordinator, got {type(first).__name__}")
    gt = building_map(3)
    trace_a = _drive(who, first, rng, gt)
    trace_b = _drive(who, make(), rng, gt)
    if trace_a != trace_b:
        k = next(i for i, (a, b) in enumerate(zip(trace_a, trace_b, strict=True)) if a != b)
        raise _fail(
            who,
            "determinism",
            f"two instances reset with seed {rng} disagree at output {k}: "
            f"{trace_a[k]!r} vs {trace_b[k]!r}",
        )
    if not episodes:
        return
    wide = building_map(6)
    traj_a, visited = _trajectories(who, make, wide, rng, episode_steps)
    traj_again, _ = _trajectories(who, make, wide, rng, episode_steps)
    if traj_a != traj_again:
        raise _fail(who, "episode determinism", "the same seed gave different trajectories")
    # Cells farther than sensor range + 2 from every visited cell can influence neither what
    # the robots sense nor where they can move, so flipping them must change nothing for a
    # planner that reads only its inputs.
    reach = math.ceil(RobotSpec().sensor_range) + 2
    near = ndimage.binary_dilation(visited, structure=np.ones((3, 3), bool), iterations=reach)
    hidden = ~near
    if not hidden.any():
        return
    poisoned = wide.copy()
    poisoned[hidden] = np.where(wide[hidden] == FREE, OCCUPIED, FREE)
    traj_b, _ = _trajectories(who, make, poisoned, rng, episode_steps)
    n = min(len(traj_a), len(traj_b))
    if traj_a[:n] != traj_b[:n]:
        k = next(i for i in range(n) if traj_a[i] != traj_b[i])
        raise _fail(
            who,
            "ground-truth independence",
            f"flipping {int(hidden.sum())} cells far from every robot changed the positions at "
            f"step {k + 1}: {traj_a[k]} vs {traj_b[k]}; a planner may read only its inputs",
        )
