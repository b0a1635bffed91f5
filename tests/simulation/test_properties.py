"""Property tests of the simulator's invariants over random buildings, teams and seeds."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from skimage.draw import line

from comres.planners.base import RobotSpec, TaskSpec
from comres.planners.registry import make_planner
from comres.simulation.episode import EpisodeConfig, Simulator, run_episode
from comres.world.cells import UNKNOWN
from comres.world.generator import generate_building


class InvariantChecker:
    """Observer asserting the motion/sensing invariants after every step."""

    def __init__(self) -> None:
        self.prev: list[tuple[int, int]] | None = None
        self.prev_cov = -1.0
        self.visited: set[tuple[int, int]] = set()
        self.tracks: dict[int, list[tuple[int, int]]] = {}  # cells after each move this step

    def on_start(self, sim: Simulator) -> None:
        self.prev = [r.position for r in sim.robots]
        self.tracks = {r.id: [r.position] for r in sim.robots}
        self.visited.update(self.prev)
        sense = sim.mover.on_move

        def record_and_sense(robot: Any) -> None:  # every pose a robot senses from
            self.visited.add(robot.position)
            self.tracks[robot.id].append(robot.position)
            sense(robot)

        sim.mover.on_move = record_and_sense
        self.check(sim)

    def on_step(self, sim: Simulator) -> None:
        assert self.prev is not None
        for robot, before in zip(sim.robots, self.prev, strict=True):
            step = max(abs(robot.position[0] - before[0]), abs(robot.position[1] - before[1]))
            assert step <= robot.spec.v_max, f"robot {robot.id} moved {step} cells"
        self.check_moves(sim)
        self.prev = [r.position for r in sim.robots]
        self.tracks = {r.id: [r.position] for r in sim.robots}
        self.visited.update(self.prev)
        self.check(sim)

    def check_moves(self, sim: Simulator) -> None:
        """Within a step, robots move at the same time: the k-th cells of all robots (a robot
        that stopped stays where it stopped) are apart, and no two robots swap cells or cross
        diagonals between their (k-1)-th and k-th cells."""
        specs = {r.id: r.spec for r in sim.robots}
        ids = sorted(self.tracks)
        length = max(len(t) for t in self.tracks.values())
        at = {i: t + [t[-1]] * (length - len(t)) for i, t in self.tracks.items()}
        for k in range(1, length):
            for a in ids:
                for b in ids:
                    if a >= b:
                        continue
                    need = max(specs[a].d_safe, specs[b].d_safe, 1.0)
                    d = math.dist(at[a][k], at[b][k])
                    assert d >= need - 1e-9, f"robots {a}, {b} are {d:.2f} apart at move {k}"
                    pa, qa, pb, qb = at[a][k - 1], at[a][k], at[b][k - 1], at[b][k]
                    assert not (pa == qb and pb == qa), f"robots {a}, {b} swap at move {k}"
                    if pa[0] != qa[0] and pa[1] != qa[1]:
                        cross = {(pa[0], qa[1]), (qa[0], pa[1])}
                        assert {pb, qb} != cross, f"robots {a}, {b} cross at move {k}"

    def check(self, sim: Simulator) -> None:
        walls = sim.walls
        for robot in sim.robots:
            assert not walls[robot.position], f"robot {robot.id} stands in a wall"
        pos = [r.position for r in sim.robots]
        for i in range(len(pos)):
            for j in range(i + 1, len(pos)):
                d = math.dist(pos[i], pos[j])
                need = max(sim.robots[i].spec.d_safe, sim.robots[j].spec.d_safe, 1.0)
                assert d >= need - 1e-9, f"robots {i} and {j} are {d:.2f} apart"
        assert sim.coverage >= self.prev_cov - 1e-12, "coverage decreased"
        self.prev_cov = sim.coverage


def _visible_superset(walls: np.ndarray, visited: set[tuple[int, int]], rng_: float) -> np.ndarray:
    """Cells in the disc of, or in line of sight (any heading) of, some visited cell."""
    h, w = walls.shape
    ok = np.zeros((h, w), bool)
    r = int(rng_)
    for pr, pc in visited:
        for dr in range(-r, r + 1):
            for dc in range(-r, r + 1):
                qr, qc = pr + dr, pc + dc
                if not (0 <= qr < h and 0 <= qc < w) or ok[qr, qc]:
                    continue
                if dr * dr + dc * dc <= 4:
                    ok[qr, qc] = True
                    continue
                if dr * dr + dc * dc > rng_ * rng_:
                    continue
                rr, cc = line(pr, pc, qr, qc)
                if not walls[rr[1:-1], cc[1:-1]].any():
                    ok[qr, qc] = True
    return ok


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    map_seed=st.integers(0, 1000),
    seed=st.integers(0, 1000),
    n=st.integers(1, 4),
    v_max=st.integers(1, 3),
    d_safe=st.sampled_from([1.0, 1.5, 2.0]),
)
def test_invariants_hold(map_seed: int, seed: int, n: int, v_max: int, d_safe: float) -> None:
    world = generate_building("small", map_seed)
    specs = tuple(RobotSpec(v_max=v_max, d_safe=d_safe) for _ in range(n))
    checker = InvariantChecker()
    cfg = EpisodeConfig(specs=specs, seed=seed, max_steps=80, t_h=20)
    sim_holder: dict[str, Any] = {}

    class Keep(InvariantChecker):
        def on_start(self, sim: Simulator) -> None:
            sim_holder["sim"] = sim
            checker.on_start(sim)

        def on_step(self, sim: Simulator) -> None:
            checker.on_step(sim)

    run_episode(world, make_planner("greedy"), cfg, observer=Keep())
    sim = sim_holder["sim"]
    known = sim.known_union
    allowed = _visible_superset(sim.walls, checker.visited, 10.0)
    assert not (known & ~allowed).any(), "a cell behind a wall became known"
    for robot in sim.robots:
        assert not ((robot.local_map != UNKNOWN) & ~known).any()


@settings(max_examples=5, deadline=None)
@given(map_seed=st.integers(0, 1000), seed=st.integers(0, 1000))
def test_same_seed_same_episode(map_seed: int, seed: int) -> None:
    world = generate_building("small", map_seed)
    cfg = EpisodeConfig(seed=seed, max_steps=150, task=TaskSpec("search"))
    a = run_episode(world, make_planner("greedy"), cfg).to_dict()
    b = run_episode(world, make_planner("greedy"), cfg).to_dict()
    for volatile in ("wall_seconds", "coordination_seconds", "coordination_seconds_mean"):
        a.pop(volatile)
        b.pop(volatile)
    assert a == b


def test_corridor_head_on_has_no_livelock() -> None:
    """Two robots swapping ends of a 1-cell corridor with a passing bay both arrive."""
    from comres.world.world import World

    walls = np.ones((5, 21), int)
    walls[2, 1:20] = 0
    walls[1, 10] = 0  # a bay to step into
    world = World.from_array(walls, entrance=(2, 1))
    cfg = EpisodeConfig(starts=((2, 1), (2, 19)), headings=(0.0, math.pi), max_steps=120)
    sim = Simulator(world, make_planner("greedy"), cfg)
    sim.robots[0].set_waypoints([(2, 19)])
    sim.robots[1].set_waypoints([(2, 1)])
    sim.planner.plan = lambda inp: __import__("comres.planners.base").planners.base.Plan()  # type: ignore[method-assign]
    for _ in range(100):
        sim.advance()
    assert math.dist(sim.robots[0].position, (2, 19)) < 1.5
    assert math.dist(sim.robots[1].position, (2, 1)) < 1.5
