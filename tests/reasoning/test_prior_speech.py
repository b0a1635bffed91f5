"""Priors as people say them aloud: corrections with no commas, and "X over Y" rankings."""

from __future__ import annotations

import pytest
from test_prior import GT, STARTS, assert_part_means

from comres.reasoning.prior import ground_prior


@pytest.mark.parametrize(
    ("text", "means"),
    [
        # a spoken correction takes back the place before it
        ("top rooms no not the top rooms the bottom rooms", (0.0, 1.0, 0.0)),
        ("the top rooms no the bottom rooms", (0.0, 1.0, 0.0)),
        ("the top rooms uh no bottom rooms", (0.0, 1.0, 0.0)),
        ("top rooms sorry bottom rooms", (0.0, 1.0, 0.0)),
        ("the corridor no not there the bottom rooms", (0.0, 1.0, 0.0)),
        # a plain "no" before a place is its "not" ("no bottom rooms")
        ("top rooms, no bottom rooms", (1.0, 0.0, 0.0)),
        ("top rooms no bottom rooms", (1.0, 0.0, 0.0)),
        # "over" between two sides' rooms ranks them; between rooms and the corridor it is above
        ("South rooms over north rooms", (0.5, 1.0, 0.0)),
        ("top rooms over the bottom rooms", (1.0, 0.5, 0.0)),
        ("the rooms over the corridor", (1.0, 0.0, 0.0)),
    ],
)
def test_spoken_corrections_and_rankings(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


def test_a_spoken_correction_of_a_depth_keeps_the_rooms_said_before_it() -> None:
    g = ground_prior("bottom rooms near the entrance uh no near the far end", GT, STARTS)
    assert g.source == "text" and not g.warnings
    w = g.weights
    assert float(w[34:43, 62:71].mean()) > 0.9  # the deepest bottom room
    assert float(w[34:43, 2:11].mean()) == 0.0  # the bottom room at the entrance
    assert float(w[17:26, :].max()) == 0.0  # no top room
