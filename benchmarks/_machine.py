"""The machine line the speed benchmarks print first (figures depend on it and on the load)."""

from __future__ import annotations

import os
import platform


def machine_line() -> str:
    """Architecture, cores, Python version and the 1-minute load average."""
    return (
        f"machine: {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}"
        f", load average {os.getloadavg()[0]:.2f}"
    )
