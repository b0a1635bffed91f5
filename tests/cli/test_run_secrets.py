"""A password inside a base URL is never written to a result file or a results database."""

from __future__ import annotations

from pathlib import Path

import pytest

from comres.benchmark.config import parse_experiment
from comres.cli.main import main

SECRET = "PW2SECRET"
URL = f"http://bob:{SECRET}@127.0.0.1:9/v1"  # nothing listens: every call fails fast


def _files_holding(folder: Path, text: str) -> list[Path]:
    return [p for p in folder.rglob("*") if p.is_file() and text.encode() in p.read_bytes()]


def test_run_result_json_has_no_url_password(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "run"
    args = ["run", "--planner", "comres", "--backend", "openai", "--base-url", URL]
    code = main([*args, "--retries", "0", "--max-steps", "2", "--out", str(out)])
    assert code == 1  # the step limit, with the fallback controller driving
    assert (out / "result.json").exists()
    assert _files_holding(out, SECRET) == []
    assert "http://127.0.0.1:9/v1" in (out / "result.json").read_text()


def _experiment(url: str) -> dict:
    return {
        "name": "secret",
        "maps": [{"scale": "small", "generated": {"seeds": [0]}, "horizon": 2}],
        "scenarios": {"starts_per_map": 1},
        "tasks": [{"kind": "explore"}],
        "planners": [
            {
                "name": "comres",
                "options": {"backend": "openai", "base_url": url, "retries": 0},
            }
        ],
    }


def test_bench_database_has_no_url_password(tmp_path: Path) -> None:
    import yaml

    exp = tmp_path / "secret.yaml"
    exp.write_text(yaml.safe_dump(_experiment(URL)))
    out = tmp_path / "bench"
    main(["bench", str(exp), "--out", str(out), "--workers", "1", "--no-report"])
    assert (out / "results.sqlite").exists()
    assert _files_holding(out, SECRET) == []
    # the credentials do not change what was run: the same hash as without them
    plain = parse_experiment(_experiment("http://127.0.0.1:9/v1"))
    assert parse_experiment(_experiment(URL)).config_hash() == plain.config_hash()
