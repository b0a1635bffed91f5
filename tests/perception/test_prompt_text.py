"""The prompt text: content, valid JSON example, and switches consistent with the image."""

from __future__ import annotations

import json
import math
import re

import pytest

from comres.perception.prompt_text import build_prompt_text, heading_words
from comres.perception.render import CONVENTION
from comres.perception.view import ABLATIONS, ViewSwitches
from comres.planners.base import CoordinationInput


def test_full_text_lists_everything(house_input: CoordinationInput) -> None:
    text = build_prompt_text(house_input, ABLATIONS["full"], prior_guidance="Rooms 25-34 rows.")
    h, w = house_input.shape
    assert f"{h} rows x {w} cols" in text
    assert CONVENTION in text
    assert "Environment description:\nLook in the rooms near the end." in text
    assert "Spatial guidance:\nRooms 25-34 rows." in text
    for r in house_input.robots:
        assert f"Robot {r.id}: position ({r.position[0]}, {r.position[1]})" in text
    assert house_input.frontiers
    for fc in house_input.frontiers:
        rep = fc.representative
        assert f"Frontier {fc.id}: ({rep[0]}, {rep[1]}), {fc.size} cells" in text
    assert "searching" in text


def test_json_example_is_strict(house_input: CoordinationInput) -> None:
    text = build_prompt_text(house_input)
    last = text.strip().splitlines()[-1]
    obj = json.loads(last)
    assert set(obj) == {"assignments"}
    for key, wps in obj["assignments"].items():
        assert key.isdigit()
        for r, c in wps:
            assert 0 <= r < house_input.shape[0]
            assert 0 <= c < house_input.shape[1]


@pytest.mark.parametrize("preset", list(ABLATIONS))
def test_switches_change_text(house_input: CoordinationInput, preset: str) -> None:
    sw = ABLATIONS[preset]
    text = build_prompt_text(house_input, sw, prior_guidance="guidance here")
    assert ("Frontier 0:" in text) == sw.frontiers
    assert ("blue triangles" in text) == (sw.frontiers and sw.vision)
    assert ("Yellow lines" in text) == sw.skeleton
    assert ("Environment description:" in text) == sw.prior
    assert ("guidance here" in text) == sw.prior
    assert "white cells are unknown" in text  # every preset has the image


def test_no_prior_no_heading(house_input: CoordinationInput) -> None:
    inp = CoordinationInput(step=0, global_map=house_input.global_map, robots=house_input.robots)
    text = build_prompt_text(inp, ABLATIONS["full"], prior_guidance="ignored")
    assert "Environment description" not in text
    assert "ignored" not in text
    assert "exploring" in text


def test_heading_words() -> None:
    assert heading_words(0.0) == "right (+col)"
    assert heading_words(math.pi / 2) == "down (+row)"
    assert heading_words(-math.pi / 2) == "up (-row)"
    assert heading_words(math.pi) == "left (-col)"
    assert re.match("down-right", heading_words(math.pi / 4))
    with pytest.raises(ValueError, match="finite"):
        heading_words(float("nan"))


def test_overlay_and_plan_sentences_follow_switches(house_input: CoordinationInput) -> None:
    full = build_prompt_text(house_input, ABLATIONS["full"], prior_overlay=True, plan_drawn=True)
    assert "Red-tinted cells" in full and "Small squares" in full
    no_prior = build_prompt_text(
        house_input, ABLATIONS["vision+skeleton"], prior_overlay=True, plan_drawn=True
    )
    assert "Red-tinted" not in no_prior and "Small squares" in no_prior
    plain = build_prompt_text(house_input, ABLATIONS["full"])
    assert "Red-tinted" not in plain and "Small squares" not in plain


def test_text_without_image(house_input: CoordinationInput) -> None:
    sw = ViewSwitches(vision=False, skeleton=True, prior=True, frontiers=True)
    text = build_prompt_text(house_input, sw, prior_overlay=True, plan_drawn=True)
    assert "image" not in text.lower()
    assert "Frontier 0:" in text  # the text half stays complete
    assert CONVENTION in text


def test_structured_prior_alone_brings_its_guidance(house_input: CoordinationInput) -> None:
    import dataclasses

    task = dataclasses.replace(house_input.task, prior=None, prior_regions=({"box": [0, 0, 5, 5]},))
    inp = dataclasses.replace(house_input, task=task)
    text = build_prompt_text(inp, ABLATIONS["full"], prior_guidance="Rooms 25-34 rows.")
    assert "Environment description" not in text
    assert "Spatial guidance:\nRooms 25-34 rows." in text
    assert "Prioritise the areas named in the spatial guidance." in text
    off = build_prompt_text(inp, ABLATIONS["vision+skeleton"], prior_guidance="Rooms 25-34 rows.")
    assert "Spatial guidance" not in off  # the prior switch still decides


def test_no_pointer_to_a_description_that_is_not_there(house_input: CoordinationInput) -> None:
    import dataclasses

    inp = dataclasses.replace(house_input, task=dataclasses.replace(house_input.task, prior=None))
    text = build_prompt_text(inp, ABLATIONS["full"])
    assert "searching" in text and "Prioritise" not in text
    assert "Prioritise the areas named in the environment description." in build_prompt_text(
        house_input, ABLATIONS["full"]
    )
