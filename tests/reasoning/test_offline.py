"""The offline backend and the structural reasoner: determinism, schema, switches, decisions."""

from __future__ import annotations

import itertools
import json

import numpy as np
import pytest

from comres.perception.view import ViewSwitches
from comres.planners.base import CoordinationInput, RobotSpec, RobotState, TaskSpec
from comres.reasoning.backend import ModelRequest, make_backend
from comres.reasoning.offline import OfflineReasoner, schema_limits
from comres.reasoning.schema import answer_schema
from comres.reasoning.structural import (
    StructuralConfig,
    geodesic_fields,
    nearest_neighbour_chain,
    plan_structural,
)
from comres.world.cells import FREE, OCCUPIED, UNKNOWN

FULL = ViewSwitches()


def corridor_map() -> np.ndarray:
    """40 x 80: a known horizontal corridor rows 18-21 cols 0-29; unknown beyond col 30 and
    above/below behind walls, with one known door up at col 4 and one down at col 24."""
    g = np.full((40, 80), UNKNOWN, np.int8)
    g[17, 0:30] = OCCUPIED
    g[22, 0:30] = OCCUPIED
    g[18:22, 0:30] = FREE
    g[17, 4:6] = FREE  # door to the top rooms
    g[22, 24:26] = FREE  # door to the bottom rooms
    return g


def tee_map() -> np.ndarray:
    """A T junction: a known stem going up from row 30 to row 12, arms to the left and right
    whose far parts are unknown."""
    g = np.full((32, 41), OCCUPIED, np.int8)
    g[8:12, 1:40] = UNKNOWN
    g[8:12, 12:29] = FREE
    g[12:31, 18:22] = FREE
    return g


def make_input(grid, positions, *, kind="explore", prior=None):
    robots = tuple(
        RobotState(id=i, position=p, heading=0.0, spec=RobotSpec()) for i, p in enumerate(positions)
    )
    return CoordinationInput(
        step=0,
        global_map=grid,
        robots=robots,
        task=TaskSpec(kind=kind, prior=prior),
        start_positions=tuple(positions),
    )


def request(inp, *, switches=FULL, weights=None, k=4):
    schema = answer_schema([r.id for r in inp.robots], inp.shape, max_waypoints=k)
    return ModelRequest(
        text="(prompt)",
        image_png=None,
        schema=schema,
        inp=inp,
        switches=switches,
        prior_weights=weights,
    )


def answer(req) -> dict[int, list[tuple[int, int]]]:
    resp = OfflineReasoner().complete(req)
    assert resp.finish_reason == "stop" and resp.model == "offline-structural"
    obj = json.loads(resp.text)
    return {int(k): [tuple(p) for p in v] for k, v in obj["assignments"].items()}


def check_against_schema(text: str, schema: dict, shape) -> None:
    ids, k, _ = schema_limits(schema)
    obj = json.loads(text)
    assert set(obj) == set(schema["required"])
    a = obj["assignments"]
    assert sorted(a) == sorted(str(i) for i in ids)
    for wps in a.values():
        assert 1 <= len(wps) <= k
        for pair in wps:
            assert len(pair) == 2 and all(isinstance(v, int) for v in pair)
            assert 0 <= pair[0] < shape[0] and 0 <= pair[1] < shape[1]


def test_registered_and_answers_valid_json_against_the_schema():
    backend = make_backend("offline")
    assert isinstance(backend, OfflineReasoner)
    inp = make_input(corridor_map(), [(19, 1), (20, 3), (18, 5)])
    for k in (1, 2, 5):
        req = request(inp, k=k)
        check_against_schema(backend.complete(req).text, req.schema, inp.shape)


def test_frontier_id_schema_gets_null_frontier_ids():
    inp = make_input(corridor_map(), [(19, 1), (20, 3)])
    schema = answer_schema([0, 1], inp.shape, max_waypoints=3, frontier_ids=[0, 1, 2])
    req = ModelRequest(text="", image_png=None, schema=schema, inp=inp, switches=FULL)
    obj = json.loads(OfflineReasoner().complete(req).text)
    assert obj["frontier_ids"] == {"0": None, "1": None}


def test_deterministic():
    inp = make_input(corridor_map(), [(19, 1), (20, 3), (18, 5)])
    a = OfflineReasoner().complete(request(inp)).text
    b = OfflineReasoner().complete(request(make_input(corridor_map(), [(19, 1), (20, 3), (18, 5)])))
    assert a == b.text


def test_no_frontier_list_when_the_switch_is_off():
    inp = make_input(corridor_map(), [(19, 1), (20, 3)])
    sw = ViewSwitches(vision=True, skeleton=True, prior=True, frontiers=False)
    got = answer(request(inp, switches=sw))
    assert "frontiers" not in inp.__dict__  # the cached cluster list was never computed
    assert all(got.values())
    plan = plan_structural(inp.global_map, [(0, (19, 1))], frontiers=None)
    assert {c.source for c in plan.candidates} <= {"boundary", "corridor"}


def test_prior_switch_off_ignores_the_weights():
    inp = make_input(corridor_map(), [(19, 1), (20, 3)], kind="search")
    w = np.zeros(inp.shape, np.float32)
    w[25:40, 40:80] = 1.0
    off = ViewSwitches(vision=True, skeleton=True, prior=False, frontiers=False)
    on = ViewSwitches(vision=True, skeleton=True, prior=True, frontiers=False)
    assert answer(request(inp, switches=off, weights=w)) == answer(request(inp, switches=off))
    assert answer(request(inp, switches=on, weights=w)) != answer(request(inp, switches=off))


def test_robots_at_one_start_are_sent_to_different_regions():
    inp = make_input(corridor_map(), [(19, 1), (20, 2), (21, 1)])
    got = answer(request(inp))
    firsts = [wps[0] for wps in got.values()]
    assert len(set(firsts)) == 3
    # one takes the top door, one the known end of the corridor, one is sent deeper into the
    # unknown continuation of the corridor (symmetry broken at step 0)
    lasts = [wps[-1] for wps in got.values()]
    assert (17, 4) in firsts
    assert any(c >= 29 and 18 <= r <= 21 for r, c in lasts)
    assert any(c >= 45 and 18 <= r <= 21 for r, c in lasts)


def test_long_trips_are_routed_along_the_corridor_centre_line():
    g = corridor_map()
    w = np.zeros(g.shape, np.float32)
    w[23:40, 60:80] = 1.0
    cfg = StructuralConfig(via_spacing=20)
    wps = plan_structural(g, [(0, (19, 1))], weights=w, starts=[(19, 1)], config=cfg).waypoints[0]
    assert wps[0] == (19, 21) and wps[1] == (19, 41)  # centre row of the band rows 18-21
    assert wps[2][1] >= 55
    off = StructuralConfig(via_spacing=0)
    wps0 = plan_structural(g, [(0, (19, 1))], weights=w, starts=[(19, 1)], config=off).waypoints[0]
    assert wps0[0][1] >= 55


def test_via_points_stop_where_a_known_wall_crosses_the_band():
    # the band runs on, but a wall across it (open only at row 1, far off) makes the next
    # via point a trip round the building: the robot would walk there and the next plan back
    g = np.full((40, 80), UNKNOWN, np.int8)
    g[17, :40] = OCCUPIED
    g[22, :40] = OCCUPIED
    g[18:22, :] = FREE
    g[17, 5] = FREE  # a door up, into unknown space that reaches the opening
    g[:, 40] = OCCUPIED
    g[1, 40] = FREE
    w = np.zeros(g.shape, np.float32)
    w[23:40, 60:80] = 1.0
    robot = [(0, (19, 1))]

    def vias(detour: float) -> list[tuple[int, int]]:
        cfg = StructuralConfig(via_spacing=20, via_detour=detour)
        wps = plan_structural(g, robot, weights=w, starts=[(19, 1)], config=cfg).waypoints[0]
        return [p for p in wps if 18 <= p[0] <= 21]

    assert vias(1.5) == [(19, 21)]
    assert vias(0.0)[:2] == [(19, 21), (19, 41)]  # the check off: the old via points
    g[:, 40] = FREE  # no wall: the via points go on
    assert vias(1.5)[:2] == [(19, 21), (19, 41)]


def wide_corridor_map() -> np.ndarray:
    """40 x 120: a known corridor rows 10-29 cols 0-39, unknown beyond col 40."""
    g = np.full((40, 120), UNKNOWN, np.int8)
    g[9, 0:40] = OCCUPIED
    g[30, 0:40] = OCCUPIED
    g[10:30, 0:40] = FREE
    return g


def _via_rows(plan, ids, limit: int = 60) -> list[set[int]]:
    return [{r for r, c in plan.waypoints[i] if c < limit} for i in ids]


def test_a_team_travelling_together_gets_one_lane_each_with_a_prior():
    g = wide_corridor_map()
    w = np.zeros(g.shape, np.float32)
    w[20:30, 100:120] = 1.0
    robots = [(0, (20, 2)), (1, (18, 3)), (2, (21, 1))]
    starts = [p for _, p in robots]
    lanes = StructuralConfig(via_spacing=20, via_lanes="prior")
    plan = plan_structural(g, robots, weights=w, starts=starts, config=lanes)
    rows = _via_rows(plan, (1, 0, 2))  # in the order of the robots' rows
    assert all(len(r) == 1 for r in rows), rows
    flat = [r.pop() for r in rows]
    assert flat == sorted(flat) and len(set(flat)) == 3 and flat[-1] - flat[0] >= 10
    centre = StructuralConfig(via_spacing=20, via_lanes="off")
    plan0 = plan_structural(g, robots, weights=w, starts=starts, config=centre)
    assert all(r == {19} for r in _via_rows(plan0, (0, 1, 2)) if r)
    # "prior" keeps the centre line in exploration, where lanes measured slower
    far = [((20, 100), 20), ((15, 101), 10), ((25, 101), 10)]

    def explore(mode: str) -> dict[int, list[tuple[int, int]]]:
        cfg = StructuralConfig(via_spacing=20, joint="assignment", via_lanes=mode)
        return plan_structural(g, robots, frontiers=far, starts=starts, config=cfg).waypoints

    assert explore("prior") == explore("off") != explore("on")


def test_lanes_run_along_a_vertical_corridor_too():
    g = wide_corridor_map().T.copy()
    w = np.zeros(g.shape, np.float32)
    w[100:120, 20:30] = 1.0
    robots = [(0, (2, 20)), (1, (3, 18)), (2, (1, 21))]
    cfg = StructuralConfig(via_spacing=20)  # the default, "prior"
    plan = plan_structural(g, robots, weights=w, starts=[p for _, p in robots], config=cfg)
    cols = [{c for r, c in plan.waypoints[i] if r < 60} for i in (1, 0, 2)]
    assert all(len(c) == 1 for c in cols), cols
    flat = [c.pop() for c in cols]
    assert flat == sorted(flat) and len(set(flat)) == 3


def test_nearest_neighbour_chain_sweeps_instead_of_zigzagging():
    # by distance from a robot at (10, 0) these cells alternate between rows 6 and 14
    cells = [(10, 5), (14, 6), (6, 7), (14, 9), (6, 10)]
    assert nearest_neighbour_chain(cells) == [0, 1, 3, 2, 4]
    assert nearest_neighbour_chain(cells[:2]) == [0, 1]
    assert nearest_neighbour_chain([]) == []


def _moves(wps: list[tuple[int, int]]) -> int:
    return sum(max(abs(a[0] - b[0]), abs(a[1] - b[1])) for a, b in itertools.pairwise(wps))


def test_a_robot_sweeps_its_region_in_a_chain_with_a_prior():
    g = wide_corridor_map()
    w = np.zeros(g.shape, np.float32)
    w[0:40, 50:80] = 1.0
    robots, starts = [(0, (20, 30))], [(20, 2)]

    def plan(order: str) -> list[tuple[int, int]]:
        cfg = StructuralConfig(waypoint_order=order, via_spacing=0)
        return plan_structural(g, robots, weights=w, starts=starts, config=cfg).waypoints[0]

    chain, by_distance = plan("chain"), plan("distance")
    assert chain[0] == by_distance[0] and sorted(chain) == sorted(by_distance)
    assert _moves(chain) < _moves(by_distance)


def test_waypoint_order_must_be_a_known_mode():
    with pytest.raises(ValueError, match="waypoint_order"):
        StructuralConfig(waypoint_order="random")


def test_prior_candidates_hidden_behind_known_walls_from_nearby_free_space_are_dropped():
    """Rock behind a wall (a real building's surroundings): free cells see the wall, never
    its inside, so a robot sent there never sees it; a room seen through a door is kept."""
    g = np.full((40, 60), OCCUPIED, np.int8)
    g[5:15, 0:60] = FREE  # a known corridor
    g[16:40, 0:30] = UNKNOWN  # rock whose inside was never seen, behind the known wall row 15
    g[15, 0:2] = UNKNOWN  # an unseen bit of that wall: the rock is reachable on the map
    g[16:26, 34:44] = UNKNOWN  # a room behind the same wall, its door at col 38
    g[15, 38] = FREE
    w = np.zeros(g.shape, np.float32)
    w[16:40, :] = 1.0
    robots, starts = [(0, (10, 5))], [(10, 5)]

    def prior_cells(radius: float) -> set[tuple[int, int]]:
        cfg = StructuralConfig(hidden_radius=radius, via_spacing=0)
        plan = plan_structural(g, robots, weights=w, starts=starts, config=cfg)
        return {c.cell for c in plan.candidates if c.source == "prior"}

    kept, all_ = prior_cells(10.0), prior_cells(0)
    # rock within 10 cells of the corridor, away from the unseen bit of wall
    rock = {p for p in all_ if 8 <= p[1] < 30 and p[0] <= 24}
    assert rock and not (rock & kept)
    assert any(34 <= c < 44 for r, c in kept)  # the room behind the door
    # farther than 10 cells from any known free cell there is nothing to judge by: kept
    assert any(r > 24 and 8 <= c < 30 for r, c in kept)
    # the default radius (20) reaches every candidate prior_reach (12) lets in next to free
    # space, so no rock is kept (bwi real_2 stalled with 10) but what the unseen bit of wall
    # at cols 0-1 lets a ray through to
    default = prior_cells(StructuralConfig().hidden_radius)
    assert {p for p in kept if 14 <= p[1] < 30} and not {p for p in default if 14 <= p[1] < 30}
    assert any(34 <= c < 44 for r, c in default)


def test_hidden_radius_must_be_off_or_a_sensible_range():
    with pytest.raises(ValueError, match="hidden_radius"):
        StructuralConfig(hidden_radius=0.5)


def test_via_detour_is_off_or_at_least_one():
    with pytest.raises(ValueError, match="via_detour"):
        StructuralConfig(via_detour=0.5)


def test_via_lanes_must_be_a_known_mode():
    with pytest.raises(ValueError, match="via_lanes"):
        StructuralConfig(via_lanes="sideways")


def test_tee_junction_branches_split_between_two_robots():
    inp = make_input(tee_map(), [(29, 19), (29, 20)])
    got = answer(request(inp))
    sides = {np.sign(wps[0][1] - 20) for wps in got.values()}
    assert sides == {-1, 1}


def test_larger_frontier_wins_at_equal_distance():
    g = np.full((21, 41), OCCUPIED, np.int8)
    g[10, 1:40] = FREE
    g[0:10, 1:5] = UNKNOWN  # small unknown pocket on the left
    g[0:21, 33:40] = UNKNOWN  # large unknown area on the right
    g[10, 1:5] = FREE
    g[10, 33:40] = FREE
    plan = plan_structural(g, [(0, (10, 19))], frontiers=None)
    assert plan.waypoints[0][0][1] > 19


def test_prior_sends_the_robot_to_the_likely_side_first():
    g = corridor_map()
    w = np.zeros(g.shape, np.float32)
    w[23:40, :] = 1.0  # the object is in the bottom rooms
    got = plan_structural(g, [(0, (19, 15))], weights=w, starts=[(19, 1)]).waypoints[0]
    assert got[0][0] > 22
    top = np.zeros(g.shape, np.float32)
    top[0:17, :] = 1.0
    got_top = plan_structural(g, [(0, (19, 15))], weights=top, starts=[(19, 1)]).waypoints[0]
    assert got_top[0][0] < 17


def test_uniform_weights_equal_exploration():
    g = corridor_map()
    robots = [(0, (19, 1)), (1, (20, 3))]
    a = plan_structural(g, robots, weights=np.ones(g.shape, np.float32), starts=[(19, 1)])
    b = plan_structural(g, robots, starts=[(19, 1)])
    assert a.waypoints == b.waypoints


@pytest.mark.parametrize("joint", ["assignment", "tours"])
def test_waypoints_ordered_along_the_branch(joint):
    g = np.full((5, 60), OCCUPIED, np.int8)
    g[1:4, 1:59] = UNKNOWN
    g[1:4, 1:6] = FREE
    # a 3-cell corridor shows little per look: value it enough for a route down it
    cfg = StructuralConfig(max_waypoints=4, corridor_spacing=10, joint=joint, tour_prize=1.0)
    plan = plan_structural(g, [(0, (2, 2))], starts=[(2, 2)], config=cfg)
    cols = [c for _, c in plan.waypoints[0]]
    assert cols == sorted(cols) and len(cols) >= 2


def test_boundary_a_robot_stands_at_is_not_reassigned():
    g = np.full((9, 9), OCCUPIED, np.int8)
    g[2:7, 2:7] = FREE
    g[7, 4] = UNKNOWN  # a wall cell just outside the guaranteed disc
    plan = plan_structural(g, [(0, (6, 4))], frontiers=[((6, 4), 1)])
    assert plan.waypoints[0] == [(6, 4)]  # its own cell: the validator hands it to fallback
    far = plan_structural(g, [(0, (2, 2))], frontiers=[((6, 4), 1)])
    assert far.waypoints[0] == [(6, 4)] and far.candidates


def test_every_robot_answers_even_with_nothing_left():
    g = np.zeros((10, 10), np.int8)
    inp = make_input(g, [(1, 1), (8, 8)])
    assert answer(request(inp)) == {0: [(1, 1)], 1: [(8, 8)]}


def test_geodesic_fields_respect_walls_and_unknown():
    g = np.zeros((5, 7), np.int8)
    g[:4, 3] = OCCUPIED
    g[4, 3] = UNKNOWN
    d = geodesic_fields(g, [(0, 0)], unknown_cost=2.0)
    assert d.shape == (1, 5, 7)
    assert d[0, 0, 6] > 6  # around the wall, through the unknown cell
    g[4, 3] = OCCUPIED
    assert np.isinf(geodesic_fields(g, [(0, 0)])[0, 0, 6])


def test_exploration_values_use_the_near_field_radius():
    g = corridor_map()
    geo = StructuralConfig(gain_model="geodesic")
    near = plan_structural(g, [(0, (19, 1))], starts=[(19, 1)], config=geo)
    wide = plan_structural(
        g,
        [(0, (19, 1))],
        starts=[(19, 1)],
        config=StructuralConfig(gain_model="geodesic", explore_gain_radius=8),
    )
    assert sum(c.value for c in near.candidates) < sum(c.value for c in wide.candidates)
    # with a prior the value is the prior mass within gain_radius: explore_gain_radius is unused
    w = np.zeros(g.shape, np.float32)
    w[23:, :] = 1.0
    a = plan_structural(g, [(0, (19, 1))], starts=[(19, 1)], weights=w)
    b = plan_structural(
        g,
        [(0, (19, 1))],
        starts=[(19, 1)],
        weights=w,
        config=StructuralConfig(explore_gain_radius=8),
    )
    assert [c.value for c in a.candidates] == [c.value for c in b.candidates]


def test_bad_options_raise():
    with pytest.raises(ValueError, match="max_waypoints"):
        StructuralConfig(max_waypoints=0)
    with pytest.raises(ValueError, match="explore_gain_radius"):
        StructuralConfig(explore_gain_radius=0)
    with pytest.raises(ValueError, match="tour_horizon"):
        StructuralConfig(tour_horizon=-1.0)
    with pytest.raises(ValueError, match="joint"):
        StructuralConfig(joint="greedy")
    with pytest.raises(ValueError, match="gain_model"):
        StructuralConfig(gain_model="box")
    with pytest.raises(ValueError, match="option"):
        OfflineReasoner(no_such_option=1)
    with pytest.raises(ValueError, match="schema"):
        schema_limits({"type": "object"})
    with pytest.raises(ValueError, match="shape"):
        plan_structural(np.zeros((4, 4), np.int8), [(0, (1, 1))], weights=np.ones((3, 3)))


# ---------------------------------------------------------------------- end to end
def _episode(kind="explore", prior=None, view="full", seed=3, target=None):
    from comres.planners.registry import make_planner
    from comres.simulation.episode import EpisodeConfig, run_episode
    from comres.world.generator import generate_building

    world = generate_building("small", seed)
    planner = make_planner("comres", backend="offline", view=view)
    cfg = EpisodeConfig(
        task=TaskSpec(kind=kind, prior=prior),
        n_robots=2,
        seed=seed,
        max_steps=600,
        target=target,
    )
    plans = []

    class Obs:
        def on_plan(self, sim, inp, plan):
            plans.append(plan)

    return run_episode(world, planner, cfg, observer=Obs()), plans, world


def test_episode_explores_the_building_with_the_offline_backend():
    res, plans, _ = _episode()
    assert res.success and 0 < res.steps < 600
    assert plans and all(p.diagnostics.model_calls >= 1 for p in plans)
    assert sum(p.diagnostics.retries for p in plans) == 0
    again, _, _ = _episode()
    assert again.steps == res.steps and again.path_lengths == res.path_lengths


def test_episode_search_with_the_paper_prior_goes_to_the_bottom_rooms():
    from comres.reasoning.prior import ground_prior
    from comres.simulation.starts import default_starts

    prior = "the object is likely located deep in the corridor and within the bottom rooms"
    _, _, world = _episode(kind="explore")
    starts = default_starts(world, 2)
    g = ground_prior(prior, world.ground_truth, starts, corridor_hint=world.corridor_rows)
    cells = np.argwhere((g.weights >= 0.99) & world.reachable)
    target = tuple(int(v) for v in cells[len(cells) // 2])
    res, plans, _ = _episode(kind="search", prior=prior, target=target)
    assert res.success
    first = plans[0].waypoints
    corridor_bottom = world.corridor_rows[1]
    assert any(r >= corridor_bottom for wps in first.values() for r, _ in wps)


def test_unknown_space_behind_a_known_wall_adds_no_value():
    from comres.reasoning.candidates import _geodesic_gain
    from comres.reasoning.structural import Candidate

    g = np.full((21, 21), UNKNOWN, np.int8)
    g[10, :] = FREE
    g[11, :] = OCCUPIED  # known wall below the corridor; unknown rock behind it
    cfg = StructuralConfig(gain_radius=6)
    value_map = (g == UNKNOWN).astype(np.float32)
    (c,) = _geodesic_gain([Candidate((10, 10), 0.0, "boundary", 0)], g, value_map, None, cfg)
    box = value_map[4:17, 4:17].sum()
    above = value_map[4:10, 4:17].sum()
    assert c.value <= above < box


def test_the_hidden_check_traces_only_rays_to_free_cells_with_the_same_answer():
    """``_not_hidden`` (rays to known free cells only) against every ray of ``_ray_view``."""
    from comres.reasoning.candidates import _not_hidden, _ray_view

    rng = np.random.default_rng(7)
    for _ in range(60):
        g = rng.choice(
            np.array([FREE, OCCUPIED, UNKNOWN], np.int8), size=(30, 40), p=rng.dirichlet([1, 1, 1])
        )
        cells = [(int(r), int(c)) for r, c in rng.integers(0, (30, 40), size=(6, 2))]
        for radius in (4.0, 10.0, 20.0):
            codes, hidden = _ray_view(cells, g, radius)
            free = codes == FREE
            expected = ~free.any(axis=1) | (free & ~hidden).any(axis=1)
            assert np.array_equal(_not_hidden(cells, g, radius), expected)
