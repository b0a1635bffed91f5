"""AEP + DVC: gain estimators, Voronoi cells, selection rules, episodes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from comres.planners._aep_gain import gains, ray_table
from comres.planners._grid import GridGraph
from comres.planners.aep_dvc import AEPDVC
from comres.planners.base import CoordinationInput, LocalInput, RobotSpec, RobotState, TaskSpec
from comres.planners.registry import make_planner
from comres.world.cells import FREE, OCCUPIED, UNKNOWN

FOV = math.pi / 3


def _unknown_with_free_centre(n: int = 41) -> np.ndarray:
    g = np.full((n, n), UNKNOWN, dtype=np.int8)
    g[n // 2, n // 2] = FREE
    return g


# ---------------------------------------------------------------- gain
@pytest.mark.parametrize(("fov", "expected"), [(2 * math.pi, 311.0), (math.pi / 2, 77.8)])
def test_area_gain_matches_the_analytic_area(fov: float, expected: float) -> None:
    g = gains(_unknown_with_free_centre(), np.array([[20, 20]]), ray_table("area", 10.0, fov))
    assert g[0] == pytest.approx(expected, abs=0.1)
    # within 2 % of pi R^2 * fov / 2pi, the spec's check
    assert g[0] == pytest.approx(100 * fov / 2, rel=0.02)


def test_occupied_blocks_and_unknown_does_not() -> None:
    table = ray_table("area", 10.0, 2 * math.pi)
    grid = _unknown_with_free_centre()
    full = gains(grid, np.array([[20, 20]]), table)[0]
    walled = grid.copy()
    walled[:, :20] = OCCUPIED  # a wall right beside the robot hides the left half-plane
    half = gains(walled, np.array([[20, 20]]), table)[0]
    assert 0.45 * full < half < 0.56 * full
    known_free = grid.copy()
    known_free[:, :20] = FREE  # free passes and adds nothing; unknown behind it still counts
    known_free[:, :15] = UNKNOWN
    g_free = gains(known_free, np.array([[20, 20]]), table)[0]
    assert half < g_free < full


def _reference_loop_gain(grid: np.ndarray, r0: int, c0: int, sensor_range: int = 10) -> int:
    """The reference code's ``compute_aep_gain_2d``, transcribed loop for loop: Python's
    ``round`` (half to even) of the absolute sample, a cell met twice in a row counted once."""
    h, w = grid.shape
    per_ray = []
    for k in range(9):
        th = 2 * math.pi * k / 9
        d_row, d_col = math.sin(th), math.cos(th)
        seen, prev = 0, None
        for t in range(sensor_range + 1):
            r, c = round(r0 + t * d_row), round(c0 + t * d_col)
            if not (0 <= r < h and 0 <= c < w) or grid[r, c] == OCCUPIED:
                break
            if (r, c) != prev and grid[r, c] == UNKNOWN:
                seen += 1
            prev = (r, c)
        per_ray.append(seen)
    window = round(FOV / (2 * math.pi) * 9)
    return max(sum(per_ray[(i + j) % 9] for j in range(window)) for i in range(9))


def test_reference_gain_counts_cells_on_two_adjacent_rays() -> None:
    table = ray_table("reference", 10.0, FOV)
    assert table.window == 2
    assert table.g_max == 20.0
    grid = _unknown_with_free_centre()
    # at (20, 20) one ray meets a cell on two samples in a row: 19, not 20 (reference rule)
    assert gains(grid, np.array([[20, 20]]), table)[0] == _reference_loop_gain(grid, 20, 20)
    assert gains(grid, np.array([[20, 20]]), table)[0] == 19.0
    # Ray 0 points along +col: samples (20, 21..30). A wall at (20, 24) leaves 3 unknown cells
    # on ray 0; its neighbours (ray 1 at 40 deg, ray 8 at -40 deg) keep theirs.
    grid[20, 24] = OCCUPIED
    assert gains(grid, np.array([[20, 20]]), table)[0] == 19.0
    grid[:, 21:] = FREE  # now the right side is known: rays 0, 1, 8 see little
    assert gains(grid, np.array([[20, 20]]), table)[0] == _reference_loop_gain(grid, 20, 20)


def test_reference_gain_rounds_like_the_reference_code_at_every_cell() -> None:
    """Rounding the offsets instead of the absolute samples differs at about half the columns
    (a half rounds to even, so its side depends on the cell); found by review."""
    rng = np.random.default_rng(0)
    table = ray_table("reference", 10.0, FOV)
    for _ in range(60):
        grid = rng.choice([FREE, OCCUPIED, UNKNOWN], size=(25, 31), p=[0.4, 0.1, 0.5])
        grid = grid.astype(np.int8)
        cells = np.argwhere(grid == FREE)[:12]
        got = gains(grid, cells, table)
        want = [_reference_loop_gain(grid, int(r), int(c)) for r, c in cells]
        np.testing.assert_array_equal(got, want)


# ---------------------------------------------------------------- DVC
def test_geodesic_cells_do_not_reach_through_walls() -> None:
    grid = np.full((11, 11), FREE, dtype=np.int8)
    grid[5, :10] = OCCUPIED  # a wall with a gap at the right end
    labels = GridGraph(grid != OCCUPIED).voronoi([(4, 0), (8, 0)])
    # (6, 0) is one step from robot 0 straight down, but the wall forces a detour.
    assert labels[6, 0] == 1
    assert labels[4, 5] == 0
    assert labels[5, 0] == -1  # wall cells are never owned


def test_voronoi_ties_to_lower_index_and_own_cells() -> None:
    grid = np.full((9, 9), FREE, dtype=np.int8)
    for seeds in ([(0, 0), (0, 8)], [(0, 8), (0, 0)]):
        labels = GridGraph(grid != OCCUPIED).voronoi(seeds)
        assert labels[0, 4] == 0  # equidistant
        assert labels[seeds[0]] == 0 and labels[seeds[1]] == 1


def test_unreachable_cells_are_unowned() -> None:
    grid = np.full((7, 7), FREE, dtype=np.int8)
    grid[:, 3] = OCCUPIED
    labels = GridGraph(grid != OCCUPIED).voronoi([(0, 0)])
    assert (labels[:, 4:] == -1).all()
    assert (labels[:, :3] == 0).all()


def test_euclidean_partition_matches_argmin() -> None:
    grid = np.full((20, 30), UNKNOWN, dtype=np.int8)
    seeds = [(2, 3), (15, 20), (10, 10)]
    labels = AEPDVC(voronoi="euclidean").partition(grid, seeds)
    rows, cols = np.mgrid[0:20, 0:30]
    d2 = np.stack([(rows - r) ** 2 + (cols - c) ** 2 for r, c in seeds])
    assert np.array_equal(labels, np.argmin(d2, axis=0))


# ---------------------------------------------------------------- selection
def _corridor_input(step: int = 0) -> CoordinationInput:
    """Known free corridor rows 10..14 of cols 0..24, walled below; unknown elsewhere."""
    g = np.full((25, 60), UNKNOWN, dtype=np.int8)
    g[15, :25] = OCCUPIED
    g[10:15, :25] = FREE
    g.setflags(write=False)
    robots = tuple(
        RobotState(id=i, position=p, heading=0.0, spec=RobotSpec())
        for i, p in enumerate([(12, 2), (12, 22)])
    )
    return CoordinationInput(step=step, global_map=g, robots=robots, task=TaskSpec())


def test_same_seed_same_waypoints_and_different_seed_differs() -> None:
    outs, caches = [], []
    for seed in (3, 3, 4):
        p = AEPDVC()
        p.reset(n_robots=2, shape=(25, 60), rng=seed)
        outs.append([p.plan(_corridor_input(s)).waypoints for s in (0, 50, 100)])
        caches.append([c.tolist() for c in p._caches])
    assert outs[0] == outs[1]
    assert caches[0] == caches[1]
    assert caches[0] != caches[2]  # the draw order depends on the seed


def test_waypoints_lie_in_own_cell_far_enough_and_are_free() -> None:
    inp = _corridor_input()
    p = AEPDVC()
    p.reset(n_robots=2, shape=inp.shape, rng=0)
    plan = p.plan(inp)
    labels = p.partition(inp.global_map, [r.position for r in inp.robots])
    for robot in inp.robots:
        (wp,) = plan.waypoints[robot.id]
        assert inp.global_map[wp] == FREE
        assert labels[wp] == robot.id
        assert max(abs(wp[0] - robot.position[0]), abs(wp[1] - robot.position[1])) >= 5
    assert plan.diagnostics.wall_seconds > 0


def test_cache_is_capped_and_cleaned_to_the_region() -> None:
    p = AEPDVC(cache_max=7)
    inp = _corridor_input()
    p.reset(n_robots=2, shape=inp.shape, rng=0)
    for _ in range(5):
        p.plan(inp)
        labels = p.partition(inp.global_map, [r.position for r in inp.robots])
        for rid, cache in enumerate(p._caches):
            assert cache.shape[0] <= 7
            assert (labels[cache[:, 0], cache[:, 1]] == rid).all()


def test_min_cost_skips_near_candidates_then_falls_back_to_frontier() -> None:
    # A tiny known pocket: every free cell is closer than min_cost, so AEP and the cache yield
    # nothing and the frontier fallback answers.
    g = np.full((30, 30), UNKNOWN, dtype=np.int8)
    g[10:15, 10:15] = FREE  # every free cell within 3 moves (< min_cost 5) of the robot
    g.setflags(write=False)
    robots = (RobotState(id=0, position=(11, 11), heading=0.0, spec=RobotSpec()),)
    inp = CoordinationInput(step=0, global_map=g, robots=robots)
    p = AEPDVC()
    p.reset(n_robots=1, shape=g.shape, rng=0)
    plan = p.plan(inp)
    assert plan.diagnostics.fallbacks == 1
    wp = plan.waypoints[0][0]
    assert any((f.cells == wp).all(axis=1).any() for f in inp.frontiers)
    assert (wp[0] - 11) ** 2 + (wp[1] - 11) ** 2 >= 1.5**2, "never a frontier already reached"
    idle = AEPDVC(frontier_fallback=False)
    idle.reset(n_robots=1, shape=g.shape, rng=0)
    assert idle.plan(inp).waypoints == {0: []}


def test_global_cache_fallback_uses_other_robots_cache() -> None:
    p = AEPDVC(global_cache_fallback=True, frontier_fallback=False)
    inp = _corridor_input()
    p.reset(n_robots=2, shape=inp.shape, rng=0)
    p.plan(inp)
    assert sum(c.shape[0] for c in p._caches) > 0
    # Robot 0 in a pocket of its own: nothing in its region, but robot 1's cache is global.
    g = np.array(inp.global_map)
    local = LocalInput(
        step=10,
        robot=inp.robots[0],
        own_map=g,
        others=(inp.robots[1].position,),
        task=TaskSpec(),
    )
    p._labels = np.full(g.shape, 1)  # everything belongs to robot 1
    p._caches[0] = np.zeros((0, 2), dtype=np.int64)
    wp = p.local_plan(local)
    assert len(wp) == 1


def test_local_plan_uses_own_map_and_last_region() -> None:
    inp = _corridor_input()
    p = AEPDVC()
    p.reset(n_robots=2, shape=inp.shape, rng=0)
    p.plan(inp)
    own = np.array(inp.global_map)
    local = LocalInput(
        step=5, robot=inp.robots[1], own_map=own, others=(inp.robots[0].position,), task=TaskSpec()
    )
    (wp,) = p.local_plan(local)
    assert p._labels is not None and p._labels[wp] == 1
    assert own[wp] == FREE


def test_bad_options_raise() -> None:
    with pytest.raises(ValueError, match="gain"):
        AEPDVC(gain="nope")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="n_samples"):
        AEPDVC(n_samples=0)
    with pytest.raises(ValueError, match="voronoi"):
        make_planner("aep-dvc", voronoi="manhattan")


def test_count_mask_restricts_the_gain() -> None:
    table = ray_table("area", 10.0, 2 * math.pi)
    grid = _unknown_with_free_centre()
    right = np.zeros(grid.shape, dtype=bool)
    right[:, 21:] = True
    full = gains(grid, np.array([[20, 20]]), table)[0]
    half = gains(grid, np.array([[20, 20]]), table, right)[0]
    assert 0.4 * full < half < 0.55 * full


def test_every_plan_recompute_uses_current_positions() -> None:
    inp = _corridor_input()
    grid = np.array(inp.global_map)
    for mode, expect_side in (("coordination", "left"), ("every_plan", "right")):
        p = AEPDVC(recompute=mode)  # type: ignore[arg-type]
        p.reset(n_robots=2, shape=inp.shape, rng=0)
        p.plan(inp)  # cells: robot 0 owns the left half, robot 1 the right half
        # Robot 0 has meanwhile driven to the far right, robot 1 to the far left.
        moved0 = RobotState(id=0, position=(12, 24), heading=0.0, spec=RobotSpec())
        local = LocalInput(step=20, robot=moved0, own_map=grid, others=((12, 2),), task=TaskSpec())
        (wp,) = p.local_plan(local)
        # old cell of robot 0: columns <= 12; recomputed cell: columns >= 13
        assert (wp[1] <= 12) if expect_side == "left" else (wp[1] >= 13), (mode, wp)


def test_count_in_region_only_option_runs() -> None:
    inp = _corridor_input()
    p = AEPDVC(count_in_region_only=True, gain="area")
    p.reset(n_robots=2, shape=inp.shape, rng=0)
    plan = p.plan(inp)
    assert set(plan.waypoints) == {0, 1}
    with pytest.raises(ValueError, match="recompute"):
        AEPDVC(recompute="sometimes")  # type: ignore[arg-type]
