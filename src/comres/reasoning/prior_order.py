"""Words that order the search rather than place the target, read before the prior grammar.

"Start with", a closing "next" / "last" / "as a backup" ("with Y as a backup"), "before"
between two places, a condition ("if it is not in X, try Y", "if X is empty, ...", "if you
can't find it there, ..."), a walk along the corridor up to "then" and "too" are rewritten,
on the tokens of :mod:`comres.reasoning.prior_grammar`, into the grammar's own "then" or
dropped, after "it" / "them" after "near" or "off" has become the place said before it and
:mod:`comres.reasoning.prior_sequence` has read the lists that say their own order;
docs/offline-reasoner.md (*Prior grounding*) documents what each means.
"""

from __future__ import annotations

from comres.reasoning.prior_lexicon import MAX_PHRASE as _MAX_PHRASE
from comres.reasoning.prior_lexicon import PHRASES as _PHRASES
from comres.reasoning.prior_lexicon import names_place as _names_place_word
from comres.reasoning.prior_lexicon import sentence_end
from comres.reasoning.prior_lexicon import word_kind as _kind
from comres.reasoning.prior_sequence import opens_region, sequence_words

__all__ = ["order_words"]


def order_words(words: list[str]) -> list[str]:
    """``words`` (tokens) with their ordering words rewritten or dropped."""
    words = _resolve_pronouns(sequence_words(words))
    return _conditional_first(_drop_paths(_drop_order_words(words)))


_TYPE_WORDS = frozenset(
    {"corridor", "corridors", "hallway", "hallways", "hall", "halls", "passage", "rooms", "room"}
    | {"offices", "office", "ones", "chambers", "corners"}
)
_CLAUSE_ENDS = frozenset([".", ";", ",", "then", "and", "but"])
_STARTED = frozenset(["in", "at", "with", "from", "by", "inside", "looking", "searching"])


_GERUNDS = frozenset(["checking", "searching", "looking", "trying", "doing"])


def _clause_has_place(words: list[str]) -> bool:
    """Whether the clause ``words`` end in names a place ("the corridor before ...": yes;
    "before the top rooms, ...": no)."""
    start = max((i for i, x in enumerate(words) if x in (".", ";", ",")), default=-1)
    return any(_names_place_word(w) for w in words[start + 1 :])


#: phrases that close a place to look next, read as a closing "next"
_CLOSING = (
    ("after", "that"),
    ("after",),
    ("afterwards",),
    ("later",),
    ("as", "a", "last", "resort"),
    ("as", "a", "backup"),
    ("as", "a", "fallback"),
    ("at", "a", "push"),
    ("as", "a", "second", "choice"),
    ("as", "a", "second", "option"),
    ("as", "plan", "b"),
)


def _closing_at(words: list[str], k: int) -> int:
    """The length of the closing phrase at ``words[k]`` after a place, else 0."""
    return next(
        (
            len(p)
            for p in _CLOSING
            if tuple(words[k : k + len(p)]) == p
            and k
            and (words[k - 1] in _TYPE_WORDS or _names_place_word(words[k - 1]))
            and (k + len(p) == len(words) or words[k + len(p)] in _CLAUSE_ENDS)
        ),
        0,
    )


def _closing_phrases(words: list[str]) -> list[str]:
    """ "The top rooms after that", "the corridor as a last resort": "next" in their place;
    "with the top rooms as a backup" likewise (the "with" goes)."""
    out: list[str] = []
    k = 0
    while k < len(words):
        opens = not k or words[k - 1] in _CLAUSE_ENDS or words[k - 1] in _TYPE_WORDS
        if words[k] == "with" and opens:  # ("the bottom rooms with the corridor as a backup")
            end = next((j for j in range(k + 1, len(words)) if words[j] in _CLAUSE_ENDS), None)
            end = len(words) if end is None else end
            if any(i + _closing_at(words, i) == end for i in range(k + 2, end)):
                if k and words[k - 1] in _TYPE_WORDS:
                    out.append(",")  # "the bottom rooms with the corridor as ...": a list
                k += 1
                continue
        n = _closing_at(words, k)
        out.append("next" if n else words[k])
        k += max(n, 1)
    return out


def _drop_order_words(words: list[str]) -> list[str]:
    """Words that order the search rather than place the target: a leading "start" / "begin"
    ("start in the bottom rooms", "start with") is skipped; a closing "next" / "second" ("the
    top rooms first, the corridor next", "... after that", "... as a last resort"), and "last"
    in a ranking, make their place the next to look at ("then"); a closing "last" alone
    ("check the corridor last") makes its place the least likely."""
    words = _closing_phrases(words)
    out: list[str] = []
    ranked = bool({"first", "then", "next", "second", "finally", "after"} & set(words))
    reported = bool({"saw", "seen", "was", "were", "had"} & set(words))
    for k, w in enumerate(words):
        prev = words[k - 1] if k else "."
        nxt = words[k + 1] if k + 1 < len(words) else "."
        if w == "with" and prev in ("start", "begin") and out[-1:] != [prev]:
            continue  # "start with the corridor": both go
        if (
            w in ("start", "begin")
            and prev in {*_CLAUSE_ENDS, "first", "please", "so", "i", "we"}
            and (nxt in _STARTED or _kind(nxt) in ("S:", "D:"))  # "start deep in ..."
            and nxt not in ("over", "again")  # ("start over" says nothing of where)
        ):
            continue
        if w == "too" and (prev == "not" or nxt in _CLAUSE_ENDS):
            continue  # "not too far", "the top rooms are possible too" ("too far" stays)
        if w == "last" and ranked and prev in _CLAUSE_ENDS and nxt == ",":
            out.append("then")  # "Next, the corridor. Last, the bottom rooms."
            continue
        if w == "," and prev == "last" and out[-1:] == ["then"]:
            continue
        if w == "before" and opens_region(words[k + 1 : k + 4]) and _clause_has_place(out):
            out.append("then")  # "the bottom rooms before (checking) the top rooms"
            continue
        if w in _GERUNDS and out[-1:] == ["then"] and prev == "before":
            continue
        if w == "before" and nxt in _CLAUSE_ENDS:
            continue  # "it was in the corridor before; now ...": a time, not an order
        then = words[k + 2] if k + 2 < len(words) else "."
        if w == "there" and prev in _TYPE_WORDS and (nxt in _CLAUSE_ENDS or (nxt, then) in _TOO):
            out.append("there_ref")  # "the rooms there (too)": the place said before
            continue
        closing = w in ("next", "second", "third", "last") and _closes_place(words, k)
        if closing and (w in ("next", "second", "third") or (w == "last" and ranked)):
            # "the top rooms first, the corridor next / last": a place to look next
            cut = max((i for i, x in enumerate(out) if x in (",", "and", ";", ".")), default=-1)
            if cut >= 0 and out[cut] in (",", "and"):
                out[cut] = "then"
            elif cut >= 0:
                out.insert(cut + 1, "then")
            continue
        if w == "last" and closing and reported:
            continue  # "I saw it in the top rooms last": where it was, no order
        if w == "last" and closing:
            out += ["least", "likely"]  # "check the corridor last": it is the least likely
            continue
        out.append(w)
    return out


def _closes_place(words: list[str], k: int) -> bool:
    """Whether ``words[k]`` ends its clause right after a place ("the corridor next", "the
    corridor is second", "the bottom rooms my second": the place before the verb)."""
    nxt = words[k + 1] if k + 1 < len(words) else "."
    back = next((x for x in reversed(words[:k]) if x not in ("is", "are", "my", "our")), ".")
    return (back in _TYPE_WORDS or _names_place_word(back)) and nxt in _CLAUSE_ENDS


#: what may follow "the rooms there" ("the rooms there too", "as well")
_TOO = frozenset({("too", end) for end in _CLAUSE_ENDS} | {("as", "well")})

#: words after which "it" / "them" is a place ("the rooms near it", "the corridor beside them")
_POINTERS = frozenset(
    {"near", "beside", "off", "along", "alongside", "by", "around", "opposite"}
    | {"past", "beyond", "of", "below", "above", "under", "beneath", "behind", "lining"}
)
_TO_POINTERS = frozenset(["next", "close", "adjacent", "near", "closest", "nearest"])
_SEGMENT_ENDS = frozenset([",", ";", ".", "then", "and", "but", "or"])


def _antecedent(words: list[str]) -> list[str] | None:
    """The place of the last clause before the one ``words`` end in that names one, from its
    first place word to its last ("start at the far end of the corridor": "far end of the
    corridor"); None without one."""
    cut = max((i for i, x in enumerate(words) if x in _SEGMENT_ENDS), default=-1)
    while cut >= 0:
        start = max((i for i, x in enumerate(words[:cut]) if x in _SEGMENT_ENDS), default=-1)
        # ("start at the far end": the verb "start" is no entrance, "the start" is)
        places = [
            i
            for i in range(start + 1, cut)
            if _kind(words[i]) in ("S:", "D:", "T:")
            or (_kind(words[i]) == "L:" and i > start + 1 and words[i - 1] == "the")
        ]
        if places:
            first = places[0]
            # ("the near end": "near" is its adjective, no place word alone)
            while first - 1 > start and words[first - 1] in ("near", "nearer", "other"):
                first -= 1
            return words[first : places[-1] + 1]
        cut = start
    return None


def _resolve_pronouns(words: list[str]) -> list[str]:
    """ "Check the corridor, then the rooms near it": "it" (or "them", "those") after a word
    that places something by it, in a clause that names a region type of its own, is the
    place of the last clause before it that names one (a clause ends at a comma, "and",
    "or", "then", ...); otherwise it stays (a filler)."""
    out: list[str] = []
    for k, w in enumerate(words):
        prev = words[k - 1] if k else ""
        pointer = prev in _POINTERS or (prev == "to" and k > 1 and words[k - 2] in _TO_POINTERS)
        if w not in ("it", "them", "those") or not pointer:
            out.append(w)
            continue
        # ("the top rooms, the end of them" narrows the top rooms: "them" stays a filler)
        cut = max((i for i, x in enumerate(out) if x in _SEGMENT_ENDS), default=-1)
        typed = any(_kind(x) == "T:" for x in out[cut + 1 :])
        place = _antecedent(out) if typed else None
        out += ["the", *place] if place else [w]
    return out


#: words that open the consequent of a condition with no comma: "if it is not in the top
#: rooms check the bottom rooms", "if the mug is not in the corridor it is in ..."
_CONSEQUENT = frozenset(["check", "try", "search", "look", "go", "it", "then"])


_PATH_VERBS = frozenset(["go", "walk", "head", "drive"])
_WALKS = frozenset(["down", "along", "through", "up"])
_CORRIDOR_WORDS = frozenset(["corridor", "hallway", "hall", "passage", "corridors", "hallways"])


def _walk_end(words: list[str], k: int) -> int | None:
    """Where a walk along the corridor that starts at ``words[k]`` ends: the index of the
    "then" after "go down / along / through the corridor (,) (and)", else None ("go to the
    corridor, then ..." names the corridor as a place)."""
    if words[k] not in _PATH_VERBS or k + 1 >= len(words) or words[k + 1] not in _WALKS:
        return None
    j = k + 2
    while j < len(words) and words[j] == "the":
        j += 1
    if j >= len(words) or words[j] not in _CORRIDOR_WORDS:
        return None
    j += 1
    while j < len(words) and words[j] in (",", "and"):
        j += 1
    return j if j < len(words) and words[j] == "then" else None


def _drop_paths(words: list[str]) -> list[str]:
    """ "Go down the hallway and then into the rooms at the far end": the way there is no
    place to look, so a walk along the corridor up to its "then" goes."""
    out = list(words)
    k = 0
    while k < len(out):
        end = _walk_end(out, k) if not k or out[k - 1] in _CLAUSE_ENDS else None
        if end is not None:
            del out[k : end + 1]
        else:
            k += 1
    return out


_EMPTY_VERBS = frozenset(
    {"is", "are", "was", "were", "turn", "turns", "turned", "out", "come", "comes", "up"}
    | {"prove", "proves", "all", "completely", "totally", "have", "has", "show", "shows"}
)


def _empty_conditions(words: list[str]) -> list[str]:
    """ "In case it is not in X, ..." is "if it is not in X, ..."; "if X is / turns out
    empty, ...", "if X has nothing, ..." are "if not in X, ..."."""
    out: list[str] = []
    k = 0
    while k < len(words):
        opens = not out or out[-1] in _CLAUSE_ENDS
        if opens and words[k : k + 2] == ["in", "case"]:
            words = [*words[:k], "if", *words[k + 2 :]]  # (read on as an "if")
        if opens and words[k] in ("if", "should"):  # ("should the top rooms turn out empty")
            stop = next(
                (j for j in range(k + 1, len(words)) if words[j] in (",", ".", ";", "then")),
                len(words),
            )
            places = _empty_places(words[k + 1 : stop])
            if places is not None:
                out += ["if", "not", *places]
                k = stop
                continue
        out.append(words[k])
        k += 1
    return out


def _empty_places(words: list[str]) -> list[str] | None:
    """The places a condition says are empty, joined by "or" ("the top rooms are empty and
    the corridor is empty", "the top rooms and the corridor turn out empty": "the top rooms
    or the corridor"); None unless ``words`` say only that."""
    parts: list[list[str]] = [[]]
    for w in words:
        if w in ("and", "or"):
            parts.append([])
        else:
            parts[-1].append(w)
    said: list[str] = []
    for n, part in enumerate(parts):
        empty = next(
            (j for j, w in enumerate(part) if w in ("empty", "nothing", "clear", "cleared")), None
        )  # ("if the bottom rooms are clear, ...": searched and found empty)
        subject = part if empty is None else part[:empty]
        if (
            (empty is None and n == len(parts) - 1)  # the last part says "empty"
            or "not" in subject
            or not any(_names_place_word(w) for w in subject)
            or (empty is not None and not all(w in _EMPTY_VERBS for w in part[empty + 1 :]))
        ):
            return None
        said += [*(["or"] if said else []), *(w for w in subject if w not in _EMPTY_VERBS)]
    return said


def _conditional_first(words: list[str]) -> list[str]:
    """ "If (it is) not in the bottom rooms, (then) check the top rooms", "should it not be in
    ...": the condition's place is the first to look, the consequent's the next one. The "if
    ... not" goes and "then" ends the condition; a condition that no comma, "then" or verb
    ends is left as it is (and rejected), as are the lexicon's own phrases ("if not there",
    "if that does not work")."""
    out = _empty_conditions(words)
    k = 0
    while k < len(out):
        if out[k] not in ("if", "should") or (k and out[k - 1] not in _CLAUSE_ENDS):
            k += 1
            continue
        # "if nothing turns up in the corridor, ...": "nothing" is the "not", and the lexicon's
        # own "if nothing" ("..., if nothing, the top rooms") names no place of its own
        # ("if there is nothing in the corridor, ...": the same)
        there = out[k + 1 : k + 3] in (["there", "nothing"], ["there", "is"], ["there", "was"])
        if there and "nothing" in out[k + 2 : k + 4]:
            del out[k + 1 : out.index("nothing", k + 2)]
        nothing = out[k + 1 : k + 2] == ["nothing"]
        own = not nothing and any(
            tuple(out[k : k + n]) in _PHRASES for n in range(2, _MAX_PHRASE + 1)
        )
        # a subject without a spatial term before the "not": "if it is not", "if not",
        # "should it not be" (a bare "should not be" is no condition)
        if nothing:
            neg: int | None = k + 1
        else:
            neg = next((j for j in range(k + 1, min(k + 6, len(out))) if out[j] == "not"), None)
        subject = out[k + 1 : neg] if neg is not None else []
        if (
            own
            or neg is None
            or any(_names_place_word(w) for w in subject)
            or (out[k] == "should" and not subject)
        ):
            k += 1
            continue
        # the condition's place, in its own sentence, comes first ("if you don't find it in
        # the bottom rooms, ..."); the consequent must name a place too
        stop = sentence_end(out, neg + 1)
        place = next((j for j in range(neg + 1, stop) if _names_place_word(out[j])), None)
        first_break = next((j for j in range(neg + 1, stop) if out[j] in (",", "then")), stop)
        if place is None or place > first_break:
            # "if you can't find it there, check the top rooms": none of its own
            out = _placeless_condition(out, k, neg, first_break, stop)
            k += 1
            continue
        joined, stop = _join_negations(out, place + 1, stop)
        ends = (",", *_CONSEQUENT)
        end = next((j for j in range(place + 1, stop) if joined[j] in ends), None)
        if end is None or not any(_names_place_word(w) for w in joined[end + 1 : stop]):
            k += 1
            continue
        out = joined
        if out[end] == ",":
            out[end] = "then"  # (", then" becomes "then then": one step, as "then, then")
        elif out[end] != "then":
            out.insert(end, "then")
        del out[k : neg + 1]
        k += 1
    return out


#: the words of a condition that names no place of its own: "if it isn't", "if you don't
#: find it (there)", "if we can't see it in there" (an aside, "if I'm not mistaken", is none)
_PLACELESS = frozenset(
    {"it", "you", "we", "they", "that", "is", "are", "was", "do", "does", "did", "can", "could"}
    | {"will", "find", "found", "see", "spot", "locate", "there", "here", "in", "be", "turn"}
    | {"turns", "up", "show", "shows", "any", "luck"}
)


def _placeless_condition(out: list[str], k: int, neg: int, end: int, stop: int) -> list[str]:
    """ "Look in the bottom rooms. If you can't find it there, check the top rooms": a
    condition ``out[k:end]`` that names no place of its own, after places said before it, is
    "then" (``neg``: its "not", ``stop``: its sentence's end); else ``out`` as it is."""
    if not all(w in _PLACELESS for w in out[k + 1 : end] if w not in ("not", "nothing")):
        return out
    if not any(_names_place_word(w) for w in out[:k]) or not _names_place(out[end + 1 : stop]):
        return out
    return [*out[:k], "then", *out[end + 1 :]]


def _names_place(words: list[str]) -> bool:
    """Whether ``words`` name a side, depth, region type or the entrance once read by the
    lexicon's longest phrases ("start over" names none, "the top rooms" does)."""
    i = 0
    while i < len(words):
        n = next(
            (
                n
                for n in range(min(_MAX_PHRASE, len(words) - i), 0, -1)
                if tuple(words[i : i + n]) in _PHRASES
            ),
            0,
        )
        symbols = _PHRASES[tuple(words[i : i + n])] if n else ()
        if any(x[:2] in ("S:", "D:", "T:", "L:") for x in symbols):
            return True
        i += max(n, 1)
    return False


def _join_negations(words: list[str], start: int, stop: int) -> tuple[list[str], int]:
    """ "If it's not in X, and not in Y, then Z", "... not in X nor in Y ...": each further
    "not" from ``start`` goes on the condition, as "or" ("X or Y"), up to the condition's
    end (the first break that no "not" follows); returns the new words and where their
    sentence now stops."""
    out = list(words)
    j = start
    while j < stop:
        if out[j] in _CONSEQUENT:
            break  # "if it is not in X check Y ...": the consequent
        if out[j] not in (",", "and", "or", "nor"):
            j += 1
            continue
        m = j + (out[j] == ",")
        joiner = out[m] if m < stop and out[m] in ("and", "or", "nor") else ""
        m += bool(joiner)
        while m < stop and out[m] in ("it", "is", "was", "be"):
            m += 1
        negated = m < stop and out[m] == "not"
        m += negated
        ends = (",", ".", ";", *_CONSEQUENT)
        clause_end = next((i for i in range(m, stop) if out[i] in ends), stop)
        if (negated or joiner == "nor") and any(_names_place_word(w) for w in out[m:clause_end]):
            out[j:m] = ["or"]
            stop -= m - j - 1
        elif out[j] == ",":
            break  # the condition ends here
        j += 1
    return out, stop
