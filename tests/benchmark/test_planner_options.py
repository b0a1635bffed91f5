"""Planner options are checked before any episode runs: a typo is a user error (exit 2)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from comres.benchmark.config import parse_experiment
from comres.benchmark.executor import check_planner_options, resolve_planners
from comres.cli.main import main


def _experiment(options: dict) -> dict:
    return {
        "name": "opts",
        "maps": [{"scale": "small", "generated": {"seeds": [0]}, "horizon": 5}],
        "scenarios": {"starts_per_map": 1},
        "tasks": [{"kind": "explore"}, {"kind": "search", "prior": "the bottom rooms"}],
        "planners": [{"name": "c", "planner": "comres", "options": options}],
    }


@pytest.mark.parametrize(
    ("options", "message"),
    [({"bogus": 1}, "bogus"), ({"view": "nonsense"}, "nonsense")],
)
def test_bad_options_name_the_entry_before_any_episode(options: dict, message: str) -> None:
    cfg = parse_experiment(_experiment(options))
    entries, _ = resolve_planners(cfg)
    with pytest.raises(ValueError, match=f"planner 'c' \\(explore\\).*{message}"):
        check_planner_options(cfg, entries)


def test_a_recording_cassette_does_not_hide_a_bad_option(tmp_path: Path) -> None:
    cfg = parse_experiment(
        _experiment({"backend": "offline", "retires": 2, "cassette": str(tmp_path / "c.jsonl")})
    )
    entries, _ = resolve_planners(cfg)
    with pytest.raises(ValueError, match=r"planner 'c' \(explore\).*retires"):
        check_planner_options(cfg, entries)
    assert not (tmp_path / "c.jsonl").exists()  # the check records nothing


def test_bench_with_bad_options_exits_2_and_writes_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    exp = tmp_path / "opts.yaml"
    exp.write_text(yaml.safe_dump(_experiment({"bogus": 1})))
    out = tmp_path / "out"
    assert main(["bench", str(exp), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "bogus" in err
    assert not out.exists()  # nothing registered: the corrected file runs into the same folder
    exp.write_text(yaml.safe_dump(_experiment({"view": "full"})))
    assert main(["bench", str(exp), "--out", str(out), "--no-report"]) == 0


def test_a_relative_cassette_is_read_next_to_the_experiment_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from comres.benchmark.config import load_experiment

    data = _experiment({"backend": "replay", "cassette": "rec/run.jsonl"})
    data["planners"][0]["task_options"] = {"search": {"cassette": "other.jsonl"}}
    for folder in ("a", "b"):
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "opts.yaml").write_text(yaml.safe_dump(data))
    monkeypatch.chdir(tmp_path)  # not the experiment's folder
    a = load_experiment(tmp_path / "a" / "opts.yaml")
    entry = a.planner_entries()[0]
    assert entry.options_for("explore")["cassette"] == str(tmp_path / "a" / "rec" / "run.jsonl")
    assert entry.options_for("search")["cassette"] == str(tmp_path / "a" / "other.jsonl")
    # a moved experiment folder resumes: the cassette enters the hash by its name
    assert load_experiment(tmp_path / "b" / "opts.yaml").config_hash() == a.config_hash()
