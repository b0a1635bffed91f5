"""Joint team routing, the candidate generators and the layout reading behind them."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_offline import _episode, corridor_map, make_input, request, tee_map

import comres.reasoning.offline as offline
from comres.reasoning.candidates import (
    _visible_gain,
    corridor_points,
    move_off_robots,
    skeleton_tips,
)
from comres.reasoning.prior_layout import infer_layout
from comres.reasoning.structural import Candidate, StructuralConfig, plan_structural
from comres.reasoning.structural_config import (
    geodesic_fields,
    pairwise_geodesic,
    point_distances,
    reachable_from,
)
from comres.reasoning.tours import plan_tours, solve_team_routes
from comres.world.cells import FREE, OCCUPIED, UNKNOWN


def _line_costs(xs):
    x = np.asarray(xs, float)
    return np.abs(x[:, None] - x[None, :])


def test_two_robots_split_a_line_of_stops_and_visit_them_in_order():
    stops = [-30, -20, -10, 10, 20, 30]
    start = np.abs(np.array([stops, stops], float))  # both robots at 0
    routes = solve_team_routes(start, _line_costs(stops), np.full(6, 100.0))
    sides = sorted(tuple(np.sign([stops[j] for j in r])) for r in routes)
    assert sides == [(-1, -1, -1), (1, 1, 1)]  # one side each: nobody doubles back
    for r in routes:
        assert [abs(stops[j]) for j in r] == [10, 20, 30]  # nearest first, along the line


def test_a_stop_worth_less_than_the_detour_is_left_out():
    stops = [10, 40]
    start = np.array([[10.0, 40.0]])
    cost = _line_costs(stops)
    # the detour is 30 moves, which also lengthens the longest route by 30 (span weight 1)
    assert solve_team_routes(start, cost, np.array([100.0, 20.0])) == [[0]]
    assert solve_team_routes(start, cost, np.array([100.0, 80.0])) == [[0, 1]]
    assert solve_team_routes(start, cost, np.zeros(2)) == [[]]


def test_the_horizon_caps_every_route():
    stops = [10, 20, 30, 40]
    start = np.array([stops], float)
    routes = solve_team_routes(start, _line_costs(stops), np.full(4, 100.0), horizon=25)
    assert routes == [[0, 1]]


def test_unreachable_stops_are_never_routed_and_bad_shapes_raise():
    start = np.array([[5.0, np.inf]])
    cost = np.array([[0.0, np.inf], [np.inf, 0.0]])
    assert solve_team_routes(start, cost, np.full(2, 100.0)) == [[0]]
    with pytest.raises(ValueError, match="prize"):
        solve_team_routes(start, cost, np.ones(3))


def test_tours_send_two_robots_at_a_junction_down_different_arms():
    g = tee_map()
    plan = plan_structural(
        g, [(0, (14, 19)), (1, (14, 20))], config=StructuralConfig(joint="tours")
    )
    first = [wps[0] for wps in plan.waypoints.values()]
    assert np.sign(first[0][1] - 20) != np.sign(first[1][1] - 20)


def test_an_idle_robot_is_not_sent_after_a_teammate():
    g = tee_map()
    g[8:12, 1:12] = OCCUPIED  # the left arm is a known wall: only the right arm is left
    robots = [(0, (12, 24)), (1, (29, 19))]
    plan = plan_structural(g, robots, config=StructuralConfig(joint="tours"))
    assert plan.waypoints[0][0] != (29, 19)
    stops0 = np.array(plan.waypoints[0], float)
    for p in plan.waypoints[1]:
        if p != (29, 19):  # robot 1 got something: it is away from robot 0's stops
            assert np.hypot(*(stops0 - p).T).min() >= StructuralConfig().group_radius / 2


def test_tours_are_deterministic_and_respect_k():
    g = corridor_map()
    robots = [(0, (19, 1)), (1, (20, 3))]
    cfg = StructuralConfig(joint="tours", max_waypoints=2)
    a = plan_structural(g, robots, starts=[(19, 1), (20, 3)], config=cfg)
    b = plan_structural(g, robots, starts=[(19, 1), (20, 3)], config=cfg)
    assert a.waypoints == b.waypoints
    assert all(1 <= len(w) <= 2 for w in a.waypoints.values())


def test_visible_value_stops_at_known_walls():
    g = np.full((21, 21), UNKNOWN, np.int8)
    g[10, :] = FREE
    g[11, :] = OCCUPIED  # known wall below: the unknown rock behind it cannot be seen
    (c,) = _visible_gain([Candidate((10, 10), 0.0, "boundary", 0)], g, 7.0)
    g2 = g.copy()
    g2[11, :] = UNKNOWN
    (c2,) = _visible_gain([Candidate((10, 10), 0.0, "boundary", 0)], g2, 7.0)
    assert 0 < c.value < c2.value
    above = sum(1 for dr in range(-7, 0) for dc in range(-7, 8) if dr * dr + dc * dc <= 49)
    assert c.value == above


def test_a_representative_at_a_robots_feet_moves_to_the_far_end_of_its_cluster():
    cells = np.array([(5, 5), (5, 6), (5, 7), (5, 8), (5, 9)])
    (moved,) = move_off_robots([((5, 5), 5, cells)], [(5, 4)], 2.5)
    assert moved == ((5, 9), 5)
    (kept,) = move_off_robots([((5, 5), 5)], [(5, 4)], 2.5)  # no cells given: unchanged
    assert kept == ((5, 5), 5)


def test_skeleton_tips_are_end_points_next_to_unknown_space():
    g = np.full((9, 30), OCCUPIED, np.int8)
    g[3:6, 1:20] = FREE
    g[3:6, 20:29] = UNKNOWN
    reach = g != OCCUPIED
    tips = skeleton_tips(g, [(4, 2), (4, 19)], reach, 3)
    assert tips == [(4, 19)]


def test_the_skeleton_switch_changes_the_plans_without_frontiers():
    # the ablation rows "vision" and "vision+skeleton" must not be the same run
    _, vision, _ = _episode(view="vision")
    _, skel, _ = _episode(view="vision+skeleton")
    wps = [[p.waypoints for p in plans] for plans in (vision, skel)]
    assert wps[0] != wps[1]
    assert all(p.diagnostics.answer for p in vision + skel)  # answers, not the fallback


def test_corridor_continues_on_the_open_row_while_the_band_is_a_guess():
    g = np.full((20, 60), UNKNOWN, np.int8)
    g[9:13, 0:8] = FREE  # a short known stretch: rows 9-12
    g[12, 3:8] = OCCUPIED  # the lowest row runs into a wall right away
    g[11, 5:8] = OCCUPIED
    starts = [(10, 2), (12, 2)]
    lay = infer_layout(g, starts)
    assert lay.source != "map"
    pts = corridor_points(g, starts, g != OCCUPIED, 6)
    assert pts and all(r in (9, 10) for r, _ in pts)
    assert [c for _, c in pts] == sorted(c for _, c in pts) and pts[0][1] > 7


def test_starts_straddling_a_doorway_still_find_the_corridor():
    g = np.full((40, 60), OCCUPIED, np.int8)
    g[17:23, 1:59] = FREE  # the corridor, rows 17-22
    g[24:35, 1:10] = FREE  # a room below it ...
    g[23, 3:5] = FREE  # ... through a door at cols 3-4
    g[10:17, 1:10] = FREE  # and a room above it
    g[16, 3:5] = FREE
    starts = [(23, 3), (25, 4)]  # one robot in the door, one in the room
    lay = infer_layout(g, starts)
    assert lay.axis == "horizontal" and lay.band == (17, 23) and lay.source == "map"


def _patch_in_unknown(
    rng: np.random.Generator, shape: tuple[int, int], patch: tuple[int, int], wall_share: float
) -> np.ndarray:
    """An unknown grid of ``shape`` with one random free/wall patch of ``patch`` cells."""
    g = np.full(shape, UNKNOWN, np.int8)
    r0 = rng.integers(0, shape[0] - patch[0] + 1)
    c0 = rng.integers(0, shape[1] - patch[1] + 1)
    g[r0 : r0 + patch[0], c0 : c0 + patch[1]] = rng.choice(
        [FREE, OCCUPIED], size=patch, p=[1 - wall_share, wall_share]
    )
    return g


def _open_points(rng: np.random.Generator, g: np.ndarray, n: int) -> list[tuple[int, int]]:
    """Up to ``n`` random cells of ``g`` that are not walls (``(0, 0)`` if none are)."""
    pts = [tuple(int(v) for v in rng.integers(0, g.shape)) for _ in range(n)]
    return [p for p in pts if g[p] != OCCUPIED] or [(0, 0)]


@settings(max_examples=60, deadline=None)
@given(
    st.integers(0, 2**32 - 1),
    st.floats(0.0, 0.6),
    st.sampled_from([1.0, 1.5, 2.0]),
)
def test_cropped_pairwise_distances_equal_the_full_fields(seed, wall_share, unknown_cost):
    rng = np.random.default_rng(seed)
    g = _patch_in_unknown(rng, (24, 30), (10, 12), wall_share)
    pts = _open_points(rng, g, 5)
    full = geodesic_fields(g, pts, unknown_cost=unknown_cost)
    want = np.array([[full[i][q] for q in pts] for i in range(len(pts))], np.float64)
    got = pairwise_geodesic(g, pts, unknown_cost=unknown_cost)
    np.testing.assert_array_equal(got, want)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.floats(0.0, 0.6))
def test_point_distances_and_reach_equal_the_full_fields(seed, wall_share):
    """The reasoner's robot-to-candidate costs (on the known crop) and its reachable mask
    (from components) are what the full-grid fields give, points in the unknown included."""
    rng = np.random.default_rng(seed)
    g = _patch_in_unknown(rng, (26, 32), (10, 12), wall_share)
    free = np.argwhere(g == FREE)
    if len(free) == 0:
        return
    srcs = [tuple(int(v) for v in free[i]) for i in rng.integers(0, len(free), 3)]
    pts = [tuple(int(v) for v in rng.integers(0, (26, 32))) for _ in range(8)]
    full = geodesic_fields(g, srcs, unknown_cost=1.5)
    want = np.array([[full[i][q] for q in pts] for i in range(len(srcs))], np.float64)
    np.testing.assert_array_equal(point_distances(g, srcs, pts, unknown_cost=1.5), want)
    np.testing.assert_array_equal(reachable_from(g, srcs), np.isfinite(full).any(axis=0))


@settings(max_examples=60, deadline=None)
@given(
    st.integers(0, 2**32 - 1),
    st.floats(0.0, 0.6),
    st.sampled_from([1.0, 1.5, 2.0]),
    st.floats(0.5, 25.0),
)
def test_distances_under_a_limit_are_the_full_ones_capped(seed, wall_share, unknown_cost, limit):
    """With a limit every distance up to it is exact and every longer one is inf, though
    each field is computed on a window around its source only."""
    rng = np.random.default_rng(seed)
    g = _patch_in_unknown(rng, (30, 36), (14, 16), wall_share)
    pts = _open_points(rng, g, 7)
    full = geodesic_fields(g, pts, unknown_cost=unknown_cost)
    want = np.array([[full[i][q] for q in pts] for i in range(len(pts))], np.float64)
    want[want > limit] = np.inf
    got = pairwise_geodesic(g, pts, unknown_cost=unknown_cost, limit=limit)
    np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(
        point_distances(g, pts[:2], pts, unknown_cost=unknown_cost, limit=limit), want[:2]
    )


def test_a_distance_limit_needs_moves_that_cost_at_least_one():
    g = np.full((5, 5), FREE, np.int8)
    with pytest.raises(ValueError, match="unknown_cost >= 1"):
        point_distances(g, [(0, 0)], [(4, 4)], unknown_cost=0.5, limit=3)


def test_a_robot_beyond_the_horizon_of_every_stop_is_still_sent_to_one():
    """The routing sees legs up to the horizon only; a robot it leaves idle is placed with
    its full path costs, so a far frontier still gets it."""
    g = np.full((9, 150), OCCUPIED, np.int8)
    g[2:7, 1:120] = FREE  # a known corridor with its open end at col 119 ...
    g[2:7, 120:149] = UNKNOWN  # ... running on into unknown space
    plan = plan_structural(
        g, [(0, (4, 3))], config=StructuralConfig(joint="tours", corridor_spacing=0)
    )
    far = plan.waypoints[0][-1]
    assert far[1] >= 100, plan.waypoints


@pytest.mark.parametrize("horizon", [60.0, 60.44, 60.47, 60.5])
def test_the_capped_legs_give_the_routes_of_the_full_costs(horizon: float) -> None:
    """The routing's legs are cut at the capacity its solver enforces on costs in tenths, not
    at the horizon itself: a leg of 60.5 moves fits a horizon of 60.47 (605 tenths either
    way) and must not be cut off as longer (found in review)."""
    g = np.full((3, 100), FREE, np.int8)
    g[:, 80:] = UNKNOWN  # the far stop is the first unknown cell: 59 moves + 1.5
    robot = (1, 20)
    cands = [Candidate((1, 80), 1000.0, "frontier", 1), Candidate((1, 10), 500.0, "frontier", 1)]
    cfg = StructuralConfig(tour_horizon=horizon, unknown_cost=1.5, tour_span=0.0)
    _, routes, _ = plan_tours(cands, [robot], g, cfg)
    cells = [c.cell for c in cands]
    d_rc = point_distances(g, [robot], cells, unknown_cost=1.5)
    assert d_rc[0, 0] == 60.5
    full = solve_team_routes(
        d_rc,
        pairwise_geodesic(g, cells, unknown_cost=1.5),
        cfg.tour_prize * np.array([c.value for c in cands]),
        span_weight=cfg.tour_span,
        horizon=horizon,
        solution_limit=cfg.tour_solutions,
    )
    assert routes == full
    assert routes == ([[0]] if round(horizon * 10) >= 605 else [[1]])


@pytest.mark.parametrize(
    ("t_h", "n", "explore", "expected"),
    [
        (10, 4, True, 20.0),  # T_H + 10: only the first leg of a route is driven
        (25, 3, True, 35.0),
        (49, 6, True, 59.0),
        (5, 4, True, 20.0),  # not below 20 moves
        (50, 4, True, 60.0),  # the paper's period: the default
        (100, 6, True, 60.0),  # a longer horizon was worse at T_H 100
        (10, 2, True, 60.0),  # two robots did not gain
        (10, 4, False, 20.0),  # a search without a prior gains too
        (10, 2, False, 20.0),  # even with two robots
        (50, 2, False, 60.0),
    ],
)
def test_the_auto_tour_horizon_follows_the_period_and_the_team(
    t_h: int, n: int, explore: bool, expected: float
) -> None:
    assert StructuralConfig().horizon_for(t_h, n, explore=explore) == expected
    # a number is taken as given, whatever the period
    assert StructuralConfig(tour_horizon=15).horizon_for(t_h, n, explore=explore) == 15.0
    assert StructuralConfig(tour_horizon=0).horizon_for(t_h, n, explore=explore) == 0.0


def test_a_tour_horizon_is_auto_or_a_number() -> None:
    with pytest.raises(ValueError, match="tour_horizon must be 'auto'"):
        StructuralConfig(tour_horizon="short")
    with pytest.raises(ValueError, match="tour_horizon"):
        StructuralConfig(tour_horizon=-1.0)


@pytest.mark.parametrize(("t_h", "expected"), [(10, 20.0), (50, 60.0)])
def test_the_offline_reasoner_plans_with_the_horizon_of_the_inputs_period(
    monkeypatch: pytest.MonkeyPatch, t_h: int, expected: float
) -> None:
    seen: list[StructuralConfig] = []
    real = offline.plan_structural

    def spy(*args, **kwargs):  # type: ignore[no-untyped-def]
        seen.append(kwargs["config"])
        return real(*args, **kwargs)

    monkeypatch.setattr(offline, "plan_structural", spy)
    inp = replace(make_input(corridor_map(), [(19, 1), (20, 1), (19, 2), (20, 2)]), t_h=t_h)
    offline.OfflineReasoner().complete(request(inp))
    assert seen[-1].tour_horizon == expected
    offline.OfflineReasoner(tour_horizon=45).complete(request(inp))
    assert seen[-1].tour_horizon == 45
