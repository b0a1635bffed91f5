"""Validation and repair of every waypoint, and the per-robot fallback."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from reasoning_maps import tiny_input

from comres.navigation.astar import passable_components
from comres.reasoning.parsing import ParsedAnswer
from comres.reasoning.validate import nearest_frontier_fallback, validate_plan


def parsed(wps, fids=None, **kw) -> ParsedAnswer:
    return ParsedAnswer(
        waypoints={k: list(v) for k, v in wps.items()},
        frontier_ids={k: list(v) for k, v in (fids or {}).items()},
        **kw,
    )


def test_valid_plan_passes_unchanged(inp):
    v = validate_plan(parsed({0: [(12, 4), (15, 8)], 1: [(3, 25)]}), inp)
    assert v.waypoints == {0: [(12, 4), (15, 8)], 1: [(3, 25)]}
    assert v.counts.repairs == v.counts.dropped == 0
    assert v.fallback_robots == []
    assert v.counts.known_free == 0


def test_out_of_grid_small_overshoot_is_clipped_large_is_dropped(inp):
    v = validate_plan(parsed({0: [(21, 4), (60, 4), (4, 31)], 1: [(25, 12)]}), inp)
    # (21, 4) -> (19, 4); (4, 31) -> (4, 29); (60, 4) dropped; (25, 12) dropped, swap in bounds.
    assert v.waypoints[0] == [(19, 4), (4, 29)]
    assert v.counts.clipped == 2
    assert v.counts.out_of_grid == 2
    assert any("swapped" in n for n in v.notes)
    assert v.fallback_robots == [1]


def test_occupied_is_snapped_to_a_reachable_cell_preferring_unknown(inp):
    # (9, 3) is the wall between the known band (row 8 free) and the unknown south (row 10).
    v = validate_plan(parsed({0: [(9, 3)], 1: [(6, 5)]}), inp)
    assert v.waypoints[0] == [(10, 3)]  # unknown preferred over the free cell (8, 3)
    assert v.waypoints[1] == [(5, 5)]  # pillar: the nearest free cell, row-major first
    assert v.counts.occupied_snapped == 2
    assert v.counts.repairs == 2


def test_unsnappable_wall_is_dropped(inp):
    v = validate_plan(parsed({0: [(0, 20)], 1: [(12, 12)]}), inp, snap_radius=0)
    assert v.counts.occupied_dropped == 1
    assert v.fallback_robots == [0]


def test_unreachable_pocket_is_snapped_or_dropped(inp):
    # (3, 11) is unknown but enclosed by walls: unreachable; the nearest reachable cell is
    # two cells away.
    v = validate_plan(parsed({0: [(3, 11)], 1: [(12, 12)]}), inp, snap_radius=2)
    assert v.counts.unreachable_snapped == 1
    assert v.waypoints[0][0] in {(1, 11), (5, 11), (3, 9), (3, 13)}
    v = validate_plan(parsed({0: [(3, 11)], 1: [(12, 12)]}), inp, snap_radius=1)
    assert v.counts.unreachable_dropped == 1
    assert v.fallback_robots == [0]


def test_duplicates_across_robots_removed_from_higher_id(inp):
    v = validate_plan(parsed({0: [(12, 4), (14, 4)], 1: [(14, 4), (3, 25)]}), inp)
    assert v.waypoints == {0: [(12, 4), (14, 4)], 1: [(3, 25)]}
    assert v.counts.duplicate_across == 1


def test_unknown_robot_missing_robot_and_repeats(inp):
    v = validate_plan(parsed({0: [(12, 4), (12, 4), (13, 4)], 7: [(15, 15)]}), inp)
    assert v.counts.unknown_robot == 1
    assert v.counts.repeated == 1
    assert v.waypoints[0] == [(12, 4), (13, 4)]
    assert v.fallback_robots == [1]  # robot 1 was missing from the answer
    assert len(v.waypoints[1]) == 1


def test_leading_waypoint_at_the_robot_and_cap(inp):
    wps = [(3, 3), (3, 4)] + [(10 + k, 2) for k in range(10)]
    v = validate_plan(parsed({0: wps, 1: [(12, 20)]}), inp, max_waypoints=4)
    assert v.waypoints[0] == [(10, 2), (11, 2), (12, 2), (13, 2)]
    assert v.counts.at_robot == 2
    assert v.counts.over_limit == 6


def test_known_free_waypoints_are_legal_and_counted(inp):
    v = validate_plan(parsed({0: [(7, 7)], 1: [(1, 20)]}), inp)
    assert v.waypoints == {0: [(7, 7)], 1: [(1, 20)]}
    assert v.counts.known_free == 2


def test_frontier_ids_resolve_to_representatives(inp):
    reps = {c.id: c.representative for c in inp.frontiers}
    v = validate_plan(parsed({0: [], 1: [(12, 20)]}, fids={0: [1, 9]}), inp)
    assert v.waypoints[0] == [reps[1]]
    assert v.counts.unknown_frontier == 1


def test_parse_counters_are_carried_into_repairs_and_drops(inp):
    p = parsed({0: [(12, 4)], 1: [(12, 20)]}, coerced=3, renamed_ids=1, dropped=2)
    v = validate_plan(p, inp)
    assert v.counts.repairs == 4
    assert v.counts.dropped == 2


def test_no_answer_means_every_robot_falls_back_to_distinct_frontiers(inp):
    v = validate_plan(None, inp)
    assert v.fallback_robots == [0, 1]
    reps = {c.representative for c in inp.frontiers}
    assert {v.waypoints[0][0], v.waypoints[1][0]} == reps


def test_fallback_shares_a_frontier_only_when_needed():
    one = tiny_input(positions=((3, 3), (5, 19), (7, 7)))
    out = nearest_frontier_fallback(one, [0, 1, 2], set())
    assert len({out[0][0], out[1][0]}) == 2
    assert out[2]  # a third robot reuses one of the two frontiers


def test_bad_parameters(inp):
    with pytest.raises(ValueError, match="max_waypoints"):
        validate_plan(None, inp, max_waypoints=0)
    with pytest.raises(ValueError, match="snap_radius"):
        validate_plan(None, inp, snap_radius=-1)


coords = st.integers(-5, 40)


@settings(max_examples=80, deadline=None)
@given(
    st.dictionaries(
        st.integers(0, 3),
        st.lists(st.tuples(coords, coords), max_size=12),
        max_size=4,
    ),
    st.integers(1, 6),
    st.integers(0, 3),
)
def test_every_executed_waypoint_is_legal(answer, k, radius):
    inp = tiny_input()
    grid = inp.global_map
    labels = passable_components(grid)
    v = validate_plan(parsed(answer), inp, max_waypoints=k, snap_radius=radius)
    assert sorted(v.waypoints) == [0, 1]
    seen = set()
    for rid, wps in v.waypoints.items():
        pos = inp.robots[rid].position
        assert len(wps) <= k
        for r, c in wps:
            assert 0 <= r < grid.shape[0] and 0 <= c < grid.shape[1]
            assert grid[r, c] != 100
            assert labels[r, c] == labels[pos]
            assert (r, c) not in seen
            seen.add((r, c))
    total = sum(len(x) for x in answer.values())
    kept = sum(len(x) for rid, x in v.waypoints.items() if rid not in v.fallback_robots)
    # every proposed waypoint is either kept (possibly repaired) or counted as dropped
    assert kept + v.counts.dropped - v.counts.unknown_robot == total - sum(
        len(x) for rid, x in answer.items() if rid not in (0, 1)
    )
