"""Shared test configuration: no OpenAI variables in any test; hypothesis derandomised in CI."""

from __future__ import annotations

import os

import pytest
from hypothesis import settings

settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")


@pytest.fixture(autouse=True)
def _no_openai_env(monkeypatch: pytest.MonkeyPatch) -> None:
    """No test ever sees a real key or endpoint from the developer's environment."""
    for k in list(os.environ):
        if k.startswith("OPENAI_"):
            monkeypatch.delenv(k)
