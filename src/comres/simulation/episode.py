"""The episode loop (the paper's Algorithm 1) and the simulator that runs it.

Order of one step ``t``:

1. Coordination when ``t % t_h == 0`` (so at step 0, before the first move, then every
   ``t_h``): fuse the local maps (element-wise max: occupied > free > unknown), share the fused
   map with every robot, build a :class:`CoordinationInput`, call the planner (timed with
   ``perf_counter``), validate the plan and hand each robot its queue.
2. Each robot, in an order rotating with ``t``: waypoints it has reached leave its queue; if
   the last one still borders an unknown cell, the robot spends the step facing it and
   sensing (D14); if its queue is empty it asks the planner's local rule on its own map (the
   backup controller); then it moves (see :mod:`comres.simulation.motion`) and senses after
   every move. A robot left with nothing to do turns in place by one field of view and
   senses.
3. ``t += 1``; coverage is recorded; the task is checked on the union of all robots' knowledge.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from comres.navigation.astar import passable_components
from comres.perception.frontiers import FrontierCluster
from comres.planners.base import CoordinationInput, Coordinator, LocalInput, Plan, RobotSpec
from comres.sensing.sensor import observe
from comres.simulation.config import EpisodeConfig, EpisodeResult
from comres.simulation.motion import Mover
from comres.simulation.observers import Fanout, JsonlLog
from comres.simulation.robot import Robot
from comres.simulation.starts import episode_default_target, team_default_starts
from comres.world.cells import OCCUPIED, UNKNOWN, Position
from comres.world.world import World

__all__ = ["EpisodeConfig", "EpisodeResult", "Simulator", "run_episode"]


class Simulator:
    """A running episode. Ground truth stays here; planners see snapshots only."""

    def __init__(self, world: World, planner: Coordinator, config: EpisodeConfig) -> None:
        self.world = world
        self.planner = planner
        self.config = config
        seeds = np.random.SeedSequence(config.seed).spawn(3)
        self._heading_rng = np.random.default_rng(seeds[0])
        self.walls = world.ground_truth == OCCUPIED
        self._gt_flat = world.ground_truth.ravel()
        specs = self._team_specs()
        starts = (
            list(config.starts) if config.starts is not None else team_default_starts(world, specs)
        )
        self._check_starts(starts, specs)
        if config.headings is not None:
            headings = [float(h) for h in config.headings]
        else:
            headings = list(self._heading_rng.uniform(-math.pi, math.pi, size=len(specs)))
        self.robots = [
            Robot.spawn(i, tuple(map(int, p)), headings[i], specs[i], world.shape)  # type: ignore[arg-type]
            for i, p in enumerate(starts)
        ]
        self.starts: list[Position] = [r.position for r in self.robots]
        self.target: Position | None = None
        if config.task.kind == "search":
            self.target = config.target or episode_default_target(
                world, config.seed, self.starts, specs
            )
            self._check_target(self.target)
        self.step = 0
        self.known_union = np.zeros(world.shape, dtype=bool)
        self._obs_flat = world.observable.ravel()
        self._reach_flat = world.reachable.ravel()
        self._known_observable = 0
        self._known_reachable_free = 0
        self.coverage_curve: list[float] = []
        self.coordination_seconds: list[float] = []
        self.fallbacks = 0
        self.plan_totals = {k: 0 for k in ("model_calls", "tokens_in", "tokens_out", "retries")}
        self.plan_totals |= {"repairs": 0, "plan_fallbacks": 0, "dropped": 0}
        self._pending: list[tuple[int, int, Plan]] = []  # (due step, requested step, plan)
        self._last_applied = -1
        self._last_frontiers: tuple[FrontierCluster, ...] = ()
        self.mover = Mover(self.walls, self._sense, soft_penalties=config.soft_penalties)
        planner.reset(
            n_robots=len(self.robots), shape=world.shape, rng=np.random.default_rng(seeds[2])
        )
        for robot in self.robots:
            self._sense(robot)
        self.coverage_curve.append(self.coverage)

    def _team_specs(self) -> list[RobotSpec]:
        cfg = self.config
        if cfg.specs is not None:
            return list(cfg.specs)
        n = cfg.n_robots or (len(cfg.starts) if cfg.starts else None)
        if n is None:
            n = int(self.world.meta.get("robots", 2))  # type: ignore[call-overload]
        return [RobotSpec() for _ in range(n)]

    def _check_starts(self, starts: list[Position], specs: list[RobotSpec]) -> None:
        if len(starts) != len(specs):
            raise ValueError(f"{len(starts)} start cells for {len(specs)} robots")
        h, w = self.world.shape
        for i, (r, c) in enumerate(starts):
            if not (0 <= r < h and 0 <= c < w):
                raise ValueError(f"start {i} ({r}, {c}) lies outside the {h}x{w} map")
            if not self.world.reachable[r, c]:
                why = "inside a wall" if self.walls[r, c] else "outside the reachable free space"
                raise ValueError(f"start {i} ({r}, {c}) is {why}")
        for i in range(len(starts)):
            for j in range(i + 1, len(starts)):
                d = math.dist(starts[i], starts[j])
                if d < max(specs[i].d_safe, specs[j].d_safe, 1.0):
                    raise ValueError(
                        f"starts {i} {starts[i]} and {j} {starts[j]} are {d:.2f} cells apart, "
                        "closer than the safety distance"
                    )

    def _check_target(self, target: Position) -> None:
        h, w = self.world.shape
        r, c = target
        if not (0 <= r < h and 0 <= c < w):
            raise ValueError(f"target ({r}, {c}) lies outside the {h}x{w} map")
        if not self.world.observable[r, c]:
            raise ValueError(f"target ({r}, {c}) can never be observed from the reachable space")

    # -- sensing and knowledge ------------------------------------------------------------
    def _sense(self, robot: Robot) -> None:
        idx = observe(
            self.walls,
            robot.position,
            robot.heading,
            sensor_range=robot.spec.sensor_range,
            fov=robot.spec.fov,
        )
        local = robot.local_map.ravel()
        values = self._gt_flat[idx]
        if (local[idx] != values).any():
            local[idx] = values
            robot.map_version += 1
        new = idx[~self.known_union.ravel()[idx]]
        if new.size:
            self.known_union.ravel()[new] = True
            self._known_observable += int(self._obs_flat[new].sum())
            self._known_reachable_free += int(self._reach_flat[new].sum())

    @property
    def coverage(self) -> float:
        """Paper coverage: known cells over observable cells."""
        return self._known_observable / self.world.n_observable

    @property
    def coverage_reference(self) -> float:
        """Reference coverage: known free over reachable free cells."""
        return self._known_reachable_free / self.world.n_reachable_free

    def fused_map(self) -> np.ndarray:
        """Element-wise union of every robot's map (occupied > free > unknown)."""
        out: np.ndarray = np.maximum.reduce([r.local_map for r in self.robots])
        return out

    def done(self) -> bool:
        """Whether the task is complete."""
        cfg = self.config
        if cfg.task.kind == "search":
            assert self.target is not None
            return bool(self.known_union[self.target])
        cov = self.coverage if cfg.coverage == "paper" else self.coverage_reference
        return cov >= cfg.task.coverage_threshold - 1e-12

    # -- coordination ---------------------------------------------------------------------
    def coordination_input(self, fused: np.ndarray | None = None) -> CoordinationInput:
        """What a coordinator sees now: a read-only copy of the fused map and snapshots."""
        view = (self.fused_map() if fused is None else fused).copy()
        view.setflags(write=False)
        return CoordinationInput(
            step=self.step,
            global_map=view,
            robots=tuple(r.snapshot() for r in self.robots),
            task=self.config.task,
            t_h=self.config.t_h,
            c_max=self.config.c_max,
            start_positions=tuple(self.starts),
            previous_frontiers=self._last_frontiers,
        )

    def _coordinate(self, observer: Any) -> None:
        fused = self.fused_map()
        if self.config.share_maps:
            for r in self.robots:
                if not np.array_equal(r.local_map, fused):
                    r.local_map[...] = fused
                    r.map_version += 1
        inp = self.coordination_input(fused)
        t0 = time.perf_counter()
        plan = self.planner.plan(inp)
        seconds = time.perf_counter() - t0
        self.coordination_seconds.append(seconds)
        self._last_frontiers = inp.frontiers  # ids carry over to the next call
        if not plan.diagnostics.wall_seconds:
            plan.diagnostics.wall_seconds = seconds
        d = plan.diagnostics
        for key in ("model_calls", "tokens_in", "tokens_out", "retries", "repairs", "dropped"):
            self.plan_totals[key] += int(getattr(d, key))
        self.plan_totals["plan_fallbacks"] += int(d.fallbacks)
        self._validate(plan, fused)
        if observer is not None and hasattr(observer, "on_plan"):
            observer.on_plan(self, inp, plan)
        delay = 0
        if self.config.plan_latency == "wall":
            delay = math.ceil(seconds / self.config.step_seconds)
        self._pending.append((self.step + delay, self.step, plan))

    def _validate(self, plan: Plan, fused: np.ndarray) -> None:
        """Drop waypoints that are out of bounds, occupied or unreachable (counted)."""
        h, w = fused.shape
        clean: dict[int, list[Position]] = {}
        labels: np.ndarray | None = None
        for rid, wps in plan.waypoints.items():
            if not (isinstance(rid, int | np.integer) and 0 <= rid < len(self.robots)):
                self.plan_totals["dropped"] += len(wps)
                continue
            robot = self.robots[int(rid)]
            keep: list[Position] = []
            for wp in wps:
                try:
                    r, c = int(wp[0]), int(wp[1])
                except (TypeError, ValueError, IndexError):
                    self.plan_totals["dropped"] += 1
                    continue
                if not (0 <= r < h and 0 <= c < w) or fused[r, c] == OCCUPIED:
                    self.plan_totals["dropped"] += 1
                    continue
                if labels is None:
                    labels = passable_components(fused)
                if labels[r, c] != labels[robot.position]:
                    self.plan_totals["dropped"] += 1
                    continue
                keep.append((r, c))
            clean[int(rid)] = keep
        plan.waypoints = clean

    def _apply_due_plans(self) -> None:
        due = sorted((req, p) for at, req, p in self._pending if at <= self.step)
        self._pending = [x for x in self._pending if x[0] > self.step]
        for requested, plan in due:
            if requested < self._last_applied:  # a newer plan is already in force
                continue
            self._last_applied = requested
            for rid, wps in plan.waypoints.items():
                self.robots[rid].set_waypoints(list(wps))

    # -- stepping -------------------------------------------------------------------------
    def _ensure_queue(self, robot: Robot) -> bool:
        """Give a robot with an empty queue its next waypoints; True if it spent the step
        looking at a waypoint it has just reached instead (it does not move then)."""
        # a waypoint reached by the last move is dropped first, so that a robot that has just
        # reached its last one asks for the next now and moves in this step (as the reference
        # does), instead of finding its queue empty only inside the move and losing the step
        for goal in self.mover.pop_reached(robot):
            if self._look_at(robot, goal):
                return True
        # an idle robot asks again only once its map has changed (it looks around meanwhile)
        if robot.waypoints or robot.idle_at_version == robot.map_version:
            return False
        others = tuple(o.position for o in self.robots if o is not robot)
        own = robot.local_map.view()
        own.setflags(write=False)
        wps = self.planner.local_plan(
            LocalInput(
                step=self.step,
                robot=robot.snapshot(),
                own_map=own,
                others=others,
                task=self.config.task,
                c_max=self.config.c_max,
            )
        )
        h, w = own.shape
        keep: list[Position] = []
        for wp in wps or ():
            try:
                r, c = int(wp[0]), int(wp[1])
            except (TypeError, ValueError, IndexError):
                self.plan_totals["dropped"] += 1
                continue
            if not (0 <= r < h and 0 <= c < w) or own[r, c] == OCCUPIED:
                self.plan_totals["dropped"] += 1
                continue
            keep.append((r, c))
        if keep:
            robot.set_waypoints(keep, fallback=True)
            self.fallbacks += 1
        else:
            robot.idle_at_version = robot.map_version
        return False

    def _look_at(self, robot: Robot, goal: Position) -> bool:
        """Turn to face the unknown 4-neighbours of a waypoint just reached (any in the
        queue), if it still has any, and sense (deviation D14); a look that reveals nothing
        costs no step. Without it a robot can reach a frontier from a cell whose field of
        view misses the unknown cell beside it, and the nearest-frontier rule then sends it
        back and forth between two such frontiers forever (or a planner's ordered list puts
        that frontier first again at every coordination step)."""
        grid = robot.local_map
        h, w = grid.shape
        r, c = goal
        unknown = [
            (r + dr, c + dc)
            for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1))
            if 0 <= r + dr < h and 0 <= c + dc < w and grid[r + dr, c + dc] == UNKNOWN
        ]
        if not unknown:
            return False
        tr = sum(p[0] for p in unknown) / len(unknown) - robot.position[0]
        tc = sum(p[1] for p in unknown) / len(unknown) - robot.position[1]
        if tr == 0 and tc == 0:
            return False
        heading, version = robot.heading, robot.map_version
        robot.heading = math.atan2(tr, tc)
        self._sense(robot)
        if robot.map_version == version:  # nothing new in view (a short or narrow sensor)
            robot.heading = heading
            return False
        return True

    def _look_around(self, robot: Robot) -> None:
        """An idle robot turns in place by one field of view and senses (deviation D4)."""
        robot.heading = (robot.heading + robot.spec.fov + math.pi) % (2 * math.pi) - math.pi
        self._sense(robot)

    def advance(self, observer: Any = None) -> None:
        """Run one step."""
        if self.step % self.config.t_h == 0:
            self._coordinate(observer)
        self._apply_due_plans()
        n = len(self.robots)
        order = [self.robots[(self.step + k) % n] for k in range(n)]
        before = {r.id: r.position for r in order}
        # the k-th moves of all robots before anyone's (k+1)-th, so fast robots never pass
        # through each other within a step; with v_max = 1 this is one round, as it always was
        moving = order
        for k in range(max(r.spec.v_max for r in order)):
            self.mover.begin_step()
            still = []
            for robot in moving:
                if self._ensure_queue(robot):
                    continue
                others = [o for o in self.robots if o is not robot]
                if self.mover.advance(robot, others) and k + 1 < robot.spec.v_max:
                    still.append(robot)
                elif robot.position == before[robot.id] and not robot.waypoints:
                    self._look_around(robot)
            moving = still
            if not moving:
                break
        self.step += 1
        self.coverage_curve.append(self.coverage)

    def result(self, success: bool, wall_seconds: float) -> EpisodeResult:
        """The episode's record."""
        totals = self.plan_totals
        return EpisodeResult(
            task=self.config.task.kind,
            planner=self.planner.name or type(self.planner).__name__,
            world=self.world.name,
            n_robots=len(self.robots),
            seed=self.config.seed,
            success=success,
            steps=self.step,
            coverage=self.coverage,
            coverage_reference=self.coverage_reference,
            coverage_curve=[round(x, 6) for x in self.coverage_curve],
            path_lengths=[round(r.path_length, 6) for r in self.robots],
            coordination_seconds=self.coordination_seconds,
            starts=self.starts,
            target=self.target,
            model_calls=totals["model_calls"],
            tokens_in=totals["tokens_in"],
            tokens_out=totals["tokens_out"],
            retries=totals["retries"],
            repairs=totals["repairs"],
            plan_fallbacks=totals["plan_fallbacks"],
            fallbacks=self.fallbacks,
            dropped_waypoints=totals["dropped"] + self.mover.dropped,
            wall_seconds=wall_seconds,
            config=self.config.to_dict(),
        )


def run_episode(
    world: World,
    planner: Coordinator,
    config: EpisodeConfig | None = None,
    *,
    observer: Any = None,
    log_path: str | Path | None = None,
    progress: Callable[[Simulator], None] | None = None,
) -> EpisodeResult:
    """Run one episode to success or the step limit.

    Parameters
    ----------
    world : World
    planner : Coordinator
    config : EpisodeConfig
    observer : object, optional
        With any of ``on_start(sim)``, ``on_step(sim)``, ``on_plan(sim, inp, plan)``.
    log_path : path, optional
        Write a JSON-lines log (start, every plan, every step, end).
    progress : callable, optional
        Called with the simulator after every step.
    """
    cfg = config or EpisodeConfig()
    t0 = time.perf_counter()
    sim = Simulator(world, planner, cfg)
    observers = [o for o in (observer,) if o is not None]
    log_file = open(log_path, "w", encoding="utf-8") if log_path else None  # noqa: SIM115
    try:
        if log_file is not None:
            log = JsonlLog(log_file)
            log.write(
                {
                    "event": "start",
                    "world": world.name,
                    "config": cfg.to_dict(),
                    "starts": [list(p) for p in sim.starts],
                    "target": list(sim.target) if sim.target else None,
                }
            )
            observers.append(log)
        multi = Fanout(observers)
        multi.on_start(sim)
        success = sim.done()
        while not success and sim.step < cfg.max_steps:
            sim.advance(multi)
            multi.on_step(sim)
            if progress is not None:
                progress(sim)
            success = sim.done()
        result = sim.result(success, time.perf_counter() - t0)
        if log_file is not None:
            log.write({"event": "end", "result": result.to_dict()})
        return result
    finally:
        if log_file is not None:
            log_file.close()
