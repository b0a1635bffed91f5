# ruff: noqa
"""Audit 16: 200 new prior texts (held out: written against a frozen copy of commit 2ba7388), expectations written before running.

The case format: ``_cases.py``. Run: ``python benchmarks/bench_prior_audit.py``.

Written as several people in several settings: a hospital night nurse (wards, patient rooms,
bays), a school caretaker (classrooms), a warehouse shift lead (storerooms), a museum guard
(galleries), a hotel manager (suites, guest rooms), a search-and-rescue team lead
(compartments, sectors), a robotics researcher configuring a run, a non-native speaker, a
child, and someone dictating by voice with no punctuation. Every such word for a room
(ward, gallery, storeroom, suite, compartment, classroom, bay) is a room off the corridor.
"""

from _cases import AW, CO, D, DE, E, L, M, N, NE, NH, case  # noqa: F401

FIRST = {0: 1, 3: 0, 4: 0, 5: 0}  # the one room by the entrance; rooms 1-2 (ramp) not judged
TOWARD_END = {0: 0, 1: 0, 5: 1}  # toward the far end; how far exactly is not judged
DEEPEST_TWO = {0: 0, 1: 0, 2: 0, 3: 0, 4: 1, 5: 1}  # the two rooms farthest in


CASES = [
    # ---- terse (35) ---------------------------------------------------------------------
    case("north wards", T=1, B=0, C=0, note="nurse: wards = rooms"),
    case("south galleries, far end", T=0, B=(E, 1, 0), C=0, note="guard"),
    case("hall, smack in the middle", T=0, B=0, C=(M, 1, 0)),
    case(
        "lower storerooms nearest the way in",
        T=0,
        B=(N, 1, 0),
        C=0,
        note="the way in = the entrance",
    ),
    case(
        "upper suites, furthest from the front door",
        T=(E, 1, 0),
        B=0,
        C=0,
        note="hotel: the suites at the far end",
    ),
    case(
        "passage, the end we came in by",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="the end we came in by = the entrance end",
    ),
    case("patient rooms, top row, middle", T=(M, 1, 0), B=0, C=0),
    case("every room, both sides, not the hall", T=1, B=1, C=0),
    case("just the corridor please", T=0, B=0, C=1),
    case("classrooms below the hallway, back half", T=0, B=(D, 1, 0), C=0, note="caretaker"),
    case(
        "Sector: lower compartments, deep.", T=0, B=(D, 1, 0), C=0, note="SAR: compartments = rooms"
    ),
    case("exhibit rooms on the upper side nearest the entrance", T=(N, 1, 0), B=0, C=0),
    case("hallway by the robots' start point", T=0, B=0, C=(N, 1, 0)),
    case(
        "bottom row, first two rooms",
        T=0,
        B={0: 1, 1: 1, 3: 0, 4: 0, 5: 0},
        C=0,
        note="the two bottom rooms nearest the entrance; room 2 (ramp) not judged",
    ),
    case("the top side's last room", T=(L, 1, 0), B=0, C=0),
    case(
        "South side, middle rooms and the hall outside them",
        T=0,
        B=(M, 1, 0),
        C=(M, 1, 0),
        note="the hall outside the middle rooms = the corridor's middle",
    ),
    case("corridor, far third", T=0, B=0, C={(60, 80): 1, (0, 40): 0}),
    case("any guest room", T=1, B=1, C=0, note="hotel: every room, no corridor"),
    case("north storerooms, all of them", T=1, B=0, C=0),
    case("lower wards toward the east end", T=0, B=TOWARD_END, C=0, note="east = the far end"),
    case(
        "hall halfway down, and the upper rooms there",
        T=(M, 1, 0),
        B=0,
        C=(M, 1, 0),
        note="'there' = halfway down",
    ),
    case(
        "bottom offices excluding the far end",
        T=0,
        B=(NE, 1, 0),
        C=0,
    ),
    case(
        "both rows of rooms, front part",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=0,
        note="front = the entrance end",
    ),
    case(
        "the third and fourth upper classrooms from the entrance",
        T={0: 0, 2: 1, 3: 1, 5: 0},
        B=0,
        C=0,
        note="counted from 1 at the entrance: rooms 2 and 3; neighbours 1 and 4 not judged",
    ),
    case("corridor only, the deep part", T=0, B=0, C=(D, 1, 0)),
    case("lower rooms + hallway", T=0, B=1, C=1),
    case(
        "top rooms, except the two nearest the entrance",
        T={0: 0, 1: 0, 2: 1, 3: 1, 4: 1, 5: 1},
        B=0,
        C=0,
    ),
    case("Hallway. Not the rooms.", T=0, B=0, C=1),
    case("the south patient rooms by the entrance doors", T=0, B=(N, 1, 0), C=0, note="nurse"),
    case("upper galleries between the middle and the far end", T=(D, 1, 0), B=0, C=0),
    case(
        "far-end hallway + both far rooms",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=(E, 1, 0),
        note="both far rooms = the top and the bottom room at the far end",
    ),
    case("middle of the building, rooms only", T=(M, 1, 0), B=(M, 1, 0), C=0),
    case("bottom storerooms, nearest half", T=0, B=(NH, 1, 0), C=0, note="warehouse"),
    case("the corridor beyond the midway point", T=0, B=0, C=(D, 1, 0)),
    case("staff rooms up top, middle-ish", T=(M, 1, 0), B=0, C=0, note="up top = the top side"),
    # ---- narrative / stories (30) -------------------------------------------------------
    case(
        "Night shift, around 3am. I was doing obs on the patients in the south rooms at the far "
        "end of the ward and my pen torch went missing somewhere in those last rooms. I hadn't "
        "been anywhere else yet when I noticed.",
        T=0,
        B=(E, 1, 0),
        C=0,
        note="nurse: the far south rooms",
    ),
    case(
        "I'm the caretaker. After the leavers' assembly I stacked chairs in the top classrooms "
        "nearest the front door and put my radio down on a desk in one of them.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Shift lead here. The pallet jack was last seen standing in the corridor about halfway "
        "along, next to the storerooms on the lower side; the night crew says nobody touched it.",
        T=0,
        B=0,
        C=(M, 1, 0),
        note="in the corridor; the storerooms only locate it",
    ),
    case(
        "On my ten o'clock round I walked through every gallery on the north side, from the far "
        "end back to the entrance, and somewhere along the way my key card fell out of my "
        "pocket.",
        T=1,
        B=0,
        C=None,
        note="guard: any north gallery; the corridor between them walked too, not judged",
    ),
    case(
        "A guest in one of our bottom-side suites near the lobby rang down to say her bracelet "
        "is somewhere in her room. She hasn't left it since she checked in.",
        T=0,
        B=(N, 1, 0),
        C=0,
        note="hotel: the lobby = the entrance",
    ),
    case(
        "The caller told us she was sheltering in a compartment on the upper side, deep in the "
        "structure, and could only faintly hear our sirens from the entrance.",
        T=(D, 1, 0),
        B=0,
        C=0,
        note="SAR",
    ),
    case(
        "For this trial I hid the AprilTag cube in one of the two bottom rooms farthest from the "
        "start and nowhere else; the corridor is empty by design.",
        T=0,
        B=DEEPEST_TWO,
        C=0,
        note="researcher: bottom rooms 4 and 5",
    ),
    case(
        "me and my brother were playing hide and seek and i hid my teddy in the room at the "
        "very end on the bottom side. then mum called us in for tea",
        T=0,
        B=(L, 1, 0),
        C=0,
        note="child",
    ),
    case(
        "Mrs Okafor, in one of the top rooms halfway down the ward, keeps saying her hearing aid "
        "rolled under the bed. She has been bedbound all week, so it can only be in her room.",
        T=(M, 1, 0),
        B=0,
        C=0,
        note="nurse: the top room at the middle",
    ),
    case(
        "The floor polisher was in the corridor by the main doors on Monday. On Tuesday the PE "
        "teacher wheeled it into one of the south classrooms deep in the building to clear up a "
        "spill, and I haven't seen it since.",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="caretaker: moved into the deep south classrooms",
    ),
    case(
        "We did a stock-take in the top storerooms between the entrance and the halfway point. "
        "The handheld scanner went missing during it, so it's in one of those rooms or dropped "
        "in the corridor right outside them.",
        T=(NH, 1, 0),
        B=0,
        C=(NH, 1, 0),
        note="warehouse: those rooms or the corridor beside them, alike",
    ),
    case(
        "During the evening reception a visitor left a camera bag in the middle gallery on the "
        "south side. The cleaners have not been in yet.",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "Our night porter left a master keycard on his trolley while he was delivering towels "
        "to the north rooms at the far end; the trolley is still parked in the hallway outside "
        "those rooms.",
        T=0,
        B=0,
        C=(E, 1, 0),
        note="hotel: the keycard is on the trolley, in the hallway at the far end",
    ),
    case(
        "Drone footage shows the survivor walking down the main corridor to its far end and "
        "stopping there. She was not seen going into any room.",
        T=None,
        B=None,
        C=(E, 1, 0),
        note="SAR: the corridor's far end; rooms not seen entered but not ruled out",
    ),
    case(
        "Experiment config: the target is placed uniformly at random in the corridor, "
        "restricted to the half nearest the start; rooms never hold the target in this "
        "condition.",
        T=0,
        B=0,
        C=(NH, 1, 0),
        note="researcher",
    ),
    case(
        "Yesterday I am cleaning in the rooms of the north, the one in the end, and I forget "
        "there my phone. Please to look there.",
        T=(L, 1, 0),
        B=0,
        C=0,
        note="non-native: the last north room",
    ),
    case(
        "my robot toy drove away down the big hallway all the way to the end and bumped into "
        "the wall. it is still there i think",
        T=0,
        B=0,
        C=(E, 1, 0),
        note="child: the corridor's far end",
    ),
    case(
        "I was helping a patient walk from the nurses' station by the entrance down to the "
        "bathroom in the bottom rooms halfway along, and her slipper came off on the way.",
        T=0,
        B=None,
        C=(NH, 1, 0),
        note="nurse: on the way = the corridor from the entrance to the middle; the bathroom "
        "itself not judged",
    ),
    case(
        "Year 6 had their art lesson in the lower classroom right by the entrance, and one of "
        "the kids left a lunchbox under a table in there.",
        T=0,
        B=FIRST,
        C=0,
        note="caretaker: 'Year 6' is a class; the one lower classroom by the entrance",
    ),
    case(
        "The forklift driver says he set the box of returns down in the last storeroom on the "
        "south side before his break. He's certain about the room.",
        T=0,
        B=(L, 1, 0),
        C=0,
    ),
    case(
        "The motion sensor on the upper side tripped at 2am in the gallery third from the "
        "entrance, and the missing statuette should still be in that room.",
        T={0: 0, 2: 1, 4: 0, 5: 0},
        B=0,
        C=0,
        note="guard: the third top gallery = room 2; neighbours not judged",
    ),
    case(
        "Mr and Mrs Patel stayed in the south suite furthest from the lobby. They checked out "
        "at eleven. At the airport they realised the passports were still in the bedside "
        "drawer. They never took them out of the suite.",
        T=0,
        B=(L, 1, 0),
        C=0,
        note="hotel: the airport is no part of the building",
    ),
    case(
        "Radio from Alpha: we entered from the west, cleared the corridor all the way through, "
        "and heard knocking from the lower rooms in the back half.",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="SAR: the corridor cleared; the west is where we start",
    ),
    case(
        "Run config for tomorrow: spawn the target in the top rooms only, at depth greater than "
        "0.6, and keep the bottom rooms and the corridor empty.",
        T=(D, 1, 0),
        B=0,
        C=0,
        note="researcher: depth > 0.6 = the far rooms",
    ),
    case(
        "My father was visiting in the hospital, room in the down part, near of the door where "
        "everybody enter. He lost his glasses inside this room.",
        T=0,
        B=(N, 1, 0),
        C=0,
        note="non-native: down part = bottom; near the entrance",
    ),
    case(
        "grandpa says i left my drawing in the classroom in the middle on the top side when we "
        "did painting",
        T=(M, 1, 0),
        B=0,
        C=0,
        note="child",
    ),
    case(
        "The drug trolley was restocked at the entrance and then pushed down to the north rooms "
        "past the halfway point, and the insulin pen must have been left behind in one of those "
        "rooms.",
        T=(D, 1, 0),
        B=0,
        C=0,
        note="nurse",
    ),
    case(
        "A wedding party had the two function rooms at the far end, one north and one south, all "
        "evening. The best man's cufflinks are in one of them.",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=0,
        note="hotel: the top and the bottom room at the far end",
    ),
    case(
        "I sat in the corridor near the entrance for most of my shift, and when I stood up my "
        "glasses were gone. I never went into the galleries.",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="guard",
    ),
    case(
        "Thermal camera picked up a heat signature in the upper compartments near the midpoint; "
        "the crew at the entrance can't confirm which one.",
        T=(M, 1, 0),
        B=0,
        C=0,
        note="SAR",
    ),
    # ---- hedged and ranked (30) ---------------------------------------------------------
    case(
        "Probably the south wards near the entrance, otherwise the north wards near the entrance.",
        T=(N, None, 0),
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "My hunch is the hallway's far end; second guess, the galleries up top at that end.",
        T=(E, None, 0),
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "Most likely a lower storeroom, less likely the corridor, and I really doubt the upper "
        "storerooms.",
        T=("le", 0.4),
        B=1,
        C=("le", 0.7),
    ),
    case(
        "Could be in the corridor, though my gut says the top classrooms in the middle.",
        T=(M, 1, 0),
        B=0,
        C=("le", 0.7),
    ),
    case(
        "Fifty-fifty: the first north room or the first south room.",
        T=FIRST,
        B=FIRST,
        C=0,
    ),
    case(
        "The bottom rooms, and if they come up empty, the hallway.",
        T=0,
        B=1,
        C=("le", 0.7),
    ),
    case(
        "I'd put money on the deep end of the corridor. Failing that, the rooms down there on "
        "either side.",
        T=(D, None, 0),
        B=(D, None, 0),
        C={(70, 80): 1, (0, 30): 0},
        note="the deep end = the far end; 'down there' = at that end, both sides second",
    ),
    case(
        "Maybe a top gallery near the entrance, maybe a bottom gallery near the entrance; the "
        "corridor is unlikely.",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=("le", 0.5),
    ),
    case(
        "Chances: 80% lower classrooms past the middle, 20% the upper ones past the middle.",
        T=(D, None, 0),
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "It's likelier in the corridor than in any room.",
        T=("le", 0.7),
        B=("le", 0.7),
        C=1,
    ),
    case(
        "Check the middle of the hall before the rooms at the far end.",
        T=(E, None, 0),
        B=(E, None, 0),
        C=(M, 1, 0),
    ),
    case(
        "Best guess is the upper patient rooms, all of them; the lower ones are an outside chance.",
        T=1,
        B=("le", 0.5),
        C=0,
    ),
    case(
        "First the south offices beyond halfway, next the corridor beyond halfway, last the "
        "north offices beyond halfway.",
        T=(D, None, 0),
        B=(D, 1, 0),
        C=(D, None, 0),
    ),
    case(
        "Probably near the start, in the hallway, but it might have been kicked into a top "
        "room there.",
        T=(N, None, 0),
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "Honestly the bottom row feels more likely than the top row.",
        T=("le", 0.7),
        B=1,
        C=None,
        note="only the two rows of rooms compared; the corridor not judged",
    ),
    case(
        "I reckon it's in one of the middle rooms on the south side, or possibly the corridor "
        "just outside.",
        T=0,
        B=(M, 1, 0),
        C=(M, None, 0),
    ),
    case(
        "Top pick: the last north room. Backup: the last south room.",
        T=(L, 1, 0),
        B=(L, None, 0),
        C=0,
    ),
    case(
        "Somewhere in the hallway, most likely the stretch around the middle.",
        T=0,
        B=0,
        C=(M, 1, None),
        note="the whole hallway, its middle first: the ends lower, not ruled out",
    ),
    case(
        "Either the rooms at the front of the north side or the hall in front of them, can't "
        "say which.",
        T=(N, 1, 0),
        B=0,
        C=(N, 1, 0),
        note="front = the entrance end",
    ),
    case(
        "South wards most likely, then the corridor, then the north wards.",
        T=("le", 0.4),
        B=1,
        C=("le", 0.7),
    ),
    case(
        "The storerooms on the lower side toward the back are my first choice, the corridor "
        "beside them my second.",
        T=0,
        B=(D, 1, 0),
        C=(D, None, 0),
    ),
    case(
        "Not sure, but I think the far end of the hallway, or perhaps the top room right at the "
        "end.",
        T=(E, None, 0),
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "There's a decent chance it's in the upper suites by the lobby and a smaller chance "
        "it's in the lower suites by the lobby.",
        T=(N, 1, 0),
        B=(N, None, 0),
        C=0,
    ),
    case(
        "Most probably in a room near halfway; which side I couldn't tell you.",
        T=(M, 1, 0),
        B=(M, 1, 0),
        C=("le", 0.7),
    ),
    case(
        "Researcher note: weight the bottom rooms twice as heavily as the corridor, and give "
        "the top rooms nothing.",
        T=0,
        B=1,
        C=("le", 0.7),
    ),
    case(
        "70% it's deep in the hallway, the other 30% split between the deep rooms on both sides.",
        T=(D, None, 0),
        B=(D, None, 0),
        C=(D, 1, 0),
    ),
    case(
        "The lower rooms at the far end are my bet; the corridor is a long shot.",
        T=0,
        B=(E, 1, 0),
        C=("le", 0.5),
    ),
    case(
        "Start with the north side's middle rooms. If nothing's there, do the south side's "
        "middle rooms, and after that the hallway.",
        T=(M, 1, 0),
        B=(M, None, 0),
        C=("le", 0.4),
    ),
    case(
        "Most of my money is on the corridor near the entrance, a little on the first rooms "
        "beside it.",
        T=(N, None, 0),
        B=(N, None, 0),
        C=(N, 1, 0),
    ),
    case(
        "Equal odds between the top rooms past halfway and the bottom rooms past halfway.",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=0,
    ),
    # ---- negated and already searched (30) ----------------------------------------------
    case("Night staff already went through every south ward.", T=1, B=0, C=1),
    case(
        "The corridor's been swept end to end, nothing.",
        T=1,
        B=1,
        C=0,
        note="end to end = all of it",
    ),
    case(
        "Don't send a robot into the upper galleries; we've done them.",
        T=0,
        B=1,
        C=1,
    ),
    case(
        "It isn't anywhere near the entrance.",
        T={0: 0, 1: 0, 4: 1, 5: 1},
        B={0: 0, 1: 0, 4: 1, 5: 1},
        C={(0, 16): 0, (56, 80): 1},
        note="the middle (not near, not far) not judged",
    ),
    case(
        "Searched: top storerooms near the front, bottom storerooms near the front.",
        T=(N, 0, 1),
        B=(N, 0, 1),
        C=1,
    ),
    case("Nothing in the hallway or in the north rooms.", T=0, B=1, C=0),
    case(
        "The last two rooms on the south side were locked all night, so it can't be in them.",
        T=1,
        B={0: 1, 1: 1, 2: 1, 3: 1, 4: 0, 5: 0},
        C=1,
    ),
    case(
        "We checked the middle of the corridor and the rooms either side of it. Zilch.",
        T=(M, 0, 1),
        B=(M, 0, 1),
        C=(M, 0, 1),
    ),
    case("It's definitely not in a bottom room.", T=1, B=0, C=1),
    case(
        "The far end is clear, corridor and rooms both.",
        T=(E, 0, 1),
        B=(E, 0, 1),
        C=(E, 0, 1),
    ),
    case(
        "Rule out every room; it's lying somewhere out in the hallway.",
        T=0,
        B=0,
        C=1,
    ),
    case(
        "Housekeeping has turned over the north suites by the lobby and found nothing.",
        T=(N, 0, 1),
        B=1,
        C=1,
    ),
    case(
        "Bravo cleared the lower compartments in the back half; Charlie cleared the corridor.",
        T=1,
        B=(D, 0, 1),
        C=0,
        note="SAR: Bravo and Charlie are teams",
    ),
    case(
        "No sign of it in the first three rooms on the top side.",
        T={0: 0, 1: 0, 2: 0, 3: 1, 4: 1, 5: 1},
        B=1,
        C=1,
    ),
    case(
        "It's not in the hall and not in the rooms at the far end.",
        T=(E, 0, 1),
        B=(E, 0, 1),
        C=0,
    ),
    case(
        "The robot logs show full coverage of the corridor's near half with no detection.",
        T=1,
        B=1,
        C=(NH, 0, 1),
        note="researcher: searched, nothing found",
    ),
    case(
        "Skip the upper classrooms, the caretaker's done them twice.",
        T=0,
        B=1,
        C=1,
    ),
    case(
        "Everything has been searched except the hallway by the entrance.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "We went into every gallery between the entrance and the middle and came up empty.",
        T=(NH, 0, 1),
        B=(NH, 0, 1),
        C=1,
    ),
    case(
        "it is not deep in the building",
        T=(D, 0, 1),
        B=(D, 0, 1),
        C=(D, 0, 1),
    ),
    case(
        "The upper rooms past the halfway mark and the lower rooms past the halfway mark are done.",
        T=(D, 0, 1),
        B=(D, 0, 1),
        C=1,
    ),
    case(
        "None of the rooms, and not the far half of the corridor either.",
        T=0,
        B=0,
        C=(NH, 1, 0),
    ),
    case(
        "Already gone over: the corridor and the bottom storerooms. Still missing.",
        T=1,
        B=0,
        C=0,
    ),
    case("Not the middle rooms on either side.", T=(M, 0, 1), B=(M, 0, 1), C=1),
    case(
        "The south room at the very end has been checked twice.",
        T=1,
        B=(L, 0, 1),
        C=1,
    ),
    case(
        "Avoid the hallway near the front; it was vacuumed this morning and nothing turned up.",
        T=1,
        B=1,
        C=(N, 0, 1),
    ),
    case(
        "We've had no luck in the north rooms, so leave those out.",
        T=0,
        B=1,
        C=1,
    ),
    case(
        "Cleared so far: the first room on each side, and the hallway up to the middle.",
        T={0: 0, 3: 1, 4: 1, 5: 1},
        B={0: 0, 3: 1, 4: 1, 5: 1},
        C=(NH, 0, 1),
        note="rooms 1-2 (ramp) not judged",
    ),
    case(
        "The robots drove past the lower rooms without seeing inside, but they did scan the "
        "whole corridor: nothing.",
        T=1,
        B=1,
        C=0,
        note="the lower rooms were not searched",
    ),
    case(
        "There's nothing in the middle of the hallway and nothing at its far end.",
        T=1,
        B=1,
        C={(0, 12): 1, (34, 46): 0, (70, 80): 0},
    ),
    # ---- corrected mid-text (20) --------------------------------------------------------
    case(
        "upper wards near the front, sorry, lower wards near the front",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "The galleries at the far end, wait no, the corridor at the far end.",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "Middle of the hall. Actually, it was closer to the entrance.",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="the depth corrected, still the hall",
    ),
    case(
        "It's in a top room deep in. No hang on, a bottom room deep in.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case("the corridor, err no, the south storerooms, all of them", T=0, B=1, C=0),
    case(
        "In the last room on the north side. I mean the south side.",
        T=0,
        B=(L, 1, 0),
        C=0,
        note="the side corrected, the last room kept",
    ),
    case(
        "Top rooms by the entrance, scratch that, top rooms in the back half.",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "I told the night porter bottom rooms earlier, but it's actually the hallway by the lobby.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "Far end of the corridor... no, the beginning of it, where we came in.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case("all the rooms on both sides, hmm, no, just the north ones", T=1, B=0, C=0),
    case(
        "The middle classrooms, the south ones. Correction from the teacher: the north ones.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Deep in the hallway. No wait, not that deep, around the middle.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case(
        "Upper suites, the first couple. Oh, I misspoke, the last couple.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "It's in the corridor near the start. Update from the day shift: someone carried it "
        "into a bottom room near the start.",
        T=0,
        B=(N, 1, 0),
        C=("le", 0.3),
        note="moved out of the corridor",
    ),
    case("south rooms past halfway, no sorry, before halfway", T=0, B=(NH, 1, 0), C=0),
    case(
        "Try the top compartments at the back. Negative, Alpha says bottom compartments at the "
        "back.",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="SAR: 'negative' corrects",
    ),
    case(
        "The corridor. Oh, and not only the corridor, the bottom rooms too.",
        T=0,
        B=1,
        C=1,
        note="an amendment: both",
    ),
    case(
        "First room on the south side. No no, first room on the north side.",
        T=FIRST,
        B=0,
        C=0,
    ),
    case(
        "Back end of the hallway, hmm, I got my ends mixed up, it's the end by the entrance.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "bottom galleries, middle ones... I was wrong about the side, it's the top galleries",
        T=(M, 1, 0),
        B=0,
        C=0,
        note="the side corrected, the middle kept",
    ),
    # ---- typos, txt-speak, voice dictation without punctuation (25) ---------------------
    case("prob in da sth wards nr entrnce", T=0, B=(N, 1, 0), C=0, note="sth = south"),
    case("hallwy middel", T=0, B=0, C=(M, 1, 0)),
    case(
        "chekd top rms alrdy, try botom rms",
        T=0,
        B=1,
        C=None,
        note="the corridor neither named nor ruled out",
    ),
    case(
        "ok so its in the corridor near the end by the last rooms i think yeah near the far end",
        T=0,
        B=0,
        C=(E, 1, 0),
        note="voice: the corridor's far end; the last rooms only locate it",
    ),
    case(
        "the object is probably in one of the upper rooms somewhere past the middle of the "
        "hallway thanks",
        T=(D, 1, 0),
        B=0,
        C=0,
        note="voice: the hallway's middle only locates the depth",
    ),
    case("botttom clasrooms far ennd", T=0, B=(E, 1, 0), C=0),
    case(
        "nt in hall, chk rms on top side deep",
        T=(D, 1, 0),
        B=None,
        C=0,
        note="the bottom rooms neither named nor ruled out",
    ),
    case(
        "lower rooms near the start or the hallway there im not sure which",
        T=0,
        B=(N, 1, 0),
        C=(N, 1, 0),
        note="voice: either, alike",
    ),
    case("TOP GALLERIES!! middle ones!!", T=(M, 1, 0), B=0, C=0),
    case(
        "it shud b in 1 of the rooms on the bottom, the far 1s",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="'1' = one; the far bottom rooms",
    ),
    case(
        "search the north side rooms first then the south side rooms and leave the corridor "
        "for last",
        T=1,
        B=("le", 0.7),
        C=("le", 0.4),
        note="voice: a ranking",
    ),
    case(
        "nurse here pls chk nrth rms by nurses station at entrance",
        T=(N, 1, 0),
        B=0,
        C=0,
        note="nrth = north; the nurses' station is at the entrance",
    ),
    case(
        "i think the robot is stuck somewhere in the hallway about halfway no more like three "
        "quarters of the way down",
        T=0,
        B=0,
        C={(56, 64): 1, (0, 30): 0},
        note="voice: corrected to three quarters of the way (about col 60)",
    ),
    case(
        "lowr wards, not the 1st one, the rest",
        T=0,
        B={0: 0, 1: 1, 2: 1, 3: 1, 4: 1, 5: 1},
        C=0,
    ),
    case(
        "corridor entrnce end or the rms rite next 2 it",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=(N, 1, 0),
        note="the rooms right next to the entrance end, both sides",
    ),
    case(
        "u already did the hall so go 2 the upper rms @ the back",
        T=(D, 1, 0),
        B=None,
        C=0,
        note="the bottom rooms neither named nor ruled out",
    ),
    case(
        "the bag was left in the south guest room at the end of the hall next to the ice "
        "machine check there first then the north room opposite",
        T=(E, None, 0),
        B=(E, 1, 0),
        C=0,
        note="voice, hotel: the ice machine is an aside",
    ),
    case(
        "i lost my hat in the top room the 2nd one from the door",
        T={0: 0, 1: 1, 3: 0, 4: 0, 5: 0},
        B=0,
        C=0,
        note="child: the second top room from the entrance",
    ),
    case(
        "its in the corridr, deep, mayb the rooms ther 2",
        T=(D, None, 0),
        B=(D, None, 0),
        C=(D, 1, 0),
        note="2 = too",
    ),
    case(
        "idk mayb hallway? mostly think bottm rooms tho",
        T=0,
        B=1,
        C=("le", 0.7),
    ),
    case(
        "upper storerooms no wait lower storerooms the ones near the roller door where we come in",
        T=0,
        B=(N, 1, 0),
        C=0,
        note="voice, warehouse: the roller door where we come in = the entrance",
    ),
    case("defo not the corridor and defo not the top rooms", T=0, B=1, C=0),
    case(
        "it could be in the middle rooms on either side or in the hallway right between them",
        T=(M, 1, 0),
        B=(M, 1, 0),
        C=(M, 1, 0),
        note="voice: all alike",
    ),
    case("rooms on bottm side, hlfway alng", T=0, B=(M, 1, 0), C=0),
    case(
        "the victim might be in the deep rooms on the north side we already checked the "
        "corridor and all the south rooms",
        T=(D, 1, 0),
        B=0,
        C=0,
        note="voice, SAR",
    ),
    # ---- depth and position in varied words (15) ----------------------------------------
    case(
        "In the rooms farthest from where we came in, either side.",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=0,
    ),
    case("Just inside the front door, in the hallway.", T=0, B=0, C=(N, 1, 0)),
    case(
        "A good two-thirds of the way along the corridor.",
        T=0,
        B=0,
        C={(48, 60): 1, (0, 30): 0},
        note="two thirds = about col 53",
    ),
    case("The north rooms in the back stretch of the building.", T=(D, 1, 0), B=0, C=0),
    case(
        "In the corridor, at the point furthest from the robots.",
        T=0,
        B=0,
        C=(E, 1, 0),
        note="the robots are at the entrance",
    ),
    case("The south rooms in the front third.", T=0, B=(N, 1, 0), C=0),
    case("The top rooms on the entrance side of the midpoint.", T=(NH, 1, 0), B=0, C=0),
    case("The hallway, the final stretch before the wall.", T=0, B=0, C=(E, 1, 0)),
    case(
        "Bottom rooms, about a quarter of the way in.",
        T=0,
        B={1: 1, 3: 0, 4: 0, 5: 0},
        C=0,
        note="a quarter = room 1; its neighbours not judged",
    ),
    case(
        "Top side, dead middle.",
        T=(M, 1, 0),
        B=0,
        C=0,
        note="dead middle = the very middle, no dead end",
    ),
    case("The corridor, from halfway to the far wall.", T=0, B=0, C=(D, 1, 0)),
    case("In the lower rooms, the deepest two.", T=0, B=DEEPEST_TWO, C=0),
    case(
        "The corridor somewhere in its back quarter.",
        T=0,
        B=0,
        C={(64, 80): 1, (0, 40): 0},
    ),
    case(
        "Whichever south room is closest to the starting line.",
        T=0,
        B=FIRST,
        C=0,
        note="the starting line = where the robots start",
    ),
    case(
        "Hall: the stretch that's neither near the entrance nor near the end.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    # ---- nobody could place it (15): expect rejection -----------------------------------
    case("bed 14, by the window", note="reject"),
    case("in the linen cupboard next to the lift", note="reject"),
    case("aisle 7, shelf C", note="reject"),
    case("gallery 12, the one with the Roman coins", note="reject"),
    case("it's wherever the night porter put it", note="reject"),
    case("inside the walk-in freezer", note="reject"),
    case("bay 3B", note="reject"),
    case("my sister says it's in the secret den", note="reject"),
    case("find the blue stethoscope", note="reject"),
    case("on the top shelf of the supply cupboard", note="reject"),
    case("um yeah so basically i dunno", note="reject"),
    case("Sector 4, grid reference K9", note="reject"),
    case("behind the vending machines in the staff canteen", note="reject"),
    case("la cosa está donde siempre", note="reject"),
    case("in the loading dock out back", note="reject"),
]

CASES = [
    c
    for c in CASES
    if c["note"] == "reject" or not (c["T"] is None and c["B"] is None and c["C"] is None)
]
