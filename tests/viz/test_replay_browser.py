"""The HTML replay in headless Chromium: no console errors, the slider moves, a real screenshot.

Chromium is Debian's ``chromium`` package. When it is missing, the session fixture installs it
with ``apt-get`` (root only); if that is impossible the tests are skipped with the reason.
The page has a ``#selftest`` hook that moves the slider and writes a JSON report into the DOM,
read back with ``--dump-dom`` after a virtual-time budget (no driver, no network).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from comres.planners.base import TaskSpec
from comres.planners.registry import make_planner
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.viz.replay import EpisodeRecorder
from comres.viz.replay_html import write_html
from comres.world.generator import generate_building

_NAMES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--hide-scrollbars",
    "--mute-audio",
    "--enable-logging=stderr",
    "--v=0",
]


def _find() -> str | None:
    for n in _NAMES:
        exe = shutil.which(n)
        if exe:
            return exe
    return None


@pytest.fixture(scope="session")
def chromium() -> str:
    exe = _find()
    if exe:
        return exe
    if not hasattr(os, "geteuid") or os.geteuid() != 0 or shutil.which("apt-get") is None:
        pytest.skip("chromium is not installed and cannot be installed here (needs root + apt-get)")
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    cmd = ["apt-get", "install", "-y", "--no-install-recommends", "chromium"]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=1200, env=env)
        if r.returncode != 0:
            subprocess.run(["apt-get", "update"], capture_output=True, timeout=600, env=env)
            r = subprocess.run(cmd, capture_output=True, text=True, timeout=1200, env=env)
    except (OSError, subprocess.TimeoutExpired) as exc:
        pytest.skip(f"installing chromium failed: {exc}")
    exe = _find()
    if exe is None:
        tail = (r.stderr or r.stdout).strip().splitlines()[-1:] or ["no output"]
        pytest.skip(f"installing chromium with apt-get failed: {tail[0]}")
    return exe


@pytest.fixture(scope="module")
def replay_page(tmp_path_factory: pytest.TempPathFactory) -> Path:
    world = generate_building("small", 3)
    rec = EpisodeRecorder()
    task = TaskSpec("search", prior="the object is deep in the corridor")
    cfg = EpisodeConfig(task=task, n_robots=2, seed=4, max_steps=120)
    run_episode(world, make_planner("comres", backend="offline"), cfg, observer=rec)
    assert rec.all_calls()
    return write_html(rec, tmp_path_factory.mktemp("replay") / "replay.html")


def _run(exe: str, tmp: Path, *args: str) -> subprocess.CompletedProcess[str]:
    profile = tmp / "profile"
    profile.mkdir(exist_ok=True)
    cmd = [exe, *_FLAGS, f"--user-data-dir={profile}", "--virtual-time-budget=5000", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120)


def test_replay_loads_and_slider_moves_the_frame(
    chromium: str, replay_page: Path, tmp_path: Path
) -> None:
    r = _run(chromium, tmp_path, "--dump-dom", replay_page.as_uri() + "#selftest")
    assert r.returncode == 0, r.stderr[-2000:]
    m = re.search(r'<pre id="selftest-report">(.*?)</pre>', r.stdout, re.S)
    assert m is not None, "the page's script did not run (no self-test report in the DOM)"
    report = json.loads(m.group(1).replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">"))
    assert report["ready"] is True
    assert report["errors"] == []
    console_errors = [ln for ln in r.stderr.splitlines() if "CONSOLE" in ln and "Uncaught" in ln]
    assert console_errors == []
    assert report["frameBefore"] == 0
    assert report["frameAfter"] == report["sliderMax"] > 0
    assert report["dataFrame"] == str(report["frameAfter"])
    assert report["before"]["sum"] != report["after"]["sum"]  # the canvas changed
    assert report["after"]["nonWhite"] > report["before"]["nonWhite"]  # more map is known
    assert report["calls"] >= 1 and report["images"] >= 1  # model call image/prompt/answer
    # every layer toggle changes the canvas and toggling back restores it
    assert report["layersToggle"] == {
        k: True for k in ("gt", "known", "frontiers", "skeleton", "paths", "plans", "prior")
    }


def test_replay_screenshot_is_not_empty(chromium: str, replay_page: Path, tmp_path: Path) -> None:
    shot = tmp_path / "shot.png"
    r = _run(
        chromium, tmp_path, "--window-size=1200,900", f"--screenshot={shot}", replay_page.as_uri()
    )
    assert r.returncode == 0, r.stderr[-2000:]
    assert shot.is_file() and shot.stat().st_size > 2000
    with Image.open(shot) as im:
        arr = np.asarray(im.convert("RGB"))
    assert arr.shape[:2] == (900, 1200)
    colours = np.unique(arr.reshape(-1, 3)[::7], axis=0)
    assert len(colours) > 20  # map, robots, text: far from a blank page
    assert (arr.min(axis=2) < 40).mean() > 0.005  # some dark pixels (walls, text)
