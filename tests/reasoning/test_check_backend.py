"""``comres check-backend`` against the scripted local server."""

from __future__ import annotations

import json

import pytest
from fake_openai import Reply, completion, error

from comres.cli.main import main

KEY = "sk-check-abcdefghijklmnop0123"


def run(capsys, *args):
    code = main(["check-backend", *args])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_enforcing_server_that_sees_images(server, capsys):
    server.push(completion('{"colour": "red", "code": 7321}'))
    code, out, _ = run(capsys, "--base-url", server.base_url, "--server", "vllm")
    assert code == 0
    assert "schema enforcement: claimed yes, observed yes" in out
    assert "images: claimed yes, observed yes" in out
    body = server.requests[0]
    assert body["response_format"]["json_schema"]["schema"]["properties"]["code"]["enum"] == [7321]
    img, txt = body["messages"][0]["content"]
    assert img["image_url"]["url"].startswith("data:image/png;base64,")
    assert "Do not use JSON" in txt["text"]


def test_server_that_ignores_the_schema(server, capsys):
    server.push(completion("The image is a solid red square."))
    code, out, _ = run(capsys, "--base-url", server.base_url, "--server", "ollama", "--json")
    rep = json.loads(out)
    assert code == 0
    assert rep["claimed"]["schema_enforcement"] is True
    assert rep["schema_enforced"] is False
    assert rep["images"] == "yes"


def test_downgrade_is_reported(server, capsys):
    server.push(error(400, "response_format json_schema unsupported"), completion("It is blue."))
    code, out, _ = run(capsys, "--base-url", server.base_url)
    assert code == 0
    assert "downgraded: json_schema -> json_object" in out
    assert "images: claimed yes, observed no" in out


def test_failure_exit_code_and_no_key_in_output(server, capsys, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    server.push(error(401, f"Incorrect API key provided: {KEY}"))
    code, out, err = run(capsys, "--base-url", server.base_url, "--json")
    rep = json.loads(out)
    assert code == 1 and rep["ok"] is False and "credentials" in rep["error"]
    assert KEY not in out + err and "abcdefghijklmnop" not in out + err


def test_missing_key_one_line(capsys):
    code, _, err = run(capsys, "--base-url", "https://example.org/v1")
    assert code == 2
    assert err.count("\n") == 1 and "OPENAI_API_KEY" in err


@pytest.mark.parametrize("flag", ["--help"])
def test_help(capsys, flag):
    with pytest.raises(SystemExit):
        main(["check-backend", flag])
    assert "capability table" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("answer", "seen"),
    [
        ("The image is a solid red square.", "yes"),
        ('{"colour": "red", "code": 7321}', "yes"),
        ("The image is rendered as a plain square.", "unclear"),  # "red" inside "rendered"
        ("It is not red; I cannot see an image.", "unclear"),
        ("I don't see any image.", "unclear"),
        ("The picture is bluish green.", "no"),
        ("Reddish? Hard to say.", "unclear"),
    ],
)
def test_images_judged_by_whole_words(server, capsys, answer, seen):
    server.push(completion(answer))
    code, out, _ = run(capsys, "--base-url", server.base_url, "--json")
    assert code == 0 and json.loads(out)["images"] == seen


def test_a_malformed_body_is_a_failed_request_exit_1(server, capsys):
    server.push(Reply(raw=b"\xff\xfe<html>", content_type="application/json"))
    code, out, _ = run(capsys, "--base-url", server.base_url)
    assert code == 1
    assert "request: FAILED" in out and "unusable response" in out
