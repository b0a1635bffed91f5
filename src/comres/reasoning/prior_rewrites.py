"""The rewrites of a prior's raw text before it is split into words: idioms, a learner's
English and phrasings the grammar reads in another form ("leave X for last": "then X",
"the first stretch": "the near end"), each with what it reads
(:mod:`comres.reasoning.prior_words` calls :func:`rewrite`).
"""

from __future__ import annotations

import re
from typing import Any

from comres.reasoning.prior_idioms import IDIOMS

__all__ = ["rewrite"]


def rewrite(text: str) -> str:
    """``text`` (lower case) with every rewrite of the table applied, in order, then "nor"
    read (:func:`_nor`) and a closing "reverse that" (:func:`_reversed`)."""
    for pattern, replacement in _REWRITES:
        text = pattern.sub(replacement, text)
    return _reversed(re.sub(r",?\s*\bnor\b", _nor, text))


#: a closing "reverse that" (both phrases are corrections as well: prior_corrections)
_REVERSE = re.compile(
    r"[.;,!]?\s*(?:(?:no|wait|sorry|oops|actually|hmm)\s*[,!.]?\s*)*(?:reverse that|"
    r"the other way (?:a)?round)\s*[.!]*\s*$"
)
#: side words ("left" / "right" only as sides: "I left it in ..." is a verb)
_SIDE_WORD = re.compile(
    r"\b(top|bottom|upper|lower|north|south|northern|southern|east|west|eastern|western)\b"
    r"|(?<=the )(left|right)\b|\b(left|right)(?=[- ](?:rooms?|offices?|side|hand|wing|labs?)\b)"
)
#: what makes "reverse that" an order or a ranking to reverse, not sides
_RANKS = re.compile(r"\b(?:then|first|next|more likely|likelier|rather|than|over|before)\b")


def _reversed(text: str) -> str:
    """ "Upper rooms, not lower. Wait, reverse that.": the lower rooms, not the upper ones (the
    sides before it swapped). An order or ranking before it ("top rooms first, then ...") is
    left as it is, and with no side before it the phrase takes everything back, as any
    correction that names nothing (prior_corrections)."""
    m = _REVERSE.search(text)
    before = text[: m.start()] if m else ""
    if not before or not _SIDE_WORD.search(before) or _RANKS.search(before):
        return text
    return _SIDE_WORD.sub(lambda w: _OPPOSITE[next(g for g in w.groups() if g)], before)


def _nor(match: re.Match[str]) -> str:
    """ "It's not in X, nor in Y": "and not" after a plain "not" ("nor" had been "or"); after
    "neither" or a ruling-out ("nothing in X nor in Y") its "or" is in that scope already."""
    # (the sentence it is in, or the one before: "It isn't in the corridor. Nor in ...")
    said = [x for x in re.split(r"[.;]", match.string[: match.start()]) if x.strip()]
    before = said[-1] if said else ""
    if re.search(r"\bneither\b", before) or not re.search(r"\bnot\b|n't\b", before):
        return match.group(0)
    return " and not"


def _plan(match: re.Match[str]) -> str:
    return f"option {'abc'.index(match.group(1)) + 1}:"


_SIDE = r"(top|bottom|upper|lower|north|south|left|right)"
_OPPOSITE = {"top": "bottom", "upper": "lower", "north": "south", "left": "right"}
_OPPOSITE |= {"northern": "southern", "east": "west", "eastern": "western"}
_OPPOSITE |= {v: k for k, v in _OPPOSITE.items()}
_PIECE = r"(?:stretch|part|section|bit|leg|portion|length)(?:es|s)?"
_NEAR_END = frozenset({"entrance", "start", "front", "lobby"})


def _closer(match: re.Match[str]) -> str:
    """ "closer to X than to Y", X and Y two points along the corridor: the half (or end)
    nearer X."""
    near, other = (
        "near" if m in _NEAR_END else "mid" if m == "middle" else "far" for m in match.groups()
    )
    if {near, other} == {"near", "far"}:
        return "before the middle" if near == "near" else "past the middle"
    if near == "mid":
        return "the middle"
    return "toward the far end" if near == "far" else "near the entrance"


#: rewrites of the raw text, in order (each with what it reads)
_REWRITES: list[tuple[re.Pattern[str], Any]] = [
    (re.compile(p), r)
    for p, r in [
        # "Top rooms, the near ones. No \u2014 the top rooms in general": "no" before a dash
        # is a correction (the dash would be a colon: "No: ..." lists what is ruled out)
        (r"(?<=[.;?!])\s*no\s*[-\u2013\u2014]+\s", " no , "),
        (r"\?+\s*(or)\b", r", \1"),  # "maybe X?? or Y??": one list (no afterthought)
        # "Is it in the top rooms? No. ...": the answer is the question's "not" ("? No idea."
        # is no answer)
        (r"\?+\s*(?:also\s+)?(no|nope)\s*(?=[.,;!]|$)", r" \1"),
        (r"(?:\.{2,}|\u2026)\s*$", " . "),  # (a closing one ends the text)
        (r"\.{2,}|\u2026", " , "),  # "top rooms... the ones near the middle": a comma
        (r"[!?]+", " . "),  # "The cat got out again!! She ...": the sentence ends
        # "my top guess" is no side; "south offices, likely the near ones" is a hedge, as
        # "probably" (a bare "likely" elsewhere is a filler: the paper's "is likely located")
        (r"\btop (guess|bet|pick|choice|candidate|suspect)\b", r"best \1"),
        (r",\s*likely\b", ", probably"),
        # "when you're done with the top rooms, do the bottom rooms": after checking them
        (
            r"\b(?:when|once|after)\s+(?:you|we)?\s*(?:'re|'ve|are|have)?\s*(?:done|finished)"
            r"\s+(?:with\s+)?",
            "after ",
        ),
        # "should nothing turn up in X, ...": "if there is nothing in X" (a condition)
        (r"\b(?:if|should)\s+nothing\s+(?:turns?|shows?)\s+up\s+in\b", "if there is nothing in"),
        # "I went through the far rooms": searched ("the dog went through the corridor": passed)
        (
            r"\b(i|we|they|you|someone|somebody)\s+(?:already\s+)?(?:went|walked)\s+through\b",
            r"\1 searched",
        ),
        # "Top rooms? Bottom rooms? I'd go with bottom.": the bottom ones
        (rf"\b(go (?:with|for)|bet on) (?:the )?{_SIDE}(?=\s*(?:[.,;!?]|$))", r"\1 the \2 ones"),
        (r"\bsecondary\s*:", "second:"),  # "Priority: ... Secondary: ..."
        (r"\b(dr|mr|mrs|ms|prof|st)\.", r"\1"),  # "Dr. Okafor": no sentence end
        # an experiment's config around the place: "prior = top rooms", "set the prior to"
        (r"\b(?:(?:set|use)\s+)?(?:the\s+|a\s+)?prior(?:\s+text)?\s*(?:=|:|is|to|over)\s*", " "),
        (r"\buniform over\b", " "),
        (r"\bdid (the|all the|both)\b", r"searched \1"),  # "Sam did the south offices"
        (r"\b(middle|center|centre|north|south|east|west|deep|far|near|central)-?ish\b", r"\1"),
        # "leave the top rooms for last", "Fallback: the corridor": the next place to look
        (r"\b(?:leave|save|keep) (.+?) (?:for|until|till) last\b", r"then \1"),
        (r"\b(?:fallback|back-up|backup|plan b)(?:\s+plan)?\s*:", " then "),
        (r"\brows? of (rooms|offices|labs)\b", r"\1"),  # "the top row of rooms"
        (rf"\b{_SIDE}\s+row\b", r"\1 side"),  # "Bottom row, middle.", "top row, first rooms"
        (r"\bthat(?:'s| is) (?:right|correct|it)\b", " "),  # "..., that's right": no side
        (r"@", " at "),  # "the top rooms @ the back"
        (r"\bdead (?:centre|center|middle)\b", "middle"),  # "hall, dead centre"
        # "Top ones more than bottom ones": both, the first likelier
        (
            rf"\b{_SIDE} ones more than (?:the )?{_SIDE} ones\b",
            r"probably the \1 ones , maybe the \2 ones",
        ),
        # where the robots came in: "the doors we came in by", "the entry doors", "front door"
        (r"\b(?:the )?(?:doors?|way) we came in(?: by| through)?\b", "the entrance"),
        (r"\b(?:the )?(?:entry|entrance|front) doors?\b", "the entrance"),
        # "the hallway's opening stretch", "the first stretch of corridor", "its final leg"
        (rf"\b(?:first|opening|initial|beginning) {_PIECE}\b", "near end"),
        (rf"\b(?:final|closing) {_PIECE}\b", "far end"),
        # "the rooms either side", "rooms too, same area": the place said before
        (
            r"\b(rooms|offices|labs|classrooms|ones)\s+(?:on\s+)?(?:either|both|each)\s+sides?"
            r"(?=\s*(?:[.,;]|$))",
            r"\1 there",
        ),
        (
            r"(?:\s+too)?\s*,?\s*(?:in |at )?(?:the )?same "
            r"(?:area|part|end|stretch|spot|region|section)(?=\s*(?:[.,;]|$))",
            " there",
        ),
        (r"\b4 sure\b", "for sure"),
        # "Safer to bet on the south rooms than on the north ones": the first, then the second
        (r"\b(?:safer|better|wiser) to bet on ([^.;]+?) than on\b", r"\1 rather than"),
        (r"\b(?:is )?a fair shout\b", " maybe "),
        (r"\bthe odds favou?r\b", "probably"),
        (r",?\s*with ([^.;,]+?) a (?:distant|close) second\b", r" , then \1"),
        (r",\s*([^.;,]+?) (?:is )?a (?:distant|close) second\b", r" , then \1"),
        # "the bit of hallway beyond the last rooms": the corridor's far end
        (
            r"\b(?:beyond|past|after) the (?:last|final) (?:rooms|offices|doors?)\b",
            "at the far end",
        ),
        (
            r"\b(?:did|do|does|done|made) a (?:full |thorough |quick |complete )?sweep of\b",
            "searched",
        ),
        (r"\bsince (?:monday|tuesday|wednesday|thursday|friday|saturday|sunday|yesterday)\b", " "),
        (r"\bdid (?:her|his|their|my|our|the) rounds? (?:through|in)\b", "searched"),
        # "the half closest to / by the entrance", "the entrance side of the halfway mark"
        (
            r"\bthe half (?:closest|nearest|nearer|closer|by|near|at|next to|beside)(?: to)? the "
            r"(?:entrance|start|lobby|front)\b",
            "the nearer half",
        ),
        (
            r"\bthe half (?:farthest|furthest|farther|further) from the (?:entrance|start|lobby)\b",
            "the farther half",
        ),
        (r"\b(?:entrance|lobby|entry|front[- ]door|start) half\b", "nearer half"),
        # "the end by the entrance": the near end ("the end" alone is the far one)
        (
            r"\bthe end (?:by|near|at|nearest|closest to|next to|beside) the "
            r"(?:entrance|lobby|start|front|entry)\b",
            "the near end",
        ),
        # "checked top to bottom": every part of it, no sides
        (
            r"\b((?:searched|checked|combed|scoured|swept|cleaned|gone over|went over|covered)"
            r"\b[^.;]*?)\s+(?:from\s+)?top to bottom\b",
            r"\1",
        ),
        (
            r"\b(?:on\s+)?the (?:entrance|near|lobby|front) side of the (?:halfway mark"
            r"|halfway point|middle|midpoint|center|centre)\b",
            "before the middle",
        ),
        (r"\b(?:on\s+)?the far side of the (?:halfway mark|halfway point)\b", "past the middle"),
        # "Everything but the corridor has been searched": the corridor is what is left
        (
            r"\b(?:everything|everywhere|all)\s+(?:but|except(?:\s+for)?|apart from|other than)"
            r"\s+([^.;]+?)\s+(?:has|have) been (?:searched|checked|covered|cleared|done)\b",
            r"only \1",
        ),
        # a learner's "the rooms of down part", "the rooms of up side", "the down rooms"
        (r"\bdown (side|part|rooms|offices|labs)\b", r"bottom \1"),
        (r"\bup (side|part|rooms|offices|labs)\b", r"top \1"),
        (r"\b(top|bottom) part\b", r"\1 side"),
        (r",\s*after in the\b", ", then in the"),  # "firstly in the up rooms, after in the ..."
        (r"\bclose of the\b", "close to the"),  # "close of the entry"
        (r"\bthe (?:finish|final) of\b", "the end of"),  # "more near to the finish of it"
        (r"\bcloser of the\b", "closer to the"),
        (r"\b(?:the )?doors? where (?:the )?robots (?:enter|start|come in)\b", "the entrance"),
        # "halfway between the entrance and the far end": the middle
        (
            r"\b(?:halfway|half way|midway) between the (?:entrance|start|lobby) and the "
            r"(?:far |other )?end\b",
            "the middle",
        ),
        # "Either a top room or a bottom room, both near the middle": the depth is each one's
        # (said first, it opens both: see prior_sharing)
        (
            r"(?:^|(?<=[.;]))\s*(?:(?:please|ok|okay|so|well)\s*,?\s*)?"
            r"((?:either\s+)?[^.;,]+?\s+or\s+[^.;,]+?)\s*,\s*both\s+"
            r"((?:near|in|at|by|toward|towards|past|beyond|around|close to)\b[^.;,]+)",
            r" \2 , \1",
        ),
        *IDIOMS,
        (r"\bmore near\b", "nearer"),
        (r"\b(rooms|offices|labs) what (?:are|is)\b", r"\1"),  # "the rooms what are in the north"
        (r"\b(more|less|most|least) possible\b", r"\1 likely"),
        # "the stretch of hall outside the middle rooms", "the corridor outside them": beside
        (
            r"\b(corridor|hall|hallway|passage)\s+(?:just\s+|right\s+)?(?:outside|opposite)\b",
            r"\1 beside",
        ),
        # "came up empty" closes what it says was searched, as "were empty" does
        (r"\bcame up (?:empty(?:[- ]handed)?|with nothing)\b", "were empty"),
        (r"\br (empty|clear|done|checked|searched|next)\b", r"are \1"),  # "upr offcs r empty"
        (r"\balready (?:went|walked|ran) through\b", "already searched"),
        (r"\bwithin a stone'?s throw (?:of|from)\b", "near"),
        # "we searched everywhere but the top rooms": the top rooms are what is left
        (
            r"\b(?:looked|searched|checked|been|gone|went|combed)\s+(?:everywhere|all over)\s+"
            r"(?:but|except(?:\s+for)?|apart from|other than)\b",
            "only",
        ),
        (r"\b(?:leaving|setting) aside\b", "except"),
        (r"\bleave (the [^.,;]+?) alone\b", r"skip \1"),  # "Leave the corridor alone"
        (r"\bturned (the [^.,;]+?) upside down\b", r"searched \1"),
        # "a decent chance it's in the hall, and a better chance it's in the top rooms"
        (r"\b(?:and\s+)?a (?:better|higher|bigger|greater) chance\b", " but more likely "),
        (r"\ba (?:decent|fair|good|reasonable) chance\b", " maybe "),
        (r"\b(?:roughly |about )?\d in \d\b", " probably "),  # "roughly 2 in 3 it's ..."
        (r"\bworst bet\b", "least likely"),
        (r"\bmostly likely\b", "most likely"),
        (r"\b(are|were) (?:both|all) (clear|empty|done|checked|searched|cleared)\b", r"\1 \2"),
        # "either X or Y, leaning X": X the likelier
        (
            rf",\s*leaning (?=(?:the |more )?(?:{_SIDE[1:-1]}|corridor|hall|hallway|rooms)\b)",
            ", leaning toward ",
        ),
        # "went through the south rooms and found nothing", "walked the entire hall. Nothing.":
        # searched
        (
            r"\b(?:went|gone|been) through\b(?=[^.;,]*\b(?:found nothing|nothing there|"
            r"came up empty|no sign|no luck|empty)\b)",
            "searched",
        ),
        (
            r"\b(?:personally )?walked(?: through| down)?\b(?=[^.;]*[.;]?\s*(?:nothing|found "
            r"nothing|no sign|came up empty)\b)",
            "searched",
        ),
        (r"\s[+&]\s", " and "),  # "bottom rooms + hallway"
        # "a slim chance it's in X; much more likely it's in Y": as "but more likely"
        (r"[;.]\s*(?:much |far |way |a lot )?more likely\b", " , but more likely"),
        (r"\b(?:slight |strong )?preference for\b([^.;]*?)\bover\b", r"\1 then"),
        (r",?\s*(?:and\s+)?none at all for\b", " , but not "),
        # a learner's English: "one office of north", "near to the door of entrance"
        (r"\b(rooms?|offices?|labs?) of (?:the )?(north|south|top|bottom|upper|lower)\b", r"\2 \1"),
        (r"\b(?:near to )?the door of (?:the )?entrance\b", "the entrance"),
        (r"\b(?:has|have) (?:forget|forgot|forgotten)\b", "put"),
        (r"\b1 of\b", "one of"),
        # "a coin flip / toss-up between X and Y": either
        (r"\b(?:a\s+)?(?:coin[- ]?flip|toss[- ]?up|fifty[- ]fifty)\s+between\b", " either "),
        # "Seventy-thirty, south offices over the corridor": the first, then the second
        (
            r"\b(?:sixty|seventy|eighty|ninety)[- ](?:forty|thirty|twenty|ten)\s*,?\s*([^.;]+?)"
            r"\s+over\s+",
            r"\1 , then ",
        ),
        # "more probable in the corridor that in the rooms": "than" (a learner's English)
        (r"\b(more (?:probable|likely)\b[^.;]*?)\bthat (in|at)\b", r"\1than \2"),
        # "closer to the far end than to the entrance": past the middle
        (
            r"\b(?:nearer|closer)\s+(?:to\s+)?the ((?:far )?end|entrance|start|middle|back"
            r"|front|lobby)(?:\s+of the (?:corridor|hallway|hall))?\s+than\s+(?:to\s+)?the\s+"
            r"((?:far )?end|entrance|start|middle|back|front|lobby)\b",
            _closer,
        ),
        (r"\b2\b(?=\s+(?:the|a)\b)", "to"),  # "go 2 the top rooms"
        # "X first, Y if that fails, Z last": Y is the next place
        (r",\s*([^,.;]+?)\s+if (?:that|this|it) fails\b", r", then \1"),
        (r"\bvery last resort\b", "last resort"),
        # "with a sliver of a chance it's the south ones"
        (
            r",?\s*with (?:a|some) (?:sliver|small|slight|tiny|little)(?: of a)? chance\b",
            " , maybe ",
        ),
        # "It's in the last place you'd look: ...": no place
        (r"\bthe last place (?:you|anyone|one)(?:'d| would)? (?:look|think of|expect)\b", " "),
        # a bare hour: "Jamal, Tuesday, around 9: ..." (a share has its "%")
        (r"\b(?:at|around|about|by|before|after)\s+\d{1,2}(?:\s*o'?clock)?\b(?!\s*%)", " "),
        # "the hall and nowhere else", "search nowhere but the corridor": only there
        (r"\b(?:and\s+)?nowhere else\b", " "),
        (r"\bnowhere (?:but|except|other than)\b", "only"),
        # "the top rooms, and to a lesser extent the bottom rooms", "..., a bit the corridor"
        (r"\b(?:and\s+)?to a (?:lesser|smaller) (?:extent|degree)\b", " maybe "),
        (r",\s*(?:and\s+)?a (?:bit|little)\s+(?=(?:the|in|on)\b)", " , maybe "),
        # "If I had to rank them: X, Y, Z": in that order
        (r"\b(?:if i had to\s+)?rank(?:ed|ing)?(?:\s+them)?\s*:", " . in order : "),
        (r"\bfirst and after\b", "first then"),  # "the south rooms first and after the corridor"
        # "in the hallway, unless someone moved it into a top room": a second place
        (
            r",?\s*unless\s+(?:someone|somebody|they|he|she|it)\s+(?:moved|took|carried|put|was"
            r"\s+moved)\s+(?:it\s+)?(?:into|to|in)\b",
            " , maybe in ",
        ),
        (r"\btheir(?=\s*(?:[.,;!?]|$))", "there"),  # "or the rooms their"
        # "the far side of the midpoint": past the middle ("the near side of it": before)
        (
            r"\b(?:the\s+)?(?:far|other|farther)\s+side\s+of\s+the\s+(?:middle|midpoint|center"
            r"|centre|halfway point|halfway mark)\b",
            "past the middle",
        ),
        (
            r"\b(?:the\s+)?(?:near|nearer|this)\s+side\s+of\s+the\s+(?:middle|midpoint|center"
            r"|centre|halfway point|halfway mark)\b",
            "before the middle",
        ),
        # "lobby end, bottom offices": the entrance's end
        (
            r"\b(?:the\s+)?(?:lobby|entrance|entry|front|start|starting|near)\s+end\b",
            "the near end",
        ),
        (r"\bmain\s+(corridor|hallway|hall|passage|passageway)\b", r"\1"),
        # "If that turns up nothing, the corridor": "if not"
        (
            r"\bif\s+(?:that|this|it|those|they)\s+(?:turns? up|finds?|brings? up|gives?|yields?)"
            r"\s+nothing\b",
            "if not",
        ),
        # "the offices across the corridor from the top ones", "opposite the top rooms"
        (
            rf"\b(?:across\s+(?:the\s+(?:corridor|hallway|hall|passage)\s+)?from|opposite(?:\s+to)?"
            rf"|facing)\s+the\s+{_SIDE}(?:ern)?\s+(?:ones|rooms|offices|labs|side)\b",
            lambda m: f"on the {_OPPOSITE[m.group(1)]} side",
        ),
        # "the end (of the corridor) nearest the start": the near end ("the end" alone is the
        # far end)
        (
            r"\b(?:the\s+)?end\s+(of\s+the\s+(?:corridor|hallway|hall|passage)\s+)?(?:nearest"
            r"|closest|nearer|closer)\s+(?:to\s+)?(?:the\s+)?(?:start|entrance|lobby|beginning"
            r"|entry)\b",
            r"the near end \1",
        ),
        # "much more likely", "slightly likelier": how much more says no more than "more"
        (
            r"\b(?:much|slightly|a bit|a little|somewhat|way|far|a lot)\s+"
            r"(?=(?:more|less)\s+likely\b|likelier\b)",
            "",
        ),
        # "we've been in all the top rooms already" and "Been in every room on the bottom."
        # are searched ("I was in the bottom rooms all day" is where it may be)
        (r"\bbeen\s+(?:in|into|through)\b(?=[^.;]*\balready\b)", "searched"),
        (r"\balready\s+been\s+(?:in|into)\b", "already searched"),
        (r"(?:^|(?<=[.;]))\s*been\s+(?:in|into|through)\b", " searched"),
        # "near the entrance either in the corridor or in the rooms": the list opens there, as
        # after a comma
        (
            r"(?<=[a-z])\s+either\s+(?=(?:in|at|inside|within|the|a|one|near|close|by|toward|towards|deep|far)\b)",
            " , either ",
        ),
        # "I'd prioritise the corridor over the rooms": a ranking ("the rooms over the
        # corridor", with no such verb, are above it: the top rooms)
        (
            r"\b(?:prioriti[sz]e|prefer|favou?r|leaning towards?|lean towards?)\b([^.;]*?)\bover\b"
            r"(?!\s+(?:by|at|in|there|near|on|here)\b)",
            r"\1 then",
        ),
        # "South rooms over north rooms": a side's rooms over another side's, a ranking too
        (
            rf"\b{_SIDE}(?:ern)?\s+(rooms|offices|ones|side)\s+over\s+(?=(?:the\s+)?{_SIDE}(?:ern)?\b)",
            r"\1 \2 then ",
        ),
        # "about two thirds of the way down", "two-thirds down": past the middle (a third:
        # before it)
        (
            r"\b(?:about |roughly )?(?:(?:two[- ]thirds|2/3|three quarters|3/4) of the way"
            r"(?: down| along| in| into)?|two[- ]thirds (?:down|along))\b",
            "past the middle",
        ),
        (r"\b(?:one|a) third of the way(?: down| along| in)?\b", "before the middle"),
        # "Secondary: the rest of the top rooms" ("the rest of them" stays: what is left of a
        # place ruled out is not read)
        (r"\b(?:the )?rest of (?=the (?:\w+ )?(?:rooms|offices|corridor|hallway))", " "),
        # "deep corridor, deep bottom rooms": the deep corridor is a place of its own (a depth
        # "in the corridor" only frames the rooms named beside it, as in the paper's prior)
        (r"\b(deep|far|middle|central|near|nearby|front)\s+(corridor|hallway|hall)\b", r"\2 \1"),
        # "Plan A: ...", "Order of search: ...": a list's own heading
        (r"\bplan ([abc])\s*:", _plan),
        (r"\b(?:order of search|search order|order of priority|priority order)\b", "in order"),
        (r"\bcomes? (?:second|next|after that|later)\b", "next"),  # "... come second"
        # "Dr. Chen's sample case - in the bottom rooms": a spaced dash as a colon (an aside
        # before it that names no place ends there)
        (r"\s[-\u2013\u2014]+\s", " : "),
    ]
]
