# ruff: noqa
"""Audit 15: 200 new prior texts (held out: written against a frozen copy of commit 2ba7388), expectations written before running.

The case format: ``_cases.py``. Run: ``python benchmarks/bench_prior_audit.py``.
"""

from _cases import AW, CO, D, DE, E, L, M, N, NE, NH, case  # noqa: F401

FIRST = {0: 1, 3: 0, 4: 0, 5: 0}  # the one room by the entrance; rooms 1-2 not judged
EAST = {0: 0, 1: 0, 5: 1}  # the far part of one side's rooms; rooms 2-4 not judged
EACH_BUT_FIRST = {0: 0, 3: 1, 4: 1, 5: 1}  # every room but the one by the entrance; 1-2 not judged
NOT_FIRST3 = {0: 0, 1: 0, 2: 0, 3: 1, 4: 1, 5: 1}  # the first three rooms ruled out


def only(*rooms):
    """Exactly these rooms (by index 0..5) and no other room of that side."""
    return {i: (1 if i in rooms else 0) for i in range(6)}


CASES = [
    # ---- terse / ordinary (40) ----------------------------------------------------------
    case("one of the upper wards, no part of the corridor", T=1, B=0, C=0),
    case("the passage, far end, nowhere else", T=0, B=0, C=(E, 1, 0)),
    case("lower classrooms, second half of the building", T=0, B=(D, 1, 0), C=0),
    case("North wing labs, lobby end.", T=(N, 1, 0), B=0, C=0),
    case(
        "the aisle just in from the street door",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="the street door = the entrance; aisle = the corridor",
    ),
    case("every office along the south wall", T=0, B=1, C=0),
    case("the top row's end office, the very last one", T=(E, 1, 0), B=0, C=0),
    case("the corridor where it meets the lobby", T=0, B=0, C=(N, 1, 0)),
    case("south-side storerooms, centre", T=0, B=(M, 1, 0), C=0),
    case("Rooms on both sides; the hall itself is out.", T=1, B=1, C=0),
    case("corridor only — the deep part", T=0, B=0, C=(D, 1, 0)),
    case("meeting rooms up north, toward the back", T=(D, 1, 0), B=0, C=0),
    case(
        "the classrooms flanking the lobby end of the hall",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=0,
        note="the classrooms on both sides of the hall's near end, not the hall",
    ),
    case("lower row: the final pair of rooms", T=0, B=only(4, 5), C=0),
    case("both the passage and the offices on its north side", T=1, B=0, C=1),
    case("South lab wing — the half by the entrance.", T=0, B=(NH, 1, 0), C=0),
    case("east end of the aisle, nothing in the rooms", T=0, B=0, C=(E, 1, 0), note="east = far"),
    case(
        "south-side rooms at the western end",
        T=0,
        B=(N, 1, 0),
        C=0,
        note="west = the entrance end",
    ),
    case(
        "Hallway: the half you walk first.",
        T=0,
        B=0,
        C=(NH, 1, 0),
        note="walked first from the entrance = the nearer half",
    ),
    case("the upper patient rooms, middle of the ward", T=(M, 1, 0), B=0, C=0),
    case(
        "corridor, the part nearest the robots",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="the robots are at the start",
    ),
    case(
        "deep-lying rooms on either side of the hall",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=0,
    ),
    case("Bedrooms on the lower side, far end.", T=0, B=(E, 1, 0), C=0),
    case("inside one of the offices north of the hall", T=1, B=0, C=0),
    case(
        "the rooms that sit below the corridor on the map, mid-way along",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case("hall and lower rooms, entrance end", T=0, B=(N, 1, 0), C=(N, 1, 0)),
    case("Any top classroom.", T=1, B=0, C=0),
    case("east half of the passage", T=0, B=0, C=(D, 1, 0), note="east half = the far half"),
    case("top side, the pair of rooms in the middle", T=only(2, 3), B=0, C=0),
    case("the far-east offices, lower side", T=0, B=(E, 1, 0), C=0),
    case(
        "corridor floor between the central rooms",
        T=0,
        B=0,
        C=(M, 1, 0),
        note="between the central top and bottom rooms = the corridor's middle",
    ),
    case("storage bays along the southern side, deep inside", T=0, B=(D, 1, 0), C=0),
    case(
        "study rooms along the north, the second half",
        T=(D, 1, 0),
        B=0,
        C=0,
        note="the second half = the farther half",
    ),
    case(
        "The upper classrooms you reach first.",
        T=(N, 1, 0),
        B=0,
        C=0,
        note="reached first = nearest the entrance",
    ),
    case("mid-building rooms, upper and lower alike", T=(M, 1, 0), B=(M, 1, 0), C=0),
    case(
        "the innermost rooms, south side",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="innermost = farthest in from the entrance",
    ),
    case(
        "labs near the doorway we enter by, whichever row",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "corridor segment opposite the last rooms",
        T=0,
        B=0,
        C={(62, 70): 1, (0, 40): 0},
        note="the corridor between the last top and the last bottom room",
    ),
    case("north exam rooms, the first three you pass", T=only(0, 1, 2), B=0, C=0),
    case(
        "the deep south offices and the hall outside them",
        T=0,
        B=(D, 1, 0),
        C=(D, 1, 0),
    ),
    # ---- chatty and narrative (25) ------------------------------------------------------
    case(
        "The cleaner told me she saw it this morning on a desk in one of the north offices right "
        "by the lobby, and she didn't touch it.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Hi! So my daughter had her violin lesson in a classroom on the south side, roughly "
        "halfway down, and she came home without her bow. Could you look there?",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "Night porter here. I stopped at the very end of the passage to tie my shoe around two, "
        "put the hand radio down on the floor, and forgot to pick it up.",
        T=0,
        B=0,
        C=(E, 1, 0),
        note="'around two' is a time",
    ),
    case(
        "The security guard says he saw a student carry the projector remote into one of the "
        "upper classrooms past the middle, and nobody came out with it.",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "We had the team meeting in the big lab at the back on the bottom side. Jenny is sure "
        "she left her badge on the table there when we wrapped up.",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="which lab is 'the big one' is unknown: the back bottom rooms",
    ),
    case(
        "Our rover's last telemetry packet put it in the corridor a little past the entrance, "
        "then the link dropped.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "My son (he's seven) was playing hide and seek and swears he stuffed the remote behind a "
        "radiator in one of the top rooms closest to where you come in.",
        T=(N, 1, 0),
        B=0,
        C=0,
        note="'seven' is his age",
    ),
    case(
        "The nurse on the night shift did her last round in the wards below the corridor at the "
        "far end, and she's certain she set her pen light down on a bedside table in one of "
        "them.",
        T=0,
        B=(E, 1, 0),
        C=0,
        note="'last round' is a time, not the last room",
    ),
    case(
        "Long story short: the delivery guy wheeled the box in from the entrance, got confused, "
        "and left it in the hallway about two-thirds of the way down.",
        T=0,
        B=0,
        C={(48, 58): 1, (0, 30): 0},
        note="two-thirds of the way = around column 53",
    ),
    case(
        "Quick background: the robotics club meets in the lower room nearest the front doors, "
        "and that's where the spare battery pack lives. Nobody has moved it.",
        T=0,
        B=FIRST,
        C=0,
    ),
    case(
        "The cleaner said she saw it on the floor of the hallway, about in the middle, when she "
        "was mopping yesterday evening, but she left it there because it wasn't hers.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case(
        "So I walk in, turn into the first office on the north side to drop my coat, then go all "
        "the way down to the far end of the hall to the south lab where I work all day. My "
        "earbuds were in my coat pocket.",
        T=FIRST,
        B=0,
        C=0,
        note="the earbuds stayed with the coat in the first north office",
    ),
    case(
        "Eyewitness: a man in a grey hoodie walked in, went straight past the first few rooms, "
        "and ducked into a bottom room near the end of the corridor carrying the laptop.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "I work reception. A visitor waited on the bench in the hall just inside the entrance for "
        "twenty minutes and I'm pretty sure he left his umbrella leaning against it.",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="'twenty minutes' is a time",
    ),
    case(
        "The lab tech told me she put the calibration target in the top lab at the far end "
        "before she went on leave, so it should still be sitting there.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Dad here. The twins were running between the south classrooms at the near end, and one "
        "of them dropped a retainer case in one of those rooms.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "After the inspection, Mrs. Ortiz walked out of the north ward in the middle and noticed "
        "her glasses weren't on her nose anymore. She'd spent the whole afternoon in that ward.",
        T=(M, 1, 0),
        B=0,
        C=None,
        note="the ward in the middle; dropped on the way out along the corridor possible",
    ),
    case(
        "Building manager: the contractors were painting the south offices past the midpoint "
        "all week and the missing stepladder was last seen in there on Thursday.",
        T=0,
        B=(D, 1, 0),
        C=None,
        note="a stepladder may have been put out in the corridor",
    ),
    case(
        "Our postdoc ran the experiment in the corridor halfway along, then packed everything up "
        "and carried it to the lab at the very end on the top side. The tripod is missing and "
        "she's sure it went with the rest of the kit.",
        T=(E, 1, 0),
        B=0,
        C=0,
        note="the kit moved from the corridor to the last top lab",
    ),
    case(
        "Picture this: I come in, my phone rings, I pace up and down the first bit of the hallway "
        "for ten minutes, hang up, and my car keys are gone. Never went into a room.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "Mom keeps losing her hearing aid. Today she only visited her friend in the bottom room "
        "at the end of the corridor and the activity room right across from it on the top side.",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=None,
        note="the two rooms facing each other at the end; the walk along the corridor possible",
    ),
    case(
        "One of the interns says he saw the missing crate being pushed into a north-side "
        "storeroom somewhere near the middle. He didn't see which door.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Background: the robots start at the west door. Yesterday's test left a marker cone deep "
        "in the corridor, well past halfway, and nobody has picked it up.",
        T=0,
        B=0,
        C=(D, 1, 0),
        note="the west door is where the robots start, no place to search",
    ),
    case(
        "The sub teacher left a note: 'Attendance binder left in the last classroom on the south "
        "side, on the windowsill.'",
        T=0,
        B=(E, 1, 0),
        C=0,
        note="the one last south classroom",
    ),
    case(
        "I'm a volunteer at the clinic. A patient in one of the examination rooms on the north "
        "side, the ones just past the entrance, said her wallet fell out of her bag while she was "
        "on the exam table.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    # ---- hedged and ranked (30) ---------------------------------------------------------
    case(
        "Probably the south labs near the front, possibly the north labs near the front.",
        T=(N, None, 0),
        B=(N, 1, 0),
        C=0,
    ),
    case("Hallway first; failing that, every top room.", T=("le", 0.7), B=0, C=1),
    case(
        "I'd say 80 percent it's in the lower wards and 20 percent in the upper ones.",
        T=("le", 0.7),
        B=1,
        C=0,
    ),
    case(
        "Most likely the deep end of the corridor, with the far bottom rooms as a backup.",
        T=0,
        B=(D, None, 0),
        C={(70, 80): 1, (0, 30): 0},
        note="the deep end = the far end",
    ),
    case(
        "My gut says the upper offices in the middle; second guess, the hallway right outside "
        "them.",
        T=(M, 1, 0),
        B=0,
        C=(M, None, 0),
    ),
    case(
        "Bottom rooms before top rooms, and the corridor only as a last resort.",
        T=("le", 0.7),
        B=1,
        C=("le", 0.4),
    ),
    case("Fifty-fifty between the north classrooms and the south classrooms.", T=1, B=1, C=0),
    case(
        "There's a small chance it's in the passage, but I'd put my money on the north rooms "
        "beyond the middle.",
        T=(D, 1, 0),
        B=0,
        C=("le", 0.7),
    ),
    case(
        "Likely a room near the far end; which side, no idea.",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=("le", 0.5),
    ),
    case(
        "Start with the middle of the hall. Then the rooms on both sides of it. Then everything "
        "else.",
        T=("le", 0.7),
        B=("le", 0.7),
        C={(34, 46): 1},
        note="the hall's middle, then the middle rooms, then the rest",
    ),
    case(
        "Top side more likely than bottom side, and forget the hall.",
        T=1,
        B=("le", 0.7),
        C=0,
    ),
    case(
        "Check the bottom rooms at the lobby end. If nothing's there, move on to the corridor's "
        "far end.",
        T=0,
        B=(N, 1, 0),
        C=(E, None, 0),
    ),
    case(
        "Could be the middle rooms up top, could be the middle rooms down below; equally likely "
        "either way.",
        T=(M, 1, 0),
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "The hall is possible, the south rooms are more likely, the north rooms are very unlikely.",
        T=("le", 0.4),
        B=1,
        C=("le", 0.7),
    ),
    case("Two-to-one odds on the upper labs over the corridor.", T=1, B=0, C=("le", 0.7)),
    case(
        "I'd look in the rooms toward the back first — top or bottom — and then work back toward "
        "the entrance through the hallway.",
        T=(D, 1, None),
        B=(D, 1, None),
        C=("le", 0.7),
        note="the back rooms first, the hallway next; the near rooms unclear",
    ),
    case(
        "Probably in a bottom room. If not, probably a top room. The corridor is the least likely "
        "place.",
        T=("le", 0.7),
        B=1,
        C=("le", 0.5),
    ),
    case(
        "South wing far end is my top pick; the south wing middle is a close runner-up.",
        T=0,
        B=EAST,
        C=0,
        note="the middle south rooms second, lower",
    ),
    case(
        "Maybe the hallway near the entrance, maybe the first rooms on the north side — I can't "
        "decide.",
        T=(N, 1, 0),
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "Most of the team votes for the corridor past the middle; one person thinks it's in a top "
        "room near there.",
        T=(D, None, 0),
        B=0,
        C=(D, 1, 0),
        note="the deep top rooms second, lower",
    ),
    case(
        "Go to the far south rooms. Should it not be there, try the far north rooms, then the end "
        "of the hall.",
        T=(D, None, 0),
        B=(D, 1, 0),
        C=(E, None, 0),
    ),
    case("30% top rooms, 70% bottom rooms.", T=("le", 0.7), B=1, C=0),
    case(
        "It's in the corridor, I think toward the entrance, but it could be anywhere along it.",
        T=0,
        B=0,
        C=(N, 1, None),
        note="the whole corridor, its entrance end first",
    ),
    case(
        "Priority: 1) north offices at the back 2) south offices at the back 3) hallway.",
        T=(D, 1, 0),
        B=(D, None, 0),
        C=("le", 0.4),
    ),
    case(
        "If I had to bet, the lower classrooms nearest the lobby; a distant second would be the "
        "hall by the lobby.",
        T=0,
        B=(N, 1, 0),
        C=(N, None, 0),
    ),
    case(
        "Check the rooms at the end of the building, but if those are empty check the ones in the "
        "middle.",
        T=EAST,
        B=EAST,
        C=0,
        note="the end rooms first, the middle rooms second",
    ),
    case(
        "Not sure, but I lean toward the passage over the rooms.",
        T=("le", 0.7),
        B=("le", 0.7),
        C=1,
    ),
    case(
        "Best guess: upper classrooms, any of them. Outside chance: the hallway near the far end.",
        T=1,
        B=0,
        C=(E, None, 0),
    ),
    case(
        "Either the first stretch of corridor or the top room right at the entrance — the former "
        "more likely.",
        T={3: 0, 4: 0, 5: 0},
        B=0,
        C=(N, 1, 0),
        note="the top room at the entrance second, lower",
    ),
    case(
        "Odds are it's somewhere deep, rooms or corridor, though the far top rooms are the "
        "likeliest of those.",
        T=(D, 1, 0),
        B=(D, None, 0),
        C=(D, None, 0),
    ),
    # ---- negated and already searched (30) ----------------------------------------------
    case("The passage has been gone over twice; it's not there.", T=1, B=1, C=0),
    case("We cleared every lower ward last night.", T=1, B=0, C=1),
    case("Not in any of the north rooms past the middle.", T=(D, 0, 1), B=1, C=1),
    case("Nobody's allowed in the south labs, so rule them out.", T=1, B=0, C=1),
    case(
        "It isn't anywhere near the front door.",
        T=(N, 0, 1),
        B=(N, 0, 1),
        C=(N, 0, 1),
    ),
    case(
        "The robots already covered the corridor and both rooms by the entrance.",
        T=EACH_BUT_FIRST,
        B=EACH_BUT_FIRST,
        C=0,
        note="both rooms = the top and the bottom room at the entrance",
    ),
    case("Search anywhere but the hallway.", T=1, B=1, C=0),
    case("Everything on the top side is empty, corridor included.", T=0, B=1, C=0),
    case(
        "Don't send the robots into the far rooms; we looked there an hour ago.",
        T=(D, 0, 1),
        B=(D, 0, 1),
        C=1,
    ),
    case(
        "Only the top rooms near the middle are still unchecked.",
        T=(M, 1, 0),
        B=0,
        C=0,
        note="everything else was checked",
    ),
    case(
        "The south offices between the entrance and the middle came up empty.",
        T=1,
        B=(NH, 0, 1),
        C=1,
    ),
    case("I've personally walked the entire hall. Nothing.", T=1, B=1, C=0),
    case(
        "Not the corridor, not the north offices, not the south offices near the lobby.",
        T=0,
        B=(N, 0, 1),
        C=0,
    ),
    case(
        "It's certainly not at the far end — the far end has been locked for months.",
        T=(E, 0, 1),
        B=(E, 0, 1),
        C=(E, 0, 1),
    ),
    case(
        "Checked: upper classrooms. Checked: hallway. Remaining: everything else.",
        T=0,
        B=1,
        C=0,
    ),
    case(
        "There's no way it ended up in a room; it's too heavy to carry.",
        T=0,
        B=0,
        C=1,
    ),
    case(
        "Scratch the bottom rooms at the far end off the list.",
        T=1,
        B=(E, 0, 1),
        C=1,
        note="scratch X off the list = rule X out, not a correction",
    ),
    case(
        "We went through the near half of the building with a fine-tooth comb.",
        T=(NH, 0, 1),
        B=(NH, 0, 1),
        C=(NH, 0, 1),
    ),
    case(
        "The cleaner was in all the north-side rooms this morning and would have spotted it.",
        T=0,
        B=1,
        C=1,
        note="she would have seen it: the north rooms are ruled out",
    ),
    case("Avoid the middle of the passage, it's been searched.", T=1, B=1, C=(M, 0, 1)),
    case(
        "It can't be in the hallway and it can't be in the upper rooms.",
        T=0,
        B=1,
        C=0,
    ),
    case(
        "We looked everywhere on the south side except the very last room.",
        T=1,
        B=only(5),
        C=None,
        note="whether the corridor's south half was searched is unclear",
    ),
    case(
        "The north offices by the lobby were locked all day; skip those.",
        T=(N, 0, 1),
        B=1,
        C=1,
    ),
    case(
        "No trace of it in the rooms off the middle of the corridor.",
        T=(M, 0, 1),
        B=(M, 0, 1),
        C=1,
    ),
    case(
        "Don't look in the corridor. Don't look in the south rooms either.",
        T=1,
        B=0,
        C=0,
    ),
    case(
        "Forget the east end, both the rooms and the hallway.",
        T=(E, 0, 1),
        B=(E, 0, 1),
        C=(E, 0, 1),
        note="east = the far end",
    ),
    case(
        "Team A swept the first three rooms on each side; team B the whole hall.",
        T=NOT_FIRST3,
        B=NOT_FIRST3,
        C=0,
        note="'team A/B' are names",
    ),
    case(
        "It's definitely not in the upper rooms near the end, and the lower rooms near the end "
        "are clear too.",
        T=(E, 0, 1),
        B=(E, 0, 1),
        C=1,
    ),
    case(
        "Nothing's in the corridor. Nothing's in the south rooms past halfway.",
        T=1,
        B=(D, 0, 1),
        C=0,
    ),
    case(
        "Every room has been checked; the only place left is the hallway near the far end.",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    # ---- corrected mid-sentence (20) ----------------------------------------------------
    case(
        "upper labs by the entrance — hang on, lower labs by the entrance",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "It's deep in the hallway. Hmm, no, actually it's near the start of the hallway.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case("the south ward at the far end, er, the north ward at the far end", T=(E, 1, 0), B=0, C=0),
    case(
        "middle of the passage; sorry, I meant the middle rooms on the top side",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Corridor. Wait, not the corridor — the rooms right off it near the lobby, bottom side.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case("first half of the south rooms... no, the second half", T=0, B=(D, 1, 0), C=0),
    case(
        "It's in a top office, or rather, it was, but then someone moved it into the hall by the "
        "far end.",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "near the entrance in the top rooms; my mistake, near the middle",
        T=(M, 1, 0),
        B=0,
        C=0,
        note="the correction keeps the top rooms",
    ),
    case("Bottom rooms. No! Top rooms. Definitely top.", T=1, B=0, C=0),
    case(
        "The hall outside the last bottom room, or actually inside that room.",
        T=0,
        B=(E, 1, 0),
        C=None,
        note="'or actually' corrects to the room; whether the hall stays as an alternative is "
        "unclear",
    ),
    case(
        "all the rooms on the north side, oh wait, only the ones past the middle",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case("top offices? no — bottom ones, near the far end", T=0, B=(E, 1, 0), C=0),
    case(
        "I told the first robot 'corridor' but I was wrong, it's the upper wards by the lobby.",
        T=(N, 1, 0),
        B=0,
        C=0,
        note="'first robot' counts robots",
    ),
    case(
        "the far end of the hall — sorry, I keep saying far end, I mean the entrance end.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "South labs in the middle. Correction, north labs in the middle. Correction to the "
        "correction: south.",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "Bottom rooms near the front. Actually make it all the bottom rooms, not just the front "
        "ones.",
        T=0,
        B=1,
        C=0,
    ),
    case(
        "the corridor by the middle rooms, no wait, the corridor at the very end",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "It was in the north classroom at the back, but Tom says he already took it to the south "
        "classroom at the back.",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="moved: the back south classroom",
    ),
    case("lower rooms deep in; um, not deep, halfway", T=0, B=(M, 1, 0), C=0),
    case(
        "Try the upper rooms. Ugh, ignore me, I meant the whole corridor.",
        T=0,
        B=0,
        C=1,
    ),
    # ---- typos, txt-speak, non-native English (25) --------------------------------------
    case("lowr wards by teh lobby plz", T=0, B=(N, 1, 0), C=0),
    case("halwy, rite in the midle", T=0, B=0, C=(M, 1, 0), note="rite = right, i.e. exactly"),
    case("its in 1 of the nrth offises past haflway", T=(D, 1, 0), B=0, C=0),
    case("the corridr, furthst from the entrnce", T=0, B=0, C=(E, 1, 0)),
    case("pls chek bttm clasrooms 1st, then uppr", T=("le", 0.7), B=1, C=0),
    case("NOT IN HALL. ROOMS ONLY. SOUTH ONES.", T=0, B=1, C=0),
    case(
        "the object it is in room of north side, near of the end of corridor",
        T=(E, 1, 0),
        B=0,
        C=0,
        note="non-native: a north room near the corridor's end",
    ),
    case(
        "I think is in the corridor, in the part more far",
        T=0,
        B=0,
        C=(D, 1, 0),
        note="non-native: the farther part of the corridor",
    ),
    case(
        "rooms of the under side, in the middle of them",
        T=0,
        B=(M, 1, 0),
        C=0,
        note="non-native: under side = bottom",
    ),
    case(
        "we have search already the rooms up, please go in the rooms down",
        T=0,
        B=1,
        C=0,
        note="non-native: the top rooms searched, go to the bottom rooms",
    ),
    case(
        "srry idk exactly, prob sth offices nr the end", T=0, B=(E, 1, 0), C=0, note="sth = south"
    ),
    case("corridoor neer entrence, 100%", T=0, B=0, C=(N, 1, 0)),
    case("the rooms of top, all of them, not corridor", T=1, B=0, C=0),
    case(
        "in hallway befor the middel, not after",
        T=0,
        B=0,
        C=(NH, 1, 0),
    ),
    case("chekd da hal n top rms, nothin. try botm", T=0, B=1, C=0),
    case("deffo one of the lobby-end offices, north side", T=(N, 1, 0), B=0, C=0),
    case(
        "is not in corridor, is not in the rooms of north. Only rest the south rooms.",
        T=0,
        B=1,
        C=0,
        note="non-native: only the south rooms remain",
    ),
    case("thr bottm rooms at teh back of the bilding", T=0, B=(D, 1, 0), C=0),
    case(
        "the lab on the bottom side, the last one, at finish of the hallway",
        T=0,
        B=(E, 1, 0),
        C=0,
        note="non-native: the last bottom lab",
    ),
    case("maybe top rooms in middle?? or corridor middle?? dunno", T=(M, 1, 0), B=0, C=(M, 1, 0)),
    case(
        "Ofice on north, the one more close of entrance",
        T=FIRST,
        B=0,
        C=0,
        note="non-native: the north office closest to the entrance",
    ),
    case(
        "its in the haalway somwhere twds the end, def not in a room",
        T=0,
        B=0,
        C={(70, 80): 1, (0, 30): 0},
        note="twds = towards",
    ),
    case(
        "Dear team, please kindly to search in the classrooms of south part, firstly the ones "
        "near to entrance.",
        T=0,
        B=(N, 1, None),
        C=0,
        note="non-native: the south classrooms, the near ones first",
    ),
    case("uppr rms, bak half, ASAP!!!", T=(D, 1, 0), B=0, C=0),
    case(
        "robot shud go down the coridor all the way 2 the end n check there",
        T=None,
        B=None,
        C=(E, 1, 0),
        note="the corridor's end; whether the rooms at the end count is unclear",
    ),
    # ---- depth in varied words (15) -----------------------------------------------------
    case("the back third of the hallway", T=0, B=0, C=(D, 1, 0)),
    case("top rooms, the ones halfway along", T=(M, 1, 0), B=0, C=0),
    case("the near half of the lower wing", T=0, B=(NH, 1, 0), C=0),
    case("corridor, anywhere beyond the midpoint", T=0, B=0, C=(D, 1, 0)),
    case("bottom offices right at the far tip of the building", T=0, B=(E, 1, 0), C=0),
    case("the north rooms just a few steps from where we enter", T=(N, 1, 0), B=0, C=0),
    case("the hallway, about as far from the robots as you can get", T=0, B=0, C=(E, 1, 0)),
    case("south labs somewhere between the middle and the back", T=0, B=(D, 1, 0), C=0),
    case(
        "the rooms in the front quarter, both rows",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=0,
        note="the front quarter = the first two rooms of each side",
    ),
    case(
        "top classrooms, not quite at the end but close",
        T={0: 0, 1: 0, 2: 0, 4: 1},
        B=0,
        C=0,
        note="the room before the last; whether the last one counts is unclear",
    ),
    case(
        "the passage, well short of the halfway mark",
        T=0,
        B=0,
        C={(0, 16): 1, (40, 80): 0},
    ),
    case("in the depths of the north wing", T=(D, 1, 0), B=0, C=0),
    case("the farthest reaches of the south side", T=0, B=(E, 1, 0), C=0),
    case(
        "hall, the robots' end of it",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="the robots are at the entrance end",
    ),
    case(
        "south rooms, the further two-thirds",
        T=0,
        B=(AW, 1, 0),
        C=0,
        note="all but the third nearest the entrance",
    ),
    # ---- nobody could place it (15): expect rejection -----------------------------------
    case("in the server room on the mezzanine", note="reject"),
    case("right where I had it yesterday", note="reject"),
    case("inside the second filing cabinet", note="reject"),
    case("room B-117", note="reject"),
    case("near the big potted fern", note="reject"),
    case("in the chapel across the street", note="reject"),
    case("I don't know, you tell me.", note="reject"),
    case("zxq wvvt plorb", note="reject"),
    case("It's a small silver key on a green lanyard.", note="reject"),
    case("check the loading bay around back", note="reject"),
    case("somewhere on the fifth floor", note="reject"),
    case("in the locker with the broken hinge", note="reject"),
    case("in the supply closet behind reception", note="reject"),
    case("hmm let me think", note="reject"),
    case("beside the emergency exit sign", note="reject"),
]

CASES = [
    c
    for c in CASES
    if c["note"] == "reject" or not (c["T"] is None and c["B"] is None and c["C"] is None)
]
