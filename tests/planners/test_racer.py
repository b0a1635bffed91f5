"""RACER baseline: HGrid, distances, solvers, coordinator and end-to-end episodes."""

from __future__ import annotations

import math
from itertools import combinations

import numpy as np
import pytest

from comres.perception.frontiers import extract_frontier_clusters as _clusters
from comres.planners.base import CoordinationInput, LocalInput, RobotSpec, RobotState, TaskSpec
from comres.planners.racer import RacerCoordinator, round_robin_pairs
from comres.planners.racer_hgrid import (
    UNREACHABLE,
    HGrid,
    explorable_unknown,
    pairwise_steps,
    pairwise_steps_tcod,
)
from comres.planners.racer_routing import (
    greedy_pair_split,
    search_parameters,
    solve_open_path,
    solve_pair_cvrp,
)
from comres.planners.registry import make_planner
from comres.world.cells import FREE, OCCUPIED, UNKNOWN

# ---------------------------------------------------------------------------- HGrid


@pytest.mark.parametrize("shape", [(63, 47), (60, 60), (7, 31), (1, 5)])
def test_each_level_tiles_the_map_exactly(shape: tuple[int, int]) -> None:
    g = HGrid(shape, cell_size=10)
    for level in (1, 2):
        cover = np.zeros(shape, dtype=int)
        for c in np.flatnonzero(g.level == level):
            cover[g.r0[c] : g.r1[c], g.c0[c] : g.c1[c]] += 1
        assert cover.min() == 1 and cover.max() == 1
    # children lie inside their parent, coarse ids point back
    for p in range(g.n1):
        for k in g.children[p]:
            assert g.coarse[k] == p
            assert g.r0[p] <= g.r0[k] and g.r1[k] <= g.r1[p]
            assert g.c0[p] <= g.c0[k] and g.c1[k] <= g.c1[p]


def test_split_threshold_and_level_two_never_splits() -> None:
    g = HGrid((20, 20), cell_size=10)
    assert g.min_free[0] == math.ceil(0.076 * 100)
    grid = np.full((20, 20), UNKNOWN, dtype=np.int8)
    flat0 = [(r, c) for r in range(10) for c in range(10)][: int(g.min_free[0])]
    for r, c in flat0:
        grid[r, c] = FREE
    stats = g.compute_stats(grid, np.empty((0, 2)))
    assert g.apply_splits(stats) == []  # exactly min_free: no split
    r, c = [(r, c) for r in range(10) for c in range(10)][int(g.min_free[0])]
    grid[r, c] = FREE
    stats = g.compute_stats(grid, np.empty((0, 2)))
    assert g.apply_splits(stats) == [0]
    assert not g.active[0] and g.active[g.children[0]].all()
    grid[:, :] = FREE
    stats = g.compute_stats(grid, np.empty((0, 2)))
    assert g.apply_splits(stats) == [1, 2, 3]
    assert g.active[g.n1 :].all() and not g.active[: g.n1].any()
    assert g.apply_splits(stats) == []  # level-2 cells never split


def test_relevance_by_unknown_count_or_representative() -> None:
    g = HGrid((20, 20), cell_size=10, unknown_depth=-1)  # count every unknown cell
    grid = np.full((20, 20), OCCUPIED, dtype=np.int8)
    grid[0, : g.min_unknown] = UNKNOWN  # cell 0: exactly min_unknown unknown cells
    grid[0:5, 10 : 10 + g.min_unknown - 1] = FREE
    grid[0, 10 : 10 + g.min_unknown - 1] = UNKNOWN  # cell 1: one unknown short
    stats = g.compute_stats(grid, np.array([[15, 15]]))  # a representative in cell 3
    rel = g.relevant(stats)
    assert rel[0] and not rel[1] and not rel[2] and rel[3]


def test_explorable_unknown_ignores_rock_far_from_frontiers() -> None:
    grid = np.full((30, 30), UNKNOWN, dtype=np.int8)
    grid[10:20, 0:3] = FREE  # a strip whose right edge is a frontier
    unk = explorable_unknown(grid, depth=5)
    assert unk[15, 3] and unk[15, 7] and not unk[15, 8]
    assert not unk[:, 20:].any()
    assert explorable_unknown(np.zeros((5, 5), np.int8), depth=5).sum() == 0


def test_anchor_is_passable_and_nearest_unknown_centroid() -> None:
    g = HGrid((10, 10), cell_size=10, unknown_depth=-1)
    grid = np.full((10, 10), FREE, dtype=np.int8)
    grid[0:3, 7:10] = UNKNOWN
    grid[1, 8] = OCCUPIED
    stats = g.compute_stats(grid, np.empty((0, 2)))
    a = g.anchor(stats, 0)
    assert grid[a] != OCCUPIED
    assert math.dist(a, (1, 8)) == 1.0


# ---------------------------------------------------------------------------- distances


def test_pairwise_steps_matches_tcod_and_reports_unreachable() -> None:
    rng = np.random.default_rng(3)
    passable = rng.random((37, 53)) > 0.3
    passable[:, 40] = False  # a wall cutting the map in two
    pts = np.argwhere(passable)[rng.choice(int(passable.sum()), 70, replace=False)]
    d = pairwise_steps(passable, pts)
    assert np.array_equal(d, pairwise_steps_tcod(passable, pts))
    assert np.array_equal(d, d.T) and (np.diag(d) == 0).all()
    left = pts[:, 1] < 40
    assert (d[np.ix_(left, ~left)] == UNREACHABLE).all()


def test_pairwise_steps_rejects_points_outside() -> None:
    with pytest.raises(ValueError, match="inside"):
        pairwise_steps(np.ones((4, 4), bool), np.array([[4, 0]]))


# ---------------------------------------------------------------------------- solvers


def test_search_parameters_have_no_time_limit() -> None:
    for mh in ("greedy_descent", "guided_local_search"):
        p = search_parameters(metaheuristic=mh, solution_limit=50)
        assert not p.HasField("time_limit")
        assert p.solution_limit == 50
    with pytest.raises(ValueError, match="solution_limit"):
        search_parameters(solution_limit=0)
    with pytest.raises(ValueError, match="metaheuristic"):
        search_parameters(metaheuristic="simulated_annealing_forever")


def _instance(n: int, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    pts = rng.integers(0, 60, (n + 2, 2))
    dist = np.abs(pts[:, None, :] - pts[None, :, :]).max(-1)
    return dist[:2, 2:] - 5, dist[2:, 2:], rng.integers(0, 40, n)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_cvrp_respects_capacity_is_feasible_and_repeatable(seed: int) -> None:
    sc, cc, dem = _instance(25, seed)
    cap = max(int(0.75 * dem.sum()), int(dem.max()))
    params = search_parameters()
    routes = solve_pair_cvrp(sc, cc, dem, cap, params)
    assert routes is not None
    assert sorted(routes[0] + routes[1]) == list(range(25))
    for r in routes:
        assert dem[r].sum() <= cap
    assert solve_pair_cvrp(sc, cc, dem, cap, params) == routes
    g = search_parameters(metaheuristic="guided_local_search", solution_limit=200)
    assert solve_pair_cvrp(sc, cc, dem, cap, g) == solve_pair_cvrp(sc, cc, dem, cap, g)


def test_greedy_split_fallback_respects_capacity() -> None:
    sc, _, dem = _instance(12, 4)
    cap = max(int(0.75 * dem.sum()), int(dem.max()))
    r0, r1 = greedy_pair_split(sc, dem, cap)
    assert sorted(r0 + r1) == list(range(12))
    assert dem[r0].sum() <= cap and dem[r1].sum() <= cap


def test_open_path_visits_all_and_honours_the_end() -> None:
    # points on a line 0..5; start left of 0, end right of 5 -> visit in order
    xs = np.arange(6)
    cost = np.abs(xs[:, None] - xs[None, :])
    start = xs + 1
    end = 5 - xs + 1
    assert solve_open_path(start, cost, search_parameters(), end) == [0, 1, 2, 3, 4, 5]
    # end on the left side instead -> the path must run right to left after the start
    rev = solve_open_path(5 - xs + 1, cost, search_parameters(), xs + 1)
    assert rev == [5, 4, 3, 2, 1, 0]
    assert solve_open_path(np.array([3]), np.zeros((1, 1), int), search_parameters()) == [0]


def test_round_robin_covers_every_pair_once() -> None:
    assert round_robin_pairs(1) == []
    for n in range(2, 8):
        rounds = round_robin_pairs(n)
        flat = [p for rnd in rounds for p in rnd]
        assert sorted(flat) == list(combinations(range(n), 2))
        for rnd in rounds:  # a robot appears at most once per round
            ids = [x for p in rnd for x in p]
            assert len(ids) == len(set(ids))


# ---------------------------------------------------------------------------- coordinator


def _state(i: int, pos: tuple[int, int], waypoints: tuple = ()) -> RobotState:
    return RobotState(id=i, position=pos, heading=0.0, spec=RobotSpec(), waypoints=waypoints)


def _input(grid: np.ndarray, robots: list[RobotState], step: int = 0) -> CoordinationInput:
    g = grid.copy()
    g.setflags(write=False)
    return CoordinationInput(step=step, global_map=g, robots=tuple(robots), task=TaskSpec())


def test_rejects_bad_options() -> None:
    with pytest.raises(ValueError, match="preset"):
        RacerCoordinator(preset="lkh")
    with pytest.raises(ValueError, match="capacity_ratio"):
        RacerCoordinator(capacity_ratio=0.0)
    with pytest.raises(ValueError, match="queue"):
        RacerCoordinator(queue="all")
    with pytest.raises(ValueError, match="replan"):
        RacerCoordinator(replan="sometimes")


def test_registered_under_racer() -> None:
    assert isinstance(make_planner("racer"), RacerCoordinator)


def test_non_square_map_uses_row_col_positions() -> None:
    """Guards against the reference's (row, col) / (x, y) transposition."""
    grid = np.full((20, 60), UNKNOWN, dtype=np.int8)
    grid[6:15, 44:57] = FREE  # the robot's known neighbourhood, far right
    p = RacerCoordinator()
    p.reset(n_robots=1, shape=grid.shape, rng=0)
    plan = p.plan(_input(grid, [_state(0, (10, 50))]))
    wps = plan.waypoints[0]
    assert wps, "a robot beside frontiers must get waypoints"
    # every waypoint is a frontier cell of the known patch, near the robot
    for r, c in wps:
        assert grid[r, c] == FREE and 6 <= r < 15 and 44 <= c < 57
    hg = p.hgrid
    assert hg is not None
    cells = p.cell_lists[0]
    assert cells and all(hg.c1[c] > 34 for c in cells)  # cells around (10, 50), not (50, 10)


def test_zero_frontiers_gives_empty_plans() -> None:
    grid = np.zeros((30, 30), dtype=np.int8)  # fully known and free: nothing to explore
    p = RacerCoordinator()
    p.reset(n_robots=2, shape=grid.shape, rng=0)
    plan = p.plan(_input(grid, [_state(0, (5, 5)), _state(1, (20, 20))]))
    assert all(w == [] for w in plan.waypoints.values())
    local = p.local_plan(
        LocalInput(
            step=3, robot=_state(0, (5, 5)), own_map=grid, others=((20, 20),), task=TaskSpec()
        )
    )
    assert local == []


def test_pairs_split_the_cells_disjointly_and_robot_zero_starts_with_all() -> None:
    grid = np.full((40, 60), UNKNOWN, dtype=np.int8)
    grid[15:25, :] = FREE  # a known corridor with unknown on both sides
    robots = [_state(0, (20, 2)), _state(1, (20, 57)), _state(2, (17, 30))]
    p = RacerCoordinator()
    p.reset(n_robots=3, shape=grid.shape, rng=0)
    plan = p.plan(_input(grid, robots))
    lists = p.cell_lists
    flat = [c for v in lists.values() for c in v]
    assert len(flat) == len(set(flat)) and len(flat) > 6
    assert all(lists[r] for r in range(3)), "pair rounds must spread robot 0's initial cells"
    assert set(plan.waypoints) == {0, 1, 2}
    # robots at opposite ends get cells on their own side
    hg = p.hgrid
    assert hg is not None
    mean_col = {r: np.mean([(hg.c0[c] + hg.c1[c]) / 2 for c in lists[r]]) for r in (0, 1)}
    assert mean_col[0] < mean_col[1]


def test_local_plan_follows_own_cells_on_own_map() -> None:
    grid = np.full((40, 60), UNKNOWN, dtype=np.int8)
    grid[15:25, :] = FREE
    robots = [_state(0, (20, 2)), _state(1, (20, 57))]
    p = RacerCoordinator()
    p.reset(n_robots=2, shape=grid.shape, rng=0)
    p.plan(_input(grid, robots))
    hg = p.hgrid
    assert hg is not None
    own = grid.copy()
    own[10:15, 50:60] = FREE  # robot 1 saw more on its side since the coordination
    before = set(p.cell_lists[0])
    before1 = set(p.cell_lists[1])
    wps = p.local_plan(
        LocalInput(step=7, robot=robots[1], own_map=own, others=((20, 2),), task=TaskSpec())
    )
    assert wps and all(own[w] == FREE for w in wps)
    assert set(p.cell_lists[0]) == before  # only the asking robot's list is touched
    after1 = set(p.cell_lists[1])
    assert after1 < before1  # cells irrelevant on its own map left its list
    stats = hg.compute_stats(own, np.asarray([c.representative for c in _clusters(own)]))
    rel = hg.relevant(stats)
    assert not rel[sorted(before1 - after1)].any() and rel[sorted(after1)].all()
    inside = hg.cell_of(np.asarray(wps), np.asarray(p.cell_lists[1][:3]))
    assert (inside >= 0).all()  # goals lie in its first k = 3 cells


# ---------------------------------------------------------------------------- episodes

episode = pytest.importorskip("comres.simulation.episode")
generator = pytest.importorskip("comres.world.generator")


def _run(scale: str, seed: int, n_robots: int | None = None, **opts: object):  # type: ignore[no-untyped-def]
    world = generator.generate_building(scale, np.random.default_rng(seed))
    n = n_robots or generator.SCALE_ROBOTS[scale]
    cfg = episode.EpisodeConfig(task=TaskSpec("explore"), n_robots=n, seed=seed, max_steps=600)
    return episode.run_episode(world, RacerCoordinator(**opts), cfg)


@pytest.mark.parametrize("seed", [0, 1])
def test_explores_small_maps_within_budget(seed: int) -> None:
    res = _run("small", seed)
    assert res.success and res.steps <= 400


def test_explores_a_medium_map_within_budget() -> None:
    res = _run("medium", 0)
    assert res.success and res.steps <= 450


def test_single_robot_explores_a_small_map() -> None:
    res = _run("small", 0, n_robots=1)
    assert res.success and res.steps <= 600


def test_same_seed_repeats_bit_for_bit() -> None:
    a, b = _run("small", 2), _run("small", 2)
    assert a.steps == b.steps
    assert a.coverage_curve == b.coverage_curve
    assert a.path_lengths == b.path_lengths


def test_racer_preset_explores() -> None:
    res = _run("small", 1, preset="racer")
    assert res.success and res.steps <= 400


def test_tcod_distances_give_the_same_episode() -> None:
    a, b = _run("small", 3), _run("small", 3, distances="tcod")
    assert (a.steps, a.path_lengths) == (b.steps, b.path_lengths)
