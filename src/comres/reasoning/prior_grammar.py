"""The prior grammar: natural-language Key Initial Information to groups of spatial terms.

The lexicon (longest-match phrases to symbols), the tokenizer, the subject stripper and the
split into "or" groups of "and" items; :mod:`comres.reasoning.prior` grounds the terms on a
layout. The grammar itself is documented there.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Item", "parse_groups", "resolve_item"]

# ----------------------------------------------------------------------------- lexicon
_PHRASES: dict[tuple[str, ...], tuple[str, ...]] = {}


def _add(symbols: tuple[str, ...], phrases: str) -> None:
    """Register ``|``-separated phrases as ``symbols``."""
    for p in phrases.split("|"):
        _PHRASES[tuple(p.split())] = symbols


def _combos(*parts: str) -> str:
    """Every phrase made of one ``|``-separated choice per part, in order (an empty choice
    leaves the part out): ``_combos("past|before", "|the", "middle")``."""
    out = [""]
    for part in parts:
        out = [f"{a} {b}" for a in out for b in part.split("|")]
    return "|".join(" ".join(p.split()) for p in out)


_add(("S:top",), "top|upper|uppermost|topmost|north|northern|northward")
_add(("S:bottom",), "bottom|lower|lowest|bottommost|south|southern|southward")
_add(("S:left",), "left|leftmost|west|western|westward|left hand|far left|far west|very left")
_add(("S:right",), "right|rightmost|east|eastern|eastward|right hand|far right|far east|very right")
_add(("S:top",), "far top|far north|very top")
_add(("S:bottom",), "far bottom|far south|very bottom")
_add(("S:top", "S:right"), "northeast|north east|northeastern")
_add(("S:top", "S:left"), "northwest|north west|northwestern")
_add(("S:bottom", "S:right"), "southeast|south east|southeastern")
_add(("S:bottom", "S:left"), "southwest|south west|southwestern")
_add(("S:top", "P:rel"), "above|over|north of")
_add(("S:bottom", "P:rel"), "below|beneath|under|underneath|south of")
_add(("S:left", "P:rel"), "west of")
_add(("S:right", "P:rel"), "east of")
# a hand, not a compass side: "on the left of the corridor" (see resolve_item)
_add(("S:left", "P:hand"), "left of|left side of|left hand side of|lefthand side of")
_add(("S:right", "P:hand"), "right of|right side of|right hand side of|righthand side of")
_add(("P:rel",), "along|alongside|opposite")
# next to something: of the corridor, the rooms by it (not the corridor); otherwise near it
_add(
    ("P:beside",),
    "beside|off|adjacent to|lining|either side of|both sides of|each side of|either side|"
    "both sides",
)
_add(
    ("P:near",),
    "near|nearby|close to|next to|near to|by|around|closest to|right next to|right by|in front of|"
    "right near|right beside|against|up against",
)
# intensifiers and the like that would otherwise read as a side ("right at", "all over")
_add((), "right at|right in|right on|right inside|all over|over by|over at|over in|all the way")
# "the far rooms on either side": no side; "either side of the corridor" is P:beside (above)
_add((), "either side|both sides|each side|either sides")
_add(
    ("D:deep",),
    "deep|deeper|deepest|deep inside|far|farther|further|back|rear|"
    "remote|distant|far away|far inside|second half|back half|latter half|far half",
)
_add(
    ("D:far",),
    "far end|far ends|other end|back end|end of|ends of|the end|very end|at the end|terminus|"
    "end|ends|farthest|furthest|last",
)
_add(
    ("D:far", "D:near"),
    "either end|both ends|each end|either ends|one end|one of the ends|one of the two ends",
)
# "the near rooms", "the near end": the entrance's side ("near the rooms" stays a preposition)
_add(
    ("D:near",),
    "the near|the nearby|the nearest|the closest|the nearer|the closer|entrance end|front",
)
_add(("D:near",), _combos("the|", "near|nearer|nearest|closer|closest|front|entrance", "end"))
# "the west end of the hallway": the end on that side, the entrance's or the far one
for _side, _words in (
    ("left", "left|left hand|west|western"),
    ("right", "right|right hand|east|eastern"),
    ("top", "top|upper|north|northern"),
    ("bottom", "bottom|lower|south|southern"),
):
    _add((f"E:{_side}",), _combos("|far|very|extreme", _words, "end"))
_add(("D:mid",), "middle|center|centre|central|mid|halfway|half way|midway|midpoint")
_add(("D:mid",), "neither end|neither of the ends|at neither end|not at either end")
# "from the entrance to the far end": every depth, so no depth term
_add(
    (),
    _combos(
        "from the",
        "entrance|start|beginning|near end|front",
        "to the",
        "far end|end|other end|back",
    ),
)
_add((), "from one end to the other|end to end|from end to end")
_add(("D:near",), "first half|front half|first few|first couple of|first couple|first ones")
_add(("D:far",), "last few|last couple of|last couple|last ones")


# the farther and the nearer half: "beyond the middle of the corridor", "before the middle"
_MIDDLES = "middle|center|centre|halfway point|half way point|midpoint|halfway mark"
_BETWEEN = "middle|center|centre|halfway point|midpoint"
_add(
    ("D:deep",),
    _combos("past|beyond|after|further than|farther than|deeper than", "|the", _MIDDLES),
)
_add(("D:deep",), "past halfway|beyond halfway|more than halfway|over halfway")
_add(
    ("D:front",),
    _combos("before|short of|not as far as|nearer than|closer than|up to", "|the", _MIDDLES),
)
_add(("D:front",), "nearer half|near half|closer half|less than halfway|not halfway")
_add(
    ("D:front",),
    _combos("between the", "entrance|start|entry|beginning|lobby", "and the", _BETWEEN),
)
_add(("D:deep",), _combos("between the", _BETWEEN, "and the", "end|far end|back|other end"))
_add(
    ("L:entrance",),
    "entrance|entry|entryway|start|starting point|start point|starting position|"
    "starting positions|start position|start positions|starting area|start area|beginning|"
    "where the robots start|where the robots started|where robots start|"
    "where the robots enter|doorway|where we start|where we started|where we entered|"
    "where we came in|where they started|where the team started|where the team starts|"
    "front door|main entrance|lobby",
)
# "nowhere near the entrance" says more than "not near" it (a ramp that leaves the rooms at a
# third of the depth half likely): the farther half
_add(
    ("D:deep",),
    _combos(
        "nowhere near|nowhere close to|nowhere near to",
        "|the",
        "|".join(" ".join(k) for k, v in _PHRASES.items() if v == ("L:entrance",)),
    ),
)
_add(
    ("T:corridor",),
    "corridor|corridors|hallway|hallways|hall|halls|passage|passages|passageway|aisle|"
    "main corridor|central corridor|long corridor|main hallway|central hallway|main hall",
)
_add(("T:rooms",), "room|rooms|office|offices|chamber|chambers|side rooms")
_add(("T:corners",), "corner|corners")
_add(("T:ones",), "ones")  # "the far rooms first, then the near ones": the rooms before
_add(("T:deadends",), "dead end|dead ends|deadend|deadends|cul de sac")
_add(("N:bare",), "not|never|no")  # a plain "not" opening the prior negates a whole "or" list
_add(("N:not",), "outside|outside of|nowhere in|unlikely|not likely|hardly|doubt|doubtful")
_add(("N:bare",), "nobody|noone")
# a place already searched is ruled out: "we already checked the corridor", "the top rooms are
# empty"; "check the corridor last" says the same (_drop_order_words)
_add(
    ("N:not",),
    "searched|checked|explored|visited|cleared|already searched|already checked|"
    "already covered|already explored|already visited|already looked in|already looked at|"
    "looked in|looked there|is clear|are clear|is empty|are empty|was empty|were empty|"
    "has been searched|have been searched|been searched|been checked|least likely",
)
# a verb that rules out everything it lists: "avoid the corridor and the bottom rooms"
_add(
    ("N:avoid",),
    "avoid|avoiding|skip|skipping|ignore|ignoring|stay out of|keep out of|rule out|exclude|neither|"
    "not bother with|no need to check|no need to search",
)
# "everywhere but the corridor and the top rooms": the whole list is ruled out
_add(("N:avoid",), _combos("anywhere|everywhere|everything|anything|all", "but|except"))
_add(("N:avoid", "P:near"), "stay away from|keep away from")
_add(
    ("N:not", "P:near"),
    "away from|far from|far away from|distant from|not near|nowhere near",
)
_add(("C:except",), "except|except for|apart from|other than|but not|excluding|but outside")
_add(("C:and",), "and|also|plus|as well as|and also")
_add(("C:stop",), ".|;")  # a sentence ends: an "avoid" or a "not ... or" stops here
_add(("C:but",), "but|while|however|yet")
_add(("C:or",), "or|nor|alternatively|otherwise|and or")
_add(("C:then",), "then|and then|then again|after that|afterwards|next")
# "check the bottom rooms. if not there, try the top rooms": a second place to look
_add(("C:then",), _combos("if", "|it|it is|that", "not", "there|found|found there|in there"))
_add(("C:then",), "failing that|if that fails|if that does not work")
# a hedged second place: "the bottom rooms, though it might be in the corridor"
_add(("C:or",), "though|although|or possibly|or perhaps")
_add(("C:or",), _combos("but", "more likely|most likely|probably|likelier|maybe|possibly"))
_add(("C:or",), _combos(",", "possibly|maybe|perhaps|less likely|alternatively|or maybe"))
# report verbs and the like: "last seen in ..." says nothing about where
_add((), "last seen|was last seen|seen|spotted|noticed|reported|left behind|left it|left them")
_add((), _combos("we|i|you|someone|somebody|they|he|she", "left"))
# ordinals and the robots' own left and right cannot be grounded: they must be rejected
_add(("?ordinal",), "first room|first door|first office|first rooms|first doors|first one")
_add(
    ("?egocentric",),
    "robots left|robot left|your left|my left|our left|their left|robots right|robot right|"
    "your right|my right|our right|their right",
)

# "the near rooms" is the entrance's rooms, "the nearer half" still the nearer half
for _key, _syms in list(_PHRASES.items()):
    if _key[0] in ("near", "nearer", "nearest", "closer", "closest", "nearby") and len(_key) > 1:
        _PHRASES.setdefault(("the", *_key), _syms)

_FILLER_TEXT = (
    "the a an object target item thing it its is are was be been being likely most very "
    "probably possibly perhaps maybe definitely certainly surely presumably located placed "
    "hidden stored kept lies lie sits sitting found find somewhere in inside into within at "
    "on of to toward towards down up through part parts side sides area areas region regions "
    "section sections portion portions zone zones half halves one there that which this "
    "those these search look check explore go for first please should could can may might "
    "will would we you i think believe expect guess building map environment space place "
    "spot location wing wings all any whole entire either some among robots robot let us "
    "start from anywhere everywhere quadrant quadrants wall walls try trying mostly mainly "
    "especially particularly primarily chiefly now more less rather instead still again "
    "actually just really do does did thinks believes expects says said reckon suspect"
)
_FILLERS = frozenset(_FILLER_TEXT.split())
_ANCHOR_TEXT = "is are was lies lie located placed hidden sits kept stored be"
_ANCHORS = frozenset(_ANCHOR_TEXT.split())
_MAX_PHRASE = max(len(k) for k in _PHRASES)
_PREPOSITIONS = frozenset(
    ["in", "inside", "at", "near", "by", "on", "behind", "next", "close", "somewhere", "outside"]
)


_NT_STEMS = {"ca": "can", "wo": "will", "sha": "shall"}  # "can't", "won't", "shan't"


def _tokens(text: str) -> list[str]:
    out = []
    text = text.lower().replace("\u2019", "'").replace("\u2018", "'")
    cleaned = "".join(ch if ch.isalnum() or ch in " ,.;'" else " " for ch in text)
    for raw in cleaned.replace(",", " , ").replace(".", " . ").replace(";", " ; ").split():
        w = raw.strip("'")
        if w.endswith("'s"):
            w = w[:-2]
        if w.endswith("n't") and len(w) > 3:  # "isn't", "can't": the verb and a "not"
            out += [_NT_STEMS.get(w[:-3], w[:-3]), "not"]
        elif w == "cannot":
            out += ["can", "not"]
        elif w:
            out.append(w)
    return out


def _lex(words: list[str]) -> list[str]:
    """Longest-match the phrase table; unknown words stay as ``?word``, fillers vanish."""
    out: list[str] = []
    i = 0
    while i < len(words):
        for n in range(min(_MAX_PHRASE, len(words) - i), 0, -1):
            key = tuple(words[i : i + n])
            if key in _PHRASES:
                if not _PHRASES[key] and key[0] == "right" and out and out[-1].startswith("S:"):
                    continue  # "top right in the rooms": the side, not "right in"
                out.extend(_PHRASES[key])
                i += n
                break
        else:
            w = words[i]
            if w == ",":
                out.append("C:comma")
            elif w not in _FILLERS:
                out.append("?" + w)
            i += 1
    return out


def _strip_subject(words: list[str]) -> list[str]:
    """Drop a leading subject ("the red mug is ...") when it holds no spatial term."""
    for i, w in enumerate(words):
        if w in _ANCHORS:
            head = _lex(words[:i])
            if all(s.startswith("?") or s in _NEG for s in head):
                rest = words[i + 1 :]
                # "... was left near the door": the verb, not the side
                if len(rest) > 1 and rest[0] == "left" and rest[1] in _PREPOSITIONS:
                    rest = rest[1:]
                # "the mug can't be in the corridor": the subject goes, its "not" stays
                return [x for x in words[:i] if (_PHRASES.get((x,)) or ("",))[0] in _NEG] + rest
            break
    return words


@dataclass
class Item:
    """One "and" item: its symbols, whether it is negated and its words; ``exception`` marks
    a negated item brought in by "except" or "but not", ``refines`` one after a comma that
    no "and" / "or" follows ("deep in the corridor, close to the start": a second description
    of the same place, not a list)."""

    negated: bool
    symbols: list[str]
    text: str
    exception: bool = False
    refines: bool = False


_NEG = ("N:not", "N:bare")
_LOCATES = ("P:near", "P:beside")
_SCOPE_ENDS = ("C:stop", "C:but", "C:except", "C:then", "N:avoid")


def _spatial(symbols: list[str]) -> bool:
    """Whether ``symbols`` name a place of their own (a side, depth, type or the entrance)."""
    return any(x.startswith(("S:", "D:", "T:", "L:")) for x in symbols)


def _split(symbols: list[str]) -> list[list[Item]]:
    """Split into OR-groups of AND-items (commas follow the list's final connective).

    A ruling-out verb ("avoid") negates every item it lists, up to a sentence end, "but",
    "then", or a comma after which no "and" / "or" follows; a plain "not" that opens the prior
    before a literal "or" negates the whole list (neither). Negated items that open the first
    alternative or close the last one (exceptions) are every alternative's.
    """
    has_or = any(s in ("C:or", "C:then") for s in symbols)
    has_and = any(s in ("C:and", "C:except", "C:but", "C:stop", "N:avoid") for s in symbols)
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
    groups: list[list[Item]] = [[]]
    cur: list[str] = []
    neg_next = False  # the next item is negated (after "except", inside a scope)
    exception = False  # ... and is an exception, shared by every alternative
    after_but = False
    refines = False  # the next item follows a comma that no "and" / "or" follows
    scope = ""  # "avoid" (a ruling-out verb) or "neither" (a leading plain "not" before "or")

    def flush() -> None:
        nonlocal cur, neg_next, exception, after_but, refines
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
            syms = []
            for sym in part:
                if sym in _NEG:
                    neg = not neg
                else:
                    syms.append(sym)
            exc = not n and neg and (exception or (after_but and part[0] in _NEG))
            last = groups[-1][-1] if groups[-1] else None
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
            groups[-1].append(Item(neg, syms, " ".join(part), exc, refines and not n))
        cur = []
        neg_next = exception = after_but = refines = False

    for k, s in enumerate(symbols):
        opens_neither = not groups[0] and len(groups) == 1 and cur[:1] == ["N:bare"]
        if s == "C:or" and not scope and opens_neither:
            scope = "neither"  # "not in the top or bottom rooms": neither
        in_list = s == "C:or" or (scope == "avoid" and (s == "C:and" or goes_on[k]))
        if scope and s in ("C:or", "C:and", "C:andc") and in_list:
            flush()  # the scope's next item
            neg_next, exception = True, scope == "avoid"
        elif s in ("C:or", "C:orc", "C:then"):
            negated_condition = s == "C:orc" and cur[:1] and cur[0] in _NEG
            flush()
            if not negated_condition:  # "away from the entrance, in the top or ...": a condition
                groups.append([])
            scope = ""
        elif s in ("C:and", "C:andc", "C:stop"):
            flush()
            scope = ""
            refines = s == "C:andc" and not goes_on[k]
        elif s == "C:but":
            flush()
            scope = ""
            after_but = True
        elif s == "C:except":
            flush()
            scope = ""
            neg_next = exception = True
        elif s == "N:avoid":
            flush()
            scope = "avoid"
            neg_next = exception = True
        else:
            cur.append(s)
    flush()
    groups = [g for g in groups if g]
    if len(groups) < 2:
        return groups
    # "... the top or the bottom rooms, but not near the entrance": every alternative's
    tail: list[Item] = []
    while len(groups[-1]) > 1 and groups[-1][-1].exception:
        tail.insert(0, groups[-1].pop())
    # "away from the entrance, in the top or the bottom rooms": likewise
    head: list[Item] = []
    while len(groups[0]) > 1 and groups[0][0].negated:
        head.append(groups[0].pop(0))
    # an alternative that only rules out ("avoid the corridor, then check the top rooms")
    # qualifies the others instead of standing for everything else
    positive = [g for g in groups if not all(it.negated for it in g)]
    if positive and len(positive) < len(groups):
        head += [it for g in groups if g not in positive for it in g]
        groups = positive
    _share_frame(groups)
    return [head + g + tail for g in groups]


def _share_frame(groups: list[list[Item]]) -> None:
    """What the last alternative says after its own side or depth is every bare one's before
    it (in place): "in the middle or toward the end of the corridor" (its corridor frames the
    middle too), "in the top or bottom rooms near the entrance" (the top rooms near it)."""
    if groups[-1][-1].negated:
        return
    last = groups[-1][-1].symbols
    framed = any(
        s == "T:corridor" and k and last[k - 1].startswith(("D:", "L:")) for k, s in enumerate(last)
    )
    rest = [s for s in last if not s.startswith(("S:", "?"))]
    for g in groups[:-1]:
        if len(g) != 1 or not g[0].symbols or g[0].negated:
            continue
        syms = g[0].symbols
        # ("near the entrance or deep in the corridor": the entrance is a place of its own)
        if framed and all(s.startswith("D:") for s in syms):
            g[0].symbols = [*syms, "T:corridor"]
        elif all(s.startswith("S:") for s in syms) and any(s.startswith("T:") for s in rest):
            g[0].symbols = [*syms, *rest]


def _resolve_ones(groups: list[list[Item]]) -> None:
    """ "The far rooms first, then the near ones": "ones" is the type (and side, unless it
    names its own) of the last item before it that names one; without one it says nothing."""
    antecedent: list[str] = []
    for item in (it for g in groups for it in g):
        if "T:ones" in item.symbols:
            own = [x for x in item.symbols if x != "T:ones"]
            sided = any(x.startswith("S:") for x in own)
            item.symbols = own + [x for x in antecedent if not (sided and x.startswith("S:"))]
        if any(x.startswith("T:") for x in item.symbols):
            antecedent = [x for x in item.symbols if x.startswith(("T:", "S:"))]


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
        elif s == "T:corridor" and prev.startswith(("D:", "L:", "E:")):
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


_TYPE_WORDS = frozenset(
    {"corridor", "corridors", "hallway", "hallways", "hall", "halls", "passage", "rooms", "room"}
    | {"offices", "office", "ones", "chambers", "corners"}
)
_CLAUSE_ENDS = frozenset([".", ";", ",", "then", "and", "but"])
_STARTED = frozenset(["in", "at", "with", "from", "by", "inside", "looking", "searching"])


def _drop_order_words(words: list[str]) -> list[str]:
    """Words that order the search rather than place the target: a leading "start" / "begin"
    ("start in the bottom rooms") is skipped, a closing "last" ("check the corridor last")
    rules its place out (the least likely)."""
    out = []
    for k, w in enumerate(words):
        prev = words[k - 1] if k else "."
        nxt = words[k + 1] if k + 1 < len(words) else "."
        if (
            w in ("start", "begin")
            and prev in {*_CLAUSE_ENDS, "first", "please"}
            and nxt in _STARTED
        ):
            continue
        if w == "last" and prev in _TYPE_WORDS and nxt in _CLAUSE_ENDS:
            out += ["least", "likely"]  # "check the corridor last": it is the least likely
            continue
        out.append(w)
    return out


def parse_groups(text: str) -> list[list[Item]]:
    """``text`` as "or" groups of "and" items (a subject without a spatial term that opens a
    sentence is skipped; unknown words stay in the items as ``?word`` symbols)."""
    words: list[str] = []
    sentence: list[str] = []
    for w in [*_drop_order_words(_tokens(text)), "."]:
        if w in (".", ";"):
            words += [*_strip_subject(sentence), w]
            sentence = []
        else:
            sentence.append(w)
    groups = _split(_lex(words[:-1]))
    if groups:
        _resolve_ones(groups)
    return groups
