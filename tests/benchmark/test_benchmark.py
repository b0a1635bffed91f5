"""Benchmark: config validation, scenarios, store/resume, executors, report, oracle."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from comres.benchmark.config import load_experiment, parse_experiment
from comres.benchmark.executor import make_jobs, resolve_planners, run_experiment
from comres.benchmark.oracle import geodesic_steps, oracle_search_steps, target_visibility_mask
from comres.benchmark.protocols import PROTOCOLS, builtin_protocol
from comres.benchmark.report import write_report
from comres.benchmark.scenarios import build_scenarios, load_maps, prior_region_mask
from comres.benchmark.store import ResultStore, deterministic_view
from comres.world.world import World

PRIOR = "the object is likely located deep in the corridor and within the bottom rooms"


def tiny(name: str = "tiny", planners: list[str] | None = None, starts: int = 2) -> dict:
    return {
        "name": name,
        "maps": [{"scale": "small", "generated": {"seeds": [3]}, "horizon": 300}],
        "scenarios": {"starts_per_map": starts},
        "tasks": [
            {"kind": "explore"},
            {"kind": "search", "prior": PRIOR, "target_region": "prior"},
        ],
        "planners": planners or ["greedy", "aep-dvc"],
        "baseline": "greedy",
    }


def table(out: Path, name: str) -> str:
    write_report(out, out, plots=False)
    return (out / f"{name}.md").read_text()


# ------------------------------------------------------------------------------ config
@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"maps": []}, "maps"),
        ({"maps": [{"scale": "small"}]}, "exactly one of"),
        ({"maps": [{"scale": "small", "generated": {}, "files": ["a.npy"]}]}, "exactly one of"),
        ({"maps": [{"scale": "office", "files": ["a.npy"]}]}, "set 'robots'"),
        ({"planners": ["greedy", "greedy"]}, "unique"),
        ({"tasks": [{"kind": "search", "target_region": "prior"}]}, "needs a 'prior'"),
        ({"tasks": [{"kind": "fly"}]}, "tasks.0.kind"),
        ({"colour": "red"}, "colour"),
        ({"scenarios": {"starts_per_map": 0}}, "starts_per_map"),
        ({"horizon": {"small": 0}}, "horizon"),
    ],
)
def test_config_errors_name_the_field(change: dict, message: str) -> None:
    data = {**tiny(), **change}
    with pytest.raises(ValueError, match=message):
        parse_experiment(data)


def test_yaml_and_toml_files_load_the_same(tmp_path: Path) -> None:
    (tmp_path / "e.yaml").write_text(
        textwrap.dedent(
            """
            name: e
            maps: [{scale: small, generated: {count: 2}}]
            tasks: [{kind: explore}]
            planners: [greedy]
            """
        )
    )
    (tmp_path / "e.toml").write_text(
        textwrap.dedent(
            """
            name = "e"
            planners = ["greedy"]
            [[maps]]
            scale = "small"
            generated = {count = 2}
            [[tasks]]
            kind = "explore"
            """
        )
    )
    a, b = load_experiment(tmp_path / "e.yaml"), load_experiment(tmp_path / "e.toml")
    assert a.config_hash() == b.config_hash()
    (tmp_path / "e.json").write_text("{}")
    with pytest.raises(ValueError, match="must end in"):
        load_experiment(tmp_path / "e.json")


def test_builtin_protocols_validate() -> None:
    for name in PROTOCOLS:
        cfg = builtin_protocol(name)
        assert cfg.name == name
    paper = builtin_protocol("paper")
    assert [g.scale for g in paper.maps] == ["small", "medium", "large"]
    assert paper.scenarios.starts_per_map == 10
    assert {t.kind for t in paper.tasks} == {"explore", "search"}
    with pytest.raises(ValueError, match="unknown protocol"):
        builtin_protocol("nope")


def test_missing_planner_is_a_clear_error() -> None:
    cfg = parse_experiment(tiny(planners=["greedy", "no-such-planner"]))
    with pytest.raises(ValueError, match="no-such-planner"):
        resolve_planners(cfg)
    ok, skipped = resolve_planners(cfg.model_copy(update={"skip_missing_planners": True}))
    assert [e.name for e in ok] == ["greedy"] and skipped == ["no-such-planner"]


# --------------------------------------------------------------------------- scenarios
def test_scenarios_are_shared_valid_and_seeded() -> None:
    cfg = parse_experiment(tiny(starts=4))
    maps = load_maps(cfg)
    sc = build_scenarios(cfg, maps)
    assert sc == build_scenarios(cfg, load_maps(cfg))  # deterministic
    world = maps[0].world
    region = prior_region_mask(world, PRIOR, sc[0].starts)
    for s in sc:
        assert s.target is not None and world.reachable[s.target]
        assert all(world.reachable[p] for p in s.starts)
        assert len(set(s.starts)) == len(s.starts) == 2
        assert s.oracle_steps is not None and s.oracle_steps > 0
    # targets lie in the bottom rooms (rows below the corridor), deep along the corridor
    c1 = world.corridor_rows[1]
    assert all(s.target[0] >= c1 for s in sc)
    assert region[:, : world.shape[1] // 3].sum() == 0
    entries, _ = resolve_planners(cfg)
    jobs = make_jobs(cfg, maps, sc, entries)
    by_scn: dict = {}
    for j in jobs:
        if j.task["kind"] == "search":
            by_scn.setdefault((j.map_id, j.start), set()).add(
                (j.starts, j.headings, j.target, j.seed)
            )
    assert all(len(v) == 1 for v in by_scn.values())  # every planner sees the same inputs


def test_paper_directory_layout(tmp_path: Path) -> None:
    d = tmp_path / "small_map"
    d.mkdir()
    arr = np.ones((12, 20), dtype=np.int64)
    arr[4:8, :] = 0
    arr[8:11, 12:18] = 0
    arr[8, 14] = 0
    for i in range(2):
        np.save(d / f"generated_small_map_{i}.npy", arr)
    (d / "initial_pos.csv").write_text("y,x\n5,1\n6,3\n")
    (d / "interested_points.csv").write_text("y,x\n9,15\n0,0\n")
    cfg = parse_experiment(
        {
            **tiny(),
            "maps": [
                {
                    "scale": "small",
                    "paper_dir": {"path": str(d), "starts": "reference", "targets": "reference"},
                }
            ],
        }
    )
    maps = load_maps(cfg)
    assert [m.map_id for m in maps] == ["generated_small_map_0", "generated_small_map_1"]
    sc = build_scenarios(cfg, maps)
    assert all(s.starts == ((5, 1), (6, 3)) for s in sc)
    assert all(s.target == (9, 15) for s in sc)  # (0, 0) is never observable: skipped
    bad = {**tiny(), "maps": [{"scale": "small", "paper_dir": str(tmp_path / "none")}]}
    with pytest.raises(ValueError, match="does not exist"):
        load_maps(parse_experiment(bad))


# ------------------------------------------------------------------------------ oracle
def test_oracle_open_room_and_wall() -> None:
    arr = np.zeros((21, 41), dtype=np.int64)
    arr[:, 20] = 1  # a wall splitting the room, with one gap at the top
    arr[0, 20] = 0
    world = World.from_array(arr)
    assert oracle_search_steps(world, [(10, 5)], (10, 12), sensor_range=10) == 0
    assert oracle_search_steps(world, [(10, 0)], (10, 15), sensor_range=10) == 5
    vis = target_visibility_mask(world, (10, 30), sensor_range=10)
    assert not vis[:, :20].any()  # never through the wall
    steps = oracle_search_steps(world, [(10, 0)], (10, 30), sensor_range=10)
    d = geodesic_steps(world.free, [(10, 0)])
    assert steps == int(d[vis].min()) and steps > 20


def test_scenario_oracle_follows_the_teams_top_speed() -> None:
    slow = parse_experiment(tiny())
    fast = parse_experiment({**tiny(), "team": {"v_max": 3}})
    maps = load_maps(slow)
    a, b = build_scenarios(slow, maps), build_scenarios(fast, maps)
    pairs = [(x.oracle_steps, y.oracle_steps) for x, y in zip(a, b, strict=True) if x.target]
    assert pairs and all(y == -(-x // 3) for x, y in pairs)
    assert any(y < x for x, y in pairs)


def test_oracle_counts_steps_at_each_robots_top_speed() -> None:
    """A robot making 3 moves a step needs a third of the steps; the bound takes the best
    robot of a mixed team, and bad speeds are an error."""
    world = World.from_array(np.zeros((21, 41), dtype=np.int64))
    assert oracle_search_steps(world, [(10, 0)], (10, 15), speeds=2) == 3  # 5 moves
    assert oracle_search_steps(world, [(10, 0)], (10, 15), speeds=[3]) == 2
    # the slow robot is nearer (4 moves = 4 steps), the fast one farther (5 moves = 2 steps)
    assert oracle_search_steps(world, [(10, 1), (10, 0)], (10, 15), speeds=[1, 3]) == 2
    assert oracle_search_steps(world, [(10, 1), (10, 0)], (10, 15), speeds=[1, 1]) == 4
    with pytest.raises(ValueError, match="speeds"):
        oracle_search_steps(world, [(10, 1), (10, 0)], (10, 15), speeds=[1])


# -------------------------------------------------------------- running, resume, report
@pytest.fixture(scope="module")
def serial_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("serial")
    run_experiment(parse_experiment(tiny()), out, workers=1, progress=False)
    return out


def test_rows_and_oracle_bound(serial_run: Path) -> None:
    with ResultStore.open_existing(serial_run) as st:
        eps = st.episodes("tiny")
        scn = {(s["map"], s["start"]): s["oracle_steps"] for s in st.scenarios("tiny")}
    assert len(eps) == 2 * 2 * 2  # planners x tasks x starts
    for e in eps:
        if e["task"] == "search":
            assert e["steps"] >= scn[(e["map"], e["start"])]


def test_pool_gives_identical_rows(serial_run: Path, tmp_path: Path) -> None:
    run_experiment(parse_experiment(tiny()), tmp_path, workers=2, progress=False)
    with ResultStore.open_existing(serial_run) as a, ResultStore.open_existing(tmp_path) as b:
        ra = [deterministic_view(r) for r in a.episodes("tiny", with_result=True)]
        rb = [deterministic_view(r) for r in b.episodes("tiny", with_result=True)]
    assert ra == rb


def test_interrupted_then_resumed_matches(serial_run: Path, tmp_path: Path) -> None:
    cfg = parse_experiment(tiny())
    s1 = run_experiment(cfg, tmp_path, workers=1, progress=False, max_episodes=3)
    assert s1.done == 3
    with pytest.raises(ValueError, match="--resume"):
        run_experiment(cfg, tmp_path, workers=1, progress=False)
    s2 = run_experiment(cfg, tmp_path, workers=2, progress=False, resume=True)
    assert (s2.skipped, s2.done) == (3, 5)
    assert table(tmp_path, "tiny") == table(serial_run, "tiny")
    s3 = run_experiment(cfg, tmp_path, workers=1, progress=False, resume=True)
    assert s3.done == 0
    with ResultStore.open_existing(tmp_path) as st:
        assert st.count_episodes() == 8
    changed = parse_experiment({**tiny(), "seed": 5})
    with pytest.raises(ValueError, match="another configuration"):
        run_experiment(changed, tmp_path, workers=1, progress=False, resume=True)


def test_editing_only_the_presentation_keeps_resume(tmp_path: Path) -> None:
    """Description, layout, baseline and planner order do not change what was run: the
    hash stays, --resume continues, and the report follows the edit."""
    cfg = parse_experiment(tiny())
    run_experiment(cfg, tmp_path, workers=1, progress=False, max_episodes=3)
    edited = parse_experiment(
        {
            **tiny(planners=["aep-dvc", "greedy"]),
            "description": "now with words",
            "layout": "table2",
            "baseline": "aep-dvc",
        }
    )
    assert edited.config_hash() == cfg.config_hash()
    assert edited.legacy_config_hash() != cfg.legacy_config_hash()
    s = run_experiment(edited, tmp_path, workers=1, progress=False, resume=True)
    assert (s.skipped, s.done) == (3, 5)
    with ResultStore.open_existing(tmp_path) as st:
        (exp,) = st.experiments()
    assert (exp["layout"], exp["baseline"]) == ("table2", "aep-dvc")
    assert exp["config"]["description"] == "now with words"


def test_soft_penalties_reach_the_episodes_and_only_a_change_enters_the_hash() -> None:
    """``soft_penalties: false`` reaches every episode's simulator configuration and changes
    the hash; the default leaves the hash as it was before the field existed."""
    from comres.benchmark.executor import episode_config
    from comres.benchmark.identity import canonical_config, digest

    cfg = parse_experiment(tiny())
    before = {k: v for k, v in cfg.model_dump(mode="json").items() if k != "soft_penalties"}
    assert cfg.legacy_config_hash() == digest(canonical_config(before))
    assert parse_experiment({**tiny(), "soft_penalties": True}).config_hash() == cfg.config_hash()
    off = parse_experiment({**tiny(), "soft_penalties": False})
    assert off.config_hash() != cfg.config_hash()
    for c, want in ((cfg, True), (off, False)):
        maps = load_maps(c)
        entries, _ = resolve_planners(c)
        jobs = make_jobs(c, maps, build_scenarios(c, maps), entries)
        assert {episode_config(j).soft_penalties for j in jobs} == {want}


def test_a_database_hashed_the_older_way_still_resumes(tmp_path: Path) -> None:
    cfg = parse_experiment(tiny())
    with ResultStore(tmp_path / "results.sqlite") as st:
        st.register_experiment(
            cfg.name, {}, cfg.legacy_config_hash(), cfg.layout, cfg.baseline, resume=False
        )
    s = run_experiment(cfg, tmp_path, workers=1, progress=False, resume=True)
    assert s.done == 8
    with ResultStore.open_existing(tmp_path) as st:
        (exp,) = st.experiments()
    assert exp["config_hash"] == cfg.config_hash()  # migrated to the present hash
    other = parse_experiment({**tiny(), "seed": 5})
    with ResultStore(tmp_path / "x.sqlite") as st:
        st.register_experiment(
            cfg.name, {}, cfg.legacy_config_hash(), cfg.layout, cfg.baseline, resume=False
        )
        with pytest.raises(ValueError, match="another configuration"):
            st.register_experiment(
                other.name,
                {},
                other.config_hash(),
                other.layout,
                other.baseline,
                resume=True,
                legacy_hash=other.legacy_config_hash(),
            )


def test_killed_process_resumes_without_duplicates(serial_run: Path, tmp_path: Path) -> None:
    exp = tmp_path / "tiny.json"
    exp.write_text(json.dumps(tiny()))
    cfg_file = tmp_path / "tiny.yaml"  # the CLI takes YAML/TOML; JSON is valid YAML
    cfg_file.write_text(exp.read_text())
    out = tmp_path / "out"
    cmd = [
        sys.executable,
        "-m",
        "comres.cli.main",
        "bench",
        str(cfg_file),
        "--out",
        str(out),
        "--workers",
        "2",
        "--no-progress",
        "--no-report",
    ]
    proc = subprocess.Popen(
        cmd, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    db = out / "results.sqlite"
    deadline = time.monotonic() + 60
    n = 0
    while time.monotonic() < deadline and proc.poll() is None:
        if db.exists():
            try:
                with sqlite3.connect(db) as con:
                    n = con.execute("SELECT COUNT(*) FROM episodes").fetchone()[0]
            except sqlite3.OperationalError:
                n = 0
            if n >= 2:
                break
        time.sleep(0.02)
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    resume = [*cmd[:-4], "--workers", "1", "--no-progress", "--no-report", "--resume"]
    res = subprocess.run(resume, capture_output=True, text=True, check=False)
    assert res.returncode == 0, res.stderr
    with sqlite3.connect(db) as con:
        keys = con.execute("SELECT planner, task, map, start, repeat FROM episodes").fetchall()
    assert len(keys) == len(set(keys)) == 8
    assert table(out, "tiny") == table(serial_run, "tiny")


def test_report_files(serial_run: Path, tmp_path: Path) -> None:
    files = write_report(serial_run, tmp_path, html_page=True)
    names = {f.name for f in files}
    for want in (
        "report.md",
        "tiny.md",
        "tiny.tex",
        "tiny.csv",
        "tiny_summary.csv",
        "tiny_episodes.csv",
        "tiny_coverage_explore.png",
        "tiny_steps_search.png",
        "report.html",
    ):
        assert want in names and (tmp_path / want).stat().st_size > 0
    md = (tmp_path / "tiny.md").read_text()
    assert "oracle (lower bound)" in md and "greedy" in md and "±" in md
    assert r"\pm" in (tmp_path / "tiny.tex").read_text()
    with pytest.raises(ValueError, match="baseline"):
        write_report(serial_run, tmp_path, baseline="nobody", plots=False)


def test_ray_missing_is_a_clear_error(tmp_path: Path) -> None:
    try:
        import ray  # noqa: F401
    except ImportError:
        with pytest.raises(ValueError, match=r"comres\[ray\]"):
            run_experiment(parse_experiment(tiny()), tmp_path, executor="ray", progress=False)
    else:
        pytest.skip("ray is installed")


def test_cli_bench_and_report(tmp_path: Path, serial_run: Path) -> None:
    from comres.cli.main import main

    assert main(["bench", "nope", "--out", str(tmp_path)]) == 2
    assert main(["bench", "quick", "--dump-config"]) == 0
    assert main(["report", str(serial_run), "--out", str(tmp_path / "r"), "--no-plots"]) == 0
    assert (tmp_path / "r" / "tiny.md").exists()


def _row(planner: str, task: str, start: int, steps: int, censored: int = 0) -> dict:
    return {
        "experiment": "x",
        "planner": planner,
        "task": task,
        "scale": "medium",
        "map": "m",
        "start": start,
        "repeat": 0,
        "steps": steps,
        "success": 1 - censored,
        "censored": censored,
    }


def test_statistics_improvement_and_layouts() -> None:
    from comres.benchmark.report import ORACLE, build_table, summarize

    eps = [_row("base", "search", i, s) for i, s in enumerate((100, 120, 140))]
    eps += [_row("new", "search", i, s) for i, s in enumerate((90, 100, 130))]
    eps += [_row("new", "explore", 0, 300, censored=1), _row("new", "explore", 1, 200)]
    scn = [
        {"experiment": "x", "map": "m", "start": i, "scale": "medium", "oracle_steps": o}
        for i, o in enumerate((50, 50, 70))
    ]
    stats = summarize(eps, scn, baseline="base", cycles={("new", "explore", "medium"): [0.5, 1.5]})
    by = {(s.planner, s.task): s for s in stats}
    new = by[("new", "search")]
    assert new.n_pairs == 3
    assert new.improvement_pct == pytest.approx(100 * (120 - 320 / 3) / 120)
    assert new.oracle_ratio == pytest.approx(np.mean([90 / 50, 100 / 50, 130 / 70]))
    assert new.ci_low < new.mean < new.ci_high
    assert by[("new", "explore")].censored == 1 and by[("new", "explore")].success_rate == 0.5
    assert by[(ORACLE, "search")].mean == pytest.approx(170 / 3)
    header, rows, _ = build_table(stats, "table2", ["base", "new"])
    assert header == ["Method", "Explore", "Search", "Comp. (ms)"]
    assert (
        rows[1][0] == "new"
        and rows[1][1].endswith("(1 cens.)")
        and rows[1][3] == "1000.00 ± 707.11"
    )
    header, rows, _ = build_table(stats, "table3", ["new", "base"])
    assert header[0] == "Configuration" and [r[0] for r in rows] == ["new", "base", ORACLE]


def test_heterogeneous_team() -> None:
    data = {**tiny(), "team": [{"sensor_range": 6}, {"sensor_range": 12, "fov": 2.0}]}
    cfg = parse_experiment(data)
    maps = load_maps(cfg)
    sc = build_scenarios(cfg, maps)
    entries, _ = resolve_planners(cfg)
    job = make_jobs(cfg, maps, sc, entries)[0]
    assert [t["sensor_range"] for t in job.team] == [6, 12] and cfg.max_sensor_range == 12
    bad = {**data, "maps": [{**tiny()["maps"][0], "robots": 3}]}
    with pytest.raises(ValueError, match="team lists 2"):
        load_maps(parse_experiment(bad))


def test_benchmark_prior_rule_agrees_with_the_grounder() -> None:
    from comres.reasoning.prior import ground_prior

    cfg = parse_experiment(tiny())
    world = load_maps(cfg)[0].world
    starts = build_scenarios(cfg, load_maps(cfg))[0].starts
    known = np.where(world.free, 0, 100).astype(np.int8)
    weights = ground_prior(PRIOR, known, tuple(starts), corridor_hint=world.corridor_rows).weights
    grounded = world.reachable & (weights >= 0.5 * weights.max())
    local = prior_region_mask(world, PRIOR, starts)
    rows = np.nonzero(local)[0]
    assert local.any() and rows.min() >= world.corridor_rows[1]  # bottom rooms only
    assert np.nonzero(local)[1].mean() > np.nonzero(world.reachable)[1].mean()  # deep half
    assert (local & grounded).sum() >= 0.8 * grounded.sum()  # the grounder is the stricter
    assert prior_region_mask(world, "gibberish words", starts).sum() == world.reachable.sum()


class _FakeRay:
    """Synchronous stand-in with the few Ray calls the executor uses (Ray is not installed)."""

    def __init__(self) -> None:
        self.inited: dict | None = None

    def is_initialized(self) -> bool:
        return self.inited is not None

    def init(self, **kw: object) -> None:
        self.inited = dict(kw)

    def put(self, obj: object) -> object:
        return obj

    def remote(self, **opts: object):
        def deco(fn):
            class _R:
                @staticmethod
                def remote(*args: object) -> object:
                    return fn(*args)

            return _R

        return deco

    def wait(self, refs: list, num_returns: int = 1) -> tuple[list, list]:
        return refs[:num_returns], refs[num_returns:]

    def get(self, ref: object) -> object:
        return ref

    def cancel(self, ref: object) -> None:
        pass


def test_ray_executor_plumbing(
    monkeypatch: pytest.MonkeyPatch, serial_run: Path, tmp_path: Path
) -> None:
    fake = _FakeRay()
    monkeypatch.setitem(sys.modules, "ray", fake)
    run_experiment(
        parse_experiment(tiny()), tmp_path, executor="ray", address="auto", progress=False
    )
    assert fake.inited is not None and fake.inited["address"] == "auto"
    with ResultStore.open_existing(serial_run) as a, ResultStore.open_existing(tmp_path) as b:
        ra = [deterministic_view(r) for r in a.episodes("tiny", with_result=True)]
        rb = [deterministic_view(r) for r in b.episodes("tiny", with_result=True)]
    assert ra == rb


def test_moved_experiment_folder_resumes_but_a_changed_map_does_not(tmp_path: Path) -> None:
    import shutil

    src = tmp_path / "a"
    (src / "maps").mkdir(parents=True)
    grid = np.zeros((12, 20), np.int8)
    grid[0, :] = grid[-1, :] = grid[:, 0] = grid[:, -1] = 1
    np.save(src / "maps" / "box.npy", grid)
    (src / "e.yaml").write_text(
        "name: e\nplanners: [greedy]\nmaps:\n  - scale: small\n    files: [maps/box.npy]\n"
        "    cell_size: 0.4\n    robots: 1\n    horizon: 80\n"
        "scenarios: {starts_per_map: 1}\ntasks: [{kind: explore}]\n"
    )
    first = load_experiment(src / "e.yaml")
    h0 = first.config_hash()
    run_experiment(first, src / "out", workers=1, progress=False)
    dst = tmp_path / "b"
    shutil.move(src, dst)  # the whole folder, results included, somewhere else
    moved = load_experiment(dst / "e.yaml")
    assert moved.maps[0].files != first.maps[0].files  # absolute paths differ ...
    assert moved.config_hash() == h0  # ... the content does not
    summary = run_experiment(moved, dst / "out", workers=1, progress=False, resume=True)
    assert summary.done == 0 and summary.skipped == summary.total == 1
    grid[5, 5:15] = 1  # the same file name with another map in it
    np.save(dst / "maps" / "box.npy", grid)
    changed = load_experiment(dst / "e.yaml")
    assert changed.config_hash() != h0
    with pytest.raises(ValueError, match="another configuration"):
        run_experiment(changed, dst / "out", workers=1, progress=False, resume=True)


# ------------------------------------------------------------------- structured priors
@pytest.mark.parametrize(
    ("regions", "message"),
    [
        ([{"weight": 1.0}], "exactly one of"),
        ([{"box": [0, 0, 5, 5], "text": "deep"}], "exactly one of"),
        ([{"heatmap": [[1.0]]}], "must be a file path"),
        ([{"box": [1, 2, 3]}], "box must be"),
        ([{"box": [0, 0, 5, 5], "weight": 3}], r"weight must be a number in \[0, 1\]"),
        ([{"box": [0, 0, 5, 5], "wieght": 0.2}], "unknown key"),
    ],
)
def test_prior_region_entries_are_checked(regions: list, message: str) -> None:
    data = tiny()
    data["tasks"] = [{"kind": "search", "prior_regions": regions}]
    with pytest.raises(ValueError, match=message):
        parse_experiment(data)


def test_structured_prior_draws_targets_and_reaches_the_episode(tmp_path: Path) -> None:
    from comres.benchmark.executor import episode_config, make_jobs

    np.save(tmp_path / "far.npy", np.pad(np.ones((60, 20)), ((0, 0), (40, 0))))
    (tmp_path / "e.yaml").write_text(
        textwrap.dedent(
            """
            name: s
            maps: [{scale: small, generated: {seeds: [3]}, horizon: 300}]
            scenarios: {starts_per_map: 3}
            tasks:
              - kind: search
                target_region: prior
                prior_regions: [{name: far, heatmap: far.npy}]
            planners: [greedy]
            """
        )
    )
    cfg = load_experiment(tmp_path / "e.yaml")
    heat = cfg.tasks[0].prior_regions[0]["heatmap"]
    assert heat == str((tmp_path / "far.npy").resolve())
    maps = load_maps(cfg)
    scen = build_scenarios(cfg, maps)
    assert all(s.target is not None and s.target[1] >= 40 for s in scen)  # in the heat map
    job = make_jobs(cfg, maps, scen, cfg.planner_entries())[0]
    assert episode_config(job).task.prior_regions == ({"name": "far", "heatmap": heat},)
    h0 = cfg.config_hash()
    np.save(tmp_path / "far.npy", np.pad(np.ones((60, 30)), ((0, 0), (30, 0))))
    assert load_experiment(tmp_path / "e.yaml").config_hash() != h0  # the content counts


def test_task_region_of_text_is_the_text_rule() -> None:
    from comres.benchmark.config import TaskEntry
    from comres.benchmark.scenarios import task_region_mask

    cfg = parse_experiment(tiny())
    world = load_maps(cfg)[0].world
    starts = build_scenarios(cfg, load_maps(cfg))[0].starts
    task = TaskEntry(kind="search", prior=PRIOR, target_region="prior")
    assert np.array_equal(
        task_region_mask(world, task, starts), prior_region_mask(world, PRIOR, starts)
    )
    both = TaskEntry(kind="search", prior=PRIOR, prior_regions=[{"box": [0, 0, 60, 10]}])
    union = task_region_mask(world, both, starts)
    assert np.array_equal(union[:, 10:], prior_region_mask(world, PRIOR, starts)[:, 10:])
    assert np.array_equal(union[:, :10], world.reachable[:, :10])


def test_a_prior_that_cannot_be_used_stops_the_benchmark(tmp_path: Path) -> None:
    spec = """
        name: s
        maps: [{scale: small, generated: {seeds: [3]}, horizon: 300}]
        scenarios: {starts_per_map: 1}
        tasks: [{kind: search, target_region: prior, prior_regions: [REGION]}]
        planners: [greedy]
        """
    (tmp_path / "e.yaml").write_text(
        textwrap.dedent(spec).replace("REGION", "{heatmap: nosuch.png}")
    )
    with pytest.raises(ValueError, match=r"tasks\.0\.prior_regions\.0: .*nosuch\.png"):
        load_experiment(tmp_path / "e.yaml")
    (tmp_path / "e.yaml").write_text(
        textwrap.dedent(spec).replace("REGION", "{box: [500, 500, 510, 510]}")
    )
    cfg = load_experiment(tmp_path / "e.yaml")
    with pytest.raises(ValueError, match=r"prior_regions\.0 on map .*outside"):
        build_scenarios(cfg, load_maps(cfg))
