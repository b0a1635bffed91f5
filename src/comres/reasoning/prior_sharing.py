"""What the alternatives of a prior share, and what its words refer back to.

The "or" groups of "and" items that :mod:`comres.reasoning.prior_grammar` splits a prior into
are rewritten in place: a part said once for every alternative ("near the entrance, in the
corridor or the rooms"), "ones" and "there" (the place named before them) and a later bare
depth ("then work your way deeper"). docs/offline-reasoner.md (*Prior grounding*) says what
each means.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from comres.reasoning import prior_ranking as _rank

if TYPE_CHECKING:
    from comres.reasoning.prior_grammar import Item

__all__ = [
    "corridor_pointed_to",
    "later_depth",
    "resolve_ones",
    "resolve_there",
    "share_parts",
    "spatial",
]


def spatial(symbols: list[str]) -> bool:
    """Whether ``symbols`` name a place of their own (a side, depth, type or the entrance)."""
    return any(x.startswith(("S:", "D:", "T:", "L:")) for x in symbols)


def share_parts(groups: list[list[Item]], ranks: list[int]) -> tuple[list[list[Item]], list[int]]:
    """What the "or" alternatives ``groups`` (of ``ranks``) share, moved into each: an exception
    that closes the last, a ruling-out or a depth that opens the first, a frame said once;
    with one group, a ruled-out list's first region ("no trace in X by the middle or at the
    far end")."""
    if len(groups) < 2:
        _share_ruled_region(groups)
        return groups, _rank.dense_ranks(ranks)
    # "... the top or the bottom rooms, but not near the entrance": every alternative's
    tail: list[Item] = []
    while len(groups[-1]) > 1 and groups[-1][-1].exception:
        tail.insert(0, groups[-1].pop())
    head: list[Item] = []
    # an alternative that only rules out ("avoid the corridor, then check the top rooms")
    # qualifies the others instead of standing for everything else
    # (an aside beside it names nothing: "avoid the top rooms, there is a spill there")
    keep = [
        not any(it.negated for it in g)
        or any(not it.negated and _rank.says_where(it.symbols) for it in g)
        for g in groups
    ]
    if any(keep) and not all(keep):
        head += [it for g, k in zip(groups, keep, strict=True) if not k for it in g]
        ranks = [r for r, k in zip(ranks, keep, strict=True) if k]
        groups = [g for g, k in zip(groups, keep, strict=True) if k]
    # "away from the entrance, in the top or the bottom rooms": every alternative's too
    while len(groups[0]) > 1 and groups[0][0].negated:
        head.append(groups[0].pop(0))
    # "near the entrance, in the corridor or the rooms", "at the far end, either in the
    # corridor or in a bottom room": a depth alone before a list of region types is every
    # alternative's (it had been an alternative of its own, or the first one's); so is a
    # region alone before a list of depths ("the top rooms, near the entrance or deep")
    first = groups[0][0]
    alone = len(groups) > 2 and len(groups[0]) == 1
    if (
        (alone or (len(groups) > 1 and len(groups[0]) > 1))
        and len(set(ranks)) == 1  # (not "near the entrance, then ...": that is an order)
        and not first.negated
        and first.symbols
        and any(
            all(x[:2] in own for x in first.symbols)
            and any(x[:2] in key for x in first.symbols)
            and all(
                any(x[:2] in need for it in g for x in it.symbols)
                and not any(x[:2] in banned for it in g for x in it.symbols)
                for g in (groups[1:] if alone else [groups[0][1:], *groups[1:]])
            )
            for own, key, need, banned in (
                (("D:", "L:", "P:"), ("D:", "L:", "P:"), ("T:",), ("D:", "L:")),
                (("S:", "T:"), ("T:",), ("D:", "L:"), ("S:", "T:")),
            )
        )
    ):
        if alone:
            head.append(groups.pop(0)[0])
            ranks = _rank.dense_ranks(ranks[1:])
        else:
            head.append(groups[0].pop(0))
    _share_frame(groups)
    return [head + g + tail for g in groups], _rank.dense_ranks(ranks)


def _share_frame(groups: list[list[Item]]) -> None:
    """What the last alternative says after its own side or depth is every bare one's before
    it (in place): "in the middle or toward the end of the corridor" (its corridor frames the
    middle too), "in the top or bottom rooms near the entrance" (the top rooms near it). A
    corridor that frames a depth frames the bare depths after it too: "the far end of the
    corridor first, then the near end" is the corridor's near end."""

    def framed(item: Item) -> bool:
        syms = item.symbols
        return not item.negated and any(
            s == "T:corridor" and k and syms[k - 1].startswith(("D:", "L:"))
            for k, s in enumerate(syms)
        )

    last = groups[-1][-1]
    rest = [s for s in last.symbols if not s.startswith(("S:", "?"))]
    for n, g in enumerate(groups):
        if len(g) != 1 or not g[0].symbols or g[0].negated:
            continue
        syms = g[0].symbols
        frames = groups[:n] if n == len(groups) - 1 else [*groups[:n], groups[-1]]
        # ("near the entrance or deep in the corridor": the entrance is a place of its own)
        if all(s.startswith("D:") for s in syms) and any(framed(it) for h in frames for it in h):
            g[0].symbols = [*syms, "T:corridor"]
        elif (
            n < len(groups) - 1
            and not last.negated
            and all(s.startswith("S:") for s in syms)
            and any(s.startswith("T:") for s in rest)
        ):
            g[0].symbols = [*syms, *rest]
    _share_region(groups)


def _share_region(groups: list[list[Item]]) -> None:
    """The first alternative's region is every later bare depth's (in place): "the lower rooms
    by the middle or at the far end" is the lower rooms at the far end too (the far end had
    been every side's); ruled out alike ("no trace in the lower rooms by the middle or at the
    far end")."""
    if len(groups[0]) == 1:
        _region_to_depths([g[0] for g in groups if len(g) == 1])


def _share_ruled_region(groups: list[list[Item]]) -> None:
    """:func:`_share_region` in a ruled-out list, one group of negated items: "no trace in the
    lower rooms by the middle or at the far end" rules out the lower rooms at the far end, not
    the far end of every side (in place)."""
    if len(groups) == 1 and len(groups[0]) > 1 and all(it.negated for it in groups[0]):
        _region_to_depths(groups[0])


def _region_to_depths(items: list[Item]) -> None:
    """``items[0]``'s side and region type prepended to each later bare depth of the same
    negation (in place)."""
    first = items[0]
    if not any(x[:2] in ("D:", "L:") for x in first.symbols):
        return
    region = [x for x in first.symbols if x[:2] in ("S:", "T:")]
    if not any(x[:2] == "T:" for x in region):
        return
    for item in items[1:]:
        if (
            item.negated == first.negated
            and item.symbols
            and all(x[:2] in ("D:", "L:", "P:") for x in item.symbols)
        ):
            item.symbols = [*region, *item.symbols]


def resolve_ones(groups: list[list[Item]]) -> None:
    """ "The far rooms first, then the near ones": "ones" is the type (and side, unless it
    names its own, and depth, unless it names its own) of the last item before it that names
    one; without one it says nothing. After a comma that refines ("the bottom rooms, the deep
    ones") it narrows that item."""
    likely: list[str] = []  # the last item's that is not ruled out ...
    anything: list[str] = []  # ... else the last one's
    likely_depth: list[str] = []  # and their depths
    anything_depth: list[str] = []
    for group in groups:
        for item in list(group):
            if "T:ones" in item.symbols:
                own = [x for x in item.symbols if x != "T:ones"]
                sided = any(x.startswith("S:") for x in own)
                at = group.index(item)
                before = group[at - 1] if at else None
                if (
                    item.refines
                    # (a side narrows rooms that named none: "the rooms, the top ones")
                    and not (sided and before is not None and _sided(before))
                    and not item.negated
                    and before is not None
                    and not before.negated
                    and any(x.startswith("T:") for x in before.symbols)
                ):
                    before.symbols = before.symbols + own
                    before.text += " , " + item.text
                    group.remove(item)
                    continue
                antecedent = likely or anything
                item.symbols = own + [x for x in antecedent if not (sided and x.startswith("S:"))]
                if not any(x[:2] in ("D:", "L:") for x in own):
                    # ("All the rooms near the entrance. Top ones, then bottom ones.": its depth)
                    item.symbols += likely_depth if likely else anything_depth
            if any(x.startswith("T:") for x in item.symbols):
                anything = [x for x in item.symbols if x.startswith(("T:", "S:"))]
                anything_depth = _depth_of(item.symbols)
                if not item.negated:
                    likely, likely_depth = anything, anything_depth


def _depth_of(syms: list[str]) -> list[str]:
    """The depth symbols of ``syms``: its depths, and "near the entrance" (a locator with its
    preposition)."""
    return [
        x
        for k, x in enumerate(syms)
        if x.startswith(("D:", "L:"))
        or (x.startswith("P:") and k + 1 < len(syms) and syms[k + 1].startswith("L:"))
    ]


def _sided(item: Item) -> bool:
    return any(x.startswith("S:") for x in item.symbols)


def later_depth(groups: list[list[Item]], ranks: list[int]) -> None:
    """ "The bottom rooms near the entrance, then work your way deeper": a later alternative
    that is a bare depth is the depth of the place before it (its side and region type;
    in place). It had been that depth on every side."""
    for i in range(1, len(groups)):
        syms = [x for it in groups[i] for x in it.symbols]
        if ranks[i] <= ranks[i - 1] or any(x[:2] in ("S:", "T:", "L:") for x in syms):
            continue
        if not any(x.startswith("D:") for x in syms) or any(it.negated for it in groups[i]):
            continue
        before = next((it for it in groups[i - 1] if not it.negated and spatial(it.symbols)), None)
        if before is not None and any(x.startswith("T:") for x in before.symbols):
            frame = [x for x in before.symbols if x[:2] in ("S:", "T:")]
            groups[i][0].symbols = frame + groups[i][0].symbols


def corridor_pointed_to(groups: list[list[Item]]) -> None:
    """ "The first stretch of corridor and the rooms off it", "the far half of the hallway and
    the top rooms there", "top rooms and the far end of the corridor": a depth of the
    corridor that a later item of its group points back to ("off it", "there", "either
    side"), or that follows rooms in its sentence, names that stretch of the corridor as a
    place, where it would otherwise only say how deep the rooms are ("deep in the corridor
    and within the bottom rooms")."""
    for group in groups:
        for k, item in enumerate(group):
            syms = item.symbols
            if item.negated or syms[-1:] != ["T:corridor"] or len(syms) < 2:
                continue
            if not syms[-2].startswith(("D:", "L:")) or any(x[:2] == "T:" for x in syms[:-1]):
                continue
            # "top rooms and the far end of the corridor": after rooms it is a second place
            # (before them it frames their depth: "deep in the corridor and within the bottom
            # rooms")
            after_rooms = not (item.refines or item.after_but) and any(
                not it.negated and "T:rooms" in it.symbols and it.sentence == item.sentence
                for it in group[:k]
            )
            if after_rooms or any(_points_back(later, syms) for later in group[k + 1 :]):
                # (its depth stays its own: said last, it does not qualify the rooms too)
                item.symbols = ["P:place", *syms]


def _points_back(item: Item, place: list[str]) -> bool:
    """Whether rooms ``item`` are "there" or by the place ``place`` ("the rooms off it" with
    "it" that place's words)."""
    syms = item.symbols
    if item.negated or "T:rooms" not in syms:
        return False
    if "R:there" in syms:
        return True
    n = len(place)
    return any(
        syms[i].startswith("P:") and syms[i + 1 : i + 1 + n] == place for i in range(len(syms))
    )


def resolve_there(groups: list[list[Item]]) -> None:
    """ "Go to the far end of the corridor, then check the rooms there": "there" is the depth
    of the last item before it that names one (in place); without one it says nothing."""
    depth: list[str] = []
    for item in (it for g in groups for it in g):
        if "R:there" in item.symbols:
            own = [x for x in item.symbols if x != "R:there"]
            mine = any(x.startswith(("D:", "L:")) for x in own)
            item.symbols = own + ([] if mine else depth)
        syms = item.symbols
        if not item.negated and any(x.startswith(("D:", "L:")) for x in syms):
            # its depth, or "near the entrance" (a locator with its preposition)
            depth = [
                x
                for k, x in enumerate(syms)
                if x.startswith(("D:", "L:"))
                or (x.startswith("P:") and k + 1 < len(syms) and syms[k + 1].startswith("L:"))
            ]
