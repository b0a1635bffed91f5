"""Prior grounding: phrasings that must ground, ones that must be rejected, structured forms."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from comres.planners.base import TaskSpec
from comres.reasoning import prior_grammar
from comres.reasoning.prior import ground_prior, ground_task_prior, is_ranked
from comres.world.cells import FREE, OCCUPIED, UNKNOWN

H, W = 60, 80
CORR = (27, 33)
STARTS = [(29, 2), (31, 2)]
PAPER = "the object is likely located deep in the corridor and within the bottom rooms"


def building() -> np.ndarray:
    """Horizontal corridor rows 27-32 open at both ends, 6 rooms per side with one door each;
    the first two top rooms are joined by an inner opening (so they are not dead ends)."""
    g = np.full((H, W), OCCUPIED, np.int8)
    g[CORR[0] : CORR[1], :] = FREE
    for c0 in range(2, 74, 12):
        g[17:26, c0 : c0 + 9] = FREE
        g[26, c0 + 3 : c0 + 5] = FREE
        g[34:43, c0 : c0 + 9] = FREE
        g[33, c0 + 3 : c0 + 5] = FREE
    g[20:22, 11:14] = FREE  # opening between the first two top rooms
    return g


GT = building()


def mean_in(w: np.ndarray, rows: slice, cols: slice) -> float:
    return float(w[rows, cols].mean())


def assert_part_means(text: str, means: tuple[float, ...]) -> None:
    """``text`` is understood, with these mean weights in the top rooms, the bottom rooms and
    the corridor (within 0.02)."""
    g = grounded(text)
    assert g.source == "text", g.warnings
    got = [mean_in(g.weights, *part) for part in (TOP_ROOMS, BOTTOM_ROOMS, CORRIDOR)]
    assert got == pytest.approx(means, abs=0.02), got


def grounded(text: str, grid: np.ndarray = GT):
    g = ground_prior(text, grid, STARTS)
    assert g.weights.shape == (H, W)
    assert g.weights.dtype == np.float32
    assert float(g.weights.min()) >= 0.0 and float(g.weights.max()) <= 1.0
    return g


def test_paper_prior_is_bottom_rooms_far_from_the_start():
    g = grounded(PAPER)
    assert g.source == "text" and not g.warnings and g.informative
    w = g.weights
    assert mean_in(w, slice(34, 43), slice(62, 71)) == 1.0  # deep bottom room
    assert mean_in(w, slice(34, 43), slice(2, 11)) == 0.0  # bottom room at the entrance
    assert mean_in(w, slice(17, 26), slice(62, 71)) == 0.0  # deep top room
    assert mean_in(w, slice(*CORR), slice(60, 80)) == 0.0  # the corridor itself is a frame
    assert g.layout is not None and g.layout.band == CORR and g.layout.axis == "horizontal"
    assert "rows 33-59" in g.guidance_text and "row 0 at the top" in g.guidance_text


def test_paper_prior_on_a_mostly_unknown_map_at_step_zero():
    grid = np.full((H, W), UNKNOWN, np.int8)
    grid[27:32, 0:8] = FREE
    g = grounded(PAPER, grid)
    assert g.informative and g.layout is not None
    assert g.layout.axis == "horizontal" and g.layout.source == "geometry"
    assert mean_in(g.weights, slice(40, 55), slice(65, 80)) == 1.0
    assert mean_in(g.weights, slice(0, 25), slice(0, 80)) == 0.0


@pytest.mark.parametrize(
    ("text", "hot", "cold"),
    [
        ("deep in the corridor", (slice(28, 32), slice(60, 80)), (slice(34, 43), slice(60, 80))),
        (
            "at the far end of the hallway",
            (slice(28, 32), slice(72, 80)),
            (slice(28, 32), slice(40, 55)),
        ),
        ("near the entrance", (slice(20, 40), slice(0, 10)), (slice(20, 40), slice(40, 80))),
        ("in the top rooms", (slice(17, 26), slice(2, 70)), (slice(34, 43), slice(2, 70))),
        ("upper rooms", (slice(17, 26), slice(2, 70)), (slice(34, 43), slice(2, 70))),
        ("in the northern offices", (slice(17, 26), slice(2, 70)), (slice(34, 43), slice(2, 70))),
        ("south side", (slice(34, 43), slice(2, 70)), (slice(17, 26), slice(2, 70))),
        ("rooms below the corridor", (slice(34, 43), slice(2, 70)), (slice(27, 33), slice(0, 80))),
        (
            "the rooms above the corridor",
            (slice(17, 26), slice(2, 70)),
            (slice(27, 33), slice(0, 80)),
        ),
        ("in the corridor", (slice(27, 33), slice(0, 80)), (slice(34, 43), slice(0, 80))),
        ("not in the corridor", (slice(34, 43), slice(0, 80)), (slice(27, 33), slice(0, 80))),
        (
            "anywhere except the corridor",
            (slice(17, 26), slice(0, 80)),
            (slice(27, 33), slice(0, 80)),
        ),
        ("away from the entrance", (slice(20, 40), slice(50, 80)), (slice(20, 40), slice(0, 8))),
        (
            "in the middle of the corridor",
            (slice(28, 32), slice(36, 44)),
            (slice(28, 32), slice(70, 80)),
        ),
        ("halfway down the hall", (slice(28, 32), slice(36, 44)), (slice(28, 32), slice(0, 10))),
        ("east", (slice(0, 60), slice(50, 80)), (slice(0, 60), slice(0, 30))),
        (
            "the left half of the building",
            (slice(0, 60), slice(0, 30)),
            (slice(0, 60), slice(50, 80)),
        ),
        ("top right corner", (slice(17, 26), slice(68, 80)), (slice(34, 43), slice(68, 80))),
        (
            "in the north-east corner room",
            (slice(17, 26), slice(68, 80)),
            (slice(17, 26), slice(20, 50)),
        ),
        (
            "bottom rooms deep along the corridor",
            (slice(34, 43), slice(62, 71)),
            (slice(34, 43), slice(2, 11)),
        ),
        (
            "The target is probably in one of the lower rooms, far from the start.",
            (slice(34, 43), slice(62, 71)),
            (slice(34, 43), slice(2, 11)),
        ),
        (
            "top rooms or the far end of the corridor",
            (slice(17, 26), slice(2, 70)),
            (slice(34, 43), slice(2, 70)),
        ),
        (
            "in the top rooms, the bottom rooms or the corridor's far end",
            (slice(34, 43), slice(2, 70)),
            (slice(28, 32), slice(10, 40)),
        ),
        (
            "the bottom rooms but not near the entrance",
            (slice(34, 43), slice(50, 71)),
            (slice(34, 43), slice(2, 11)),
        ),
        (
            "the southern rooms away from where the robots start",
            (slice(34, 43), slice(50, 71)),
            (slice(34, 43), slice(2, 11)),
        ),
        (
            "the red mug is hidden in the top rooms",
            (slice(17, 26), slice(2, 70)),
            (slice(34, 43), slice(2, 70)),
        ),
        (
            "search the bottom rooms first",
            (slice(34, 43), slice(2, 70)),
            (slice(17, 26), slice(2, 70)),
        ),
        ("top and bottom rooms", (slice(34, 43), slice(2, 70)), (slice(27, 33), slice(0, 80))),
        # negation, report verbs, "where we started", extremes, "then", "quadrant"
        (
            "avoid the rooms near the entrance",
            (slice(34, 43), slice(50, 71)),
            (slice(34, 43), slice(2, 11)),
        ),
        (
            "the backpack was last seen in a room on the upper side, halfway down the corridor",
            (slice(18, 25), slice(38, 44)),
            (slice(34, 43), slice(38, 47)),
        ),
        (
            "it's near where we started",
            (slice(20, 40), slice(0, 10)),
            (slice(20, 40), slice(40, 80)),
        ),
        ("the far left rooms", (slice(17, 26), slice(2, 11)), (slice(17, 26), slice(62, 71))),
        (
            "most likely in the lower right quadrant of the building",
            (slice(34, 43), slice(62, 71)),
            (slice(17, 26), slice(50, 80)),
        ),
        (
            "first check the bottom rooms, then the top rooms",
            (slice(34, 43), slice(2, 70)),
            (slice(27, 33), slice(0, 80)),
        ),
        (
            "it could be in the lower rooms, then again maybe the upper ones",
            (slice(17, 26), slice(2, 70)),
            (slice(27, 33), slice(0, 80)),
        ),
        ("at the hallway's end", (slice(28, 32), slice(72, 80)), (slice(28, 32), slice(40, 55))),
        (
            "the object is unlikely to be in the corridor",
            (slice(34, 43), slice(0, 80)),
            (slice(27, 33), slice(0, 80)),
        ),
        ("skip the top rooms", (slice(34, 43), slice(2, 70)), (slice(17, 26), slice(2, 70))),
        # from a review of 91 phrasings on this building, its transpose and a generated map
        ("north of the corridor", (slice(17, 26), slice(2, 70)), (slice(27, 33), slice(0, 80))),
        (
            "the rooms on either side of the corridor",
            (slice(34, 43), slice(2, 70)),
            (slice(27, 33), slice(0, 80)),
        ),
        ("beside the hallway", (slice(17, 26), slice(2, 70)), (slice(27, 33), slice(0, 80))),
        (
            "the corridor and the bottom rooms",
            (slice(27, 33), slice(0, 80)),
            (slice(17, 26), slice(2, 70)),
        ),
        (
            "everywhere but the top rooms",
            (slice(34, 43), slice(2, 70)),
            (slice(17, 26), slice(2, 70)),
        ),
        (
            "not in the top or bottom rooms",
            (slice(27, 33), slice(0, 80)),
            (slice(34, 43), slice(2, 70)),
        ),
        (
            "skip the corridor and the bottom rooms",
            (slice(17, 26), slice(2, 70)),
            (slice(34, 43), slice(2, 70)),
        ),
        (
            "neither the top rooms nor the corridor",
            (slice(34, 43), slice(2, 70)),
            (slice(27, 33), slice(0, 80)),
        ),
        (
            "top rooms or bottom rooms, but not near the entrance",
            (slice(34, 43), slice(50, 71)),
            (slice(17, 26), slice(2, 11)),
        ),
        (
            "at either end of the corridor",
            (slice(28, 32), slice(0, 8)),
            (slice(28, 32), slice(36, 44)),
        ),
        (
            "in the first half of the corridor",
            (slice(28, 32), slice(0, 14)),
            (slice(28, 32), slice(50, 80)),
        ),
        ("the central rooms", (slice(17, 26), slice(38, 44)), (slice(17, 26), slice(2, 11))),
        ("mid-corridor", (slice(28, 32), slice(36, 44)), (slice(28, 32), slice(70, 80))),
        ("in the main hall", (slice(27, 33), slice(0, 80)), (slice(34, 43), slice(2, 70))),
        (
            "right next to the entrance",
            (slice(20, 40), slice(0, 10)),
            (slice(20, 40), slice(40, 80)),
        ),
        (
            "it was left at the far end of the hallway",
            (slice(28, 32), slice(72, 80)),
            (slice(28, 32), slice(40, 55)),
        ),
        (
            "I left it in the bottom rooms",
            (slice(34, 43), slice(2, 70)),
            (slice(17, 26), slice(2, 70)),
        ),
        ("all over the bottom rooms", (slice(34, 43), slice(2, 70)), (slice(17, 26), slice(2, 70))),
        ("stay out of the corridor", (slice(17, 26), slice(2, 70)), (slice(27, 33), slice(0, 80))),
        # from a review of the scope rules: a ruling-out verb stops at a sentence end, "then"
        # and a clause after a comma; negated conditions are every alternative's
        (
            "avoid the corridor. it is in the bottom rooms",
            (slice(34, 43), slice(2, 70)),
            (slice(27, 33), slice(0, 80)),
        ),
        (
            "avoid the corridor, then check the top rooms",
            (slice(17, 26), slice(2, 70)),
            (slice(34, 43), slice(2, 70)),
        ),
        (
            "avoid the top rooms, the bottom rooms are likely",
            (slice(34, 43), slice(2, 70)),
            (slice(17, 26), slice(2, 70)),
        ),
        (
            "away from the entrance, in the top or the bottom rooms",
            (slice(34, 43), slice(50, 71)),
            (slice(17, 26), slice(2, 11)),
        ),
        (
            "outside the corridor, in the top rooms or the bottom rooms",
            (slice(17, 26), slice(2, 70)),
            (slice(27, 33), slice(0, 80)),
        ),
        (
            "the top rooms or the bottom rooms, avoid the entrance",
            (slice(34, 43), slice(50, 71)),
            (slice(27, 33), slice(0, 80)),
        ),
        (
            "in the top right in the rooms",
            (slice(17, 26), slice(50, 71)),
            (slice(17, 26), slice(2, 20)),
        ),
        ("beside the entrance", (slice(27, 33), slice(0, 8)), (slice(27, 33), slice(40, 80))),
        (
            "rooms and corners at the bottom",
            (slice(34, 43), slice(2, 70)),
            (slice(17, 26), slice(2, 70)),
        ),
        (
            "the corridor and the rooms near the far end",
            (slice(28, 32), slice(72, 80)),
            (slice(28, 32), slice(0, 10)),
        ),
    ],
)
def test_phrasings_ground_where_they_say(text, hot, cold):
    g = grounded(text)
    assert g.source == "text" and not g.warnings, g.warnings
    assert mean_in(g.weights, *hot) > 0.9
    assert mean_in(g.weights, *cold) < 0.1


TOP_ROOMS, BOTTOM_ROOMS, CORRIDOR = (
    (slice(17, 26), slice(2, 70)),
    (slice(34, 43), slice(2, 70)),
    (slice(28, 32), slice(0, 80)),
)


@pytest.mark.parametrize(
    ("text", "means"),
    [
        # (top rooms, bottom rooms, corridor): a place to look next weighs RANK_WEIGHT of the
        # one before it
        ("the bottom rooms, then the top rooms", (0.5, 1.0, 0.0)),
        ("check the top rooms first. If not there, try the bottom rooms", (1.0, 0.5, 0.0)),
        ("lower rooms, then upper rooms, then the corridor", (0.5, 1.0, 0.25)),
        ("most likely the bottom rooms, otherwise the corridor", (0.0, 1.0, 0.5)),
        ("the top rooms or else the bottom rooms", (1.0, 0.5, 0.0)),
        # a hedge ranks below an unhedged alternative, beside a hedged one
        ("probably the bottom rooms, maybe the corridor", (0.0, 1.0, 0.5)),
        ("the bottom rooms, though it might be in the corridor", (0.0, 1.0, 0.5)),
        ("maybe the top rooms, maybe the bottom rooms", (1.0, 1.0, 0.0)),
        ("it could be in the lower rooms, then again maybe the upper ones", (1.0, 1.0, 0.0)),
        ("The mug is in a top room. Maybe the mug is in the corridor.", (1.0, 0.0, 0.5)),
        # ... and "but more likely" ranks above
        ("it may be in the corridor, but more likely in the bottom rooms", (0.0, 1.0, 0.5)),
        # a condition's place first: "if it is not in X, (then) Y"
        ("if it is not in the bottom rooms, then check the top rooms", (0.5, 1.0, 0.0)),
        ("If the mug isn't in the corridor, it is in one of the top rooms", (0.5, 0.0, 1.0)),
        ("if not in the corridor then in the rooms", (0.5, 0.5, 1.0)),
        ("if you don't find it in the bottom rooms, try the top rooms", (0.5, 1.0, 0.0)),
        ("if it is not in the top rooms check the bottom rooms", (1.0, 0.5, 0.0)),
        ("should it not be in the corridor, check the top rooms", (0.5, 0.0, 1.0)),
        # the order in other words
        ("the top rooms, then, the corridor", (1.0, 0.0, 0.5)),
        ("not the corridor; the top rooms first, then the bottom ones", (1.0, 0.5, 0.0)),
        ("bottom rooms -> top rooms", (0.5, 1.0, 0.0)),
        ("start with the corridor and move on to the rooms", (0.5, 0.5, 1.0)),
        ("top rooms first, corridor next", (1.0, 0.0, 0.5)),
        ("the bottom rooms first, the top rooms next, and the corridor last", (0.5, 1.0, 0.25)),
        ("search the bottom rooms before the top rooms", (0.5, 1.0, 0.0)),
        ("go down the hallway and then into the top rooms", (1.0, 0.0, 0.0)),
        # how likely each part says it is
        ("the top rooms and maybe the corridor", (1.0, 0.0, 0.5)),
        ("the bottom rooms, but it might also be in the corridor", (0.0, 1.0, 0.5)),
        ("the top rooms, though more likely the bottom rooms", (0.5, 1.0, 0.0)),
        ("possibly the corridor, probably the bottom rooms", (0.0, 1.0, 0.5)),
        ("bottom rooms more likely, top rooms less likely", (0.5, 1.0, 0.0)),
        ("probably the top rooms or the bottom rooms", (1.0, 1.0, 0.0)),
        ("it's probably in the corridor, but likelier in the bottom rooms", (0.0, 1.0, 0.5)),
        ("the bottom rooms are more likely than the top rooms", (0.5, 1.0, 0.0)),
        ("the top rooms are less likely than the corridor", (0.5, 0.0, 1.0)),
        ("the top rooms are as likely as the bottom rooms", (1.0, 1.0, 0.0)),
        (
            "a small chance it is in the corridor, but it is most likely in the bottom rooms",
            (0.0, 1.0, 0.5),
        ),
        # from a final audit
        ("the bottom rooms have priority over the corridor", (0.0, 1.0, 0.5)),
        ("the corridor first and the top rooms after that", (0.5, 0.0, 1.0)),
        ("top rooms first. If nothing, bottom rooms.", (1.0, 0.5, 0.0)),
        ("if nothing turns up in the corridor, look in the top rooms", (0.5, 0.0, 1.0)),
        (
            "slight chance it's in the corridor, but mostly I'd expect the top rooms",
            (1.0, 0.0, 0.5),
        ),
        (
            "look in the corridor; failing that the top rooms; as a last resort the bottom rooms",
            (0.5, 0.25, 1.0),
        ),
        ("the bottom rooms, and the corridor as a last resort", (0.0, 1.0, 0.5)),
        ("the corridor or the top rooms, I'm leaning towards the top rooms", (1.0, 0.0, 0.5)),
        ("the bottom rooms are a long shot; it's probably in the corridor", (0.0, 0.5, 1.0)),
        ("the top rooms are my top pick, the corridor is second", (1.0, 0.0, 0.5)),
        (
            "the top rooms are more likely than the bottom rooms, and the corridor is least likely",
            (1.0, 0.5, 0.25),
        ),
        # ... but where it was last seen is where it is likely
        ("I saw it in the top rooms last", (1.0, 0.0, 0.0)),
        ("it was in the corridor last", (0.0, 0.0, 1.0)),
        ("I last saw it in the top rooms", (1.0, 0.0, 0.0)),
        # "last" alone (or "least likely") puts its place below everywhere else
        ("check the top rooms last", (0.5, 1.0, 1.0)),
        ("the corridor is the least likely", (1.0, 1.0, 0.5)),
        # the ordering words in other spellings and places
        ("I'd start with the bottom rooms, then the top rooms", (0.5, 1.0, 0.0)),
        ("bottom rooms => top rooms", (0.5, 1.0, 0.0)),
        ("bottom rooms \u2192 the corridor", (0.0, 1.0, 0.5)),
        ("bottom rooms > top rooms > corridor", (0.5, 1.0, 0.25)),
        ("Check the top rooms. Next, the corridor. Last, the bottom rooms.", (1.0, 0.25, 0.5)),
        ("the top rooms first. the corridor next", (1.0, 0.0, 0.5)),
        ("the top rooms first, the bottom rooms second, the corridor third", (1.0, 0.5, 0.25)),
        ("search the corridor before checking the top rooms", (0.5, 0.0, 1.0)),
        # a place said to be less likely, alone: below everywhere else
        ("the corridor is less likely", (1.0, 1.0, 0.5)),
        # in a plain "or" list, a level said before the first place or after any is the list's
        ("the corridor maybe, or the top rooms", (1.0, 0.0, 1.0)),
        ("the top rooms or the bottom rooms probably", (1.0, 1.0, 0.0)),
        ("probably the corridor and the bottom rooms", (0.0, 1.0, 1.0)),
        ("it's either in the corridor or, more likely, in a bottom room", (0.0, 1.0, 0.5)),
        ("bottom rooms (most likely) or top rooms", (0.5, 1.0, 0.0)),
        ("It's probably in the top rooms. Or the corridor.", (1.0, 0.0, 0.5)),
        ("it may well be in the top rooms, but I'd bet on the bottom rooms", (0.5, 1.0, 0.0)),
        ("the top rooms, and don't forget the corridor", (1.0, 0.0, 1.0)),
        ("I forget where exactly, but probably the top rooms", (1.0, 0.0, 0.0)),
        # ... between two places that each say theirs, each its own
        ("bottom rooms more likely, top rooms less likely", (0.5, 1.0, 0.0)),
        # likelihood phrases
        ("it's more likely than not in the top rooms", (1.0, 0.0, 0.0)),
        ("there's a small chance it's in the top rooms", (0.5, 1.0, 1.0)),
        ("don't forget the corridor", (0.0, 0.0, 1.0)),
        ("I forget which room, but it's in the bottom rooms", (0.0, 1.0, 0.0)),
        ("it was in the corridor before; now it's probably in the top rooms", (1.0, 0.0, 0.5)),
        # "should not be" is no condition
        ("shouldn't be in the corridor, probably the rooms", (1.0, 1.0, 0.0)),
        # an alternative that only rules out moves out of the ranking
        ("the top rooms or not the corridor, then the bottom rooms", (1.0, 0.5, 0.0)),
        # a walk names no place; a place one goes to does
        ("go along the corridor, then into the bottom rooms", (0.0, 1.0, 0.0)),
        ("go to the corridor, then the top rooms", (0.5, 0.0, 1.0)),
        (
            "check the top rooms, then move on to the corridor then the bottom rooms",
            (1.0, 0.25, 0.5),
        ),
        # an alternative that names nothing here holds no rank
        ("the top rooms but not the upper rooms, then the bottom rooms", (0.0, 1.0, 0.0)),
        # "or" ranks alike
        ("the bottom rooms or the corridor", (0.0, 1.0, 1.0)),
        # lists that say their own order
        ("in order: the bottom rooms, the top rooms, the corridor", (0.5, 1.0, 0.25)),
        ("the bottom rooms and the top rooms, in that order", (0.5, 1.0, 0.0)),
        ("1) the bottom rooms 2) the top rooms", (0.5, 1.0, 0.0)),
        ("1. the corridor 2. the top rooms 3. the bottom rooms", (0.5, 0.25, 1.0)),
        ("first the bottom rooms, second the top rooms, third the corridor", (0.5, 1.0, 0.25)),
        ("firstly the bottom rooms, secondly the top rooms", (0.5, 1.0, 0.0)),
        ("My guess: bottom rooms. Second guess: the corridor.", (0.0, 1.0, 0.5)),
        ("first, the bottom rooms; second, the corridor", (0.0, 1.0, 0.5)),
        ("the top rooms, but check the bottom rooms first", (0.5, 1.0, 0.0)),
        ("the corridor second, the bottom rooms first", (0.0, 1.0, 0.5)),
        ("before checking the top rooms, look in the bottom rooms", (0.5, 1.0, 0.0)),
        ("after checking the corridor, look in the top rooms", (0.5, 0.0, 1.0)),
        ("the bottom rooms, with the top rooms as a backup", (0.5, 1.0, 0.0)),
        ("the corridor, with the top rooms as plan b", (0.5, 0.0, 1.0)),
        ("bottom rooms first. corridor after.", (0.0, 1.0, 0.5)),
        ("bottom rooms, else the corridor", (0.0, 1.0, 0.5)),
        ("I'm leaning towards the corridor, but the top rooms are possible too", (0.5, 0.0, 1.0)),
        # conditions: several places ruled out in turn, emptiness, and no place of their own
        (
            "if it's not in the bottom rooms, and not in the corridor, then the top rooms",
            (0.5, 1, 1),
        ),
        (
            "if it is not in the bottom rooms and not in the corridor, try the top rooms",
            (0.5, 1, 1),
        ),
        ("if the top rooms are empty, search the bottom rooms", (1.0, 0.5, 0.0)),
        ("if the corridor has nothing, try the top rooms", (0.5, 0.0, 1.0)),
        ("in case it's not in the bottom rooms, look in the corridor", (0.0, 1.0, 0.5)),
        ("look in the bottom rooms. if you can't find it there, check the top rooms", (0.5, 1, 0)),
        ("The laptop is probably in a bottom room. If it isn't, check the corridor.", (0, 1, 0.5)),
        ("the bottom rooms, but first the corridor", (0.0, 0.5, 1.0)),
        ("Before you search the bottom rooms, check the hallway", (0.0, 0.5, 1.0)),
        # ("first choice" is a likelihood, not a clause to move first)
        ("second choice would be the corridor, first choice the top rooms", (1.0, 0.0, 0.5)),
        ("the top rooms with the corridor as a last resort", (1.0, 0.0, 0.5)),
        ("in case the bottom rooms are empty, check the corridor", (0.0, 1.0, 0.5)),
        ("if there's nothing in the top rooms, the corridor", (1.0, 0.0, 0.5)),
        ("there's nothing in the top rooms", (0.0, 1.0, 1.0)),
        ("If the top rooms are empty and the corridor is empty, the bottom rooms", (1, 0.5, 1)),
        ("if the top rooms and the corridor turn out empty, check the bottom rooms", (1, 0.5, 1)),
        ("1 - the top rooms, 2 - the bottom rooms", (1.0, 0.5, 0.0)),
        ("1. the bottom rooms. 2. the top rooms.", (0.5, 1.0, 0.0)),
        ("in the following order: the corridor, the top rooms", (0.5, 0.0, 1.0)),
        ("in order of likelihood, the bottom rooms, the corridor", (0.0, 1.0, 0.5)),
        ("the bottom rooms, my second guess the corridor", (0.0, 1.0, 0.5)),
        ("the corridor, with the top rooms as a fallback", (0.5, 0.0, 1.0)),
        ("the corridor, with the top rooms as a second option", (0.5, 0.0, 1.0)),
        ("if it isn't in the bottom rooms nor in the corridor, try the top rooms", (0.5, 1, 1)),
        ("if there was nothing in the top rooms, the corridor", (1.0, 0.0, 0.5)),
        ("Continue with the bottom rooms, then the corridor", (0.0, 1.0, 0.5)),
        ("if it's not in the top rooms, check the bottom rooms first", (1.0, 0.5, 0.0)),
        # "it" / "them" after a word that places something by it: the place said before
        ("check the corridor, then the rooms off it", (0.5, 0.5, 1.0)),
        ("check the top rooms, then the corridor next to them", (1.0, 0.0, 0.5)),
    ],
)
def test_ranked_alternatives_weigh_less_in_turn(text: str, means: tuple[float, ...]) -> None:
    g = grounded(text)
    assert g.source == "text" and not g.warnings, g.warnings
    got = [mean_in(g.weights, *part) for part in (TOP_ROOMS, BOTTOM_ROOMS, CORRIDOR)]
    assert got == pytest.approx(means, abs=0.02), got
    likely = [r for r in g.regions if not r.excluded]
    assert [r.weight for r in likely] == sorted((r.weight for r in likely), reverse=True)


@pytest.mark.parametrize(
    "text",
    [
        PAPER,
        "deep in the corridor, probably in the bottom rooms",
        "It is in the corridor. Probably at the far end.",
        "the mug is most likely in the bottom rooms",
    ],
)
def test_a_likelihood_word_that_refines_one_place_ranks_nothing(text: str) -> None:
    groups, ranks = prior_grammar.parse_ranked_groups(text)
    assert len(groups) == 1 and ranks == [0]


@pytest.mark.parametrize(
    "text",
    [
        "if it is in the corridor, then the top rooms",  # no "not": no order, a condition
        "if it is not in the corridor,",  # a condition with no consequent
        "if it is not in the corridor, then",
    ],
)
def test_a_condition_that_names_no_order_is_rejected(text: str) -> None:
    g = grounded(text)
    assert g.source == "rejected" and "cannot ground 'if'" in g.warnings[0]


def test_a_hedged_depth_narrows_every_place_of_the_or_list_before_it() -> None:
    g = grounded("It's in the top rooms or the corridor. Maybe deep.")
    near_top, deep_top = (slice(17, 26), slice(2, 11)), (slice(17, 26), slice(62, 71))
    assert mean_in(g.weights, *deep_top) == 1.0 and mean_in(g.weights, *near_top) == 0.5
    assert mean_in(g.weights, slice(28, 32), slice(72, 80)) == 1.0  # the deep corridor
    assert mean_in(g.weights, slice(28, 32), slice(0, 10)) == 0.5
    assert mean_in(g.weights, *BOTTOM_ROOMS) == 0.0


@pytest.mark.parametrize(
    "text",
    ["it is probably in the bottom rooms and possibly deep", "the bottom rooms, maybe deep down"],
)
def test_a_hedged_depth_narrows_the_place_before_it_ranked_above(text: str) -> None:
    g = grounded(text)
    near_bottom, deep_bottom = (slice(34, 43), slice(2, 11)), (slice(34, 43), slice(62, 71))
    assert mean_in(g.weights, *deep_bottom) == 1.0
    assert mean_in(g.weights, *near_bottom) == 0.5  # the rest of the bottom rooms: next
    assert mean_in(g.weights, *TOP_ROOMS) == 0.0


def test_ones_after_a_refining_comma_narrows_the_place_before_it() -> None:
    g = grounded("the bottom rooms, the deep ones")
    assert [r.name for r in g.regions] == ["bottom rooms deep"]
    assert mean_in(g.weights, slice(34, 43), slice(62, 71)) == 1.0
    assert mean_in(g.weights, slice(34, 43), slice(2, 11)) == 0.0
    # a side of its own is another place
    assert mean_in(grounded("the bottom rooms, the top ones").weights, *TOP_ROOMS) == 1.0


@pytest.mark.parametrize(
    ("text", "near_weight", "deep_weight"),
    [
        ("go to the far end of the corridor, then check the rooms there", 0.0, 0.5),
        ("the corridor near the entrance, then the rooms there", 0.5, 0.0),
        ("deep in the corridor, maybe in a room there", 0.0, 0.5),
    ],
)
def test_there_is_the_place_said_before(text: str, near_weight: float, deep_weight: float) -> None:
    w = grounded(text).weights
    assert mean_in(w, slice(17, 26), slice(2, 11)) == pytest.approx(near_weight, abs=0.05)
    assert mean_in(w, slice(34, 43), slice(62, 71)) == pytest.approx(deep_weight, abs=0.05)


def test_it_after_near_is_the_place_said_before() -> None:
    g = grounded("start at the far end of the corridor, then the rooms near it")
    assert mean_in(g.weights, slice(17, 26), slice(2, 11)) == 0.0  # rooms near the entrance
    assert mean_in(g.weights, slice(34, 43), slice(62, 71)) == pytest.approx(0.5, abs=0.05)
    assert mean_in(g.weights, slice(28, 32), slice(72, 80)) == 1.0  # the corridor's far end
    # with no place before it, "it" is still nothing to be near
    assert grounded("the rooms near it").source == "rejected"


def test_start_before_a_depth_is_the_verb() -> None:
    g = grounded("Start deep in the corridor, then check the rooms off it")
    assert mean_in(g.weights, slice(28, 32), slice(0, 10)) == 0.0  # not the entrance
    assert mean_in(g.weights, slice(28, 32), slice(72, 80)) == 1.0
    assert mean_in(g.weights, slice(34, 43), slice(62, 71)) == pytest.approx(0.5, abs=0.05)


@pytest.mark.parametrize(
    ("text", "part", "first", "rest"),
    [
        # a refinement that closes with "first" narrows the place before it, ranked above
        ("the top rooms, the near ones first", TOP_ROOMS, slice(2, 11), slice(50, 70)),
        ("the bottom rooms, those near the end first", BOTTOM_ROOMS, slice(62, 71), slice(2, 40)),
        ("the corridor, the far end first", CORRIDOR, slice(72, 80), slice(0, 40)),
        # ... and so does an emphasis on a part of it
        ("the corridor, especially the end of it", CORRIDOR, slice(72, 80), slice(0, 40)),
        (
            "It's in the bottom rooms, mostly near the far end",
            BOTTOM_ROOMS,
            slice(62, 71),
            slice(2, 40),
        ),
    ],
)
def test_a_refinement_said_first_ranks_above_the_rest_of_its_place(
    text: str, part: tuple[slice, slice], first: slice, rest: slice
) -> None:
    g = grounded(text)
    assert g.source == "text" and not g.warnings, g.warnings
    assert mean_in(g.weights, part[0], first) == pytest.approx(1.0, abs=0.05)
    assert mean_in(g.weights, part[0], rest) == pytest.approx(0.5, abs=0.05)
    others = [p for p in (TOP_ROOMS, BOTTOM_ROOMS, CORRIDOR) if p is not part]
    assert all(mean_in(g.weights, *p) == 0.0 for p in others)


@pytest.mark.parametrize(
    ("text", "means"),
    [
        # the order rules must not fire on text that orders nothing (top, bottom, corridor)
        ("in order to find it, check the top rooms and the bottom rooms", (1.0, 1.0, 0.0)),
        ("check the top rooms, second room from the entrance", (None, 0.0, 0.0)),
        ("the robots are parked at the entrance; it's in the bottom rooms", (0.0, 1.0, 0.0)),
        ("Look in the top rooms. If you don't find it, start over.", (1.0, 0.0, 0.0)),
        ("It's in the top rooms, if I'm not mistaken, near the entrance", (None, 0.0, 0.0)),
        (
            "if it is not in the top rooms, check the corridor, and not the bottom rooms",
            (1, 0, 0.5),
        ),
    ],
)
def test_order_rules_leave_text_that_orders_nothing(text: str, means: tuple) -> None:
    g = grounded(text)
    assert g.source == "text"
    got = [mean_in(g.weights, *part) for part in (TOP_ROOMS, BOTTOM_ROOMS, CORRIDOR)]
    for want, have in zip(means, got, strict=True):
        if want is not None:
            assert have == pytest.approx(want, abs=0.02), got
    assert is_ranked(g.regions) == (0.5 in means)  # no order where none was said


def test_a_count_of_rooms_is_no_numbered_list() -> None:
    _, ranks = prior_grammar.parse_ranked_groups("1 top room and 2 bottom rooms")
    assert set(ranks) <= {0}
    # and digits the tokenizer cannot read as numbers are unknown words, not a crash
    for text in ("the top rooms \u00b2", "the top rooms \u2460", "1" * 5000 + ") the corridor"):
        assert grounded(text).source == "rejected"


def test_one_room_said_first_narrows_the_place_before_it() -> None:
    g = grounded("the top rooms, the nearest room first")
    assert mean_in(g.weights, slice(17, 26), slice(2, 11)) == 1.0
    assert mean_in(g.weights, slice(17, 26), slice(50, 70)) == pytest.approx(0.5, abs=0.05)
    assert mean_in(g.weights, *BOTTOM_ROOMS) == 0.0


@pytest.mark.parametrize(
    "text",
    [
        "the top rooms near the entrance and the bottom rooms at the far end",
        "the top rooms near the entrance, and the bottom rooms near the end",
    ],
)
def test_a_trailing_depth_is_not_shared_with_a_place_that_says_its_own(text: str) -> None:
    g = grounded(text)
    assert mean_in(g.weights, slice(17, 26), slice(2, 11)) == 1.0
    assert mean_in(g.weights, slice(17, 26), slice(62, 71)) == 0.0  # the far top rooms
    assert mean_in(g.weights, slice(34, 43), slice(62, 71)) == pytest.approx(1.0, abs=0.1)
    assert mean_in(g.weights, slice(34, 43), slice(2, 11)) == 0.0


@pytest.mark.parametrize(
    ("text", "means"),
    [
        # asides (greetings, what it looks like, times, who saw it) and corrections around
        # the places; warnings for the asides are fine (top rooms, bottom rooms, corridor)
        ("Bottom rooms first. Top rooms next. Thanks!", (0.5, 1.0, 0.0)),
        ("Priority list for today: bottom rooms first, then the top rooms", (0.5, 1.0, 0.0)),
        ("It's a small white box. Probably in the bottom rooms, maybe the corridor.", (0, 1, 0.5)),
        (
            "Ok here's the plan: the bottom rooms, then the corridor. "
            "Don't waste time on the top rooms.",
            (0.0, 1.0, 0.5),
        ),
        ("It's in the top rooms. Actually, no, sorry, I meant the bottom rooms.", (0, 1, 0)),
        ("I said the corridor earlier but I was wrong, it's in the top rooms", (1, 0, 0)),
        ("Tom's scarf was most likely left in the bottom rooms", (0.0, 1.0, 0.0)),
        ("it was last seen at 14:32 in the bottom rooms", (0.0, 1.0, 0.0)),
        ("at about 7am someone saw it in the top rooms", (1.0, 0.0, 0.0)),
        ("we already looked in the corridor this morning; it's in the bottom rooms", (0, 1, 0)),
        ("Nothing in the corridor (checked at 8am). Try the top rooms.", (1.0, 0.0, 0.0)),
        (
            "Avoid the top rooms, there is a chemical spill there. "
            "The sample case is probably in the corridor or in the bottom rooms.",
            (0.0, 1.0, 1.0),
        ),
        ("priority one: the bottom rooms; priority two: the corridor", (0.0, 1.0, 0.5)),
        ("high probability: bottom rooms. low probability: corridor.", (0.0, 1.0, 0.5)),
        ("option 1: the top rooms. option 2: the corridor", (1.0, 0.0, 0.5)),
        ("(a) the bottom rooms, (b) the top rooms", (0.5, 1.0, 0.0)),
        ("don't go into the top rooms, it's in the bottom rooms", (0.0, 1.0, 0.0)),
        ("the corridor has not been checked", (0.0, 0.0, 1.0)),
        ("Skip the corridor, it was searched an hour ago. Try the top rooms.", (1, 0, 0)),
        # a bracketed aside's "not" negates nothing around it
        ("The magnet collection (don't ask) is in the bottom rooms.", (0.0, 1.0, 0.0)),
        # a subject ended by its verb: one verb, two verbs, a depth right after the verb
        ("I dropped my keys in the top rooms", (1.0, 0.0, 0.0)),
        ("Our janitor found a phone earlier and put it in the bottom rooms", (0.0, 1.0, 0.0)),
        ("the cart rolled into the corridor last time", (0.0, 0.0, 1.0)),
        # "!" and "?" end a sentence: the two places are two sentences, not one place
        ("Is it in the top rooms? No idea. The bottom rooms are likelier", (0.5, 1.0, 0.0)),
    ],
)
def test_a_narrative_prior_keeps_its_places(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


@pytest.mark.parametrize(
    ("text", "means"),
    [
        # a verb or a new subject after "and" / a comma ends what a ruling-out before it lists
        ("skip the corridor and check the top rooms", (1.0, 0.0, 0.0)),
        ("skip the corridor, check the top rooms and the bottom rooms", (1.0, 1.0, 0.0)),
        ("avoid the corridor and it is in the top rooms", (1.0, 0.0, 0.0)),
        ("we checked the corridor and it is in the top rooms", (1.0, 0.0, 0.0)),
        # ... and an "and" list that a "searched" before or after it names is searched whole
        ("we checked the corridor and the top rooms", (0.0, 1.0, 0.0)),
        ("The corridor and the top rooms have been searched, it is in the bottom rooms", (0, 1, 0)),
        ("the corridor and the top rooms are empty", (0.0, 1.0, 0.0)),
        ("the top rooms and the corridor were searched already. try the bottom rooms", (0, 1, 0)),
        ("the corridor and the top rooms are unlikely", (0.0, 1.0, 0.0)),
        # ... but not a place with its own clause before the "and"
        ("it is in the bottom rooms and the top rooms are empty", (0.0, 1.0, 0.0)),
        # "so are", "too", "same for": said of the next place as well
        ("The corridor is clear and so are the top rooms. Check the bottom rooms.", (0, 1, 0)),
        ("the corridor has been checked, and the top rooms too. check the bottom rooms", (0, 1, 0)),
        ("the corridor is empty, same for the top rooms", (0.0, 1.0, 0.0)),
        ("the bottom rooms are likely and so is the corridor", (0.0, 1.0, 1.0)),
        # a status list: "checked:" rules out what it lists, "left:" is what remains
        ("checked: corridor and top rooms. left: bottom rooms", (0.0, 1.0, 0.0)),
        ("Searched: the corridor, the top rooms. Remaining: the bottom rooms", (0.0, 1.0, 0.0)),
    ],
)
def test_what_a_ruling_out_or_searched_is_said_of(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


@pytest.mark.parametrize(
    ("text", "means"),
    [
        # corrections: "or rather", "I mean", and "wrong about X" (X only, not what came before)
        ("The top rooms, or rather the bottom rooms", (0.0, 1.0, 0.0)),
        ("The corridor, I was wrong earlier about the top rooms.", (0.0, 0.0, 1.0)),
        ("we've already been through the top rooms, so bottom ones", (0.0, 1.0, 0.0)),
        # "less likely" is below the one before it, however likely that one says it is
        ("could be in the top rooms, less likely the bottom ones", (1.0, 0.5, 0.0)),
        ("maybe the top rooms, less likely the bottom rooms", (1.0, 0.5, 0.0)),
        # a question answered "No." is ruled out ("No idea." is no answer)
        ("Is it in the top rooms? No. Bottom rooms then.", (0.0, 1.0, 0.0)),
        # the verb "left" and a spaced dash after words that name no place
        ("Sarah left her laptop bag in the top rooms", (1.0, 0.0, 0.0)),
        ("Dr. Chen's sample case - definitely in the bottom rooms", (0.0, 1.0, 0.0)),
    ],
)
def test_corrections_and_asides_around_the_places(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


@pytest.mark.parametrize(
    "text",
    [
        "the top rooms, but only the ones near the far end",
        "the top rooms but the ones near the far end",
    ],
)
def test_a_but_that_narrows_the_place_before_it_is_a_comma(text: str) -> None:
    g = grounded(text)
    assert mean_in(g.weights, slice(17, 26), slice(62, 70)) == 1.0
    assert mean_in(g.weights, slice(17, 26), slice(2, 40)) == 0.0
    assert mean_in(g.weights, *BOTTOM_ROOMS) == 0.0


def test_start_with_a_part_of_the_place_before_it_ranks_that_part_first() -> None:
    g = grounded("Please search the bottom rooms. Start with the ones closest to the entrance.")
    assert mean_in(g.weights, slice(34, 43), slice(2, 11)) == 1.0
    assert mean_in(g.weights, slice(34, 43), slice(62, 70)) == pytest.approx(0.5)
    assert mean_in(g.weights, *TOP_ROOMS) == 0.0


@pytest.mark.parametrize(
    "text",
    [
        "the corridor and the top rooms are clear",
        "the red mug is on the south side of the dead ends",
        "my keys are in the bottom rooms",
        "unless it is in the hall, definitely the bottom rooms",
    ],
)
def test_a_leading_please_changes_nothing(text: str) -> None:
    # (and so does a typo in a word that says nothing, with a note of how it was read)
    g = grounded(text.replace(" in ", " probly in ") + " pls")
    assert g.source == "text" and any("as 'please'" in w for w in g.warnings), g.warnings
    plain, polite = grounded(text), grounded("Please, " + text)  # (a fuzzer found these)
    assert np.array_equal(plain.weights, polite.weights)
    assert plain.source == polite.source == "text"


@pytest.mark.parametrize("text", ["or if not 1) and move on to", "and move to ; ? -- the far end"])
def test_a_clause_break_at_a_sentence_start_does_not_crash(text: str) -> None:
    assert ground_prior(text, GT, STARTS).weights.shape == (H, W)  # (a fuzzer found these)


@pytest.mark.parametrize(
    ("text", "read"),
    [
        ("the objcet is probly in the top rooms", "'objcet' as 'object', 'probly' as 'probably'"),
        ("defintely the corridor, somwhere deep", "'defintely' as 'definitely'"),
        ("I beleive its in the bottom rooms", "'beleive' as 'believe'"),
        ("dont check the corridor, check the top rooms", "'dont' as 'do not'"),
    ],
)
def test_a_typo_in_a_word_that_names_no_place_is_read_and_said(text: str, read: str) -> None:
    g = grounded(text)
    assert g.source == "text", g.warnings
    assert any(read in w for w in g.warnings), g.warnings


@pytest.mark.parametrize(
    ("text", "read", "means"),
    [
        ("the bottm rooms", "'bottm' as 'bottom'", (0.0, 1.0, 0.0)),
        ("its definitely not in the coridor", "'coridor' as 'corridor'", (1.0, 1.0, 0.0)),
        ("in the corridor and the offfices", "'offfices' as 'offices'", (1.0, 1.0, 1.0)),
        ("its in the midle of the botom rooms", "'midle' as 'middle', 'botom' as", None),
    ],
)
def test_a_typo_in_a_long_place_noun_is_read_and_said(text: str, read: str, means) -> None:
    g = grounded(text)
    assert g.source == "text" and any(read in w for w in g.warnings), g.warnings
    if means is not None:
        assert_part_means(text, means)


@pytest.mark.parametrize(
    "text",
    [
        "in the spill room",  # five letters: too often a real word ("spill" is no "still")
        "the romms at the top",  # a place word of five letters is never guessed
        "the riddle rooms",  # an English word is no typo ("riddle" is no "middle")
        "the officer rooms",
    ],
)
def test_a_typo_in_a_short_word_or_an_english_word_is_not_guessed(text: str) -> None:
    assert grounded(text).source == "rejected"


def test_dont_without_its_apostrophe_still_rules_out() -> None:
    g = grounded("dont check the corridor, check the top rooms")
    assert mean_in(g.weights, *CORRIDOR) == 0.0 and mean_in(g.weights, *TOP_ROOMS) == 1.0


@pytest.mark.parametrize(
    ("text", "means"),
    [
        ("It's likelier in the top rooms than in the bottom rooms.", (1.0, 0.5, 0.0)),
        ("it is less likely in the top rooms than in the bottom rooms", (0.5, 1.0, 0.0)),
        ("the corridor or the top rooms, both equally likely", (1.0, 0.0, 1.0)),
        ("the thing is in the corridor or in a south room, 50/50", (0.0, 1.0, 1.0)),
        ("the bottom rooms are locked, so it must be in a top room or the corridor", (1, 0, 1)),
        ("the mug is locked in a top room", (1.0, 0.0, 0.0)),
        ("the bottom rooms, and the top rooms are out of the question", (0.0, 1.0, 0.0)),
        ("Top rooms (the ones nearest the lobby) are my first guess", (0.34, 0.0, 0.0)),
    ],
)
def test_comparatives_and_words_that_say_how_likely(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


@pytest.mark.parametrize(
    "text",
    [
        "the rooms at the end of the corridor, north or south",
        "the far rooms, either north or south",
    ],
)
def test_sides_after_a_place_are_each_a_side_of_it(text: str) -> None:
    g = grounded(text)
    for rows in (slice(17, 26), slice(34, 43)):
        assert mean_in(g.weights, rows, slice(62, 70)) == 1.0
        assert mean_in(g.weights, rows, slice(2, 20)) == 0.0


@pytest.mark.parametrize(
    ("text", "means"),
    [
        # "so far" is until now, not the far end; "my top guess" is no side
        ("Nobody has found anything in the top rooms so far.", (0.0, 1.0, 1.0)),
        ("Searched so far: corridor, north offices.", (0.0, 1.0, 0.0)),
        ("the bottom rooms are my top guess, then the corridor", (0.0, 1.0, 0.5)),
        # "probably not" rules out (it does not rank the "not" above the rest)
        ("Definitely not the hall. Probably not the top rooms either.", (0.0, 1.0, 0.0)),
        # "nothing is stored in X", and who searched before a "searched" that lists places
        ("nothing is stored in the corridor, so look in the top rooms", (1.0, 0.0, 0.0)),
        ("Priya already looked through the bottom rooms and the hallway.", (1.0, 0.0, 0.0)),
    ],
)
def test_searched_wordings_from_a_held_out_audit(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


@pytest.mark.parametrize(
    ("text", "means"),
    [
        # lists' own headings, closing ranks, orders said as "when you're done with"
        ("Plan A: the north offices. Plan B: the hallway.", (1.0, 0.0, 0.5)),
        ("Order of search: corridor, bottom rooms, top rooms.", (0.25, 0.5, 1.0)),
        ("If I had to bet: the north rooms. Outside chance: the hall.", (1.0, 0.0, 0.5)),
        ("Search the lower offices, and if time allows the upper offices", (0.5, 1.0, 0.0)),
        ("Start in the north offices; the south offices come second.", (1.0, 0.5, 0.0)),
        ("When you're done with the top rooms, do the bottom rooms.", (1.0, 0.5, 0.0)),
        ("The bottom rooms are a better bet than the top rooms.", (0.5, 1.0, 0.0)),
        # corrections, answers, "no way", "done"
        ("north rooms, my mistake, south rooms", (0.0, 1.0, 0.0)),
        ("Is it in the corridor? No. The top rooms? Also no. So bottom rooms.", (0, 1, 0)),
        ("Theres no way its in the corridor, check the rooms", (1.0, 1.0, 0.0)),
        ("Top rooms: done. Corridor: done.", (0.0, 1.0, 0.0)),
        ("Why not check the upper offices?", (1.0, 0.0, 0.0)),
    ],
)
def test_rankings_and_rulings_from_a_held_out_audit(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


@pytest.mark.parametrize(
    ("text", "means"),
    [
        ("The north offices can be excluded.", (0.0, 1.0, 1.0)),  # (no typo of "exclude")
        ("Robots, stay out of the south rooms and search the north ones.", (1.0, 0.0, 0.0)),
        ("Should nothing turn up in the north offices, the south offices are next.", (1, 0.5, 0)),
        ("Priority: the top rooms. Secondary: the rest of the rooms.", (1.0, 0.5, 0.0)),
        ("Top rooms? Bottom rooms? I'd go with bottom.", (0.5, 1.0, 0.0)),
        ("near the entrance, in the corridor or the rooms", (0.35, 0.35, 0.33)),
    ],
)
def test_wordings_from_an_eighth_audit(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


@pytest.mark.parametrize(
    ("text", "means"),
    [
        ("If the bottom rooms are clear, move to the top rooms.", (0.5, 1.0, 0.0)),
        ("Go for the bottom rooms first and leave the top rooms for last.", (0.5, 1.0, 0.0)),
        ("Best guess: the north offices. Fallback: the corridor.", (1.0, 0.0, 0.5)),
        ("the top row of rooms", (1.0, 0.0, 0.0)),
    ],
)
def test_orders_and_rows_from_an_eighth_audit(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


@pytest.mark.parametrize(
    ("text", "means"),
    [
        # reports, instructions and an experiment's config around the place
        ("So the guy at reception said it's in one of the offices below the corridor.", (0, 1, 0)),
        ("Focus your search on the lower rooms.", (0.0, 1.0, 0.0)),
        ("Might be worth looking in the top rooms", (1.0, 0.0, 0.0)),
        ("Make sure to check the corridor", (0.0, 0.0, 1.0)),
        ("prior = top rooms", (1.0, 0.0, 0.0)),
        ("For the baseline, use a prior over the whole corridor.", (0.0, 0.0, 1.0)),
        ("Per Dr. Okafor's notes, the sample was stored in a south office.", (0.0, 1.0, 0.0)),
        ("um it's uh in the bottom rooms yeah", (0.0, 1.0, 0.0)),
        ("I'm fairly confident it's in the bottom rooms", (0.0, 1.0, 0.0)),
        # searched, or not there
        ("The south rooms are out.", (1.0, 0.0, 1.0)),
        ("Sam did the south offices this morning.", (1.0, 0.0, 1.0)),
        ("Clear the corridor, then the top rooms.", (0.5, 0.0, 1.0)),
        ("the top rooms are out of the question", (0.0, 1.0, 1.0)),
        ("The bottom rooms seem more promising than the corridor.", (0.0, 1.0, 0.5)),
    ],
)
def test_reports_and_instructions_around_the_place(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


def test_a_deep_corridor_is_a_place_of_its_own_unlike_deep_in_the_corridor() -> None:
    listed = grounded("Possible spots: deep corridor, deep bottom rooms.")
    assert mean_in(listed.weights, slice(28, 32), slice(62, 80)) == 1.0
    assert mean_in(listed.weights, slice(34, 43), slice(62, 70)) == 1.0
    paper = grounded(PAPER)  # "deep in the corridor and within the bottom rooms": the rooms
    assert mean_in(paper.weights, slice(28, 32), slice(62, 80)) == 0.0


@pytest.mark.parametrize(
    ("text", "means"),
    [
        ("the bottom rooms, she is usually right", (0.0, 1.0, 0.0)),  # no east side
        ("top rooms: yes. bottom rooms: no. corridor: maybe.", (1.0, 0.0, 0.5)),
        ("Please, when done with the top rooms, do the bottom rooms.", (1.0, 0.5, 0.0)),
        ("Ok, so, please, clear the corridor, then the top rooms", (0.5, 0.0, 1.0)),
        ("  Clear the corridor, then the top rooms", (0.5, 0.0, 1.0)),
        ("my money's on the corridor", (0.0, 0.0, 1.0)),
        ("The drone landed in the corridor, quite far from the start.", (0.0, 0.0, 0.69)),
        ("I'd prioritise the corridor over the top rooms.", (0.5, 0.0, 1.0)),
        ("prefer the bottom rooms over the top rooms", (0.5, 1.0, 0.0)),
        ("the rooms over the corridor", (1.0, 0.0, 0.0)),  # no such verb: above it
        ("north rooms, sorry, south rooms", (0.0, 1.0, 0.0)),
        ("put most weight on the south rooms and a bit on the corridor", (0.0, 1.0, 0.5)),
        ("not the corridor; rooms only, preferably the top ones", (1.0, 0.5, 0.0)),
    ],
)
def test_wordings_from_a_ninth_audit(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


def test_make_that_corrects_and_a_leading_depth_is_every_alternatives() -> None:
    g = grounded("Bottom rooms near the entrance. Actually, make that near the far end.")
    assert mean_in(g.weights, slice(34, 43), slice(62, 70)) == 1.0
    assert mean_in(g.weights, slice(34, 43), slice(2, 11)) == 0.0
    g = grounded("At the far end, either in the corridor or in a bottom room.")
    assert mean_in(g.weights, slice(34, 43), slice(2, 11)) == 0.0
    assert mean_in(g.weights, slice(34, 43), slice(62, 70)) == 1.0


def test_a_fraction_of_the_way_down_is_a_side_of_the_middle() -> None:
    g = grounded("Last known position: corridor, about two thirds of the way down.")
    assert g.warnings == []
    assert mean_in(g.weights, slice(28, 32), slice(0, 30)) == 0.0
    assert mean_in(g.weights, slice(28, 32), slice(60, 80)) == 1.0


def test_a_sentence_of_ones_narrows_the_place_before_it() -> None:
    g = grounded("Bottom rooms. The far ones.")
    assert mean_in(g.weights, slice(34, 43), slice(62, 70)) == 1.0
    assert mean_in(g.weights, slice(34, 43), slice(2, 11)) == 0.0
    # ... and "the rest of them" after a ruling-out is not read (said in a warning)
    g = grounded("not the rooms near the entrance, the rest of them")
    assert any("rest" in w for w in g.warnings), g.warnings


def test_a_later_bare_depth_is_the_depth_of_the_place_before_it() -> None:
    g = grounded("Start with the bottom rooms near the entrance and then work your way deeper.")
    assert mean_in(g.weights, slice(34, 43), slice(2, 11)) == 1.0
    assert mean_in(g.weights, slice(34, 43), slice(62, 70)) == pytest.approx(0.5)
    assert mean_in(g.weights, *TOP_ROOMS) == 0.0
    # ... and verbs said of robots stay verbs of no subject ("parked at the entrance")
    g = grounded("the robots are parked at the entrance; it's in the bottom rooms")
    assert mean_in(g.weights, slice(34, 43), slice(62, 70)) == 1.0


@pytest.mark.parametrize(
    ("text", "searched"),
    [
        ("I went through the rooms at the far end already", True),
        ("the dog went through the corridor into the top rooms", False),
    ],
)
def test_went_through_is_searched_only_when_said_of_a_searcher(text: str, searched: bool) -> None:
    assert any(r.excluded for r in grounded(text).regions) == searched


@pytest.mark.parametrize(
    "text",
    [
        "In the corridor, likely toward the entrance.",
        "Top rooms, especially those close to the entrance.",
        "the top rooms, perhaps the ones near the entrance",
    ],
)
def test_a_hedged_locator_narrows_ranked_above_the_rest(text: str) -> None:
    g = grounded(text)
    near, far = slice(0, 12), slice(62, 80)
    rows = slice(28, 32) if "corridor" in text else slice(17, 26)
    assert mean_in(g.weights, rows, near) == pytest.approx(1.0)
    assert mean_in(g.weights, rows, far) == pytest.approx(0.5)


def test_near_before_a_side_and_a_type_opening_a_place_is_the_near_ones() -> None:
    g = grounded("Deep top rooms or near bottom rooms.")
    assert mean_in(g.weights, slice(34, 43), slice(2, 11)) == 1.0
    assert mean_in(g.weights, slice(34, 43), slice(62, 70)) == 0.0
    # ... an ellipsis is a comma, and a condition opened by "should" reads its emptiness
    g = grounded("top rooms... the ones near the middle... I think")
    assert mean_in(g.weights, slice(17, 26), slice(2, 11)) == 0.0
    g = grounded("Should the north rooms turn out empty, look deep in the corridor.")
    assert mean_in(g.weights, *TOP_ROOMS) == 1.0


def test_likely_after_a_comma_hedges_the_ones_it_narrows_to() -> None:
    g = grounded("south offices, likely the ones near the entrance")
    assert mean_in(g.weights, slice(34, 43), slice(2, 11)) == 1.0
    assert mean_in(g.weights, slice(34, 43), slice(62, 70)) == pytest.approx(0.5)


def test_swept_by_a_team_is_searched_not_near_it() -> None:
    g = grounded("The corridor was swept by two robots, check the rooms")
    assert g.warnings == []
    assert [r.name for r in g.regions if r.excluded] == ["corridor"]


def test_a_correction_that_names_no_region_keeps_the_side_said_before_it() -> None:
    g = grounded("bottom rooms near the entrance, sorry, I mean near the far end")
    assert mean_in(g.weights, *TOP_ROOMS) == mean_in(g.weights, *CORRIDOR) == 0.0
    assert mean_in(g.weights, slice(34, 43), slice(62, 70)) == 1.0
    assert mean_in(g.weights, slice(34, 43), slice(2, 20)) == 0.0


def test_a_likelihood_after_a_comma_narrows_the_place_before_it_ranked_above_the_rest() -> None:
    g = grounded("in one of the bottom rooms, probably near the far end")
    assert mean_in(g.weights, slice(34, 43), slice(62, 70)) == 1.0
    assert mean_in(g.weights, slice(34, 43), slice(2, 11)) == pytest.approx(0.5)
    assert mean_in(g.weights, *TOP_ROOMS) == 0.0
    # ... but a place that names its own type stays one place (the paper's wording)
    g = grounded("deep in the corridor, probably in the bottom rooms")
    assert mean_in(g.weights, slice(34, 43), slice(2, 11)) == 0.0


def test_a_rule_out_and_an_aside_before_a_hedged_list_qualify_it_once() -> None:
    g = grounded("Avoid the top rooms. Odd. It is probably in the corridor or in the bottom rooms.")
    assert g.warnings == ["cannot ground 'odd'; that part is ignored"]
    got = [mean_in(g.weights, *part) for part in (TOP_ROOMS, BOTTOM_ROOMS, CORRIDOR)]
    assert got == pytest.approx((0.0, 1.0, 1.0), abs=0.02), got


def test_a_depth_right_after_a_verb_opens_the_place() -> None:
    g = grounded("Last time it turned up deep in the corridor")
    assert g.source == "text", g.warnings
    assert mean_in(g.weights, slice(28, 32), slice(72, 80)) == 1.0
    assert mean_in(g.weights, slice(28, 32), slice(0, 20)) == 0.0


def test_a_corridor_locator_after_a_refining_depth_still_says_which_stretch() -> None:
    g = grounded("It's in the corridor, toward the far end, next to the rooms on the south side.")
    assert mean_in(g.weights, *TOP_ROOMS) == mean_in(g.weights, *BOTTOM_ROOMS) == 0.0
    assert mean_in(g.weights, slice(28, 32), slice(72, 80)) == 1.0
    assert mean_in(g.weights, slice(28, 32), slice(0, 40)) == 0.0


def test_an_aside_in_a_ranked_prior_is_dropped_with_a_warning() -> None:
    g = grounded("Bottom rooms first. Top rooms next. Good luck!")
    assert g.warnings == ["cannot ground 'good, luck'; that part is ignored"]
    # ("Thanks!", "Hey," are words that say nothing, as "please")
    assert grounded("Hey, bottom rooms first. Top rooms next. Thanks!").warnings == []
    # ... but an alternative that is only an unknown place still rejects the prior
    assert grounded("the top rooms or the kitchen").source == "rejected"


def test_too_far_is_no_depth() -> None:
    # "too" is skipped only where it says nothing ("not too far", "possible too")
    g = grounded("the top rooms are too far away, so it's in the bottom rooms")
    assert mean_in(g.weights, *TOP_ROOMS) == 0.0 and mean_in(g.weights, *BOTTOM_ROOMS) == 1.0
    assert any("too" in w for w in g.warnings)


def test_the_end_of_them_narrows_the_place_before() -> None:
    # no place type before "them": nothing to resolve, "the end" refines the top rooms
    g = grounded("the top rooms, the end of them")
    assert mean_in(g.weights, slice(17, 26), slice(62, 71)) == 1.0
    assert mean_in(g.weights, slice(17, 26), slice(2, 11)) == 0.0


def test_a_bare_end_after_a_corridor_end_is_the_corridor_s() -> None:
    g = grounded("the far end of the corridor first, then the near end")
    assert mean_in(g.weights, *TOP_ROOMS) == mean_in(g.weights, *BOTTOM_ROOMS) == 0.0
    assert mean_in(g.weights, slice(28, 32), slice(0, 10)) == pytest.approx(0.5, abs=0.05)
    assert mean_in(g.weights, slice(28, 32), slice(72, 80)) == 1.0


@pytest.mark.parametrize(
    ("text", "part"),
    [
        ("the dog ran into one of the rooms below the corridor", BOTTOM_ROOMS),
        ("I left my keys in one of the upper rooms", TOP_ROOMS),
        ("the cat is hiding in a bottom room", BOTTOM_ROOMS),
    ],
)
def test_a_subject_that_a_verb_ends_is_skipped(text: str, part: tuple[slice, slice]) -> None:
    g = grounded(text)
    assert g.source == "text" and not g.warnings, g.warnings
    assert mean_in(g.weights, *part) == 1.0
    assert mean_in(g.weights, *CORRIDOR) == 0.0


def test_not_too_far_is_not_far() -> None:
    a, b = grounded("not too far from the entrance"), grounded("not far from the entrance")
    assert a.source == "text" and np.array_equal(a.weights, b.weights)


def test_the_far_bottom_rooms_are_the_deep_ones() -> None:
    g = grounded("first try the near bottom rooms, then the far bottom rooms")
    assert mean_in(g.weights, slice(34, 43), slice(2, 11)) == 1.0  # near: first
    assert mean_in(g.weights, slice(34, 43), slice(62, 71)) == 0.5  # far: next
    assert mean_in(g.weights, slice(34, 43), slice(38, 47)) < 0.3  # the middle: neither
    assert mean_in(g.weights, *TOP_ROOMS) == 0.0


def test_a_condition_stops_at_its_sentence() -> None:
    # "if it is not." names no place: the next sentence's places rank alike
    g = grounded("if it is not. the corridor, the top rooms")
    assert mean_in(g.weights, *TOP_ROOMS) == mean_in(g.weights, *CORRIDOR) == 1.0


def test_a_refining_comma_stays_one_place_before_a_hedged_alternative() -> None:
    g = grounded("in the corridor, near the bottom rooms; possibly the top rooms")
    assert [(r.name, r.weight) for r in g.regions] == [
        ("corridor beside bottom rooms", 1.0),
        ("top rooms", 0.5),
    ]


def test_a_ranked_text_region_keeps_its_places_scaled_by_the_entry_weight() -> None:
    g = ground_prior(
        [{"name": "r", "text": "the bottom rooms, then the top rooms", "weight": 0.8}], GT, STARTS
    )
    assert [r.name for r in g.regions] == ["r: bottom rooms", "r: top rooms"]
    assert [r.weight for r in g.regions] == pytest.approx([0.8, 0.4])
    assert mean_in(g.weights, *TOP_ROOMS) == pytest.approx(0.4)
    assert "the highest weight before the lower ones" in g.guidance_text
    # one rank: one region, as before
    plain = ground_prior([{"name": "r", "text": "the bottom rooms"}], GT, STARTS)
    assert [r.name for r in plain.regions] == ["r"]


def test_a_ranked_prior_says_so_in_the_guidance_text() -> None:
    g = grounded("the bottom rooms, then the top rooms")
    assert [(r.name, r.weight) for r in g.regions] == [("bottom rooms", 1.0), ("top rooms", 0.5)]
    assert "(weight up to 0.50)" in g.guidance_text
    assert "the highest weight before the lower ones" in g.guidance_text
    assert "highest weight" not in grounded("the bottom rooms or the top rooms").guidance_text


def test_dead_ends_come_from_the_known_map():
    g = grounded("the object is in a dead end")
    w = g.weights
    assert mean_in(w, slice(34, 43), slice(2, 11)) == 1.0  # single-door room
    assert mean_in(w, slice(17, 26), slice(2, 11)) == 0.0  # joined to its neighbour: two exits
    assert mean_in(w, slice(*CORR), slice(0, 80)) == 0.0


def test_dead_ends_on_an_unknown_map_are_only_possible():
    grid = np.full((H, W), UNKNOWN, np.int8)
    grid[27:32, 0:8] = FREE
    g = grounded("dead ends", grid)
    assert g.source == "text" and float(g.weights.max()) == pytest.approx(0.5)
    assert mean_in(g.weights, slice(*CORR), slice(0, 80)) == 0.0


@pytest.mark.parametrize(
    "text",
    [
        "the object is red",
        "somewhere",
        "near the kitchen",
        "north of the elevator",
        "on the third floor",
        "in the top rooms or near the kitchen",
        "in the corridor and not in the corridor",
        "not",
        "the top rooms and away from the top rooms",
        "xyzzy plugh",
        "the second room on the left",
        "the cup is in the kitchen",
        "the first room on the left",
        "on the robots' left",
    ],
)
def test_not_understood_gives_warning_and_uniform(text):
    g = grounded(text)
    assert g.source == "rejected"
    assert g.warnings and any(repr(text) in m or "not understood" in m for m in g.warnings)
    assert (g.weights == 1.0).all() and not g.informative and g.guidance_text == ""


def test_unknown_conjunct_is_dropped_with_a_warning():
    g = grounded("in the bottom rooms and next to the vending machine")
    assert g.source == "text" and g.warnings
    assert "vending" in g.warnings[0]
    assert mean_in(g.weights, slice(34, 43), slice(2, 70)) > 0.9


@pytest.mark.parametrize("prior", [None, "", "   "])
def test_no_prior_is_uniform_without_warning(prior):
    g = ground_prior(prior, GT, STARTS)
    assert g.source == "none" and not g.warnings and (g.weights == 1).all()


def test_starts_in_the_middle_make_both_ends_deep():
    g = ground_prior("deep in the corridor", GT, [(29, 40), (31, 40)])
    assert mean_in(g.weights, slice(28, 32), slice(0, 8)) == 1.0
    assert mean_in(g.weights, slice(28, 32), slice(72, 80)) == 1.0
    assert mean_in(g.weights, slice(28, 32), slice(36, 44)) == 0.0


def test_vertical_corridor_is_found_on_the_transposed_map():
    g = ground_prior(PAPER.replace("bottom", "right"), GT.T.copy(), [(2, 29), (2, 31)])
    assert g.layout is not None and g.layout.axis == "vertical" and g.layout.band == CORR
    assert mean_in(g.weights, slice(62, 71), slice(34, 43)) == 1.0
    assert mean_in(g.weights, slice(62, 71), slice(17, 26)) == 0.0


def test_corridor_hint_overrides_inference():
    g = ground_prior("in the corridor", GT, STARTS, corridor_hint=(10, 12))
    assert g.layout is not None and g.layout.source == "hint"
    assert mean_in(g.weights, slice(10, 12), slice(0, 80)) == 1.0
    with pytest.raises(ValueError, match="corridor_hint"):
        ground_prior("in the corridor", GT, STARTS, corridor_hint=(12, 10))


def test_structured_boxes_polygons_and_text_combine_by_max():
    regions = [
        {"box": [0, 0, 10, 10], "weight": 0.5, "name": "a"},
        {"polygon": [[50, 50], [50, 70], [59, 70]], "weight": 1.0},
        {"text": "near the entrance", "weight": 0.25},
    ]
    g = ground_prior(regions, GT, STARTS)
    assert g.source == "structured" and not g.warnings
    assert g.weights[5, 5] == pytest.approx(0.5)
    assert g.weights[51, 65] == pytest.approx(1.0)
    assert g.weights[30, 2] == pytest.approx(0.25)
    assert g.weights[30, 40] == 0.0
    assert next(r.name for r in g.regions) == "a" and g.regions[0].box == (0, 0, 10, 10)


@pytest.mark.parametrize(
    "regions",
    [
        [{"box": [100, 100, 120, 120]}],
        [{"weight": 0.5}],
        [{"box": [0, 0, 5, 5], "weight": 3}],
        [{"polygon": [[0, 0], [1, 1]]}],
        ["not a dict"],
        [{"text": "the kitchen"}],
    ],
)
def test_bad_structured_regions_warn_and_fall_back_to_uniform(regions):
    g = ground_prior(regions, GT, STARTS)
    assert g.source == "rejected" and g.warnings and (g.weights == 1).all()


def test_heat_map_is_resized_and_normalised():
    heat = np.zeros((30, 40), np.uint8)
    heat[20:30, 30:40] = 255
    g = ground_prior(heat, GT, STARTS)
    assert g.source == "heatmap" and g.weights.shape == (H, W)
    assert g.weights[55, 75] == pytest.approx(1.0) and g.weights[5, 5] == 0.0
    rgb = np.stack([np.ones((H, W))] * 3, axis=2)
    assert ground_prior(rgb, GT, STARTS).weights.max() == pytest.approx(1.0)


@pytest.mark.parametrize(
    "heat", [np.zeros((H, W)), np.full((H, W), np.nan), np.zeros(5), np.ones((2, H, W))]
)
def test_bad_heat_maps_are_rejected(heat):
    g = ground_prior(heat, GT, STARTS)
    assert g.source == "rejected" and g.warnings and (g.weights == 1).all()
    if heat.ndim == 3:  # channels first: said so, not read as a 2 x H map
        assert g.warnings == [
            "a heat-map prior must be a 2-D array, or (h, w, c) with 1 to 4 channels last (an "
            f"image), got shape {heat.shape}"
        ]


def test_task_prior_uses_regions_and_text():
    task = TaskSpec(
        kind="search", prior="near the entrance", prior_regions=({"box": [0, 70, 5, 80]},)
    )
    g = ground_task_prior(task, GT, STARTS)
    assert g.weights[2, 75] == 1.0 and g.weights[30, 2] == 1.0 and g.weights[30, 50] == 0.0
    g2 = ground_task_prior(TaskSpec(kind="search", prior=PAPER), GT, STARTS)
    assert np.array_equal(g2.weights, ground_prior(PAPER, GT, STARTS).weights)


def test_bad_arguments_raise():
    with pytest.raises(ValueError, match="outside"):
        ground_prior(PAPER, GT, [(100, 2)])
    with pytest.raises(ValueError, match="2-D"):
        ground_prior(PAPER, np.zeros(5, np.int8), STARTS)
    with pytest.raises(ValueError, match="prior must be"):
        ground_prior(42, GT, STARTS)  # type: ignore[arg-type]


def test_deterministic():
    a = ground_prior(PAPER, GT, STARTS)
    b = ground_prior(PAPER, GT, STARTS)
    assert np.array_equal(a.weights, b.weights) and a.guidance_text == b.guidance_text


def test_a_sensor_cone_at_step_zero_does_not_turn_the_corridor():
    grid = np.full((H, W), UNKNOWN, np.int8)
    grid[28:31, 0:4] = FREE
    grid[28:45, 2:4] = FREE  # a view cone pointing down: a long vertical free run, no walls
    g = ground_prior(PAPER, grid, STARTS)
    assert g.layout is not None and g.layout.axis == "horizontal"
    assert g.layout.source == "geometry"


def test_a_border_to_border_run_is_not_a_corridor_width():
    grid = np.full((H, W), UNKNOWN, np.int8)
    grid[27:33, :] = FREE  # known corridor across the whole map, walls not seen yet
    grid[33, 0] = UNKNOWN
    g = ground_prior("deep in the corridor", grid, STARTS)
    assert g.layout is not None and g.layout.axis == "horizontal"
    assert mean_in(g.weights, slice(28, 32), slice(60, 80)) == 1.0


@pytest.mark.parametrize("transposed", [False, True])
@pytest.mark.parametrize("walls_seen", [False, True])
def test_a_wide_corridor_seen_across_at_step_zero_keeps_its_axis(
    walls_seen: bool, transposed: bool
) -> None:
    """Six robots at the border of a 20-wide corridor: their cones make a long free run across
    the corridor. With no walls that is no evidence (the geometry decides); with both walls
    seen it is the corridor's width. The same on the transposed map."""
    grid = np.full((150, 150), UNKNOWN, np.int8)
    grid[65:85, 0:10] = FREE
    if walls_seen:
        grid[64, 0:10] = OCCUPIED
        grid[85, 0:10] = OCCUPIED
    starts = [(75, 1), (73, 0), (73, 2), (75, 3), (77, 0), (77, 2)]
    if transposed:
        grid = np.ascontiguousarray(grid.T)
        starts = [(c, r) for r, c in starts]
    g = ground_prior(PAPER, grid, starts)
    assert g.layout is not None
    assert g.layout.axis == ("vertical" if transposed else "horizontal")
    if walls_seen:
        assert g.layout.source == "map" and g.layout.band == (65, 85)
    else:
        assert g.layout.source == "geometry"


def test_a_negated_part_is_named_as_unlikely_in_the_guidance():
    g = grounded("anywhere except the corridor")
    (out,) = [r for r in g.regions if r.excluded]
    assert out.name == "corridor" and out.box == (CORR[0], 0, CORR[1], W)
    assert "Unlikely region 'corridor': rows 27-32, cols 0-79" in g.guidance_text
    likely = [r for r in g.regions if not r.excluded]
    assert likely and not any(r.mask[CORR[0] : CORR[1]].any() for r in likely)
    near = grounded("the bottom rooms but not near the entrance")
    assert "Unlikely region 'near the entrance'" in near.guidance_text
    assert not any(r.excluded for r in grounded(PAPER).regions)


def test_two_typed_parts_of_one_and_group_are_alternatives():
    g = grounded("the corridor and the bottom rooms")
    assert mean_in(g.weights, slice(34, 43), slice(2, 70)) > 0.9  # the rooms are kept too
    # the group's other parts still qualify each: "deep" cuts both the corridor and the rooms
    deep = grounded("the corridor and the bottom rooms, deep")
    assert mean_in(deep.weights, slice(27, 33), slice(0, 10)) < 0.1
    assert mean_in(deep.weights, slice(34, 43), slice(62, 71)) > 0.9
    assert mean_in(deep.weights, slice(27, 33), slice(70, 80)) > 0.9


def test_a_ruled_out_part_is_reported_once_and_only_where_it_is_left_out():
    g = grounded("top rooms or bottom rooms, but not near the entrance")
    assert g.guidance_text.count("Unlikely region 'near the entrance'") == 1
    # a "not" of one alternative that another alternative covers is not reported there
    mixed = grounded(
        "the bottom rooms near the entrance or the top rooms and not near the entrance"
    )
    (out,) = [r for r in mixed.regions if r.excluded]
    assert not out.mask[34:43, 2:11].any()  # the bottom rooms by the entrance are likely
    assert out.mask[17:26, 2:11].all()


_WORDS = sorted(
    {w for phrase in prior_grammar._PHRASES for w in phrase}
    | {"the", "is", "in", "kitchen", "second", ",", "red", "mug"}
)


#: The building as given, transposed (a vertical corridor) and with the team in the middle of
#: the corridor (both ends deep, no hand defined).
_FRAMES = {
    "given": (GT, STARTS),
    "transposed": (GT.T.copy(), [(c, r) for r, c in STARTS]),
    "middle": (GT, [(29, 40), (31, 40)]),
}


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(_WORDS), min_size=0, max_size=12), st.sampled_from(sorted(_FRAMES)))
# found by a longer run: a filler ("seen") inside an "if ... not" condition
@example(["if", "least", "seen", "not", "hall", "team", "except", "door"], "transposed")
def test_any_word_salad_grounds_or_warns_never_crashes(words: list[str], frame: str) -> None:
    text = " ".join(words)
    grid, starts = _FRAMES[frame]
    g = ground_prior(text, grid, starts)
    assert g.weights.shape == grid.shape and g.weights.dtype == np.float32
    assert float(g.weights.min()) >= 0.0 and float(g.weights.max()) <= 1.0
    if g.informative:
        assert float(g.weights.max()) >= 0.5 and g.regions  # a real region, named
        assert any(not r.excluded for r in g.regions)
    elif g.source != "text":  # "text" here: understood, and it covers everything
        assert g.source == ("none" if not text.strip() else "rejected")
        assert g.warnings or not text.strip()
    assert ground_prior(text, grid, starts).weights.tobytes() == g.weights.tobytes()


def test_a_corridor_near_rooms_is_the_stretch_of_corridor_alongside_them():
    """ "The corridor near the X rooms" names the corridor; the rooms only say which part."""
    w = grounded("in the corridor near the top rooms").weights
    assert mean_in(w, slice(*CORR), slice(2, 74)) == 1.0  # top rooms line the whole corridor
    assert mean_in(w, slice(17, 26), slice(2, 74)) == 0.0  # the rooms themselves are not it
    far = grounded("the corridor beside the far rooms").weights
    assert mean_in(far, slice(*CORR), slice(60, 80)) == 1.0
    assert mean_in(far, slice(*CORR), slice(0, 20)) == 0.0  # the stretch near the start
    assert mean_in(far, slice(34, 43), slice(62, 71)) == 0.0  # not the far rooms either
    # the locator is its corridor's, whichever way round the alternatives come
    for text in (
        "the bottom rooms and the corridor near the far rooms",
        "the corridor near the far rooms and the bottom rooms",
    ):
        both = grounded(text).weights
        assert mean_in(both, slice(34, 43), slice(2, 11)) == 1.0, text  # every bottom room
        assert mean_in(both, slice(*CORR), slice(0, 20)) == 0.0, text  # not the near corridor
    # a corridor that frames a depth is still no locator: the paper's prior is unchanged
    assert (
        mean_in(
            grounded("deep in the corridor near the bottom rooms").weights,
            slice(*CORR),
            slice(60, 80),
        )
        == 0.0
    )


def test_nowhere_near_the_entrance_is_the_farther_half():
    w = grounded("nowhere near the entrance").weights
    assert np.array_equal(w, grounded("deep").weights)
    # other things nowhere near are a plain "not near"
    assert np.array_equal(
        grounded("nowhere near the corridor").weights, grounded("not near the corridor").weights
    )


@pytest.mark.parametrize(
    "text", ["deep in the corridor, close to the start", "at the far end, near the entrance"]
)
def test_a_comma_that_refines_a_depth_into_nothing_is_rejected(text: str) -> None:
    g = grounded(text)
    assert g.source == "rejected" and not g.informative
    assert "do not overlap" in g.warnings[0] and "'or'" in g.warnings[0]


def test_commas_of_a_list_and_overlapping_refinements_still_ground():
    listed = grounded("near the entrance, in the middle or at the far end")
    assert listed.source == "text"
    refined = grounded("deep in the corridor, at the far end")  # far lies inside deep
    assert refined.source == "text"
    assert mean_in(refined.weights, slice(*CORR), slice(70, 80)) == 1.0
    assert grounded("the top, the bottom and the left rooms").source == "text"


def test_the_left_of_a_left_right_corridor_is_on_the_walkers_left():
    """Walking down the corridor from the starts: east from the west end (left = top), west
    from the east end (left = bottom); from the middle no hand is defined."""
    top, bottom = slice(17, 26), slice(34, 43)
    w = grounded("the rooms on the left of the corridor").weights
    assert mean_in(w, top, slice(2, 74)) == 1.0 and mean_in(w, bottom, slice(2, 74)) == 0.0
    east_end = ground_prior("the rooms on the left of the corridor", GT, [(29, 77), (31, 77)])
    assert mean_in(east_end.weights, bottom, slice(2, 74)) == 1.0
    assert mean_in(east_end.weights, top, slice(2, 74)) == 0.0
    middle = ground_prior("the rooms on the left of the corridor", GT, [(29, 40), (31, 40)])
    assert middle.source == "rejected" and "middle third" in middle.warnings[0]
    assert "top or bottom" in middle.warnings[0]
    # compass words stay compass words, and across a vertical corridor a hand is a side
    assert mean_in(grounded("west of the corridor").weights, top, slice(40, 74)) == 0.0
    vertical = ground_prior(
        "the rooms on the right of the corridor", GT.T.copy(), [(2, 29), (2, 31)]
    )
    assert mean_in(vertical.weights, slice(2, 74), bottom) == 1.0  # east of the vertical band
    lay = grounded("left of the corridor").layout
    assert lay is not None
    with pytest.raises(ValueError, match="hand"):
        lay.hand_side("up")


@pytest.mark.parametrize(
    "text",
    [
        "it can't be in the corridor",
        "the mug isn't located in the hallway",
        "the target cannot be in the corridor",
        "it won\u2019t be in the corridor",  # a typographic apostrophe
        "the target wasn't found in the corridor",
    ],
)
def test_a_contracted_not_negates(text: str) -> None:
    g = grounded(text)
    assert g.source == "text" and not g.warnings
    assert np.array_equal(g.weights, grounded("not in the corridor").weights)


def test_far_from_inside_an_item_rules_out_only_its_depth():
    """ "The rooms far from the entrance" are rooms, not everything but the near rooms."""
    for text, comma in (
        ("the rooms far from the entrance", "the rooms, far from the entrance"),
        ("the bottom rooms that are far from where we came in", "the bottom rooms, far from it"),
        ("the corridor away from the lobby", "the corridor, away from the lobby"),
    ):
        g, ref = grounded(text), grounded(comma.replace("it", "where we came in"))
        assert g.source == "text" and not g.warnings, text
        assert np.array_equal(g.weights, ref.weights), text
    w = grounded("the rooms far from the entrance").weights
    assert mean_in(w, slice(*CORR), slice(0, 80)) == 0.0
    assert mean_in(w, slice(34, 43), slice(62, 71)) == 1.0
    # "the top rooms are unlikely": a trailing negation is still the whole item's
    assert mean_in(grounded("the top rooms are unlikely").weights, slice(17, 26), slice(2, 70)) == 0


def test_farthest_from_the_entrance_measures_from_it_and_near_rooms_are_the_entrances():
    assert np.array_equal(
        grounded("the rooms furthest from the entrance").weights,
        grounded("the farthest rooms").weights,
    )
    near = grounded("the rooms near the entrance").weights
    for text in ("in the near rooms", "the nearby rooms", "the front rooms"):
        assert np.array_equal(grounded(text).weights, near), text
    assert np.array_equal(
        grounded("the nearer half of the corridor").weights,
        grounded("the corridor before the middle").weights,
    )
    both = grounded("at one of the ends of the corridor").weights
    assert np.array_equal(both, grounded("at either end of the corridor").weights)


def test_the_end_on_a_side_is_the_entrances_or_the_far_one():
    corr = slice(*CORR)
    west = grounded("the west end of the hallway").weights
    assert mean_in(west, corr, slice(0, 8)) == 1.0 and mean_in(west, corr, slice(34, 80)) == 0.0
    east = grounded("the east end of the corridor").weights
    assert mean_in(east, corr, slice(72, 80)) == 1.0 and mean_in(east, corr, slice(0, 50)) == 0.0
    middle = ground_prior("the left end of the corridor", GT, [(29, 40), (31, 40)]).weights
    assert mean_in(middle, corr, slice(0, 4)) == 1.0 and mean_in(middle, corr, slice(60, 80)) == 0
    lay = grounded("the west end").layout
    assert lay is not None and lay.end_terms("top") == ("S:top",)  # across the corridor: a side


def test_a_locator_after_a_comma_is_its_corridors():
    assert np.array_equal(
        grounded("in the corridor, near the bottom rooms").weights,
        grounded("in the corridor near the bottom rooms").weights,
    )


def _short_rooms(grid: np.ndarray) -> np.ndarray:
    """The building with rock instead of rooms from col 50 on (the corridor still runs on)."""
    g = grid.copy()
    g[0:27, 50:] = OCCUPIED
    g[33:, 50:] = OCCUPIED
    return g


def test_the_far_end_of_the_rooms_is_where_they_stop():
    short = _short_rooms(GT)  # last rooms at cols 38-46
    w = ground_prior("in the rooms at the far end", short, STARTS).weights
    assert mean_in(w, slice(17, 26), slice(38, 47)) > 0.5
    assert mean_in(w, slice(34, 43), slice(38, 47)) > 0.5
    assert mean_in(w, slice(17, 26), slice(2, 35)) < 0.05
    # "not the last one" of the bottom rooms, not of the grid
    w = ground_prior("the bottom rooms but not the last one", short, STARTS).weights
    assert mean_in(w, slice(34, 43), slice(38, 47)) < 0.15
    assert mean_in(w, slice(34, 43), slice(2, 23)) == 1.0
    # on a belief map the rock's unknown inside counts only while it can still be reached
    sealed = short.copy()
    sealed[0:26, 50:] = UNKNOWN  # the corridor's wall (row 26) is known: sealed off
    w = ground_prior("in the rooms at the far end", sealed, STARTS).weights
    assert mean_in(w, slice(17, 26), slice(38, 47)) > 0.5
    open_ = sealed.copy()
    open_[26, 60:62] = UNKNOWN  # a gap in the wall: rooms may lie behind it
    w = ground_prior("in the rooms at the far end", open_, STARTS).weights
    assert mean_in(w, slice(17, 26), slice(38, 47)) == 0.0
    assert mean_in(w, slice(0, 26), slice(70, 80)) > 0.5


def test_a_dropped_part_says_it_was_ignored_and_a_rejection_names_the_words():
    g = grounded("in the corridor and the vending machine")
    assert g.warnings == ["cannot ground 'vending, machine'; that part is ignored"]
    assert grounded("either the top rooms or not").warnings == [
        "a part names no place; that part is ignored"
    ]
    bad = grounded("xyzzy plugh")
    assert bad.warnings == [
        "prior 'xyzzy plugh' not understood (cannot ground 'xyzzy, plugh'); using uniform weights"
    ]


def test_a_zero_weight_region_says_so():
    g = ground_prior([{"box": [0, 0, 10, 10], "weight": 0}], GT, STARTS)
    assert g.source == "rejected" and g.warnings[0] == "prior region 'region 0' has weight 0"
