# ruff: noqa
"""Audit 13: 200 new prior texts (held out: written against a frozen copy of commit aac2e52), expectations written before running.

The case format: ``_cases.py``. Run: ``python benchmarks/bench_prior_audit.py``.
"""

from _cases import AW, CO, D, DE, E, L, M, N, NE, NH, case  # noqa: F401

EAST = {0: 0, 1: 0, 5: 1}  # the east (far) part of one side's rooms; rooms 2-4 not judged


CASES = [
    # ---- terse / ordinary (40) ----------------------------------------------------------
    case("ward rooms on the north side", T=1, B=0, C=0),
    case("south bays near the doors we came in by", T=0, B=(N, 1, 0), C=0),
    case("upper galleries, far end", T=(E, 1, 0), B=0, C=0, note="galleries = rooms"),
    case("the bit of corridor at the entrance", T=0, B=0, C=(N, 1, 0)),
    case("the back lower offices", T=0, B=(D, 1, 0), C=0),
    case("the halfway point of the hallway", T=0, B=0, C=(M, 1, 0)),
    case("rooms at the back, both rows", T=(D, 1, 0), B=(D, 1, 0), C=0),
    case("the north labs nearest the front door", T=(N, 1, 0), B=0, C=0),
    case("passageway, far stretch", T=0, B=0, C=(D, 1, 0)),
    case("any room on the south side past the middle", T=0, B=(D, 1, 0), C=0),
    case("The top row, first couple of rooms.", T=(N, 1, 0), B=0, C=0),
    case("corridor plus the bottom rooms", T=0, B=1, C=1),
    case(
        "Everything on the upper side.",
        T=1,
        B=0,
        C=None,
        note="whether the corridor's north half counts is unclear",
    ),
    case("storerooms at the far end, lower side", T=0, B=(E, 1, 0), C=0),
    case("patient rooms, south wing, middle section", T=0, B=(M, 1, 0), C=0),
    case("the main corridor just inside the entry doors", T=0, B=0, C=(N, 1, 0)),
    case("every single bottom room", T=0, B=1, C=0),
    case("top side, the deep rooms", T=(D, 1, 0), B=0, C=0),
    case("east wing offices, top", T=EAST, B=0, C=0, note="east = the far end"),
    case(
        "the hallway's opening stretch",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="the opening stretch = the first stretch from the entrance",
    ),
    case("lab rooms on the bottom, halfway down", T=0, B=(M, 1, 0), C=0),
    case("north and south rooms by the entrance", T=(N, 1, 0), B=(N, 1, 0), C=0),
    case("nowhere except the hall", T=0, B=0, C=1),
    case("deep down the corridor", T=0, B=0, C=(D, 1, 0)),
    case("the rooms up top closest to the start", T=(N, 1, 0), B=0, C=0),
    case("upper cubicles in the back half", T=(D, 1, 0), B=0, C=0, note="cubicles = rooms"),
    case("lower side rooms, west end", T=0, B=(N, 1, 0), C=0, note="west = the entrance end"),
    case("Far-end rooms, north.", T=(E, 1, 0), B=0, C=0),
    case("the centre rooms, top and bottom", T=(M, 1, 0), B=(M, 1, 0), C=0),
    case("corridor and rooms, far half", T=(D, 1, 0), B=(D, 1, 0), C=(D, 1, 0)),
    case("any of the rooms, but not the hallway", T=1, B=1, C=0),
    case("south offices in the half closest to the entrance", T=0, B=(NH, 1, 0), C=0),
    case("the hallway end farthest from the entrance", T=0, B=0, C=(E, 1, 0)),
    case("the rooms lining the corridor's far end", T=(E, 1, 0), B=(E, 1, 0), C=0),
    case("the stretch of hall outside the middle rooms", T=0, B=0, C=(M, 1, 0)),
    case("The southern rooms, near end.", T=0, B=(N, 1, 0), C=0, note="near end = entrance end"),
    case("upper wing, every room", T=1, B=0, C=0),
    case("examination rooms along the bottom, by the entrance", T=0, B=(N, 1, 0), C=0),
    case("North-side rooms, the last ones.", T=(L, 1, 0), B=0, C=0),
    case(
        "the main aisle, near the front",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="warehouse user: the main aisle = the corridor; the front = the entrance end",
    ),
    # ---- narrative (35) -----------------------------------------------------------------
    case(
        "Night shift: at 3am I wheeled the IV pump out of a north patient room by the entrance "
        "and parked it in the corridor halfway down. Now nobody can find it.",
        T=("le", 0.3),
        B=0,
        C=(M, 1, 0),
        note="moved out of the room into the corridor's middle",
    ),
    case(
        "Jamal, our shift lead, was counting pallets in the south bays at the far end around six, "
        "and his scanner hasn't turned up since.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "The school group had lunch in the hallway near the entrance, then the teacher took them "
        "into the top galleries in the middle. A little girl lost her glove during lunch.",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="lost during lunch, before the galleries",
    ),
    case(
        "After the conference call in the north office halfway down, Dr. Okafor walked straight "
        "out through the entrance. His reading glasses are still in that office.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Our cleaning robot started at the entrance, went down the corridor and died somewhere in "
        "the far bottom rooms; the app shows its last position there.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "My son Leo (he's six) was playing hide and seek; he ran past all the top rooms and hid in "
        "the last room on the bottom side.",
        T=0,
        B=(L, 1, 0),
        C=0,
        note="'six' is his age; he only ran past the top rooms",
    ),
    case(
        "Yesterday a visitor put a small bag down in the middle of the hall, and this morning it "
        "was gone; the cleaners took it to a lost-property cupboard in a south room near the "
        "entrance.",
        T=0,
        B=(N, 1, 0),
        C=("le", 0.3),
        note="moved out of the hall",
    ),
    case(
        "Kofi borrowed the torque wrench at ten, used it in the top storeroom near the far end, "
        "and says he brought it back to the bench in the corridor by the entrance.",
        T=None,
        B=0,
        C=(N, 1, 0),
        note="where he says he returned it; the storeroom only if he is wrong",
    ),
    case(
        "The driver stacked the boxes in the corridor past the halfway point, and later Mei moved "
        "all of them into the north rooms there. We need the box with the gloves.",
        T=(D, 1, 0),
        B=0,
        C=("le", 0.3),
        note="'there' = past the halfway point; all moved out of the corridor",
    ),
    case(
        "I was mopping the bottom rooms near the middle when I set my earbuds down. After that I "
        "only did the top rooms near the entrance.",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "Professor Lind lectured in a lower room at the far end this morning, then held office "
        "hours in a top room by the entrance; he still had the USB stick at office hours.",
        T=(N, 1, 0),
        B=0,
        C=None,
        note="he had it after the lecture; the way out is possible",
    ),
    case(
        "The patient in the south room right at the end of the hall keeps hiding the TV remote, "
        "probably somewhere in his own room.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "Two students were testing a drone in the corridor near the middle; it clipped the "
        "ceiling and dropped into one of the north rooms close by.",
        T=(M, 1, 0),
        B=0,
        C=0,
        note="'close by' = by the corridor's middle",
    ),
    case(
        "Last week we moved the display cases from the bottom galleries up to the top galleries "
        "at the back, and the key for the cases went with them.",
        T=(D, 1, 0),
        B=0,
        C=0,
        note="'up to' is a move, the key is with the cases now",
    ),
    case(
        "At shift change the night nurse left the medication cart in the hallway at the far end, "
        "and the day nurse says it hasn't moved.",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "Dana swears she hung the forklift keys on the hook inside the last north storeroom "
        "before her break.",
        T=(L, 1, 0),
        B=0,
        C=0,
        note="'before her break' is a time",
    ),
    case(
        "Around midnight the camera caught the cat slipping out of a top room near the entrance "
        "and trotting down the hallway to the other end, where it vanished into one of the bottom "
        "rooms.",
        T=("le", 0.3),
        B=(E, 1, 0),
        C=0,
        note="the other end = the far end; the bottom rooms there",
    ),
    case(
        "Grandpa came for the open day, sat on the bench in the middle of the corridor for an "
        "hour, then toured all the top rooms. He thinks he left his cane on the bench.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case(
        "The lab manager stored the spare batteries in the lower labs furthest from the entrance, "
        "but someone may have moved them into the corridor outside.",
        T=0,
        B=(E, 1, 0),
        C=(E, None, 0),
        note="the corridor outside those labs, hedged: lower",
    ),
    case(
        "Ms Alvarez's class did the science fair in the bottom rooms around the middle; "
        "afterwards the kids carried everything to the hallway near the entrance for pickup. A "
        "volcano model is missing.",
        T=0,
        B=None,
        C=(N, 1, 0),
        note="carried to the hallway; left behind at the fair is possible",
    ),
    case(
        "Security log: 22:10 radio last used by the guard in the corridor at the far end. 22:30 "
        "guard reports it missing.",
        T=0,
        B=0,
        C=(E, 1, 0),
        note="the times are no places",
    ),
    case(
        "Sven the intern was told to put the spare monitors in a south office near the middle, "
        "but he put them in a north office near the middle instead.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "My daughter dropped her stuffed rabbit somewhere between the front door and the middle "
        "of the hallway.",
        T=0,
        B=0,
        C=(NH, 1, 0),
    ),
    case(
        "The plumber worked in all the bottom rooms this morning and in the top rooms in the "
        "afternoon. He lost his level in the morning.",
        T=0,
        B=1,
        C=None,
        note="lost while working the bottom rooms; the walk between them unclear",
    ),
    case(
        "Last Tuesday the robotics club left their demo robot charging in the corridor just past "
        "the entrance; on Wednesday someone wheeled it into a top room at the far end.",
        T=(E, 1, 0),
        B=0,
        C=("le", 0.3),
    ),
    case(
        "The porter took a wheelchair from the lobby, went down the corridor, and left it outside "
        "one of the south rooms deep in the ward.",
        T=0,
        B=0,
        C=(D, 1, 0),
        note="outside a room = in the corridor by it",
    ),
    case(
        "Hannah says she had her ID badge when she walked into the north offices at the near "
        "end, and didn't have it when she left them.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The coffee machine technician visited every room on the upper side, and he remembers "
        "using his screwdriver last in the room at the very end.",
        T=(E, 1, 0),
        B=0,
        C=0,
        note="'last' is a time here",
    ),
    case(
        "A parcel arrived for the warehouse office; the lead signed for it at the entrance and "
        "put it down in the corridor right there.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "We held the audit in the south rooms in the first half of the building and the "
        "stocktake in the north rooms past the middle; the auditor's calculator went missing "
        "during the audit.",
        T=0,
        B=(NH, 1, 0),
        C=0,
    ),
    case(
        "Mr Petrov, in a top room near the middle, sleepwalked at 2am and came back without his "
        "slippers; he never goes anywhere but the corridor.",
        T=0,
        B=0,
        C={(34, 46): 1},
        note="not in his room; the corridor, surely by his room, the rest of it unclear",
    ),
    case(
        "Kai dropped the badge reader while jogging the whole hallway from the entrance to the "
        "far end.",
        T=0,
        B=0,
        C=1,
    ),
    case(
        "This morning the lab manager locked the cabinet key in a drawer of the bottom lab by the "
        "entrance, and nobody has touched it since.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "Before opening, Rosa set the donation box in the hall halfway along; at closing it was "
        "gone, and a guard had seen a man carry a box into the top galleries near the far end.",
        T=(E, 1, 0),
        B=0,
        C=None,
        note="probably carried off; the hall's middle possible, weight unclear",
    ),
    case(
        "Ellie drove her rover from the start down the corridor, turned left into a room halfway "
        "down and lost the signal.",
        T=(M, 1, 0),
        B=0,
        C=0,
        note="driving east from the start, left is north",
    ),
    # ---- hedged and ranked (25) ---------------------------------------------------------
    case("probably the south ward rooms, otherwise the corridor", T=0, B=1, C=("le", 0.7)),
    case(
        "top rooms near the far end, or maybe the bottom rooms near the far end",
        T=(E, 1, 0),
        B=(E, None, 0),
        C=0,
        note="the bottom far rooms second, lower",
    ),
    case(
        "I'm 80% sure it's deep in the corridor; 20% it's in a room near the entrance.",
        T=(N, None, 0),
        B=(N, None, 0),
        C=(D, 1, 0),
    ),
    case(
        "Go for the hall first, after that the north rooms, and the south rooms only as a last "
        "resort.",
        T=("le", 0.7),
        B=("le", 0.4),
        C=1,
    ),
    case(
        "It might be in the lower galleries, but I'd say the upper ones are more likely.",
        T=1,
        B=("le", 0.7),
        C=0,
    ),
    case(
        "Either the corridor's middle or one of the middle rooms, hard to say which.",
        T=(M, 1, 0),
        B=(M, 1, 0),
        C=(M, 1, 0),
    ),
    case(
        "My best guess is the south offices at the back; second guess the north offices at the "
        "back.",
        T=(D, None, 0),
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "There's an outside chance it's in the hallway near the start, but most likely the top "
        "rooms.",
        T=1,
        B=0,
        C=(N, None, 0),
        note="'an outside chance' is a small one, not the outside",
    ),
    case("Safer to bet on the south rooms than on the north ones.", T=("le", 0.7), B=1, C=0),
    case(
        "check the far corridor, and if it's not there try the last rooms on either side",
        T=(L, None, 0),
        B=(L, None, 0),
        C=(D, 1, 0),
    ),
    case(
        "Most likely the north offices by the lobby; the ones in the middle are possible too.",
        T={0: 1, 5: 0},
        B=0,
        C=0,
        note="the middle north offices second, lower",
    ),
    case("Possibly the corridor, possibly the bottom rooms, no real preference.", T=0, B=1, C=1),
    case(
        "Three guesses in order: south rooms near the entrance, the corridor near the entrance, "
        "north rooms near the entrance.",
        T=(N, None, 0),
        B=(N, 1, 0),
        C=(N, None, 0),
    ),
    case(
        "Could be the top rooms. Could also be the hall. The bottom rooms, not so much.",
        T=1,
        B=("le", 0.7),
        C=1,
        note="'not so much': unlikely, perhaps ruled out",
    ),
    case(
        "Fifty-fifty between the rooms at the back and the corridor at the back.",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=(D, 1, 0),
    ),
    case(
        "It's more likely than not in the corridor, though a north room near the middle is a fair "
        "shout.",
        T=(M, None, 0),
        B=0,
        C=1,
    ),
    case(
        "Not sure, but I'd lean toward the lower offices over by the far end.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "prioritise the deep top rooms, then the deep bottom rooms, then the corridor",
        T=(D, 1, 0),
        B=(D, None, 0),
        C=("le", 0.4),
    ),
    case("It could well be in the south rooms halfway down.", T=0, B=(M, 1, 0), C=0),
    case(
        "Probably in a room. If I had to choose a side, the top.",
        T=1,
        B=("le", 0.7),
        C=0,
    ),
    case(
        "Unlikely to be the corridor; much more likely the bottom rooms near the middle.",
        T=0,
        B=(M, 1, 0),
        C=("le", 0.6),
    ),
    case(
        "The odds favour the hall near the far end, with the upper rooms there a distant second.",
        T=(E, None, 0),
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "Start with the north side rooms, then the south side rooms, then the hallway last.",
        T=1,
        B=("le", 0.7),
        C=("le", 0.4),
    ),
    case(
        "Somewhere near the entrance, I reckon, maybe in the corridor or maybe in the rooms right "
        "there.",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=(N, 1, 0),
    ),
    case("I'd say 60 percent bottom rooms, 40 percent top rooms.", T=("le", 0.8), B=1, C=0),
    # ---- negated and already searched (25) ----------------------------------------------
    case("The night team cleared every room on the bottom side.", T=1, B=0, C=1),
    case("Nothing in the corridor, we walked it twice with torches.", T=1, B=1, C=0),
    case("The top rooms near the lobby have been gone through.", T=(N, 0, 1), B=1, C=1),
    case("Don't waste time on the hallway.", T=1, B=1, C=0),
    case(
        "Not in the rooms at the far end, and not in the corridor.",
        T=(NE, 1, 0),
        B=(NE, 1, 0),
        C=0,
    ),
    case(
        "Can't be in the south storerooms, they've been sealed since Monday.",
        T=1,
        B=0,
        C=1,
    ),
    case("Rule out the middle rooms on both sides.", T=(M, 0, 1), B=(M, 0, 1), C=1),
    case(
        "Our robots already mapped and searched the whole back half.",
        T=(D, 0, 1),
        B=(D, 0, 1),
        C=(D, 0, 1),
    ),
    case(
        "The bottom rooms near the end and the top rooms near the end came up empty.",
        T=(E, 0, 1),
        B=(E, 0, 1),
        C=1,
    ),
    case("It's definitely not anywhere in the north wing.", T=0, B=1, C=1),
    case(
        "We've done the corridor near the start; the rest is untouched.",
        T=1,
        B=1,
        C=(N, 0, 1),
    ),
    case("Nope, not the hall. Not the upper rooms either.", T=0, B=1, C=0),
    case("The guard did her rounds through every room and found nothing.", T=0, B=0, C=1),
    case(
        "No need to check the far end of the corridor, I just came from there.",
        T=1,
        B=1,
        C=(E, 0, 1),
    ),
    case("excluding the south rooms near the entrance", T=1, B=(N, 0, 1), C=1),
    case(
        "It's not in a north room and it's not near the entrance.",
        T=0,
        B=(AW, 1, 0),
        C=(AW, 1, 0),
    ),
    case(
        "The top galleries were closed all day so nothing got in there, and the bottom galleries "
        "were searched this morning.",
        T=0,
        B=0,
        C=1,
    ),
    case("Everything but the corridor has been searched.", T=0, B=0, C=1),
    case(
        "We searched all the rooms past the middle, top and bottom.",
        T=(D, 0, 1),
        B=(D, 0, 1),
        C=1,
    ),
    case(
        "Not the last rooms.",
        T=(L, 0, 1),
        B=(L, 0, 1),
        C=1,
        note="the corridor's end is not a room",
    ),
    case(
        "Sara double-checked the hallway between the entrance and the middle. Nothing.",
        T=1,
        B=1,
        C=(NH, 0, 1),
    ),
    case(
        "Never in the corridor; it's a lab sample, so it's in a lab, but not the top labs, those "
        "are offices now.",
        T=0,
        B=1,
        C=0,
    ),
    case(
        "Skip anything near the front door.",
        T=(N, 0, 1),
        B=(N, 0, 1),
        C=(N, 0, 1),
    ),
    case("The south side is done, the corridor is done.", T=1, B=0, C=0),
    case(
        "No trace in the lower rooms by the middle or at the far end.",
        T=1,
        B={0: 1, 2: 0, 3: 0, 5: 0},
        C=1,
        note="what is left of the lower rooms: those near the entrance; room 4 not judged",
    ),
    # ---- corrections (20) ---------------------------------------------------------------
    case(
        "north rooms by the entrance — no wait, south rooms by the entrance",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case("hall far end, sorry I mean hall middle", T=0, B=0, C=(M, 1, 0)),
    case(
        "It's in the top offices. Actually no, the corridor outside them.",
        T=0,
        B=0,
        C={(10, 60): 1},
        note="the corridor along the top offices, i.e. along its length",
    ),
    case(
        "The bottom galleries deep in... correction, the bottom galleries near the entrance.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "try the corridor. hmm, no. try the rooms at the far end instead",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "Upper rooms, not lower. Wait, reverse that.",
        T=0,
        B=1,
        C=0,
        note="reversed: the lower rooms, not the upper",
    ),
    case("Deep in the south rooms. Sorry, not deep, the middle.", T=0, B=(M, 1, 0), C=0),
    case("The last top room — no, I tell a lie, the last bottom room.", T=0, B=(L, 1, 0), C=0),
    case("Corridor near the entrance, oops, I meant near the far end.", T=0, B=0, C=(E, 1, 0)),
    case(
        "I said top rooms earlier; ignore that, it's the bottom rooms at the back.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "west side rooms, no, east side rooms, north only",
        T=EAST,
        B=0,
        C=0,
        note="east = the far part; north only",
    ),
    case(
        "the hallway. Let me rephrase: the hallway and the bottom rooms.",
        T=0,
        B=1,
        C=1,
    ),
    case(
        "it's in a north room near the middle, hang on, Jess says near the end",
        T=(E, 1, 0),
        B=0,
        C=0,
        note="Jess corrects the depth, the north room stays",
    ),
    case("bottom offices, far end. Er, top offices. Far end still.", T=(E, 1, 0), B=0, C=0),
    case(
        "Rooms near the middle... actually the corridor near the middle, not the rooms.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case("South rooms. Oh, my mistake, everything EXCEPT the south rooms.", T=1, B=0, C=1),
    case(
        "the corridor at the far end, or rather the rooms on both sides of it there",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=0,
        note="'or rather' corrects, it is no alternative",
    ),
    case(
        "Top rooms, the near ones. No — the top rooms in general, I'm not sure which.",
        T=1,
        B=0,
        C=0,
    ),
    case(
        "It's not in the corridor. Sorry, I mean it IS in the corridor, not the rooms.",
        T=0,
        B=0,
        C=1,
    ),
    case(
        "lower labs in the middle, wait no, further along than that",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="further along than the middle = past it",
    ),
    # ---- typos, txt-speak, lowercase, non-native (20) -----------------------------------
    case("south rooms rite by the entrnace", T=0, B=(N, 1, 0), C=0),
    case(
        "its in teh corrdor, way at the back i think",
        T=0,
        B=0,
        C={(70, 80): 1, (0, 30): 0},
    ),
    case(
        "u check top rms 1st then hall",
        T=1,
        B=0,
        C=("le", 0.7),
        note="'1st' = first, an order, no room count",
    ),
    case("lost my fone in da middle of hallway lol", T=0, B=0, C=(M, 1, 0)),
    case(
        "The key is in the room of south, in the end of the corridor, I think so.",
        T=0,
        B=(E, 1, 0),
        C=0,
        note="non-native: a south room at the corridor's far end",
    ),
    case(
        "please search firstly in the up rooms, after in the down rooms",
        T=1,
        B=("le", 0.7),
        C=0,
        note="non-native: up = top, down = bottom; top first",
    ),
    case(
        "no corridor. it is inside the rooms of the top, close of the entry",
        T=(N, 1, 0),
        B=0,
        C=0,
        note="non-native: not the corridor; the top rooms near the entrance",
    ),
    case("NORTH ROOMS MIDDLE PLEASE HURRY", T=(M, 1, 0), B=0, C=0),
    case("smwhere deep in the sotuh offices", T=0, B=(D, 1, 0), C=0),
    case("hallwya near teh begining", T=0, B=0, C=(N, 1, 0)),
    case("chekd all nrth rooms nothin there", T=0, B=1, C=1),
    case(
        "i thnk its in the bttm rooms but not the far ones",
        T=0,
        B=(D, 0, 1),
        C=0,
    ),
    case(
        "the object stay in corridor, more near to the finish of it",
        T=0,
        B=0,
        C={(70, 80): 1, (0, 30): 0},
        note="non-native: the finish = the far end",
    ),
    case(
        "lowr rms, middel-ish, mayb a bit further",
        T=0,
        B={0: 0, 3: 1},
        C=0,
        note="the middle lower rooms or a little deeper",
    ),
    case(
        "its somewher in hall, no in rooms",
        T=0,
        B=0,
        C=1,
        note="non-native: 'no in rooms' = not in the rooms",
    ),
    case(
        "top offics by da entrence 4 sure",
        T=(N, 1, 0),
        B=0,
        C=0,
        note="'4 sure' = for sure, no count",
    ),
    case(
        "Is more possible in the rooms of down part, less possible in corridor.",
        T=0,
        B=1,
        C=("le", 0.7),
    ),
    case("corridoor end, the far one!!", T=0, B=0, C=(E, 1, 0)),
    case("alredy did the bottm rooms, nada", T=1, B=0, C=1, note="did = searched"),
    case(
        "in the rooms what are in the north, in the center",
        T=(M, 1, 0),
        B=0,
        C=0,
        note="non-native: the north rooms in the middle",
    ),
    # ---- refinements across sentences (10) ----------------------------------------------
    case("South side. Rooms, not the hall. Toward the entrance.", T=0, B=(N, 1, 0), C=0),
    case(
        "Look in the corridor. The far half of it. Especially the very end.",
        T=0,
        B=0,
        C=(D, 1, 0),
    ),
    case(
        "Top rooms. Middle ones. Maybe one further in.",
        T={0: 0, 2: 1, 3: 1},
        B=0,
        C=0,
        note="the room after the middle ones possible, lower",
    ),
    case("It's in a room. Not a top one. And not at the far end.", T=0, B=(NE, 1, 0), C=0),
    case(
        "The hallway. Near the entrance. On second thought, the rooms right there too.",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=(N, 1, 0),
    ),
    case(
        "North wing. The back rooms. Probably the one right at the end.",
        T={0: 0, 1: 0, 2: 0, 5: 1},
        B=0,
        C=0,
    ),
    case(
        "Corridor first. Then the rooms. Only the ones near the middle, though.",
        T=(M, None, 0),
        B=(M, None, 0),
        C={(34, 46): 1},
        note="the middle rooms second; whether the corridor is only its middle is unclear",
    ),
    case("Where did it go? Bottom side. How deep? Past halfway.", T=0, B=(D, 1, 0), C=0),
    case(
        "All the rooms near the entrance. Top ones more than bottom ones.",
        T=(N, 1, 0),
        B=(N, None, 0),
        C=0,
        note="the bottom near rooms lower",
    ),
    case(
        "Hallway. Not the entrance end. Not the far end either. Somewhere in between.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    # ---- not understandable / no place / building lacks it (15): expect rejection ------
    case("by the lifts on the second floor", note="reject"),
    case("where I always leave it", note="reject"),
    case("The boiler room in the basement.", note="reject"),
    case("find the defibrillator asap", note="reject"),
    case("qwertyuiop zxcv", note="reject"),
    case("It's behind the vending machine by the stairs.", note="reject"),
    case("office number five", note="reject"),
    case("3 rooms down from the kitchen", note="reject"),
    case("no clue, sorry", note="reject"),
    case("out on the loading dock behind the building", note="reject"),
    case("in the bike shed", note="reject"),
    case("it's blue and about this big", note="reject"),
    case("?!?! .. --", note="reject"),
    case("in the second cubicle from the window", note="reject"),
    case("Test test, is this thing on?", note="reject"),
    # ---- free choice (10) ---------------------------------------------------------------
    case(
        "the rooms on your left as you walk in from the entrance",
        T=1,
        B=0,
        C=0,
        note="walking in facing east, the left is the north side",
    ),
    case(
        "the opposite end of the corridor from where the robots start",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "the rooms facing the bottom rooms",
        T=1,
        B=0,
        C=0,
        note="across the corridor: the top rooms",
    ),
    case(
        "wherever is furthest from the robots",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=(E, 1, 0),
        note="the robots are at the start: the far end of everything",
    ),
    case(
        "the hallway, but only the half without the robots in it",
        T=0,
        B=0,
        C=(D, 1, 0),
        note="the robots are at the start: the far half",
    ),
    case(
        "not the bottom rooms, not the top rooms, so what's left",
        T=0,
        B=0,
        C=1,
        note="what's left is the corridor",
    ),
    case(
        "the rooms directly across the corridor from the south rooms at the far end",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "top rooms, on the entrance side of the halfway mark",
        T=(NH, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "the corridor, or any room opening onto it near the entrance",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C={(0, 16): 1},
        note="whether 'near the entrance' also narrows the corridor is unclear",
    ),
    case(
        "top rooms at either end of the corridor",
        T=(CO, 1, 0),
        B=0,
        C=0,
        note="the first and the last top rooms",
    ),
]

CASES = [
    c
    for c in CASES
    if c["note"] == "reject" or not (c["T"] is None and c["B"] is None and c["C"] is None)
]
