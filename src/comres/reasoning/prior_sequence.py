"""Lists that say their own order, rewritten into the prior grammar's "then" before it reads
them: "in order: X, Y, Z" (or "X, Y and Z, in that order"), "first X, second Y, third Z",
"1) X 2) Y", "X, but Y first" and "before (checking) X, look in Y"; and what a correction
takes back ("the top rooms. Actually, no: the bottom rooms") is dropped first.

Each rewrite works on the tokens of :mod:`comres.reasoning.prior_grammar` within one sentence
and leaves a sentence it does not recognise as it is; docs/offline-reasoner.md (*Prior
grounding*) documents what each means.
"""

from __future__ import annotations

from collections.abc import Callable

from comres.reasoning.prior_corrections import after_retraction as _after_retraction
from comres.reasoning.prior_corrections import is_place as _is_place
from comres.reasoning.prior_lexicon import word_kind as _kind

__all__ = ["opens_region", "sequence_words"]

_ENDS = frozenset([".", ";"])
_SEPARATORS = frozenset([",", "and", "or", "then"])
#: words a clause may open with before its place: "check the bottom rooms", "look in ..."
_LEADS = frozenset(
    {"the", "check", "checking", "search", "searching", "look", "looking", "try", "trying"}
    | {"in", "at", "inside", "into", "go", "going", "to", "you", "we", "i", "then", "it", "is"}
    | {"doing"}
)
#: words for one room or an antecedent, not a region of their own ("the nearest room first")
_ONE = frozenset(["ones", "room", "office", "chamber", "one"])
_ORDINALS = frozenset(["second", "secondly", "third", "thirdly", "fourth", "fourthly"])


_NUMBER_WORDS = {"one": "first", "two": "second", "three": "third", "four": "fourth"}
_NUMBERED_NOUNS = frozenset(["priority", "option", "choice", "guess", "step"])


def _named_ordinals(words: list[str]) -> list[str]:
    """ "Priority one: ...; priority two: ..." (or "option 2"): as "first ...; second ...";
    "Priority: 1) X 2) Y" is a numbered list under a label (the label goes)."""
    labels = [k for k in range(len(words) - 1) if words[k] in _NUMBERED_NOUNS]
    if len(labels) == 1 and words[labels[0] + 1 : labels[0] + 3] == ["1", "."]:
        k = labels[0]
        if any(words[j : j + 2] == ["2", "."] for j in range(k + 3, len(words))):
            return _named_ordinals(words[:k] + words[k + 1 :])
    out: list[str] = []
    named = False  # the word before was such a number (its "." from "2:" goes)
    for w in words:
        number = {"1": "one", "2": "two", "3": "three", "4": "four"}.get(w, w)
        if out and out[-1] in _NUMBERED_NOUNS and number in _NUMBER_WORDS:
            out[-1] = _NUMBER_WORDS[number]
            named = True
            continue
        if not (named and w == "."):
            out.append(w)
        named = False
    return out


def sequence_words(words: list[str]) -> list[str]:
    """``words`` (tokens) with what a correction takes back dropped ("..., actually no, ...")
    and the lists that say their order rewritten as "then" lists."""
    words = _named_ordinals(_after_retraction(words))
    out: list[str] = []
    sentence: list[str] = []
    for w in [*words, "."]:
        if w in _ENDS:
            out += [*_rewrite(sentence, any(_is_place(x) for x in out)), w]
            sentence = []
        else:
            sentence.append(w)
    # numbered lists span the "." after each number, so they are read on the whole text
    return _numbered(out[:-1])


def _rewrite(sentence: list[str], after_place: bool) -> list[str]:
    """``sentence`` rewritten by each rule that recognises it; ``after_place``: whether a
    sentence before it named a place ("... Second guess: the corridor.")."""
    rules: tuple[Callable[[list[str]], list[str] | None], ...] = (
        _emphasis,
        _in_order,
        lambda s: _ordinal_openers(s, after_place),
        _late_first,
        _before_first,
    )
    for rule in rules:
        new = rule(sentence)
        if new is not None:
            sentence = new
    return sentence


def _opens_place(words: list[str]) -> bool:
    """Whether ``words`` open with a place after a verb or article ("check the top rooms")."""
    rest = [w for w in words if w not in _LEADS]
    return bool(rest) and _is_place(rest[0])


def opens_region(words: list[str]) -> bool:
    """Whether ``words`` open with a room or corridor after a verb or article ("checking the
    top rooms", "the top"), not a depth ("before the middle" stays a depth)."""
    rest = [w for w in words if w not in _LEADS]
    kinds = [_kind(w) for w in rest[:2]]
    return kinds[:1] == ["T:"] or kinds == ["S:", "T:"] or (kinds == ["S:"] and len(rest) == 1)


def _one_room(words: list[str]) -> bool:
    """Whether ``words`` open with one room ("second room from the entrance": an ordinal of
    a room, not a step of a list)."""
    rest = [w for w in words if w not in _LEADS]
    return rest[:1] in (["room"], ["office"], ["door"], ["chamber"], ["one"])


def _order_phrase(words: list[str]) -> tuple[int, int] | None:
    """The span of "in (this / that / the following) order (of likelihood)" in ``words``."""
    for a in range(len(words)):
        if words[a] != "in":
            continue
        b = a + 1
        if words[b : b + 2] == ["the", "following"]:
            b += 2
        elif b < len(words) and words[b] in ("this", "that", "decreasing", "descending"):
            b += 1
        if words[b : b + 1] != ["order"] or words[b + 1 : b + 2] == ["to"]:
            continue  # ("in order to find it, ...": a purpose)
        b += 1
        if words[b : b + 1] == ["of"] and b + 1 < len(words):
            b += 2 + (words[b + 1] in ("decreasing", "descending"))
        return a, b
    return None


def _in_order(sentence: list[str]) -> list[str] | None:
    """ "In order: the bottom rooms, the top rooms, the corridor", "the bottom rooms and the
    top rooms, in that order": the list's commas and "and" are "then"."""
    span = _order_phrase(sentence)
    if span is None:
        return None
    a, b = span
    head = [w for w in sentence[:a] if w != ","]
    if all(not _is_place(w) for w in head):  # the phrase opens the list
        lead, items = sentence[:a], sentence[b:]
    elif all(w == "," for w in sentence[b:]):  # ... or closes it
        lead, items = [], sentence[:a]
    else:
        return None
    while items and items[0] == ",":
        items = items[1:]
    while items and items[-1] == ",":
        items = items[:-1]
    joined: list[str] = []
    for k, w in enumerate(items):
        if w in _SEPARATORS and any(_is_place(x) for x in items[:k]):
            if joined[-1:] != ["then"]:
                joined.append("then")
        else:
            joined.append(w)
    return [w for w in lead if w != ","] + joined


def _ordinal_openers(sentence: list[str], after_place: bool = False) -> list[str] | None:
    """ "First the bottom rooms, second the top rooms, third the corridor": an ordinal that
    opens a clause after a place is "then" ("firstly" is "first"), and so is one that opens
    the sentence after one that named a place ("My guess: the bottom rooms. Second guess:
    the corridor.")."""
    out: list[str] = []
    changed = False
    skip = False
    for k, w in enumerate(sentence):
        # the last word said ("my second guess": "my" is none)
        prev = next((x for x in reversed(out) if x not in ("my", "our")), ".")
        if skip:
            skip = False
            continue
        if w == "firstly":
            out.append("first")
            changed = True
            continue
        # "second guess: the corridor", "second, the corridor": the noun or comma goes too
        noun = sentence[k + 1 : k + 2] in (
            ["guess"],
            ["choice"],
            ["option"],
            ["pick"],
            ["bet"],
            [","],
        )
        if (
            w in _ORDINALS
            and prev in (",", "and", "then", ".")
            and (
                any(_is_place(x) for x in out)
                or (after_place and all(x in ("my", "our") for x in out))
            )
            and _opens_place(sentence[k + 1 + noun : k + 4 + noun])
            and not _one_room(sentence[k + 1 + noun : k + 4 + noun])
        ):
            skip = noun
            while out and out[-1] in ("my", "our"):
                out.pop()
            if prev in (",", "and", "then"):
                out[-1] = "then"
            else:
                out.append("then")
            changed = True
        else:
            out.append(w)
    return out if changed else None


def _clauses(sentence: list[str]) -> list[tuple[int, int]]:
    """The spans of ``sentence``'s clauses between commas, "and", "but" and "then"."""
    spans, start = [], 0
    for k, w in enumerate([*sentence, ","]):
        if w in (",", "and", "but", "then"):
            if k > start:
                spans.append((start, k))
            start = k + 1
    return spans


def _late_first(sentence: list[str]) -> list[str] | None:
    """ "The top rooms, but check the bottom rooms first": a clause that closes with "first"
    after another place comes first, and the rest follows it ("then")."""
    if sentence[:1] in (["if"], ["should"], ["unless"]) or sentence[:2] == ["in", "case"]:
        return None  # "if it's not in X, check Y first": the condition orders it
    spans = _clauses(sentence)
    for n, (a, b) in enumerate(spans):
        closes = (
            sentence[b - 1] == "first"
            and b - a >= 2
            and (_is_place(sentence[b - 2]) or _kind(sentence[b - 2]) == "L:")
        )  # ("the ones near the entrance first")
        # "the bottom rooms, but first the corridor" ("first choice ..." is a likelihood)
        opens = sentence[a] == "first" and _opens_place(sentence[a + 1 : a + 4])
        # the clause names a region of its own: "the corridor, the far end first" and "the
        # top rooms, the near ones first" refine the place before them
        own = any(_kind(w) == "T:" and w not in _ONE for w in sentence[a:b])
        if n == 0 or not (closes or opens):
            continue
        if not own and closes:
            # ... they narrow it, ranked above the rest, as a hedged depth does ("the
            # bottom rooms, maybe near the end"; "ones" as "probably the near ones")
            if not _ONE & set(sentence[a:b]):
                return [*sentence[:a], "maybe", *sentence[a : b - 1], *sentence[b:]]
            # ("the nearest room" of the top rooms: the nearest ones)
            clause = ["ones" if w in _ONE else w for w in sentence[a : b - 1]]
            return [*sentence[:a], "probably", *clause, *sentence[b:]]
        if not own:
            continue
        if not any(_is_place(w) for s0, s1 in spans[:n] for w in sentence[s0:s1]):
            return None
        cut = spans[n - 1][1]  # the joiner before the clause goes with it
        rest = sentence[:cut] + sentence[b:]
        clause = sentence[a + 1 : b] if opens else sentence[a : b - 1]
        # (a comma keeps "then" from the clause's words: "at the back" is no "back then")
        return [*clause, ",", "then", *rest]
    return None


def _before_first(sentence: list[str]) -> list[str] | None:
    """ "Before checking the top rooms, look in the bottom rooms": the main clause's place is
    the first to look, the one "before" names the next; "after checking the corridor, look
    in the top rooms" the other way round."""
    if sentence[:1] not in (["before"], ["after"]) or "," not in sentence:
        return None
    if not opens_region(sentence[1:7]):
        return None  # "before the middle, ...": a depth
    comma = sentence.index(",")
    condition = [w for w in sentence[1:comma] if w not in ("checking", "searching", "looking")]
    main = sentence[comma + 1 :]
    if not any(_is_place(w) for w in condition) or not any(_is_place(w) for w in main):
        return None
    if sentence[0] == "after":
        return [*condition, "then", *main]
    return [*main, "then", *condition]


_EMPHASIS = frozenset(["especially", "particularly", "mostly", "mainly", "chiefly"])
#: likelihood words that narrow the same way after a comma ("the bottom rooms, probably near
#: the far end": the far ones first, the others after them)
_LIKELY_EMPHASIS = (
    ("most", "likely"),
    ("more", "likely"),
    ("most", "probably"),
    ("probably",),
)


def _emphasis(sentence: list[str]) -> list[str] | None:
    """ "The corridor, especially the end of it": an emphasis that opens a clause naming no
    region of its own, after one that names a region type, narrows that place ranked above
    the rest of it, as a hedged depth does ("the corridor, maybe the end")."""
    for k, w in enumerate(sentence):
        likely = next((p for p in _LIKELY_EMPHASIS if tuple(sentence[k : k + len(p)]) == p), None)
        n = len(likely) if likely else 1
        if (w not in _EMPHASIS and not likely) or not k or sentence[k - 1] != ",":
            continue
        end = next((j for j in range(k + n, len(sentence)) if sentence[j] in _SEPARATORS), None)
        clause = sentence[k + n : len(sentence) if end is None else end]
        # ("the top rooms, especially those close to the entrance": the entrance a place)
        places = any(_is_place(x) or _kind(x) == "L:" for x in clause)
        if any(_kind(x) == "T:" for x in clause) or not places:
            continue
        if not any(_kind(x) == "T:" for x in sentence[:k]):
            continue
        return [*sentence[:k], "maybe", *sentence[k + n :]]
    return None


#: words that a "then" after them would make a time ("back then", "by then")
_BEFORE_THEN = frozenset({"back", "by", "until", "since", "even"})


def _numbered(words: list[str]) -> list[str]:
    """ "1) the bottom rooms 2) the top rooms", "1. ... 2. ...": numbers 1, 2, ... that each
    open a place are "then" after the first (the first goes, with the "." after each)."""
    letters = {"a": 1, "b": 2, "c": 3, "d": 4}  # "(a) ..., (b) ..."
    numbers = [
        k
        for k, w in enumerate(words)
        if (w.isascii() and w.isdigit() and len(w) < 3) or w in letters
    ]
    expected, keep = 1, []
    for k in numbers:
        # ("1 top room and 2 bottom rooms" counts rooms: an item's number has its "." or ")")
        if words[k + 1 : k + 2] != ["."]:
            continue
        value = letters.get(words[k]) or int(words[k])
        if value == expected and _opens_place(words[k + 2 : k + 6]):
            keep.append(k)
            expected += 1
    if len(keep) < 2:
        return words
    out: list[str] = []
    for k, w in enumerate(words):
        if k in keep:
            if k != keep[0]:
                while out and out[-1] in (",", ".", ";", "and"):
                    out.pop()
                # ("1) north offices at the back 2) ...": no "back then")
                out += [",", "then"] if out and out[-1] in _BEFORE_THEN else ["then"]
        elif w == "." and k - 1 in keep:
            continue
        else:
            out.append(w)
    return out
