"""What "except" and "nor" do after a ruled-out place, and idioms of a thorough search."""

from __future__ import annotations

import pytest
from test_prior import GT, STARTS
from test_prior_stretches import profile

from comres.reasoning.prior import ground_prior


@pytest.mark.parametrize(
    ("text", "top_left"),
    [
        ("we searched all the rooms except the top ones", True),
        ("We searched every south room except the last one.", False),
        ("We looked in every south room except the one at the very end.", False),
    ],
)
def test_except_after_a_searched_place_leaves_the_exception_to_search(
    text: str, top_left: bool
) -> None:
    top, bottom, corridor = profile(text)
    assert min(corridor) == 1.0 and min(top) == 1.0
    if top_left:
        assert max(bottom) == 0.0
    else:  # the last bottom room is left, the others were searched
        assert bottom[5] == 1.0 and max(bottom[:4]) == 0.0, bottom


def test_the_ruled_out_region_says_what_was_spared() -> None:
    g = ground_prior("we searched all the rooms except the top ones", GT, STARTS)
    assert [r.name for r in g.regions if r.excluded] == ["rooms except top rooms"]


def test_except_after_a_likely_place_still_rules_out() -> None:
    top, bottom, corridor = profile("the rooms except the top ones")
    assert max(top + corridor) == 0.0 and min(bottom) == 1.0


@pytest.mark.parametrize(
    "text",
    [
        "It's not in the bottom rooms, nor in the top rooms.",
        "It isn't in the corridor. Nor in the top rooms.",
        "There is nothing in the hall nor in the top rooms.",
        "neither the top rooms nor the bottom rooms",
    ],
)
def test_nor_rules_out_both(text: str) -> None:
    top, bottom, corridor = profile(text)
    ruled = [p for p, w in (("T", top), ("B", bottom), ("C", corridor)) if max(w) == 0.0]
    left = [p for p, w in (("T", top), ("B", bottom), ("C", corridor)) if min(w) == 1.0]
    assert len(ruled) == 2 and len(left) == 1, (top, bottom, corridor)
    assert "T" in ruled


def test_checked_top_to_bottom_is_searched_with_no_side() -> None:
    top, bottom, corridor = profile("The hall's been checked top to bottom.")
    assert max(corridor) == 0.0 and min(top + bottom) == 1.0
