# ruff: noqa
"""Audit 8: 203 new prior texts (held out until commit c0ffba0), expectations written before running.

The case format: ``_cases.py``. Run: ``python benchmarks/bench_prior_audit.py``.
"""

from _cases import AW, CO, D, DE, E, L, M, N, NE, NH, case  # noqa: F401

ENDS_R = {0: 1, 3: 0, 5: 1}  # rooms near the entrance or at the far end
FAR_R = {0: 0, 4: 1, 5: 1}

CASES = [
    # ---- terse / ordinary ---------------------------------------------------------------
    case("Lower offices, please.", T=0, B=1, C=0),
    case("upper rooms by the lobby", T=(N, 1, 0), B=0, C=0),
    case(
        "the last two rooms on the south side",
        T=0,
        B={0: 0, 1: 0, 2: 0, 4: 1, 5: 1},
        C=0,
        note="a count: 'last two' = rooms 4 and 5",
    ),
    case("north side rooms, about midway", T=(M, 1, 0), B=0, C=0),
    case("anywhere along the corridor", T=0, B=0, C=1),
    case(
        "the rooms on the right-hand end",
        T={0: 0, 1: 0, 2: 0, 5: 1},
        B={0: 0, 1: 0, 2: 0, 5: 1},
        C=0,
    ),
    case("the hallway, at its east end", T=0, B=0, C={(70, 80): 1, (0, 40): 0}),
    case("left side of the building, lower rooms", T=0, B={0: 1, 1: 1, 4: 0, 5: 0}, C=0),
    case("the middle room on the top side", T=(M, 1, 0), B=0, C=0),
    case("Close to the entrance.", T=(N, 1, 0), B=(N, 1, 0), C=(N, 1, 0)),
    case(
        "somewhere far from the robots",
        T=(AW, 1, 0),
        B=(AW, 1, 0),
        C=(AW, 1, 0),
        note="the robots are at the entrance",
    ),
    case("the lower rooms at the back", T=0, B=(D, 1, 0), C=0),
    case("hallway, first third", T=0, B=0, C={(0, 16): 1, (40, 80): 0}),
    case("the north rooms closest to the far end", T=(E, 1, 0), B=0, C=0),
    case("Corridor near the middle rooms", T=0, B=0, C=(M, 1, 0)),
    case("in one of the bottom offices, not far from the start", T=0, B=(N, 1, 0), C=0),
    case("The target's in the top row of rooms, far end.", T=(E, 1, 0), B=0, C=0),
    case("rooms off the far half of the corridor", T=(D, 1, 0), B=(D, 1, 0), C=0),
    case("Put the prior on the corridor.", T=0, B=0, C=1),
    case("prior = top rooms", T=1, B=0, C=0),
    case("Target is likely near the far wall in the bottom rooms", T=0, B=(E, 1, 0), C=0),
    case("any room on either side of the hallway", T=1, B=1, C=0),
    case("rooms that open off the corridor near its midpoint", T=(M, 1, 0), B=(M, 1, 0), C=0),
    case("The whole building except the top rooms.", T=0, B=1, C=1),
    case("the north-west rooms", T={0: 1, 1: 1, 4: 0, 5: 0}, B=0, C=0),
    case("south-east corner", T=0, B={0: 0, 2: 0, 5: 1}, C=None),
    case("a corner room on the south side", T=0, B={0: 1, 2: 0, 3: 0, 5: 1}, C=0),
    case(
        "check the dead-end rooms",
        T={0: 0, 1: 0, 2: 1, 3: 1, 4: 1, 5: 1},
        B=1,
        C=0,
        note="the first two top rooms are joined, so not dead ends",
    ),
    case("about halfway along, in the bottom rooms", T=0, B=(M, 1, 0), C=0),
    case("past the halfway mark in the corridor", T=0, B=0, C=(D, 1, 0)),
    case("the left half of the corridor", T=0, B=0, C={(0, 30): 1, (50, 80): 0}),
    case("the right half of the south rooms", T=0, B={0: 0, 1: 0, 4: 1, 5: 1}, C=0),
    case("in the rooms off the hallway, top side, toward the middle", T=(M, 1, 0), B=0, C=0),
    case("Way in the back of the corridor.", T=0, B=0, C=(D, 1, 0)),
    case("bottom rooms, deepest ones", T=0, B={0: 0, 1: 0, 2: 0, 5: 1}, C=0),
    case("upper offices, entrance end", T=(N, 1, 0), B=0, C=0),
    # ---- chatty -------------------------------------------------------------------------
    case(
        "Hey team, so the thing we're looking for today is most likely in one of the rooms on "
        "the north side, probably toward the back.",
        T=(D, 1, 0.5),
        B=0,
        C=0,
    ),
    case(
        "OK so I dropped my badge somewhere in the hallway, I think near where we came in.",
        T=0,
        B=0,
        C=(N, 1, None),
    ),
    case(
        "The robots should concentrate on the south offices; nobody's been in the north ones "
        "for weeks.",
        T=None,
        B=1,
        C=0,
    ),
    case("Honestly I have no idea, maybe the corridor?", T=0, B=0, C=1),
    case(
        "I'd start with the bottom rooms near the entrance and then work your way deeper.",
        T=0,
        B={0: 1, 4: 0.5, 5: 0.5},
        C=0,
    ),
    case("It could be anywhere really, but the top rooms are the best bet.", T=1),
    case(
        "Just a heads up, the janitor says he saw it in the corridor, roughly in the middle.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case(
        "Okay robots, listen up: the package is in a north room near the start of the hallway.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "We think the sample got moved to one of the back rooms on the bottom side.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case("my guess would be the corridor, somewhere toward the far end", T=0, B=0, C=(E, 1, 0)),
    case("It's in a room. Not sure which one, but definitely on the top side.", T=1, B=0, C=0),
    case(
        "Yeah so basically it's gotta be in the hallway somewhere near the back.",
        T=0,
        B=0,
        C=(D, 1, 0),
    ),
    case("I reckon it's in a lower room close to the front door.", T=0, B=(N, 1, 0), C=0),
    case("No idea where, but not the rooms up top.", T=0, B=1, C=1),
    case(
        "It fell out of my bag while I walked down the corridor, so it's somewhere in the "
        "corridor.",
        T=0,
        B=0,
        C=1,
    ),
    case(
        "The cat likes to hide in the rooms on the south side, especially the far ones.",
        T=0,
        B=(D, 1, 0.5),
        C=0,
    ),
    case("Probably one of the top offices. Could also be the hallway though.", T=1, B=0, C=0.5),
    case(
        "It's either near the entrance or at the far end, I can't remember which.",
        T=ENDS_R,
        B=ENDS_R,
        C={(0, 16): 1, (36, 46): 0, (72, 80): 1},
    ),
    case("I'm fairly confident it's down at the far end of the hallway.", T=0, B=0, C=(E, 1, 0)),
    case(
        "So the guy at reception said it's in one of the offices below the corridor.", T=0, B=1, C=0
    ),
    case(
        "Might be worth looking in the top rooms, maybe the middle ones?", T=(M, 1, 0.5), B=0, C=0
    ),
    # ---- dictated (no punctuation, run-on) ----------------------------------------------
    case("look in the bottom rooms near the end first then the top rooms", T=0.5, B=(E, 1, 0), C=0),
    case("its probably in the hallway near the middle somewhere", T=0, B=0, C=(M, 1, 0)),
    case(
        "check the rooms on the south side of the corridor then the north side", T=0.5, B=1, C=None
    ),
    case("um it's uh in the corridor i think the far end yeah", T=0, B=0, C=(E, 1, None)),
    case("bottom rooms but not the first two", T=0, B={0: 0, 1: 0, 3: 1, 4: 1, 5: 1}, C=0),
    case(
        "go to the top rooms near the middle and the bottom rooms near the middle",
        T=(M, 1, 0),
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "near the entrance either in the corridor or in the rooms",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=(N, 1, 0),
    ),
    case(
        "the robot should search the hallway first and if its not there the north offices",
        T=0.5,
        B=0,
        C=1,
    ),
    case("not in the rooms its in the corridor somewhere deep", T=0, B=0, C=(D, 1, 0)),
    case("top rooms far end or maybe bottom rooms far end", T=(E, 1, 0), B=(E, 0.5, 0), C=0),
    case("ok the object is in the lower rooms near the lobby thanks", T=0, B=(N, 1, 0), C=0),
    case(
        "search the upper rooms then if nothing the lower rooms then the hall", T=1, B=0.5, C=0.25
    ),
    # ---- operators ----------------------------------------------------------------------
    case("Team, sweep the bottom rooms. Skip the corridor.", T=0, B=1, C=0),
    case(
        "Search pattern: corridor first, then the south rooms, then the north rooms.",
        T=0.25,
        B=0.5,
        C=1,
    ),
    case("Prioritize the far end of the corridor.", T=0, B=0, C=(E, 1, 0)),
    case("Do not enter the top rooms.", T=0, B=1, C=1),
    case("Focus your search on the lower rooms near the midpoint.", T=0, B=(M, 1, 0), C=0),
    case(
        "Clear the corridor, then the rooms at the far end.",
        T={0: 0, 5: 0.5},
        B={0: 0, 5: 0.5},
        C=1,
    ),
    case(
        "Priority: the top rooms nearest the lobby. Secondary: the rest of the top rooms.",
        T={0: 1, 4: 0.5, 5: 0.5},
        B=0,
        C=0,
    ),
    case("Stay in the corridor.", T=0, B=0, C=1),
    case(
        "Don't waste time near the entrance; it's deep in the building.",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=(D, 1, 0),
    ),
    case("Hold off on the north rooms until the south rooms are done.", T=0.5, B=1, C=0),
    case("Check every bottom room, starting with the last one.", T=0, B={5: 1}, C=0),
    case("All units: target is in the hallway, far end. Go.", T=0, B=0, C=(E, 1, 0)),
    case("Robots, stay out of the south rooms and search the north ones.", T=1, B=0, C=0),
    case("Send everyone to the bottom rooms past the midpoint.", T=0, B=(D, 1, 0), C=0),
    # ---- negations ----------------------------------------------------------------------
    case("The object is not in any of the top rooms.", T=0, B=1, C=1),
    case("Nothing near the entrance, I'm sure of it.", T=(N, 0, 1), B=(N, 0, 1), C=(N, 0, 1)),
    case("It's not in the corridor and not in the south rooms.", T=1, B=0, C=0),
    case("rooms only, no corridor", T=1, B=1, C=0),
    case("anywhere but the far end of the hallway", T=1, B=1, C=(E, 0, 1)),
    case("The north offices can be excluded.", T=0, B=1, C=1),
    case("Rule out the corridor.", T=1, B=1, C=0),
    case("not the bottom rooms near the entrance", T=1, B={0: 0, 4: 1, 5: 1}, C=1),
    case("I don't think it's in the hallway.", T=1, B=1, C=0),
    case("No chance it's in the top rooms; try the bottom ones.", T=0, B=1, C=0),
    case("It's not deep in the corridor", T=None, B=None, C=(D, 0, 1)),
    case("bottom rooms, excluding the ones at the far end", T=0, B=(NE, 1, 0), C=0),
    case("The south rooms are out.", T=1, B=0, C=1),
    case("not the corridor, not the north rooms", T=0, B=1, C=0),
    # ---- already searched ---------------------------------------------------------------
    case("Robots already swept the corridor twice.", T=1, B=1, C=0),
    case("We've checked all the north rooms.", T=0, B=1, C=1),
    case(
        "The first three bottom rooms have been cleared.",
        T=1,
        B={0: 0, 1: 0, 2: 0, 4: 1, 5: 1},
        C=1,
    ),
    case("Corridor's been searched end to end, and the top rooms too.", T=0, B=1, C=0),
    case("Already looked near the entrance, found nothing.", T=(N, 0, 1), B=(N, 0, 1), C=(N, 0, 1)),
    case("Sam did the south offices this morning. Nothing there.", T=1, B=0, C=1),
    case("The bottom rooms are done; the top rooms are still open.", T=1, B=0, C=None),
    case("Cleared: hallway. Not cleared: any of the rooms.", T=1, B=1, C=0),
    case("I went through the rooms at the far end already", T=(E, 0, 1), B=(E, 0, 1), C=1),
    case(
        "Quick update: top rooms are clear. Bottom rooms still to do. The corridor we haven't "
        "touched either.",
        T=0,
        B=1,
        C=1,
    ),
    # ---- rankings -----------------------------------------------------------------------
    case("Top rooms, then corridor, then bottom rooms.", T=1, B=0.25, C=0.5),
    case("Most likely the south rooms; second most likely the hallway.", T=0, B=1, C=0.5),
    case(
        "The hallway first. If nothing, the top rooms near the entrance.", T=(N, 0.5, 0), B=0, C=1
    ),
    case("bottom rooms > corridor > top rooms", T=0.25, B=1, C=0.5),
    case(
        "Best guess: north offices at the far end. Fallback: the corridor.", T=(E, 1, 0), B=0, C=0.5
    ),
    case("Try the corridor before the rooms.", T=0.5, B=0.5, C=1),
    case(
        "The middle of the corridor is likelier than either end.",
        T=0,
        B=0,
        C={(36, 46): 1, (0, 10): 0.5, (72, 80): 0.5},
    ),
    case(
        "Check the top rooms, and if that fails, the bottom rooms, and only then the corridor.",
        T=1,
        B=0.5,
        C=0.25,
    ),
    case(
        "the far rooms on the south side are my first pick, the near ones on the same side my "
        "second",
        T=0,
        B={0: 0.5, 4: 1, 5: 1},
        C=0,
    ),
    case("Probably the corridor. Possibly a north room.", T=0.5, B=0, C=1),
    case("lower rooms are more likely than the hallway", T=0, B=1, C=0.5),
    case("the corridor is a distant second to the top rooms", T=1, B=0, C=0.5),
    case("Go for the bottom rooms first and leave the top rooms for last.", T=0.5, B=1, C=0),
    case("Rank: 1 south rooms, 2 corridor, 3 north rooms", T=0.25, B=1, C=0.5),
    case(
        "Most likely place is the hallway near the entrance, next most likely the hallway's "
        "far end.",
        T=0,
        B=0,
        C={(0, 16): 1, (36, 46): 0, (72, 80): 0.5},
    ),
    case(
        "First the rooms near the start, then the corridor, then the far rooms.",
        T={0: 1, 5: 0.25},
        B={0: 1, 5: 0.25},
        C=0.5,
    ),
    case("In order of likelihood: top rooms, corridor.", T=1, B=0, C=0.5),
    case("Top choice is the bottom rooms; the top rooms are a long shot.", T=0.5, B=1, C=0),
    case(
        "Either the hallway or a south office, but I'd lean toward the south office.",
        T=0,
        B=1,
        C=0.5,
    ),
    # ---- hedges that narrow a place -----------------------------------------------------
    case("In the corridor, likely toward the entrance.", T=0, B=0, C=(N, 1, 0.5)),
    case("somewhere in the north rooms, most likely the middle ones", T=(M, 1, 0.5), B=0, C=0),
    case("the bottom rooms, perhaps the ones near the end", T=0, B=(E, 1, 0.5), C=0),
    case("the hallway, probably past the halfway point", T=0, B=0, C=(D, 1, 0.5)),
    case("Top rooms, especially those close to the entrance.", T=(N, 1, 0.5), B=0, C=0),
    case("One of the south offices - my hunch is the ones at the back.", T=0, B=(D, 1, 0.5), C=0),
    # ---- conditions ---------------------------------------------------------------------
    case("If it's not in the hallway, look in the south rooms.", T=0, B=0.5, C=1),
    case("If the bottom rooms are clear, move to the top rooms.", T=0.5, B=1, C=0),
    case(
        "In case the top rooms turn up nothing, try the corridor near the far end.",
        T=1,
        B=0,
        C=(E, 0.5, 0),
    ),
    case("If you can't find it in the corridor, it's in a bottom room for sure.", T=0, B=0.5, C=1),
    case("If the near rooms are empty, go deeper.", T={0: 1, 5: 0.5}, B={0: 1, 5: 0.5}, C=None),
    case(
        "Should nothing turn up in the north offices, the south offices are next.", T=1, B=0.5, C=0
    ),
    case("if the corridor is empty check the top rooms near the far end", T=(E, 0.5, 0), B=0, C=1),
    # ---- corrections --------------------------------------------------------------------
    case("Top rooms. No wait, the bottom rooms.", T=0, B=1, C=0),
    case("It's in the corridor near the start, or rather near the middle.", T=0, B=0, C=(M, 1, 0)),
    case(
        "the south rooms... actually scratch that, the north rooms near the end",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case("Far end of the hallway. Sorry, I mean the near end.", T=0, B=0, C=(N, 1, 0)),
    case("Bottom rooms at the back. Sorry, top rooms at the back.", T=(D, 1, 0), B=0, C=0),
    case("the corridor, no, I mean the rooms below it", T=0, B=1, C=0),
    # ---- questions ----------------------------------------------------------------------
    case("Have you tried the rooms at the far end?", T=(E, 1, 0), B=(E, 1, 0), C=0),
    case("Maybe check the corridor's middle section?", T=0, B=0, C=(M, 1, 0)),
    case(
        "Top rooms? Bottom rooms? I'd go with bottom.",
        T=("le", 0.5),
        B=1,
        C=0,
        note="T was None before the run (0 or 0.5 both fair); tightened after the run to "
        "'at most 0.5' because the reading gave T=1, equal to B, which no reading allows",
    ),
    case("Where is it? Most likely the south offices near the lobby.", T=0, B=(N, 1, 0), C=0),
    case("Is it in the hallway? Yes, deep in the hallway.", T=0, B=0, C=(D, 1, 0)),
    case("Could you look in the north rooms near the entrance first?", T=(N, 1, 0), B=0, C=0),
    # ---- typos in ordinary words --------------------------------------------------------
    case("it's propably in the south rooms", T=0, B=1, C=0),
    case("the box is definitly deep in the corridor", T=0, B=0, C=(D, 1, 0)),
    case("I beleive it's near the entrance, in a top room", T=(N, 1, 0), B=0, C=0),
    case("check the bottom rooms frist", T=0, B=1, C=0),
    case("Its somewhere in teh corridor", T=0, B=0, C=1),
    case("probablly the north offices, maybe the hallway", T=1, B=0, C=0.5),
    case("the upper rooms are most likley", T=1, B=0, C=0),
    case("we alredy searched the corridor", T=1, B=1, C=0),
    case("Sould be in the lower rooms near the middle", T=0, B=(M, 1, 0), C=0),
    case("absolutly not in the hallway", T=1, B=1, C=0),
    case(
        "the tool kit is probaly in one of the rooms at the far end", T=(E, 1, 0), B=(E, 1, 0), C=0
    ),
    case(
        "I'm guesing the hallway near the entrence",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="'entrence' is a place-word typo: rejection is acceptable-ish but counted C",
    ),
    # ---- mixed case / punctuation -------------------------------------------------------
    case("CORRIDOR. FAR END. NOW.", T=0, B=0, C=(E, 1, 0)),
    case("Bottom Rooms (Near Entrance)", T=0, B=(N, 1, 0), C=0),
    case("top rooms / back end", T=(E, 1, 0), B=0, C=0),
    case("south offices -- the back half", T=0, B=(D, 1, 0), C=0),
    case("hallway: middle-ish", T=0, B=0, C=(M, 1, 0)),
    case("north rooms; not the corridor; not the south rooms", T=1, B=0, C=0),
    case("Bottom rooms!! Definitely bottom rooms.", T=0, B=1, C=0),
    case("-> far end of corridor", T=0, B=0, C=(E, 1, 0)),
    case("Top rooms (probably), corridor (maybe)", T=1, B=0, C=0.5),
    case("corridor... just the corridor", T=0, B=0, C=1),
    case("NoRtH rOoMs, near THE entrance", T=(N, 1, 0), B=0, C=0),
    case("bottom rooms,the far end", T=0, B=(E, 1, 0), C=0),
    # ---- asides, names, narrative, experiment configs -----------------------------------
    case(
        "Per Dr. Okafor's notes, the sample was stored in a south office toward the back.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case("Scenario 7: target in the far half of the hallway.", T=0, B=0, C=(D, 1, 0)),
    case(
        "Maria from admin thinks it's in one of the north rooms by the entrance.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "This is for the night-shift test: the prior is the middle stretch of the corridor.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case(
        "The intern who set up the room mentioned the bottom rooms, the deep ones.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "Fire drill earlier, so stuff got moved. I'd guess the corridor near the far end now.",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case("Run config: prior text = 'top rooms near the entrance'", T=(N, 1, 0), B=0, C=0),
    case(
        "Our hypothesis for this trial is that the object lies in the bottom rooms beyond the "
        "middle.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case("Kevin's backpack. He was in the north offices all day, far end.", T=(E, 1, 0), B=0, C=0),
    case(
        "The fire extinguisher that's missing is usually kept in the hallway near the entrance.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "Blue tote bag, last seen in the south rooms around midday.",
        T=0,
        B=1,
        C=0,
        note="'midday' is a time, not the middle",
    ),
    case("For the baseline, use a prior over the whole corridor.", T=0, B=0, C=1),
    case("It's the pilot study, so keep it simple: top rooms.", T=1, B=0, C=0),
    case(
        "Morning all. The calibration target went missing overnight. Security footage shows "
        "someone carrying it into one of the bottom rooms near the far end. Please start there.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "We lost the tag sometime yesterday. It's not in the corridor, we walked it twice. "
        "Most likely it ended up in a top room.",
        T=1,
        B=0,
        C=0,
    ),
    case(
        "Objective: locate the orange cone. Prior: bottom rooms, far half. Notes: none.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "Dana says the spare battery is in a top room; she isn't sure which, but not the last one.",
        T=(NE, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The loud beeping is coming from somewhere deep in the corridor, maybe one of the rooms "
        "on the north side.",
        T=None,
        B=0,
        C=None,
        note="ambiguous ranking: judge only B=0",
    ),
    # ---- comparatives -------------------------------------------------------------------
    case("The bottom rooms seem more promising than the corridor.", T=0, B=1, C=0.5),
    case("It's less likely to be in the hallway than in the north rooms.", T=1, B=0, C=0.5),
    case(
        "The far rooms are a safer bet than the near ones.",
        T={0: 0.5, 4: 1, 5: 1},
        B={0: 0.5, 4: 1, 5: 1},
        C=None,
    ),
    case("Closer to the far end than to the entrance, in the corridor.", T=0, B=0, C=(D, 1, 0)),
    case(
        "The top rooms are likelier than the bottom ones, and the corridor is the least likely.",
        T=1,
        B=0.5,
        C=0.25,
    ),
    # ---- lists --------------------------------------------------------------------------
    case("Candidates: the corridor, the top rooms.", T=1, B=0, C=1),
    case(
        "possible locations: bottom rooms near the middle, top rooms near the far end",
        T=(E, 1, 0),
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "the top rooms and the bottom rooms, but only near the entrance",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=0,
    ),
    case("corridor, top rooms, bottom rooms - all equally likely", T=1, B=1, C=1),
    case(
        "Look in: (1) the hallway's far end, (2) the rooms next to it.",
        T=(E, 0.5, 0),
        B=(E, 0.5, 0),
        C=(E, 1, 0),
    ),
]

CASES = [c for c in CASES if not (c["T"] is None and c["B"] is None and c["C"] is None)]
