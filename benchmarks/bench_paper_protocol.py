"""Wall time of a benchmark protocol on this machine, and a kill-and-resume check.

Usage::

    python benchmarks/bench_paper_protocol.py --out /tmp/paper                # time `paper`
    python benchmarks/bench_paper_protocol.py --out /tmp/p2 --kill-after 120 \\
        --compare /tmp/paper                                                  # kill, resume, diff

It runs ``comres bench PROTOCOL --out OUT`` as a subprocess (its own process group) and prints
the wall seconds, episodes and episodes per second, plus the 1-minute load average before and
after (other users of the machine slow it down). With ``--kill-after S`` the run is killed with
SIGKILL (the whole process group, workers included) after S seconds, then resumed with
``--resume``; the script reports the episodes stored at the kill, checks that no key is stored
twice and, with ``--compare DIR``, that the resumed table equals DIR's table byte for byte.
"""

from __future__ import annotations

import argparse
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path


def _count(db: Path) -> tuple[int, int]:
    with sqlite3.connect(db) as con:
        n = con.execute("SELECT COUNT(*) FROM episodes").fetchone()[0]
        keys = con.execute(
            "SELECT COUNT(*) FROM (SELECT DISTINCT experiment, planner, task, map, start, repeat "
            "FROM episodes)"
        ).fetchone()[0]
    return int(n), int(keys)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--protocol", default="paper")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--planners", default=None)
    ap.add_argument("--kill-after", type=float, default=None)
    ap.add_argument("--compare", type=Path, default=None)
    a = ap.parse_args()
    cmd = [
        sys.executable,
        "-m",
        "comres.cli.main",
        "bench",
        a.protocol,
        "--out",
        str(a.out),
        "--no-progress",
    ]
    if a.workers:
        cmd += ["--workers", str(a.workers)]
    if a.planners:
        cmd += ["--planners", a.planners]
    print(f"machine: {os.cpu_count()} CPUs, load average before {os.getloadavg()}")
    t0 = time.perf_counter()
    if a.kill_after is None:
        subprocess.run(cmd, check=True)
    else:
        proc = subprocess.Popen([*cmd, "--no-report"], start_new_session=True)
        try:
            proc.wait(timeout=a.kill_after)
            print("finished before the kill")
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            n, keys = _count(a.out / "results.sqlite")
            print(f"killed after {a.kill_after:.0f} s with {n} episodes stored ({keys} keys)")
        subprocess.run([*cmd, "--resume"], check=True)
    wall = time.perf_counter() - t0
    n, keys = _count(a.out / "results.sqlite")
    print(f"load average after {os.getloadavg()}")
    print(
        f"{a.protocol}: {n} episodes ({keys} distinct keys) in {wall:.1f} s wall "
        f"= {wall / 60:.1f} min, {n / wall:.2f} episodes/s"
    )
    if n != keys:
        print("DUPLICATE ROWS")
        return 1
    if a.compare is not None:
        mine = (a.out / f"{a.protocol}.md").read_text()
        ref = (a.compare / f"{a.protocol}.md").read_text()
        print("table identical to", a.compare, ":", mine == ref)
        return 0 if mine == ref else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
