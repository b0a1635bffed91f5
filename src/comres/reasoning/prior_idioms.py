"""Idioms of a prior read as words the grammar knows, applied in order among the rewrites of
:mod:`comres.reasoning.prior_rewrites` (each with what it reads): where the robots come in,
depths in other words ("the depths of", "the back third"), how sure a speaker is ("two-to-one
odds on X over Y"), what is searched or left ("scratch X off the list", "the only place left
is"), corrections, and a learner's English. The audits of ``benchmarks/prior_audit`` found
them; docs/offline-reasoner.md (*Prior grounding*) lists them.
"""

from __future__ import annotations

__all__ = ["IDIOMS"]

_WALK = r"(?:you|we|they|one) (?:walk|reach|come to|enter|pass)(?: through)?"

#: (pattern, replacement) pairs, in the order they apply
IDIOMS: list[tuple[str, str]] = [
    (r"\bthe bit\b", "the part"),
    # "the one at the very end": the last room ("the rooms at the end" are the far ones)
    (r"\bthe (?:one|room|office) (?:at|in) the (?:very )?end\b(?! of)", "the last one"),
    (r"(?<!the )\bright there\b", "there"),  # "the rooms right there": no side
    # "at the back then Y": no "back then" ("at the back then, but now ..." is a time)
    (r"\bthe back then\b(?!\s*,)", "the back , then"),
    # "the rooms right past the middle": "right" is no side ("on the right past ..." is)
    (r"(?<!the )\bright (off|across|opposite|along|past|behind)\b", r"\1"),
    # where the robots come in, and a place by it
    (r"\b(?:the )?street doors?\b", "the entrance"),
    (
        r"\bwhere it (?:meets|joins|opens (?:in)?to) the (?:lobby|entrance|entry|foyer)\b",
        "near the entrance",
    ),
    (
        r"\b(?:just )?a few (?:steps|metres|meters|feet|paces|yards) (?:from|away from)\b",
        "near",
    ),
    (r"\ba little (?:past|beyond|after|inside|in from)\b", "near"),
    (
        r"\b(?:that |which )?(?:you|we|they|one|the robots) (?:would |will )?(?:reach|come to|"
        r"pass|get to) first\b",
        "near the entrance",
    ),
    (
        r"\b(?:that |which )?(?:you|we|they|one|the robots) (?:would |will )?(?:reach|come to|"
        r"get to) last\b",
        "at the far end",
    ),
    (
        r"\bfrom the (?:middle|midpoint|halfway point|halfway mark|centre|center)"
        r"(?: of the (?:corridor|hall|hallway|passage))? on(?:ward|wards)?\b",
        "past the middle",
    ),
    (r",\s*(?:the )?rooms included\b", " "),  # "Everything past the middle, rooms included"
    (r"\b(further|farther|deeper) (?:along |in |down )?than that\b", r"\1"),
    # "toward the middle or a bit further": the middle and deeper, of the place said
    (
        r"\b(?:toward|towards|in|near|around|at) the (?:middle|midpoint|centre|center),? or "
        r"(?:a bit |a little |slightly |even |maybe )?(?:further|farther|deeper)"
        r"(?: in| along| down)?\b",
        " the middle deep ",  # (one place of both depths)
    ),
    (r"\ba bit (further|farther|closer|nearer|deeper|toward|towards|past|beyond)\b", r"\1"),
    # "the rooms on your left as you walk in": the corridor's left (your own left is no place)
    (
        r"\bon your (left|right) as you (?:walk|come|go) in(?: from the (?:entrance|lobby|"
        r"front))?\b",
        r"on the \1 hand side of the corridor",
    ),
    (r"\bdirectly (across|opposite)\b", r"\1"),
    (
        r"\b(?:opening|that opens?|which opens?) (?:onto|into|off) (it|the corridor|the hall|"
        r"the hallway)\b",
        r"off \1",
    ),
    (r"\bflanking\b", "beside"),
    (r"\bdeep[- ]lying\b", "deep"),
    (r"\b(corridor|hall|hallway|passage) (?:floor|segment|section|stretch)\b", r"\1"),
    # ("between the middle rooms and the last rooms" stays unread)
    (r"\bbetween the (central|middle) (rooms|offices|labs)\b(?!\s+and)", r"beside the \1 \2"),
    (r"\bwhichever (?:row|side)\b|\b(?:both|either|each) rows?\b", " "),
    # depths in other words
    (r"\bthe depths of\b", "deep in"),
    (r"\b(?:the )?(?:farthest|furthest|far|outer|outermost) reaches of\b", "the far end of"),
    (r"\b(?:the )?(?:far |very )?tip of\b", "the far end of"),
    (r"\bthe (?:back|last|far|final|rear) third\b", "the back"),
    (r"\bthe (?:back|last|far|final|rear) quarter\b", "the far end"),
    (r"\bthe (?:front|first|near|nearest) (?:third|quarter)\b", "the near end"),
    (r"\bthe middle third\b", "the middle"),
    # how sure, and who says so
    (
        r"\b(?:two|three|four|five|[2-9])[- ]to[- ](?:one|1)(?: odds)?(?: on)?\b"
        r"([^.;]*?)\bover\b",
        r"\1 , then",
    ),
    (
        r"\bmost of (?:the team|us|them|the group) "
        r"(?:votes?|voted|thinks?|think|says?)(?: for)?\b",
        "probably",
    ),
    (
        r"\b(?:one|a) (?:person|colleague|of us|of them) "
        r"(?:thinks|thought|says|said|reckons)\b",
        "maybe",
    ),
    (r"\bnear there\b", "there"),
    (
        r",?\s*but (?:it )?could be anywhere (?:along|in) (it|there)\b",
        r" , but maybe anywhere in \1",
    ),
    # what is not there, searched or left
    (r"\b(?:nobody|no one|noone)(?:'s| is| has been)? allowed (in|into)\b", r"not \1"),
    (r",?\s*so rule (?:them|it|those) out\b", " "),
    (
        r"\b(?:is|are) (?:still )?(?:unchecked|unsearched|not checked|not searched|"
        r"left to (?:check|search))\b",
        " ",
    ),
    (r"\bno way (?:it|that) (?:ended up|got|is|was|could be|would be)\b", "not"),
    (r"\bscratch ([^.;,]+?) off (?:the|your|our|my) list\b", r"skip \1"),
    (r"\bthe only (?:place|part|spot|area)s? left (?:is|are)\b", "only"),
    # "all the bottom rooms, not just the front ones": all of them ("not just X but Y" stays)
    (r",\s*not just (?:the )?[^.;,]*?\bones?\b(?=\s*(?:[.;,]|$))", " "),
    (r"\b(?:dear (?:team|all|robots|colleagues|sir|madam)|kindly)\b", " "),
    # "..., then everything else": the rest of the map is no place of its own (dropped: the
    # places before it keep their ranks)
    (r"[,;.]?\s*(?:and\s+)?then (?:everything|everywhere|anywhere) else\b", " "),
    (r"\bnobody (?:goes|went|ever goes|has gone) (in|into)\b", r"not \1"),
    (r"\b(?:any ?more|these days|nowadays)\b", " "),
    (r",?\s*(?:they|it)(?:'re|'s| are| is) (?:storage|used for storage|a store ?room)\b", " "),
    # "X are my first pick, Y my second, and I wouldn't bother with Z"
    (r"\b(?:is|are) my (?:first|top) (?:pick|choice|guess|bet)\b", " "),
    (r",\s*([^.;,]+?) my second(?: (?:pick|choice|guess|bet))?\b", r" , then \1"),
    (r"\b(?:i )?(?:would not|wouldn'?t|won'?t) bother (?:with|checking|searching)\b", "skip"),
    (r"(?<=[.;?!])\s*(?:hmm+\s*,?\s*)?not quite\s*[:,]", " no , "),  # "Hmm, not quite: X"
    # "the right-hand rooms as you walk in from the entrance": the corridor's right
    (
        r"\bthe (left|right)[- ]hand (rooms|offices|labs) as you (?:walk|come|go) in"
        r"(?: from the (?:entrance|lobby|front))?\b",
        r"the \2 on the \1 hand side of the corridor",
    ),
    # "the half you walk first": the nearer half
    (rf"\bthe half {_WALK} first\b", "the nearer half"),
    (rf"\bthe half {_WALK} last\b", "the farther half"),
    # "the rooms that sit below the corridor on the map": below it
    (
        r"\b(rooms|offices|labs) (?:that|which) (?:sit|sits|lie|lies|are|is) "
        r"(below|above|under|beneath|over)\b",
        r"\1 \2",
    ),
    (r"\bon the (?:map|plan|floor ?plan|drawing)\b", " "),
    (r"\bmid[- ]building\b", "middle"),
    # "Everything on the top side is empty, corridor included": the corridor too
    (
        r"\b(is|are|was|were) (empty|clear|done|searched|checked)\s*,\s*(?:the )?"
        r"(corridor|hallway|hall|passage) included\b",
        r"\1 \2 , and so is the \3",
    ),
    (r"\bmore close (?:of|to)\b", "closer to"),
    (
        r"\b(?:about |roughly )?as far (?:away )?from (?:the robots|the entrance|the start|us)"
        r" as (?:you|we|one|they|it) (?:can|could) (?:get|go)\b",
        "at the far end",
    ),
    (r"\bwell (short of|past|beyond|before|after|into)\b", r"\1"),
    # "the further two-thirds" ("two-thirds of the way down": prior_rewrites); "the last
    # two-thirds of the corridor": of that place
    (
        r"\bthe (?:further|farther|last|back) two[- ]thirds of (the (?:top |bottom |north |south "
        r"|upper |lower )?(?:rooms|offices|labs|classrooms|corridor|hallway|hall|passage))\b",
        r"\1 away from the entrance",
    ),
    (r"\bthe (?:further|farther|last|back) two[- ]thirds\b(?! of)", "away from the entrance"),
    # "the far-east offices": the end on that side (no "far" of its own)
    (
        r"\bfar[- ](east|west)(?:ern)?\b(?=\s+(?:offices|rooms|labs|wing|classrooms|wards?)\b)",
        r"\1 end",
    ),
    # "the likeliest of those": of the places just said
    (
        r"\b(likeliest|most likely|best bet|best guess|best pick)\s+of\s+(?:those|them|"
        r"these|the two|the lot|all)\b",
        r"\1",
    ),
    (
        r"\b(?:(?:i'?d|i would|i'll|i will) )?put my money on\b|\bmy money(?:'s| is) on\b",
        "probably",
    ),
    # "middle of the ward", "deep in the ward": the ward is the building
    (
        r"\b(middle|end|back|front|half|part|deep|far|halfway|start|rear|centre|center) "
        r"(of|in|into|down) the ward\b",
        r"\1 \2 the building",
    ),
    (r"\bthe robots'? (?:end|side)\b", "the near end"),  # "hall, the robots' end of it"
    # "was in all the north rooms this morning and would have spotted it": searched
    (
        r"\b(?:was|were|had been|has been|have been) (?:in|through) ([^.;]+?),? and would "
        r"have (?:spotted|seen|noticed|found) it\b",
        r"searched \1",
    ),
    # a learner's "the rooms up / down", "have search already"
    # (closing its clause: "the rooms down the hall" are any rooms)
    (r"\bthe (rooms|offices|labs) up\b(?=\s*(?:[.,;]|$|and\b|please\b))", r"the top \1"),
    (r"\bthe (rooms|offices|labs) down\b(?=\s*(?:[.,;]|$|and\b|please\b))", r"the bottom \1"),
    (r"\b(?:have |has )?search already\b", "searched already"),
    # "the half without the robots in it": the one they are not in
    (r"\bthe half without (?:the |our )?robots(?: in it)?\b", "the farther half"),
    (r"\bthe half with (?:the |our )?robots(?: in it)?\b", "the nearer half"),
    # "The bottom rooms, not so much.": less likely than the rest
    (r"(?:^|(?<=[.;]))\s*([^.;,]+?),?\s*not so much\b(?=\s*(?:[.;,]|$))", r" less likely \1"),
    (r",?\s*not so much (?=the\b|in\b)", " , less likely "),  # "X, not so much the Y"
    (r"\bso nothing (?:got|gets|could get|can get) in(?: there)?\b", " "),  # said again
    # "the south offices, probably the first couple": of those offices
    (
        r"\b(probably|likely|maybe|especially) the (first|last) (couple|few)\b(?! of)",
        r"\1 the \2 \3 ones",
    ),
    # "look along the corridor": in it ("the rooms along the corridor" are by it; "go along
    # the corridor" is a walk)
    (
        r"\b(look|search|check|sweep)\s+(?:all\s+)?along\s+(?:the\s+)?"
        r"(corridor|hall|hallway|passage)\b",
        r"\1 in the \2",
    ),
]
