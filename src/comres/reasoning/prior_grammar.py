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
_add(("S:top", "P:rel"), "above|over")
_add(("S:bottom", "P:rel"), "below|beneath|under|underneath")
_add(("P:rel",), "along|alongside|beside|off|adjacent to|opposite|lining")
_add(("P:near",), "near|nearby|close to|next to|near to|by|around|closest to")
_add(
    ("D:deep",),
    "deep|deeper|deepest|deep inside|far|farther|further|farthest|furthest|back|rear|"
    "remote|distant|far away|far inside",
)
_add(
    ("D:far",),
    "far end|far ends|other end|back end|end of|ends of|the end|very end|at the end|terminus|"
    "end|ends",
)
_add(("D:mid",), "middle|center|centre|halfway|half way|midway|midpoint")
_add(
    ("L:entrance",),
    "entrance|entry|entryway|start|starting point|start point|starting position|"
    "starting positions|start position|start positions|starting area|start area|beginning|"
    "where the robots start|where the robots started|where robots start|"
    "where the robots enter|doorway|where we start|where we started|where we entered|"
    "where we came in|where they started|where the team started|where the team starts|"
    "front door|main entrance|lobby",
)
_add(
    ("T:corridor",),
    "corridor|corridors|hallway|hallways|hall|halls|passage|passages|passageway|aisle|"
    "main corridor|central corridor|long corridor|main hallway|central hallway",
)
_add(("T:rooms",), "room|rooms|office|offices|chamber|chambers|side rooms")
_add(("T:corners",), "corner|corners")
_add(("T:deadends",), "dead end|dead ends|deadend|deadends|cul de sac")
_add(
    ("N:not",),
    "not|never|outside|outside of|anywhere but|nowhere in|no|avoid|avoiding|skip|skipping|"
    "ignore|ignoring|unlikely|not likely|hardly",
)
_add(("N:not", "P:near"), "away from|far from|far away from|distant from|not near")
_add(("C:except",), "except|except for|apart from|other than|but not|excluding|but outside")
_add(("C:and",), "and|but|while|also|plus|as well as|and also|.|;")
_add(
    ("C:or",),
    "or|alternatively|otherwise|and or|then|and then|then again|after that|afterwards|next",
)
# report verbs and the like: "last seen in ..." says nothing about where
_add((), "central|last seen|was last seen|seen|spotted|noticed|reported|left behind")

_FILLER_TEXT = (
    "the a an object target item thing it its is are was be been being likely most very "
    "probably possibly perhaps maybe definitely certainly surely presumably located placed "
    "hidden stored kept lies lie sits sitting found find somewhere in inside into within at "
    "on of to toward towards down up through part parts side sides area areas region regions "
    "section sections portion portions zone zones half halves one ones there that which this "
    "those these search look check explore go for first please should could can may might "
    "will would we you i think believe expect guess building map environment space place "
    "spot location wing wings all any whole entire either some among robots robot let us "
    "start from anywhere everywhere quadrant quadrants"
)
_FILLERS = frozenset(_FILLER_TEXT.split())
_ANCHOR_TEXT = "is are was lies lie located placed hidden sits kept stored be"
_ANCHORS = frozenset(_ANCHOR_TEXT.split())
_MAX_PHRASE = max(len(k) for k in _PHRASES)


def _tokens(text: str) -> list[str]:
    out = []
    cleaned = "".join(ch if ch.isalnum() or ch in " ,.;'" else " " for ch in text.lower())
    for raw in cleaned.replace(",", " , ").replace(".", " . ").replace(";", " ; ").split():
        w = raw.strip("'")
        if w.endswith("'s"):
            w = w[:-2]
        if w:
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
            if all(s.startswith("?") for s in head):
                return words[i + 1 :]
            break
    return words


@dataclass
class Item:
    """One "and" item: its symbols, whether it is negated and its words."""

    negated: bool
    symbols: list[str]
    text: str


def _split(symbols: list[str]) -> list[list[Item]]:
    """Split into OR-groups of AND-items (commas follow the list's final connective)."""
    has_or = "C:or" in symbols
    has_and = any(s in ("C:and", "C:except") for s in symbols)
    comma = "C:or" if has_or and not has_and else "C:and"
    symbols = [comma if s == "C:comma" else s for s in symbols]
    groups: list[list[Item]] = [[]]
    cur: list[str] = []
    neg_next = False

    def flush() -> None:
        nonlocal cur, neg_next
        if cur:
            neg = neg_next
            syms = []
            for s in cur:
                if s == "N:not":
                    neg = not neg
                else:
                    syms.append(s)
            groups[-1].append(Item(neg, syms, " ".join(cur)))
        cur = []
        neg_next = False

    for s in symbols:
        if s == "C:or":
            flush()
            groups.append([])
        elif s == "C:and":
            flush()
        elif s == "C:except":
            flush()
            neg_next = True
        else:
            cur.append(s)
    flush()
    return [g for g in groups if g]


def resolve_item(item: Item) -> tuple[list[str], list[str]]:
    """Turn an item's symbols into terms; return (terms, problems)."""
    terms: list[str] = []
    problems = [s[1:] for s in item.symbols if s.startswith("?")]
    syms = [s for s in item.symbols if not s.startswith("?")]
    for k, s in enumerate(syms):
        prev = syms[k - 1] if k else ""
        nxt = syms[k + 1] if k + 1 < len(syms) else ""
        if s == "L:entrance":
            terms.append("D:near")
        elif s == "P:near":
            if not nxt.startswith(("L:", "T:", "S:", "D:")):
                problems.append("near (what?)")
        elif s == "T:corridor" and prev.startswith(("D:", "L:")):
            terms.append("F:depth")
        elif s == "T:corridor" and prev.startswith("P:"):
            terms.append("F:rel")
        elif s.startswith(("S:", "D:", "T:")):
            terms.append(s)
    if not any(t.startswith(("S:", "D:", "T:", "F:")) for t in terms) and not problems:
        problems.append("no spatial term")
    return terms, problems


def parse_groups(text: str) -> list[list[Item]]:
    """``text`` as "or" groups of "and" items (a leading subject without a spatial term is
    skipped; unknown words stay in the items as ``?word`` symbols)."""
    return _split(_lex(_strip_subject(_tokens(text))))
