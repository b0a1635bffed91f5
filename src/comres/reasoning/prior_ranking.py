"""How likely each "or" alternative of a prior is: the ranking part of the prior grammar.

:mod:`comres.reasoning.prior_grammar` splits a prior into alternatives; this module marks the
connectives a likelihood word opens, settles each alternative's level ("maybe" below a
plain one, "probably" above, shared along a plain "or" list) and narrows the places before a
hedged depth. :mod:`comres.reasoning.prior` turns the ranks into weights (``RANK_WEIGHT``).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

from comres.reasoning.prior_lexicon import PLACE_KINDS

if TYPE_CHECKING:
    from comres.reasoning.prior_grammar import Item

__all__ = [
    "LEVELS",
    "RANKED",
    "Alt",
    "dense_ranks",
    "mark_alternatives",
    "next_alt",
    "refine_hedged",
    "says_where",
    "settle_levels",
]

#: connectives that open an alternative: the next place to look ("then"), a hedged one
#: ("maybe"), a likelier one ("but more likely"), or one that says how likely it is itself
RANKED = ("C:then", "C:more", "C:maybe", "C:less", "C:alt")
#: how likely an alternative says it is: "maybe" below a plain one, "probably" above
LEVELS = {"M:hedge": -1, "M:less": -1, "M:likely": 1}
_BREAKS = ("C:and", "C:same", "C:but", "C:stop", "C:comma")


def mark_alternatives(symbols: list[str]) -> list[str]:
    """Connectives that open an alternative because of how likely a part says it is: one
    before a hedge ("the top rooms and maybe the corridor", "..., but it might be in the
    corridor"), and one between two parts that each name a type when either says how likely
    it is ("possibly the corridor, probably the bottom rooms", "the bottom rooms more likely,
    the top rooms less likely"); "deep in the corridor, probably in the bottom rooms" stays
    one place."""
    out = list(symbols)
    cuts = [k for k, x in enumerate(out) if x in _BREAKS]
    bounds = [-1, *cuts, len(out)]
    parts = [out[a + 1 : b] for a, b in itertools.pairwise(bounds)]
    for n, k in enumerate(cuts):
        # the last part that says where (", but": one cut; "Is it in the top rooms? Hmm.
        # Probably the bottom rooms": an aside between the two)
        before = next((p for p in reversed(parts[: n + 1]) if says_where(p)), [])
        after = parts[n + 1]
        if after[:1] == ["M:less"]:
            out[k] = "C:less"  # below the one before it, however likely that one is
        elif after[:1] == ["M:hedge"]:
            out[k] = "C:maybe"
        elif out[k] == "C:but" and after[:1] == ["M:likely"]:
            out[k] = "C:more"  # "maybe near the entrance, but more likely deep in ..."
        elif (
            _names_type(before)
            and _names_type(after)
            and after[0] not in ("C:or", *RANKED)  # ("the top rooms maybe, or ...": the "or")
            and (any(x in LEVELS for x in after) or _level_after_place(before))
        ):
            out[k] = "C:alt"
    return out


def says_where(part: list[str]) -> bool:
    """Whether symbols ``part`` name a place (of any kind)."""
    return any(x[:2] in PLACE_KINDS for x in part)


def _level_after_place(part: list[str]) -> bool:
    """Whether ``part`` says how likely it is after its place ("the bottom rooms more likely"),
    not only before it ("probably the corridor and ...", said of the whole list)."""
    first = next((k for k, x in enumerate(part) if x.startswith(("S:", "D:", "T:", "L:"))), None)
    return first is not None and any(x in LEVELS for x in part[first:])


def _names_type(symbols: list[str]) -> bool:
    """Whether ``symbols`` name a region type, a corridor that only frames a depth or a
    relation ("deep in the corridor", "rooms along the corridor") aside."""
    return any(
        x.startswith("T:")
        and not (x == "T:corridor" and k and symbols[k - 1].startswith(("D:", "L:", "P:", "E:")))
        for k, x in enumerate(symbols)
    )


@dataclass
class Alt:
    """One "or" alternative while splitting: its items, its place in the order ("then" adds
    one), how likely it is (-1 "maybe", 0, +1 "probably"), whether it said so itself, before
    its place or by the connective that opened it (``said``), a likelihood word after its
    place (``trail``), that connective (``opener``) and whether it says "less likely"."""

    items: list[Item] = field(default_factory=list)
    seq: int = 0
    level: int = 0
    said: bool = False
    trail: int = 0
    opener: str = ""
    less: bool = False


def next_alt(connective: str, before: Alt) -> Alt:
    """The alternative ``connective`` opens after ``before`` (the last one with items); a
    "but more likely" one's level is settled later (:func:`settle_levels`)."""
    seq = before.seq + (connective == "C:then")
    said = connective in ("C:maybe", "C:more", "C:less")
    level = -1 if connective in ("C:maybe", "C:less") else 0
    return Alt(seq=seq, level=level, said=said, opener=connective)


def settle_levels(alts: list[Alt]) -> None:
    """Each alternative's level (in place). Plain "or" alternatives share one: the first one's
    if it said one before its place ("probably the top rooms or the bottom rooms"), else one
    said after a place ("the top rooms or the bottom rooms probably", "the corridor maybe,
    or the top rooms"); one that says its own before its place keeps it ("the corridor or,
    more likely, a bottom room"), as does one with "probably" after its place that does not
    close the list ("the bottom rooms (most likely) or the top rooms"). "But more likely" is
    one above the alternative before it."""
    runs: list[list[Alt]] = []
    for alt in alts:
        if runs and alt.opener in ("C:or", "C:orc"):
            runs[-1].append(alt)
        else:
            runs.append([alt])
    previous = 0
    for run in runs:
        head = run[0]
        if head.opener == "C:more":  # "probably X, but likelier Y": above X, whatever X says
            head.level = max(1, previous + 1)
        elif head.opener == "C:less":  # "maybe X, less likely Y": below X
            head.level = min(-1, previous - 1)
        # (a hedge after any place, or a word closing the list, is the list's; "probably"
        # after a place inside it is that place's own: "the bottom rooms (most likely) or ...")
        said_after = [a.trail for a in run if a.trail < 0 or (a.trail and a is run[-1])]
        shared = head.level if head.said else next(iter(said_after), 0)
        for alt in run:
            if not alt.said:
                alt.level = alt.trail if alt.trail > 0 and alt is not run[-1] else shared
        previous = run[-1].level


def refine_hedged(alts: list[Alt]) -> list[Alt]:
    """ "The bottom rooms, maybe near the far end", "... and possibly deep", "..., but probably
    at the far end": a hedged part that names no region type of its own says where in the
    places before it (a plain "or" list; after "but probably", a side alone too) the target
    more likely is, so it becomes each of them narrowed, ranked above it."""
    out: list[Alt] = []
    run_start = 0
    for alt in alts:
        syms = [x for it in alt.items for x in it.symbols]
        run = [a for a in out[run_start:] if a.seq == alt.seq]
        # (a side alone is a region too: "anywhere on the top side, but probably the far end")
        typed = [
            a
            for a in run
            if _names_type(ss := [x for it in a.items for x in it.symbols])
            or (alt.opener == "C:more" and any(x.startswith("S:") for x in ss))
        ]
        if alt.opener not in ("C:or", "C:orc"):
            run_start = len(out)
        if (
            # (", but probably at the far end" too: "C:more")
            alt.opener in ("C:maybe", "C:more")
            and typed
            # ("the bottom rooms, perhaps the ones near the end": "ones" are those rooms;
            # "..., maybe the upper ones" names rooms of its own)
            and not any(x.startswith("T:") and x != "T:ones" for x in syms)
            and not ("T:ones" in syms and any(x.startswith("S:") for x in syms))
            and not any(it.negated for it in alt.items)
        ):
            own = [
                replace(it, symbols=[x for x in it.symbols if x != "T:ones"]) for it in alt.items
            ]
            out += [
                Alt(items=a.items + own, seq=alt.seq, level=a.level + 1, said=True) for a in typed
            ]
            run_start = len(out)
            continue
        out.append(alt)
    return out


def dense_ranks(ranks: list[int]) -> list[int]:
    """Ranks renumbered 0, 1, ... in the same order."""
    return [sorted(set(ranks)).index(r) for r in ranks]
