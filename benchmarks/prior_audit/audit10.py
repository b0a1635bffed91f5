# ruff: noqa
"""Audit 10: 200 new prior texts (held out: written against a frozen copy of commit b58c1c8), expectations written before running.

The case format: ``_cases.py``. Run: ``python benchmarks/bench_prior_audit.py``.
"""

from _cases import AW, CO, D, DE, E, L, M, N, NE, NH, case  # noqa: F401

LEFT3 = {0: 1, 1: 1, 2: 1, 4: 0, 5: 0}


def only(*rooms):
    """Exactly these rooms (by index 0..5) and no other room of that side."""
    return {i: (1 if i in rooms else 0) for i in range(6)}


CASES = [
    # ---- terse / ordinary (30) ----------------------------------------------------------
    case("south rooms, back half", T=0, B=(D, 1, 0), C=0),
    case("the corridor, entrance end", T=0, B=0, C=(N, 1, 0)),
    case("upper rooms close to the start", T=(N, 1, 0), B=0, C=0),
    case("deep bottom rooms", T=0, B=(D, 1, 0), C=0),
    case("hallway, nothing else", T=0, B=0, C=1),
    case("rooms on the north side toward the middle", T=(M, 1, 0), B=0, C=0),
    case("hall, right in the middle", T=0, B=0, C=(M, 1, 0)),
    case("any of the rooms by the lobby", T=(N, 1, 0), B=(N, 1, 0), C=0),
    case("the rooms in the back", T=(D, 1, 0), B=(D, 1, 0), C=0),
    case("bottom rooms or the corridor", T=0, B=1, C=1),
    case(
        "top rooms and bottom rooms near the end",
        T=None,
        B=(E, 1, 0),
        C=0,
        note="whether 'near the end' also narrows the top rooms is ambiguous",
    ),
    case("south side, the rooms closest to the entrance", T=0, B=(N, 1, 0), C=0),
    case("north offices, far half", T=(D, 1, 0), B=0, C=0),
    case("Bottom row, middle.", T=0, B=(M, 1, 0), C=0, note="bottom row = the bottom rooms"),
    case("the top rooms beyond the halfway point", T=(D, 1, 0), B=0, C=0),
    case("Corridor, first half.", T=0, B=0, C=(NH, 1, 0)),
    case("rooms on both sides near the entrance", T=(N, 1, 0), B=(N, 1, 0), C=0),
    case("In the south rooms, deep in.", T=0, B=(D, 1, 0), C=0),
    case("top rooms in the far half of the building", T=(D, 1, 0), B=0, C=0),
    case("Lower rooms, I think.", T=0, B=1, C=0),
    case("the east end of the hallway", T=0, B=0, C=(E, 1, 0), note="east = the far end"),
    case("rooms at the east end, north side", T=(E, 1, 0), B=0, C=0),
    case("the west rooms on the south side", T=0, B=LEFT3, C=0),
    case(
        "in the corridor or any room near the middle",
        T=(M, 1, 0),
        B=(M, 1, 0),
        C=None,
        note="the whole corridor or only its middle: ambiguous",
    ),
    case("upper rooms, not far from the entrance", T=(N, 1, 0), B=0, C=0),
    case("The target is in the hallway toward the back.", T=0, B=0, C=(D, 1, 0)),
    case("south offices around the midpoint", T=0, B=(M, 1, 0), C=0),
    case("Everywhere near the entrance.", T=(N, 1, 0), B=(N, 1, 0), C=(N, 1, 0)),
    case("north-east corner office", T={0: 0, 2: 0, 3: 0, 5: 1}, B=0, C=0),
    case("top rooms, the nearer half", T=(NH, 1, 0), B=0, C=0),
    # ---- chatty / narrative (30) --------------------------------------------------------
    case(
        "Sorry to bother you all. My cat got out of her carrier this morning while I was unpacking, "
        "and I saw her run straight into one of the bottom rooms near the far end. She is grey.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "I was giving a tour yesterday and I think I put my clipboard down in one of the top rooms "
        "at the back.",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The cleaning crew found a similar bag last week in the corridor by the entrance, so I'd "
        "start there.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "We were doing calibration runs in the south labs all afternoon, the ones near the middle, "
        "so the sensor probably fell off there.",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "Security footage shows the intruder dropping a backpack in the hallway about halfway "
        "along.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case(
        "I teach in the north rooms near the entrance every Tuesday and I must have left my "
        "glasses on a desk there.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The package was delivered to one of the lower offices; the receptionist said it was one "
        "of the last ones.",
        T=0,
        B=(L, 1, 0),
        C=0,
    ),
    case(
        "Our robot lost connection while it was exploring the corridor, and its last position was "
        "past the middle.",
        T=0,
        B=0,
        C=(D, 1, 0),
    ),
    case(
        "Priya was working late in one of the upper rooms and she says she left the hard drive on "
        "the windowsill.",
        T=1,
        B=0,
        C=0,
    ),
    case(
        "The kids were playing hide and seek and the little one is hiding in one of the rooms on "
        "the south side, probably a deep one.",
        T=0,
        B=(D, 1, None),
        C=0,
        note="the nearer south rooms stay possible, lower",
    ),
    case(
        "I walked in, turned into the very first top room, put the box down and left.",
        T=only(0),
        B=0,
        C=0,
    ),
    case(
        "During the fire drill I dropped my badge in the hallway, right around the middle.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case(
        "Dr. Okafor keeps her spare microscope in one of the bottom labs nearest the entrance.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "We had the holiday party last Friday in the top rooms at the far end, everyone was there "
        "until late, and on Monday the cleaners told us someone's phone had been left behind, still "
        "ringing.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The new intern was told to store the boxes in a south room, but he got confused and "
        "probably put them in a north room instead.",
        T=1,
        B=("le", 0.7),
        C=0,
        note="south rooms possible but less likely",
    ),
    case(
        "I think the drone drifted out of the lab and came down somewhere in the corridor near the "
        "entrance.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "Mark saw it in the hallway this morning, but the janitor moved everything into the bottom "
        "rooms at lunch.",
        T=0,
        B=1,
        C=("le", 0.7),
        note="now most likely in the bottom rooms; the hallway at most a lower chance",
    ),
    case(
        "My son's backpack. He had class in one of the north rooms, the middle ones.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The motion sensor in the south rooms at the back went off twice last night.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "We mopped the corridor this morning and nothing was there, so it must be in a room.",
        T=1,
        B=1,
        C=0,
    ),
    case(
        "The last time anything went missing it turned up in a top room near the entrance, so "
        "let's try that.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "I was carrying the tablet from the lobby to the far end and stopped in one of the bottom "
        "rooms about halfway.",
        T=0,
        B=(M, 1, 0),
        C=None,
        note="it may have been dropped on the way; the corridor is not judged",
    ),
    case(
        "The maintenance guy was fixing a light in the hallway near the end and left his toolbox.",
        T=0,
        B=0,
        C=(E, 1, 0),
        note="'near the end' = the far end; 'left' is the verb",
    ),
    case(
        "Hi! Our team lost a small rover. It was last seen entering an upper room past the middle. "
        "Thanks!",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Nobody goes in the bottom rooms anymore, they're storage, so it's either in the top rooms "
        "or the hallway.",
        T=1,
        B=0,
        C=1,
    ),
    case(
        "Anna spent the morning in the south offices close to the lobby and now her keys are "
        "missing.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "There was a leak in the top rooms, so we moved everything out into the corridor, near the "
        "far end.",
        T=("le", 0.3),
        B=0,
        C=(E, 1, 0),
        note="the top rooms were emptied",
    ),
    case(
        "I lent my charger to someone in a north office at the very end and never got it back.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The arm prototype was being tested in one of the lower rooms, I'm guessing toward the "
        "middle or a bit further.",
        T=0,
        B={0: 0, 1: 0, 3: 1},
        C=0,
    ),
    case(
        "My coworker was pacing the hallway near the entrance on a call and must have dropped her "
        "earbuds.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    # ---- hedged and ranked (25) ---------------------------------------------------------
    case("bottom rooms first, then the top ones", T=0.5, B=1, C=0),
    case(
        "probably deep in the corridor, or maybe one of the far top rooms",
        T=(D, None, 0),
        B=0,
        C=(D, 1, 0),
        note="the far top rooms second, lower",
    ),
    case(
        "I'd try the hallway first, and if it's not there, the north rooms by the entrance",
        T=(N, 0.5, 0),
        B=0,
        C=1,
    ),
    case("Top rooms are my best guess, bottom rooms a distant second.", T=1, B=("le", 0.7), C=0),
    case(
        "either the corridor or the south rooms, slightly more likely the corridor",
        T=0,
        B=None,
        C=1,
        note="the south rooms a bit lower: how much is unclear",
    ),
    case(
        "Mostly likely the top rooms near the middle, otherwise the corridor.",
        T=(M, 1, 0),
        B=0,
        C=0.5,
    ),
    case(
        "Check the lower rooms at the far end. Backup plan: the hallway.",
        T=0,
        B=(E, 1, 0),
        C=0.5,
    ),
    case("Could be in the corridor, could be in a top room, no real preference.", T=1, B=0, C=1),
    case(
        "The bottom rooms, and failing that the top rooms, and only as a last resort the corridor.",
        T=0.5,
        B=1,
        C=("le", 0.4),
    ),
    case(
        "It's less likely to be in the corridor than in the rooms.",
        T=1,
        B=1,
        C=("le", 0.7),
    ),
    case(
        "My gut says the north offices, although the south ones are possible.",
        T=1,
        B=("le", 0.7),
        C=0,
    ),
    case(
        "Maybe the top rooms near the entrance, maybe the bottom rooms near the entrance, both "
        "equally.",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "The hallway is a long shot; the south rooms toward the back are much more likely.",
        T=0,
        B=(D, 1, 0),
        C=("le", 0.7),
    ),
    case(
        "First choice: top rooms at the far end. Second choice: bottom rooms at the far end.",
        T=(E, 1, 0),
        B=(E, None, 0),
        C=0,
    ),
    case("probably bottom rooms, possibly the hall", T=0, B=1, C=("le", 0.7)),
    case("corridor > top rooms > bottom rooms", T=0.5, B=("le", 0.4), C=1),
    case(
        "I'd put it at 70% the top rooms, 30% the corridor.",
        T=1,
        B=0,
        C=("le", 0.7),
    ),
    case(
        "Most likely in a bottom room near the middle; if not, try the bottom rooms closer to the "
        "entrance.",
        T=0,
        B={3: 1, 5: 0},
        C=0,
        note="the near bottom rooms second, lower",
    ),
    case(
        "Not sure, but I'm leaning toward the corridor over the rooms.",
        T=("le", 0.7),
        B=("le", 0.7),
        C=1,
    ),
    case(
        "Search the top rooms. If that turns up nothing, the corridor near the far end, and after "
        "that the bottom rooms.",
        T=1,
        B=("le", 0.4),
        C=(E, None, 0),
    ),
    case(
        "A slight chance it's in the hallway, but mainly I'd say the north rooms.",
        T=1,
        B=0,
        C=("le", 0.7),
    ),
    case(
        "deep south rooms are top priority, then the corridor near them",
        T=0,
        B=(D, 1, 0),
        C=(D, None, 0),
        note="the deep stretch of corridor second",
    ),
    case(
        "Last resort would be the top rooms; the bottom rooms near the lobby first.",
        T=("le", 0.7),
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "Possibly the corridor, possibly the upper rooms at the end, hard to say which.",
        T=(E, 1, 0),
        B=0,
        C=1,
    ),
    case(
        "Either end of the corridor, more likely the far end though.",
        T=0,
        B=0,
        C={(70, 80): 1, (34, 46): 0},
        note="the near end lower but possible; not judged",
    ),
    # ---- negated and already searched (25) ----------------------------------------------
    case("skip the corridor", T=1, B=1, C=0),
    case("Ignore the top rooms, they've been locked all week.", T=0, B=1, C=1),
    case("forget the hallway, it's in a room somewhere", T=1, B=1, C=0),
    case("No need to search the bottom rooms.", T=1, B=0, C=1),
    case("We've been in all the top rooms already, nothing there.", T=0, B=1, C=1),
    case(
        "it's not anywhere deep in the building",
        T=(NH, 1, 0),
        B=(NH, 1, 0),
        C=(NH, 1, 0),
    ),
    case("don't bother with the rooms at the far end", T=(NE, 1, 0), B=(NE, 1, 0), C=1),
    case("It isn't in the corridor and it isn't in the south rooms.", T=1, B=0, C=0),
    case(
        "The night guard walked the whole hallway twice and saw nothing.",
        T=1,
        B=1,
        C=0,
        note="walked it and saw nothing = searched",
    ),
    case("Rule out the top rooms near the middle.", T={0: 1, 2: 0, 3: 0, 5: 1}, B=1, C=1),
    case("exclude the corridor", T=1, B=1, C=0),
    case("not the bottom rooms, not the corridor", T=1, B=0, C=0),
    case("Anywhere except the north offices at the back.", T=(D, 0, 1), B=1, C=1),
    case("No point checking the hallway near the entrance.", T=1, B=1, C=(N, 0, 1)),
    case(
        "We've already cleared every room on the south side, and the corridor too.",
        T=1,
        B=0,
        C=0,
    ),
    case(
        "The top rooms near the entrance are empty, I looked myself.",
        T=(N, 0, 1),
        B=1,
        C=1,
    ),
    case("Not near the start. Not in the corridor.", T=(AW, 1, 0), B=(AW, 1, 0), C=0),
    case("leave out the bottom rooms", T=1, B=0, C=1),
    case(
        "It won't be in any of the rooms, the doors were locked all night.",
        T=0,
        B=0,
        C=1,
    ),
    case(
        "Don't search the upper rooms at the far end, Sam did those already.",
        T=(E, 0, 1),
        B=1,
        C=1,
    ),
    case("There's no chance it's in the hallway.", T=1, B=1, C=0),
    case("forget about the middle of the corridor", T=1, B=1, C=(M, 0, 1)),
    case(
        "No need to go deep, it's not past the middle.",
        T=(NH, 1, 0),
        B=(NH, 1, 0),
        C=(NH, 1, 0),
    ),
    case(
        "We searched the corridor end to end and the bottom rooms near the entrance.",
        T=1,
        B=(N, 0, 1),
        C=0,
    ),
    case("Been in every room on the bottom. Nada.", T=1, B=0, C=1),
    # ---- corrections (20) ---------------------------------------------------------------
    case("north rooms no wait i mean south rooms", T=0, B=1, C=0),
    case("The corridor. No, sorry, the top rooms at the end.", T=(E, 1, 0), B=0, C=0),
    case("bottom rooms near the entrance oh actually the far end", T=0, B=(E, 1, 0), C=0),
    case("It's in the top rooms - sorry, I meant bottom.", T=0, B=1, C=0),
    case("hallway middle, correction, hallway far end", T=0, B=0, C=(E, 1, 0)),
    case("the south rooms, er, no, the north rooms", T=1, B=0, C=0),
    case(
        "Deep in the corridor. Scratch that, it's near the entrance, in the corridor.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case("search the top rooms wait not the top rooms the corridor", T=0, B=0, C=1),
    case(
        "Lower offices by the lobby. My mistake, upper offices by the lobby.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case("I said bottom rooms earlier but it's actually the top rooms.", T=1, B=0, C=0),
    case("middle top rooms, no, middle bottom rooms", T=0, B=(M, 1, 0), C=0),
    case("the far end rooms on the north side, sorry, south side", T=0, B=(E, 1, 0), C=0),
    case("corridor oops i meant the rooms off the corridor", T=1, B=1, C=0),
    case(
        "It's near the entrance. Well, not really near, more like the middle of the hallway.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case("Bottom rooms deep in. Actually no, top rooms deep in.", T=(D, 1, 0), B=0, C=0),
    case("try the corridor near the start um no near the far end of it", T=0, B=0, C=(E, 1, 0)),
    case(
        "Check the north offices. Update: Dana says it's in the south offices instead.",
        T=0,
        B=1,
        C=0,
    ),
    case("top rooms... no... bottom rooms... yeah bottom", T=0, B=1, C=0),
    case("I was wrong about the hallway, it's in one of the upper rooms.", T=1, B=0, C=0),
    case(
        "the rooms at the far end, no I got it backwards, the ones near the entrance",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=0,
    ),
    # ---- typos, lowercase, txt-speak (20) -----------------------------------------------
    case("botom rooms pls", T=0, B=1, C=0, note="place-word typo a person reads as 'bottom'"),
    case("its prolly in the hallway near the entrnce", T=0, B=0, C=(N, 1, 0)),
    case("nt in the corridor", T=1, B=1, C=0),
    case("the object is in the upper rooms toward the back i beleive", T=(D, 1, 0), B=0, C=0),
    case("deep in teh corridor", T=0, B=0, C=(D, 1, 0)),
    case("bottm rooms near the end", T=0, B=(E, 1, 0), C=0),
    case("u shud check the south rooms 1st then the hall", T=0, B=1, C=0.5),
    case("dont look in the top rooms lol", T=0, B=1, C=1),
    case("cheked the coridor already", T=1, B=1, C=0),
    case("NORTH ROOMS FAR END", T=(E, 1, 0), B=0, C=0),
    case("top rooms at teh far end of the hallway", T=(E, 1, 0), B=0, C=0),
    case("its in the midle of the corridor", T=0, B=0, C=(M, 1, 0)),
    case("prob the south offices idk", T=0, B=1, C=0),
    case("lower rooms, the 1s near the entrance", T=0, B=(N, 1, 0), C=0),
    case("srsly its not in the rooms, its in the hallway", T=0, B=0, C=1),
    case("maybee the far end of the corrdior", T=0, B=0, C=(E, 1, 0)),
    case("Upper rooms neer the start", T=(N, 1, 0), B=0, C=0),
    case("were pretty sure its in a south room past the middle", T=0, B=(D, 1, 0), C=0),
    case("hallway thn bottom rooms", T=0, B=0.5, C=1),
    case("chek the hallway b4 the rooms", T=0.5, B=0.5, C=1),
    # ---- counts and ordinals (20) -------------------------------------------------------
    case(
        "the third room on the left as you walk in",
        T=only(2),
        B=0,
        C=0,
        note="walking in from the entrance (facing east), the left is the north side",
    ),
    case("last two rooms on the bottom", T=0, B=only(4, 5), C=0),
    case("one of the first two rooms on top", T=only(0, 1), B=0, C=0),
    case("the second room from the entrance, south side", T=0, B=only(1), C=0),
    case("the fourth upper office", T=only(3), B=0, C=0),
    case("the last room on the north side", T=only(5), B=0, C=0),
    case("either of the two middle rooms on the bottom", T=0, B=only(2, 3), C=0),
    case("the first three top rooms", T=only(0, 1, 2), B=0, C=0),
    case("the very first room on either side", T=only(0), B=only(0), C=0),
    case("second to last bottom room", T=0, B=only(4), C=0),
    case("rooms 1 and 2 on the south side, counting from the entrance", T=0, B=only(0, 1), C=0),
    case("the fifth room along on the top", T=only(4), B=0, C=0),
    case("one of the last three north rooms", T=only(3, 4, 5), B=0, C=0),
    case("the first and the last bottom room", T=0, B=only(0, 5), C=0),
    case("every top room except the last one", T=only(0, 1, 2, 3, 4), B=0, C=0),
    case(
        "nothing in the first three bottom rooms, we checked",
        T=1,
        B={0: 0, 1: 0, 2: 0, 3: 1, 4: 1, 5: 1},
        C=1,
    ),
    case(
        "the first room on the right when you come in",
        T=0,
        B=only(0),
        C=0,
        note="walking in from the entrance (facing east), the right is the south side",
    ),
    case(
        "one of the last couple of offices, top or bottom",
        T={0: 0, 1: 0, 2: 0, 4: 1, 5: 1},
        B={0: 0, 1: 0, 2: 0, 4: 1, 5: 1},
        C=0,
        note="'couple' = two; room 3 not judged",
    ),
    case("the 2nd and 3rd rooms on the upper side", T=only(1, 2), B=0, C=0),
    case("the third bottom room from the far end", T=0, B=only(3), C=0),
    # ---- mixed-up / odd phrasing (15) ---------------------------------------------------
    case("back of the building, lower wing", T=0, B=(D, 1, 0), C=0),
    case("in the passage, halfway down", T=0, B=0, C=(M, 1, 0)),
    case("upper labs, the end nearest the start", T=(N, 1, 0), B=0, C=0),
    case("somewhere down the hall past the halfway mark", T=0, B=0, C=(D, 1, 0)),
    case(
        "the wing above the hallway, way at the back",
        T={0: 0, 1: 0, 2: 0, 5: 1},
        B=0,
        C=0,
        note="'way at the back' = the far end or deep: room 4 not judged",
    ),
    case("in the hall closest to where we came in", T=0, B=0, C=(N, 1, 0)),
    case("the offices across the corridor from the top ones", T=0, B=1, C=0),
    case("the main passage rather than any of the side rooms", T=0, B=0, C=1),
    case("the bit of hallway right at the end", T=0, B=0, C=(E, 1, 0)),
    case(
        "The object I think is in rooms of bottom side, more to the end.",
        T=0,
        B=(E, 1, None),
        C=0,
        note="non-native: the bottom rooms, more likely toward the end",
    ),
    case(
        "Please search corridor, is more probable near to entrance.",
        T=0,
        B=0,
        C=(N, 1, None),
        note="non-native: the corridor, more likely near the entrance",
    ),
    case(
        "In the rooms of up side, not the first ones.",
        T=(N, 0, 1),
        B=0,
        C=0,
        note="non-native: the top rooms except the first few",
    ),
    case("the chambers on the lower side, entrance end", T=0, B=(N, 1, 0), C=0),
    case("the top row of labs, about halfway along", T=(M, 1, 0), B=0, C=0),
    case("front of the building, in the hallway", T=0, B=0, C=(N, 1, 0)),
    # ---- not understandable / no place (15): expect rejection ---------------------------
    case("It's somewhere in here, I'm sure.", note="reject"),
    case("no clue whatsoever", note="reject"),
    case("probably in the kitchen by the coffee machine", note="reject"),
    case("check the basement first", note="reject"),
    case("upstairs on the second floor", note="reject"),
    case("by the elevators", note="reject"),
    case("in the men's restroom", note="reject"),
    case("asdfjkl qwerty test", note="reject"),
    case("where the blue carpet is", note="reject"),
    case("The object is lost.", note="reject"),
    case("find it fast please", note="reject"),
    case("near the fire extinguisher", note="reject"),
    case("out in the parking lot", note="reject"),
    case("I honestly have no idea, sorry.", note="reject"),
    case("same place as last time", note="reject"),
]

CASES = [
    c
    for c in CASES
    if c["note"] == "reject" or not (c["T"] is None and c["B"] is None and c["C"] is None)
]
