"""What a correction takes back: "the top rooms. Actually, no, sorry: the bottom rooms".

Read on the tokens of :mod:`comres.reasoning.prior_grammar` before the lists that say their
own order (:mod:`comres.reasoning.prior_sequence`): :func:`after_retraction` keeps the words
after the last correction, with the side, depth and region type a correction does not name.
Corrections are phrases ("no wait", "scratch that", "I was wrong", "I misspoke"), spoken ones
with no commas ("the top rooms uh no the bottom rooms"), "I said X but it's actually Y", a
later sentence with "instead", and a move of the object ("the janitor moved everything into
the bottom rooms"). docs/offline-reasoner.md (*Prior grounding*) documents each.
"""

from __future__ import annotations

from comres.reasoning.prior_lexicon import names_place, sentence_end, sentence_start
from comres.reasoning.prior_lexicon import word_kind as _kind

__all__ = ["after_retraction", "hesitant_corrections", "is_place"]


def is_place(word: str) -> bool:
    """Whether ``word`` alone is a side, depth or region type ("bottom", "deep", "rooms")."""
    return _kind(word) in ("S:", "D:", "T:")


#: words that take back what was said before them: "the top rooms. Actually, no, sorry: the
#: bottom rooms" is the bottom rooms
_RETRACTIONS = (
    ("actually", "no"),
    ("actually", ",", "no"),
    ("no", "wait"),
    ("no", ",", "wait"),
    ("wait", ",", "no"),
    ("wait", "no"),
    ("scratch", "that"),
    ("correction",),
    ("i", "meant"),
    ("i", "was", "wrong"),
    ("forget", "that"),
    ("ignore", "that"),
    ("or", "rather"),  # "the top rooms, or rather the bottom rooms"
    ("i", "mean"),  # "near the entrance, sorry, I mean the far end"
    ("my", "mistake"),
    ("make", "that"),  # "Bottom rooms near the entrance. Actually, make that near the far end."
    ("make", "it"),
    ("no", ",", "sorry"),
    ("no", "sorry"),
    ("my", "bad"),
    ("oops",),
    ("more", "like"),  # "near the entrance. Well, not really near, more like the middle"
    ("no", "actually"),  # "... no wait top rooms... no actually bottom rooms"
    ("no", ",", "actually"),
    ("never", "mind", ","),  # "Check the north labs. Never mind, it's in the corridor."
    ("never", "mind", "."),
    ("or", "no", ","),  # "by the entrance, or no, rather by the far end"
    ("no", ",", "rather"),
    ("hold", "on"),  # "Hallway. No, hold on. The north offices by the lobby."
    ("hang", "on"),
    ("misspoke",),  # "Sorry, I misspoke: the far bottom rooms."
    ("what", "am", "i", "saying"),
    ("scratch", "what", "i", "said"),  # "Scratch what I said about the hallway; ..."
    ("forget", "what", "i", "said"),
    ("ignore", "what", "i", "said"),
    # "It was in the top rooms but someone moved it, so now the bottom rooms"
    ("someone", "moved", "it"),
    ("somebody", "moved", "it"),
    ("they", "moved", "it"),
    ("he", "moved", "it"),
    ("she", "moved", "it"),
    ("got", "it", "backwards"),  # "the far end, no I got it backwards, the near end"
    ("got", "that", "backwards"),
    ("had", "it", "backwards"),
    ("the", "other", "way", "round"),
    ("the", "other", "way", "around"),
    ("reverse", "that"),  # (with sides before it, prior_rewrites has swapped them)
)


_EVERY_SIDE = [[a, b] for a in ("both", "either", "each") for b in ("sides", "side")]


def after_retraction(words: list[str]) -> list[str]:
    """``words`` after the last phrase that takes back what was said before it; a correction
    that names no region type keeps the side and type said before it ("the bottom rooms near
    the entrance, sorry, I mean near the far end": the bottom rooms near the far end)."""
    words = _joined_wrong_about(words)
    cut = _last_cut(words)
    start = cut
    while cut and cut < len(words) and words[cut] in (",", ".", ";"):
        cut += 1
    after = words[cut:]
    if not start or any(_kind(w) == "T:" and w not in ("ones", "one") for w in after):
        return after
    if after[:2] in _EVERY_SIDE:
        # "Top rooms. Deep ones. Actually both sides.": the place said before, on every side
        kept = [w for w in words[:start] if _kind(w) in ("T:", "D:")]
        return [*kept, *_locator(words[:start]), *after[2:]]
    if not any(_names_place(w) for w in after):
        return after  # "The top rooms. Scratch that.": nothing is left (it had kept them)
    # a correction that names a side replaces the side and keeps the depth: "the far rooms on
    # the top side, sorry, bottom side"; "the ones" are the rooms said before
    sided = any(_kind(w) == "S:" for w in after)
    deep = any(_kind(w) == "D:" for w in after)
    kinds = {"T:"} | ({"D:"} if sided and not deep else {"S:"} if not sided else set())
    kept = [w for w in words[:start] if _kind(w) in kinds]
    if "D:" in kinds:  # "all rooms near the entrance, no sorry, only the bottom ones"
        kept += _locator(words[:start])
    return [*kept, *after] if any(_kind(w) == "T:" for w in kept) else after


def _locator(words: list[str]) -> list[str]:
    """The last "near the entrance" (a preposition, "the", a landmark) of ``words``, if any."""
    for k in range(len(words) - 1, 0, -1):
        if _kind(words[k]) == "L:":
            j = k - 1 if words[k - 1] == "the" else k
            if j and _kind(words[j - 1]) == "P:":
                return words[j - 1 : k + 1]
    return []


def _last_cut(words: list[str]) -> int:
    """Where the last correction in ``words`` ends (0: none). A correction with no place after
    it behind one with a place after it is the speaker's apology, not a second correction
    ("Bottom rooms. Oh wait, it was the top rooms, my bad."); alone it takes back everything
    ("The top rooms. Scratch that.")."""
    cuts: list[int] = []
    for k in range(len(words)):
        for p in _RETRACTIONS:
            if tuple(words[k : k + len(p)]) != p:
                continue
            if p[1:2] == ("moved",) and _hedged_clause(words, k):
                continue  # "..., unless someone moved it into a top room": a second place
            about = words[k + len(p) : k + len(p) + 1] == ["about"]
            if about and p[-1] == "said":
                # "scratch what I said about the hallway; ...": to the end of its clause
                ends = (j for j in range(k + len(p), len(words)) if words[j] in (".", ";", ","))
                cuts.append(next(ends, len(words)))
            elif not about:
                # ("I was wrong about the top rooms": about them only, the lexicon's "not")
                cuts.append(k + len(p))
        # "north rooms, sorry, south rooms": a "sorry" between two places takes back the first
        if (
            k
            and words[k : k + 2] == ["sorry", ","]
            and any(is_place(w) for w in words[k + 2 : k + 6])
        ):
            cuts.append(_echo_end(words, k + 2))
        if words[k] == "actually" and words[k + 1 : k + 3] in _EVERY_SIDE:
            cuts.append(k + 1)  # "Top rooms. Deep ones. Actually both sides."
        cuts += [_spoken_correction(words, k), _said_but(words, k), _moved_to(words, k)]
    cut = max(cuts, default=0)
    placed = [c for c in cuts if c and any(_names_place(w) for w in words[c:])]
    return max(placed) if placed and cut > max(placed) else cut


#: what a hesitation that opens a sentence may stand before, and what makes it no correction
_OPENERS = frozenset({"er", "err", "erm", "um", "umm", "uh", "uhh", "uhm", "hmm"})
_NAMED = frozenset({"side", "end", "wing"})  # (besides any region type: "rooms", "ones")
_ADDS = frozenset({"too", "also", "maybe", "perhaps", "possibly", "either"})
_RANKING = frozenset({"more", "likelier", "less", "likely", "probably", "then", "than"})
_APOLOGIES: tuple[tuple[str, ...], ...] = (("my", "bad"), ("my", "mistake"), ("whoops",))
_APOLOGIES += (("on", "second", "thought"), ("on", "second", "thoughts"))  # ("sorry": _last_cut)


def hesitant_corrections(words: list[str]) -> list[str]:
    """ "bottom offices, far end. Er, top offices.": a hesitation that opens a sentence before
    another place ("[the] <word> rooms / side / ...") is that sentence's "no" (read by
    :func:`after_retraction`, as "top rooms, no, bottom rooms"). It runs before the words that
    say nothing at a sentence's start go; "Um, the corridor too" adds, and "Uh, maybe ..."
    hedges."""
    out = list(words)
    for k in range(len(out) - 3, -1, -1):  # ("Actually, both sides.": its comma goes)
        if out[k : k + 2] == ["actually", ","] and out[k + 2 : k + 4] in _EVERY_SIDE:
            del out[k + 1]
    for k in range(len(out) - 3, 0, -1):
        # "Upper rooms by the entrance. My bad, upper rooms by the middle.": an apology that
        # opens a sentence before a place is its "no" too (the words that say nothing at a
        # sentence's start would drop it)
        said = next((a for a in _APOLOGIES if tuple(out[k : k + len(a)]) == a), None)
        if said and out[k - 1] in (".", ";") and out[k + len(said) : k + len(said) + 1] == [","]:
            # (what the sentence says after it: "..., the corridor is more likely" ranks)
            rest = out[k + len(said) + 1 : sentence_end(out, k)]
            if any(names_place(w) for w in rest[:5]) and not (_ADDS | _RANKING) & set(rest):
                out[k : k + len(said)] = ["no"]
    for k in range(1, len(out) - 1):
        # ("the south ward at the far end, er, the north ward at the far end": between commas
        # after a place, too)
        after_place = out[k - 1] == "," and any(is_place(w) for w in out[max(0, k - 4) : k])
        if not (out[k - 1] in (".", ";") or after_place):
            continue
        if out[k] not in _OPENERS or out[k + 1] != ",":
            continue
        rest = out[k + 2 :]
        rest = rest[1:] if rest[:1] == ["the"] else rest
        end = sentence_end(out, k)
        sentence = out[k:end]
        also = bool(_ADDS & set(sentence)) or any(
            sentence[i : i + 2] == ["as", "well"] for i in range(len(sentence))
        )
        named = len(rest) > 1 and (rest[1] in _NAMED or _kind(rest[1]) == "T:")
        if named and _kind(rest[0]) in ("S:", "D:") and not also:
            out[k] = "no"
    return out


#: sounds a speaker makes before a correction: "the top rooms uh no the bottom rooms"
_HESITATIONS = frozenset(["uh", "um", "er", "err", "erm", "umm", "uhm", "oh", "ah", "hmm"])


def _spoken_correction(words: list[str], k: int) -> int:
    """Where a correction spoken without commas at ``words[k]`` ends (0: none there). After a
    place, "no" before "the" / "not" / a hesitation, after a hesitation ("top rooms uh no
    bottom rooms") or between commas ("top rooms, no, bottom rooms"), "sorry" and "wait"
    before a place, and "actually" between two places take back what came before; "no not
    (or "wait not") the top rooms the bottom rooms" takes back up to its second place ("top
    rooms, no bottom rooms" says the bottom rooms are ruled out and stays as it is)."""
    if (
        words[k] == "actually"
        and k
        and words[k - 1] in ("it", "is", "was")
        and words[k + 1 : k + 2] in (["in"], ["at"], ["near"], ["inside"])
        and any(_names_place(w) for w in words[:k])
        and any(_names_place(w) for w in words[k + 1 : k + 6])
    ):
        return k + 1  # "Check the south rooms. Jo says it's actually in the north rooms."
    # (commas and hesitations between the place and the word do not count: ", er, no,")
    j = k
    while j and words[j - 1] in (",", *_HESITATIONS):
        j -= 1
    paused = j < k
    before = words[max(0, j - 3) : j]
    after = words[k + 1 : k + 6]
    if not any(_names_place(w) for w in before) or not any(_names_place(w) for w in after):
        return 0
    nxt = words[k + 1] if k + 1 < len(words) else ""
    if words[k] == "sorry" or (words[k] == "wait" and nxt != "not"):
        return k + 1  # "top rooms sorry bottom rooms"
    if words[k] == "actually":
        # right after a place, before another: "near the entrance oh actually the far end",
        # or "it is actually in ..." ("the top rooms are actually the likeliest" says how
        # likely they are)
        said = j and _names_place(words[j - 1])
        return k + 1 if said and (_names_place(nxt) or nxt in ("the", "in", "at", "near")) else 0
    if words[k] not in ("no", "wait"):
        return 0
    if k and words[k - 1] in (".", ";") and nxt in (".", ",", ";"):
        return k + 1  # "Lower offices. No. Upper offices.": a sentence of its own
    if paused and nxt in (",", "."):
        return k + 1  # "the south rooms, er, no, the north rooms", "top rooms, no, bottom rooms"
    if paused and words[k - 1] == ",":
        return 0  # "top rooms, no bottom rooms": the bottom rooms are ruled out
    before = [*before, *words[j:k]]
    if not (nxt in ("the", "not", *_HESITATIONS) or before[-1] in _HESITATIONS):
        return 0  # ("wait" came here before "not" only)
    if nxt != "not":
        return k + 1
    j = k + 2  # "no not the top rooms": the phrase it repeats, then the place it means
    while j < len(words) and words[j] in ("the", "in", "at"):
        j += 1
    while j < len(words) and (_names_place(words[j]) or words[j] in ("there", "that", "one")):
        j += 1
    rest = words[j : j + 3]
    return j if rest and (_names_place(rest[0]) or rest[0] == "the") else k + 1


#: verbs that take the object somewhere: "the janitor moved everything into the bottom rooms"
_TRANSFERS = frozenset(
    {"moved", "took", "carried", "brought", "set", "stacked", "stashed", "hung", "placed"}
    | {"stored", "returned"}
)
_TO = frozenset({"to", "into", "in", "inside", "onto"})
_NEGATORS = frozenset({"not", "nobody", "noone", "never", "no", "neither", "nor"})


def _moved_to(words: list[str], k: int) -> int:
    """Where a move of the object to a new place starts (0: none at ``words[k]``): "Mark saw
    it in the hallway, but the janitor moved everything into the bottom rooms" keeps from
    "into" on (where it was before goes). Up to four words may stand between the verb and
    its preposition ("took her laptop to", "set it up in"; four: "carried the stack of papers
    into"); a place among them, a hedge or a
    condition before it, or a "not" leaves the text as it is."""
    if words[k] not in _TRANSFERS or not any(_names_place(w) for w in words[:k]):
        return 0
    start = sentence_start(words, k, (".", ";", ","))
    if _hedged_clause(words, k) or _NEGATORS & set(words[start:k]):
        return 0
    for j in range(k + 1, min(k + 6, len(words))):
        if words[j] in (".", ";", ",") or _names_place(words[j]):
            return 0
        if words[j] in _TO and any(_names_place(w) for w in words[j + 1 : j + 5]):
            return j
    return 0


def _echo_end(words: list[str], k: int) -> int:
    """Past the "not X," that repeats what a correction takes back ("Deep in the south rooms.
    Sorry, not deep, the middle."): where the place it means starts (``k`` without one)."""
    if words[k : k + 1] != ["not"]:
        return k
    comma = next((i for i in range(k + 1, min(k + 6, len(words))) if words[i] == ","), None)
    if comma is None or not any(_names_place(w) for w in words[k + 1 : comma]):
        return k
    return comma + 1 if any(_names_place(w) for w in words[comma + 1 : comma + 5]) else k


def _hedged_clause(words: list[str], k: int) -> bool:
    """Whether the clause before ``words[k]`` is a condition or a hedge ("unless", "maybe")."""
    start = sentence_start(words, k, (".", ";", ","))
    return any(w in _CONDITIONAL for w in words[start:k])


_CONDITIONAL = frozenset(
    {"unless", "if", "maybe", "perhaps", "possibly", "could", "might", "may", "unclear"}
)


def _said_but(words: list[str], k: int) -> int:
    """Where a retraction that opens at ``words[k]`` ends (0: none): "I said the bottom rooms
    earlier but it's actually the top rooms" (after its "but"), and a later sentence that
    says "instead" ("Check the north offices. Update: it's in the south offices instead.":
    from that sentence on)."""
    if words[k] == "instead" and words[k + 1 : k + 2] != ["of"]:
        opening = sentence_start(words, k)
        said = any(_names_place(w) for w in words[:opening])
        return opening if said and any(_names_place(w) for w in words[opening:k]) else 0
    if words[k] != "i" or words[k + 1 : k + 2] not in (["said"], ["thought"], ["told"]):
        return 0
    for j in range(k + 2, len(words)):
        if words[j] in (".", ";"):
            return 0
        if words[j] == "but":
            place_before = any(_names_place(w) for w in words[k:j])
            return j + 1 if place_before and any(_names_place(w) for w in words[j:]) else 0
    return 0


def _names_place(word: str) -> bool:
    """Whether ``word`` alone is a place or a landmark ("entrance"), or ends one ("first
    half", "far end")."""
    return names_place(word) or word in ("half", "end")


def _joined_wrong_about(words: list[str]) -> list[str]:
    """ "I was wrong earlier about ...": "wrong about" (the words between it go)."""
    out = list(words)
    for k in range(len(out) - 1, -1, -1):
        if out[k] in ("wrong", "mistaken"):
            j = k + 1
            while j < len(out) and out[j] in ("earlier", "before", "then", "there"):
                j += 1
            if out[j : j + 1] == ["about"]:
                del out[k + 1 : j]
    return out
