"""The openai backend on the wire, against a real local HTTP server speaking the protocol."""

from __future__ import annotations

import base64
import json
import time

import pytest
from fake_openai import Reply, completion, error

from comres.perception.view import ViewSwitches
from comres.reasoning.backend import (
    FatalBackendError,
    ModelRequest,
    TransientBackendError,
    available_backends,
    make_backend,
)
from comres.reasoning.openai_backend import OpenAIBackend, detect_server, scrub
from comres.reasoning.schema import answer_schema

KEY = "sk-test-0123456789abcdefSECRET"
PNG = b"\x89PNG\r\n\x1a\n" + b"\x00" * 40


@pytest.fixture
def key(monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    return KEY


def request(inp, **kw) -> ModelRequest:
    kw.setdefault("image_png", PNG)
    return ModelRequest(
        text="plan please",
        schema=answer_schema([0, 1], inp.shape),
        inp=inp,
        switches=ViewSwitches(),
        **kw,
    )


def backend(srv, **kw) -> OpenAIBackend:
    kw.setdefault("timeout", 5.0)
    return OpenAIBackend(base_url=srv.base_url, **kw)


def test_registered():
    assert {"openai", "replay"} <= set(available_backends())


def test_missing_key_is_one_clear_line():
    with pytest.raises(ValueError, match="set the environment variable OPENAI_API_KEY") as ei:
        OpenAIBackend()
    assert "\n" not in str(ei.value)
    with pytest.raises(ValueError, match="MY_KEY"):
        make_backend("openai", api_key_env="MY_KEY", base_url="https://example.org/v1")
    with pytest.raises(ValueError, match="api_key_env"):
        OpenAIBackend(api_key_env="not a name")


@pytest.mark.parametrize("url", ["notaurl", "ftp://host/v1", "http://", "http://u:sk-x@/v1"])
def test_a_base_url_that_is_no_http_url_is_named(url: str) -> None:
    with pytest.raises(ValueError, match="is not an http:// or https:// URL") as ei:
        OpenAIBackend(base_url=url, api_key_env="NO_SUCH_KEY_VAR")
    assert "sk-x" not in str(ei.value)  # a key in the URL is not repeated


def test_loopback_servers_need_no_key(server, inp):
    server.push(completion("{}"))
    b = backend(server)
    assert b.complete(request(inp)).text == "{}"
    assert server.headers[0]["authorization"] == "Bearer not-needed"


def test_request_shape(server, inp, key):
    server.push(completion('{"assignments": {"0": [[1, 2]], "1": [[3, 4]]}}'))
    b = backend(server, server="openai")
    resp = b.complete(request(inp, max_tokens=1024, temperature=0.2))
    body = server.requests[0]
    assert body["model"] == "gpt-4o"
    assert body["temperature"] == 0.2
    assert body["max_completion_tokens"] == 1024 and "max_tokens" not in body
    assert body["response_format"]["type"] == "json_schema"
    assert body["response_format"]["json_schema"]["strict"] is True
    assert body["response_format"]["json_schema"]["schema"]["required"] == ["assignments"]
    (msg,) = body["messages"]
    assert msg["role"] == "user"
    img, txt = msg["content"]
    assert img["type"] == "image_url" and img["image_url"]["detail"] == "high"
    assert img["image_url"]["url"].startswith("data:image/png;base64,")
    assert base64.b64decode(img["image_url"]["url"].split(",", 1)[1]) == PNG
    assert txt == {"type": "text", "text": "plan please"}
    assert server.headers[0]["authorization"] == f"Bearer {KEY}"
    assert resp.finish_reason == "stop"
    assert (resp.tokens_in, resp.tokens_out) == (120, 30)
    assert resp.model == "gpt-4o-2024-08-06"
    assert b.capabilities.schema_enforcement and b.capabilities.images


def test_generic_server_uses_max_tokens_and_no_image_when_vision_off(server, inp, key):
    server.push(completion("{}"))
    b = backend(server, image_detail="low")
    assert b.server == "generic" and not b.capabilities.schema_enforcement
    b.complete(request(inp, image_png=None, max_tokens=77))
    body = server.requests[0]
    assert body["max_tokens"] == 77
    assert [p["type"] for p in body["messages"][0]["content"]] == ["text"]


def test_reask_carries_previous_answer_and_error(server, inp, key):
    server.push(completion("{}"))
    backend(server).complete(request(inp, attempt=2, previous_answer="oops", feedback="no JSON."))
    roles = [m["role"] for m in server.requests[0]["messages"]]
    assert roles == ["user", "assistant", "user"]
    assert server.requests[0]["messages"][1]["content"] == "oops"
    assert "no JSON." in server.requests[0]["messages"][2]["content"]


def test_refusal_and_truncation_are_reported(server, inp, key):
    server.push(
        completion(None, refusal="I can't help with that."),
        completion('{"assignments": {"0": [[1, 2]', finish_reason="length"),
        completion("", finish_reason="content_filter"),
    )
    b = backend(server)
    r = b.complete(request(inp))
    assert r.finish_reason == "refusal" and r.refusal == "I can't help with that."
    assert b.complete(request(inp)).finish_reason == "length"
    assert b.complete(request(inp)).finish_reason == "content_filter"


@pytest.mark.parametrize(
    ("reply", "kind", "retry_after"),
    [
        (error(429, "slow down", **{"retry-after": "3"}), "rate_limit", 3.0),
        (error(503, "overloaded"), "server", None),
        (error(500, "boom"), "server", None),
        (Reply(status=200, raw=b"<html>not json</html>"), "malformed", None),
        (Reply(body={"id": "x", "choices": []}), "malformed", None),
    ],
)
def test_transient_classes(server, inp, key, reply, kind, retry_after):
    server.push(reply)
    with pytest.raises(TransientBackendError) as ei:
        backend(server).complete(request(inp))
    assert ei.value.kind == kind
    assert ei.value.retry_after == retry_after
    assert len(server.requests) == 1  # the SDK does not retry on its own


def test_timeout_is_transient(server, inp, key):
    server.push(Reply(body={}, delay=3.0))
    with pytest.raises(TransientBackendError) as ei:
        backend(server, timeout=0.3).complete(request(inp))
    assert ei.value.kind == "timeout"


def test_connection_refused_is_transient(inp, key):
    b = OpenAIBackend(base_url="http://127.0.0.1:9/v1", timeout=2.0)
    with pytest.raises(TransientBackendError) as ei:
        b.complete(request(inp))
    assert ei.value.kind in ("transport", "timeout")


@pytest.mark.parametrize(("status", "kind"), [(401, "auth"), (403, "auth"), (404, "not_found")])
def test_config_errors_stop_the_run_and_never_show_the_key(server, inp, key, status, kind):
    server.push(error(status, f"Incorrect API key provided: {KEY}. Or sk-te***CRET."))
    with pytest.raises(FatalBackendError) as ei:
        backend(server).complete(request(inp))
    assert ei.value.stop_run and ei.value.kind == kind
    text = str(ei.value)
    assert KEY not in text and "SECRET" not in text and "sk-te" not in text
    assert "OPENAI_API_KEY" in text or "model" in text


def test_bad_request_downgrades_the_response_format_once_per_level(server, inp, key):
    server.push(
        error(400, "response_format json_schema is not supported by this model"),
        error(400, "'response_format' of type 'json_object' is not supported"),
        completion("{}"),
    )
    b = backend(server)
    assert b.complete(request(inp)).text == "{}"
    assert [r.get("response_format", {}).get("type") for r in server.requests] == [
        "json_schema",
        "json_object",
        None,
    ]
    assert len(b.downgrades) == 2 and b.response_format_mode == "none"
    assert not b.capabilities.schema_enforcement


def test_other_bad_request_is_fatal_without_stop(server, inp, key):
    server.push(error(400, "image too large"))
    with pytest.raises(FatalBackendError) as ei:
        backend(server, response_format="none").complete(request(inp))
    assert not ei.value.stop_run and ei.value.kind == "bad_request"


def test_describe_has_no_credentials(monkeypatch, key):
    b = OpenAIBackend(base_url="https://user:pw@example.org/v1")
    d = json.dumps(b.describe())
    assert KEY not in d and "pw@" not in d and "example.org" in d


def test_scrub_and_detect():
    assert scrub(f"key {KEY} bearer Bearer abcdefghijkl", KEY) == "key *** bearer ***"
    assert scrub("masked sk-ab***wxyz") == "masked ***"
    assert detect_server(None) == "openai"
    assert detect_server("http://localhost:11434/v1") == "ollama"
    assert detect_server("http://gpu:8000/v1") == "vllm"
    assert detect_server("http://gpu:8080/v1") == "llamacpp"
    assert detect_server("http://x:1234/v1") == "lmstudio"
    assert detect_server("http://x:9999/v1") == "generic"


def test_a_key_echoed_in_the_answer_is_scrubbed(server, inp, monkeypatch):
    secret = "local-vllm-token-7f3a9c2e1b"  # not shaped like sk-...: only the backend knows it
    monkeypatch.setenv("OPENAI_API_KEY", secret)
    server.push(
        completion(f'{{"assignments": {{"0": [[1, 2]]}}}} you sent {secret}'),
        completion(None, refusal=f"not with key {secret}"),
    )
    b = backend(server)
    assert secret not in b.complete(request(inp)).text
    assert secret not in (b.complete(request(inp)).refusal or "")


def test_the_timeout_is_a_deadline_per_call(server, inp, key):
    # one byte every 0.03 s: each read is quick, the whole body takes ~9 s
    server.push(Reply(body=completion("{}").body, trickle=0.03), completion("{}"))
    b = backend(server, timeout=0.5)
    t0 = time.perf_counter()
    with pytest.raises(TransientBackendError) as ei:
        b.complete(request(inp))
    assert time.perf_counter() - t0 < 1.5
    assert ei.value.kind == "timeout" and "0.5 s" in str(ei.value)
    assert b.complete(request(inp)).text == "{}"  # a fresh connection for the next call


@pytest.mark.parametrize(
    "raw",
    [b"<html><body>502 bad gateway</body></html>", b'{"id": "x", "choices": "\xff\xfe"}'],
    ids=["html", "not-utf8"],
)
def test_malformed_bodies_are_transient(server, inp, key, raw):
    server.push(Reply(raw=raw, content_type="application/json"))
    with pytest.raises(TransientBackendError) as ei:
        backend(server).complete(request(inp))
    assert ei.value.kind == "malformed"


def test_junk_usage_keeps_the_answer(server, inp, key):
    reply = completion("{}")
    reply.body["usage"] = {"prompt_tokens": "n/a", "completion_tokens": None}
    server.push(reply)
    resp = backend(server).complete(request(inp))
    assert resp.text == "{}" and (resp.tokens_in, resp.tokens_out) == (0, 0)


def test_content_as_a_list_of_parts_is_joined(server, inp, key):
    """Some OpenAI-compatible servers send the message content as typed parts."""
    reply = completion("{}")
    reply.body["choices"][0]["message"]["content"] = [
        {"type": "text", "text": '{"assignments": '},
        {"type": "text", "text": '{"0": [[5, 5]]}}'},
    ]
    server.push(reply)
    assert backend(server).complete(request(inp)).text == '{"assignments": {"0": [[5, 5]]}}'


def test_a_local_error_is_not_retried_as_a_bad_response(server, inp, monkeypatch):
    """A key httpx cannot put in a header fails before anything is sent: no server is at
    fault, so it is not a transient 'malformed' response that a retry could mend."""
    monkeypatch.setenv("OPENAI_API_KEY", "sk-tëst-0123456789abcdef")
    server.push(completion("{}"))
    with pytest.raises(UnicodeEncodeError):
        backend(server).complete(request(inp))


def test_answers_lose_only_a_whole_long_key(server, inp, monkeypatch):
    """Fragments of a short local key must not cut words out of a valid answer."""
    monkeypatch.setenv("OPENAI_API_KEY", "my-local-server-ents")
    answer = '{"assignments": {"0": [[1, 2]]}}'
    server.push(completion(answer), completion(f"{answer} my-local-server-ents"))
    b = backend(server)
    assert b.complete(request(inp)).text == answer
    assert b.complete(request(inp)).text == f"{answer} ***"
