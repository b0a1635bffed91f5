"""Priors a review of session 19's rules found misread, each with what it means (the same
words in another sense must not fire a rule: "the rooms down the hall", "I left it", "right
past", "not vice versa")."""

from __future__ import annotations

import pytest
from test_prior import GT, STARTS
from test_prior_vocabulary import check_parts

from comres.reasoning.prior import ground_prior


@pytest.mark.parametrize(
    ("text", "expect"),
    [
        ("check the rooms down the hall near the far end", ("far", "far", "far")),
        ("it's in one of the rooms down the corridor", ("all", "all", "all")),
        ("the offices down the hallway on the top side", ("all", "none", "none")),
        ("check the rooms up front first", ("near", "near", "none")),
        ("the rooms right past the middle", ("far", "far", "none")),
        ("the top rooms, not so much the bottom ones", ("all", "all", "none")),
        ("the northern rooms, not the southern. reverse that.", ("none", "all", "none")),
        ("the east rooms, not the west ones. reverse that.", ("near", "near", "none")),
        ("the further two-thirds of the top rooms", ("far", "none", "none")),
        ("the last two-thirds of the corridor", ("none", "none", "far")),
        (
            "Bottom rooms. Scratch that, top rooms; the corridor is off the list.",
            ("all", "none", "none"),
        ),
        ("put my money on the top rooms", ("all", "none", "none")),
        ("Top rooms. On second thought, the corridor is more likely.", ("all", "none", "all")),
        (
            "it was dropped while going through the hall, no sign of it in the offices",
            ("none", "none", "all"),
        ),
        ("the top rooms on the right there", ("far", "none", "none")),
        ("Deep top rooms. Actually, both sides.", ("far", "far", "none")),
        ("we searched the corridor except the east end", ("all", "all", "far")),
        ("not the top rooms, except the ones at the west end", ("near", "all", "all")),
    ],
)
def test_readings_the_review_found(text: str, expect: tuple[str, str, str]) -> None:
    check_parts(text, expect)


def test_not_so_much_ranks_the_second_place_below() -> None:
    g = ground_prior("the top rooms, not so much the bottom ones", GT, STARTS)
    assert float(g.weights[17:26, :].min()) == 1.0 and float(g.weights[34:43, :].max()) == 0.5


@pytest.mark.parametrize(
    "text",
    [
        "top rooms first, then bottom rooms, not vice versa.",
        "the top rooms first, then the bottom rooms. reverse that.",
    ],
)
def test_reverse_that_never_swaps_the_sides_of_an_order(text: str) -> None:
    g = ground_prior(text, GT, STARTS)
    bottom = float(g.weights[34:43, :].max())
    assert g.source != "text" or bottom < 1.0  # the order is kept, or it is taken back


def test_except_an_end_spares_it() -> None:
    g = ground_prior(
        "we searched all the rooms except the ones at the east end of the corridor", GT, STARTS
    )
    w = g.weights
    assert float(w[17:26, 62:71].mean()) == 1.0 and float(w[17:26, 2:11].mean()) == 0.0
