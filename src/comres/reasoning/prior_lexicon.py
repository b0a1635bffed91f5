"""The prior grammar's lexicon: phrases (longest match) to symbols, fillers and anchors.

Symbols: ``S:`` sides, ``D:`` depths, ``E:`` a corridor's end on a side, ``L:entrance``,
``T:`` region types, ``P:`` prepositions, ``N:`` negations, ``C:`` connectives, ``?`` words
that must be rejected. :mod:`comres.reasoning.prior_grammar` reads them; the grammar is
documented in :mod:`comres.reasoning.prior`.
"""

from __future__ import annotations

__all__ = [
    "ANCHORS",
    "FILLERS",
    "MAX_PHRASE",
    "PHRASES",
    "PLACE_KINDS",
    "PREPOSITIONS",
    "lex",
    "sentence_end",
    "word_kind",
]

#: the kinds of symbols that say where (a part with none of them is an aside: "Thanks!")
PLACE_KINDS = frozenset(["S:", "D:", "T:", "L:", "E:", "P:", "R:", "H:", "F:"])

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
# ("the far bottom rooms" are the deep ones: "far" is a depth there)
_add(("S:top",), "very top")
_add(("S:bottom",), "very bottom")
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
    "right near|right beside|against|up against|nearest|nearest to|nearer to|closer to",
)
# intensifiers and the like that would otherwise read as a side ("right at", "all over")
_add((), "right at|right in|right on|right inside|all over|over by|over at|over in|all the way")
_add((), "right around|right about|right by|right near|right next to|right beside|right outside")
# times: "found a similar bag last week in the corridor" ("last" is no depth there)
_add((), _combos("last|this|next|the other|that", "week|month|year|weekend|semester|term"))
_add((), "at lunch|during lunch|over lunch|lunch|breakfast|dinner|at night|all night|all day")
# "no luck in the top rooms": searched; "no luck there" after a place says it again
_add(("N:done",), "no luck in|no luck with|no luck at|came up empty in|came up empty at")
_add((), "no luck|no luck there|no luck so far|came up empty|came up empty handed")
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
_add(("D:near",), _combos("the|", "near|nearer|nearest|closer|closest|front|entrance|lobby", "end"))
# "the west end of the hallway": the end on that side, the entrance's or the far one
for _side, _words in (
    ("left", "left|left hand|west|western"),
    ("right", "right|right hand|east|eastern"),
    ("top", "top|upper|north|northern"),
    ("bottom", "bottom|lower|south|southern"),
):
    _add((f"E:{_side}",), _combos("|far|very|extreme", _words, "end"))
_add(("D:mid",), "middle|center|centre|central|mid|halfway|half way|midway|midpoint")
_add(("D:mid",), "halfway mark|the halfway mark|halfway point|half way point|midway point")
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
_add(
    (),
    _combos(
        "from the",
        "far end|end|other end|back",
        "to the|back to the|towards the|toward the",
        "entrance|start|beginning|near end|front",
    ),
)
_add(("D:near",), "first few|first couple of|first couple|first ones")
# "the first half of the corridor" is the nearer half, as "the second half" is the deep one
_add(("D:front",), "first half|front half|former half")
_add(("D:far",), "last few|last couple of|last couple|last ones")
# one room: "the last room on the north side", "not the very last one" (the last room of the
# place said: Layout.last_room)
_add(("D:last", "T:rooms"), _combos("last|very last|end|very end", "room|office|lab|classroom"))
_add(("D:last",), "last one|very last one")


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
    "where we enter|the doorway we enter by|where you come in|where we come in|"
    "front door|main entrance|lobby|main doors|main door",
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
    "main corridor|central corridor|long corridor|main hallway|central hallway|main hall|"
    "aisles|main aisle",
)
_add(
    ("T:rooms",),
    "room|rooms|office|offices|chamber|chambers|side rooms|lab|labs|laboratories|classroom|"
    "classrooms|gallery|galleries|storeroom|storerooms|ward|wards|bedroom|bedrooms|bay|bays|"
    "cubicle|cubicles|suite|suites|"
    + _combos(
        "patient|examination|exam|meeting|conference|store|storage|treatment|consulting|"
        "class|study|seminar|tutorial|break|staff|guest|hotel|dorm|hospital",
        "room|rooms|suite|suites",
    )
    + "|"
    + _combos(
        "storage|supply|store",
        "bay|bays",
    ),
)
# "the rooms closest to the robots": where the robots start
_add(
    ("P:near", "L:entrance"),
    _combos("closest to|nearest to|nearest|near|next to|right by|right next to", "the robots"),
)
_add(("T:corners",), "corner|corners")
_add(("T:ones",), "ones")  # "the far rooms first, then the near ones": the rooms before
_add(("T:deadends",), "dead end|dead ends|deadend|deadends|cul de sac")
_add(("N:bare",), "not|never|no")  # a plain "not" opening the prior negates a whole "or" list
_add(("N:not",), "outside|outside of|nowhere in|unlikely|not likely|hardly|doubt|doubtful")
_add(("N:bare",), "nobody|noone|nothing")  # "nothing is stored in the corridor"
# a place already searched is ruled out: "we already checked the corridor", "the top rooms are
# empty" ("N:done": it does not undo a "nothing in" or "avoid" before it); "check the
# corridor last" says the same (_drop_order_words)
_add(
    ("N:done",),
    "searched|checked|explored|visited|cleared|already searched|already checked|"
    "already covered|already explored|already visited|already looked in|already looked at|"
    "looked in|looked there|is clear|are clear|is empty|are empty|was empty|were empty|"
    "has been searched|have been searched|been searched|been checked|been through|"
    "gone through|already been through|already gone through|been over|gone over|swept|"
    "been swept|was swept|were swept|looked through|already looked through|done|is done|"
    "are done|finished|completed|already looked|looked|combed|combed through|scoured|"
    "scoured through|patrolled|went over|ran through|already ran through|run through|"
    "already went through|looked high and low in|searched high and low in|"
    "ticked off|been ticked off|crossed off|cross off|can cross off|checked off|"
    "been covered|already been covered|came back empty handed from|came back empty from|"
    "eliminated",
)
# a verb that rules out everything it lists: "avoid the corridor and the bottom rooms"
_add(
    ("N:avoid",),
    "avoid|avoiding|skip|skipping|ignore|ignoring|stay out of|keep out of|rule out|exclude|neither|"
    "not bother with|no need to check|no need to search|forget|forget about|never mind|"
    "leave out|no need to look in|no need to go|no need to go into|no need to go to|"
    "no need to revisit|no need to recheck|no need to check again|"
    + _combos("no point", "|in", "checking|searching|looking in|going into|going to"),
)
# ... but "don't forget the corridor" names it, and "I forget which room" nothing
_add((), "do not forget|do not forget about|do not forget to check|remember|remember to check")
_add(
    (),
    _combos("forget|forgot", "which|where|exactly where|where exactly", "|room|one|office|side"),
)
# "everywhere but the corridor and the top rooms": the whole list is ruled out
_add(("N:avoid",), _combos("anywhere|everywhere|everything|anything|all", "but|except"))
# "there's nothing in the top rooms": already searched
_add(("N:avoid",), "there nothing in|there is nothing in|there was nothing in|nothing in")
_add(
    ("N:avoid",),
    _combos("not", "send", "anyone|anybody|the robots|robots|a robot", "to|into"),
)
# "No sign of it anywhere in the corridor or in the bottom rooms", "Struck out in X and at Y"
_add(
    ("N:avoid",),
    _combos("no sign|no trace", "|of it|of them", "|anywhere", "in|at")
    + "|struck out in|struck out at",
)
_add(("N:avoid", "P:near"), "stay away from|keep away from")
_add(
    ("N:not", "P:near"),
    "away from|far from|far away from|distant from|not near|nowhere near|a long way from",
)
_add(("C:except",), "except|except for|apart from|other than|but not|excluding|but outside")
_add(("C:and",), "and|also|plus|as well as|and also")
# "the corridor is clear, and so are the top rooms": said of them too, ruled out or likely
_add(("C:same",), _combos("|and|but", "so|as", "is|are|was|were|has|have|did"))
_add(("C:same",), "same for|same with|same goes for|the same for|the same goes for|likewise")
_add(("C:stop",), ".|;")  # a sentence ends: an "avoid" or a "not ... or" stops here
_add(("C:but",), "but|while|however|yet")
_add(("C:or",), "or|nor|alternatively|and or")
# a place to look next, ranked below the one before it (prior.RANK_WEIGHT)
_add(
    ("C:then",),
    "then|and then|after that|afterwards|next|otherwise|or else|, else|finally|and finally|lastly|"
    "and lastly|only then|move on to|and move on to|moving on to|move to|and move to",
)
# "the bottom rooms are more likely than the top rooms": the first, then the second
_add(
    ("C:then",),
    "more likely than|likelier than|more probable than|rather than|instead of|a better bet than|"
    "better bet than|a safer bet than|if time allows|if time permits|time permitting|"
    "more promising than|seem more promising than|seems more promising than|"
    "if there is time|if you have time",
)
# "check the bottom rooms. if not there, try the top rooms": a second place to look
_add(("C:then",), _combos("if", "|it|it is|that", "not", "there|found|found there|in there"))
_add(("C:then",), "if not ,|if not then|or if not|or if not ,|, if not ,")
_add(("C:then",), "failing that|if that fails|if that does not work")
# a hedged second place, ranked below an unhedged one: "the bottom rooms, though it might be
# in the corridor", "probably the bottom rooms, maybe the corridor"; as likely as a hedged one:
# "maybe the top rooms, maybe the bottom rooms"
# (after "and", "but", a comma or a sentence end the hedge itself opens the alternative)
_add(("C:maybe",), "though|although|then again|or possibly|or perhaps|or maybe")
_add(
    ("M:hedge",),
    "maybe|possibly|perhaps|could|might|may|possible|a possibility|possibility|second most "
    "likely|second likeliest|some chance|a chance|chance",
)
# (said of a place alone: below everywhere else)
_add(
    ("M:less",),
    "less likely|less probable|less so|a small chance|small chance|a slight chance|slight "
    "chance|a tiny chance|tiny chance|an outside chance|a slim chance|slim chance|least likely|"
    "the least likely|least "
    "probable",
)
_add(("M:likely",), "mostly|mainly|primarily|chiefly|especially|particularly")
_add(
    ("M:likely",),
    "leaning towards|leaning toward|lean towards|lean toward|top pick|top choice|top candidate|"
    "first choice|first guess|my first guess",
)
_add(("M:less",), "a long shot|long shot|an outside bet|outside chance|an outside chance")
_add(("M:likely",), "go with|would go with|go for|would go for|i would go with|i would go for")
_add(("M:likely",), "my hunch is|hunch|my gut says|gut feeling|my gut feeling is")
_add(("M:likely",), "preferably|ideally|most weight on|more weight on|the most weight on")
_add(("M:less",), "a bit on|a little on|a bit of weight on|a little weight on|less weight on")
# "high probability: the bottom rooms. low probability: the corridor."
_add(("M:likely",), "high probability|high priority|top priority|high chance|highest priority")
_add(("M:less",), "low probability|low priority|lower priority|low chance|lowest priority")
# (before its place; after it, prior_order reads them as a closing "next")
_add(
    ("C:then",),
    "as a last resort|as a fallback|as a backup|at a push|secondarily|as a second choice|"
    "as a second option|as plan b",
)
_add((), "back then|by then|until then|since then|even then")  # no order
_add((), "if needed|if necessary|if need be|if required")
# a place to look next: "top rooms first. If nothing, bottom rooms."
_add(
    ("C:then",),
    "if nothing|if nothing else|if no luck|if still not|if still nothing|failing which|"
    "followed by|priority over|has priority over|have priority over|precedence over|"
    "takes precedence over|take precedence over",
)
_add(
    ("M:likely",),
    "probably|most likely|more likely|likelier|likeliest|most probably|most probable|"
    "more probable|best bet|the best bet|more likely than not|bet on|would bet on|mainly|"
    "mostly",
)
# chat abbreviations and "I'd say" around the place: nothing of where
_add(
    (),
    "lol|idk|srsly|tbh|btw|imo|imho|fyi|ngl|i would say|would say|i say|bit of|stretch of|"
    "stretch|final answer|that is right|that is it|hmm|hm|hmmm|hard to say|fairly sure|"
    "quite sure|very sure|fairly certain|whichever|with a fine tooth comb|"
    "with a fine toothed comb|from end to end|zero|nada|zilch|i was thinking of|thinking of|"
    "monday|tuesday|wednesday|thursday|friday|saturday|sunday|came up with nothing|"
    "if i am honest|if i honest|to be honest|staying|stays|struck out|my bad|"
    "with a flashlight|with a torch|looking for it|no dice|i keep mixing them up|everything|"
    "every single|hurry|please hurry|asap|urgent|urgently|anything",
)
_add(("C:then",), "after them|after those|after these")  # "X; after them the corridor"
_add(("C:or",), ", alternatively")
# ... and ranked above: "it may be in the corridor, but more likely in the bottom rooms"
_add(("C:more",), _combos("though|although|or", "more likely|most likely|probably|likelier"))
_add(("C:more",), "less likely than|less probable than")
# "the top rooms are as likely as the bottom rooms": alike
_add(("C:or",), "as likely as|just as likely as|equally likely as|as probable as")
# report verbs and the like: "last seen in ..." says nothing about where
_add((), "last seen|was last seen|seen|spotted|noticed|reported|left behind|left it|left them")
_add((), "last saw|last saw it|last had it|last had")
_add((), "spawned|spawns|was spawned|is spawned|uniformly|spawned uniformly")  # a simulator's
_add((), "equal odds|even odds|equal chances|equally")  # "X or Y, equal odds": alike
_add((), "on second thought|on second thoughts")  # (before a place alone it corrects)
_add((), "in general|generally|alike|dunno|i dunno")  # "the top rooms in general"
_add(("D:deep",), "innermost|inmost|the innermost")
_add((), "as well")  # "the top rooms are possible as well"
_add((), "last time|this time|next time|the last time|every time|each time")
# "the top rooms are out of the question", "... are locked": not there ("locked in a top
# room" is where it is)
_add(
    ("N:not",),
    "out of the question|out of bounds|off limits|impossible|not possible|ruled out|no way|"
    "excluded|can be excluded|is excluded|are excluded|can be ruled out|can be skipped|"
    "are out|is out|are out of the question|is out of the question|"
    "is locked|are locked|was locked|were locked|were closed|was closed|are closed|is closed",
)
_add((), "locked in|locked up in|locked away in|is locked in|are locked in|was locked in")
# "both equally likely", "50/50", "no preference": no ranking, no place
_add(
    (),
    "both equally likely|equally likely|no preference|either is fine|either way|50 50|"
    "fifty fifty|same chance|same odds|hey|hi|hello|hiya|thanks|thank you|cheers|guys|folks|"
    "everyone|team|ok|okay|good morning|anyway|anyhow|regardless|way|both|twice|"
    "what about|how about|why not|why do not you|why do not we|if i had to bet|"
    "if i had to guess|if you ask me|my money is on|put my money on|i would put my money on|"
    # instructions and reports around the place: "focus your search on", "the guy at
    # reception said", "might be worth looking in", "make sure to check"
    "um|umm|uh|uhh|er|erm|yeah|yep|your|every|worth|worth looking|worth a look|"
    "worth checking|make sure to|make sure you|be sure to|have you tried|did you try|"
    "did anyone check|has anyone checked|send everyone to|send the robots to|send them to|"
    "stay in|coming from|is coming from|work your way|fairly confident|pretty confident|"
    "quite confident|confident|says|said|thinks|mentioned|reckons|claims|swears|told me|"
    "tells me|according to|midday|noon|midnight|lunchtime|possible locations|possible spots|"
    "candidate locations|likely spots|likely locations|guessing|absolutely|he|she|him|"
    "here|last night|who was here|who was here last night|roughly|approximately|concentrate|"
    "concentrate on|heads up|just a heads up|yes|is right|is usually right|usually right|quite|"
    "last known position|known position|last known location|position|location|"
    "are right|was right|be right|all right|alright|right away|right now|that is right|"
    "my money on",
)
# "nothing in the top rooms so far": until now, not the far end; "my top guess" no side
_add((), "so far|thus far|up to now|until now|as of now|for now|as yet|so far so good")
_add(("M:likely",), "best guess|my best guess|best pick|best choice|best candidate|best suspect")
# "probably not the top rooms either": ruled out (the hedge does not rank it)
_add(("N:bare",), "probably not|likely not|most likely not|most probably not|very likely not")
# "swept by two robots": who did it, not "near"
_add(
    (), _combos("by", "|the|two|three|a|our|both|my|your", "robots|robot|team|us|me|someone|staff")
)
# "I was wrong about the top rooms": what was said of them is taken back
_add(("N:not",), "wrong about|mistaken about")
_add((), "continue with|carry on with|go on with|start over|start again|over again")
# "don't waste time on the top rooms": rule them out
_add(
    ("N:avoid",),
    _combos("not", "waste|spend", "|any|your|our|a|the", "time|robot|robots|effort", "on|in|with"),
)
_add(("N:avoid",), _combos("not", "enter|go into|go in|walk into|drive into"))
_add((), "closed off|blocked off|cordoned off|sealed off")  # "it's closed off": why, not where
_add(("R:there",), "there_ref")  # "the rooms there" (prior_order marks it)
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
    "start from anywhere everywhere quadrant quadrants wall walls try trying only usually "
    "especially particularly primarily chiefly now more less rather instead still again "
    "actually just really do does did thinks believes expects says said reckon suspect "
    "equally focus prioritise prioritize priority likeliest best bet so they them must have has "
    "had my our even seem seems appear appears moved rolled taken carried brought dropped "
    "pretty sure earlier saw about sweep sweeping turns turned shows showed up "
    "wandered morning afternoon evening tonight today yesterday ago her his their someone "
    "somebody hour hours minute minutes week weeks were already"
)
_FILLERS = frozenset(_FILLER_TEXT.split())
_ANCHOR_TEXT = "is are was lies lie located placed hidden sits kept stored be"
_ANCHORS = frozenset(_ANCHOR_TEXT.split())
_MAX_PHRASE = max(len(k) for k in _PHRASES)
_PREPOSITIONS = frozenset(
    ["in", "inside", "at", "near", "by", "on", "behind", "next", "close", "somewhere", "outside"]
)

#: Public names for the grammar
PHRASES, FILLERS, ANCHORS = _PHRASES, _FILLERS, _ANCHORS
MAX_PHRASE, PREPOSITIONS = _MAX_PHRASE, _PREPOSITIONS


def word_kind(word: str) -> str:
    """The kind of the first symbol ``word`` alone stands for ("S:", "D:", "T:", "L:", ...;
    "" for none): "bottom" is a side, "rooms" a region type, "start" the entrance."""
    return (_PHRASES.get((word,)) or ("",))[0][:2]


def names_place(word: str) -> bool:
    """Whether ``word`` alone is a side, depth, region type or the entrance ("bottom",
    "deep", "rooms", "entrance")."""
    return word_kind(word) in ("S:", "D:", "T:", "L:")


def sentence_start(words: list[str], k: int, ends: tuple[str, ...] = (".", ";")) -> int:
    """The index where the sentence (or, with ``ends`` holding ",", the clause) that
    ``words[k]`` stands in starts."""
    return max((i for i in range(k) if words[i] in ends), default=-1) + 1


def sentence_end(words: list[str], k: int) -> int:
    """The index of the "." or ";" that ends the sentence ``words[k]`` stands in (the length
    of ``words`` without one)."""
    return next((j for j in range(k, len(words)) if words[j] in (".", ";")), len(words))


def lex(words: list[str]) -> list[str]:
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
