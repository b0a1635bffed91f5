"""Fixtures of the reasoning tests: no OpenAI variables, a scripted local server, a tiny map."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from fake_openai import FakeOpenAI
from reasoning_maps import tiny_input

from comres.planners.base import CoordinationInput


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
