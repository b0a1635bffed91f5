"""Secrets never reach what is written down: URL passwords, key-shaped strings, key entries."""

from __future__ import annotations

from comres.reasoning.redact import redact, strip_userinfo


def test_redact_takes_out_url_passwords_keys_and_key_entries() -> None:
    got = redact(
        {
            "base_url": "http://bob:PW2SECRET@127.0.0.1:18765/v1",
            "api_key": "plain-looking-secret",
            "api_key_env": "MY_KEY_VARIABLE",
            "notes": ["see https://u:p4ss@h.example/a and sk-abcdefghijkl0123456789", ("ok", 3)],
            "max_tokens": 512,
            "empty_key": None,
        }
    )
    assert got == {
        "base_url": "http://127.0.0.1:18765/v1",
        "api_key": "***",
        "api_key_env": "MY_KEY_VARIABLE",  # names a variable, holds no secret
        "notes": ["see https://h.example/a and ***", ["ok", 3]],
        "max_tokens": 512,
        "empty_key": None,
    }
    assert "PW2SECRET" not in repr(got) and "p4ss" not in repr(got)


def test_values_without_secrets_are_unchanged() -> None:
    value = {"view": "full", "k": [1, 2.5, None, True], "url": "http://127.0.0.1:8000/v1"}
    assert redact(value) == value
    assert strip_userinfo("https://host/v1") == "https://host/v1"
    assert strip_userinfo("https://a:b@host:1/v1?q=1") == "https://host:1/v1?q=1"


def test_scrub_takes_keys_and_leaves_prose() -> None:
    from comres.reasoning.redact import scrub

    key = "sk-proj-AbCdEf0123456789_xyzQ"
    prose = "A risk-aware plan: the desk-side task-sk-free corridor, Bearer of news"
    assert scrub(prose) == prose
    assert scrub(f"key={key}, masked sk-ab***wxyz, Bearer abc123def456.") == (
        "key=***, masked ***, ***."
    )
    assert scrub(f"({key})") == "(***)"
    for text in (prose, f"a {key} b sk-ab***cd*** Bearer  {key}", "sk-sk-ab***c"):
        once = scrub(text, key)
        assert scrub(once) == once and scrub(once, key) == once


def test_a_password_holding_an_at_sign_is_taken_out_whole() -> None:
    assert redact({"base_url": "http://bob:p@ssw0rd@gpu:8000/v1"}) == {
        "base_url": "http://gpu:8000/v1"
    }
    assert (
        redact("mail bob@example.org, see http://a:b@h/x") == "mail bob@example.org, see http://h/x"
    )
