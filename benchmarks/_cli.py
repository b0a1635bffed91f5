"""Command-line pieces the benchmark scripts share."""

from __future__ import annotations

import argparse
import json
from typing import Any


def json_object(text: str) -> dict[str, Any]:
    """An argparse ``type``: a JSON object (e.g. ``--backend-options '{"tour_horizon": 60}'``).

    Raises
    ------
    argparse.ArgumentTypeError
        When ``text`` is not JSON or not an object; argparse names the option and exits.
    """
    try:
        value = json.loads(text)
    except json.JSONDecodeError as exc:
        raise argparse.ArgumentTypeError(f"not JSON ({exc}): {text!r}") from None
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError(f"must be a JSON object, got {text!r}")
    return value
