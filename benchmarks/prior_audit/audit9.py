# ruff: noqa
"""Audit 9: 184 new prior texts (held out until commit 7f05814), expectations written before running.

The case format: ``_cases.py``. Run: ``python benchmarks/bench_prior_audit.py``.
"""

from _cases import AW, CO, D, DE, E, L, M, N, NE, NH, case  # noqa: F401

LEFT3 = {0: 1, 1: 1, 2: 1, 4: 0, 5: 0}
RIGHT2 = {0: 0, 1: 0, 4: 1, 5: 1}

CASES = [
    # ---- terse / ordinary ---------------------------------------------------------------
    case("bottom row of offices, toward the back", T=0, B=(D, 1, 0), C=0),
    case("hallway near the lobby", T=0, B=0, C=(N, 1, 0)),
    case("the upper offices past the middle", T=(D, 1, 0), B=0, C=0),
    case("Rooms at the entrance end of the building.", T=(N, 1, 0), B=(N, 1, 0), C=0),
    case("the corridor's far half", T=0, B=0, C=(D, 1, 0)),
    case("south rooms near the middle of the building", T=0, B=(M, 1, 0), C=0),
    case("one of the north offices, the farthest one", T=(E, 1, 0), B=0, C=0),
    case("top rooms, first few", T=(N, 1, 0), B=0, C=0),
    case("Down at the end of the hallway, I'd think.", T=0, B=0, C=(E, 1, 0)),
    case("all the rooms", T=1, B=1, C=0),
    case("in the corridor between the entrance and the middle", T=0, B=0, C=(NH, 1, 0)),
    case("deep in the building, bottom side", T=0, B=(D, 1, 0), C=None),
    case("second half of the hallway", T=0, B=0, C=(D, 1, 0)),
    case("The top rooms near the far end of the corridor.", T=(E, 1, 0), B=0, C=0),
    case(
        "it's in a corner office, not sure which side",
        T={0: 1, 2: 0, 3: 0, 5: 1},
        B={0: 1, 2: 0, 3: 0, 5: 1},
        C=0,
    ),
    case("in the rear part of the corridor", T=0, B=0, C=(D, 1, 0)),
    case("toward the back of the building, in a north room", T=(D, 1, 0), B=0, C=0),
    case("right near where the robots start, in the hallway", T=0, B=0, C=(N, 1, 0)),
    case("the bottom rooms on the east side", T=0, B=RIGHT2, C=0),
    case("the west end of the corridor", T=0, B=0, C=(N, 1, 0)),
    case("north-east rooms", T=RIGHT2, B=0, C=0),
    case("somewhere in the south-west", T=0, B={0: 1, 1: 1, 4: 0, 5: 0}, C=None),
    case("the rooms in the center of the building", T=(M, 1, 0), B=(M, 1, 0), C=0),
    case("Try the second half of the bottom rooms.", T=0, B=(D, 1, 0), C=0),
    case("Definitely somewhere on the north side.", T=1, B=0, C=None),
    # ---- chatty -------------------------------------------------------------------------
    case(
        "Hi, so I think I left my laptop in one of the south offices, probably one near the front.",
        T=0,
        B=(N, 1, 0.5),
        C=0,
    ),
    case(
        "From what the logs say, the last ping came from the far end of the corridor.",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case("Honestly, my money's on the top rooms.", T=1, B=0, C=0),
    case("I was in the bottom rooms most of the afternoon, so it's likely there.", T=0, B=1, C=0),
    case(
        "So the delivery guy said he dropped it in the hallway, somewhere in the middle I guess.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case("Not a clue really. Maybe near the entrance?", T=(N, 1, 0), B=(N, 1, 0), C=(N, 1, 0)),
    case(
        "We had a meeting in one of the upper rooms at the back yesterday, could be there.",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case("I think it rolled down the corridor toward the far end.", T=0, B=0, C=(E, 1, 0)),
    case(
        "It's a small drone, it probably flew into one of the rooms on the north side near the "
        "middle.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The cleaners usually leave stuff in the south rooms closest to the entrance.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "My colleague reckons the lower rooms, but I'd go with the upper ones.",
        T=1,
        B=None,
        C=0,
        note="B 0 or 0.5 both fair",
    ),
    case("The sensor went dead somewhere past the midpoint of the hallway.", T=0, B=0, C=(D, 1, 0)),
    case(
        "Okay, so, top rooms. Probably the ones nearest the door we came in.",
        T=(N, 1, 0.5),
        B=0,
        C=0,
    ),
    case(
        "The thing is probably somewhere in the hallway, though it might have ended up in a top "
        "room.",
        T=0.5,
        B=0,
        C=1,
    ),
    case("It's either in the top rooms or the bottom rooms, not the corridor.", T=1, B=1, C=0),
    case(
        "Look, it's not in the corridor, I walked it. Try the south rooms near the back.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "So I've got two guesses: the corridor near the middle or a north room at the end.",
        T=(E, 1, 0),
        B=0,
        C=(M, 1, 0),
    ),
    case(
        "Searching for a lost phone. Best guess: the bottom rooms around the middle.",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "The robots don't need to bother with the corridor, it's in a room for sure.",
        T=1,
        B=1,
        C=0,
    ),
    case(
        "Near the entrance is my first thought, and then maybe the middle of the corridor.",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C={(0, 16): 1, (36, 46): 0.5, (72, 80): 0},
    ),
    # ---- dictated -----------------------------------------------------------------------
    case("check the corridor first then the upper rooms near the end", T=(E, 0.5, 0), B=0, C=1),
    case("its in the bottom rooms i think the ones near the lobby", T=0, B=(N, 1, None), C=0),
    case(
        "search the hallway near the entrance and then the far end of the hallway",
        T=0,
        B=0,
        C={(0, 16): 1, (36, 46): 0, (72, 80): 0.5},
    ),
    case("top rooms no not the top rooms the bottom rooms", T=0, B=1, C=0),
    case("the corridor not the rooms", T=0, B=0, C=1),
    case("start at the back of the corridor and then do the bottom rooms", T=0, B=0.5, C=(D, 1, 0)),
    case("ok um the top rooms near the middle i guess", T=(M, 1, 0), B=0, C=0),
    case("put most weight on the south rooms and a bit on the corridor", T=0, B=1, C=0.5),
    case("it should be somewhere in the lower rooms toward the far end", T=0, B=(E, 1, 0), C=0),
    case(
        "hallway first and after that the north rooms and then the south rooms", T=0.5, B=0.25, C=1
    ),
    # ---- operators ----------------------------------------------------------------------
    case("Unit 2, proceed to the north rooms at the far end.", T=(E, 1, 0), B=0, C=0),
    case("Sweep the corridor from the entrance to the middle.", T=0, B=0, C=(NH, 1, 0)),
    case("Priority one: the bottom rooms. Priority two: the top rooms.", T=0.5, B=1, C=0),
    case(
        "Search the south offices, but leave the last one for later.",
        T=0,
        B={0: 1, 1: 1, 2: 1, 3: 1, 5: 0.5},
        C=0,
    ),
    case("Target area: upper rooms, west half.", T=LEFT3, B=0, C=0),
    case("Robots 1 and 2: bottom rooms. Robot 3: corridor.", T=0, B=1, C=1),
    case("Search zone is the corridor only.", T=0, B=0, C=1),
    case("Negative on the corridor, proceed to the top rooms.", T=1, B=0, C=0),
    case("Start with the top rooms by the entrance, then the corridor.", T=(N, 1, 0), B=0, C=0.5),
    case(
        "Start with the lower rooms by the entrance, and if that fails, the lower rooms at the far "
        "end.",
        T=0,
        B={0: 1, 5: 0.5},
        C=0,
    ),
    case("Give the top rooms and the corridor equal weight.", T=1, B=0, C=1),
    case("Cover the bottom rooms near the midpoint first.", T=None, B=(M, 1, None), C=None),
    # ---- negations ----------------------------------------------------------------------
    case("It's definitely not in any of the bottom offices.", T=1, B=0, C=1),
    case("Not by the far end, that much I know.", T=(E, 0, 1), B=(E, 0, 1), C=(E, 0, 1)),
    case("Anywhere but the hallway, honestly.", T=1, B=1, C=0),
    case("It can't be in the top rooms near the entrance.", T={0: 0, 4: 1, 5: 1}, B=1, C=1),
    case("Not in the hallway. Not in the north rooms either.", T=0, B=1, C=0),
    case("None of the rooms, it's in the corridor.", T=0, B=0, C=1),
    case("Forget the bottom rooms.", T=1, B=0, C=1),
    case("the object isn't anywhere near the entrance", T=(AW, 1, 0), B=(AW, 1, 0), C=(AW, 1, 0)),
    case("no way it's in the corridor", T=1, B=1, C=0),
    case("upper rooms, but not the ones at the end", T=(NE, 1, 0), B=0, C=0),
    case("Everything except the bottom rooms near the far end.", T=1, B={0: 1, 5: 0}, C=1),
    case("not the corridor; rooms only, preferably the top ones", T=1, B=0.5, C=0),
    case("not the first few rooms on the top side, the rest of them", T=(N, 0, 1), B=0, C=0),
    # ---- already searched ---------------------------------------------------------------
    case("We swept the bottom rooms this morning, nothing.", T=1, B=0, C=1),
    case("The hallway has been checked already.", T=1, B=1, C=0),
    case("Checked the top rooms near the entrance, no luck.", T={0: 0, 4: 1, 5: 1}, B=1, C=1),
    case("Both the corridor and the south rooms are cleared.", T=1, B=0, C=0),
    case("Robot 3 already covered the first half of the corridor.", T=1, B=1, C=(NH, 0, 1)),
    case("I've been through all the north offices, it's not there.", T=0, B=1, C=1),
    case("Done with the corridor. Moving on to the rooms.", T=1, B=1, C=0),
    case("Top rooms are clear. Try the bottom rooms, then the corridor.", T=0, B=1, C=0.5),
    case(
        "We already did the far end of the corridor, so now focus on the rooms near it.",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=0,
    ),
    # ---- rankings -----------------------------------------------------------------------
    case("Corridor first, bottom rooms second.", T=0, B=0.5, C=1),
    case("top rooms, and if not there, the corridor", T=1, B=0, C=0.5),
    case(
        "My first guess is the south rooms near the end, second guess the corridor.",
        T=0,
        B=(E, 1, 0),
        C=0.5,
    ),
    case(
        "The likeliest spot is the corridor's middle, then the top rooms.", T=0.5, B=0, C=(M, 1, 0)
    ),
    case(
        "Bottom rooms near the entrance are most likely, then the ones further in.",
        T=0,
        B={0: 1, 4: 0.5, 5: 0.5},
        C=0,
    ),
    case("north rooms, then south rooms, then hallway", T=1, B=0.5, C=0.25),
    case("Likely the hallway; less likely the upper rooms.", T=0.5, B=0, C=1),
    case("I'd prioritise the corridor over the rooms.", T=0.5, B=0.5, C=1),
    case("Go corridor, then top rooms, then bottom rooms.", T=0.5, B=0.25, C=1),
    case(
        "Top rooms most likely, bottom rooms less so, corridor unlikely.",
        T=1,
        B=0.5,
        C=("le", 0.25),
    ),
    case(
        "Best bet is the far end of the hallway; failing that, the rooms near it.",
        T=(E, 0.5, 0),
        B=(E, 0.5, 0),
        C=(E, 1, 0),
    ),
    case("Possibly the corridor. Probably the lower rooms.", T=0, B=1, C=0.5),
    # ---- hedges that narrow a place -----------------------------------------------------
    case("The top rooms, likely near the end.", T=(E, 1, 0.5), B=0, C=0),
    case("In the corridor, perhaps around the middle.", T=0, B=0, C=(M, 1, 0.5)),
    case("somewhere in the south offices, probably the first couple", T=0, B=(N, 1, 0.5), C=0),
    case("Corridor, most likely the far half.", T=0, B=0, C=(D, 1, 0.5)),
    case("Upper rooms - I'd guess the ones nearest the entrance.", T=(N, 1, None), B=0, C=0),
    case("bottom offices, possibly the ones at the far end", T=0, B=(E, 1, 0.5), C=0),
    # ---- conditions ---------------------------------------------------------------------
    case("If it's not in the top rooms, try the corridor.", T=1, B=0, C=0.5),
    case(
        "If the corridor comes up empty, check the bottom rooms near the far end.",
        T=0,
        B=(E, 0.5, 0),
        C=1,
    ),
    case("If nothing turns up in the south rooms, look in the north rooms.", T=0.5, B=1, C=0),
    case("Should it not be in the hallway, it's in one of the top offices.", T=0.5, B=0, C=1),
    case(
        "If you don't find it near the entrance, go deeper into the corridor.",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C={(0, 16): 1, (56, 80): 0.5},
    ),
    # ---- corrections --------------------------------------------------------------------
    case(
        "Bottom rooms near the entrance. Actually, make that near the far end.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case("The corridor. Wait, no, the top rooms.", T=1, B=0, C=0),
    case("north rooms, sorry, south rooms", T=0, B=1, C=0),
    case(
        "It's in the middle of the corridor - correction, the far end of it.",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case("top rooms at the far end; scratch that, the near end", T=(N, 1, 0), B=0, C=0),
    case("south rooms?? no. corridor.", T=0, B=0, C=1),
    # ---- questions ----------------------------------------------------------------------
    case("Could it be in the corridor near the far end?", T=0, B=0, C=(E, 1, 0)),
    case("Did anyone check the south rooms? I bet it's there.", T=0, B=1, C=0),
    case("What about the top rooms in the middle?", T=(M, 1, 0), B=0, C=0),
    case("Is it deep in the hallway or in one of the bottom rooms?", T=0, B=1, C=(D, 1, 0)),
    case(
        "Why not try the rooms near the entrance first?",
        T=(N, 1, None),
        B=(N, 1, None),
        C=None,
    ),
    # ---- typos in ordinary words --------------------------------------------------------
    case("its probabley in the upper rooms", T=1, B=0, C=0),
    case("defintely the corridor near the entrance", T=0, B=0, C=(N, 1, 0)),
    case("I think its in one of teh bottom rooms at the far end", T=0, B=(E, 1, 0), C=0),
    case("somwhere in the middle of the hallway", T=0, B=0, C=(M, 1, 0)),
    case("not in the corridor, alredy checked it", T=1, B=1, C=0),
    case("mabye the south rooms, or the corridor", T=0, B=1, C=1),
    case("The objcet is likely in the top rooms", T=1, B=0, C=0),
    case("we serched the north rooms already", T=0, B=1, C=1),
    case("proably deep in the corridor", T=0, B=0, C=(D, 1, 0)),
    case("Prolly one of the lower offices near the lobby", T=0, B=(N, 1, 0), C=0),
    # ---- mixed case / punctuation -------------------------------------------------------
    case("BOTTOM ROOMS, NEAR END", T=0, B=(N, 1, 0), C=0),
    case("top rooms (the far end ones)", T=(E, 1, 0), B=0, C=0),
    case("Corridor -- middle section -- most likely.", T=0, B=0, C=(M, 1, 0)),
    case("north rooms/near entrance", T=(N, 1, 0), B=0, C=0),
    case("Hallway!!! far end!!!", T=0, B=0, C=(E, 1, 0)),
    case("top rooms: yes. bottom rooms: no. corridor: maybe.", T=1, B=0, C=0.5),
    case("lower rooms ... the ones in the middle", T=0, B=(M, 1, 0), C=0),
    # ---- asides, names, narrative, experiment configs -----------------------------------
    case(
        "Dr. Lin thinks the sensor box is in a south room near the middle, and she's usually "
        "right.",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "Trial 12, condition B: prior is the top rooms beyond the midpoint.", T=(D, 1, 0), B=0, C=0
    ),
    case(
        "According to Priya, it was in the corridor by the entrance at 9am.", T=0, B=0, C=(N, 1, 0)
    ),
    case(
        "Jake left his keys in one of the bottom rooms, probably the last one.",
        T=0,
        B=(E, 1, 0.5),
        C=0,
    ),
    case(
        "For this run (seed 4), use the far end of the corridor as the prior.",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "The lab manager, who is never wrong about these things, says north offices.",
        T=1,
        B=0,
        C=0,
    ),
    case(
        "Security saw someone go into a top room near the entrance around 3pm.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case("Experiment note: target placed in bottom rooms, near half.", T=0, B=(NH, 1, 0), C=0),
    case(
        "Tom says the corridor; Anna says the bottom rooms. I trust Anna more.",
        T=0,
        B=1,
        C=0.5,
    ),
    case(
        "The printer toner, which someone borrowed on Monday, is probably in an upper office "
        "toward the middle.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Ahmed's water bottle - he spends most of his time in the bottom rooms at the back.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "Test 3b (rerun after the crash): prior over the corridor near the entrance.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "The visitors were shown around the north rooms near the middle, so the badge is "
        "probably there.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    # ---- comparatives -------------------------------------------------------------------
    case("The top rooms are more likely than the corridor.", T=1, B=0, C=0.5),
    case("Closer to the entrance than to the middle, in the bottom rooms.", T=0, B=(N, 1, 0), C=0),
    case("The corridor is less likely than the bottom rooms.", T=0, B=1, C=0.5),
    case("South rooms over north rooms, and the corridor not at all.", T=0.5, B=1, C=0),
    case(
        "the far rooms more than the near rooms",
        T={0: 0.5, 4: 1, 5: 1},
        B={0: 0.5, 4: 1, 5: 1},
        C=None,
    ),
    case("The hallway is a better bet than any of the rooms.", T=0.5, B=0.5, C=1),
    # ---- lists --------------------------------------------------------------------------
    case(
        "Possible spots: far end of the corridor, top rooms near the middle.",
        T=(M, 1, 0),
        B=0,
        C=(E, 1, 0),
    ),
    case("It's in one of these: the corridor, a bottom room.", T=0, B=1, C=1),
    case(
        "Candidates (ranked): 1) top rooms at the far end 2) corridor",
        T=(E, 1, 0),
        B=0,
        C=0.5,
    ),
    case("the north rooms, the south rooms, the corridor - no preference", T=1, B=1, C=1),
    case("The hallway's near end, or the top rooms there.", T=(N, 1, 0), B=0, C=(N, 1, 0)),
    case(
        "At the far end, either in the corridor or in a bottom room.",
        T=0,
        B=(E, 1, 0),
        C=(E, 1, 0),
    ),
    case(
        "Places to look: bottom rooms by the entrance, the middle of the hallway.",
        T=0,
        B=(N, 1, 0),
        C=(M, 1, 0),
    ),
    # ---- more ordinary: depths and sides ------------------------------------------------
    case(
        "The box is in a room at the deep end of the hall.",
        T={0: 0, 1: 0, 2: 0, 5: 1},
        B={0: 0, 1: 0, 2: 0, 5: 1},
        C=0,
    ),
    case("the rooms on the south side, near the far end", T=0, B=(E, 1, 0), C=0),
    case("Somewhere in the top rooms, I'd say the front ones.", T=(N, 1, None), B=0, C=0),
    case("bottom rooms on the left half", T=0, B=LEFT3, C=0),
    case("it's in the corridor, about two thirds of the way down", T=0, B=0, C=None),
    case("upper-floor... sorry, upper rooms, middle ones", T=(M, 1, 0), B=0, C=0),
    case("a room off the far end of the corridor", T=(E, 1, 0), B=(E, 1, 0), C=0),
    case("the hallway, not too far from the entrance", T=0, B=0, C=(N, 1, 0)),
    case("furthest south room from the entrance", T=0, B=(E, 1, 0), C=0),
    case("the middle bottom rooms or the middle top rooms", T=(M, 1, 0), B=(M, 1, 0), C=0),
    case("top rooms except the ones by the entrance", T=(N, 0, 1), B=0, C=0),
    case("The rooms along the corridor's far half, south side.", T=0, B=(D, 1, 0), C=0),
    case(
        "Near the start, in one of the lower rooms, or in the corridor.",
        T=0,
        B=(N, 1, 0),
        C=(N, 1, None),
    ),
    case("It's in the hall by the front door.", T=0, B=0, C=(N, 1, 0)),
    case(
        "Check the north rooms at the back and the south rooms at the back.",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=0,
    ),
    case("Deep in the corridor, most likely.", T=0, B=0, C=(D, 1, 0)),
    case("Bottom rooms. The far ones.", T=0, B=(D, 1, 0), C=0),
    case("I'd look in the corridor by the middle rooms.", T=0, B=0, C=(M, 1, 0)),
]

CASES = [c for c in CASES if not (c["T"] is None and c["B"] is None and c["C"] is None)]
