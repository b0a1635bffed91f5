# ruff: noqa
"""Audit 6: 185 prior texts (read while the rules were written), expectations written before running.

The case format: ``_cases.py``. Run: ``python benchmarks/bench_prior_audit.py``.
"""

from _cases import AW, CO, D, DE, E, L, M, N, NE, NH, case  # noqa: F401

CASES = [
    # ---- terse / ordinary -------------------------------------------------------------
    case("top rooms pls", T=1, B=0, C=0),
    case("SOUTH OFFICES", T=0, B=1, C=0),
    case("corridor, far end", T=0, B=0, C=(E, 1, 0)),
    case("deep end of the hallway", T=0, B=0, C=(E, 1, 0)),
    case("lower offices near the lobby", T=0, B=(N, 1, 0), C=0),
    case("north side, deep", T=(D, 1, 0), B=0),
    case("Rooms on the bottom, toward the back.", T=0, B=(D, 1, 0), C=0),
    case("just the hallway", T=0, B=0, C=1),
    case("Somewhere in the upper rooms I think", T=1, B=0, C=0),
    case("bottom row of rooms, far end", T=0, B=(E, 1, 0), C=0),
    case("one of the rooms at the very end", T=(E, 1, 0), B=(E, 1, 0), C=0),
    case("the rooms closest to the entrance", T=(N, 1, 0), B=(N, 1, 0), C=0),
    case("first couple of rooms on the north side", T=(N, 1, 0), B=0, C=0),
    case("last few offices on the south side", T=0, B=(L, 1, 0), C=0),
    case("middle of the corridor, roughly", T=0, B=0, C=(M, 1, 0)),
    case("halfway along the bottom rooms", T=0, B=(M, 1, 0), C=0),
    case("in the passage", T=0, B=0, C=1),
    case("in one of the chambers on the lower side", T=0, B=1, C=0),
    case("It's deep. Bottom side.", T=0, B=(D, 1, 0), C=0),
    case("the hallway, somewhere past the middle", T=0, B=0, C=(D, 1, 0)),
    case("the second half of the corridor", T=0, B=0, C=(D, 1, 0)),
    case("in the front rooms", T=(N, 1, 0), B=(N, 1, 0), C=0),
    case("by the entrance, in the corridor", T=0, B=0, C=(N, 1, 0)),
    case("in the rooms halfway down on the south side", T=0, B=(M, 1, 0), C=0),
    case("rooms off the middle of the corridor", T=(M, 1, 0), B=(M, 1, 0), C=0),
    case("past the halfway point, in the south offices", T=0, B=(D, 1, 0), C=0),
    case("before the middle of the hallway", T=0, B=0, C=(NH, 1, 0)),
    case("within the first third of the corridor", T=0, B=0, C=(N, 1, 0)),
    case("at the very back of the building, on the north side", T=(E, 1, 0), B=0),
    case("Nowhere near the start - the far half of the top rooms.", T=(D, 1, 0), B=0, C=0),
    case("Between the entrance and the middle, top side", T=(NH, 1, 0), B=0),
    case("right at the far end, bottom rooms", T=0, B=(E, 1, 0), C=0),
    case("the very last room on the top", T=(E, 1, 0), B=0, C=0),
    case("the room closest to the entrance on the bottom side", T=0, B=(N, 1, 0), C=0),
    case("somewhere between the middle of the corridor and its far end", T=0, B=0, C=(D, 1, 0)),
    case("in the hallway, but nowhere near the far end", T=0, B=0, C=(NE, 1, 0)),
    case("A robot saw it in a room below the hallway, toward the entrance", T=0, B=(N, 1, 0), C=0),
    case("the rooms at the end of the corridor, north or south", T=(E, 1, 0), B=(E, 1, 0), C=0),
    case("Check the middle rooms on both sides", T=(M, 1, 0), B=(M, 1, 0), C=0),
    case("the last two rooms on the north side", T=(D, 1, 0), B=0, C=0),
    case("top rooms, but only the ones near the end", T=(E, 1, 0), B=0, C=0),
    case("deep in the top rooms or deep in the bottom rooms", T=(D, 1, 0), B=(D, 1, 0), C=0),
    case(
        "the object isn't in the rooms, it's in the hallway somewhere near the middle",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case("any of the rooms on either side of the corridor, deep", T=(D, 1, 0), B=(D, 1, 0), C=0),
    case("top and bottom rooms near the far end", T=(E, 1, 0), B=(E, 1, 0), C=0),
    case("North rooms; far end; definitely", T=(E, 1, 0), B=0, C=0),
    case("deep in the corridor -- NOT the rooms", T=0, B=0, C=(D, 1, 0)),
    case("BOTTOM ROOMS!!! far end!!!", T=0, B=(E, 1, 0), C=0),
    # ---- region types, compass, hands -----------------------------------------------
    case("it's in one of the dead-end rooms", T=(DE, 1, 0), B=1, C=0),
    case("one of the corner rooms", T=(CO, 1, 0), B=(CO, 1, 0), C=0),
    case("the bottom right corner", T=0, B=(E, 1, 0), C=0),
    case(
        "top-left corner room",
        T={0: 1, 2: 0, 3: 0, 4: 0, 5: 0},
        B=0,
        C=0,
        note="expectation corrected after the run: first written as the near profile (rooms 0-1 hot); a corner is one room",
    ),
    case(
        "north-west corner",
        T={0: 1, 2: 0, 3: 0, 4: 0, 5: 0},
        B=0,
        note="expectation corrected after the run: first written as the near profile (rooms 0-1 hot); a corner is one room",
    ),
    case("east end of the hallway", T=0, B=0, C=(E, 1, 0)),
    case("the western end of the corridor", T=0, B=0, C=(N, 1, 0)),
    case("rooms on the east side", T=(D, 1, 0), B=(D, 1, 0), C=0),
    case("the left half of the bottom rooms", T=0, B=(NH, 1, 0), C=0),
    case("the rooms on your right as you walk down the corridor from the entrance", T=0, B=1, C=0),
    case("upper right", T=(D, 1, 0), B=0),
    # ---- negations ------------------------------------------------------------------
    case("not the corridor", T=1, B=1, C=0),
    case("Not the corridor, we checked it already.", T=1, B=1, C=0),
    case("It's not in the hallway - Dave walked it twice this morning.", T=1, B=1, C=0),
    case("we've already been through the top rooms, so bottom ones", T=0, B=1, C=0),
    case("The top rooms are clear. Try the bottom rooms.", T=0, B=1, C=0),
    case(
        "no need to look in the corridor; it's in one of the rooms on the south side", T=0, B=1, C=0
    ),
    case("definitely not in the upper offices", T=0, B=1, C=1),
    case("Anywhere but the hallway!", T=1, B=1, C=0),
    case("Not near the entrance.", T=(AW, 1, 0), B=(AW, 1, 0), C=(AW, 1, 0)),
    case("not in the top rooms and not in the corridor", T=0, B=1, C=0),
    case("neither the corridor nor the south rooms", T=1, B=0, C=0),
    case(
        "It can't be at the far end, the door there is locked.",
        T=(NE, 1, 0),
        B=(NE, 1, 0),
        C=(NE, 1, 0),
    ),
    case("bottom rooms, except the ones near the entrance", T=0, B=(AW, 1, 0), C=0),
    case("the upper rooms, though not the one at the very end", T=(NE, 1, 0), B=0, C=0),
    case(
        "Top rooms or bottom rooms, but definitely not anywhere near the entrance",
        T=(AW, 1, 0),
        B=(AW, 1, 0),
        C=0,
    ),
    case("everywhere except the rooms at the far end", T=(NE, 1, 0), B=(NE, 1, 0), C=1),
    case("stay out of the bottom rooms, the thing's in the corridor somewhere", T=0, B=0, C=1),
    case("Not the top rooms. Not the corridor. Bottom rooms it is.", T=0, B=1, C=0),
    case("Guys the keys are NOT in the corridor!! check rooms", T=1, B=1, C=0),
    case(
        "The bottom rooms are locked, so it must be in a top room or the corridor.", T=1, B=0, C=1
    ),
    case("unlikely to be in the bottom rooms, so top rooms or corridor", T=1, B=0, C=1),
    case("Ignore the hallway; it's one of the rooms, more likely a top one.", T=1, B=0.5, C=0),
    case("Skip the corridor. Check the top rooms, then the bottom rooms.", T=1, B=0.5, C=0),
    case("NOT in any of the bottom rooms. probably top rooms, possibly corridor.", T=1, B=0, C=0.5),
    case(
        "The corridor was swept by two robots already. Nothing there. So it must be in a "
        "room, probably on the south side.",
        T=0.5,
        B=1,
        C=0,
    ),
    case(
        "OK here's what I know: it's not in the top rooms (Lee checked). It's not in the "
        "corridor either. So bottom rooms.",
        T=0,
        B=1,
        C=0,
    ),
    case(
        "There's a spill in the corridor so the robots shouldn't go there; the item is in "
        "the top rooms anyway.",
        T=1,
        B=0,
        C=0,
    ),
    # ---- rankings -------------------------------------------------------------------
    case("South rooms first and after that the north rooms", T=0.5, B=1, C=0),
    case("probably the corridor, maybe the top rooms", T=0.5, B=0, C=1),
    case("Top rooms > bottom rooms > corridor", T=1, B=0.5, C=0.25),
    case(
        "I'd start with the far end of the corridor and then do the bottom rooms",
        T=0,
        B=0.5,
        C=(E, 1, 0),
    ),
    case("most likely a bottom room; failing that, the corridor", T=0, B=1, C=0.5),
    case("It's likelier in the top rooms than in the bottom rooms.", T=1, B=0.5, C=0),
    case("corridor's a long shot, check the south offices", T=0, B=1, C=0.5),
    case("Hmm, bottom rooms? or maybe the corridor near the end", T=0, B=1, C=(E, 0.5, 0)),
    case(
        "Honestly could be anywhere in the top rooms, less likely the bottom ones", T=1, B=0.5, C=0
    ),
    case(
        "1) far end of corridor 2) bottom rooms near the far end 3) top rooms",
        T=0.25,
        B=(E, 0.5, 0),
        C=(E, 1, 0),
    ),
    case("first the bottom rooms, second the corridor, third the top rooms", T=0.25, B=1, C=0.5),
    case("My bet: lower rooms. Backup: the hall.", T=0, B=1, C=0.5),
    case("Priority: deep bottom rooms. Then the deep top rooms.", T=(D, 0.5, 0), B=(D, 1, 0), C=0),
    case("Look in the top rooms last.", T=0.5, B=1, C=1),
    case("the corridor is the least likely spot", T=1, B=1, C=0.5),
    case(
        "bottom rooms are more likely than the corridor, and the top rooms are out of the question",
        T=0,
        B=1,
        C=0.5,
    ),
    case("top rooms, corridor, bottom rooms -- in that order", T=1, B=0.25, C=0.5),
    case("I'd go corridor -> north rooms -> south rooms", T=0.5, B=0.25, C=1),
    case("bottom rooms, top rooms as a fallback", T=0.5, B=1, C=0),
    case("corridor first bottom rooms second top rooms never", T=0, B=0.5, C=1),
    case("Why not check the upper offices first and then the hallway?", T=1, B=0, C=0.5),
    case(
        "Top rooms (the ones nearest the lobby) are my first guess; otherwise the corridor.",
        T=(N, 1, 0),
        B=0,
        C=0.5,
    ),
    case(
        "Probably one of the bottom rooms. Could also be in the corridor, near the end.",
        T=0,
        B=1,
        C=(E, 0.5, 0),
    ),
    case(
        "Our intern (Tom) thinks it's in the top rooms, but I'd bet on the bottom rooms.",
        T=0.5,
        B=1,
        C=0,
    ),
    case(
        "there's a small chance it's in the corridor but it's mostly likely in the bottom rooms",
        T=0,
        B=1,
        C=0.5,
    ),
    case("probably deep in the south offices, possibly the corridor", T=0, B=(D, 1, 0), C=0.5),
    case(
        "try the top rooms near the entrance first then the ones deeper in",
        T={0: 1, 1: 1, 4: 0.5, 5: 0.5},
        B=0,
        C=0,
    ),
    case(
        "Please search the bottom rooms. Start with the ones closest to the entrance.",
        T=0,
        B=(N, 1, 0.5),
        C=0,
    ),
    case("look in the top rooms, especially the ones in the middle", T=(M, 1, 0.5), B=0, C=0),
    case("lower offices, mainly toward the back", T=0, B=(D, 1, 0.5), C=0),
    case(
        "Dr. Chen's sample case - definitely in the bottom rooms, most likely at the back.",
        T=0,
        B=(D, 1, 0.5),
        C=0,
    ),
    case(
        "Morning! We lost a small drone battery yesterday. Jamie swears it's in one of the "
        "upper offices. I'd check the far ones first.",
        T=(D, 1, 0.5),
        B=0,
        C=0,
    ),
    case(
        "Hi team! Sarah left her laptop bag in one of the bottom rooms, probably near the far "
        "end. Thanks!",
        T=0,
        B=(E, 1, 0.5),
        C=0,
    ),
    case("the corridor or the top rooms, both equally likely", T=1, B=0, C=1),
    case("north rooms or the hallway, can't remember which", T=1, B=0, C=1),
    case("the thing is in the corridor or in a south room, 50/50", T=0, B=1, C=1),
    case(
        "either the far bottom rooms or the far top rooms, no preference",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=0,
    ),
    # ---- conditions -----------------------------------------------------------------
    case("if it isn't in the north rooms then check the deep south rooms", T=1, B=(D, 0.5, 0), C=0),
    case("Check the bottom rooms. If nothing turns up, go down the corridor.", T=0, B=1, C=0.5),
    case("top rooms, or if not there the corridor", T=1, B=0, C=0.5),
    case(
        "if you don't find it in the corridor, the rooms at the far end",
        T=(E, 0.5, 0),
        B=(E, 0.5, 0),
        C=1,
    ),
    case(
        "Should it not be in the bottom rooms, try the top ones near the entrance.",
        T=(N, 0.5, 0),
        B=1,
        C=0,
    ),
    case("in case it's not in the hallway, look in the south offices", T=0, B=0.5, C=1),
    case("If the top rooms are empty then it's probably in the corridor", T=1, B=0, C=0.5),
    case(
        "Try the corridor; if no luck, the upper rooms, and if still nothing, the lower rooms.",
        T=0.5,
        B=0.25,
        C=1,
    ),
    case("its probably in the bottom rooms but if not check the corridor", T=0, B=1, C=0.5),
    case(
        "if it's not by the entrance, it's deep in the corridor",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C={(0, 16): 1, (56, 80): 0.5},
    ),
    case(
        "if the bottom rooms turn up nothing, check the corridor's far end", T=0, B=1, C=(E, 0.5, 0)
    ),
    case(
        "If you can't find it in the hallway, it's in one of the last top rooms.",
        T=(L, 0.5, 0),
        B=0,
        C=1,
    ),
    case(
        "If it's not in the lower offices, maybe the far end of the hall?", T=0, B=1, C=(E, 0.5, 0)
    ),
    # ---- corrections ----------------------------------------------------------------
    case("Top rooms. No wait, bottom rooms.", T=0, B=1, C=0),
    case(
        "It's in the corridor -- actually scratch that, it's in a north room near the end.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case("bottom rooms near the entrance, sorry I mean near the far end", T=0, B=(E, 1, 0), C=0),
    case("The top rooms, or rather the bottom rooms", T=0, B=1, C=0),
    case("bottom rooms -- correction: top rooms", T=1, B=0, C=0),
    case(
        "it's in the corridor. no, wait, it's in the room at the far end of the corridor on "
        "the north side.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case("Is it in the top rooms? No. Bottom rooms then.", T=0, B=1, C=0),
    # ---- narrative / asides / names -------------------------------------------------
    case("Quick one: the toolbox is somewhere in the corridor, deep in.", T=0, B=0, C=(D, 1, 0)),
    case(
        "Per facilities, the spare battery pack was stored in a south-side office. Not sure "
        "which one.",
        T=0,
        B=1,
        C=0,
    ),
    case("ok so the package is in the hallway at the far end i think", T=0, B=0, C=(E, 1, 0)),
    case(
        "um it should be in one of the lower rooms uh deep in the building", T=0, B=(D, 1, 0), C=0
    ),
    case(
        "the fire extinguisher was moved to the corridor near where the robots start",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "Lost: a blue thermos. Last seen: top rooms, near the end of the corridor.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Maria's phone -- she was in the south offices all morning, near the entrance end.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "Facilities says the cleaning cart is parked deep in the hallway. The item might be "
        "next to it.",
        C=(D, 1, 0),
    ),
    case("The corridor, I was wrong earlier about the top rooms.", T=0, B=0, C=1),
    case(
        "Look along the corridor, near the middle, and in the rooms right off it",
        T=(M, 1, 0),
        B=(M, 1, 0),
        C=(M, 1, 0),
    ),
    case(
        "Hey, the battery charger went missing after the demo. Pretty much certain it's in a "
        "north office, probably one of the ones far from the entrance.",
        T=(AW, 1, 0.5),
        B=0,
        C=0,
    ),
    case("Update from Ravi: the corridor is clear and so are the top rooms.", T=0, B=1, C=0),
    case(
        "We think the cat got into one of the bottom rooms. She likes the quiet ones at the "
        "far end.",
        T=0,
        B=(E, 1, None),
        C=0,
    ),
    case(
        "the sensor kit should be in the hallway, unless someone moved it into a top room",
        T=0.5,
        B=0,
        C=1,
    ),
    case(
        "Context: we ran a demo in the south rooms yesterday. The tablet is probably still there.",
        T=0,
        B=1,
        C=0,
    ),
    case(
        "Look, it's either deep in the corridor or in one of the top rooms by the entrance.",
        T=(N, 1, 0),
        B=0,
        C=(D, 1, 0),
    ),
    case("The mug? Top rooms, most likely the middle ones.", T=(M, 1, 0.5), B=0, C=0),
    case("Not sure tbh. Maybe the bottom rooms?", T=0, B=1, C=0),
    case("probably a top room, but honestly it could be anywhere", T=1, B=0.5, C=0.5),
    # ---- typos in non-spatial words -------------------------------------------------
    case("the objcet is probly in the top rooms", T=1, B=0, C=0),
    case("defintely the corridor, somwhere deep", T=0, B=0, C=(D, 1, 0)),
    case("I beleive its in the bottom rooms towards the end", T=0, B=(E, 1, 0), C=0),
    case("pretty shure it's in the north rooms", T=1, B=0, C=0),
    case("the bottle is propably in one of the lower rooms or maybe the hallway", T=0, B=1, C=0.5),
    case("Hav a look in the bottom rooms plz, the far ones", T=0, B=(D, 1, 0), C=0),
    case(
        "its def not in the coridor",
        T=None,
        B=None,
        C=None,
        note="typo in the spatial word; a person reads 'not the corridor' but a typo'd place "
        "word is allowed to be rejected -> expectation T=1,B=1,C=0",
    ),
    # ---- hedges / questions ---------------------------------------------------------
    case("I reckon it's in the north rooms", T=1, B=0, C=0),
    case("might be in the hallway, who knows", T=0, B=0, C=1),
    case("the top rooms seem most plausible", T=1, B=0, C=0),
    case("I'm fairly confident it's in the bottom rooms", T=1 - 1, B=1, C=0),
    case("Could it be in the corridor near the start?", T=0, B=0, C=(N, 1, 0)),
    case("have you tried the far end of the hall?", T=0, B=0, C=(E, 1, 0)),
    case("Any chance it's in one of the south rooms near the end?", T=0, B=(E, 1, 0), C=0),
    case(
        "maybe deep in the upper rooms, maybe deep in the lower ones", T=(D, 1, 0), B=(D, 1, 0), C=0
    ),
    # ---- lists ----------------------------------------------------------------------
    case("the hallway plus the bottom rooms", T=0, B=1, C=1),
    case(
        "upper rooms by the front door plus lower rooms way in the back",
        T=(N, 1, 0),
        B=(L, 1, 0),
        C=0,
    ),
    case("Places to check: top rooms, bottom rooms. Not the corridor.", T=1, B=1, C=0),
    case("corridor and top rooms only", T=1, B=0, C=1),
    case(
        "the north rooms and the south rooms, both near the entrance", T=(N, 1, 0), B=(N, 1, 0), C=0
    ),
    case("a) the deep bottom rooms b) the corridor", T=0, B=(D, 1, 0), C=0.5),
    # ---- ordinals (documented unsupported: a person understands them) --------------
    case("the third room on the south side", T=0, B={0: 0, 1: 0, 2: 1, 3: 0, 4: 0, 5: 0}, C=0),
    case(
        "second room from the entrance, top side", T={0: 0, 1: 1, 2: 0, 3: 0, 4: 0, 5: 0}, B=0, C=0
    ),
]

# the typo'd-place case is judged as a person would read it
CASES[[c["text"] for c in CASES].index("its def not in the coridor")].update(T=1, B=1, C=0)
