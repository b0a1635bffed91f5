# ruff: noqa
"""Audit 11: 200 new prior texts (held out: written against a frozen copy of commit a851ce3), expectations written before running.

The case format: ``_cases.py``. Run: ``python benchmarks/bench_prior_audit.py``.
"""

from _cases import AW, CO, D, DE, E, L, M, N, NE, NH, case  # noqa: F401

EAST = {0: 0, 1: 0, 2: 0, 4: 1, 5: 1}  # the east (far) half of one side's rooms
FAR1 = {0: 0, 1: 0, 2: 0, 5: 1}  # the very last room or two of a side


CASES = [
    # ---- terse / ordinary (30) ----------------------------------------------------------
    case("south wing, far end", T=0, B=(E, 1, 0), C=0, note="a wing = that side's rooms"),
    case("the north wing", T=1, B=0, C=0, note="a wing = that side's rooms"),
    case("labs on the lower side", T=0, B=1, C=0),
    case("the classrooms up top, back half", T=(D, 1, 0), B=0, C=0),
    case("offices by the lobby, either side", T=(N, 1, 0), B=(N, 1, 0), C=0),
    case("passage near the far end", T=0, B=0, C=(E, 1, 0)),
    case("hall, back stretch", T=0, B=0, C=(D, 1, 0)),
    case("upper offices only", T=1, B=0, C=0),
    case(
        "bottom labs toward the east",
        T=0,
        B={0: 0, 1: 0, 4: 1, 5: 1},
        C=0,
        note="east = the far end; room 2 or 3 not judged",
    ),
    case("rooms at the west end", T=(N, 1, 0), B=(N, 1, 0), C=0, note="west = the entrance end"),
    case("corridor, midway along", T=0, B=0, C=(M, 1, 0)),
    case("far-end offices on the top side", T=(E, 1, 0), B=0, C=0),
    case("entrance end of the hallway", T=0, B=0, C=(N, 1, 0)),
    case("lower classrooms, front half", T=0, B=(NH, 1, 0), C=0),
    case("somewhere along the passage", T=0, B=0, C=1),
    case("north labs, around the center", T=(M, 1, 0), B=0, C=0),
    case("bottom rooms, the deep end", T=0, B=FAR1, C=0, note="'the deep end' = the far end"),
    case("all the offices", T=1, B=1, C=0),
    case("just the hallway's middle third", T=0, B=0, C=(M, 1, 0)),
    case("side rooms on the north, midway down", T=(M, 1, 0), B=0, C=0),
    case("top rooms near the start of the corridor", T=(N, 1, 0), B=0, C=0),
    case(
        "deep end of the passage",
        T=0,
        B=0,
        C={(70, 80): 1, (0, 30): 0},
        note="deep or far end: the last stretch hot, the first third cold either way",
    ),
    case("any lab on the far side of the midpoint", T=(D, 1, 0), B=(D, 1, 0), C=0),
    case("the south side's last offices", T=0, B=(L, 1, 0), C=0),
    case("upper classrooms, east half", T=EAST, B=0, C=0),
    case("lobby end, bottom offices", T=0, B=(N, 1, 0), C=0),
    case("the hall and nowhere else", T=0, B=0, C=1),
    case("rooms south of the corridor, near the middle", T=0, B=(M, 1, 0), C=0),
    case("The lower wing, nearest the entrance.", T=0, B=(N, 1, 0), C=0),
    case("top offices and the hall", T=1, B=0, C=1),
    # ---- narrative (35) -----------------------------------------------------------------
    case(
        "I walked the whole length of the corridor to the top rooms at the far end and left the "
        "case there.",
        T=(E, 1, 0),
        B=0,
        C=0,
        note="the corridor was only walked through",
    ),
    case(
        "Maya carried the projector down the hallway and set it up in one of the south classrooms "
        "near the middle.",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "The courier dropped the parcel in the hall by the entrance at 8 this morning and nobody "
        "has moved it.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "Leo was on a video call in an upper office at the back all afternoon and came out "
        "without his headphones.",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "We had a workshop in the bottom labs, but the coffee break was in the hallway, and "
        "that's where I last had my pen.",
        T=0,
        B=None,
        C=1,
        note="the pen was last had in the hallway; the labs are only the story",
    ),
    case(
        "The robot vacuum started at the entrance, went down the hall and got stuck in one of "
        "the far north rooms.",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "My daughter lost her stuffed rabbit. She still had it when she lay down for a nap in one "
        "of the lower rooms by the lobby, and not when she woke up.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "The technician fixed the router in a north office near the end of the hall and forgot "
        "his screwdriver.",
        T=(E, 1, 0),
        B=0,
        C=0,
        note="a north office near the end (of the hall): the corridor frames it",
    ),
    case(
        "On Tuesday night someone knocked over the plant in the corridor, and the pot rolled all "
        "the way to the far end.",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "Grandpa's hearing aid fell out while he was sitting in a south room past the halfway "
        "point, waiting for his appointment.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "I parked my scooter in the corridor, walked into one of the top rooms near the entrance "
        "and left my helmet in there.",
        T=(N, 1, 0),
        B=0,
        C=0,
        note="the helmet is sought, not the scooter",
    ),
    case(
        "The students in the upper classrooms near the middle were doing an experiment and one of "
        "the beakers went missing.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Sofia came in at half past seven, hung her coat on a hook in the hall by the entrance, "
        "grabbed a coffee, and then took her laptop to one of the last bottom offices. It's the "
        "laptop we need.",
        T=0,
        B=(L, 1, 0),
        C=0,
        note="the coat is in the hall, the laptop in a last bottom office",
    ),
    case(
        "Last night the alarm tripped in the lower rooms near the back, and the guard thinks the "
        "stolen tablet was hidden there.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "The package came at noon. Reception signed for it and put it in an office on the south "
        "side, right by the entrance.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "The dog slipped its leash near the entrance and bolted down the corridor toward the far "
        "end.",
        T=None,
        B=None,
        C={(70, 80): 1, (0, 16): 0},
        note="it ran away from the entrance; whether it turned into a room is unknown",
    ),
    case(
        "Kenji was giving a demo in the north lab halfway down and his spare battery pack is gone.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "We moved the filing boxes out of the top rooms into the bottom rooms near the middle "
        "yesterday, and the folder was in one of them.",
        T=("le", 0.3),
        B=(M, 1, 0),
        C=0,
        note="the boxes left the top rooms",
    ),
    case(
        "I only went into the hallway to take a call; my notebook must still be on my desk in one "
        "of the bottom offices at the far end.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "At 3pm Dr. Weiss walked the hallway from the lobby to the far end and back, and "
        "somewhere on the way her phone slipped out of her pocket.",
        T=0,
        B=0,
        C=1,
    ),
    case(
        "The kids were in the bottom classrooms all morning, but the teacher collected the toys "
        "into a box and put it in the hall near the lobby.",
        T=0,
        B=("le", 0.3),
        C=(N, 1, 0),
        note="the toys were moved out of the classrooms",
    ),
    case(
        "Security camera 4 covers the north offices near the far end; it shows the cart rolling "
        "into one of them at 10:15.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "I was hunting for the cable in the bottom rooms for an hour before Pat told me it's in "
        "one of the top rooms near the middle.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Omar says he left the drill in the corridor, about halfway, next to the door of a south "
        "room.",
        T=0,
        B=0,
        C=(M, 1, 0),
        note="next to a door is still the corridor",
    ),
    case(
        "The delivery robot lost power on its way back from the far end, somewhere in the "
        "corridor past the midpoint.",
        T=0,
        B=0,
        C=(D, 1, 0),
    ),
    case(
        "Lina keeps her bike helmet in the first few lower rooms, the ones right by the entrance.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "Yesterday's cleaning crew emptied the top rooms and stacked everything in the corridor "
        "near the entrance, so it's probably there now.",
        T=("le", 0.3),
        B=0,
        C=(N, 1, 0),
        note="the top rooms were emptied",
    ),
    case(
        "The cat was seen at breakfast in the hallway but by lunch she had moved into a bottom "
        "room near the end, and she never leaves once she's settled.",
        T=0,
        B=(E, 1, 0),
        C=("le", 0.3),
        note="the hallway was where she was earlier",
    ),
    case(
        "We were setting up a poster session in the north rooms at the entrance end when the fire "
        "alarm went off, and the roll of posters was left behind.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "My friend and I were playing hide and seek, and I'm sure she's in one of the south "
        "rooms, but not the ones near the start.",
        T=0,
        B=(N, 0, 1),
        C=0,
    ),
    case(
        "A drone flew in through the open entrance, down the passage, and crashed somewhere deep "
        "in the building; we heard it hit a wall in a room.",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=0,
        note="in a room, deep; which side is not said",
    ),
    case(
        "Jamal, Tuesday, around 9: I put the spare keys in a drawer in one of the upper offices "
        "close to the entrance.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Where's the label printer? The intern spent the day labeling boxes in the corridor, then "
        "took it to a south lab at the back.",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="the corridor is where the intern worked, the printer went to the lab",
    ),
    case(
        "Our rover stopped answering after it entered the hallway; its last ping put it near the "
        "entrance, less than a quarter of the way in.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "Emma's reading glasses: she sat reading in a top room near the middle for most of the "
        "morning, then walked down the corridor to the far end to meet a colleague, and only "
        "noticed they were gone when she got home.",
        T=(M, 1, 0),
        B=0,
        C=None,
        note="the corridor walk is a possible place too: not judged",
    ),
    # ---- hedged and ranked (25) ---------------------------------------------------------
    case("80% the north offices, 20% the hallway", T=1, B=0, C=("le", 0.5)),
    case("mostly the south rooms, a small chance the corridor", T=0, B=1, C=("le", 0.7)),
    case(
        "60/40 between the hallway and the top rooms",
        T=None,
        B=0,
        C=1,
        note="the top rooms a bit lower than the hallway: how much is unclear",
    ),
    case(
        "Probably the deep top rooms, though the deep bottom rooms aren't out of the question.",
        T=(D, 1, 0),
        B=(D, None, 0),
        C=0,
        note="the deep bottom rooms second, lower",
    ),
    case(
        "I'd say nine times out of ten it's in the corridor.",
        T=("le", 0.3),
        B=("le", 0.3),
        C=1,
    ),
    case(
        "If I had to rank them: bottom rooms, corridor, top rooms.",
        T=("le", 0.4),
        B=1,
        C=("le", 0.7),
    ),
    case(
        "There's a small chance it's deep in the hallway, but most likely it's in a north room "
        "near the entrance.",
        T=(N, 1, 0),
        B=0,
        C=(D, None, 0),
        note="the deep hallway second, lower",
    ),
    case("the top rooms, and to a lesser extent the bottom rooms", T=1, B=("le", 0.7), C=0),
    case(
        "Most of my money is on the corridor's far end; some on the rooms at the far end.",
        T=(E, None, 0),
        B=(E, None, 0),
        C=(E, 1, 0),
    ),
    case("Either the south offices or the hallway, I genuinely can't say which.", T=0, B=1, C=1),
    case(
        "Likely the bottom rooms, unlikely but possible the top rooms, and not the corridor.",
        T=("le", 0.7),
        B=1,
        C=0,
    ),
    case(
        "It might be in the corridor, but I'd check the lower rooms at the back first.",
        T=0,
        B=(D, 1, 0),
        C=("le", 0.7),
    ),
    case(
        "Top rooms near the middle seem most likely; after them the corridor near the middle.",
        T=(M, 1, 0),
        B=0,
        C=(M, None, 0),
    ),
    case(
        "Hmm, hard to say. Perhaps the far end of the passage? Perhaps a top room there?",
        T=(E, 1, 0),
        B=0,
        C=(E, 1, 0),
        note="two equal guesses; 'there' = the far end",
    ),
    case(
        "Definitely in the bottom half of the building, most likely the rooms.",
        T=0,
        B=1,
        C=("le", 0.7),
        note="the south half of the corridor possible, lower",
    ),
    case(
        "Three quarters chance the upper rooms, the rest the lower rooms.", T=1, B=("le", 0.7), C=0
    ),
    case(
        "could be the hallway near the front, could be the rooms by the entrance, slightly "
        "favouring the hallway",
        T=(N, None, 0),
        B=(N, None, 0),
        C=(N, 1, 0),
    ),
    case(
        "Probably not in the corridor. Probably in a top room.",
        T=1,
        B=("le", 0.5),
        C=("le", 0.5),
    ),
    case(
        "The bottom rooms first, the corridor if that fails, the top rooms as a very last resort.",
        T=("le", 0.4),
        B=1,
        C=("le", 0.7),
    ),
    case(
        "I'm fairly sure it's the north offices at the far end, with a sliver of a chance it's "
        "the south ones at the far end.",
        T=(E, 1, 0),
        B=(E, None, 0),
        C=0,
    ),
    case("mostly the corridor, a bit the bottom rooms", T=0, B=("le", 0.7), C=1),
    case(
        "Odds are it's in the back half of the hallway; the front half is possible too but less "
        "so.",
        T=0,
        B=0,
        C={(56, 80): 1},
        note="the front half lower, not judged",
    ),
    case(
        "Best guess the south labs near the entrance; second guess the south labs near the end.",
        T=0,
        B={0: 1, 1: 1, 3: 0},
        C=0,
        note="the last south lab second, lower: not judged",
    ),
    case(
        "it's more likely in the hallway than in the north rooms, and more likely in the north "
        "rooms than in the south rooms",
        T=("le", 0.7),
        B=("le", 0.4),
        C=1,
    ),
    case(
        "There's maybe a 10% chance it's in a room at all; I'd bet on the corridor.",
        T=("le", 0.5),
        B=("le", 0.5),
        C=1,
    ),
    # ---- negated and already searched (25) ----------------------------------------------
    case("Swept the lower labs. Nothing.", T=1, B=0, C=1),
    case("The hallway is cleared, no luck there.", T=1, B=1, C=0),
    case("We've been through every north office and came up empty.", T=0, B=1, C=1),
    case(
        "Ruled out: the corridor and the far rooms on both sides.",
        T=(D, 0, 1),
        B=(D, 0, 1),
        C=0,
    ),
    case(
        "Not in the top rooms near the middle, not in the corridor.",
        T={0: 1, 2: 0, 3: 0, 5: 1},
        B=1,
        C=0,
    ),
    case("Nothing in the south offices near the lobby, Jo already looked.", T=1, B=(N, 0, 1), C=1),
    case("the corridor past the midpoint has been checked twice", T=1, B=1, C=(D, 0, 1)),
    case(
        "It's not anywhere on the bottom side.",
        T=1,
        B=0,
        C=None,
        note="whether the corridor's south half is ruled out is unclear",
    ),
    case(
        "No luck in the rooms at the entrance end, top or bottom.",
        T=(N, 0, 1),
        B=(N, 0, 1),
        C=1,
    ),
    case("We combed the hallway from end to end; zero.", T=1, B=1, C=0),
    case(
        "The robots already covered the upper rooms, all of them, and the south rooms near the "
        "far end.",
        T=0,
        B=(E, 0, 1),
        C=1,
    ),
    case("Don't waste a robot on the corridor; it isn't there.", T=1, B=1, C=0),
    case(
        "It's definitely not deep in the building.",
        T=(D, 0, 1),
        B=(D, 0, 1),
        C=(D, 0, 1),
    ),
    case("Everywhere except the hall.", T=1, B=1, C=0),
    case("Not by the entrance and not in any top room.", T=0, B=(N, 0, 1), C=(N, 0, 1)),
    case(
        "The north rooms at the back are empty and so is the corridor.",
        T=(D, 0, 1),
        B=1,
        C=0,
    ),
    case("Checked the bottom rooms, checked the hallway, nothing either time.", T=1, B=0, C=0),
    case("No need to revisit the lower offices, we cleared them yesterday.", T=1, B=0, C=1),
    case("Nope, not in the passage.", T=1, B=1, C=0),
    case(
        "The south side has been gone over with a fine-tooth comb.",
        T=1,
        B=0,
        C=None,
        note="the south side = the bottom rooms; the corridor's south half unclear",
    ),
    case(
        "Anywhere but the middle of the building.",
        T=(M, 0, 1),
        B=(M, 0, 1),
        C=(M, 0, 1),
    ),
    case(
        "Kim and Raj searched the first half of the hallway and found nothing.",
        T=1,
        B=1,
        C=(NH, 0, 1),
    ),
    case(
        "It can't be in the rooms, they're all locked, so search nowhere but the corridor.",
        T=0,
        B=0,
        C=1,
    ),
    case(
        "Nothing in the top rooms at the far end, and nothing in the bottom rooms at the far end "
        "either.",
        T=(E, 0, 1),
        B=(E, 0, 1),
        C=1,
    ),
    case("The upper offices were ruled out this morning.", T=0, B=1, C=1),
    # ---- corrections (20) ---------------------------------------------------------------
    case("corridor far end no sorry the near end", T=0, B=0, C=(N, 1, 0)),
    case("The top rooms, wait, no, the bottom rooms near the entrance.", T=0, B=(N, 1, 0), C=0),
    case("south offices by the lobby er I mean north offices by the lobby", T=(N, 1, 0), B=0, C=0),
    case(
        "It's deep in the hall. Hang on, I misremembered, it's in a lower room deep in.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "bottom rooms... no wait top rooms... no actually bottom rooms, final answer",
        T=0,
        B=1,
        C=0,
    ),
    case(
        "The hallway near the middle — sorry, typo, I meant the hallway near the end.",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "Check the north labs. Never mind, Jess found out it's in the corridor.",
        T=0,
        B=0,
        C=1,
    ),
    case("upper rooms middle, make that upper rooms far end", T=(E, 1, 0), B=0, C=0),
    case(
        "Correction to my last message: not the south rooms, the north rooms.",
        T=1,
        B=0,
        C=0,
    ),
    case(
        "It's in the corridor by the entrance, or no, rather by the far end.", T=0, B=0, C=(E, 1, 0)
    ),
    case(
        "the rooms on the left uh I mean on the north side",
        T=1,
        B=0,
        C=0,
        note="the correction settles which side",
    ),
    case(
        "Lower offices. Hmm, no. Upper offices near the back, that's right.",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "It was in the top rooms but someone moved it, so now the bottom rooms",
        T=("le", 0.3),
        B=1,
        C=0,
    ),
    case("deep in the corridor, no, i mean the deep top rooms", T=(D, 1, 0), B=0, C=0),
    case(
        "Scratch what I said about the hallway; the south rooms past the halfway point.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "near the entrance in the corridor uh no in the rooms near the entrance",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=0,
    ),
    case("The north rooms. Oops, south. South rooms near the middle.", T=0, B=(M, 1, 0), C=0),
    case("the hallway—not the hallway, the top rooms at the far end", T=(E, 1, 0), B=0, C=0),
    case(
        "I told you bottom rooms by the entrance, but I was thinking of the far end ones.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case("first half of the corridor, no, second half", T=0, B=0, C=(D, 1, 0)),
    # ---- typos, lowercase, txt-speak, non-native (20) -----------------------------------
    case("prolly the norht rooms", T=1, B=0, C=0, note="'norht' = north"),
    case("its def in the corrider", T=0, B=0, C=1),
    case("chekd the south rms alredy nothin there", T=1, B=0, C=1),
    case("lowwer rooms near teh end plz", T=0, B=(E, 1, 0), C=0),
    case("idk maybe hallway midle?", T=0, B=0, C=(M, 1, 0)),
    case(
        "The object it is in room of north side, far from entrance.",
        T=(AW, 1, 0),
        B=0,
        C=0,
        note="non-native: a north room far from the entrance",
    ),
    case(
        "Please to search the south rooms first and after the corridor.",
        T=0,
        B=1,
        C=0.5,
        note="non-native: 'and after' = and then",
    ),
    case("thing is in bottom room near of the start, i am sure", T=0, B=(N, 1, 0), C=0),
    case("ur robots shld go 2 the top rooms @ the back", T=(D, 1, 0), B=0, C=0),
    case("NOT THE CORRIDOR!!! rooms only", T=1, B=1, C=0),
    case("upper offfices by the entrence", T=(N, 1, 0), B=0, C=0),
    case("its in one of teh southern rooms past the middel", T=0, B=(D, 1, 0), C=0),
    case("corridor pls, towards da end", T=0, B=0, C=(E, 1, 0)),
    case(
        "He is lose his bag in the corridor, in middle part.",
        T=0,
        B=0,
        C=(M, 1, 0),
        note="non-native: he lost his bag in the middle of the corridor",
    ),
    case(
        "we didnt find nothing in top rooms",
        T=0,
        B=1,
        C=1,
        note="colloquial double negative: the top rooms were searched and are empty",
    ),
    case(
        "bottm rms r empty, try hallway thx",
        T=None,
        B=0,
        C=1,
        note="whether the top rooms stay possible is unclear",
    ),
    case("tpo rooms, far end", T=(E, 1, 0), B=0, C=0, note="'tpo' = top"),
    case("the north room's near the lobby", T=(N, 1, 0), B=0, C=0, note="stray apostrophe"),
    case(
        "Is in the rooms of down side, the ones more far.",
        T=0,
        B=(D, 1, 0),
        C=0,
        note="non-native: the bottom rooms, the farther ones",
    ),
    case(
        "hallway near entrance?? or the rooms their",
        T=(N, None, 0),
        B=(N, None, 0),
        C=(N, 1, 0),
        note="'their' = there: the rooms near the entrance, an equal or lower alternative",
    ),
    # ---- mixed / odd phrasing (15) ------------------------------------------------------
    case(
        "The far end. The north side.",
        T=(E, 1, 0),
        B=0,
        C=None,
        note="the second sentence refines the first; the corridor's north half unclear",
    ),
    case(
        "all but the last rooms",
        T=(NE, 1, 0),
        B=(NE, 1, 0),
        C=None,
        note="every room except the last ones; the corridor not said",
    ),
    case(
        "anywhere except the top side",
        T=0,
        B=1,
        C=None,
        note="whether the corridor's north half is excluded is unclear",
    ),
    case("It's in the bottom rooms. Only the ones past the middle.", T=0, B=(D, 1, 0), C=0),
    case("Back half, bottom side, in a room.", T=0, B=(D, 1, 0), C=0),
    case("Not the corridor — rooms — south — deep.", T=0, B=(D, 1, 0), C=0),
    case("The rooms. Top ones. Near where we came in.", T=(N, 1, 0), B=0, C=0),
    case(
        "Everything from the middle of the corridor onward, rooms included.",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=(D, 1, 0),
    ),
    case("Whichever bottom room is farthest from the robots.", T=0, B=(E, 1, 0), C=0),
    case("Hall first. Rooms never.", T=0, B=0, C=1),
    case(
        "In the lower rooms but closer to the end than to the middle.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "The north rooms, the entrance end, and the corridor in front of them.",
        T=(N, 1, 0),
        B=0,
        C=(N, 1, 0),
        note="the stretch of corridor in front of the near north rooms",
    ),
    case(
        "The top side and the corridor but only the back half of each.",
        T=(D, 1, 0),
        B=0,
        C=(D, 1, 0),
    ),
    case(
        "South offices. Not the first ones. Not the last ones either.",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "somewhere between the middle and the far end, in the hallway or any room along it",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=(D, 1, 0),
    ),
    # ---- not understandable / no place / counts (15): expect rejection ------------------
    case("in the kitchen next to the fridge", note="reject"),
    case("down the stairs, on the first landing", note="reject"),
    case("it's in the basement storage cage", note="reject"),
    case("Check the parking garage, level two.", note="reject"),
    case("lkjh poiu zxcv", note="reject"),
    case("Just find it, thanks.", note="reject"),
    case("it should be in the fifth office, counting from the entrance", note="reject"),
    case("room 4, bottom side", note="reject"),
    case("up on the roof by the antenna", note="reject"),
    case("behind the vending machines", note="reject"),
    case("I lost it somewhere, no idea where at all.", note="reject"),
    case("the usual spot", note="reject"),
    case("in the elevator lobby on floor 3", note="reject"),
    case("the second office you pass on the right", note="reject"),
    case("in the cafeteria, maybe under a table", note="reject"),
    # ---- free choice: phrasings a grammar may get wrong (15) ----------------------------
    case("the rooms across from the top rooms", T=0, B=1, C=0),
    case(
        "not far from the far end",
        T={0: 0, 1: 0, 5: 1},
        B={0: 0, 1: 0, 5: 1},
        C={(70, 80): 1, (0, 30): 0},
        note="'not far from' the far end = near it",
    ),
    case(
        "the bottom rooms rather than the top rooms, and the corridor rather than either",
        T=("le", 0.4),
        B=("le", 0.7),
        C=1,
        note="corridor first, bottom rooms second, top rooms third",
    ),
    case("the end of the corridor nearest the entrance", T=0, B=0, C=(N, 1, 0)),
    case("a room on the side opposite the bottom rooms, far end", T=(E, 1, 0), B=0, C=0),
    case(
        "It's in the last place you'd look: the hallway right by the entrance.",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="'the last place you'd look' is a saying, not the far end",
    ),
    case(
        "I doubt it's anywhere near the far end.",
        T=(E, 0, 1),
        B=(E, 0, 1),
        C=(E, 0, 1),
    ),
    case(
        "the top rooms, the far end first",
        T={5: 1},
        B=0,
        C=0,
        note="the nearer top rooms later, lower: not judged",
    ),
    case("bottom rooms and not the deep ones", T=0, B=(D, 0, 1), C=0),
    case(
        "halfway between the entrance and the middle of the corridor",
        T=0,
        B=0,
        C={(16, 26): 1, (50, 80): 0},
        note="a quarter of the way along: about column 21",
    ),
    case("the north rooms plus the whole corridor", T=1, B=0, C=1),
    case(
        "Start from the far end and work back toward the entrance, in the bottom rooms.",
        T=0,
        B={5: 1},
        C=0,
        note="an order over all the bottom rooms, far ones first: the near ones not judged",
    ),
    case("The top rooms are out, as is the corridor's far end.", T=0, B=1, C=(E, 0, 1)),
    case(
        "deep in the corridor but not in the corridor itself, in the bottom rooms",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "the left-hand rooms as you walk in",
        T=1,
        B=0,
        C=0,
        note="walking in from the entrance (facing east), the left is the north side",
    ),
]

CASES = [
    c
    for c in CASES
    if c["note"] == "reject" or not (c["T"] is None and c["B"] is None and c["C"] is None)
]
