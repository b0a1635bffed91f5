"""Stretches of the corridor: its first / final stretch, and a stretch that later rooms point
back to ("the far half of the hallway and the top rooms there")."""

from __future__ import annotations

import numpy as np
import pytest
from test_prior import STARTS, building

from comres.reasoning.prior import ground_prior

GRID = building()
ROOM_COLS = (2, 14, 26, 38, 50, 62)  # rooms 0..5 by depth; the robots start by room 0


def profile(text: str) -> tuple[list[float], list[float], list[float]]:
    """Mean weights of the 6 top rooms, the 6 bottom rooms and 4 corridor bands of 20 columns
    (nearest the entrance first); the text must be understood with no warning."""
    g = ground_prior(text, GRID, STARTS)
    assert g.source == "text" and not g.warnings, g.warnings
    w = g.weights

    def rooms(rows: slice) -> list[float]:
        return [round(float(w[rows, c : c + 9].mean()), 2) for c in ROOM_COLS]

    corridor = [round(float(w[28:32, c : c + 20].mean()), 2) for c in range(0, 80, 20)]
    return rooms(slice(17, 26)), rooms(slice(34, 43)), corridor


@pytest.mark.parametrize(
    ("text", "near"),
    [
        ("the first stretch of corridor", True),
        ("the first section of the hallway", True),
        ("the opening stretch of the corridor", True),
        ("the final stretch of the hallway", False),
        ("the final leg of the corridor", False),
    ],
)
def test_a_first_or_final_stretch_is_the_corridor_at_that_end(text: str, near: bool) -> None:
    top, bottom, corridor = profile(text)
    assert max(top + bottom) == 0.0
    ends = (corridor[0], corridor[-1]) if near else (corridor[-1], corridor[0])
    assert ends[0] > 0.8 and ends[1] == 0.0, corridor


@pytest.mark.parametrize(
    ("text", "top", "bottom"),
    [
        ("the first stretch of corridor and the rooms off it", True, True),
        ("the near end of the corridor and the rooms along it", True, True),
        ("the far half of the hallway and the top rooms there", True, False),
        ("middle of the corridor and the rooms either side", True, True),
        ("The corridor. Far half. Rooms too, same area.", True, True),
        ("the far end of the corridor, and the rooms there too", True, True),
    ],
)
def test_a_stretch_that_later_rooms_point_back_to_is_a_place_itself(
    text: str, top: bool, bottom: bool
) -> None:
    t, b, corridor = profile(text)
    assert max(corridor) > 0.8 and min(corridor) < 0.1, corridor  # a stretch, not all of it
    peak = int(np.argmax(corridor))
    for rooms, named in ((t, top), (b, bottom)):
        if not named:
            assert max(rooms) == 0.0
            continue
        # the rooms of that stretch, not all of them
        assert max(rooms) > 0.9 and min(rooms) < 0.1, rooms
        assert abs(int(np.argmax(rooms)) * 12 + 6 - (peak * 20 + 10)) <= 30, (rooms, corridor)


def test_a_depth_of_the_corridor_with_rooms_that_do_not_point_back_frames_them() -> None:
    """The paper's reading: "deep in the corridor and within the bottom rooms" is the deep
    bottom rooms, the corridor only says how deep."""
    t, b, corridor = profile("deep in the corridor and within the bottom rooms")
    assert max(corridor) == 0.0 and max(t) == 0.0
    assert b[-1] == 1.0 and b[0] == 0.0


@pytest.mark.parametrize(
    "text",
    [
        "the middle of the corridor, not so deep",
        "deep in the corridor, no, the middle of the corridor, not so deep",
        "the middle of the corridor but not deep",
    ],
)
def test_not_deep_of_the_middle_is_its_far_end_not_its_farther_half(text: str) -> None:
    _, _, corridor = profile(text)
    middle = profile("the middle of the corridor")[2]
    assert corridor[1] == pytest.approx(middle[1], abs=0.02)  # the middle's nearer half
    assert corridor[2] > 0.4 and corridor[3] < 0.1, corridor  # its farther half stays


def test_not_the_far_ones_of_the_middle_rooms_keeps_every_middle_room() -> None:
    top, bottom, _ = profile("the rooms in the middle, not the far ones")
    assert top == bottom and top[2] > 0.9 and top[3] > 0.9 and top[5] == 0.0, top


@pytest.mark.parametrize(
    "text",
    [
        "the hallway, entrance half",
        "the lobby half of the corridor",
        "Hallway. The end by the entrance.",
    ],
)
def test_the_entrance_half_and_the_end_by_the_entrance_are_near(text: str) -> None:
    top, bottom, corridor = profile(text)
    assert max(top + bottom) == 0.0
    assert corridor[0] > 0.95 and corridor[-1] == 0.0, corridor


def test_the_far_end_of_rooms_and_corridor_is_where_each_stops() -> None:
    """The rooms end before the corridor does: measured together, "the far end" had weighed
    the last rooms 0.83 and "skip the far end" left 0.17 in them."""
    top, bottom, corridor = profile("the far end")
    assert top[5] == bottom[5] == 1.0 and corridor[-1] > 0.8
    top, bottom, corridor = profile("skip the far end")
    assert top[5] == bottom[5] == 0.0 and min(top[:4]) == 1.0 and corridor[-1] < 0.2
    top, _, _ = profile("Not the south side. And forget the far end too.")
    assert top[5] == 0.0 and min(top[:4]) == 1.0


@pytest.mark.parametrize(
    "text", ["top rooms and the far end of the corridor", "the top rooms and deep in the corridor"]
)
def test_a_depth_of_the_corridor_after_rooms_is_a_second_place(text: str) -> None:
    top, bottom, corridor = profile(text)
    assert min(top) == 1.0 and max(bottom) == 0.0  # the depth is the corridor's only
    assert corridor[-1] > 0.8 and corridor[0] == 0.0, corridor


def test_but_at_the_end_of_the_corridor_after_rooms_still_says_how_deep_they_are() -> None:
    _, bottom, corridor = profile("the thing is at the bottom rooms but at the final of corridor")
    assert max(corridor) == 0.0 and bottom[5] == 1.0 and bottom[0] == 0.0


def test_look_along_the_corridor_is_the_corridor() -> None:
    top, bottom, corridor = profile(
        "Look along the corridor, near the middle, and in the rooms right off it"
    )
    middle = profile("the middle of the corridor")[2]
    assert corridor == middle and top == bottom and top[3] == 1.0 and top[0] == 0.0


def test_a_ruled_out_place_top_or_bottom_is_both() -> None:
    top, bottom, corridor = profile("No luck in the rooms at the entrance end, top or bottom.")
    assert top == bottom and top[0] == 0.0 and top[5] == 1.0 and min(corridor) == 1.0


@pytest.mark.parametrize(
    "text",
    [
        "the object is likely located deep in the corridor and within the bottom rooms. " * 2,
        "The bottom rooms. Deep in the corridor.",
    ],
)
def test_a_depth_of_the_corridor_in_a_later_sentence_still_frames_the_rooms(text: str) -> None:
    top, bottom, corridor = profile(text.strip())
    assert max(corridor + top) == 0.0 and bottom[5] == 1.0 and bottom[0] == 0.0


@pytest.mark.parametrize(
    ("text", "top", "bottom"),
    [
        ("the last room on the north side", [0, 0, 0, 0, 0, 1], [0] * 6),
        ("the last room", [0, 0, 0, 0, 0, 1], [0, 0, 0, 0, 0, 1]),
        ("every top room except the last one", [1, 1, 1, 1, 1, 0], [0] * 6),
        ("rooms - top - past the middle - not the very last one", None, [0] * 6),
        (
            "We looked everywhere on the south side except the very last room.",
            [1] * 6,
            [0, 0, 0, 0, 0, 1],
        ),
        (
            "We looked in every south room except the one at the very end.",
            [1] * 6,
            [0, 0, 0, 0, 0, 1],
        ),
    ],
)
def test_the_last_room_is_one_room(text: str, top: list | None, bottom: list) -> None:
    """ "The last room" is the room with the deepest cell of the place said (the far end's
    ramp had spilled 0.43 into the room before it); "the last rooms" stay the far end."""
    t, b, _ = profile(text)
    if top is not None:
        assert t == [float(x) for x in top], t
    else:
        assert t[4] == 1.0 and t[5] == 0.0, t
    assert b == [float(x) for x in bottom], b
    assert profile("the rooms at the end")[0][4] == 0.43


def test_the_last_room_on_a_generated_building_is_one_room() -> None:
    from scipy import ndimage

    from comres.world.generator import generate_building
    from comres.world.sampling import sample_starts

    w = generate_building("medium", 1)
    starts = [tuple(p) for p in sample_starts(w, 3, 1)]
    g = ground_prior(
        "the very last room on the top", w.ground_truth, starts, corridor_hint=w.corridor_rows
    )
    hot = g.weights > 0.5
    assert g.source == "text" and ndimage.label(hot)[1] == 1
    assert 0 < int(hot.sum()) < 0.05 * hot.size  # one room, not a band of the map
