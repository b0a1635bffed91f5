"""``comres render`` writes the image and the prompt for a map, seed, step and view."""

from __future__ import annotations

import io
import json
import re
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from comres.cli.main import main
from comres.cli.render_cmd import state_at_step
from comres.world.generator import generate_building


def test_render_step0_small(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "v"
    code = main(
        ["render", "--scale", "small", "--seed", "3", "--view", "vision", "--out", str(out)]
    )
    assert code == 0
    png = (out / "map.png").read_bytes()
    text = (out / "prompt.txt").read_text(encoding="utf-8")
    info = json.loads((out / "view.json").read_text(encoding="utf-8"))
    im = Image.open(io.BytesIO(png))
    assert list(im.size) == info["image_px"]
    assert info["image_bytes"] == len(png)
    assert "Frontier" not in text and "Yellow lines" not in text  # the "vision" preset
    assert "Robot 1: position" in text
    assert "wrote" in capsys.readouterr().out


def test_render_is_reproducible_and_steps(tmp_path: Path) -> None:
    args = ["render", "--scale", "small", "--seed", "1", "--step", "12", "--task", "search"]
    assert main([*args, "--prior", "far end", "--out", str(tmp_path / "a")]) == 0
    assert main([*args, "--prior", "far end", "--out", str(tmp_path / "b")]) == 0
    a = (tmp_path / "a" / "map.png").read_bytes()
    assert a == (tmp_path / "b" / "map.png").read_bytes()
    text = (tmp_path / "a" / "prompt.txt").read_text(encoding="utf-8")
    assert "Robots (step 12)" in text
    assert "Environment description:\nfar end" in text


def test_state_at_step_moves_robots() -> None:
    world = generate_building("small", 0)
    s0, p0 = state_at_step(world, 0, seed=0)
    s9, p9 = state_at_step(world, 9, seed=0)
    assert p0 is None and p9 is not None
    assert s9.step == 9
    assert (s9.global_map != -1).sum() > (s0.global_map != -1).sum()
    assert [r.position for r in s0.robots] != [r.position for r in s9.robots]
    assert np.array_equal(state_at_step(world, 9, seed=0)[0].global_map, s9.global_map)


def test_bad_arguments(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["render", "--step", "-1"]) == 2
    assert "step" in capsys.readouterr().err


def test_render_grounds_the_prior(tmp_path: Path) -> None:
    args = ["render", "--scale", "small", "--seed", "2", "--task", "search"]
    args += ["--view", "vision+skeleton+prior", "--prior", "The object is deep in the corridor."]
    assert main([*args, "--out", str(tmp_path / "g")]) == 0
    assert main([*args, "--no-grounding", "--out", str(tmp_path / "n")]) == 0
    grounded = (tmp_path / "g" / "prompt.txt").read_text(encoding="utf-8")
    verbatim = (tmp_path / "n" / "prompt.txt").read_text(encoding="utf-8")
    assert "Environment description:\nThe object is deep in the corridor." in verbatim
    assert "Red-tinted" not in verbatim and "Spatial guidance" not in verbatim
    assert "Red-tinted" in grounded  # the overlay is drawn and explained
    png_g = (tmp_path / "g" / "map.png").read_bytes()
    assert png_g != (tmp_path / "n" / "map.png").read_bytes()


def test_render_shows_a_structured_prior_without_text(tmp_path: Path) -> None:
    example = Path(__file__).parents[2] / "examples" / "priors" / "small_far_bottom.yaml"
    args = ["render", "--scale", "small", "--task", "search", "--view", "vision+skeleton+prior"]
    assert main([*args, "--prior-regions", str(example), "--out", str(tmp_path / "r")]) == 0
    assert main([*args, "--out", str(tmp_path / "none")]) == 0
    text = (tmp_path / "r" / "prompt.txt").read_text(encoding="utf-8")
    assert "Environment description:" not in text
    assert "Spatial guidance:\nGrounded prior" in text
    assert "Likely region 'far bottom rooms': rows 33-45, cols 33-59" in text
    assert "'far end of the corridor': rows 27-32, cols 50-59 (weight up to 0.50)" in text
    assert "Red-tinted cells are where the spatial guidance suggests" in text
    assert (tmp_path / "r" / "map.png").read_bytes() != (tmp_path / "none" / "map.png").read_bytes()


def test_render_writes_the_request_the_planner_sends(tmp_path: Path) -> None:
    """map.png and prompt.txt are the planner's own request: no plan drawn unless asked, the
    answer limits at the end, and in search no frontier list (the planner hides it)."""
    from comres.cli.render_cmd import state_at_step
    from comres.planners.comres_vlm import ComresPlanner
    from comres.world.generator import generate_building

    out = tmp_path / "v"
    assert main(["render", "--scale", "small", "--step", "50", "--out", str(out)]) == 0
    text = (out / "prompt.txt").read_text(encoding="utf-8")
    inp, _ = state_at_step(generate_building("small", 0), 50)
    req = ComresPlanner(view="full").build_request(inp)
    assert text == req.text and (out / "map.png").read_bytes() == req.image_png
    assert "1 to 8 waypoints" in text and "Small squares joined" not in text
    assert re.search(r"Frontier \d+: \(", text)  # explore lists the frontiers
    drawn = tmp_path / "p"
    assert main(["render", "--scale", "small", "--step", "50", "--plan", "--out", str(drawn)]) == 0
    assert "Small squares joined" in (drawn / "prompt.txt").read_text(encoding="utf-8")
    assert (drawn / "map.png").read_bytes() != req.image_png
    search = tmp_path / "s"
    argv = ["render", "--task", "search", "--step", "50", "--out", str(search)]
    assert main(argv) == 0
    assert not re.search(r"Frontier \d+: \(", (search / "prompt.txt").read_text(encoding="utf-8"))
