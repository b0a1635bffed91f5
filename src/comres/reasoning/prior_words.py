"""The words of a prior: the tokenizer of the prior grammar.

Lower case, contractions split ("isn't": "is not"), times dropped, numbered lists, bracketed
asides and colons read, the text rewritten (:mod:`comres.reasoning.prior_rewrites`);
:mod:`comres.reasoning.prior_grammar` parses what comes out.
"""

from __future__ import annotations

import re

from comres.reasoning.prior_lexicon import PLACE_KINDS as _PLACE_KINDS
from comres.reasoning.prior_lexicon import lex as _lex
from comres.reasoning.prior_lexicon import sentence_end
from comres.reasoning.prior_lexicon import word_kind as _kind
from comres.reasoning.prior_rewrites import rewrite

__all__ = ["tokens"]

_NT_STEMS = {"ca": "can", "wo": "will", "sha": "shall"}  # "can't", "won't", "shan't"


def tokens(text: str) -> list[str]:
    """The words of ``text``, with "." "," ";" as words of their own."""
    out = []
    text = text.strip().lower().replace("\u2019", "'").replace("\u2018", "'")
    for arrow in ("->", "=>", "\u2192", ">"):  # "the bottom rooms -> the top rooms"
        text = text.replace(arrow, " then ")
    text = _SHARE_WORDS.sub(lambda m: f"{10 * (_TENS.index(m[1]) + 1)} ", text)
    text = _percentages(text)
    # a time says nothing of where: "at 14:32", "at about 7am", "by 8 a.m."
    text = re.sub(r"\b\d{1,2}(?::\d\d)?\s*(?:[ap]\.m\.|[ap]m\b)|\b\d{1,2}:\d\d\b", " ", text)
    # "1) the bottom rooms", "1: ...", "1 - ...": as "1. the bottom rooms"
    text = re.sub(r"\b(\d{1,2})(?:\)|:|\s*[-\u2013](?=\s))", r"\1 .", text)
    text = re.sub(r"(?:\(|\b)([a-d])\)", r" \1 .", text)  # "(a) the bottom rooms, (b) ..."
    text = re.sub(r"\(([^()]*)\)", _parenthetical, text)
    text = rewrite(text)
    cleaned = "".join(ch if ch.isalnum() or ch in " ,.;:'" else " " for ch in text)
    cleaned = cleaned.replace(":", " : ")
    for raw in cleaned.replace(",", " , ").replace(".", " . ").replace(";", " ; ").split():
        w = raw.strip("'")
        if w.endswith("'s"):
            w = w[:-2]
        elif w.endswith(("'d", "'m")) or w.endswith(("'ll", "'ve", "'re")):
            w = w[: w.rindex("'")]  # "I'd start", "we've": the subject
        if w.endswith("n't") and len(w) > 3:  # "isn't", "can't": the verb and a "not"
            out += [_NT_STEMS.get(w[:-3], w[:-3]), "not"]
        elif w == "cannot":
            out += ["can", "not"]
        elif w:
            out.append(w)
    return _colons(out)


_PERCENT = re.compile(r"(\d{1,3}(?:\.\d+)?)\s*(?:%|percent\b|per cent\b)")
_LIST_JOINS = re.compile(
    r"^[\s,;.:/]*(?:\b(?:and|or)\b)?[\s,;.:/]*|[\s,;.:/]*(?:\b(?:and|or)\b)?[\s,;.:/]*$"
)


#: "60/40 between the hallway and the top rooms": shares of two places
_SLASH_SHARES = re.compile(
    r"\b(\d{1,2})\s*/\s*(\d{1,2})\s+(?:between\s+)?([^.;]+?)\s+(?:and|versus|vs\.?)\s+([^.;,]+)"
)
#: "sixty percent": a share in words
_TENS = ("ten", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety")
_SHARE_WORDS = re.compile(rf"\b({'|'.join(_TENS)})\s+(?=percent\b|per cent\b)")


def _split_shares(match: re.Match[str]) -> str:
    a, b, first, second = match.groups()
    return f"{a}% {first}, {b}% {second}"


_ONE_SHARE = re.compile(
    r"(?:\b(?:an?|about|around|maybe)\s+)?(\d{1,3}(?:\.\d+)?)\s*(?:%|percent\b|per cent\b)"
    r"(?:\s*(?:chance|probability|likelihood|sure|certain|confident)\b)?"
)


def _percentages(text: str) -> str:
    """ "70% the top rooms, 30% the corridor" (or "top rooms 70%, corridor 30%"): the places
    in the order of their shares, as a ranking ("the top rooms, then the corridor"; equal
    shares are "or", a share of 0 is "not"); one share says how likely ("a 30% chance it's in
    the corridor": maybe)."""
    parts = _PERCENT.split(_SLASH_SHARES.sub(_split_shares, text))
    if len(parts) == 3:  # "a 50% chance it's in the top rooms", "90% sure": how likely
        return _ONE_SHARE.sub(lambda m: " probably " if float(m[1]) >= 50 else " maybe ", text)
    if len(parts) < 5:
        return text
    shares = [float(x) for x in parts[1::2]]
    texts = [_LIST_JOINS.sub("", t) for t in parts[::2]]
    # the share says the place after it, unless the text ends right after the last share
    after = texts[-1].strip() != ""
    head, places = (texts[0], texts[1:]) if after else ("", texts[:-1])
    if not all(places) or len(places) != len(shares):
        return text
    ranked = sorted(zip(shares, places, strict=True), key=lambda x: -x[0])
    out = head
    for k, (share, place) in enumerate(ranked):
        if k:
            out += " or " if share == ranked[k - 1][0] else " , then "
        out += f" not {place}" if share == 0 else f" {place}"
    return out


def _parenthetical(match: re.Match[str]) -> str:
    """A bracketed aside that says nothing of where or how likely ("(don't ask)") loses its
    "not", which would negate the place around it (its other words are dropped with a
    warning, as any unknown words); "(most likely)", "(not the rooms)" and "(checked at
    8am)" stay as they are."""
    words = tokens(match.group(1))
    symbols = _lex(words)
    if any(x[:2] in _ASIDE_KEEPS or x in ("N:done", "N:avoid") for x in symbols):
        return f" {match.group(1)} "
    return " " + " ".join(w for w in words if _kind(w) != "N:") + " "


#: what a bracketed aside keeps its "not" for: a place, a likelihood or a connective
_ASIDE_KEEPS = _PLACE_KINDS | {"M:", "C:"}

#: words that end a list's own heading before a colon ("in order:", "second guess:", "high
#: probability:", "priority two:"), where the colon goes rather than ending a sentence
_LIST_WORDS = frozenset(
    {"order", "first", "firstly", "second", "secondly", "third", "thirdly", "guess", "choice"}
    | {"probability", "priority", "chance", "likelihood", "option", "one", "two", "three"}
)


_TODO = frozenset(["remaining", "todo", "unchecked", "unsearched", "pending", "open"])


def _colons(words: list[str]) -> list[str]:
    """ "Ok, here's the plan: the bottom rooms, then the corridor": a colon after words that
    name no place ends a sentence (the words before it are an aside); after a place or a
    list's own words ("in order:", "second guess:") it goes."""
    out: list[str] = []
    labels: list[int] = []  # where a "searched" label's list starts
    for k, w in enumerate(words):
        if w != ":":
            out.append(w)
            continue
        start = max((i for i, x in enumerate(out) if x in (".", ";", ",")), default=-1)
        head = out[start + 1 :]
        if head[-1:] == ["left"] or (head[-1:] and head[-1] in _TODO):
            del out[start + 1 :]  # "left: the bottom rooms" (a status list: what is left)
            out.append(".")
            continue
        symbols = _lex(head)  # ("searched so far:": "so far" says no depth)
        if symbols and symbols[-1][:2] == "N:":
            # "checked: the corridor, the top rooms": what it lists is searched (its commas
            # an "and"); the label's other words are an aside ("Status - checked: ...")
            keep = [w for w in head if _kind(w) == "N:"]
            rest = [w for w in head if _kind(w) != "N:"]
            if symbols[-1] != "N:done":
                # "ruled out: ...", "excluded: ...": as "searched", of the whole list
                cut = next(
                    (i for i in range(len(head)) if _lex(head[i:]) == symbols[-1:]), len(head)
                )
                keep, rest = ["searched"], head[:cut]
            out[start + 1 :] = [*rest, ".", *keep] if rest else keep
            labels.append(len(out))
            continue
        said = any(x[:2] in ("S:", "D:", "T:", "L:") for x in symbols)
        if head and not said and head[-1] not in _LIST_WORDS and not head[-1].isdigit():
            out.append(".")
        elif said and _kind(words[k + 1] if k + 1 < len(words) else "") not in ("N:", "M:"):
            # "the south offices - my hunch is the ones at the back": a comma ("Top rooms:
            # done.", "corridor: maybe." keep their word with the place)
            out.append(",")
    for k in labels:
        end = sentence_end(out, k)
        out[k:end] = ["and" if w == "," else w for w in out[k:end]]
    return out
