"""Smoke tests of the benchmark scripts the docs quote (tiny settings, real code paths)."""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path
from types import ModuleType

import pytest

BENCH = Path(__file__).resolve().parents[2] / "benchmarks"
if str(BENCH) not in sys.path:  # the scripts import their shared helpers (_cli, _machine)
    sys.path.insert(0, str(BENCH))


def _load(name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(name, BENCH / f"{name}.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("extra", [[], ["--fov", "6.283185307179586"]])
def test_bench_offline_runs_and_reports_the_references(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], extra: list[str]
) -> None:
    mod = _load("bench_offline")
    out = tmp_path / "rows.json"
    args = ["--scales", "small", "--maps", "1", "--starts", "1", "--planners", "greedy"]
    assert mod.main([*args, "--out", str(out), *extra]) == 0
    text = capsys.readouterr().out
    assert "known-target" in text and "oracle bound" in text and "prior / no prior" in text
    assert "known-map" in text and "its first plan, followed exactly" in text
    assert "no interval of the ratio on 1 pair" in text  # one run: no interval
    rows = json.loads(out.read_text())
    search = {r["planner"]: r for r in rows if r["task"] == "search"}
    assert set(search) == {"comres+prior", "comres-noprior", "known-map", "known-target"}
    for ref in ("known-map", "known-target"):
        assert search[ref]["success"]
        assert search[ref]["steps"] >= search[ref]["oracle"]
    assert "the field of view costs" in text and "on the backup controller" in text
    for p in ("comres+prior", "comres-noprior"):
        row = search[p]
        # nobody can stand where the target is visible before the shortest path gets there
        assert row["oracle"] <= row["in_view"] <= row["steps"]
        assert 0 <= row["in_region"] <= row["robot_steps"] == 2 * row["steps"]  # two robots
        assert 0 <= row["on_backup"] <= row["robot_steps"]
        if extra:  # an all-round sensor sees the target the moment it could
            assert row["in_view"] == row["steps"]
    assert "detours" in text and "in the corridor" in text
    for row in search.values():
        # the decomposition is exact: every step to the first view over the oracle bound
        # is a farther start or a move that did not bring the robot one step closer
        parts = row["detours"]
        assert all(v >= 0 for v in parts.values()), parts
        assert row["oracle"] + sum(parts.values()) == row["in_view"], (row["planner"], parts)


def test_bench_offline_gives_the_exploration_goals_an_interval(
    capsys: pytest.CaptureFixture[str],
) -> None:
    mod = _load("bench_offline")
    args = ["--scales", "small", "--maps", "1", "--starts", "3", "--no-search"]
    assert mod.main([*args, "--planners", "greedy,hungarian,comres"]) == 0
    text = capsys.readouterr().out
    assert "comres vs greedy" in text and "comres vs best baseline (hungarian)" in text
    lines = [ln for ln in text.splitlines() if "95% interval of the ratio" in ln]
    assert len(lines) == 2 and all("3 pairs" in ln for ln in lines)
    assert all(ln.endswith(("met", "missed", "undecided on these runs")) for ln in lines)


def test_bench_offline_coordinates_every_t_h_steps(tmp_path: Path) -> None:
    mod = _load("bench_offline")
    out = tmp_path / "rows.json"
    args = ["--scales", "small", "--maps", "1", "--starts", "1", "--planners", "greedy"]
    assert mod.main([*args, "--t-h", "7", "--out", str(out)]) == 0
    rows = json.loads(out.read_text())
    assert rows and all(r["t_h"] == 7 for r in rows)
    for r in rows:  # a call at step 0 and at every 7th step before the last
        assert len(r["coord_s"]) == -(-r["steps"] // 7), (r["planner"], r["steps"])
    with pytest.raises(SystemExit, match="--t-h"):
        mod.main([*args, "--t-h", "0"])


def test_bench_offline_runs_a_held_out_map_set(tmp_path: Path) -> None:
    mod = _load("bench_offline")
    out = tmp_path / "rows.json"
    args = ["--scales", "small", "--maps", "2", "--starts", "1", "--planners", "greedy"]
    assert mod.main([*args, "--first-map", "30", "--no-search", "--out", str(out)]) == 0
    assert sorted(r["map"] for r in json.loads(out.read_text())) == [30, 31]
    with pytest.raises(SystemExit, match="--first-map"):
        mod.main([*args, "--first-map", "-1"])


@pytest.mark.parametrize(
    "script", ["bench_offline", "bench_real_maps", "bench_search_bounds", "bench_prior_phrasings"]
)
@pytest.mark.parametrize(("text", "why"), [("{", "not JSON"), ("[1]", "must be a JSON object")])
def test_the_scripts_reject_bad_backend_options(
    script: str, text: str, why: str, capsys: pytest.CaptureFixture[str]
) -> None:
    mod = _load(script)
    with pytest.raises(SystemExit):
        mod.main(["--backend-options", text])
    err = capsys.readouterr().err
    assert "--backend-options" in err and why in err, err


def test_bench_search_bounds_prints_both_references(capsys: pytest.CaptureFixture[str]) -> None:
    mod = _load("bench_search_bounds")
    assert mod.main(["--scales", "small", "--no-comres", "--limit", "2"]) == 0
    text = capsys.readouterr().out
    assert "known-map" in text and "known-target" in text and "oracle bound" in text


def test_bench_search_bounds_runs_comres_with_text_and_with_the_region(
    capsys: pytest.CaptureFixture[str],
) -> None:
    mod = _load("bench_search_bounds")
    assert mod.main(["--scales", "small", "--limit", "2"]) == 0
    text = capsys.readouterr().out
    for row in ("comres+prior", "comres-noprior", "comres+region", "prior / no prior"):
        assert row in text
    assert "no interval of the ratio on 2 pairs" in text
    with pytest.raises(SystemExit):
        mod.main(["--backend-options", "[1]"])


def test_the_region_row_gives_the_reasoner_the_region_and_no_text() -> None:
    import numpy as np

    from comres.planners.base import TaskSpec
    from comres.reasoning.prior import ground_task_prior
    from comres.simulation.episode import EpisodeConfig

    mod = _load("bench_search_bounds")
    region = np.zeros((20, 30), bool)
    region[12:16, 20:26] = True
    config = EpisodeConfig(task=TaskSpec(kind="search", prior="deep in the corridor"))
    task = mod.region_as_prior(config, region).task
    assert task.prior is None and len(task.prior_regions) == 1
    weights = ground_task_prior(task, np.full((20, 30), -1, np.int8), [(5, 2)]).weights
    assert weights[13, 22] == 1.0 and weights[11, 22] == weights[13, 19] == 1.0  # walls too
    assert weights[10, 22] == weights[5, 5] == weights[17, 27] == 0.0


def test_bench_baselines_options_take_literals_and_bare_strings() -> None:
    mod = _load("bench_baselines")
    got = mod._options(["aep-dvc:gain=area", "hungarian:costs='geodesic'", "aep-dvc:k=3"])
    assert got == {"aep-dvc": {"gain": "area", "k": 3}, "hungarian": {"costs": "geodesic"}}
    assert mod._options(["x:y={[1]: 2}"]) == {"x": {"y": "{[1]: 2}"}}  # no literal: a string
    for bad in ("aep-dvc", "aep-dvc:gain", ":gain=area", "aep-dvc:=area"):
        with pytest.raises(SystemExit, match="planner:key=value"):
            mod._options([bad])


def test_the_detours_are_split_by_where_the_first_robot_there_lost_them() -> None:
    """A hand-made walk: one step away and one back in the first plan, a pause in the
    corridor, a pause in the likely region, otherwise straight to the cell that sees the
    target; the other robot started two steps nearer and never moves."""
    from dataclasses import dataclass, field, replace

    import numpy as np

    from comres.benchmark.oracle import geodesic_steps
    from comres.world.world import World

    mod = _load("bench_offline")
    arr = np.ones((8, 20), int)
    arr[1:7, 1:19] = 0
    world = replace(World.from_array(arr), corridor_rows=(1, 4))
    could_see = np.zeros(arr.shape, bool)
    could_see[6, 18] = True
    region = np.zeros(arr.shape, bool)
    region[4:7, 10:19] = True
    starts = [(2, 2), (2, 4)]
    dist = geodesic_steps(arr == 0, [(6, 18)])

    walk = [(2, 1), (2, 2), (2, 2)]  # away and back (first plan), then a pause (corridor)
    paused_in_region = False
    while walk[-1] != (6, 18):
        r, c = walk[-1]
        if region[r, c] and not paused_in_region:
            walk.append((r, c))
            paused_in_region = True
            continue
        steps = [(r + dr, c + dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1) if dr or dc]
        walk.append(min((p for p in steps if arr[p] == 0), key=lambda p: dist[p]))

    @dataclass
    class _Robot:
        position: tuple[int, int]
        on_fallback: bool = False
        waypoints: list[int] = field(default_factory=lambda: [1])

    @dataclass
    class _Sim:
        robots: list[_Robot]
        step: int = 0

    watch = mod._SearchWatch(could_see, region, starts)
    sim = _Sim([_Robot(starts[0]), _Robot(starts[1])])
    for k, cell in enumerate(walk, start=1):
        sim.robots[0].position, sim.step = cell, k
        watch.on_step(sim)
    assert watch.first == len(walk) and watch.finder == 0
    parts = watch.detours(world, 2)
    assert parts == {
        "head_start": 2,
        "first_plan": 2,
        "corridor": 1,
        "region": 1,
        "elsewhere": 0,
    }
    assert int(dist[starts[1]]) + sum(parts.values()) == watch.first


def test_bench_tour_horizon_pairs_the_two_horizons_per_case(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    mod = _load("bench_tour_horizon")
    out = tmp_path / "rows.json"
    args = ["--maps", "1", "--starts", "1", "--out", str(out)]
    assert mod.main([*args, "--cases", "small:3:explore:10,small:2:explore:50"]) == 0
    text = capsys.readouterr().out
    assert "horizon 60" in text and "auto picks 20" in text and "auto picks 60" in text
    rows = json.loads(out.read_text())
    assert sorted((r["t_h"], r["horizon"]) for r in rows) == [
        (10, 20),
        (10, 60),
        (50, 60),
        (50, 60),
    ]
    assert all(r["map"] == 30 for r in rows)  # held out from the maps the rule was read from
    assert (
        mod.short_horizon(1) == 20 and mod.short_horizon(25) == 35 and mod.short_horizon(90) == 60
    )
    with pytest.raises(SystemExit, match="--cases"):
        mod.main([*args, "--cases", "small:3:explore"])
    with pytest.raises(SystemExit, match="--cases"):
        mod.main([*args, "--cases", "tiny:3:explore:10"])


def test_bench_real_maps_takes_a_period_and_reasoner_options(
    capsys: pytest.CaptureFixture[str],
) -> None:
    maps = Path("/work/shared/maps")
    if not (maps / "aws_small_house" / "map.yaml").is_file():
        pytest.skip(f"{maps} is not present")
    mod = _load("bench_real_maps")
    args = ["--maps", str(maps), "--only", "aws_small", "--robots", "3", "--seeds", "0"]
    args += ["--planners", "comres", "--t-h", "10"]
    for opts in ('{"tour_horizon": 60}', '{"tour_horizon": 20}'):
        assert mod.main([*args, "--backend-options", opts]) == 0
        lines = [ln for ln in capsys.readouterr().out.splitlines() if "aws_small_house" in ln]
        assert len(lines) == 2 and "steps [" in lines[1]  # the load line and one result line
    with pytest.raises(SystemExit, match="--t-h"):
        mod.main([*args[:-1], "0"])


def test_bench_prior_phrasings_pairs_every_wording_with_the_papers(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    mod = _load("bench_prior_phrasings")
    out = tmp_path / "rows.json"
    args = ["--scales", "small", "--maps", "1", "--starts", "1", "--out", str(out)]
    assert mod.main([*args, "--priors", "reordered|the object is red|no prior"]) == 0
    text = capsys.readouterr().out
    rows = json.loads(out.read_text())
    # the paper's wording is always run: it is what the others are paired with
    assert [r["prior"] for r in rows] == ["paper", "reordered", "the object is red", "no prior"]
    assert "covers 100% of the region, 100% of it inside" in text  # the paper's own region
    assert "[rejected]" in text and "[no prior]" in text
    paper = next(r for r in rows if r["prior"] == "paper")
    assert paper["ok"] and paper["grounding"] == [1.0, 1.0]
    assert next(r for r in rows if r["prior"] == "no prior")["text"] == ""
    # --versus names the row the differences are paired with, run even when not listed
    assert mod.main([*args, "--priors", "ranked", "--versus", "either side"]) == 0
    text = capsys.readouterr().out
    assert [r["prior"] for r in json.loads(out.read_text())] == ["either side", "ranked"]
    assert "vs either side   +0.0 ±" in text and "vs paper" not in text
    with pytest.raises(SystemExit, match="--scales"):
        mod.main(["--scales", "tiny"])
