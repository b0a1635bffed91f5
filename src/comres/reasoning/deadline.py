"""A wall-clock deadline for one blocking call.

An HTTP client's timeout bounds each read, not the call: a server that sends one byte every
few hundredths of a second keeps a call alive for as long as it likes. :func:`call_with_deadline`
runs the call in a daemon worker thread and gives up when the deadline passes, after asking
``on_expiry`` to close the connection so the worker ends soon.
"""

from __future__ import annotations

import contextlib
import threading
from collections.abc import Callable
from typing import Any, TypeVar

__all__ = ["DeadlineExceeded", "call_with_deadline"]

T = TypeVar("T")


class DeadlineExceeded(TimeoutError):
    """The call did not finish before its deadline."""


def call_with_deadline(
    fn: Callable[[], T], seconds: float, *, on_expiry: Callable[[], None] | None = None
) -> T:
    """``fn()``, or :class:`DeadlineExceeded` once ``seconds`` of wall time have passed.

    Parameters
    ----------
    fn : callable
        The blocking call; its exception, if any, is re-raised here.
    seconds : float
        Wall-clock budget of the whole call.
    on_expiry : callable or None
        Called (errors ignored) when the deadline passes, before raising; should close what
        ``fn`` is blocked on. The worker thread is abandoned, not joined.
    """
    box: dict[str, Any] = {}
    done = threading.Event()

    def work() -> None:
        try:
            box["value"] = fn()
        except BaseException as exc:  # handed to the caller
            box["error"] = exc
        finally:
            done.set()

    threading.Thread(target=work, name="comres-deadline", daemon=True).start()
    if not done.wait(seconds):
        if on_expiry is not None:
            # closing a half-used connection may complain; the call is over anyway
            with contextlib.suppress(Exception):
                on_expiry()
        raise DeadlineExceeded(f"no answer within {seconds:g} s")
    if "error" in box:
        raise box["error"]
    return box["value"]
