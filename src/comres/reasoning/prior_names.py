"""How grounded prior parts are named and described: the region names ("rooms, not near the
entrance"), the terms in words, and the check that a refining comma's depth leaves something
of the depths before it (:mod:`comres.reasoning.prior` grounds the parts)."""

from __future__ import annotations

import numpy as np

from comres.reasoning.prior_grammar import Item
from comres.reasoning.prior_layout import Layout

__all__ = ["depth_clash", "describe", "group_name"]


def group_name(likely: list[str], ruled: list[str]) -> str:
    """A group's region name that shows where each "not" stops: "rooms, not near the
    entrance", "neither top rooms nor corridor" (a place ruled out twice is named once)."""
    ruled = list(dict.fromkeys(ruled))
    if not ruled:
        return " and ".join(likely)
    if not likely:
        return f"not {ruled[0]}" if len(ruled) == 1 else "neither " + " nor ".join(ruled)
    return f"{' and '.join(likely)}, not {' nor '.join(ruled)}"


def depth_clash(resolved: list[tuple[Item, list[str]]], lay: Layout) -> str:
    """Why a group's depths contradict each other ("" when they do not): an item that refines
    the ones before it ("deep in the corridor, close to the start") names a depth that leaves
    nothing of theirs. ``resolved``: the group's understood items with their terms."""
    before: np.ndarray | None = None
    words: list[str] = []
    for item, terms in resolved:
        depths = sorted({t[2:] for t in terms if t.startswith("D:")})
        if item.negated or not depths:
            continue
        mine = np.maximum.reduce([lay.depth_field(d) for d in depths])
        if before is not None and item.refines and float((before * mine).max()) < 0.5:
            return (
                f"{' / '.join(words)!r} and, after a comma, {describe(terms)!r} name depths "
                "that do not overlap (say 'or' for either)"
            )
        before = mine if before is None else np.maximum(before, mine)
        words.append(describe(terms))
    return ""


def describe(terms: list[str]) -> str:
    """Terms in words for a region's name and the warnings: ``["S:bottom", "T:rooms"]`` is
    "bottom rooms", ``["D:far", "F:depth"]`` "far end (along the corridor)"."""
    words = {
        "F:depth": "(along the corridor)",
        "F:rel": "(by the corridor)",
        "D:near": "near the entrance",
        "D:far": "far end",
        "D:front": "nearer half",
        "F:alongside": "beside",
        "H:left": "on the left walking down the corridor",
        "H:right": "on the right walking down the corridor",
    }

    def word(t: str) -> str:
        t = t.lstrip("@")
        if t.startswith("E:"):
            return f"{t[2:]} end"
        return words.get(t, t[2:].replace("deadends", "dead ends"))

    if "T:corridor" in terms:  # "corridor near the entrance", not "near the entrance corridor"
        at = terms.index("T:corridor")
        first = next((k for k, t in enumerate(terms[:at]) if t.startswith("D:")), at)
        terms = [*terms[:first], "T:corridor", *terms[first:at], *terms[at + 1 :]]
    return " ".join(word(t) for t in terms)
