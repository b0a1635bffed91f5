"""Corrections of a prior said as a person says them: an apology that opens a sentence, a
hesitation before a side's "ones", "err, actually"."""

from __future__ import annotations

import pytest
from test_prior_stretches import profile


@pytest.mark.parametrize(
    "text",
    [
        "The top rooms. My bad, the bottom rooms.",
        "The top rooms. Whoops, the bottom rooms.",
        "The top rooms. My mistake, the bottom rooms.",
    ],
)
def test_an_apology_that_opens_a_sentence_before_a_place_corrects(text: str) -> None:
    top, bottom, corridor = profile(text)
    assert max(top + corridor) == 0.0 and min(bottom) == 1.0


def test_an_apology_keeps_the_side_it_does_not_correct() -> None:
    top, bottom, _ = profile("Upper rooms by the entrance. My bad, upper rooms by the middle.")
    assert max(bottom) == 0.0
    assert top[0] == 0.0 and top[2] > 0.9 and top[3] > 0.9, top


def test_a_correction_to_a_side_keeps_the_landmark_the_rooms_were_near() -> None:
    top, bottom, _ = profile("all rooms near the entrance, no sorry, only the bottom ones")
    assert max(top) == 0.0 and bottom[0] == 1.0 and bottom[5] == 0.0, bottom


@pytest.mark.parametrize(
    "text",
    [
        "The rooms at the far end, the north ones. Uh, south ones, yeah.",
        "the last upper room, err, actually the last lower room",
    ],
)
def test_a_hesitation_before_a_sides_ones_or_actually_corrects(text: str) -> None:
    top, bottom, _ = profile(text)
    assert max(top) == 0.0 and bottom[5] == 1.0 and bottom[0] == 0.0, bottom


def test_on_second_thought_corrects_unless_it_adds() -> None:
    top, bottom, _ = profile("The top rooms. On second thought, the bottom rooms.")
    assert max(top) == 0.0 and min(bottom) == 1.0


@pytest.mark.parametrize(
    "text",
    [
        "Upper rooms, not lower. Wait, reverse that.",
        "Upper rooms, not lower. No, the other way round.",
    ],
)
def test_reverse_that_swaps_the_sides_said_before(text: str) -> None:
    top, bottom, corridor = profile(text)
    assert max(top + corridor) == 0.0 and min(bottom) == 1.0


def test_reverse_that_with_no_side_before_takes_everything_back() -> None:
    from test_prior import GT, STARTS

    from comres.reasoning.prior import ground_prior

    assert ground_prior("The corridor. Wait, reverse that.", GT, STARTS).source != "text"


def test_no_before_a_dash_after_a_place_corrects() -> None:
    from test_prior import GT, STARTS

    from comres.reasoning.prior import ground_prior

    g = ground_prior("Top rooms, the near ones. No \u2014 the top rooms in general.", GT, STARTS)
    assert g.source == "text" and float(g.weights[17:26, :].min()) == 1.0
    assert float(g.weights[34:43, :].max()) == 0.0
    # alone, "No - X" still lists what is ruled out
    top, bottom, corridor = profile("No - the corridor.")
    assert max(corridor) == 0.0 and min(top + bottom) == 1.0


@pytest.mark.parametrize(
    "text",
    [
        "the south ward at the far end, er, the north ward at the far end",
        "bottom offices? no \u2014 top ones, near the far end",
    ],
)
def test_a_hesitation_between_commas_or_no_after_a_question_corrects(text: str) -> None:
    top, bottom, _ = profile(text)
    assert max(bottom) == 0.0 and top[5] == 1.0 and top[0] == 0.0


@pytest.mark.parametrize("end", ["", ".", "..", "...", "!"])
def test_a_closing_ellipsis_or_stop_changes_no_reading(end: str) -> None:
    """(a fuzzer found "..." at the end read as a comma, and "reverse that.." unread)"""
    base = "Upper rooms, not lower. No, the other way round"
    assert profile(base + end) == profile(base + ".")
    sides = "No luck in the rooms at the end, top or bottom"
    assert profile(sides + end) == profile(sides + ".")


@pytest.mark.parametrize(
    ("text", "near"),
    [
        ("Top rooms. Deep ones. Actually both sides.", False),
        ("The top rooms near the entrance, actually both sides.", True),
    ],
)
def test_actually_both_sides_keeps_the_depth_on_every_side(text: str, near: bool) -> None:
    top, bottom, corridor = profile(text)
    assert top == bottom and max(corridor) == 0.0
    ends = (top[0], top[5]) if near else (top[5], top[0])
    assert ends == (1.0, 0.0), top


@pytest.mark.parametrize(
    "text",
    [
        "The corridor, then the rooms. Near the entrance for both.",
        "The top rooms or the corridor. At the far end in both cases.",
    ],
)
def test_a_qualifier_for_both_is_each_places(text: str) -> None:
    top, _, corridor = profile(text)
    near = "entrance" in text
    assert (top[0] > 0.4) == near and (top[5] > 0.4) != near
    assert (corridor[0] > 0.9) == near and (corridor[-1] > 0.8) != near
