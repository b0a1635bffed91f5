"""What ``comres run`` says about a search prior, and ``--target-in-prior``."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from comres.benchmark.config import TaskEntry
from comres.benchmark.scenarios import task_region_mask
from comres.cli.main import main
from comres.cli.prior_check import prior_messages, target_in_prior, target_message, team_starts
from comres.planners.base import RobotSpec, TaskSpec
from comres.reasoning.prior import ground_prior
from comres.simulation.starts import default_starts
from comres.world.generator import generate_building

PAPER = "the object is likely located deep in the corridor and within the bottom rooms"


@pytest.fixture(scope="module")
def small():  # type: ignore[no-untyped-def]
    return generate_building("small", 0)


def test_the_whole_map_line_counts_the_likely_reachable_cells(small) -> None:  # type: ignore[no-untyped-def]
    starts = default_starts(small, 2)
    lines = prior_messages(TaskSpec("search", prior=PAPER), small, starts)
    likely = (ground_prior(PAPER, small.ground_truth, starts).weights >= 0.5) & small.reachable
    n, total = int(likely.sum()), int(small.reachable.sum())
    assert 0 < n < total
    assert lines[0].startswith("comres run: prior understood as:")
    assert (
        f"the likely region holds {n} of the {total} reachable free cells ({n / total:.1%})"
        in lines[1]
    )
    assert not any("warning" in line for line in lines)


def test_a_ranked_prior_names_the_less_likely_part_and_counts_the_first(small) -> None:  # type: ignore[no-untyped-def]
    starts = default_starts(small, 2)
    text = "the bottom rooms first, then the top rooms; not the corridor"
    lines = prior_messages(TaskSpec("search", prior=text), small, starts)
    assert lines[0] == (
        "comres run: prior understood as: likely 'bottom rooms'; less likely 'top rooms, not "
        "corridor' (weight 0.50); unlikely 'corridor'"
    )
    w = ground_prior(text, small.ground_truth, starts).weights
    first = int(((w >= 0.75) & small.reachable).sum())
    total = int(small.reachable.sum())
    assert 0 < first < int(((w >= 0.5) & small.reachable).sum())
    assert lines[1].endswith(f", the most likely part {first} ({first / total:.1%})")
    # one rank: no such part is named
    plain = prior_messages(TaskSpec("search", prior=PAPER), small, starts)
    assert not any("most likely part" in line for line in plain)
    # weighted boxes: each weight below 1 is said, and the most likely part is the heavier box
    boxes = (
        {"name": "a", "box": [30, 0, 60, 30], "weight": 0.7},
        {"name": "b", "box": [30, 30, 60, 60], "weight": 0.6},
    )
    said = prior_messages(TaskSpec("search", prior_regions=boxes), small, starts)
    assert said[0].endswith("likely 'a' (weight 0.70); less likely 'b' (weight 0.60)")
    in_a = int(small.reachable[30:60, 0:30].sum())
    assert said[1].endswith(f", the most likely part {in_a} ({in_a / total:.1%})")


def test_a_region_without_free_cells_and_one_covering_everything_warn(small) -> None:  # type: ignore[no-untyped-def]
    w = small.shape[1]
    starts = default_starts(small, 2)
    rows = np.nonzero(small.reachable.any(axis=1))[0]
    lo, hi = int(rows.min()), int(rows.max()) + 1
    assert lo > 0  # rock above the building: a box of all free rows is not the whole grid
    none = TaskSpec("search", prior_regions=({"name": "rock", "box": [0, 0, lo, w]},))
    said = prior_messages(none, small, starts)
    assert any("the structured prior weighs no reachable free cell" in line for line in said)
    assert not any("the words fit" in line for line in said)  # boxes are no words
    half = TaskSpec("search", prior_regions=({"name": "half", "box": [0, 0, (lo + hi) // 2, w]},))
    assert not any("hardly narrows" in line for line in prior_messages(half, small, starts))
    broad = TaskSpec("search", prior_regions=({"name": "all free rows", "box": [lo, 0, hi, w]},))
    assert any("hardly narrows" in line for line in prior_messages(broad, small, starts))


def test_the_target_line_names_a_target_outside_the_likely_region(small) -> None:  # type: ignore[no-untyped-def]
    starts = default_starts(small, 2)
    task = TaskSpec("search", prior=PAPER)
    likely = (ground_prior(PAPER, small.ground_truth, starts).weights >= 0.5) & small.reachable
    inside = tuple(int(v) for v in np.argwhere(likely)[0])
    outside = tuple(int(v) for v in np.argwhere(small.reachable & ~likely)[0])
    assert target_message(task, small, starts, inside) == ""
    said = target_message(task, small, starts, outside)
    assert f"the target {outside} lies outside the likely region, so" in said
    said = target_message(task, small, starts, outside, drawn_in_prior=True)
    assert "inside the prior's region by the benchmark's own rule" in said


def test_target_in_prior_follows_the_benchmark_rule_and_the_seed(small) -> None:  # type: ignore[no-untyped-def]
    starts = default_starts(small, 2)
    task = TaskSpec("search", prior=PAPER)
    region = task_region_mask(small, TaskEntry(kind="search", prior=PAPER), starts)
    got = [target_in_prior(small, task, starts, None, seed) for seed in range(8)]
    drawn = {p for p, _ in got}
    assert all(region[p] for p in drawn) and len(drawn) > 1 and all(n for _, n in got)
    assert target_in_prior(small, task, starts, None, 3) == target_in_prior(
        small, task, starts, None, 3
    )
    far = [min(np.hypot(p[0] - s[0], p[1] - s[1]) for s in starts) for p in drawn]
    assert min(far) > RobotSpec().sensor_range
    with pytest.raises(ValueError, match="needs a prior"):
        target_in_prior(small, TaskSpec("search"), starts, None, 0)


def test_team_starts_are_the_simulators(capsys: pytest.CaptureFixture[str]) -> None:
    small = generate_building("small", 0)
    spec = RobotSpec(d_safe=4.0)
    argv = ["run", "--task", "search", "--spec", "10,60,1,4", "--robots", "3", "--json"]
    assert main([*argv, "--max-steps", "1", "--no-progress"]) in (0, 1)
    out = json.loads(capsys.readouterr().out)
    assert [tuple(p) for p in out["starts"]] == team_starts(small, 3, [spec] * 3, None)
    assert team_starts(small, 3, [spec] * 3, None) != default_starts(small, 3)


def test_run_draws_the_target_inside_the_prior(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["run", "--task", "search", "--prior", "paper", "--json", "--no-progress"]
    assert main([*argv, "--target-in-prior", "--max-steps", "5"]) in (0, 1)
    captured = capsys.readouterr()
    out = json.loads(captured.out)
    small = generate_building("small", 0)
    starts = [tuple(p) for p in out["starts"]]
    region = task_region_mask(small, TaskEntry(kind="search", prior=PAPER), starts)
    assert region[tuple(out["target"])]
    assert "the likely region holds" in captured.err
    # without the flag seed 0's default target is in a room the grounded prior does not
    # weigh as likely, and the run says so
    assert main([*argv, "--max-steps", "5"]) in (0, 1)
    captured = capsys.readouterr()
    target = tuple(json.loads(captured.out)["target"])
    grounded = ground_prior(PAPER, small.ground_truth, starts).weights
    assert grounded[target] < 0.5 and f"the target {target} lies outside" in captured.err


@pytest.mark.parametrize(
    ("extra", "why"),
    [
        (["--task", "explore", "--prior", "paper"], "--task search only"),
        (["--task", "search", "--prior", "paper", "--target", "38,50"], "do not give --target"),
        (["--task", "search"], "needs a prior"),
    ],
)
def test_target_in_prior_rejects_what_it_cannot_do(
    extra: list[str], why: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["run", "--target-in-prior", *extra]) == 2
    assert why in capsys.readouterr().err


HOUSE = Path("/work/shared/maps/aws_small_house/map.yaml")


def test_a_prior_whose_region_holds_no_free_cell_is_not_said_to_be_understood() -> None:
    if not HOUSE.is_file():
        pytest.skip(f"{HOUSE} is not present")
    from comres.world.mapfiles import load_map
    from comres.world.sampling import sample_starts

    house = load_map(HOUSE)
    starts = sample_starts(house, 4, 0, d_safe=RobotSpec().d_safe)
    blank = ground_prior(PAPER, np.full(house.shape, -1, np.int8), starts)
    assert not blank.informative  # empty on the blank map, and on the ground truth ...
    lines = prior_messages(TaskSpec("search", prior=PAPER), house, starts)
    assert "describes an empty region" in lines[0]
    assert not any("understood as" in line for line in lines)
    # ... a region of walls only: no free cell, and the warning says the words fit poorly
    assert "holds 0 of the" in lines[1] and "the words fit this building poorly" in lines[2]


def test_a_prior_empty_on_the_blank_start_map_is_read_on_the_whole_map(
    small, monkeypatch: pytest.MonkeyPatch
) -> None:  # type: ignore[no-untyped-def]
    import comres.reasoning.prior as prior_module

    real = prior_module.ground_task_prior

    def blank_says_nothing(task, grid, starts, **kw):  # type: ignore[no-untyped-def]
        if (np.asarray(grid) == -1).all():
            return prior_module.GroundedPrior(np.ones(grid.shape, np.float32), source="rejected")
        return real(task, grid, starts, **kw)

    monkeypatch.setattr(prior_module, "ground_task_prior", blank_says_nothing)
    lines = prior_messages(TaskSpec("search", prior=PAPER), small, default_starts(small, 2))
    assert lines[0].endswith(
        "(on the whole map; the planner uses it once its map shows such a region)"
    )
    assert "the likely region holds" in lines[1]


def test_target_in_prior_says_when_the_rule_names_nothing_narrower(
    small, capsys: pytest.CaptureFixture[str]
) -> None:  # type: ignore[no-untyped-def]
    starts = default_starts(small, 2)
    _, narrower = target_in_prior(
        small, TaskSpec("search", prior="near the kitchen"), starts, None, 0
    )
    assert not narrower
    argv = ["run", "--task", "search", "--prior", "near the kitchen", "--target-in-prior"]
    assert main([*argv, "--max-steps", "2", "--no-progress"]) in (0, 1)
    assert "so the target is drawn anywhere" in capsys.readouterr().err
    argv = ["run", "--task", "search", "--prior", "paper", "--target-in-prior"]
    assert main([*argv, "--max-steps", "2", "--no-progress"]) in (0, 1)
    assert "drawn anywhere" not in capsys.readouterr().err


def test_target_in_prior_keeps_given_starts(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["run", "--task", "search", "--prior", "paper", "--target-in-prior", "--json"]
    starts = ["--start", "30,2", "--start", "28,2"]
    assert main([*argv, *starts, "--max-steps", "2", "--no-progress"]) in (0, 1)
    out = json.loads(capsys.readouterr().out)
    small = generate_building("small", 0)
    region = task_region_mask(small, TaskEntry(kind="search", prior=PAPER), [(30, 2), (28, 2)])
    assert out["starts"] == [[30, 2], [28, 2]] and region[tuple(out["target"])]


def test_a_prior_in_exploration_is_reported_too(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["run", "--task", "explore", "--prior", "paper", "--max-steps", "2", "--no-progress"]
    assert main(argv) in (0, 1)
    err = capsys.readouterr().err
    assert "understood as" in err and "the likely region holds" in err
    assert "the target" not in err  # no target in exploration
