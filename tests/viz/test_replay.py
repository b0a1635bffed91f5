"""Episode recorder, raster frames, GIF/MP4 writers and the HTML payload."""

from __future__ import annotations

import base64
import json
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from comres.planners.base import Plan, PlanDiagnostics, TaskSpec
from comres.planners.registry import make_planner
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.viz.replay import (
    ROBOT_COLOURS,
    EpisodeRecorder,
    _extract_calls,
    mp4_available,
    render_frame,
    write_gif,
    write_mp4,
    write_replay,
)
from comres.viz.replay_html import episode_payload, write_html
from comres.world.cells import UNKNOWN
from comres.world.generator import generate_building


class _Spy:
    """Wraps a recorder and keeps the simulator and every plan handed to on_plan."""

    def __init__(self, rec: EpisodeRecorder) -> None:
        self.rec = rec
        self.sim: Any = None
        self.plans: list[tuple[int, dict[int, list[tuple[int, int]]]]] = []
        self.positions: list[list[tuple[int, int]]] = []

    def on_start(self, sim: Any) -> None:
        self.sim = sim
        self.rec.on_start(sim)
        self.positions.append([r.position for r in sim.robots])

    def on_step(self, sim: Any) -> None:
        self.rec.on_step(sim)
        self.positions.append([r.position for r in sim.robots])

    def on_plan(self, sim: Any, inp: Any, plan: Plan) -> None:
        self.rec.on_plan(sim, inp, plan)
        self.plans.append((inp.step, {k: list(v) for k, v in plan.waypoints.items()}))


@pytest.fixture(scope="module")
def episode() -> tuple[EpisodeRecorder, _Spy, Any]:
    world = generate_building("small", 0)
    rec = EpisodeRecorder()
    spy = _Spy(rec)
    cfg = EpisodeConfig(task=TaskSpec("explore"), n_robots=2, seed=0, max_steps=400)
    res = run_episode(world, make_planner("greedy"), cfg, observer=spy)
    return rec, spy, res


def test_recorder_frames_match_the_simulation(episode: tuple[EpisodeRecorder, _Spy, Any]) -> None:
    rec, spy, res = episode
    assert rec.n_frames == res.steps + 1
    pos = rec.positions_array()
    assert pos.shape == (res.steps + 1, 2, 2)
    assert [tuple(map(int, p)) for p in pos[0]] == [tuple(s) for s in res.starts]
    assert np.array_equal(pos, np.array(spy.positions))
    # the known map grows monotonically and ends equal to the simulator's union
    prev = rec.known_map(0) != UNKNOWN
    for k in range(1, rec.n_frames, 17):
        cur = rec.known_map(k) != UNKNOWN
        assert (cur | prev).sum() == cur.sum()
        prev = cur
    assert np.array_equal(rec.known_map(rec.n_frames - 1) != UNKNOWN, spy.sim.known_union)
    known = rec.known_map(rec.n_frames - 1)
    assert np.array_equal(known[known != UNKNOWN], spy.sim.world.ground_truth[known != UNKNOWN])
    # one record per coordination step, waypoints as handed over
    assert [p.step for p in rec.plans] == [s for s, _ in spy.plans]
    assert [p.step for p in rec.plans][:2] == [0, 50]
    assert [p.waypoints for p in rec.plans] == [w for _, w in spy.plans]
    assert all(p.skeleton.dtype == np.int32 and p.skeleton.size > 0 for p in rec.plans)
    assert rec.plan_at(49) is rec.plans[0] and rec.plan_at(50) is rec.plans[1]


def test_marker_lands_on_the_robot_cell(episode: tuple[EpisodeRecorder, _Spy, Any]) -> None:
    rec, _, _ = episode
    frame = 30
    img = render_frame(rec, frame, scale=8, layers=())
    h, w = rec.ground_truth.shape  # type: ignore[union-attr]
    assert img.shape == (h * 8, w * 8, 3)
    for i, (r, c) in enumerate(rec.positions_array()[frame]):
        centre = img[int(r) * 8 + 4, int(c) * 8 + 4]
        assert tuple(int(v) for v in centre) == ROBOT_COLOURS[i]


def test_gif_round_trip_and_formats(
    tmp_path: Path, episode: tuple[EpisodeRecorder, _Spy, Any]
) -> None:
    rec, _, _ = episode
    gif = write_gif(rec, tmp_path / "a.gif", max_frames=12, scale=3)
    with Image.open(gif) as im:
        assert im.n_frames == 12
        assert im.size == (rec.ground_truth.shape[1] * 3, rec.ground_truth.shape[0] * 3)  # type: ignore[union-attr]
        im.seek(11)
        last = np.asarray(im.convert("RGB"))
    assert len(np.unique(last.reshape(-1, 3), axis=0)) > 4
    paths = write_replay(rec, tmp_path / "out", formats=["html", "gif"])
    assert [p.name for p in paths] == ["replay.html", "replay.gif"]
    assert all(p.stat().st_size > 1000 for p in paths)
    with pytest.raises(ValueError, match="unknown replay format"):
        write_replay(rec, tmp_path / "out", formats=["avi"])
    with pytest.raises(ValueError, match="nothing to replay"):
        write_replay(EpisodeRecorder(), tmp_path / "none")


def test_mp4_needs_a_plugin(tmp_path: Path, episode: tuple[EpisodeRecorder, _Spy, Any]) -> None:
    rec, _, _ = episode
    if mp4_available():
        p = write_mp4(rec, tmp_path / "a.mp4", max_frames=10, scale=5)
        assert p.read_bytes()[4:8] == b"ftyp" and p.stat().st_size > 1000
    else:
        with pytest.raises(ValueError, match="pip install imageio-ffmpeg"):
            write_mp4(rec, tmp_path / "a.mp4")
        with pytest.raises(ValueError, match="ffmpeg plugin"):
            write_replay(rec, tmp_path, formats=["mp4"])
        assert [p.suffix for p in write_replay(rec, tmp_path / "d")] == [".html", ".gif"]


def test_html_is_self_contained_and_lossless(
    tmp_path: Path, episode: tuple[EpisodeRecorder, _Spy, Any]
) -> None:
    rec, _, _ = episode
    page = write_html(rec, tmp_path / "r.html").read_text(encoding="utf-8")
    assert not re.search(r"https?://", page)
    assert "<script src" not in page and "<link" not in page and "@import" not in page
    m = re.search(r'<script id="episode" type="application/json">(.*?)</script>', page, re.S)
    assert m is not None
    data = json.loads(m.group(1))
    fk = np.frombuffer(base64.b64decode(data["firstKnown"]), dtype="<i4")
    assert np.array_equal(fk.reshape(rec.first_known.shape), rec.first_known)  # type: ignore[union-attr]
    pos = np.frombuffer(base64.b64decode(data["positions"]), dtype="<i2")
    assert np.array_equal(pos.reshape(-1, 2, 2), rec.positions_array())
    assert data["meta"]["frames"] == rec.n_frames and len(data["plans"]) == len(rec.plans)
    assert data == episode_payload(rec)


def test_call_extraction_accepts_several_shapes() -> None:
    png = b"\x89PNG\r\n\x1a\nfake"
    diag = PlanDiagnostics()
    diag.calls = [{"image_png": png, "prompt": "P1", "answer": "A1", "attempt": 1}]  # type: ignore[attr-defined]
    calls = _extract_calls(Plan(diagnostics=diag), 7)
    assert [(c.step, c.prompt, c.answer, c.image_png) for c in calls] == [(7, "P1", "A1", png)]

    class Req:
        text = "P2"
        image_png = base64.b64encode(png).decode()
        attempt = 2

    class Resp:
        text = "A2"

    plan = Plan()
    plan.exchanges = [(Req(), Resp())]  # type: ignore[attr-defined]
    (c,) = _extract_calls(plan, 3)
    assert (c.prompt, c.answer, c.attempt, c.image_png) == ("P2", "A2", 2, png)
    assert _extract_calls(Plan(), 0) == []


def test_comres_calls_and_prior_are_recorded(tmp_path: Path) -> None:
    world = generate_building("small", 1)
    planner = make_planner("comres", backend="offline")
    rec = EpisodeRecorder()
    task = TaskSpec("search", prior="the object is deep in the corridor")
    cfg = EpisodeConfig(task=task, n_robots=2, seed=2, max_steps=60)
    run_episode(world, planner, cfg, observer=rec)
    calls = rec.all_calls()
    assert calls, "the offline COMRES planner makes one call per coordination step"
    first = calls[0]
    assert first.image_png is not None and first.image_png.startswith(b"\x89PNG")
    assert first.prompt.startswith("You coordinate") and first.answer.strip().startswith("{")
    assert rec.plans[0].prior_weights is not None
    page = write_html(rec, tmp_path / "c.html").read_text(encoding="utf-8")
    assert "data:image/png;base64," in page
    assert json.dumps(first.prompt)[1:40] in page.replace("<\\/", "</")
