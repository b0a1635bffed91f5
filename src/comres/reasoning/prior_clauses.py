"""Clauses inside a sentence, word by word: what a ruling-out, a "searched" or a hedge is
said of.

The word passes of the prior grammar (:func:`comres.reasoning.prior_grammar._words` runs
them in order) between the tokenizer and the lexicon. Before the order words
(:func:`comres.reasoning.prior_order.order_words`): :func:`polite_prefix`,
:func:`comparatives`, :func:`start_with`, :func:`but_only`, :func:`trailing_sides`,
:func:`adjective_near`, :func:`ones_sentence` and :func:`same_too`; after them, on the
sentences they leave: :func:`clause_breaks` (a verb or a new subject ends what an "avoid"
or "we checked" lists: "skip the corridor and check the top rooms") and :func:`shared_done`
(a plural "searched" closes a whole list: "the corridor and the top rooms have been
searched"). :func:`by_sentence` applies a rewrite to each sentence.
"""

from __future__ import annotations

from collections.abc import Callable

from comres.reasoning.prior_lexicon import PLACE_KINDS as _PLACE
from comres.reasoning.prior_lexicon import lex as _lex
from comres.reasoning.prior_lexicon import sentence_start
from comres.reasoning.prior_lexicon import word_kind as _kind

__all__ = [
    "adjective_near",
    "but_only",
    "by_sentence",
    "clause_breaks",
    "comparatives",
    "for_both",
    "ones_sentence",
    "polite_prefix",
    "same_too",
    "shared_done",
    "start_with",
    "trailing_sides",
]

#: imperative verbs that open a clause of their own ("..., check the top rooms")
_OPENERS = frozenset(
    {"check", "search", "look", "try", "go", "head", "explore", "visit", "inspect", "focus"}
    | {"start", "begin", "sweep", "scan", "examine", "cover", "move", "proceed", "send"}
    | {"concentrate", "prioritise", "prioritize"}
)
#: subjects that open a clause ("... and it is in the top rooms"), unless a hedge follows
#: ("the corridor, I think, or ...": an aside of the place before it)
_SUBJECTS = frozenset({"it", "i", "we", "you", "they", "he", "she"})
_HEDGE_VERBS = frozenset(
    {"think", "guess", "believe", "reckon", "suppose", "bet", "mean", "hope", "feel", "expect"}
)
_NEGATIONS = ("N:avoid", "N:done", "N:not", "N:bare")


def _opens_clause(words: list[str], k: int) -> bool:
    nxt = words[k] if k < len(words) else ""
    after = words[k + 1] if k + 1 < len(words) else ""
    return nxt in _OPENERS or (nxt in _SUBJECTS and after not in _HEDGE_VERBS)


def _rules_out(words: list[str]) -> bool:
    """Whether ``words`` hold a word or phrase that rules out ("avoid", "stay out of")."""
    return any(x in _NEGATIONS for x in _lex(words))


def clause_breaks(words: list[str]) -> list[str]:
    """End the sentence at an "and" or a comma that opens a clause of its own, where the
    clause before it rules something out: "skip the corridor and check the top rooms" is
    "skip the corridor. check the top rooms" (the "skip" had ruled out both)."""
    out: list[str] = []
    start = 0  # where the current sentence starts in ``out``
    for k, w in enumerate(words):
        if w in (".", ";"):
            start = len(out) + 1
        elif (
            w in ("it", "its")
            and out[start:]
            and _kind(out[-1]) in ("S:", "T:", "D:", "L:")
            and _rules_out(out[start:])
        ):
            # "not in the rooms it's in the corridor": a new clause with no comma
            out += [".", w]
            start = len(out) - 1
            continue
        elif (
            w in ("and", ",")
            and _opens_clause(words, k + 1)
            and _rules_out(out[start:])
            # ("if not, try the top rooms": a condition's "not" rules nothing out)
            and not any(x in ("if", "should", "unless") for x in out[start:])
        ):
            if w == "and" and out and out[-1] == ",":
                out.pop()  # ", and check ..."
            out.append(".")
            start = len(out)
            continue
        out.append(w)
    return out


#: the verb of a plural "searched": "are clear", "have been searched", "were both checked"
#: (longest first)
_PLURAL = (("have", "both", "been"), ("have", "all", "been"), ("have", "been"), ("are",), ("were",))
_DONE = frozenset(
    {"searched", "checked", "explored", "visited", "cleared", "clear", "empty", "done"}
    | {"covered", "ruled", "unlikely"}
)
_DETERMINERS = frozenset(["the", "a", "an", "both", "all", "our", "this", "that", "these", "those"])


def _done_phrase(words: list[str], j: int) -> int:
    """The length of a plural "searched" at ``words[j]`` (0 if none)."""
    for verb in _PLURAL:
        n = len(verb)
        if tuple(words[j : j + n]) != verb:
            continue
        k = j + n
        while k < len(words) and words[k] in ("both", "all", "already", "been"):
            k += 1
        if k < len(words) and words[k] in _DONE:
            k += 1
            if k < len(words) and words[k - 1] == "ruled" and words[k] == "out":
                k += 1
            while k < len(words) and words[k] in ("already", "too", "both"):
                k += 1
            return k - j
    return 0


def _bare_place(conjunct: list[str]) -> bool:
    """Whether ``conjunct`` is a place and nothing else ("the top rooms", "the far end of the
    corridor"), opening with an article or a place word (not "it is in ...")."""
    if not conjunct or (conjunct[0] not in _DETERMINERS and _kind(conjunct[0]) not in _PLACE):
        return False
    symbols = _lex(conjunct)
    return bool(symbols) and all(x[:2] in _PLACE for x in symbols)


def by_sentence(words: list[str], rewrite: Callable[[list[str]], list[str]]) -> list[str]:
    """``rewrite`` applied to each sentence of ``words`` (their "." and ";" kept)."""
    out: list[str] = []
    sentence: list[str] = []
    for w in [*words, None]:
        if w in (".", ";", None):
            out += rewrite(sentence)
            if w is not None:
                out.append(w)
            sentence = []
        else:
            sentence.append(w)
    return out


def shared_done(words: list[str]) -> list[str]:
    """A plural "searched" after a list of places is each one's: "the corridor and the top
    rooms have been searched" is "the corridor have been searched and the top rooms have been
    searched" (it had been said of the top rooms alone). Only a list that opens its sentence
    and names places and nothing else."""
    return by_sentence(words, _share_in_sentence)


def _share_in_sentence(words: list[str]) -> list[str]:
    for j in range(1, len(words)):
        n = _done_phrase(words, j)
        if not n:
            continue
        conjuncts: list[list[str]] = [[]]
        for w in words[:j]:
            if w in ("and", ","):
                if conjuncts[-1]:
                    conjuncts.append([])
            else:
                conjuncts[-1].append(w)
        if "and" not in words[:j] or len(conjuncts) < 2 or not all(map(_bare_place, conjuncts)):
            return words
        done = words[j : j + n]
        shared: list[str] = []
        for c in conjuncts:
            shared += [*([] if not shared else ["and"]), *c, *done]
        return shared + words[j + n :]
    return words


_TOO = (("too",), ("as", "well"), ("also",))


def same_too(words: list[str]) -> list[str]:
    """ "The corridor is clear, and the top rooms too": "and so are the top rooms" (the
    "too" had been dropped and the top rooms read as likely). Only a bare place after "and"
    or a comma, closing its clause, after a clause that rules something out."""
    out = list(words)
    for k in range(len(out) - 1, 0, -1):
        tail = next((t for t in _TOO if tuple(out[k : k + len(t)]) == t), None)
        if tail is None or (k + len(tail) < len(out) and out[k + len(tail)] not in ".;,"):
            continue
        j = max((i for i in range(k) if out[i] in ("and", ",", ".", ";")), default=-1)
        if j < 0 or out[j] in ".;" or not _bare_place(out[j + 1 : k]):
            continue
        start = sentence_start(out, j)
        if _rules_out(out[start:j]):
            out[j + 1 : k + len(tail)] = ["so", "are", *out[j + 1 : k]]
    return out


#: what says a qualifier is every place's: "Near the entrance for both."
_FOR_ALL = (
    ("for", "both"), ("for", "all"), ("for", "each"), ("for", "both", "of", "them"),
    ("for", "all", "of", "them"), ("in", "both", "cases"), ("in", "each", "case"),
)  # fmt: skip


def for_both(words: list[str]) -> list[str]:
    """ "The corridor, then the rooms. Near the entrance for both.": a sentence of a bare
    depth, side or landmark said "for both" (or "for all", "in both cases") qualifies each
    place of the sentence before it ("the corridor near the entrance, then the rooms near
    the entrance"; it had been a place of its own beside the rooms)."""
    sentences: list[list[str]] = [[]]
    for w in words:
        sentences[-1].append(w)
        if w in (".", ";"):
            sentences.append([])
    for i in range(1, len(sentences)):
        body = [w for w in sentences[i] if w not in (".", ";")]
        tail = next((t for t in _FOR_ALL if tuple(body[-len(t) :]) == t), None)
        qualifier = body[: -len(tail)] if tail else []
        if not qualifier or any(_kind(w) == "T:" for w in qualifier):
            continue
        if not any(_kind(w) in ("D:", "S:", "L:") for w in qualifier):
            continue
        before: list[str] = []
        segment: list[str] = []
        for w in [*sentences[i - 1], ""]:
            if w in ("then", "or", ",", ".", ";", ""):
                named = any(_kind(x) == "T:" for x in segment)
                before += [*segment, *(qualifier if named else [])]
                before += [w] if w else []
                segment = []
            else:
                segment.append(w)
        sentences[i - 1], sentences[i] = before, []
    return [w for sentence in sentences for w in sentence]


def but_only(words: list[str]) -> list[str]:
    """ "The top rooms, but only the ones near the end": a "but" that narrows the place before
    it is a comma ("the top rooms, the ones near the end"; the "but" had made the ones near
    the end a place beside all of the top rooms)."""
    out: list[str] = []
    for k, w in enumerate(words):
        nxt = words[k + 1 : k + 3]
        if w == "but" and (nxt[:1] in (["only"], ["just"]) or nxt == ["the", "ones"]):
            if out[-1:] != [","]:
                out.append(",")
            continue
        out.append(w)
    return out


def start_with(words: list[str]) -> list[str]:
    """ "The bottom rooms. Start with the ones closest to the entrance.": "the bottom rooms,
    the ones closest to the entrance first" (a refinement said first narrows the place ranked
    above the rest of it); only a clause that names no region type of its own but "ones",
    after a sentence that names one."""
    out: list[str] = []
    k = 0
    while k < len(words):
        w = words[k]
        if (
            w in ("start", "begin")
            and words[k + 1 : k + 2] == ["with"]
            and out[-1:] in ([","], ["."])
        ):
            end = next((j for j in range(k + 2, len(words)) if words[j] in ".;"), len(words))
            clause = words[k + 2 : end]
            start = sentence_start(out, len(out) - 1)
            typed = [_kind(x) == "T:" and x != "ones" for x in clause]
            if clause and not any(typed) and any(_kind(x) == "T:" for x in out[start:]):
                out[-1] = ","
                out += [*clause, "first"]
                k = end
                continue
        out.append(w)
        k += 1
    return out


_MORE = (("more", "likely"), ("likelier",), ("more", "probable"), ("likely", "more"))
_LESS = (("less", "likely"), ("less", "probable"))


def comparatives(words: list[str]) -> list[str]:
    """ "It's likelier in the top rooms than in the bottom rooms": the first place, then the
    second ("than" after a place as "then"); "less likely in X than in Y" is Y, then X
    ("but more likely" Y). Only where the comparative and a place come before the "than" in
    its sentence ("more likely than" right after a place is the lexicon's)."""
    out = list(words)
    for k, w in enumerate(out):
        if w != "than" or not k:
            continue
        start = sentence_start(out, k)
        before = out[start:k]
        spans = [
            (i, len(p))
            for i in range(len(before))
            for p in (*_MORE, *_LESS)
            if tuple(before[i : i + len(p)]) == p
        ]
        if not spans:
            continue
        i, n = spans[-1]
        between = before[i + n :]
        if not any(_kind(x) in _PLACE for x in between):
            continue  # "more likely than the corridor": the lexicon's "C:then"
        less = tuple(before[i : i + n]) in _LESS
        out[start + i : start + i + n] = [""] * n  # the comparative goes (said by "than")
        out[k] = "but more likely" if less else "then"
    return [x for w in out for x in w.split()]


def trailing_sides(words: list[str]) -> list[str]:
    """ "The rooms at the end of the corridor, north or south": each side of the place before
    the comma ("the north rooms at the end or the south rooms at the end"; the bare sides had
    been alternatives of their own, every north and south room); "X, north and south" is X
    on every side, X itself. Only single side words after a place that names a region type
    and no side."""
    return by_sentence(words, _sides_in_sentence)


def _sides_in_sentence(words: list[str]) -> list[str]:
    if "," not in words:
        return words
    comma = len(words) - 1 - words[::-1].index(",")
    place, tail = words[:comma], [w for w in words[comma + 1 :] if w not in ("either", "side")]
    sides = tail[0::2]
    joins = tail[1::2]
    both = all(j == "and" for j in joins)  # "..., top and bottom": every side, as said
    if (
        len(sides) < 2
        or not (both or all(j == "or" for j in joins))
        or len(tail) % 2 == 0
        or not all(_kind(x) == "S:" for x in sides)
        or not any(_kind(x) == "T:" for x in place)
        or any(_kind(x) == "S:" for x in place)
    ):
        return words
    if both or any(x.startswith("N:") for x in _lex(place)):
        # ("we searched all the rooms past the middle, top and bottom"; "no luck in the rooms
        # at the entrance end, top or bottom": both were searched)
        return place
    out: list[str] = []
    noun = next(k for k, x in enumerate(place) if _kind(x) == "T:")
    for side in sides:  # the side before the region type: "the top rooms at the end"
        out += [*(["or"] if out else []), *place[:noun], side, *place[noun:]]
    return out


_ITEM_STARTS = frozenset(["", "or", "and", ",", ".", ";", "then", "either", "not"])


def adjective_near(words: list[str]) -> list[str]:
    """ "Deep top rooms or near bottom rooms": "near" that opens a place before a side and a
    region type is the near ones ("the near bottom rooms"), not "near the bottom rooms"
    (the corridor next to them); "the corridor near bottom rooms" keeps the preposition."""
    out: list[str] = []
    for k, w in enumerate(words):
        prev = words[k - 1] if k else ""
        nxt = words[k + 1 : k + 3]
        if (
            w == "near"
            and prev in _ITEM_STARTS
            and len(nxt) == 2
            and _kind(nxt[0]) == "S:"
            and _kind(nxt[1]) == "T:"
        ):
            out += ["the", "near"]
            continue
        out.append(w)
    return out


def polite_prefix(words: list[str]) -> list[str]:
    """ "Please, when done with the top rooms, do the bottom rooms": words that say nothing
    before a sentence's first comma go, so that what opens the sentence opens it; a "clear"
    that opens it is the verb ("Clear the corridor, then the top rooms")."""
    return by_sentence(words, _without_prefix)


def _without_prefix(words: list[str]) -> list[str]:
    while "," in words and words.index(",") and not _lex(words[: words.index(",")]):
        words = words[words.index(",") + 1 :]  # ("Ok, so, ...": each one)
    # ("Clear the corridor, then ...": the verb, not "the corridor is clear")
    return ["check", *words[1:]] if words[:1] == ["clear"] else words


#: words a bare side or depth sentence may hold besides its side or depth ("The far end still.")
_BARE = frozenset({"the", "side", "end", "on", "in", "at", "still", "wing", "half", "part", "of"})


def ones_sentence(words: list[str]) -> list[str]:
    """ "Bottom rooms. The far ones.": a sentence that only narrows the place before it to
    "the ... ones" refines it, as after a comma (it had been a place of its own beside it);
    so does a side of rooms that named none ("The rooms. Top ones."), and a sentence of a bare
    side or depth ("Offices. North side.", "The bottom rooms. Far end.")."""
    out = list(words)
    ends = [k for k, w in enumerate(out) if w in (".", ";")]
    start = 0  # after the last end still standing ("Offices. North side. The ones by ...")
    for n, k in enumerate(ends):
        stop = ends[n + 1] if n + 1 < len(ends) else len(out)
        before, after = out[start:k], out[k + 1 : stop]
        # ("The rooms. Top ones.": a side narrows rooms that named none)
        sided = any(_kind(w) == "S:" for w in before)
        kinds = ("S:", "T:") if sided else ("T:",)
        own = [w for w in after if _kind(w) in kinds and w != "ones"]
        # "Offices. North side.", "The bottom rooms. Far end.": a sentence of a bare side or
        # depth narrows the place before it as well
        bare = bool(after) and all(_kind(w) in ("S:", "D:") or w in _BARE for w in after)
        bare = bare and any(_kind(w) in ("S:", "D:") for w in after)
        if bare and sided and any(_kind(w) == "S:" for w in after):
            bare = False  # ("Bottom rooms. North side.": a second place, not a narrower one)
        typed = any(_kind(w) == "T:" for w in before)
        if typed and bare:
            # one place, "offices north side" (after a comma, "ones" would find no region to
            # narrow: "Offices. North side. The ones by the lobby.")
            out[k] = ""
        elif typed and "ones" in after and not own:
            out[k] = ","
        else:
            start = k + 1
    return [w for w in out if w]
