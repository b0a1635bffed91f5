"""Record/replay cassettes at the backend seam."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest
from reasoning_maps import tiny_input

from comres.perception.view import ViewSwitches
from comres.reasoning.backend import (
    Backend,
    BackendCapabilities,
    BackendError,
    FatalBackendError,
    ModelRequest,
    ModelResponse,
    TransientBackendError,
    error_type,
    make_backend,
)
from comres.reasoning.replay import RecordingBackend, ReplayBackend, request_key
from comres.reasoning.schema import answer_schema

PNG = b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00\x01\x00\x00\x00\x00\x80" + b"\x00" * 20


class Scripted(Backend):
    name = "scripted"
    capabilities = BackendCapabilities(schema_enforcement=True, images=True, name="scripted")

    def __init__(self, items):
        self.items = list(items)

    def describe(self):
        d = super().describe()
        d["api_key"] = "sk-should-never-be-written-123456"
        d["note"] = "Bearer sk-abcdefghijklmnopqrstuvwxyz"
        return d

    def complete(self, req):
        item = self.items.pop(0)
        if isinstance(item, Exception):
            raise item
        return item


def req(inp=None, **kw) -> ModelRequest:
    inp = inp or tiny_input()
    kw.setdefault("image_png", PNG)
    kw.setdefault("text", "plan")
    return ModelRequest(
        schema=answer_schema([0, 1], inp.shape), inp=inp, switches=ViewSwitches(), **kw
    )


def test_key_is_stable_and_sensitive():
    a = req()
    assert request_key(a) == request_key(req())
    inp = tiny_input()
    moved = replace(inp, robots=(inp.robots[0], replace(inp.robots[1], position=(6, 19))))
    variants = [
        req(text="plan!"),
        req(attempt=2),
        req(feedback="bad"),
        req(max_tokens=2048),
        req(temperature=0.3),
        req(image_png=None),
        req(inp=moved),
        req(prior_weights=np.ones(inp.shape)),
        replace(a, switches=ViewSwitches(skeleton=False)),
    ]
    keys = {request_key(v) for v in variants}
    assert len(keys) == len(variants) and request_key(a) not in keys
    # a different PNG of the same size (a font change) keeps the key
    assert request_key(req(image_png=PNG + b"\x01")) == request_key(a)


def test_record_then_replay_answers_and_errors(tmp_path):
    path = tmp_path / "c.jsonl"
    ok = ModelResponse("{}", "stop", 10, 2, 0.5, None, "m")
    rec = RecordingBackend(
        Scripted([TransientBackendError("429", retry_after=1.5, kind="rate_limit"), ok, ok]), path
    )
    with pytest.raises(TransientBackendError):
        rec.complete(req())
    assert rec.complete(req(attempt=2)) is ok
    assert rec.complete(req(attempt=2)) is ok  # same key twice: replayed in order
    rec.close()
    text = path.read_text()
    assert "sk-should-never" not in text and "sk-abcdefghij" not in text
    lines = [json.loads(x) for x in text.splitlines()]
    assert lines[0]["type"] == "header" and lines[0]["format"] == "comres-cassette"
    assert [x["type"] for x in lines[1:]] == ["image", "exchange", "exchange", "exchange"]

    rep = make_backend("replay", cassette=path)
    assert isinstance(rep, ReplayBackend) and rep.remaining() == 3
    with pytest.raises(TransientBackendError) as ei:
        rep.complete(req())
    assert ei.value.retry_after == 1.5 and ei.value.kind == "rate_limit"
    assert rep.complete(req(attempt=2)).to_dict() == ok.to_dict()
    assert rep.complete(req(attempt=2)).to_dict() == ok.to_dict()
    with pytest.raises(FatalBackendError, match="replay miss") as miss:
        rep.complete(req(attempt=2))
    assert miss.value.stop_run


def test_appending_keeps_images_unique(tmp_path):
    path = tmp_path / "c.jsonl"
    ok = ModelResponse("{}")
    RecordingBackend(Scripted([ok]), path).complete(req())
    RecordingBackend(Scripted([ok]), path).complete(req(attempt=2))
    lines = [json.loads(x) for x in path.read_text().splitlines()]
    assert sum(x["type"] == "header" for x in lines) == 1
    assert sum(x["type"] == "image" for x in lines) == 1


def test_a_cut_off_last_line_is_skipped_with_a_note_and_mended_before_appending(tmp_path):
    path = tmp_path / "c.jsonl"
    ok = ModelResponse("{}")
    RecordingBackend(Scripted([ok, ok]), path).complete(req())
    whole = path.read_text()
    path.write_text(whole + '{"type": "exchange", "key": "ab')  # killed while writing
    rep = ReplayBackend(path)
    assert rep.remaining() == 1 and "cut off" in rep.take_notes()[0] and not rep.take_notes()
    again = RecordingBackend(Scripted([ok]), path)
    assert "cut off" in again.take_notes()[0]
    again.complete(req(attempt=2))
    assert ReplayBackend(path).remaining() == 2  # the half line is gone, the new one whole
    path.write_text(whole.replace("\n", "\nnot json\n", 1))  # broken inside: still an error
    with pytest.raises(ValueError, match="line 2 is not JSON"):
        ReplayBackend(path)


def test_bad_cassettes(tmp_path):
    p = tmp_path / "x.jsonl"
    p.write_text('{"type": "exchange"}\n')
    with pytest.raises(ValueError, match="not a comres cassette"):
        ReplayBackend(p)
    p.write_text('{"format": "comres-cassette", "version": 99}\n')
    with pytest.raises(ValueError, match="version"):
        ReplayBackend(p)
    p.write_text("not json\n")
    with pytest.raises(ValueError, match="line 1"):
        ReplayBackend(p)


def test_a_lone_surrogate_is_recorded_and_replayed(tmp_path):
    path = tmp_path / "c.jsonl"
    ok = ModelResponse('{"assignments": {"0": [[1, 2]]}, "rationale": "\udc80"}')
    rec = RecordingBackend(Scripted([ok]), path)
    assert rec.complete(req()) is ok and rec.take_notes() == []
    assert path.read_bytes().isascii()
    assert make_backend("replay", cassette=path).complete(req()).text == ok.text


def test_a_recording_failure_never_replaces_the_answer(tmp_path):
    path = tmp_path / "c.jsonl"
    ok = ModelResponse("{}")
    rec = RecordingBackend(Scripted([ok, TransientBackendError("slow", kind="rate_limit")]), path)
    path.unlink()
    path.mkdir()  # every write now fails
    assert rec.complete(req()) is ok
    notes = rec.take_notes()  # the image and the exchange
    assert len(notes) == 2 and all("recording to" in n and "failed" in n for n in notes)
    assert rec.take_notes() == []
    with pytest.raises(TransientBackendError, match=r"^slow$"):  # the backend's own error
        rec.complete(req(attempt=2))


def test_replayed_errors_carry_the_recorded_message_and_type(tmp_path):
    path = tmp_path / "c.jsonl"
    errors = [TransientBackendError("slow down", kind="rate_limit"), RuntimeError("went away")]
    rec = RecordingBackend(Scripted(errors), path)
    for k, exc in enumerate(errors, 1):
        with pytest.raises(type(exc)):
            rec.complete(req(attempt=k))
    rep = make_backend("replay", cassette=path)
    with pytest.raises(TransientBackendError) as t:
        rep.complete(req(attempt=1))
    assert str(t.value) == "slow down"
    with pytest.raises(BackendError) as e:
        rep.complete(req(attempt=2))
    assert str(e.value) == "went away" and error_type(e.value) == "RuntimeError"


def test_recorded_answers_are_returned_as_stored(tmp_path):
    path = tmp_path / "c.jsonl"
    answer = ModelResponse("use sk-abcdefghijklmnopqrstuvwxyz0123 for a risk-aware plan")
    got = RecordingBackend(Scripted([answer]), path).complete(req())
    assert got.text == "use *** for a risk-aware plan"
    assert make_backend("replay", cassette=path).complete(req()).text == got.text
