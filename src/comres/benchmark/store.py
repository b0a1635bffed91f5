"""Episode results in SQLite (standard library): one row per episode, resumable.

Tables
------
``experiments``
    name, canonical config JSON, config hash, report layout.
``scenarios``
    one row per (experiment, map, start): starts, headings, target and the oracle bound.
``episodes``
    one row per episode, primary key ``(experiment, planner, task, map, start, repeat)``; the
    summary columns plus the full :class:`~comres.simulation.config.EpisodeResult` as
    zlib-compressed JSON (``result``).
``failures``
    one row per failed attempt of an episode, with the traceback; failed episodes are retried
    by ``--resume`` (:meth:`ResultStore.failures` gives one row per episode still failing).

Every episode is written in its own transaction as soon as it ends (WAL journal), so killing a
run at any moment loses at most the episodes in flight; the primary key makes a duplicate row
impossible. Only the parent process writes.
"""

from __future__ import annotations

import json
import sqlite3
import time
import zlib
from collections.abc import Iterable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from comres.benchmark.identity import code_version

__all__ = [
    "EPISODE_COLUMNS",
    "KEY_COLUMNS",
    "TIMING_COLUMNS",
    "ResultStore",
    "deterministic_view",
]

KEY_COLUMNS = ("experiment", "planner", "task", "map", "start", "repeat")
#: Columns that measure wall time and so differ between otherwise identical runs.
TIMING_COLUMNS = (
    "coordination_seconds_mean",
    "coordination_seconds_max",
    "wall_seconds",
    "created",
)
EPISODE_COLUMNS = (
    *KEY_COLUMNS,
    "scale",
    "planner_name",
    "seed",
    "n_robots",
    "success",
    "censored",
    "steps",
    "horizon",
    "coverage",
    "coverage_reference",
    "path_total",
    "path_max",
    "n_coordination",
    "coordination_seconds_mean",
    "coordination_seconds_max",
    "model_calls",
    "retries",
    "repairs",
    "fallbacks",
    "plan_fallbacks",
    "dropped_waypoints",
    "wall_seconds",
    "result",
    "created",
)

_SCHEMA = """
CREATE TABLE IF NOT EXISTS experiments (
    name TEXT PRIMARY KEY,
    config TEXT NOT NULL,
    config_hash TEXT NOT NULL,
    layout TEXT NOT NULL,
    baseline TEXT,
    created REAL NOT NULL,
    code TEXT
);
CREATE TABLE IF NOT EXISTS scenarios (
    experiment TEXT NOT NULL,
    map TEXT NOT NULL,
    start INTEGER NOT NULL,
    scale TEXT NOT NULL,
    seed INTEGER NOT NULL,
    n_robots INTEGER NOT NULL,
    horizon INTEGER NOT NULL,
    starts TEXT NOT NULL,
    headings TEXT NOT NULL,
    target TEXT,
    oracle_steps INTEGER,
    PRIMARY KEY (experiment, map, start)
);
CREATE TABLE IF NOT EXISTS episodes (
    experiment TEXT NOT NULL,
    planner TEXT NOT NULL,
    task TEXT NOT NULL,
    map TEXT NOT NULL,
    start INTEGER NOT NULL,
    repeat INTEGER NOT NULL,
    scale TEXT NOT NULL,
    planner_name TEXT NOT NULL,
    seed INTEGER NOT NULL,
    n_robots INTEGER NOT NULL,
    success INTEGER NOT NULL,
    censored INTEGER NOT NULL,
    steps INTEGER NOT NULL,
    horizon INTEGER NOT NULL,
    coverage REAL,
    coverage_reference REAL,
    path_total REAL,
    path_max REAL,
    n_coordination INTEGER,
    coordination_seconds_mean REAL,
    coordination_seconds_max REAL,
    model_calls INTEGER,
    retries INTEGER,
    repairs INTEGER,
    fallbacks INTEGER,
    plan_fallbacks INTEGER,
    dropped_waypoints INTEGER,
    wall_seconds REAL,
    result BLOB,
    created REAL NOT NULL,
    PRIMARY KEY (experiment, planner, task, map, start, repeat)
);
CREATE TABLE IF NOT EXISTS runs (
    experiment TEXT NOT NULL,
    code TEXT NOT NULL,
    started REAL NOT NULL
);
CREATE TABLE IF NOT EXISTS failures (
    experiment TEXT NOT NULL,
    planner TEXT NOT NULL,
    task TEXT NOT NULL,
    map TEXT NOT NULL,
    start INTEGER NOT NULL,
    repeat INTEGER NOT NULL,
    error TEXT NOT NULL,
    traceback TEXT,
    created REAL NOT NULL
);
"""


#: Tables a results database holds (``runs`` came later and is optional).
_REQUIRED_TABLES = frozenset({"experiments", "scenarios", "episodes", "failures"})


def _pack(obj: Any) -> bytes:
    return zlib.compress(json.dumps(obj, separators=(",", ":")).encode(), 6)


def _unpack(blob: bytes | None) -> Any:
    return None if blob is None else json.loads(zlib.decompress(blob))


def deterministic_view(row: dict[str, Any]) -> dict[str, Any]:
    """A row without wall-time fields (columns and inside the result), for identity checks."""
    out = {k: v for k, v in row.items() if k not in TIMING_COLUMNS and k != "result"}
    res = row.get("result")
    if isinstance(res, dict):
        out["result"] = {
            k: v
            for k, v in res.items()
            if k not in ("coordination_seconds", "coordination_seconds_mean", "wall_seconds")
            and "latency" not in k
        }
    return out


class ResultStore:
    """The results database of one output folder.

    Parameters
    ----------
    path : str or Path
        SQLite file, created with its parent folder when missing.
    """

    def __init__(self, path: str | Path, *, _read_only: bool = False) -> None:
        self.path = Path(path)
        if _read_only:  # see open_existing: the file is never written, not even its journal
            # without a -wal file no benchmark is writing it: immutable leaves no -wal/-shm
            # files behind (mode=ro alone creates them) and reads in a read-only folder too
            wal = self.path.with_name(self.path.name + "-wal")
            mode = "mode=ro" if wal.exists() else "mode=ro&immutable=1"
            uri = f"{self.path.resolve().as_uri()}?{mode}"
            self._db = sqlite3.connect(uri, uri=True, isolation_level=None, timeout=30.0)
            self._db.row_factory = sqlite3.Row
            return
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._db = sqlite3.connect(str(self.path), isolation_level=None, timeout=30.0)
        self._db.row_factory = sqlite3.Row
        self._db.execute("PRAGMA journal_mode=WAL")
        self._db.execute("PRAGMA synchronous=NORMAL")
        for stmt in _SCHEMA.strip().split(";"):
            if stmt.strip():
                self._db.execute(stmt)

    @classmethod
    def open_existing(cls, path: str | Path) -> ResultStore:
        """Open an existing results database read-only (for reports): nothing is created or
        converted, and a WAL database that a running benchmark writes is read as it stands.

        Raises
        ------
        ValueError
            When there is no such file, or it is not a results database.
        """
        p = Path(path)
        if p.is_dir():
            p = p / "results.sqlite"
        if not p.is_file():
            raise ValueError(f"no results database at {p}")
        store = cls(p, _read_only=True)
        try:
            tables = {r[0] for r in store._db.execute("SELECT name FROM sqlite_master")}
            problem = "no table " + ", ".join(sorted(_REQUIRED_TABLES - tables))
        except sqlite3.OperationalError as exc:  # e.g. a WAL database in a read-only folder
            store.close()
            raise ValueError(f"cannot read {p}: {exc}") from None
        except sqlite3.DatabaseError as exc:
            tables, problem = set(), str(exc)
        if _REQUIRED_TABLES - tables:
            store.close()
            raise ValueError(f"{p} is not a results database ({problem})")
        return store

    def close(self) -> None:
        """Close the connection."""
        self._db.close()

    def __enter__(self) -> ResultStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @contextmanager
    def _tx(self) -> Iterator[sqlite3.Connection]:
        self._db.execute("BEGIN IMMEDIATE")
        try:
            yield self._db
        except BaseException:
            self._db.execute("ROLLBACK")
            raise
        self._db.execute("COMMIT")

    # ------------------------------------------------------------------ experiments
    def register_experiment(
        self,
        name: str,
        config: dict[str, Any],
        config_hash: str,
        layout: str,
        baseline: str | None,
        *,
        resume: bool,
        legacy_hash: str | None = None,
    ) -> str | None:
        """Record an experiment, refusing to mix configurations in one database.

        Every call is logged in the ``runs`` table with the code version
        (:func:`code_version`). An experiment registered with ``legacy_hash`` (the same
        configuration hashed the older way) is the same experiment. On a match the stored
        configuration, hash, layout and baseline become the given ones, so that an edit of
        what only presents the results (the description, the layout, the baseline, the order
        of the planners) reaches the report.

        Returns
        -------
        str or None
            A warning when an earlier run of this experiment used another code version.

        Raises
        ------
        ValueError
            When the experiment exists with another configuration, or has episodes and
            ``resume`` is False.
        """
        code = code_version()
        cur = self._db.execute(
            "SELECT config_hash FROM experiments WHERE name = ?", (name,)
        ).fetchone()
        warning = None
        if cur is not None:
            if cur["config_hash"] not in (config_hash, legacy_hash):
                raise ValueError(
                    f"{self.path} already holds experiment {name!r} run with another "
                    f"configuration (hash {cur['config_hash']} vs {config_hash}); "
                    "use a new --out folder (a database written before descriptions, layout, "
                    "baseline and planner order left the hash takes edits of those only "
                    "after one --resume with them unchanged)"
                )
            n = self.count_episodes(name)
            if n and not resume:
                raise ValueError(
                    f"{self.path} already holds {n} episodes of {name!r}; pass --resume to "
                    "continue it or choose a new --out folder"
                )
            old = {
                r[0] for r in self._db.execute("SELECT code FROM runs WHERE experiment=?", (name,))
            }
            if old and old != {code}:
                warning = (
                    f"experiment {name!r} was started with code {', '.join(sorted(old))} and "
                    f"continues with {code}: rows may not be comparable"
                )
            with self._tx() as db:
                db.execute(
                    "UPDATE experiments SET config = ?, config_hash = ?, layout = ?, "
                    "baseline = ? WHERE name = ?",
                    (json.dumps(config, sort_keys=True), config_hash, layout, baseline, name),
                )
                db.execute("INSERT INTO runs VALUES (?, ?, ?)", (name, code, time.time()))
            return warning
        with self._tx() as db:
            db.execute(
                "INSERT INTO experiments VALUES (?, ?, ?, ?, ?, ?, ?)",
                (
                    name,
                    json.dumps(config, sort_keys=True),
                    config_hash,
                    layout,
                    baseline,
                    time.time(),
                    code,
                ),
            )
            db.execute("INSERT INTO runs VALUES (?, ?, ?)", (name, code, time.time()))
        return None

    def code_versions(self, experiment: str) -> list[str]:
        """Distinct code versions that wrote this experiment, in first-use order."""
        try:
            rows = self._db.execute(
                "SELECT code, MIN(started) AS t FROM runs WHERE experiment=? "
                "GROUP BY code ORDER BY t",
                (experiment,),
            ).fetchall()
        except sqlite3.OperationalError as exc:
            if "no such table" in str(exc):  # a database older than the runs table
                return []
            raise
        return [r[0] for r in rows]

    def experiments(self) -> list[dict[str, Any]]:
        """Every experiment, config parsed."""
        rows = self._db.execute("SELECT * FROM experiments ORDER BY created").fetchall()
        return [{**dict(r), "config": json.loads(r["config"])} for r in rows]

    # -------------------------------------------------------------------- scenarios
    def save_scenarios(self, experiment: str, rows: Iterable[dict[str, Any]]) -> None:
        """Insert scenario rows (idempotent; an existing row must match)."""
        with self._tx() as db:
            for r in rows:
                vals = (
                    experiment,
                    r["map"],
                    r["start"],
                    r["scale"],
                    r["seed"],
                    r["n_robots"],
                    r["horizon"],
                    json.dumps(r["starts"]),
                    json.dumps(r["headings"]),
                    json.dumps(r["target"]),
                    r["oracle_steps"],
                )
                old = db.execute(
                    "SELECT starts, target FROM scenarios WHERE experiment=? AND map=? AND start=?",
                    (experiment, r["map"], r["start"]),
                ).fetchone()
                if old is None:
                    db.execute("INSERT INTO scenarios VALUES (?,?,?,?,?,?,?,?,?,?,?)", vals)
                elif (old["starts"], old["target"]) != (vals[7], vals[9]):
                    raise ValueError(
                        f"scenario {r['map']}#{r['start']} differs from the stored one: the "
                        "maps or sampling changed since this database was written"
                    )

    def scenarios(self, experiment: str) -> list[dict[str, Any]]:
        """Scenario rows of one experiment."""
        rows = self._db.execute(
            "SELECT * FROM scenarios WHERE experiment=? ORDER BY map, start", (experiment,)
        ).fetchall()
        out = []
        for r in rows:
            d = dict(r)
            for k in ("starts", "headings", "target"):
                d[k] = json.loads(d[k]) if d[k] is not None else None
            out.append(d)
        return out

    # --------------------------------------------------------------------- episodes
    def done_keys(self, experiment: str) -> set[tuple[Any, ...]]:
        """Keys ``(planner, task, map, start, repeat)`` already stored."""
        rows = self._db.execute(
            "SELECT planner, task, map, start, repeat FROM episodes WHERE experiment=?",
            (experiment,),
        ).fetchall()
        return {tuple(r) for r in rows}

    def count_episodes(self, experiment: str | None = None) -> int:
        """Number of stored episodes."""
        if experiment is None:
            return int(self._db.execute("SELECT COUNT(*) FROM episodes").fetchone()[0])
        return int(
            self._db.execute(
                "SELECT COUNT(*) FROM episodes WHERE experiment=?", (experiment,)
            ).fetchone()[0]
        )

    def add_episode(self, row: dict[str, Any]) -> None:
        """Write one episode in its own transaction.

        Raises
        ------
        ValueError
            If a row with the same key exists (never written twice).
        """
        vals: list[Any] = []
        for col in EPISODE_COLUMNS:
            if col == "result":
                vals.append(_pack(row.get("result")))
            elif col == "created":
                vals.append(row.get("created", time.time()))
            else:
                vals.append(row.get(col))
        marks = ",".join("?" * len(EPISODE_COLUMNS))
        try:
            with self._tx() as db:
                db.execute(
                    f"INSERT INTO episodes ({','.join(EPISODE_COLUMNS)}) VALUES ({marks})", vals
                )
        except sqlite3.IntegrityError as exc:
            key = tuple(row.get(k) for k in KEY_COLUMNS)
            raise ValueError(f"episode {key} is already stored ({exc})") from None

    def add_failure(self, key: Sequence[Any], error: str, traceback: str | None) -> None:
        """Record an episode that raised (retried on ``--resume``)."""
        with self._tx() as db:
            db.execute(
                "INSERT INTO failures VALUES (?,?,?,?,?,?,?,?,?)",
                (*key, error, traceback, time.time()),
            )

    def failures(self, experiment: str | None = None) -> list[dict[str, Any]]:
        """Episodes still failing: one row per key with no stored episode, in key order.

        ``--resume`` retries a failed episode and records every attempt; the row is the latest
        attempt's (error, traceback, created) plus ``attempts``, the number of attempts.
        """
        keys = ", ".join(f"f.{k}" for k in KEY_COLUMNS)
        where = "e.steps IS NULL" + (" AND f.experiment=?" if experiment is not None else "")
        sql = (
            "SELECT * FROM (SELECT f.*, "
            f"COUNT(*) OVER (PARTITION BY {keys}) AS attempts, "
            f"ROW_NUMBER() OVER (PARTITION BY {keys} ORDER BY f.created DESC, f.rowid DESC) "
            "AS latest FROM failures f LEFT JOIN episodes e USING "
            f"({', '.join(KEY_COLUMNS)}) WHERE {where}) WHERE latest = 1 "
            f"ORDER BY {', '.join(KEY_COLUMNS)}"
        )
        args: tuple[Any, ...] = (experiment,) if experiment is not None else ()
        rows = [dict(r) for r in self._db.execute(sql, args).fetchall()]
        for r in rows:
            del r["latest"]
        return rows

    def episodes(
        self, experiment: str | None = None, *, with_result: bool = False
    ) -> list[dict[str, Any]]:
        """Episode rows in key order; ``with_result`` decodes the full result JSON."""
        cols = [c for c in EPISODE_COLUMNS if with_result or c != "result"]
        sql = f"SELECT {','.join(cols)} FROM episodes"
        args: tuple[Any, ...] = ()
        if experiment is not None:
            sql += " WHERE experiment=?"
            args = (experiment,)
        sql += " ORDER BY " + ",".join(KEY_COLUMNS)
        out = []
        for r in self._db.execute(sql, args).fetchall():
            d = dict(r)
            if with_result:
                d["result"] = _unpack(d["result"])
            out.append(d)
        return out
