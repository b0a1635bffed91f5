"""``comres report`` reads a results database and never changes the file it is given."""

from __future__ import annotations

import hashlib
import sqlite3
from pathlib import Path

import pytest

from comres.cli.main import main

TINY = """\
name: tiny
maps: [{scale: small, generated: {seeds: [3]}, horizon: 200}]
scenarios: {starts_per_map: 1}
tasks: [{kind: explore}]
planners: [greedy]
"""


@pytest.fixture(scope="module")
def bench_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("bench")
    (root / "tiny.yaml").write_text(TINY)
    out = root / "out"
    argv = ["bench", str(root / "tiny.yaml"), "--out", str(out), "--workers", "1"]
    assert main([*argv, "--no-progress", "--no-report"]) == 0
    return out


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.mark.parametrize("content", [b"", b"a,b\n1,2\n"])
def test_a_file_that_is_no_database_is_left_alone(
    content: bytes, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    afile = tmp_path / "afile"
    afile.write_bytes(content)
    assert main(["report", str(afile), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip()
    assert "is not a results database" in err and str(afile) in err and "\n" not in err
    assert afile.read_bytes() == content  # not turned into an SQLite database
    assert sorted(p.name for p in tmp_path.iterdir()) == ["afile"]  # no -wal, no report folder


def test_another_sqlite_database_is_left_alone(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    db = tmp_path / "other.db"
    with sqlite3.connect(db) as con:
        con.execute("CREATE TABLE t (x)")
    con.close()
    before = _digest(db)
    assert main(["report", str(db), "--out", str(tmp_path / "r")]) == 2
    assert "no table" in capsys.readouterr().err
    assert _digest(db) == before
    with sqlite3.connect(db) as con:
        tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master")}
    con.close()
    assert tables == {"t"}


def test_a_results_folder_is_reported_without_changing_it(
    bench_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    db = bench_dir / "results.sqlite"
    before = _digest(db)
    assert main(["report", str(bench_dir), "--out", str(tmp_path / "r"), "--no-plots"]) == 0
    assert (tmp_path / "r" / "tiny.md").is_file()
    assert _digest(db) == before


def test_a_database_being_written_is_read_with_its_wal(
    bench_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import shutil

    from comres.benchmark.store import ResultStore

    live = tmp_path / "live"
    live.mkdir()
    shutil.copy(bench_dir / "results.sqlite", live / "results.sqlite")
    writer = ResultStore(live / "results.sqlite")  # a running benchmark keeps it open
    writer._db.execute("PRAGMA wal_autocheckpoint=0")  # new rows stay in the WAL file
    row = writer.episodes("tiny", with_result=True)[0]
    writer.add_episode({**row, "repeat": 1})
    try:
        assert (live / "results.sqlite-wal").stat().st_size > 0
        with ResultStore.open_existing(live) as reader:
            assert reader.count_episodes("tiny") == 2
        assert main(["report", str(live), "--out", str(tmp_path / "r"), "--no-plots"]) == 0
        writer.add_episode({**row, "repeat": 2})  # the writer is not blocked by the reader
    finally:
        writer.close()


def test_a_copied_database_is_reported_without_side_files(
    bench_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A database no benchmark is writing (no -wal file) is read as immutable: no -wal or -shm
    file appears beside it."""
    folder = tmp_path / "copy"
    folder.mkdir()
    src = sqlite3.connect(bench_dir / "results.sqlite")
    dst = sqlite3.connect(folder / "results.sqlite")
    src.backup(dst)
    src.close()
    dst.close()
    assert main(["report", str(folder), "--out", str(tmp_path / "r"), "--no-plots"]) == 0
    assert sorted(p.name for p in folder.iterdir()) == ["results.sqlite"]


def test_a_refused_report_leaves_no_empty_folder(
    bench_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "r"
    assert main(["report", str(bench_dir), "--out", str(out), "--baseline", "nosuch"]) == 2
    assert "baseline 'nosuch' has no episodes" in capsys.readouterr().err
    assert not out.exists()
