"""Words of audit 14 that had rejected or misread a prior: room and entrance words, shares
in words, txt-speak, "leaning X", "a close second", "+"."""

from __future__ import annotations

import pytest
from test_prior import GT, STARTS
from test_prior_stretches import profile

from comres.reasoning.prior import ground_prior


def check_parts(text: str, expect: tuple[str, str, str]) -> None:
    """``text`` is understood, and its top rooms, bottom rooms and corridor are each "all"
    (every part above 0.2: a ranked part is below 1), "none" (0) or likeliest "near", "mid"
    or "far" (that end within 0.9 of the part's peak, and the part not flat)."""
    g = ground_prior(text, GT, STARTS)
    assert g.source == "text", g.warnings
    w = g.weights
    parts = (
        [float(w[17:26, c : c + 9].mean()) for c in (2, 14, 26, 38, 50, 62)],
        [float(w[34:43, c : c + 9].mean()) for c in (2, 14, 26, 38, 50, 62)],
        [float(w[28:32, c : c + 20].mean()) for c in range(0, 80, 20)],
    )
    for part, want in zip(parts, expect, strict=True):
        if want == "all":
            assert min(part) > 0.2, (text, part)
        elif want == "none":
            assert max(part) == 0.0, (text, part)
        else:
            peak = {"near": 0, "mid": len(part) // 2, "far": len(part) - 1}[want]
            assert part[peak] > 0.9 * max(part) and max(part) > min(part), (text, part)


@pytest.mark.parametrize(
    ("text", "top", "bottom"),
    [
        ("guest rooms along the bottom", 0.0, 1.0),
        ("suites on the upper side", 1.0, 0.0),
        ("the top conference suites", 1.0, 0.0),
    ],
)
def test_room_words(text: str, top: float, bottom: float) -> None:
    t, b, corridor = profile(text)
    assert (min(t), max(t), min(b), max(b), max(corridor)) == (top, top, bottom, bottom, 0.0)


@pytest.mark.parametrize(
    "text",
    ["hallway at the main doors", "the corridor near the robots", "the corridor, entrance half"],
)
def test_entrance_words(text: str) -> None:
    _, _, corridor = profile(text)
    assert corridor[0] > 0.95 and corridor[-1] == 0.0, corridor


def test_the_rooms_closest_to_the_robots_are_near_the_entrance() -> None:
    top, bottom, _ = profile("the rooms closest to the robots")
    assert top == bottom and top[0] == 1.0 and top[5] == 0.0


def test_the_hallway_beyond_the_last_rooms_is_its_far_end() -> None:
    top, bottom, corridor = profile("the bit of hallway beyond the last rooms")
    assert max(top + bottom) == 0.0 and corridor[-1] > 0.8 and corridor[0] == 0.0


@pytest.mark.parametrize(
    "text",
    [
        "I'd guess 70/30 bottom rooms versus corridor.",
        "It's either in the lower rooms or the hallway, leaning lower rooms.",
        "seventy percent the bottom rooms, thirty percent the corridor",
    ],
)
def test_a_share_or_a_lean_ranks_the_first_above_the_second(text: str) -> None:
    top, bottom, corridor = profile(text)
    assert max(top) == 0.0 and min(bottom) == 1.0 and max(corridor) == 0.5 == min(corridor)


def test_a_close_second_after_a_comma_ranks_second() -> None:
    _, bottom, _ = profile(
        "Lower rooms near the far end are the likeliest, the lower rooms in the middle a close "
        "second."
    )
    assert bottom[5] == 1.0 and 0.4 < bottom[3] < 0.6 and bottom[0] == 0.0, bottom


@pytest.mark.parametrize(
    "text",
    [
        "a slim chance it's in the top rooms; much more likely it's deep in the hall",
        "a small chance it's in the top rooms. Much more likely deep in the hall.",
    ],
)
def test_more_likely_after_a_sentence_end_ranks_above_the_slim_chance(text: str) -> None:
    top, bottom, corridor = profile(text)
    assert max(top) == min(top) == 0.5 and max(bottom) == 0.0
    assert corridor[-1] == 1.0 and corridor[0] == 0.0


@pytest.mark.parametrize(
    "text",
    [
        "The hallway near the entrance and the hallway at the far end are both clear.",
        "checked bottom rooms + hallway, nothing",
        "Housekeeping went through every south room near the far end and found nothing.",
    ],
)
def test_searched_idioms(text: str) -> None:
    g = ground_prior(text, GT, STARTS)
    assert g.source == "text"
    w = g.weights
    assert float(w[17:26, :].min()) == 1.0  # the top rooms were not searched
    assert float(w[28:32, 0:10].mean()) == 0.0 or float(w[34:43, 62:71].mean()) == 0.0


def test_txt_speak() -> None:
    g = ground_prior("plz chk top rms nr lobby", GT, STARTS)
    assert g.warnings == [
        "read 'plz' as 'please', 'chk' as 'check', 'rms' as 'rooms', 'nr' as 'near'"
    ]
    top, bottom, _ = profile("upper classrooms back half")
    g2 = ground_prior("uppr classrms bk half", GT, STARTS)
    assert (g2.weights == ground_prior("upper classrooms back half", GT, STARTS).weights).all()
    assert top[5] == 1.0 and top[0] == 0.0 and max(bottom) == 0.0


def test_a_depth_after_both_is_every_alternatives() -> None:
    top, bottom, _ = profile(
        "Either a top room or a bottom room, both near the middle, equal odds."
    )
    assert top == bottom and top[3] == 1.0 and top[0] == 0.0, top
    top, bottom, _ = profile("The top rooms or the bottom rooms, both at the far end.")
    assert top == bottom and top[5] == 1.0 and top[0] == 0.0, top


@pytest.mark.parametrize(
    ("text", "near"),
    [
        ("lower rooms, closer of the door where robots enter", True),
        ("the thing is at the bottom rooms but at the final of corridor", False),
    ],
)
def test_a_learners_depths(text: str, near: bool) -> None:
    top, bottom, _ = profile(text)
    assert max(top) == 0.0
    ends = (bottom[0], bottom[5]) if near else (bottom[5], bottom[0])
    assert ends == (1.0, 0.0), bottom


def test_halfway_between_the_entrance_and_the_far_end_is_the_middle() -> None:
    _, _, corridor = profile("halfway between the entrance and the far end, in the corridor")
    assert corridor == profile("the middle of the corridor")[2]


def test_except_the_bit_by_the_robots_leaves_the_far_part() -> None:
    _, _, corridor = profile("the hallway, except the bit right by the robots")
    assert corridor[0] < 0.1 and corridor[-1] == 1.0, corridor


def test_right_there_is_no_side() -> None:
    top, bottom, corridor = profile(
        "The hallway. Near the entrance. On second thought, the rooms right there too."
    )
    assert top == bottom and top[0] == 1.0 and top[5] == 0.0 and corridor[0] > 0.95


def test_probably_the_first_couple_ranks_them_above_the_rest() -> None:
    top, bottom, _ = profile("somewhere in the south offices, probably the first couple")
    assert max(top) == 0.0 and bottom[0] == 1.0 and bottom[5] == 0.5, bottom


def test_not_so_much_ranks_a_place_below_the_rest() -> None:
    top, bottom, corridor = profile(
        "Could be the top rooms. Could also be the hall. The bottom rooms, not so much."
    )
    assert min(top + corridor) == 1.0 and max(bottom) == min(bottom) == 0.5


def test_closed_rooms_and_the_half_without_the_robots() -> None:
    top, bottom, corridor = profile(
        "The top galleries were closed all day so nothing got in there, and the bottom "
        "galleries were searched this morning."
    )
    assert max(top + bottom) == 0.0 and min(corridor) == 1.0
    _, _, corridor = profile("the hallway, but only the half without the robots in it")
    assert corridor[0] == 0.0 and corridor[-1] == 1.0


@pytest.mark.parametrize(
    ("text", "expect"),
    [
        # (top rooms, bottom rooms, corridor) as "all" 1, "none" 0, "far" / "near" / "mid"
        ("the far-east offices, lower side", ("none", "far", "none")),
        ("the upper patient rooms, middle of the ward", ("mid", "none", "none")),
        ("South lab wing \u2014 the half by the entrance.", ("none", "near", "none")),
        ("hall, the robots' end of it", ("none", "none", "near")),
        (
            "we have search already the rooms up, please go in the rooms down",
            ("none", "all", "none"),
        ),
        (
            "The cleaner was in all the north-side rooms this morning and would have spotted it.",
            ("none", "all", "all"),
        ),
        ("both the passage and the offices on its north side", ("all", "none", "all")),
        ("the top rooms, but probably at the far end", ("far", "none", "none")),
    ],
)
def test_phrasings_of_audit_15(text: str, expect: tuple[str, str, str]) -> None:
    for part, want in zip(profile(text), expect, strict=True):
        if want == "all":
            assert min(part) == 1.0, (text, part)
        elif want == "none":
            assert max(part) == 0.0, (text, part)
        else:  # the likeliest at that depth, the rest lower
            peak = {"near": 0, "mid": len(part) // 2, "far": len(part) - 1}[want]
            assert part[peak] == max(part) > min(part), (text, part)


def test_money_on_the_far_end_narrows_the_side_said_before() -> None:
    top, bottom, _ = profile("Could be anywhere on the top side, but my money's on the far end.")
    assert max(bottom) == 0.0 and top[5] == 1.0 and top[0] == 0.5


@pytest.mark.parametrize(
    ("text", "expect"),
    [
        ("Hallway: the half you walk first.", ("none", "none", "near")),
        (
            "the rooms that sit below the corridor on the map, mid-way along",
            ("none", "mid", "none"),
        ),
        ("storage bays along the southern side, deep inside", ("none", "far", "none")),
        ("mid-building rooms, upper and lower alike", ("mid", "mid", "none")),
        ("the innermost rooms, south side", ("none", "far", "none")),
        ("Everything on the top side is empty, corridor included.", ("none", "all", "none")),
        ("halwy, rite in the midle", ("none", "none", "mid")),
        ("deffo one of the lobby-end offices, north side", ("near", "none", "none")),
        ("Ofice on north, the one more close of entrance", ("near", "none", "none")),
        ("the hallway, about as far from the robots as you can get", ("none", "none", "far")),
        ("the passage, well short of the halfway mark", ("none", "none", "near")),
        ("south rooms, the further two-thirds", ("none", "far", "none")),
        (
            "Priority: 1) north offices at the back 2) south offices at the back 3) hallway.",
            ("far", "far", "all"),
        ),
        ("maybe top rooms in middle?? or corridor middle?? dunno", ("mid", "none", "mid")),
    ],
)
def test_more_phrasings_of_audit_15(text: str, expect: tuple[str, str, str]) -> None:
    check_parts(text, expect)


def test_a_numbered_list_under_a_label_ranks_in_order() -> None:
    top, bottom, corridor = profile(
        "Priority: 1) north offices at the back 2) south offices at the back 3) hallway."
    )
    assert top[5] == 1.0 and bottom[5] == 0.5 and max(corridor) == min(corridor) == 0.25
    assert profile("north offices at the back then south offices")[1] == [0.5] * 6


def test_a_loading_bay_is_no_room() -> None:
    assert ground_prior("check the loading bay around back", GT, STARTS).source != "text"


@pytest.mark.parametrize(
    ("text", "expect"),
    [
        ("the aisle just in from the street door", ("none", "none", "near")),
        ("the corridor where it meets the lobby", ("none", "none", "near")),
        ("the classrooms flanking the lobby end of the hall", ("near", "near", "none")),
        ("deep-lying rooms on either side of the hall", ("far", "far", "none")),
        ("corridor floor between the central rooms", ("none", "none", "mid")),
        ("The upper classrooms you reach first.", ("near", "none", "none")),
        ("labs near the doorway we enter by, whichever row", ("near", "near", "none")),
        ("corridor segment opposite the last rooms", ("none", "none", "far")),
        ("Two-to-one odds on the upper labs over the corridor.", ("all", "none", "all")),
        ("Nobody's allowed in the south labs, so rule them out.", ("all", "none", "all")),
        ("Only the top rooms near the middle are still unchecked.", ("mid", "none", "none")),
        ("I've personally walked the entire hall. Nothing.", ("all", "all", "none")),
        ("Scratch the bottom rooms at the far end off the list.", ("all", "near", "all")),
        ("the back third of the hallway", ("none", "none", "far")),
        ("bottom offices right at the far tip of the building", ("none", "far", "none")),
        ("the north rooms just a few steps from where we enter", ("near", "none", "none")),
        ("the rooms in the front quarter, both rows", ("near", "near", "none")),
        ("in the depths of the north wing", ("far", "none", "none")),
        ("the farthest reaches of the south side", ("none", "far", "none")),
        ("its in 1 of the nrth offises past haflway", ("far", "none", "none")),
        ("in hallway befor the middel, not after", ("none", "none", "near")),
        ("thr bottm rooms at teh back of the bilding", ("none", "far", "none")),
    ],
)
def test_phrasings_audit_15_had_rejected(text: str, expect: tuple[str, str, str]) -> None:
    check_parts(text, expect)


def test_the_only_place_left_and_not_just() -> None:
    check_parts(
        "Every room has been checked; the only place left is the hallway near the far end.",
        ("none", "none", "far"),
    )
    check_parts(
        "Bottom rooms near the front. Actually make it all the bottom rooms, not just the front "
        "ones.",
        ("none", "all", "none"),
    )


def test_a_polite_opening_changes_no_shared_depth() -> None:
    text = "The top rooms or the bottom rooms, both at the far end."
    assert profile("Please, " + text) == profile(text)


@pytest.mark.parametrize(
    ("text", "expect"),
    [
        (
            "Nobody goes in the bottom rooms anymore, they're storage, so it's either in the top "
            "rooms or the hallway.",
            ("all", "none", "all"),
        ),
        (
            "The bottom rooms are my first pick, the hallway my second, and I wouldn't bother "
            "with the top rooms.",
            ("none", "all", "all"),
        ),
        ("the right-hand rooms as you walk in from the entrance", ("none", "all", "none")),
        (
            "Search order: corridor near the lobby, then the rooms by the lobby, then everything "
            "else.",
            ("near", "near", "near"),
        ),
    ],
)
def test_phrasings_audits_10_to_12_had_rejected(text: str, expect: tuple[str, str, str]) -> None:
    check_parts(text, expect)


@pytest.mark.parametrize(
    ("text", "expect"),
    [
        (
            "Everything from the middle of the corridor onward, rooms included.",
            ("far", "far", "far"),
        ),
        ("lower labs in the middle, wait no, further along than that", ("none", "far", "none")),
        ("the rooms on your left as you walk in from the entrance", ("all", "none", "none")),
        (
            "the rooms directly across the corridor from the south rooms at the far end",
            ("far", "none", "none"),
        ),
        ("the corridor, or any room opening onto it near the entrance", ("near", "near", "all")),
        ("the rooms the robots would reach last", ("far", "far", "none")),
        ("the bottom rooms, toward the middle or further", ("none", "far", "none")),
    ],
)
def test_phrasings_audits_8_to_14_had_rejected(text: str, expect: tuple[str, str, str]) -> None:
    check_parts(text, expect)
