"""The prior grammar: natural-language Key Initial Information to groups of spatial terms.

The subject stripper and the split into "or" groups of "and" items, over the
lexicon of :mod:`comres.reasoning.prior_lexicon`; :mod:`comres.reasoning.prior` grounds the
terms on a layout. The grammar itself is documented there.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

__all__ = ["Item", "parse_groups", "parse_ranked_groups", "resolve_item"]

from comres.reasoning import prior_clauses as _clauses
from comres.reasoning import prior_ranking as _rank
from comres.reasoning import prior_sharing as _sharing
from comres.reasoning.prior_corrections import hesitant_corrections
from comres.reasoning.prior_lexicon import ANCHORS as _ANCHORS
from comres.reasoning.prior_lexicon import FILLERS as _FILLERS
from comres.reasoning.prior_lexicon import MAX_PHRASE as _MAX_PHRASE
from comres.reasoning.prior_lexicon import PHRASES as _PHRASES
from comres.reasoning.prior_lexicon import PLACE_KINDS as _PLACE_KINDS
from comres.reasoning.prior_lexicon import PREPOSITIONS as _PREPOSITIONS
from comres.reasoning.prior_lexicon import lex as _lex
from comres.reasoning.prior_lexicon import word_kind as _kind
from comres.reasoning.prior_order import order_words
from comres.reasoning.prior_sharing import spatial as _spatial
from comres.reasoning.prior_story import story_breaks
from comres.reasoning.prior_words import tokens as _tokens

_CONDITIONS = frozenset(["if", "should", "unless"])


#: verbs that end a subject before its preposition: "the dog ran into the bottom rooms", "I
#: left my keys in ...", "(the cat is) hiding in ..."
#: (verbs said of people or robots, "parked", "standing", "ended", are none: "the robots are
#: parked at the entrance" is no subject of the target's place)
_SUBJECT_VERBS = frozenset(
    {"ran", "run", "runs", "went", "goes", "rolled", "hiding", "hid", "hides", "put", "lost"}
    | {"stashed", "forgot", "lying", "fell", "crawled", "flew", "escaped", "left", "lay", "lies"}
    | {"hide", "turned", "mounted", "installed", "found", "dumped", "tossed", "thrown", "threw"}
    | {"slid", "misplaced", "forgotten", "abandoned", "dropped", "moved", "rolled", "carried"}
    | {"landed", "crashed"}
)
_HEDGE_WORDS = frozenset(["probably", "most", "likely", "maybe", "possibly", "perhaps", "also"])
_INTO = _PREPOSITIONS | {"into", "under", "within", "down", "toward", "towards", "through"}


def _is_verb(words: list[str], k: int) -> bool:
    """Whether ``words[k]`` is a verb that ends a subject; "left" is the side next to a place
    word ("the top left room", "the left end")."""
    if words[k] != "left":
        return words[k] in _SUBJECT_VERBS
    around = [words[k - 1] if k else "", words[k + 1] if k + 1 < len(words) else ""]
    return not any(_kind(w) in ("S:", "D:", "T:", "L:", "E:") for w in around)


def _strip_verb_subject(words: list[str]) -> list[str]:
    """Drop a leading subject that a verb ends before its preposition ("the dog ran into the
    bottom rooms"), when it holds no spatial term; its "not" and "maybe" stay."""
    p = next(
        (i for i, w in enumerate(words) if w in _INTO or _kind(w) == "D:"),
        None,
    )  # ("it turned up deep in the corridor": the depth opens the place)
    if p is None or not any(_is_verb(words, k) for k in range(p)):
        return words
    if any(_PHRASES.get(tuple(words[p - 1 : p + n])) == ("N:done",) for n in (1, 2)):
        return words  # ("I went through the far rooms": "went through" is searched)
    # ("Sarah left her bag in ...": the verb "left", not the side)
    head = _lex([w for k, w in enumerate(words[:p]) if not (w == "left" and _is_verb(words, k))])
    # ("the janitor found it and put it in ...": one subject, two verbs)
    if not all(x.startswith("?") or x in (*_NEG, *_rank.LEVELS, "C:and") for x in head):
        return words
    if any(x.startswith("?") and x[1:] not in words[:p] for x in head):
        return words  # a phrase the lexicon rejects ("the first one"), not a subject
    kept = (*_NEG, *_rank.LEVELS)
    return [x for x in words[:p] if (_PHRASES.get((x,)) or ("",))[0] in kept] + words[p:]


def _strip_subject(words: list[str]) -> list[str]:
    """Drop a leading subject ("the red mug is ...", "the dog ran into ...") when it holds
    no spatial term."""
    if words[:1] and words[0] in _CONDITIONS:
        return words  # "if it is not in ...": a condition, not a subject
    words = _strip_report(words)
    return _strip_verb_subject(_strip_anchor_subject(_strip_done_subject(words)))


_REPORTS = frozenset(
    {"said", "says", "thinks", "mentioned", "reckons", "claims", "swears", "believes"}
    | {"suspects", "told", "tells", "reported", "noted", "wrote", "insists"}
)


def _strip_report(words: list[str]) -> list[str]:
    """ "The guy at reception said it's in ...", "Per Dr. Okafor's notes, ...": who said it
    goes (words that name no place before a reporting verb, or a leading "per" / "according
    to" up to its comma)."""
    if (words[:1] == ["per"] or words[:2] == ["according", "to"]) and "," in words:
        return words[words.index(",") + 1 :]
    k = next((i for i, w in enumerate(words) if w in _REPORTS), None)
    if k and not any(x[:2] in _PLACE_KINDS or x[:2] == "N:" for x in _lex(words[:k])):
        rest = words[k + 1 :]
        return rest[1:] if rest[:1] in (["me"], ["us"], ["that"]) else rest
    return words


def _strip_done_subject(words: list[str]) -> list[str]:
    """ "Priya already looked through the bottom rooms and the hallway": who searched goes,
    so that the "searched" opens what it lists (unknown words, and fillers, before it)."""
    unknown = False
    for i in range(len(words)):
        keys = [tuple(words[i : i + n]) for n in range(_MAX_PHRASE, 0, -1)]
        known = next((_PHRASES[k] for k in keys if k in _PHRASES), None)
        if known is not None and known[:1] == ("N:done",):
            return words[i:] if i and unknown else words
        if known or (known is None and words[i] not in _FILLERS and not words[i].isalpha()):
            return words
        unknown = unknown or (known is None and words[i] not in _FILLERS)
    return words


def _strip_anchor_subject(words: list[str]) -> list[str]:
    """Drop a leading subject that an anchor verb ends ("the red mug is ...")."""
    for i, w in enumerate(words):
        if w in _ANCHORS:
            head = _lex(words[:i])
            if all(s.startswith("?") or s in (*_NEG, *_rank.LEVELS) for s in head):
                rest = words[i + 1 :]
                # "... was (probably) left near the door": the verb, not the side
                j = next((j for j, x in enumerate(rest) if x not in _HEDGE_WORDS), len(rest))
                if j + 1 < len(rest) and rest[j] == "left" and rest[j + 1] in _PREPOSITIONS:
                    rest = rest[:j] + rest[j + 1 :]
                # "the mug can't be in the corridor": the subject goes, its "not" (and a
                # "maybe") stays
                kept = (*_NEG, *_rank.LEVELS)
                return [x for x in words[:i] if (_PHRASES.get((x,)) or ("",))[0] in kept] + rest
            break
    return words


@dataclass
class Item:
    """One "and" item: its symbols, whether it is negated and its words; ``exception`` marks
    a negated item brought in by "except" or "but not", ``refines`` one after a comma that
    no "and" / "or" follows ("deep in the corridor, close to the start": a second description
    of the same place, not a list), ``spares`` what "except" takes out of the ruled-out item
    before it ("we searched all the rooms except the top ones": the top rooms are left),
    ``after_but`` one that "but" brings in; ``sentence`` counts the sentence ends before it."""

    negated: bool
    symbols: list[str]
    text: str
    exception: bool = False
    refines: bool = False
    spares: bool = False
    after_but: bool = False
    sentence: int = 0


_NEG = ("N:not", "N:bare", "N:done")
_LOCATES = ("P:near", "P:beside")
_SCOPE_ENDS = frozenset(
    ["C:stop", "C:but", "C:except", "C:then", "C:more", "C:maybe", "C:less", "C:alt", "N:avoid"]
)


def _split(symbols: list[str]) -> tuple[list[list[Item]], list[int]]:
    """Split into OR-groups of AND-items (commas follow the list's final connective), with
    each group's rank (0 the most likely): by the order ("then" puts the next group one
    place later), then by how likely a group says it is ("maybe" below, "probably" or "but
    more likely" above a plain one); "or" ranks alike.

    A ruling-out verb ("avoid") negates every item it lists, up to a sentence end, "but",
    "then", or a comma after which no "and" / "or" follows; a plain "not" that opens the prior
    before a literal "or" negates the whole list (neither). Negated items that open the first
    alternative or close the last one (exceptions) are every alternative's.
    """
    # (an "and", "but" or sentence end that opens a hedged alternative still makes the commas
    # "and": "in the corridor, near the bottom rooms; possibly the top rooms")
    # (so does one between two places that say how likely each is: "the rooms, probably the
    # bottom ones, at the far end" keeps its last comma an "and")
    has_and = any(
        s in ("C:and", "C:same", "C:except", "C:but", "C:stop", "N:avoid") for s in symbols
    )
    has_or = any(s in ("C:or", *_rank.RANKED) for s in symbols)
    symbols = _rank.mark_alternatives(symbols)
    comma = "C:orc" if has_or and not has_and else "C:andc"
    symbols = [comma if s == "C:comma" else s for s in symbols]
    # whether an "avoid" list goes on past each comma: an explicit "and" / "or" follows
    # before the scope would end anyway
    goes_on = [False] * len(symbols)
    ahead = False
    for k in range(len(symbols) - 1, -1, -1):
        goes_on[k] = ahead
        if symbols[k] in ("C:and", "C:or"):
            ahead = True
        elif symbols[k] in _SCOPE_ENDS:
            ahead = False
    alts = [_rank.Alt()]
    cur: list[str] = []
    neg_next = False  # the next item is negated (after "except", inside a scope)
    exception = False  # ... and is an exception, shared by every alternative
    after_but = False
    refines = False  # the next item follows a comma that no "and" / "or" follows
    scope = ""  # "avoid" (a ruling-out verb) or "neither" (a leading plain "not" before "or")
    same = False  # the next item is ruled out if the one before it is ("and so are ...")
    spare = False  # the next item is what "except" takes out of a ruled-out one
    stops = 0  # the sentence ends so far

    def flush() -> None:
        nonlocal cur, neg_next, exception, after_but, refines, same, spare
        # "the rooms far from the entrance": a "not" after the item's own terms rules out only
        # what follows it (the rooms, not near the entrance), unless the item is already ruled
        # out as a whole ("avoid the rooms far from ...")
        cut = next(
            (k for k, x in enumerate(cur) if x in _NEG and _spatial(cur[:k]) and _spatial(cur[k:])),
            None,
        )
        parts = [cur] if cut is None or neg_next else [cur[:cut], cur[cut:]]
        for n, part in enumerate(p for p in parts if p):
            neg = neg_next and not n
            before = alts[-1].items[-1] if alts[-1].items else None
            if same and not n and before is not None:
                neg, exception = before.negated, before.exception
            scoped = neg  # ruled out by a verb or "nothing in" before the item
            syms = []
            done = False  # a "searched" seen: a later "nothing (there)" says it again
            for j, sym in enumerate(part):
                if sym == "N:done" and scoped:
                    continue  # "nothing in the corridor (checked at 8am)": said twice
                trailing = not _spatial(part[j + 1 :])
                if sym in ("N:bare", "N:not") and (done or scoped) and trailing:
                    continue  # "checked the south rooms already nothing there": said twice
                if sym in _NEG:
                    neg = not neg
                    scoped = False
                    done = done or sym == "N:done"
                else:
                    syms.append(sym)
            exc = not n and neg and (exception or (after_but and part[0] in _NEG))
            last = alts[-1].items[-1] if alts[-1].items else None
            if (  # "in the corridor, near the bottom rooms": which stretch of it
                refines
                and not neg
                and last
                and not last.negated
                and part[0] in _LOCATES
                and _locator(last.symbols + syms) is not None
            ):
                last.symbols += syms
                last.text += " , " + " ".join(part)
                continue
            host = _locator_host(alts[-1].items, syms) if refines and not neg else None
            if host is not None and part[0] in _LOCATES:
                # "in the corridor, toward the far end, next to the bottom rooms": the depth
                # between them refines the corridor too
                items = alts[-1].items
                for between in items[host + 1 :]:
                    items[host].symbols += between.symbols
                    items[host].text += " , " + between.text
                del items[host + 1 :]
                items[host].symbols += syms
                items[host].text += " , " + " ".join(part)
                continue
            spares = spare and not n and not neg
            but = after_but and not n
            item = Item(
                negated=neg,
                symbols=syms,
                text=" ".join(part),
                exception=exc,
                refines=refines and not n,
                spares=spares,
                after_but=but,
                sentence=stops,
            )
            alts[-1].items.append(item)
        cur = []
        neg_next = exception = after_but = refines = same = spare = False

    for k, s in enumerate(symbols):
        if s in _rank.LEVELS:
            alt = alts[-1]
            alt.less = alt.less or s == "M:less"
            # ("... there is a spill there. It's probably in the corridor or the bottom rooms":
            # said before the "or" list that its own sentence opens, it is the list's)
            rest = symbols[k + 1 :]
            sentence = rest[: rest.index("C:stop")] if "C:stop" in rest else rest
            opens_list = not cur and k and symbols[k - 1] == "C:stop" and "C:or" in sentence
            if (cur or alt.items) and not opens_list:
                alt.trail = _rank.LEVELS[s]  # "the bottom rooms more likely"
            elif alt.opener != "C:more":  # (no weaker than "maybe" / "but likelier" said)
                alt.level = max(alt.level, 1) if _rank.LEVELS[s] > 0 else min(alt.level, -1)
                alt.said = True
            continue
        opens_neither = len(alts) == 1 and not alts[0].items and cur[:1] == ["N:bare"]
        if s == "C:or" and not scope and opens_neither:
            scope = "neither"  # "not in the top or bottom rooms": neither
        in_list = s == "C:or" or (scope == "avoid" and (s == "C:and" or goes_on[k]))
        if scope and s in ("C:or", "C:and", "C:andc") and in_list:
            flush()  # the scope's next item
            neg_next, exception = True, scope == "avoid"
        elif s in ("C:or", "C:orc") and not cur and not alts[-1].items and len(alts) > 1:
            continue  # "the top rooms, then, the corridor": the ranked alternative stays open
        elif s in ("C:or", "C:orc", *_rank.RANKED):
            negated_condition = s == "C:orc" and cur[:1] and cur[0] in _NEG
            flush()
            if not negated_condition:  # "away from the entrance, in the top or ...": a condition
                # after the last alternative that holds items; an empty one (the comma's, in
                # "the lower rooms, then again maybe ...") gives way
                before = next((a for a in reversed(alts) if a.items), alts[-1])
                if not alts[-1].items:
                    alts.pop()
                # ("It's probably in the top rooms. Or the corridor.": an afterthought, not
                # one list with the sentence before)
                after_stop = s == "C:or" and k and symbols[k - 1] == "C:stop"
                alts.append(_rank.next_alt("C:alt" if after_stop else s, before))
            scope = ""
        elif s in ("C:and", "C:andc", "C:stop", "C:same"):
            flush()
            stops += s == "C:stop"
            scope = ""
            refines = s == "C:andc" and not goes_on[k]
            same = s == "C:same"
        elif s == "C:but":
            flush()
            scope = ""
            after_but = True
        elif s == "C:except":
            flush()
            scope = ""
            last = alts[-1].items[-1] if alts[-1].items else None
            if last is not None and last.negated and not last.spares and _spatial(last.symbols):
                spare = True  # "we searched every south room except the last one"
            else:
                neg_next = exception = True
        elif s == "N:avoid" or (
            # "we checked the corridor and the top rooms": a "searched" before what it lists
            s == "N:done"
            and not cur
            and symbols[k + 1 : k + 2]
            and _spatial(symbols[k + 1 : k + 2])
        ):
            flush()
            scope = "avoid"
            neg_next = exception = True
        else:
            cur.append(s)
    flush()
    alts = [a for a in alts if a.items]
    if len(alts) == 1 and alts[0].less:
        # "the corridor is less likely": less likely than everywhere else
        items = alts[0].items
        return [[replace(it, negated=not it.negated) for it in items], items], [0, 1]
    _rank.settle_levels(alts)
    alts = _rank.refine_hedged(alts)
    # the order first, then how likely each says it is: 0 the most likely
    keys = sorted({(a.seq, -a.level) for a in alts})
    ranks = [keys.index((a.seq, -a.level)) for a in alts]
    return _sharing.share_parts([a.items for a in alts], ranks)


_HOST_REACH = 6


def _locator_host(items: list[Item], syms: list[str]) -> int | None:
    """The index of the corridor item that a locator ``syms`` after refining depths says
    which stretch of ("in the corridor, toward the far end, next to the bottom rooms"), or
    None: the items after it must be plain refinements that name no region type."""
    between: list[str] = []  # the symbols of items[k + 1 :], grown one item at a time
    # (a few refinements back at most: a list of hundreds stays linear)
    for k in range(len(items) - 2, max(-1, len(items) - 2 - _HOST_REACH), -1):
        it = items[k + 1]
        if not it.refines or it.negated or any(x.startswith("T:") for x in it.symbols):
            return None
        between = it.symbols + between
        host = items[k]
        # (only an item with the corridor can host: a long list stays linear per call)
        if host.negated or "T:corridor" not in host.symbols:
            continue
        if _locator(host.symbols + between + syms) is not None:
            return k
    return None


def _locator(syms: list[str]) -> int | None:
    """Where a corridor's locator starts: "the corridor near / beside the top rooms" names the
    corridor, and the rooms after "near" only say which part of it (the index of that
    "near"; None when the item has no such phrase)."""
    first = next((k for k, s in enumerate(syms) if s.startswith("T:")), None)
    if first is None or syms[first] != "T:corridor":
        return None
    if first and syms[first - 1].startswith(("D:", "L:", "P:", "E:")):
        return None  # "deep in the corridor", "rooms along the corridor": the corridor frames
    for k in range(first + 1, len(syms) - 1):
        if syms[k] in _LOCATES:
            rest = syms[k + 1 :]
            head = [x for x in rest if not x.startswith(("S:", "D:"))]
            return k if head[:1] == ["T:rooms"] else None
    return None


_FAR = ("D:far", "D:deep")


def resolve_item(item: Item) -> tuple[list[str], list[str]]:
    """Turn an item's symbols into terms; return (terms, problems). A corridor's locator
    ("the corridor near the top rooms") comes last, as ``F:alongside`` and its own terms
    prefixed with ``@``."""
    problems = [s[1:] for s in item.symbols if s.startswith("?")]
    syms = [s for s in item.symbols if not s.startswith("?")]
    cut = _locator(syms)
    if cut is not None:
        own, _ = resolve_item(Item(item.negated, syms[:cut], item.text))
        where, _ = resolve_item(Item(False, syms[cut + 1 :], item.text))
        return own + ["F:alongside"] + ["@" + t for t in where], problems
    terms: list[str] = []
    for k, s in enumerate(syms):
        prev = syms[k - 1] if k else ""
        nxt = syms[k + 1] if k + 1 < len(syms) else ""
        if s == "L:entrance" and prev != "P:near" and any(x in _FAR for x in syms[:k]):
            continue  # "the rooms farthest from the entrance": where "far" is measured from
        if s == "L:entrance":
            terms.append("D:near")
        elif s in ("P:near", "P:beside") and nxt != "T:corridor":
            if not nxt.startswith(("L:", "T:", "S:", "D:", "E:")):
                problems.append("near (what?)")
        elif s == "T:corridor" and prev.startswith(("D:", "L:", "E:")) and "P:place" not in syms:
            terms.append("F:depth")
        elif s == "T:corridor" and prev == "P:beside":
            terms += ["F:rel", "T:rooms"]  # beside the corridor: the rooms by it
        elif s == "T:corridor" and prev.startswith("P:"):
            terms.append("F:rel")
        elif (
            s in ("S:left", "S:right") and nxt == "P:hand" and syms[k + 2 : k + 3] == ["T:corridor"]
        ):
            terms.append("H:" + s[2:])  # the corridor's left: the layout says which side that is
        elif s.startswith(("S:", "D:", "T:", "E:")):
            terms.append(s)
    if not any(t.startswith(("S:", "D:", "T:", "F:", "E:")) for t in terms) and not problems:
        problems.append("no spatial term")
    return terms, problems


def parse_groups(text: str) -> list[list[Item]]:
    """``text`` as "or" groups of "and" items (a subject without a spatial term that opens a
    sentence is skipped; unknown words stay in the items as ``?word`` symbols)."""
    return parse_ranked_groups(text)[0]


def _words(text: str) -> list[str]:
    """The word passes, in order: tokens, the clause rewrites that the order words must see
    (:mod:`comres.reasoning.prior_clauses`), the order words, then the clause passes that
    read the sentences they leave."""
    words = _tokens(text)
    for before in (
        hesitant_corrections,
        _clauses.for_both,
        _clauses.polite_prefix,
        _clauses.comparatives,
        _clauses.start_with,
        _clauses.but_only,
        _clauses.trailing_sides,
        _clauses.adjective_near,
        _clauses.ones_sentence,
    ):
        words = before(words)
    words = order_words(_clauses.same_too(words))
    return _clauses.shared_done(_clauses.clause_breaks(words))


def parse_ranked_groups(text: str) -> tuple[list[list[Item]], list[int]]:
    """:func:`parse_groups` with each group's rank: 0 the most likely, 1 the one to look at
    next ("the bottom rooms, then the top rooms"), and so on (ranks 0, 1, ... with no gaps;
    an alternative that "but more likely" brings in ranks above the one before it)."""
    # (a story that no known verb ends is ended before its place after the subjects go)
    groups, ranks = _split(_lex(story_breaks(_clauses.by_sentence(_words(text), _strip_subject))))
    if groups:
        _sharing.resolve_ones(groups)
        _sharing.corridor_pointed_to(groups)
        _sharing.resolve_there(groups)
        _sharing.later_depth(groups, ranks)
    return groups, ranks
