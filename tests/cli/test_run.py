"""``comres run`` end to end, in process."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from comres.cli.main import main


def test_json_summary_has_the_documented_keys(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["run", "--planner", "greedy", "--json", "--seed", "1"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    for key in (
        "task",
        "planner",
        "scale",
        "robots",
        "seed",
        "success",
        "steps",
        "coverage",
        "coordination_seconds_mean",
        "fallbacks",
    ):
        assert key in out
    assert out["success"] and out["coverage"] >= 0.95 and out["robots"] == 2


def test_a_search_that_hits_the_step_limit_says_the_target_was_not_found(
    capsys: pytest.CaptureFixture[str],
) -> None:
    argv = ["run", "--planner", "greedy", "--task", "search", "--target", "30,50"]
    code = main([*argv, "--start", "30,2", "--max-steps", "3", "--no-progress"])
    out = capsys.readouterr().out
    assert code == 1 and "NOT done (step limit) in 3 steps, the target not found" in out
    assert "found the target;" not in out


def test_search_with_start_and_target(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(
        [
            "run",
            "--planner",
            "greedy",
            "--task",
            "search",
            "--start",
            "30,2",
            "--start",
            "28,2",
            "--target",
            "30,40",
            "--out",
            str(tmp_path),
            "--json",
        ]
    )
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["target"] == [30, 40] and out["starts"] == [[30, 2], [28, 2]]
    lines = (tmp_path / "episode.jsonl").read_text().splitlines()
    events = [json.loads(x)["event"] for x in lines]
    assert events[0] == "start" and events[-1] == "end" and "plan" in events
    assert json.loads((tmp_path / "result.json").read_text())["steps"] == out["steps"]


def test_map_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    walls = np.ones((12, 20), int)
    walls[1:11, 1:19] = 0
    path = tmp_path / "box.npy"
    np.save(path, walls)
    code = main(
        ["run", "--planner", "greedy", "--map", str(path), "--robots", "1", "--start", "5,5"]
    )
    assert code == 0
    assert "done" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["run", "--planner", "nope"], "unknown planner"),
        (["run", "--planner", "greedy", "--start", "0,0"], "inside a wall"),
        (["run", "--planner", "greedy", "--map", "/no/such.npy"], "does not exist"),
        (
            ["run", "--planner", "greedy", "--task", "search", "--target", "0,0"],
            "never be observed",
        ),
        (["run", "--planner", "greedy", "--t-h", "0"], "t_h"),
        (["run", "--seed", "-5"], "--seed must be >= 0"),
        (["run", "--map", "/"], "is a folder: give a map file"),
        (["run", "--target", "30,30"], "--target applies to --task search only"),
        (["render", "--seed", "-1"], "--seed must be >= 0"),
        (["render", "--long-side", "100000"], "--long-side must be 16 to 8192"),
        (["run", "--planner", "racer", "--planner-opt", 'k_cells="x"'], "k_cells='x' must be"),
        (["run", "--planner-opt", "retries=1.5"], "retries=1.5 must be an integer"),
        (["run", "--planner-opt", "temperature=true"], "must be a number"),
        (["run", "--planner-opt", "frontier_ids=x"], "must be true or false"),
        (["run", "--planner-opt", "backend_options=notjson"], "must be a mapping"),
    ],
)
def test_bad_input_is_one_line(
    argv: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err and "Traceback" not in err


def test_structured_prior_files_reach_the_episode(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from PIL import Image

    heat = np.zeros((60, 60), np.uint8)
    heat[34:44, 40:58] = 255
    Image.fromarray(heat).save(tmp_path / "heat.png")
    (tmp_path / "regions.yaml").write_text("- {name: far bottom, box: [34, 40, 44, 58]}\n")
    common = ["run", "--task", "search", "--target", "38,50", "--no-progress"]
    regions = ["--prior-regions", str(tmp_path / "regions.yaml")]
    code = main([*common, *regions, "--out", str(tmp_path)])
    assert code == 0
    saved = json.loads((tmp_path / "result.json").read_text())
    assert saved["prior"] is None
    assert saved["prior_regions"] == [{"name": "far bottom", "box": [34, 40, 44, 58]}]
    with_box = saved["steps"]
    capsys.readouterr()
    assert main([*common, "--prior-heatmap", str(tmp_path / "heat.png"), "--json"]) == 0
    with_heat = json.loads(capsys.readouterr().out)["steps"]
    assert main([*common, "--json"]) == 0
    without = json.loads(capsys.readouterr().out)["steps"]
    # the same region as a box or a heat map is the same prior; it changes the search
    assert with_box == with_heat != without


@pytest.mark.parametrize(
    ("flag", "message"),
    [("--prior-heatmap", "heat-map file"), ("--prior-regions", "prior region file")],
)
def test_missing_prior_files_are_one_line(
    flag: str, message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["run", "--task", "search", flag, "/no/such.png"]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "/no/such.png" in err and "\n" not in err


def test_an_unreadable_heat_map_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "not.png").write_text("no image here")
    assert main(["run", "--task", "search", "--prior-heatmap", str(tmp_path / "not.png")]) == 2
    err = capsys.readouterr().err.strip()
    assert "cannot read heat-map image" in err and "not.png" in err and "\n" not in err


def test_a_map_is_named_by_its_folder_when_its_file_name_says_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    walls = np.ones((12, 20), int)
    walls[1:11, 1:19] = 0
    (tmp_path / "large").mkdir()
    np.save(tmp_path / "large" / "map.npy", walls)
    assert main(["run", "--planner", "greedy", "--map", str(tmp_path / "large" / "map.npy")]) == 0
    # the folder names the map, but "large" is no scale: not 6 robots, not its step limit
    assert "greedy on large with 2 robots" in capsys.readouterr().out


def test_the_summary_line_gives_the_median_coordination_time_and_the_call_count(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import re
    import statistics

    assert main(["run", "--planner", "greedy", "--no-progress", "--out", str(tmp_path)]) == 0
    line = capsys.readouterr().out
    seconds = json.loads((tmp_path / "result.json").read_text())["coordination_seconds"]
    found = re.search(
        r"coordination ([\d.]+) ms median over (\d+) calls \(slowest ([\d.]+) ms\)", line
    )
    assert found is not None, line
    assert int(found[2]) == len(seconds) > 1
    assert float(found[1]) == pytest.approx(statistics.median(seconds) * 1000, abs=0.051)
    assert float(found[3]) == pytest.approx(max(seconds) * 1000, abs=0.051)


def test_no_soft_penalties_reaches_the_episode(tmp_path: Path) -> None:
    argv = ["run", "--planner", "greedy", "--no-progress", "--max-steps", "30"]
    main([*argv, "--out", str(tmp_path / "soft")])
    main([*argv, "--no-soft-penalties", "--out", str(tmp_path / "hard")])
    soft = json.loads((tmp_path / "soft" / "result.json").read_text())["config"]
    hard = json.loads((tmp_path / "hard" / "result.json").read_text())["config"]
    assert soft["soft_penalties"] is True and hard["soft_penalties"] is False


def test_run_says_how_a_prior_was_understood(capsys: pytest.CaptureFixture[str]) -> None:
    common = ["run", "--task", "search", "--target", "38,50", "--no-progress", "--json"]
    assert main([*common, "--prior", "the bottom rooms but not near the entrance"]) == 0
    captured = capsys.readouterr()
    json.loads(captured.out)  # stdout stays one JSON object
    assert (
        "comres run: prior understood as: likely 'bottom rooms, not near the entrance'; "
        "unlikely 'near the entrance'" in captured.err
    )
    assert main([*common, "--prior", "in the kitchen"]) == 0
    err = capsys.readouterr().err
    assert "not understood" in err and "understood as" not in err


def test_options_the_offline_backend_does_not_read_are_noted(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["run", "--model", "gpt-4o", "--image-detail", "low", "--max-steps", "5"]) in (0, 1)
    err = capsys.readouterr().err
    assert "note: --model, --image-detail not used by the offline backend" in err
