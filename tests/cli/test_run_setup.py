"""``comres run`` options, starts and targets on map files, and ``comres render`` agreeing."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from comres.cli.main import main


def _json_run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, dict]:
    code = main(["run", "--planner", "greedy", "--json", "--no-progress", *argv])
    return code, json.loads(capsys.readouterr().out)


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
