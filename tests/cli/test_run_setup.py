"""``comres run`` options, starts and targets on map files, render agreeing, coverage printed."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

from comres.cli.main import main


def _json_run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, dict]:
    code = main(["run", "--planner", "greedy", "--json", "--no-progress", *argv])
    return code, json.loads(capsys.readouterr().out)


@pytest.fixture
def open_map(tmp_path: Path) -> Path:
    """A 60x60 hall (0 free / 1 wall) without an entrance."""
    walls = np.ones((60, 60), np.uint8)
    walls[1:59, 1:59] = 0
    np.save(tmp_path / "hall.npy", walls)
    return tmp_path / "hall.npy"


@pytest.fixture
def house(tmp_path: Path) -> Path:
    """A generated building saved as a bare array: a map file without an entrance."""
    from comres.world.generator import generate_building

    world = generate_building("small", 0)
    np.save(tmp_path / "house.npy", (world.ground_truth != 0).astype(np.uint8))
    return tmp_path / "house.npy"


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["run", "--max-steps", "0"], "--max-steps must be >= 1, got 0"),
        (["run", "--max-steps", "-3"], "--max-steps must be >= 1, got -3"),
        (["run", "--robots", "0"], "--robots must be >= 1, got 0"),
        (["render", "--robots", "0"], "--robots must be >= 1, got 0"),
    ],
)
def test_zero_is_not_the_default(
    argv: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    if argv[0] == "render":
        argv = [*argv, "--out", str(tmp_path / "v")]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err


def test_one_step_is_one_step(capsys: pytest.CaptureFixture[str]) -> None:
    code, out = _json_run(["--max-steps", "1", "--robots", "1"], capsys)
    assert (code, out["steps"], out["robots"]) == (1, 1, 1)


def test_map_starts_keep_the_safety_distance(
    open_map: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    for seed in range(4):
        argv = ["--map", str(open_map), "--spec", "10,60,1,3", "--max-steps", "2"]
        code, out = _json_run([*argv, "--seed", str(seed)], capsys)
        assert code in (0, 1)
        (a, b) = out["starts"]
        assert math.dist(a, b) >= 3


def test_map_target_is_out_of_the_teams_sensor_range(
    open_map: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    for seed in range(5):
        argv = ["--map", str(open_map), "--task", "search", "--spec", "25,60,1,1"]
        code, out = _json_run([*argv, "--max-steps", "1", "--seed", str(seed)], capsys)
        assert code in (0, 1)
        assert min(math.dist(out["target"], s) for s in out["starts"]) >= 26


def _rendered_positions(out: Path) -> list[list[int]]:
    text = (out / "prompt.txt").read_text(encoding="utf-8")
    found = re.findall(r"Robot \d+: position \((\d+), (\d+)\)", text)
    return [[int(r), int(c)] for r, c in found]


@pytest.mark.parametrize("seed", [0, 3])
def test_render_shows_the_starts_run_uses(
    seed: int, house: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    _, out = _json_run(["--map", str(house), "--seed", str(seed), "--max-steps", "1"], capsys)
    view = tmp_path / "view"
    assert main(["render", "--map", str(house), "--seed", str(seed), "--out", str(view)]) == 0
    assert _rendered_positions(view) == out["starts"]


def test_render_and_run_pick_the_same_search_target(house: Path) -> None:
    from comres.cli.render_cmd import simulate_to_step
    from comres.cli.scenario import load_map_world, starts_and_target
    from comres.planners.base import TaskSpec

    world = load_map_world(house)
    starts, target = starts_and_target(world, 2, None, task="search", seed=4)
    assert starts is not None and target is not None
    sim, _ = simulate_to_step(
        world, 0, task=TaskSpec(kind="search"), seed=4, starts=starts, target=target
    )
    assert (tuple(sim.starts), sim.target) == (starts, target)


def test_reference_coverage_prints_the_reference_metric(
    capsys: pytest.CaptureFixture[str],
) -> None:
    argv = ["--coverage", "reference", "--seed", "1"]
    code, out = _json_run(argv, capsys)
    assert code == 0 and "coverage" in out and "coverage_reference" in out
    assert main(["run", "--planner", "greedy", "--no-progress", *argv]) == 0
    line = capsys.readouterr().out
    assert f"explored {out['coverage_reference']:.1%} (reference metric)" in line
    assert main(["run", "--planner", "greedy", "--no-progress", "--seed", "1"]) == 0
    line = capsys.readouterr().out
    assert "explored" in line and "reference" not in line


def test_render_takes_the_team_spec_and_cell_size_run_takes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """With a safety distance of 3 the sampled starts differ from the default team's; render
    must draw what run runs, on a map file loaded at the same cell size."""
    from PIL import Image

    walls = np.ones((120, 120), np.uint8) * 255
    walls[2:118, 2:118] = 0
    png = tmp_path / "hall.png"
    Image.fromarray(255 - walls).save(png)  # black walls, white free space
    common = ["--map", str(png), "--cell-size", "0.2", "--spec", "10,60,1,3", "--seed", "2"]
    _, out = _json_run([*common, "--max-steps", "1"], capsys)
    view = tmp_path / "view"
    assert main(["render", *common, "--out", str(view)]) == 0
    capsys.readouterr()
    assert _rendered_positions(view) == out["starts"]
    assert math.dist(*out["starts"]) >= 3
    _, default = _json_run(["--map", str(png), "--cell-size", "0.2", "--seed", "2"], capsys)
    assert default["starts"] != out["starts"]  # the spec changed them, so the test can fail


@pytest.mark.parametrize(
    "argv",
    [
        ["run", "--map", "x.npy", "--cell-size", "0"],
        ["run", "--step-seconds", "-1"],
        ["render", "--cell-size", "nan"],
    ],
)
def test_non_positive_sizes_are_bad_input(
    argv: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(argv) == 2
    assert "must be a number > 0" in capsys.readouterr().err


def test_wall_latency_with_a_cassette_says_replays_can_differ(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    cassette = tmp_path / "c.jsonl"
    argv = ["run", "--no-progress", "--max-steps", "2", "--cassette", str(cassette)]
    assert main([*argv, "--plan-latency", "wall"]) == 1
    assert "can differ from its recording" in capsys.readouterr().err
    assert main([*argv, "--plan-latency", "none"]) == 1
    assert "can differ" not in capsys.readouterr().err
