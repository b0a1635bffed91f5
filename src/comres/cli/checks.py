"""Up-front checks of command-line values, so that bad input fails as one line (exit 2)."""

from __future__ import annotations

import math
import os
from pathlib import Path

__all__ = ["check_min", "check_output_dir", "check_positive", "one_line"]


def one_line(text: object) -> str:
    """``text`` with every run of whitespace (newlines included) collapsed to one space."""
    return " ".join(str(text).split())


def check_min(flag: str, value: int | None, minimum: int) -> None:
    """Raise ``ValueError`` when an integer option is given and below ``minimum``."""
    if value is not None and value < minimum:
        raise ValueError(f"{flag} must be >= {minimum}, got {value}")


def check_positive(flag: str, value: float | None) -> None:
    """Raise ``ValueError`` when a number option is given and not a finite number > 0."""
    if value is not None and not (math.isfinite(value) and value > 0):
        raise ValueError(f"{flag} must be a number > 0, got {value}")


def check_output_dir(flag: str, path: Path | None) -> None:
    """Check that ``path`` is, or can be created as, a writable directory.

    Raises
    ------
    ValueError
        When ``path`` or one of its parents exists and is not a directory, or when the
        nearest existing folder is not writable.
    """
    if path is None:
        return
    if path.exists() and not path.is_dir():
        raise ValueError(f"{flag} {path} exists and is not a directory")
    parent = path
    while not parent.exists():
        if parent.is_symlink():  # a dangling link: mkdir would fail on it
            raise ValueError(f"{flag} {path}: {parent} is a broken symbolic link")
        if parent.parent == parent:
            return
        parent = parent.parent
    if not parent.is_dir():
        raise ValueError(f"{flag} {path}: {parent} exists and is not a directory")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise ValueError(f"{flag} {path}: cannot write into the folder {parent}")
