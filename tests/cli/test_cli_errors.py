"""Bad input to any command is one line on stderr and exit code 2, never a traceback."""

from __future__ import annotations

from pathlib import Path

import pytest

from comres.cli.main import main


def _one_line_error(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err.strip()
    assert err and "\n" not in err and "Traceback" not in err
    return err


@pytest.mark.parametrize(
    ("argv", "flag"),
    [
        (["run", "--planner", "greedy", "--max-steps", "2", "--out", "{f}"], "--out"),
        (["run", "--planner", "greedy", "--max-steps", "2", "--replay", "{f}"], "--replay"),
        (["render", "--out", "{f}"], "--out"),
        (["bench", "quick", "--out", "{f}"], "--out"),
        (["report", "{d}", "--out", "{f}"], "--out"),
    ],
)
def test_an_output_folder_that_is_a_file(
    argv: list[str], flag: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    afile = tmp_path / "afile"
    afile.write_text("")
    argv = [a.format(f=afile, d=tmp_path) for a in argv]
    assert main(argv) == 2
    err = _one_line_error(capsys)
    assert f"{flag} {afile} exists and is not a directory" in err
    assert afile.read_text() == ""


def test_an_output_folder_below_a_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    afile = tmp_path / "afile"
    afile.write_text("")
    out = afile / "sub"
    assert main(["run", "--planner", "greedy", "--max-steps", "2", "--out", str(out)]) == 2
    err = _one_line_error(capsys)
    assert str(out) in err and "not a directory" in err


@pytest.mark.parametrize(
    "exc",
    [
        PermissionError(13, "Permission denied", "/some/where"),
        FileExistsError(17, "File exists", "/some/where"),
        IsADirectoryError(21, "Is a directory", "/some/where"),
        NotADirectoryError(20, "Not a directory", "/some/where"),
        FileNotFoundError(2, "No such file or directory", "/some/where"),
    ],
)
def test_path_errors_from_deep_inside_are_bad_input(
    exc: OSError, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import comres.cli.report_cmd as report_cmd

    def fail(args: object) -> int:
        raise exc

    monkeypatch.setattr(report_cmd, "run", fail)
    assert main(["report", "x", "--out", "y"]) == 2
    err = _one_line_error(capsys)
    assert err == f"comres report: error: {exc.strerror}: /some/where"


def test_a_database_error_is_bad_input(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import sqlite3

    import comres.cli.report_cmd as report_cmd

    def fail(args: object) -> int:
        raise sqlite3.DatabaseError("file is not a database")

    monkeypatch.setattr(report_cmd, "run", fail)
    assert main(["report", "x", "--out", "y"]) == 2
    assert "file is not a database" in _one_line_error(capsys)


BROKEN_YAML = "a: [1\nb: 2\n"


@pytest.mark.parametrize(
    "argv",
    [
        ["run", "--task", "search", "--prior-regions", "{f}"],
        ["render", "--prior-regions", "{f}", "--out", "{d}"],
        ["bench", "{f}", "--out", "{d}"],
    ],
)
def test_a_broken_yaml_file_is_one_line(
    argv: list[str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text(BROKEN_YAML)
    argv = [a.format(f=bad, d=tmp_path / "out") for a in argv]
    assert main(argv) == 2
    err = _one_line_error(capsys)
    assert "cannot parse" in err and str(bad) in err and "line 2, column 2" in err


@pytest.mark.parametrize(
    ("argv", "said"),
    [
        (["--target", "-1,5", "--task", "search"], "target (-1, 5) lies outside the 60x60 map"),
        (["--start", "-3,4"], "start 0 (-3, 4) lies outside the 60x60 map"),
    ],
)
def test_a_negative_cell_is_named_not_taken_for_an_option(
    argv: list[str], said: str, capsys: pytest.CaptureFixture[str]
) -> None:
    # argparse alone reads "-1,5" as an unknown option: "expected one argument"
    assert main(["run", "--planner", "greedy", "--max-steps", "2", *argv]) == 2
    assert said in _one_line_error(capsys)


def test_a_prior_text_after_a_double_dash_is_left_alone() -> None:
    from comres.cli.main import _glue_negative_cells

    argv = ["run", "--prior", "x", "--", "--target", "-1,5"]
    assert _glue_negative_cells(argv) == argv
    assert _glue_negative_cells(["run", "--target", "-1,5"]) == ["run", "--target=-1,5"]
    assert _glue_negative_cells(["run", "--target", "1,5"]) == ["run", "--target", "1,5"]
