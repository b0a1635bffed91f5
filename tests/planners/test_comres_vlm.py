"""The comres planner end to end against a real local server speaking OpenAI chat completions.

Every failure class of the issue is scripted: a valid plan, fenced JSON, prose around JSON,
garbage, out-of-grid / walled / duplicated waypoints, missing and extra robots, 429 then
success, a timeout, a refusal, a truncated answer. Each case checks the calls made, the
repairs counted and that the plan (or the episode) completes.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "reasoning"))

from fake_openai import FakeOpenAI, Reply, completion, error
from reasoning_maps import tiny_input

from comres.planners.base import TaskSpec
from comres.planners.comres_vlm import ComresPlanner
from comres.planners.registry import make_planner
from comres.reasoning.backend import FatalBackendError
from comres.reasoning.replay import ReplayBackend

KEY = "sk-proj-TESTKEY-0123456789abcdefghij"
GOOD = {"0": [[12, 4], [15, 8]], "1": [[3, 25]]}
GOOD_TEXT = json.dumps({"assignments": GOOD})


@pytest.fixture
def server() -> Iterator[FakeOpenAI]:
    srv = FakeOpenAI().start()
    try:
        yield srv
    finally:
        srv.stop()


@pytest.fixture
def waits() -> list[float]:
    return []


def planner(server: FakeOpenAI, waits: list[float], **kw) -> ComresPlanner:
    kw.setdefault("timeout", 5.0)
    return ComresPlanner(backend="openai", base_url=server.base_url, sleep=waits.append, **kw)


def plan_once(server, waits, *replies, inp=None, **kw):
    server.push(*replies)
    p = planner(server, waits, **kw)
    out = p.plan(inp or tiny_input())
    return p, out


def expected_good():
    return {0: [(12, 4), (15, 8)], 1: [(3, 25)]}


@pytest.mark.parametrize(
    "text",
    [
        GOOD_TEXT,
        f"```json\n{GOOD_TEXT}\n```",
        f"Here is my plan for the team:\n\n{GOOD_TEXT}\n\nRobot 0 goes south {{door}}.",
    ],
    ids=["plain", "fenced", "prose"],
)
def test_valid_answers_in_every_wrapping(server, waits, text):
    _, out = plan_once(server, waits, completion(text, prompt_tokens=900, completion_tokens=40))
    d = out.diagnostics
    assert out.waypoints == expected_good()
    assert (d.model_calls, d.attempts, d.retries) == (1, 1, 0)
    assert (d.repairs, d.dropped, d.fallbacks) == (0, 0, 0)
    assert (d.tokens_in, d.tokens_out) == (900, 40)
    assert d.answer == text
    assert d.latency_seconds > 0 and d.wall_seconds >= d.latency_seconds
    assert len(server.requests) == 1 and waits == []
    body = server.requests[0]
    assert body["model"] == "gpt-4o" and body["temperature"] == 0.2
    assert body["max_tokens"] == 1024
    assert body["response_format"]["json_schema"]["schema"]["properties"]["assignments"][
        "required"
    ] == ["0", "1"]
    img, txt = body["messages"][0]["content"]
    assert img["image_url"]["url"].startswith("data:image/png;base64,")
    assert "Answer with one JSON object" in txt["text"]


def test_garbage_is_reasked_with_the_error_then_falls_back(server, waits):
    garbage = completion("I think robot 0 should go left and robot 1 right.")
    _, out = plan_once(server, waits, garbage, garbage, garbage, garbage)
    d = out.diagnostics
    assert (d.attempts, d.retries) == (4, 3)  # the first try plus three re-asks
    assert len(server.requests) == 4 and waits == []
    assert d.fallbacks == 2
    reps = {c.representative for c in tiny_input().frontiers}
    assert {out.waypoints[0][0], out.waypoints[1][0]} == reps
    for body in server.requests[1:]:
        msgs = body["messages"]
        assert [m["role"] for m in msgs] == ["user", "assistant", "user"]
        assert msgs[1]["content"].startswith("I think robot 0")
        assert "no JSON object" in msgs[2]["content"]
    assert sum("invalid" in n for n in d.notes) == 4


def test_garbage_then_valid(server, waits):
    _, out = plan_once(
        server, waits, completion('{"assignments": {"0": [[1, 2], [3'), completion(GOOD_TEXT)
    )
    assert out.waypoints == expected_good()
    assert (out.diagnostics.attempts, out.diagnostics.fallbacks) == (2, 0)
    assert any("attempt 1 answer" in n for n in out.diagnostics.notes)


def test_out_of_grid_walled_and_duplicated_waypoints_are_repaired(server, waits):
    answer = {"0": [[12, 4], [200, 3], [9, 3], [25, 12]], "1": [[12, 4], [6, 5], [3, 25]]}
    _, out = plan_once(server, waits, completion(json.dumps({"assignments": answer})))
    d = out.diagnostics
    # robot 0: (200, 3) dropped, (9, 3) wall snapped to unknown (10, 3), (25, 12) dropped
    # robot 1: (12, 4) duplicate of robot 0 dropped, (6, 5) pillar snapped to (5, 5)
    assert out.waypoints == {0: [(12, 4), (10, 3)], 1: [(5, 5), (3, 25)]}
    assert d.repairs == 2
    assert d.dropped == 3
    assert d.fallbacks == 0 and d.attempts == 1


def test_missing_and_extra_robots(server, waits):
    answer = {"assignments": {"robot_0": [[12, 4]], "7": [[3, 25]]}}
    _, out = plan_once(server, waits, completion(json.dumps(answer)))
    d = out.diagnostics
    assert out.waypoints[0] == [(12, 4)]
    assert len(out.waypoints[1]) == 1  # robot 1 was missing: nearest frontier
    assert d.fallbacks == 1
    assert d.dropped == 1  # the unknown robot 7
    assert d.repairs == 1  # "robot_0" normalised
    assert d.attempts == 1


def test_rate_limit_then_success_waits_as_told(server, waits):
    _, out = plan_once(
        server, waits, error(429, "rate limited", **{"retry-after": "2"}), completion(GOOD_TEXT)
    )
    assert out.waypoints == expected_good()
    assert (out.diagnostics.attempts, out.diagnostics.retries) == (2, 1)
    assert waits == [2.0]


def test_server_errors_back_off_then_fall_back(server, waits):
    boom = error(500, "internal error")
    _, out = plan_once(server, waits, boom, boom, boom, boom)
    assert out.diagnostics.attempts == 4
    assert waits == [1.0, 2.0, 4.0]  # no wait after the last attempt
    assert out.diagnostics.fallbacks == 2


def test_timeout_then_success(server, waits):
    _, out = plan_once(server, waits, Reply(body={}, delay=3.0), completion(GOOD_TEXT), timeout=0.3)
    assert out.waypoints == expected_good()
    assert out.diagnostics.attempts == 2 and waits == [1.0]
    assert "timeout" in out.diagnostics.notes[0] or any(
        "timeout" in n for n in out.diagnostics.notes
    )


@pytest.mark.parametrize(
    "reply",
    [
        completion(None, refusal="I'm sorry, I can't help with that."),
        completion("", finish_reason="content_filter"),
    ],
    ids=["refusal", "content_filter"],
)
def test_refusal_is_not_retried(server, waits, reply):
    _, out = plan_once(server, waits, reply, completion(GOOD_TEXT))
    d = out.diagnostics
    assert d.attempts == 1 and len(server.requests) == 1
    assert d.fallbacks == 2
    assert any("refusal" in n or "content_filter" in n for n in d.notes)


def test_truncated_answer_raises_the_budget_once(server, waits):
    cut = completion('{"assignments": {"0": [[12, 4],', finish_reason="length")
    _, out = plan_once(server, waits, cut, cut, completion(GOOD_TEXT))
    assert out.waypoints == expected_good()
    assert [b["max_tokens"] for b in server.requests] == [1024, 2048, 2048]
    assert out.diagnostics.attempts == 3
    assert "cut off" in server.requests[1]["messages"][-1]["content"]


def test_auth_error_stops_the_run_unless_asked_to_fall_back(server, waits, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    server.push(error(401, f"Incorrect API key provided: {KEY}"))
    with pytest.raises(FatalBackendError) as ei:
        planner(server, waits).plan(tiny_input())
    assert KEY not in str(ei.value) and "OPENAI_API_KEY" in str(ei.value)
    _, out = plan_once(server, waits, error(401, "bad key"), on_config_error="fallback")
    assert out.diagnostics.attempts == 1 and out.diagnostics.fallbacks == 2


def test_no_frontiers_no_call(server, waits):
    inp = tiny_input()
    full = np.where(inp.global_map == -1, 100, inp.global_map).astype(np.int8)
    from dataclasses import replace

    _, out = plan_once(server, waits, inp=replace(inp, global_map=full))
    assert server.requests == [] and out.waypoints == {}
    assert out.diagnostics.model_calls == 0


def test_missing_key_is_a_one_line_error(capsys):
    with pytest.raises(ValueError, match="OPENAI_API_KEY"):
        make_planner("comres", backend="openai")
    from comres.cli.main import main

    code = main(["run", "--planner", "comres", "--backend", "openai", "--no-progress"])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1 and "set the environment variable OPENAI_API_KEY" in err


def test_search_view_drops_frontiers_and_grounds_the_prior(server, waits):
    inp = tiny_input(kind="search", prior="the object is in the bottom rooms")
    p, _ = plan_once(server, waits, completion(GOOD_TEXT), inp=inp)
    text = server.requests[0]["messages"][0]["content"][1]["text"]
    assert "Frontier 0" not in text
    assert "Environment description:" in text
    assert p.last_request is not None and not p.last_request.switches.frontiers
    assert p.last_request.prior_weights is not None
    assert p.last_request.prior_weights.shape == inp.shape


def test_frontier_id_mode(server, waits):
    inp = tiny_input()
    rep1 = inp.frontiers[1].representative
    answer = {"assignments": {"0": [], "1": [[3, 25]]}, "frontier_ids": {"0": [1], "1": None}}
    _, out = plan_once(server, waits, completion(json.dumps(answer)), frontier_ids=True)
    schema = server.requests[0]["response_format"]["json_schema"]["schema"]
    assert "frontier_ids" in schema["required"]
    assert out.waypoints == {0: [rep1], 1: [(3, 25)]}


def test_vision_off_sends_text_only(server, waits):
    plan_once(server, waits, completion(GOOD_TEXT), view="vision+skeleton")
    types = [c["type"] for c in server.requests[0]["messages"][0]["content"]]
    assert types == ["image_url", "text"]
    from comres.perception.view import ViewSwitches

    plan_once(server, waits, completion(GOOD_TEXT), view=ViewSwitches(vision=False))
    types = [c["type"] for c in server.requests[-1]["messages"][0]["content"]]
    assert types == ["text"]


# -- episodes -------------------------------------------------------------------------------


def _episode(planner_obj, *, log_path=None, max_steps=120):
    from comres.simulation.episode import EpisodeConfig, run_episode
    from comres.world.generator import generate_building

    world = generate_building("small", 3)
    cfg = EpisodeConfig(task=TaskSpec("explore"), seed=3, max_steps=max_steps)
    return run_episode(world, planner_obj, cfg, log_path=log_path)


def _comparable(res) -> dict:
    d = res.to_dict()
    return {
        k: v for k, v in d.items() if "seconds" not in k and k not in ("wall_seconds", "config")
    }


def test_episode_survives_garbage_and_errors(server, waits):
    server.push(error(500, "boom"), completion("no plan today"), completion(None, refusal="no"))
    server.default = completion("```json\n{broken\n```")
    res = _episode(planner(server, waits))
    assert res.steps > 0
    assert res.model_calls >= 4
    assert res.plan_fallbacks > 0


def test_keys_never_reach_any_file_and_replay_is_identical(server, waits, monkeypatch, tmp_path):
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    server.push(
        error(500, f"upstream said: Incorrect API key provided: {KEY}"),
        error(429, f"quota for key {KEY[:8]}***{KEY[-4:]}", **{"retry-after": "0"}),
    )
    server.default = completion(json.dumps({"assignments": {"0": [[30, 30]], "1": [[20, 50]]}}))
    cassette = tmp_path / "run.cassette.jsonl"
    rec = planner(server, waits, cassette=cassette)
    res = _episode(rec, log_path=tmp_path / "episode.jsonl")
    (tmp_path / "result.json").write_text(json.dumps(res.to_dict()))
    (tmp_path / "planner.json").write_text(json.dumps(rec.describe()))
    assert all(h["authorization"] == f"Bearer {KEY}" for h in server.headers)
    n_calls = len(server.requests)
    assert n_calls == res.model_calls >= 3
    for f in tmp_path.iterdir():
        text = f.read_text()
        for fragment in (KEY, KEY[:12], KEY[-8:], "TESTKEY"):
            assert fragment not in text, (f.name, fragment)

    lines = [json.loads(x) for x in cassette.read_text().splitlines()]
    images = [x for x in lines if x["type"] == "image"]
    assert len({x["sha256"] for x in images}) == len(images)  # each image stored once
    assert sum(x["type"] == "exchange" for x in lines) == n_calls

    server.stop()  # replay needs no network
    rep = ComresPlanner(backend="replay", cassette=cassette, sleep=waits.append)
    res2 = _episode(rep)
    assert _comparable(res2) == _comparable(res)
    assert isinstance(rep.backend, ReplayBackend) and rep.backend.remaining() == 0

    other = ComresPlanner(backend="replay", cassette=cassette, view="vision+skeleton")
    with pytest.raises(FatalBackendError, match="replay miss"):
        _episode(other)


def test_replay_needs_an_existing_cassette(tmp_path):
    with pytest.raises(ValueError, match="cassette"):
        ComresPlanner(backend="replay")
    with pytest.raises(FileNotFoundError):
        ComresPlanner(backend="replay", cassette=tmp_path / "missing.jsonl")


def test_image_overlays_are_explained_in_the_text(server, waits):
    inp = tiny_input(kind="search", prior="the object is in the bottom rooms")
    p = planner(server, waits, draw_last_plan=True)
    server.push(completion(GOOD_TEXT), completion(GOOD_TEXT))
    p.plan(inp)
    p.plan(inp)
    first = server.requests[0]["messages"][0]["content"][1]["text"]
    second = server.requests[1]["messages"][0]["content"][1]["text"]
    assert "Red-tinted cells" in first and "Red-tinted cells" in second
    assert "waypoints it was given last time" not in first
    assert "waypoints it was given last time" in second
    assert (
        server.requests[0]["messages"][0]["content"][0]
        != (server.requests[1]["messages"][0]["content"][0])
    )  # the second image shows the first plan


def test_cli_run_writes_no_key_anywhere(server, monkeypatch, tmp_path, capsys):
    from comres.cli.main import main

    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    server.push(error(503, f"key {KEY} overloaded"))
    server.default = completion(json.dumps({"assignments": {"0": [[30, 30]], "1": [[20, 50]]}}))
    out = tmp_path / "out"
    args = ["run", "--planner", "comres", "--backend", "openai", "--base-url", server.base_url]
    args += ["--max-steps", "60", "--out", str(out), "--cassette", str(tmp_path / "c.jsonl")]
    args += ["--replay", str(tmp_path / "replay"), "--json", "--no-progress"]
    args += ["--planner-opt", "backoff_base=0"]
    code = main(args)
    printed = capsys.readouterr()
    assert code in (0, 1)
    summary = json.loads(printed.out)
    assert summary["model_calls"] == len(server.requests) >= 3
    assert summary["retries"] >= 1
    files = [f for f in tmp_path.rglob("*") if f.is_file()]
    assert {"result.json", "episode.jsonl", "c.jsonl", "replay.html"} <= {f.name for f in files}
    for f in files:
        data = f.read_bytes()
        for fragment in (KEY, KEY[:12], KEY[-8:], "TESTKEY"):
            assert fragment.encode() not in data, (f.name, fragment)
    assert KEY not in printed.out + printed.err


def test_cli_run_stops_with_one_line_on_a_rejected_key(server, monkeypatch, capsys):
    from comres.cli.main import main

    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    server.default = error(401, f"Incorrect API key provided: {KEY}")
    args = ["run", "--planner", "comres", "--backend", "openai", "--base-url", server.base_url]
    code = main([*args, "--max-steps", "10", "--no-progress"])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1 and "rejected the credentials" in err
    assert KEY not in err and KEY[-8:] not in err
    assert len(server.requests) == 1  # no retry on an auth error


def test_any_parser_exception_is_an_invalid_answer_not_a_crash(server, waits, monkeypatch):
    import comres.planners.comres_vlm as mod

    real = mod.parse_answer
    calls = []

    def flaky(text):
        calls.append(text)
        if len(calls) == 1:
            raise ValueError("Exceeds the limit (4300 digits) for integer string conversion")
        return real(text)

    monkeypatch.setattr(mod, "parse_answer", flaky)
    _, out = plan_once(server, waits, completion("first"), completion(GOOD_TEXT))
    assert out.waypoints == expected_good()
    assert out.diagnostics.attempts == 2
    assert any("attempt 1: invalid" in n and "ValueError" in n for n in out.diagnostics.notes)
    assert "could not be parsed" in server.requests[1]["messages"][-1]["content"]


def test_a_huge_number_in_the_answer_is_reasked(server, waits):
    huge = '{"assignments": {"0": [[' + "9" * 5000 + ', 25]], "1": [[15, 15]]}}'
    _, out = plan_once(server, waits, completion(huge), completion(GOOD_TEXT))
    assert out.waypoints == expected_good() and out.diagnostics.attempts == 2


def _record_and_replay(server, waits, tmp_path, *replies, **kw):
    cassette = tmp_path / "c.jsonl"
    p, live = plan_once(server, waits, *replies, cassette=cassette, **kw)
    p.close()
    rep = ComresPlanner(backend="replay", cassette=cassette, sleep=waits.append, **kw)
    return cassette, live, rep.plan(tiny_input()), rep


def test_replay_reproduces_an_answer_with_key_like_words(server, waits, tmp_path):
    # "risk-aware" used to be scrubbed to "ri***" in the cassette only, so the re-ask's key
    # (built from the previous answer) differed on replay
    first = completion("A risk-aware plan: robot 0 takes the task-sk-like corridor.")
    cassette, live, again, rep = _record_and_replay(
        server, waits, tmp_path, first, completion(GOOD_TEXT)
    )
    assert live.waypoints == again.waypoints == expected_good()
    assert again.diagnostics.notes == live.diagnostics.notes
    assert "risk-aware" in cassette.read_text() and rep.backend.remaining() == 0


def test_replayed_notes_are_the_recorded_ones(server, waits, tmp_path, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    replies = (error(500, "boom"), error(429, "slow", **{"retry-after": "2"}), completion("?"))
    _, live, again, _ = _record_and_replay(server, waits, tmp_path, *replies, completion(GOOD_TEXT))
    assert waits[:2] == [1.0, 2.0] and waits[2:] == []  # the replay does not wait
    notes = live.diagnostics.notes
    assert any("waited 1.00 s" in n for n in notes) and any("waited 2.00 s" in n for n in notes)
    assert again.diagnostics.notes == notes


def test_replayed_notes_of_another_backend_error(tmp_path, waits):
    from comres.reasoning.backend import Backend, ModelResponse

    class Broken(Backend):
        name = "broken"

        def __init__(self):
            self.n = 0

        def complete(self, req):
            self.n += 1
            if self.n == 1:
                raise RuntimeError("socket went away")
            return ModelResponse(GOOD_TEXT)

    cassette = tmp_path / "c.jsonl"
    live = ComresPlanner(backend=Broken(), cassette=cassette).plan(tiny_input())
    again = ComresPlanner(backend="replay", cassette=cassette).plan(tiny_input())
    assert any("RuntimeError: socket went away" in n for n in live.diagnostics.notes)
    assert again.diagnostics.notes == live.diagnostics.notes


def test_an_echoed_key_or_a_lone_surrogate_in_the_answer(server, waits, tmp_path, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    text = json.dumps({"assignments": GOOD, "rationale": f"key {KEY} \udc80"}, ensure_ascii=False)
    cassette, live, again, _ = _record_and_replay(server, waits, tmp_path, completion(text))
    assert live.waypoints == again.waypoints == expected_good()
    assert live.diagnostics.attempts == 1 and live.diagnostics.fallbacks == 0
    raw = cassette.read_bytes()
    assert KEY.encode() not in raw and b"TESTKEY" not in raw
    assert KEY not in (live.diagnostics.answer or "")
    assert again.diagnostics.notes == live.diagnostics.notes
    assert again.diagnostics.answer == live.diagnostics.answer
