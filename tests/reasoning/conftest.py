"""Fixtures of the reasoning tests: no OpenAI variables, a scripted local server, a tiny map."""

from __future__ import annotations

import os
from collections.abc import Iterator

import pytest
from fake_openai import FakeOpenAI
from reasoning_maps import tiny_input

from comres.planners.base import CoordinationInput


@pytest.fixture(autouse=True)
def _no_openai_env(monkeypatch: pytest.MonkeyPatch) -> None:
    for k in list(os.environ):
        if k.startswith("OPENAI_"):
            monkeypatch.delenv(k)


@pytest.fixture
def server() -> Iterator[FakeOpenAI]:
    srv = FakeOpenAI().start()
    try:
        yield srv
    finally:
        srv.stop()


@pytest.fixture
def inp() -> CoordinationInput:
    return tiny_input()
