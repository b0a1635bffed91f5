# ruff: noqa
"""Audit 14: 200 new prior texts (held out: written against a frozen copy of commit 070edcf), expectations written before running.

The case format: ``_cases.py``. Run: ``python benchmarks/bench_prior_audit.py``.
"""

from _cases import AW, CO, D, DE, E, L, M, N, NE, NH, case  # noqa: F401

EAST = {0: 0, 1: 0, 5: 1}  # the east (far) part of one side's rooms; rooms 2-4 not judged
FLANK = {0: 1, 3: 0, 4: 0, 5: 0}  # the room by the entrance only; rooms 1-2 not judged


CASES = [
    # ---- terse / ordinary (40) ----------------------------------------------------------
    case("classrooms on the north side by the front doors", T=(N, 1, 0), B=0, C=0),
    case("guest rooms along the bottom", T=0, B=1, C=0),
    case("south conference rooms, far end", T=0, B=(E, 1, 0), C=0),
    case("main hallway, middle stretch", T=0, B=0, C=(M, 1, 0)),
    case("south rooms, furthest in", T=0, B=(L, 1, 0), C=0, note="furthest in = the last ones"),
    case("the lobby end of the corridor", T=0, B=0, C=(N, 1, 0), note="the lobby = the entrance"),
    case("suites on the upper side, back half", T=(D, 1, 0), B=0, C=0, note="suites = rooms"),
    case("all the classrooms", T=1, B=1, C=0),
    case("the hallway only", T=0, B=0, C=1),
    case("top rooms toward the back", T=(D, 1, 0), B=0, C=0),
    case(
        "the bit of hallway beyond the last rooms",
        T=0,
        B=0,
        C=(E, 1, 0),
        note="past the last rooms = the corridor's far end",
    ),
    case("bottom side, the rooms around halfway", T=0, B=(M, 1, 0), C=0),
    case(
        "the rooms either side of the entrance",
        T=FLANK,
        B=FLANK,
        C=0,
        note="either side = the top and the bottom room at the entrance",
    ),
    case("upper rooms, middle", T=(M, 1, 0), B=0, C=0),
    case("corridor, both ends", T=0, B=0, C={(0, 12): 1, (70, 80): 1, (34, 46): 0}),
    case("every room on the south side and the hallway", T=0, B=1, C=1),
    case("the far lower classroom", T=0, B=(L, 1, 0), C=0),
    case("north offices short of the midpoint", T=(NH, 1, 0), B=0, C=0),
    case("hallway at the main doors", T=0, B=0, C=(N, 1, 0)),
    case("south rooms from the middle to the far end", T=0, B=(AW, 1, 0), C=0),
    case(
        "the first stretch of corridor and the rooms off it",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=(N, 1, 0),
        note="'off it' = off the first stretch",
    ),
    case("bottom suites nearest the lobby", T=0, B=(N, 1, 0), C=0),
    case("the far half of the hallway and the top rooms there", T=(D, 1, 0), B=0, C=(D, 1, 0)),
    case("the lower rooms, but only the far ones", T=0, B=(D, 1, 0), C=0),
    case("Room search: north side only.", T=1, B=0, C=0),
    case("the hall right in front of the entrance", T=0, B=0, C=(N, 1, 0)),
    case("Lecture rooms, south side, close to where we start.", T=0, B=(N, 1, 0), C=0),
    case("rooms at the east end, top and bottom", T=EAST, B=EAST, C=0, note="east = the far end"),
    case("the west end of the hallway", T=0, B=0, C=(N, 1, 0), note="west = the entrance end"),
    case("the corridor and every room off it", T=1, B=1, C=1),
    case("Sector B, lower rooms, deep.", T=0, B=(D, 1, 0), C=0, note="'Sector B' is a drill label"),
    case("upper rooms in the first half", T=(NH, 1, 0), B=0, C=0),
    case(
        "end of the hall, north side rooms",
        T=(E, 1, 0),
        B=0,
        C=None,
        note="the north rooms at the hall's end; whether the hall's end itself is meant is unclear",
    ),
    case(
        "middle of the corridor and the rooms either side",
        T=(M, 1, 0),
        B=(M, 1, 0),
        C=(M, 1, 0),
    ),
    case("south guest rooms in the back half of the hall", T=0, B=(D, 1, 0), C=0),
    case("bottom row of rooms, past the halfway mark", T=0, B=(D, 1, 0), C=0),
    case("nearest rooms to the start, both sides", T=(N, 1, 0), B=(N, 1, 0), C=0),
    case("the hallway, entrance half", T=0, B=0, C=(NH, 1, 0)),
    case("storage rooms at the back, north side", T=(D, 1, 0), B=0, C=0),
    case("south classrooms, central ones", T=0, B=(M, 1, 0), C=0),
    # ---- narrative (35) -----------------------------------------------------------------
    case(
        "I'm the facilities manager here. On Friday afternoon I was checking thermostats in the "
        "south offices near the lobby, set the master key ring down on a windowsill in one of "
        "them, and walked out without it. Nobody has been in since.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "Cleaning the classrooms last night I went up the north side to the far end, and that's "
        "where I took off my work gloves to fix a desk.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Drill scenario: the casualty was last heard calling from the corridor about halfway in; "
        "responders believe she crawled into a room on the top side right there.",
        T=(M, 1, 0),
        B=0,
        C=None,
        note="the top room by the corridor's middle; still in the corridor possible",
    ),
    case(
        "I was doing turndown service in the guest rooms on the lower side at the far end when "
        "my pager slipped off my belt.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "I came in the front door with my walker and rested in one of the rooms on the left just "
        "inside. That is where I took my hat off.",
        T=(N, 1, 0),
        B=0,
        C=0,
        note="walking in facing east, the left is the north side; just inside = near the entrance",
    ),
    case(
        "For run 14 the target beacon was placed in the corridor near the far end; the robots "
        "start at the west end as usual.",
        T=0,
        B=0,
        C=(E, 1, 0),
        note="'run 14' is a label; the west end is where the robots start, no place to search",
    ),
    case(
        "Mr. Chen from accounting says he dropped his phone while walking from the lobby to his "
        "office, which is the last one on the north side.",
        T=("le", 0.3),
        B=0,
        C={(0, 60): 1},
        note="dropped on the walk: the corridor from the entrance to the last north office",
    ),
    case(
        "During the fire drill the whole third grade lined up in the hallway by the front doors, "
        "and that's where the attendance clipboard was last seen.",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="'third grade' is a class, no room ordinal",
    ),
    case(
        "Housekeeping cart went missing this afternoon. Maria left it in the hall outside the top "
        "guest rooms at the far end while she cleaned one of them.",
        T=0,
        B=0,
        C=(E, 1, 0),
        note="the cart was in the hall, not in the room she cleaned",
    ),
    case(
        "Exercise brief: a dummy was placed in one of the bottom rooms in the middle section "
        "before the team arrived; the team enters from the west.",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "My late husband's watch: I had it on when I visited my friend in the room at the very end "
        "on the bottom, and it was gone before I even left her room.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "Config note: target spawned uniformly in the south rooms beyond the midpoint, never in "
        "the corridor.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "The floor buffer was in the north classroom closest to the entrance this morning, but "
        "the gym teacher borrowed it and rolled it to the corridor's far end.",
        T=("le", 0.3),
        B=0,
        C=(E, 1, 0),
        note="moved out of the room",
    ),
    case(
        "Contractors replaced ceiling tiles in the top offices between the entrance and the "
        "middle all week; one of their ladders is still missing.",
        T=(NH, 1, 0),
        B=0,
        C=None,
        note="a ladder may stand in the corridor outside",
    ),
    case(
        "A guest checked out of her south room at the far end of the hall and phoned from the "
        "airport: her charger is plugged in beside the bed.",
        T=0,
        B=(E, 1, 0),
        C=0,
        note="the airport is no part of the building",
    ),
    case(
        "Two of our robots came back; the third one stalled in the corridor somewhere past "
        "halfway.",
        T=0,
        B=0,
        C=(D, 1, 0),
        note="'two' and 'third' count robots, not rooms",
    ),
    case(
        "At the open house my grandson ran ahead of me down the hall, and I last saw him darting "
        "into a room on the bottom side close to the end.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "Our PI wants the prior to reflect that the sample fridge is in the lower lab nearest the "
        "entrance, so the vials should be there.",
        T=0,
        B=FLANK,
        C=0,
        note="the one lower lab nearest the entrance",
    ),
    case(
        "The fire marshal walked the hallway from the start to the halfway point during "
        "inspection and dropped his pen on the way.",
        T=0,
        B=0,
        C=(NH, 1, 0),
    ),
    case(
        "Room service delivered breakfast to the top suites in the middle of the hall, and a tray "
        "is still missing from one of them.",
        T=(M, 1, 0),
        B=0,
        C=None,
        note="a tray may have been put out in the hall",
    ),
    case(
        "I was pushing my mop bucket along the hall, came out of the last bottom classroom, and "
        "the wringer handle fell off somewhere between there and the middle.",
        T=0,
        B=0,
        C={(44, 64): 1, (0, 30): 0},
        note="the corridor from the last bottom room's door back to the middle",
    ),
    case(
        "Radio report from team two: the first search pass covered the corridor; the victim is "
        "believed to be trapped in an upper room deep in the structure.",
        T=(D, 1, 0),
        B=0,
        C=0,
        note="the corridor was searched; 'team two', 'first pass' are no room counts",
    ),
    case(
        "When the power went out, the receptionist grabbed the flashlight from the lobby and went "
        "into the south offices at the back to check the breaker panel; she came back without it.",
        T=0,
        B=(D, 1, 0),
        C=None,
        note="left in those offices; dropped on the way possible",
    ),
    case(
        "My thesis robot was last logged entering the north room right by the start before the "
        "battery died.",
        T=FLANK,
        B=0,
        C=0,
    ),
    case(
        "Maintenance log: HVAC filter swapped in the lower rooms at the far end Tuesday; the "
        "replacement filter box was left in the corridor next to them.",
        T=0,
        B=0,
        C=(E, 1, 0),
        note="the box is in the corridor by the far lower rooms",
    ),
    case(
        "The kids were playing tag up and down the corridor at recess, and one of them lost a "
        "shoe. Nobody went into the rooms.",
        T=0,
        B=0,
        C=1,
        note="'up and down' = along the corridor, no sides",
    ),
    case(
        "Last semester the robotics lab moved from the top rooms by the lobby to the bottom rooms "
        "in the middle, and the spare lidar went with them.",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "After the board meeting in the north conference room at the far end, the CFO walked to "
        "the south office by the entrance and realised he'd left his laptop behind in the "
        "meeting.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The drill actor was told to hide anywhere in the bottom rooms, but she was spotted "
        "heading toward the far end.",
        T=0,
        B={0: 0, 1: 0, 5: 1},
        C=None,
        note="a bottom room toward the far end; how far exactly is unclear",
    ),
    case(
        "Grandma insists she put her reading glasses down in the hallway near the middle, right "
        "where the bench is, but Grandpa thinks she left them in a top room nearby.",
        T=(M, None, 0),
        B=0,
        C=(M, 1, 0),
        note="the top room by the middle is Grandpa's alternative",
    ),
    case(
        "The courier dropped off a package at the south office furthest from the lobby and left "
        "it on the desk there.",
        T=0,
        B=(L, 1, 0),
        C=0,
    ),
    case(
        "On my first day as a janitor here I left my keys in one of the upper classrooms past the "
        "middle, and I've been too embarrassed to ask.",
        T=(D, 1, 0),
        B=0,
        C=0,
        note="'first day' is a time",
    ),
    case(
        "During the 2pm walkthrough the inspector marked the corridor as clear, then went into "
        "the bottom rooms near the entrance and lost his tablet there.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "We parked the delivery robot at the entrance overnight; by morning it had wandered down "
        "to the far end of the corridor and into one of the upper rooms there.",
        T=(E, 1, 0),
        B=0,
        C=("le", 0.3),
    ),
    case(
        "The hotel manager keeps the spare linen in the top rooms at the near end, and the "
        "housekeeper says the missing pillowcases should be with the linen.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    # ---- hedged and ranked (25) ---------------------------------------------------------
    case(
        "probably one of the north offices, if not then the hallway",
        T=1,
        B=0,
        C=("le", 0.7),
    ),
    case(
        "Most likely the back of the corridor, maybe the rooms back there.",
        T=(D, None, 0),
        B=(D, None, 0),
        C=(D, 1, 0),
    ),
    case("I'd guess 70/30 bottom rooms versus corridor.", T=0, B=1, C=("le", 0.7)),
    case(
        "Check the south classrooms near the entrance first, and if that fails, the north ones "
        "near the entrance.",
        T=(N, None, 0),
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "Could be anywhere on the top side, but my money's on the far end.",
        T=(E, 1, None),
        B=0,
        C=None,
        note="the top side, its far end first; whether the corridor's top half counts is unclear",
    ),
    case(
        "Either a top room or a bottom room, both near the middle, equal odds.",
        T=(M, 1, 0),
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "Likely the hallway, less likely the lower rooms, very unlikely the upper rooms.",
        T=("le", 0.4),
        B=("le", 0.7),
        C=1,
    ),
    case(
        "First priority the corridor's far end, second priority the north rooms at the far end.",
        T=(E, None, 0),
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "There's a slim chance it's in the south rooms, but it's mostly likely in the north rooms "
        "by the lobby.",
        T=(N, 1, 0),
        B=("le", 0.7),
        C=0,
        note="'mostly likely' = most likely",
    ),
    case(
        "Search the middle of the hall, and if it's not there, the middle rooms on the south side.",
        T=0,
        B=(M, None, 0),
        C=(M, 1, 0),
    ),
    case(
        "Perhaps the top rooms at the back. Perhaps the bottom rooms at the back. Not the "
        "corridor.",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "I'm fairly confident it's in the corridor near the start; a room near the start is my "
        "fallback.",
        T=(N, None, 0),
        B=(N, None, 0),
        C=(N, 1, 0),
    ),
    case(
        "Best bet is the south wing far end; after that, try the north wing far end; after that, "
        "the corridor.",
        T=(E, None, 0),
        B=(E, 1, 0),
        C=("le", 0.4),
        note="wing = that side's rooms",
    ),
    case(
        "It's either in the lower rooms or the hallway, leaning lower rooms.",
        T=0,
        B=1,
        C=("le", 0.7),
    ),
    case(
        "Probably not the corridor. Probably a top room.",
        T=1,
        B=("le", 0.5),
        C=("le", 0.5),
    ),
    case(
        "Of the rooms, the middle ones are the best guess, top side more than bottom.",
        T=(M, 1, 0),
        B=(M, None, 0),
        C=0,
    ),
    case(
        "Think 90% it's deep in the south rooms, 10% in the hallway.",
        T=0,
        B=(D, 1, 0),
        C=("le", 0.5),
    ),
    case(
        "I'd start at the far end of the hall and work back toward the entrance.",
        T=0,
        B=0,
        C=(E, 1, None),
        note="the whole hall in the end, the far end first",
    ),
    case(
        "Might be the north rooms near the entrance, might be the south rooms near the entrance, "
        "no idea which.",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "The hallway is my second choice; first choice is the top rooms in the middle.",
        T=(M, 1, 0),
        B=0,
        C=("le", 0.7),
    ),
    case(
        "Lower rooms near the far end are the likeliest, the lower rooms in the middle a close "
        "second.",
        T=0,
        B={0: 0, 1: 0, 5: 1},
        C=0,
        note="the middle lower rooms second, lower",
    ),
    case(
        "Don't know for sure. Corridor, I'd think. Maybe the far end of it.",
        T=0,
        B=0,
        C=(E, 1, None),
        note="the corridor, its far end above the rest",
    ),
    case(
        "A couple of the staff think the upper rooms, most think the lower rooms.",
        T=("le", 0.7),
        B=1,
        C=0,
        note="'a couple of' counts staff",
    ),
    case(
        "Top priority: the bottom rooms by the entrance. Lower priority: the top rooms by the "
        "entrance. Lowest: the corridor.",
        T=(N, None, 0),
        B=(N, 1, 0),
        C=("le", 0.4),
    ),
    case(
        "Sixty percent the corridor's middle, forty percent the rooms on either side of it.",
        T=(M, None, 0),
        B=(M, None, 0),
        C=(M, 1, 0),
    ),
    # ---- negated and already searched (25) ----------------------------------------------
    case("We swept the upper classrooms already.", T=0, B=1, C=1),
    case(
        "The hall's been checked top to bottom.",
        T=1,
        B=1,
        C=0,
        note="'top to bottom' = thoroughly, no sides",
    ),
    case(
        "Housekeeping went through every south guest room near the far end and found nothing.",
        T=1,
        B=(E, 0, 1),
        C=1,
    ),
    case(
        "Not in the corridor and not in any room near the lobby.",
        T=(N, 0, 1),
        B=(N, 0, 1),
        C=0,
    ),
    case(
        "It can't be on the north side at all.",
        T=0,
        B=1,
        C=None,
        note="whether the corridor's north half is ruled out is unclear",
    ),
    case(
        "The far half of the building is locked; nobody could have taken it there.",
        T=(D, 0, 1),
        B=(D, 0, 1),
        C=(D, 0, 1),
    ),
    case(
        "Team one cleared the corridor; team two cleared the bottom rooms.",
        T=1,
        B=0,
        C=0,
        note="'team one/two' are names",
    ),
    case("No point in searching the rooms at the entrance end.", T=(N, 0, 1), B=(N, 0, 1), C=1),
    case(
        "It isn't in the middle of the hallway; I've walked past there ten times.",
        T=1,
        B=1,
        C=(M, 0, 1),
        note="'ten times' is no count of rooms",
    ),
    case("Exclude the lower offices and the corridor.", T=1, B=0, C=0),
    case(
        "Everywhere except the north rooms near the far end has been searched.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The first half of the corridor is clear.",
        T=1,
        B=1,
        C=(NH, 0, 1),
        note="clear = searched, nothing there",
    ),
    case(
        "The robots already went through the top rooms in the middle and the bottom rooms in the "
        "middle.",
        T=(M, 0, 1),
        B=(M, 0, 1),
        C=1,
    ),
    case("It's not in the bottom rooms, nor in the top rooms.", T=0, B=0, C=1),
    case(
        "Nobody's been in the north offices past the middle since Monday, so it won't be there.",
        T=(D, 0, 1),
        B=1,
        C=1,
    ),
    case(
        "We looked in every south room except the one at the very end.",
        T=1,
        B=(E, 1, 0),
        C=1,
        note="of the south rooms only the last is left",
    ),
    case(
        "The hallway near the entrance and the hallway at the far end are both clear.",
        T=1,
        B=1,
        C={(0, 12): 0, (70, 80): 0, (34, 46): 1},
    ),
    case(
        "Don't bother with the top rooms by the entrance; the rest is fair game.",
        T=(N, 0, 1),
        B=1,
        C=1,
    ),
    case("Ruled out: corridor, lower rooms.", T=1, B=0, C=0),
    case(
        "We did a full sweep of the back rooms on both sides and came up empty.",
        T=(D, 0, 1),
        B=(D, 0, 1),
        C=1,
    ),
    case(
        "Not the south side. And forget the far end too.",
        T=(NE, 1, 0),
        B=0,
        C=(NE, None, 0),
        note="whether the corridor's south half is ruled out is unclear",
    ),
    case(
        "The janitor checked the hallway and all the top classrooms last night; no luck.",
        T=0,
        B=1,
        C=0,
    ),
    case(
        "We have eliminated the rooms close to where the robots start.",
        T=(N, 0, 1),
        B=(N, 0, 1),
        C=1,
    ),
    case("It's not in a room.", T=0, B=0, C=1),
    case(
        "Nothing turned up in the bottom rooms between the entrance and the middle.",
        T=1,
        B=(NH, 0, 1),
        C=1,
    ),
    # ---- corrections (20) ---------------------------------------------------------------
    case(
        "south offices at the back, wait, the north offices at the back",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case("the corridor by the lobby, no, by the far end, sorry", T=0, B=0, C=(E, 1, 0)),
    case(
        "Top rooms in the middle. Correction: bottom rooms in the middle.",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "It's in the hallway. Scratch that, it's in a lower room near the entrance.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case("the last upper room, err, actually the last lower room", T=0, B=(L, 1, 0), C=0),
    case(
        "Near the entrance. No, I got that backwards: far from the entrance.",
        T=(AW, 1, 0),
        B=(AW, 1, 0),
        C=(AW, 1, 0),
    ),
    case("the bottom rooms, I mean the top rooms, I always mix those up", T=1, B=0, C=0),
    case(
        "deep in the corridor, no, the middle of the corridor, not so deep",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case(
        "North classrooms near the front. Hold on. South classrooms near the front, the "
        "custodian says.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "It's in the corridor at the far end. Update: maintenance moved it into the top room next "
        "to there.",
        T=(E, 1, 0),
        B=0,
        C=("le", 0.3),
    ),
    case("all rooms near the entrance, no sorry, only the bottom ones", T=0, B=(N, 1, 0), C=0),
    case(
        "the middle south rooms; make that the far south rooms",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="'far' corrects the depth 'middle', not the side",
    ),
    case(
        "Upper rooms by the entrance. My bad, upper rooms by the middle.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "I told you the corridor earlier but I was wrong: it's the bottom suites, all of them.",
        T=0,
        B=1,
        C=0,
    ),
    case("first half of the hallway. no, second half.", T=0, B=0, C=(D, 1, 0)),
    case(
        "The rooms at the far end, the north ones. Uh, south ones, yeah.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case("corridor only. Hmm, corridor and the top rooms.", T=1, B=0, C=1),
    case(
        "Not the top rooms. Wait, yes the top rooms, but not the bottom ones.",
        T=1,
        B=0,
        C=None,
        note="the corridor is neither named nor ruled out after the correction",
    ),
    case(
        "Deep in the lower rooms, I mean near the entrance in the lower rooms.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "east end of the hall, sorry, west end, where we came in",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="west = the entrance end",
    ),
    # ---- typos, txt-speak, lowercase, non-native (20) -----------------------------------
    case(
        "the objet is in the rooms of the south, very far of the entrance",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="Spanish speaker: the south rooms far from the entrance",
    ),
    case(
        "in corridor, middle position, not in room",
        T=0,
        B=0,
        C=(M, 1, 0),
        note="Mandarin speaker: the corridor's middle, not a room",
    ),
    case("plz chk top rms nr lobby", T=(N, 1, 0), B=0, C=0),
    case("botom ofices at teh far endd", T=0, B=(E, 1, 0), C=0),
    case("is in the hall, near to the entry, I am almost sure", T=0, B=0, C=(N, 1, 0)),
    case(
        "The room in the down side, in the middle of the long corridor, there is the box.",
        T=0,
        B=(M, 1, 0),
        C=0,
        note="non-native: down side = bottom; the room, not the corridor",
    ),
    case("halway far end pls", T=0, B=0, C=(E, 1, 0)),
    case(
        "we alredy serched corridoor, try uper rooms",
        T=1,
        B=None,
        C=0,
        note="the bottom rooms neither named nor ruled out",
    ),
    case(
        "lower rooms, closer of the door where robots enter",
        T=0,
        B=(N, 1, 0),
        C=0,
        note="non-native: the lower rooms near the entrance",
    ),
    case("BOTTOM ROOMS NOT TOP ROOMS!!!", T=0, B=1, C=0),
    case(
        "mayb the hall by the entrnce or the top rms der",
        T=(N, None, 0),
        B=0,
        C=(N, 1, 0),
        note="der = there: the top rooms by the entrance",
    ),
    case(
        "search in corridor first, after in the rooms of up, at the last the rooms of down",
        T=("le", 0.7),
        B=("le", 0.4),
        C=1,
        note="non-native: corridor, then the top rooms, then the bottom rooms",
    ),
    case(
        "its def in the sth rooms twds the back",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="sth = south, twds = towards",
    ),
    case(
        "north room, in the middle of building, I lost there my umbrella",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "corrider middle-ish, maybe abit toward entrance",
        T=0,
        B=0,
        C={(30, 40): 1, (66, 80): 0},
    ),
    case(
        "no in the hall, yes in the rooms top side, the near ones",
        T=(N, 1, 0),
        B=0,
        C=0,
        note="non-native: not the hall; the near top rooms",
    ),
    case(
        "chekked bottm rms + hallway, nuthin",
        T=1,
        B=0,
        C=0,
        note="both searched, nothing found",
    ),
    case(
        "the thing is at the bottom rooms but at the final of corridor",
        T=0,
        B=(E, 1, 0),
        C=0,
        note="Spanish 'al final del pasillo' = at the end of the corridor; framing the rooms",
    ),
    case(
        "Top room, near to entrance, the object maybe is there, or maybe in the corridor near.",
        T=(N, 1, 0),
        B=0,
        C=(N, None, 0),
        note="non-native: the top rooms near the entrance or the corridor near it",
    ),
    case("uppr classrms bk half", T=(D, 1, 0), B=0, C=0, note="bk = back"),
    # ---- refinements across sentences (10) ----------------------------------------------
    case("Lower side. Not the hall. Past the middle.", T=0, B=(D, 1, 0), C=0),
    case("Rooms. Top ones. Close to the entrance, I'd say.", T=(N, 1, 0), B=0, C=0),
    case(
        "It's in the corridor. Toward the far end. But not right at the end.",
        T=0,
        B=0,
        C={(0, 30): 0, (48, 64): 1},
        note="the far part of the corridor short of its very end",
    ),
    case("Bottom rooms. Deep. The deepest one, actually.", T=0, B=(L, 1, 0), C=0),
    case(
        "Start with the top side. Rooms only. The ones around the middle.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Hallway. The end by the entrance.",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="the end by the entrance is the near end",
    ),
    case(
        "It's in a room. Bottom side, I think. Toward the back.",
        T=("le", 0.5),
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "The corridor. Far half. Rooms too, same area.",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=(D, 1, 0),
    ),
    case(
        "North offices. Not the ones by the lobby. Not the very last one either.",
        T={0: 0, 2: 1, 3: 1, 4: 1, 5: 0},
        B=0,
        C=0,
        note="room 1 (by the lobby or not) not judged",
    ),
    case(
        "Search the bottom rooms. Only the half nearer the entrance. Then the corridor there.",
        T=0,
        B=(NH, 1, 0),
        C=(NH, None, 0),
        note="the corridor's near half second, lower",
    ),
    # ---- not understandable / no place / building lacks it (15): expect rejection ------
    case("in the staff kitchen on the third floor", note="reject"),
    case("in room 214", note="reject"),
    case("the fourth guest room on the left", note="reject"),
    case("under the stairwell", note="reject"),
    case("It's somewhere in the parking garage.", note="reject"),
    case("where the water cooler is", note="reject"),
    case("ask Brenda, she knows", note="reject"),
    case("asdfgh jkl qwe", note="reject"),
    case("It's a red toolbox with a broken latch.", note="reject"),
    case("the janitor's closet behind the gym", note="reject"),
    case("I honestly have no idea where it could be.", note="reject"),
    case("up in the rooftop mechanical room", note="reject"),
    case("hmm, not sure", note="reject"),
    case("somewhere in the east annex across the courtyard", note="reject"),
    case("right next to the photocopier", note="reject"),
    # ---- free choice (10) ---------------------------------------------------------------
    case(
        "the rooms across the hall from the north rooms near the lobby",
        T=0,
        B=(N, 1, 0),
        C=0,
        note="across from the near north rooms: the near south rooms",
    ),
    case(
        "halfway between the entrance and the far end, in the corridor",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case(
        "anywhere the robots have to drive more than halfway to reach",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=(D, 1, 0),
    ),
    case(
        "the rooms closest to the robots",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=0,
        note="the robots are at the start",
    ),
    case(
        "prior: bottom rooms, depth > 0.5",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="grad student config: depth above one half = the farther half",
    ),
    case(
        "the rooms the robots would reach last",
        T=(L, 1, 0),
        B=(L, 1, 0),
        C=0,
        note="reached last = the farthest rooms",
    ),
    case(
        "the hallway, except the bit right by the robots",
        T=0,
        B=0,
        C=(N, 0, 1),
        note="the robots are at the start",
    ),
    case(
        "whichever bottom room sits directly under the middle top rooms",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case("the corner rooms, top and bottom", T=(CO, 1, 0), B=(CO, 1, 0), C=0),
    case(
        "the corridor stretch between the middle rooms and the last rooms",
        T=0,
        B=0,
        C={(0, 30): 0, (48, 62): 1},
    ),
]

CASES = [
    c
    for c in CASES
    if c["note"] == "reject" or not (c["T"] is None and c["B"] is None and c["C"] is None)
]
