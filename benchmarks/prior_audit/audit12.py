# ruff: noqa
"""Audit 12: 200 new prior texts (held out: written against a frozen copy of commit e11521e), expectations written before running.

The case format: ``_cases.py``. Run: ``python benchmarks/bench_prior_audit.py``.
"""

from _cases import AW, CO, D, DE, E, L, M, N, NE, NH, case  # noqa: F401

FAR_ONLY = {0: 0, 1: 0, 2: 0, 3: 0, 5: 1}  # the far rooms of a side; room 4 not judged


CASES = [
    # ---- terse / ordinary (35) ----------------------------------------------------------
    case("north side offices, east end", T=(E, 1, 0), B=0, C=0, note="east = the far end"),
    case("the south labs by where we came in", T=0, B=(N, 1, 0), C=0),
    case("hallway, front stretch", T=0, B=0, C=(N, 1, 0), note="front = the entrance end"),
    case("the upper wing, middle rooms", T=(M, 1, 0), B=0, C=0),
    case(
        "offices at the right-hand end",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=0,
        note="right = east = the far end; no side named",
    ),
    case(
        "lower side, past halfway",
        T=0,
        B=(D, 1, 0),
        C=None,
        note="whether the corridor's south half counts as the lower side is unclear",
    ),
    case("the passage by the lobby", T=0, B=0, C=(N, 1, 0)),
    case("far offices, both sides", T=(D, 1, 0), B=(D, 1, 0), C=0),
    case("hall, dead centre", T=0, B=0, C=(M, 1, 0), note="'dead centre' = right in the middle"),
    case("classrooms on the north, nearest the lobby", T=(N, 1, 0), B=0, C=0),
    case("the west end of the passage", T=0, B=0, C=(N, 1, 0), note="west = the entrance end"),
    case("the south classrooms, back end", T=0, B=(E, 1, 0), C=0, note="back end = far end"),
    case("the whole upper row", T=1, B=0, C=0, note="the upper row of rooms"),
    case("labs on any side, deep in", T=(D, 1, 0), B=(D, 1, 0), C=0),
    case("just the corridor near where we came in", T=0, B=0, C=(N, 1, 0)),
    case("each and every south room", T=0, B=1, C=0),
    case("top-side offices toward the lobby", T=(N, 1, 0), B=0, C=0),
    case(
        "the eastern stretch of the hall",
        T=0,
        B=0,
        C=(D, 1, 0),
        note="the east half of the corridor",
    ),
    case("bottom offices in the middle of the wing", T=0, B=(M, 1, 0), C=0),
    case(
        "the lobby area",
        T=(N, None, 0),
        B=(N, None, 0),
        C=(N, 1, 0),
        note="the lobby is the entrance end of the corridor; whether the rooms beside it count "
        "is unclear",
    ),
    case("upper rooms, far half", T=(D, 1, 0), B=0, C=0),
    case(
        "the south side rooms, first couple",
        T=0,
        B=(N, 1, 0),
        C=0,
        note="the first couple = the ones nearest the entrance",
    ),
    case("corridor only, any part of it", T=0, B=0, C=1),
    case("offices on both sides near the end of the hall", T=(E, 1, 0), B=(E, 1, 0), C=0),
    case("north classrooms past the middle", T=(D, 1, 0), B=0, C=0),
    case("the hallway between the lobby and the middle", T=0, B=0, C=(NH, 1, 0)),
    case("lower labs, not far from the entrance", T=0, B=(N, 1, 0), C=0),
    case(
        "Right end, top side.",
        T=(E, 1, 0),
        B=0,
        C=None,
        note="right = the far end; whether the corridor's north half is meant is unclear",
    ),
    case("the southern wing's far rooms", T=0, B=(D, 1, 0), C=0),
    case("rooms near the entry", T=(N, 1, 0), B=(N, 1, 0), C=0),
    case("the passage, around the halfway mark", T=0, B=0, C=(M, 1, 0)),
    case("bottom-side rooms at the very end", T=0, B=(E, 1, 0), C=0),
    case("the top offices closest to where we came in", T=(N, 1, 0), B=0, C=0),
    case("main hall, far stretch", T=0, B=0, C=(D, 1, 0)),
    case("South labs, deep.", T=0, B=(D, 1, 0), C=0),
    # ---- narrative (35) -----------------------------------------------------------------
    case(
        "Priya came in through the entrance, crossed the hallway and sat down in one of the north "
        "offices near the middle, where she took off her scarf. The scarf is what's missing.",
        T=(M, 1, 0),
        B=0,
        C=0,
        note="the hallway was only crossed",
    ),
    case(
        "The janitor found the keys lying in the corridor this morning and hung them up in a "
        "bottom office near the entrance.",
        T=0,
        B=(N, 1, 0),
        C=0,
        note="the keys were moved out of the corridor",
    ),
    case(
        "At the staff meeting in the top room at the far end, Hugo put his mug down and walked "
        "out without it.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The toddler ran from the lobby all the way down the hall and hid in one of the last rooms "
        "on the south side.",
        T=0,
        B=(L, 1, 0),
        C=0,
        note="the hall was run through",
    ),
    case(
        "We unloaded the van at the entrance; the boxes went into the upper rooms near the front, "
        "and the blue one is missing.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Around noon Ana ate her lunch in the corridor halfway down, and after that she went to "
        "her lab on the south side near the far end. Her badge is gone and she thinks she dropped "
        "it while eating.",
        T=0,
        B=None,
        C=(M, 1, 0),
        note="dropped while eating: the corridor's middle; the lab is only the story",
    ),
    case(
        "The robot arm prototype sat in a north lab by the entrance until Friday, when the team "
        "rolled it down to the south labs at the far end.",
        T=("le", 0.3),
        B=(E, 1, 0),
        C=0,
        note="moved out of the north lab",
    ),
    case(
        "My son's backpack: he still had it in the hallway at drop-off, then went to his "
        "classroom, one of the bottom ones in the middle. The teacher says it's not in the "
        "classroom.",
        T=0,
        B=0,
        C=1,
        note="the classroom is ruled out; the hallway is where it was last had",
    ),
    case(
        "A courier left a parcel at reception by the entrance, and somebody carried it off to one "
        "of the top offices at the back.",
        T=(D, 1, 0),
        B=0,
        C=0,
        note="moved away from reception",
    ),
    case(
        "Our cat Mochi always naps in the south rooms close to the lobby, and she hasn't been "
        "seen since breakfast.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "The inspector came in at nine, walked the entire corridor, spent an hour in a top room "
        "in the middle and left his clipboard somewhere in that room.",
        T=(M, 1, 0),
        B=0,
        C=0,
        note="the corridor was only walked",
    ),
    case(
        "During the fire drill everyone hurried out of the bottom offices and gathered in the "
        "hallway near the entrance; Ines is sure her phone fell out of her pocket while she was "
        "standing there.",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="'standing there' = the hallway near the entrance",
    ),
    case(
        "Tom was fixing a light at the far end of the hall. He left the ladder there but put his "
        "toolbox in the top room right beside it. We need the toolbox.",
        T=(E, 1, 0),
        B=0,
        C=0,
        note="the toolbox, not the ladder",
    ),
    case(
        "The balloon slipped out of a bottom room near the start and floated along the corridor "
        "towards the far end.",
        T=0,
        B=0,
        C=(D, 1, 0),
        note="it left the room and drifted away from the start",
    ),
    case(
        "Maria and Jun met in the north offices at the entrance end; then Jun went to the middle "
        "of the corridor to take a call and put his folder down on a bench there.",
        T=0,
        B=0,
        C=(M, 1, 0),
        note="the folder was put down in the corridor's middle",
    ),
    case(
        "The night guard heard a crash at 2am from one of the lower rooms past the midpoint, and "
        "in the morning the vase was gone.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "The students set their robot down in the hall by the lobby, drove it into the south "
        "classrooms in the middle and lost track of it there.",
        T=0,
        B=(M, 1, 0),
        C=0,
        note="it was driven out of the hall",
    ),
    case(
        "Someone borrowed the stapler from my office, a top room near the end, and I think they "
        "took it across to the bottom rooms near the end.",
        T=("le", 0.5),
        B=(E, 1, 0),
        C=0,
        note="moved, hedged: the office lower",
    ),
    case(
        "The kids' football bounced in through the entrance and rolled down the hallway, and it "
        "stopped just short of the middle.",
        T=0,
        B=0,
        C={(26, 36): 1, (60, 80): 0},
        note="just short of the middle: a little before column 40",
    ),
    case(
        "Dad dropped me off at the entrance, I went straight to the bottom labs at the far end "
        "and didn't go anywhere else, so my calculator has to be there.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "Yesterday the movers cleared out every south room and put the furniture in the north "
        "rooms at the back; the lamp we're looking for went with it.",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The printer jammed in the corridor near the middle, so Raj carried the stack of papers "
        "into a north office by the entrance to sort them. One page is missing.",
        T=(N, 1, 0),
        B=0,
        C=None,
        note="the page could have fallen in the corridor before the move",
    ),
    case(
        "Last seen: Friday, 4pm, in the hallway at the far end, leaning against the wall by the "
        "last south room.",
        T=0,
        B=0,
        C=(E, 1, 0),
        note="by a room's wall is still the hallway",
    ),
    case(
        "Elena searched for her ring in the top rooms for an hour, then remembered she had washed "
        "her hands in the bottom room nearest the entrance.",
        T=0,
        B={0: 1, 3: 0, 4: 0, 5: 0},
        C=0,
        note="the top rooms were searched; the bottom room nearest the entrance is room 0",
    ),
    case(
        "The drone's battery died halfway down the passage; it may have drifted into a room on "
        "either side before it came down.",
        T=(M, None, 0),
        B=(M, None, 0),
        C=(M, 1, 0),
        note="the rooms by the middle second, lower",
    ),
    case(
        "Ravi told me he stashed the spare projector in a bottom room, one of the far ones, "
        "before going on leave.",
        T=0,
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "We held the exam in the upper classrooms near the middle and the lower ones near the "
        "middle, and one of the exam papers has gone missing.",
        T=(M, 1, 0),
        B=(M, 1, 0),
        C=0,
    ),
    case(
        "My colleague took the laptop from the hall by the entrance to her desk in a south office "
        "halfway down, then went home.",
        T=0,
        B=(M, 1, 0),
        C=0,
        note="moved out of the hall",
    ),
    case(
        "The visitor asked for directions at the entrance and wandered down the corridor to the "
        "far end; the guide thinks she dropped her umbrella in the corridor on the way.",
        T=0,
        B=0,
        C=1,
        note="anywhere along the way, entrance to far end",
    ),
    case(
        "Two hours ago the delivery bot entered the building, turned into one of the top rooms "
        "right by the entrance, and it has been silent ever since.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Nadia spent the morning in her lab on the north side at the far end, had lunch in the "
        "corridor by the lobby, and spent the afternoon back in her lab. She had her notebook all "
        "afternoon and lost it sometime before she left.",
        T=(E, 1, 0),
        B=0,
        C=None,
        note="lost after the afternoon in the lab: the lab, or the way out along the corridor",
    ),
    case(
        "The bag was handed in at the front desk near the entrance, and later the receptionist "
        "moved it into a storage room on the south side right by the entrance.",
        T=0,
        B=(N, 1, 0),
        C=("le", 0.3),
        note="moved from the desk into the room",
    ),
    case(
        "Someone spilled coffee all over the corridor near the far end, and the cleaner took the "
        "wet rug into one of the top rooms there to dry. The rug is what we need.",
        T=(E, 1, 0),
        B=0,
        C=0,
        note="'there' = at the far end",
    ),
    case(
        "Carlos says he was in the bottom offices near the middle when his wallet went missing, "
        "but he also walked through the hallway twice.",
        T=0,
        B=(M, 1, 0),
        C=None,
        note="the hallway he passed through: possible, weight unclear",
    ),
    case(
        "The teacher locked the confiscated phones in a cabinet in one of the top classrooms "
        "near the entrance before going to lunch.",
        T=(N, 1, 0),
        B=0,
        C=0,
        note="'locked in' places them, it rules nothing out",
    ),
    # ---- hedged and ranked (25) ---------------------------------------------------------
    case(
        "Most likely the bottom rooms near the middle; failing that, the top rooms near the middle.",
        T=(M, None, 0),
        B=(M, 1, 0),
        C=0,
        note="the top middle rooms second, lower",
    ),
    case(
        "a long shot, but maybe the corridor by the entrance; the real bet is the top offices "
        "deep in",
        T=(D, 1, 0),
        B=0,
        C=(N, None, 0),
        note="the corridor near the entrance second, lower",
    ),
    case("I'd put 90% on the south labs and 10% on the hallway.", T=0, B=1, C=("le", 0.7)),
    case(
        "Chances are it's in the hall; if not, one of the north rooms.",
        T=("le", 0.7),
        B=0,
        C=1,
    ),
    case(
        "probably the upper rooms at the entrance end, possibly the lower ones at the entrance end",
        T=(N, 1, 0),
        B=(N, None, 0),
        C=0,
        note="the lower near rooms second, lower",
    ),
    case(
        "Highest odds: the far end of the corridor. Lower odds: the bottom rooms at the far end. "
        "Lowest: the top rooms.",
        T=("le", 0.5),
        B=(E, None, 0),
        C=(E, 1, 0),
        note="three ranks: the top rooms about a quarter",
    ),
    case(
        "Mostly in the north wing, though the south wing's a possibility.",
        T=1,
        B=("le", 0.7),
        C=0,
    ),
    case(
        "Could be anywhere in the corridor, but the back half is likelier.",
        T=0,
        B=0,
        C={(56, 80): 1},
        note="the front half possible, lower: not judged",
    ),
    case("Seventy-thirty, south offices over the corridor.", T=0, B=1, C=("le", 0.7)),
    case(
        "If I'm honest it's a coin flip between the top rooms and the bottom rooms.",
        T=1,
        B=1,
        C=0,
    ),
    case(
        "Search order: corridor near the lobby, then the rooms by the lobby, then everything else.",
        T=("le", 0.6),
        B=("le", 0.6),
        C=(N, 1, None),
        note="the near rooms second, everything else third",
    ),
    case(
        "a slim chance it's in the top rooms; much more likely it's deep in the hall",
        T=("le", 0.7),
        B=0,
        C=(D, 1, 0),
    ),
    case(
        "The bottom rooms are my first pick, the hallway my second, and I wouldn't bother with "
        "the top rooms.",
        T=0,
        B=1,
        C=("le", 0.7),
    ),
    case(
        "There's a decent chance it's in the hall, and a better chance it's in the top rooms near "
        "the far end.",
        T=(E, 1, 0),
        B=0,
        C=("le", 0.7),
    ),
    case(
        "Two options, equally good: the far bottom rooms or the near top rooms.",
        T=(N, 1, 0),
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "Top rooms: likely. Bottom rooms: unlikely. Corridor: no chance.",
        T=1,
        B=("le", 0.7),
        C=0,
        note="'unlikely' here is a low rank, 'no chance' rules out",
    ),
    case(
        "My hunch is the middle of the corridor, but a room off the middle wouldn't surprise me.",
        T=(M, None, 0),
        B=(M, None, 0),
        C=(M, 1, 0),
        note="the middle rooms, either side, second",
    ),
    case(
        "roughly 2 in 3 it's the north classrooms, otherwise the south ones",
        T=1,
        B=("le", 0.7),
        C=0,
    ),
    case(
        "Check the lower labs at the back first; if it's not there, the upper labs at the back.",
        T=(D, None, 0),
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "It's almost certainly in a room near where we came in, maybe a top one, maybe a bottom "
        "one.",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "Perhaps the corridor's far end, but my money's on the south rooms at the far end.",
        T=0,
        B=(E, 1, 0),
        C=(E, None, 0),
        note="the corridor's far end second",
    ),
    case(
        "Best bet the hallway, then the top offices, worst bet the bottom offices.",
        T=("le", 0.7),
        B=("le", 0.4),
        C=1,
    ),
    case(
        "Somewhat likely the top rooms deep in; very likely the bottom rooms deep in.",
        T=(D, None, 0),
        B=(D, 1, 0),
        C=0,
    ),
    case(
        "It's a toss-up between the corridor's far end and the rooms near the entrance.",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C={(70, 80): 1, (16, 34): 0},
        note="two equal places; the corridor's middle cold, its first stretch not judged",
    ),
    case(
        "Slight preference for the north offices over the south offices, and none at all for the "
        "corridor.",
        T=1,
        B=None,
        C=0,
        note="the south offices just below the north ones: how much is unclear",
    ),
    # ---- negated and already searched (25) ----------------------------------------------
    case("Already went through the south offices with a flashlight.", T=1, B=0, C=1),
    case("The bots have done the hallway; nothing turned up.", T=1, B=1, C=0),
    case("Forget the top rooms, they're clean.", T=0, B=1, C=1, note="clean = searched, nothing"),
    case(
        "No sign of it anywhere in the corridor or in the bottom rooms near the entrance.",
        T=1,
        B=(N, 0, 1),
        C=0,
    ),
    case(
        "Skip the far end, we've been down there.",
        T=(E, 0, 1),
        B=(E, 0, 1),
        C=(E, 0, 1),
    ),
    case("I looked high and low in the north labs. Zilch.", T=0, B=1, C=1),
    case("It isn't in any of the rooms.", T=0, B=0, C=1),
    case(
        "Whatever you do, don't bother with the hallway near the lobby, it was checked an hour ago.",
        T=1,
        B=1,
        C=(N, 0, 1),
    ),
    case(
        "Turned the lower classrooms upside down looking for it, no dice.",
        T=1,
        B=0,
        C=1,
        note="searched thoroughly, nothing",
    ),
    case("The rooms deep on the top side have been ticked off.", T=(D, 0, 1), B=1, C=1),
    case(
        "Not near the entrance, not in the middle.",
        T={0: 0, 1: 0, 2: 0, 3: 0, 5: 1},
        B={0: 0, 1: 0, 2: 0, 3: 0, 5: 1},
        C={(0, 16): 0, (36, 46): 0, (70, 80): 1},
        note="what is left is the far end; room 4 at the edge of 'the middle', not judged",
    ),
    case("Nobody found anything in the bottom rooms at the far end.", T=1, B=(E, 0, 1), C=1),
    case("Top offices: searched. Corridor: searched.", T=0, B=1, C=0),
    case("The hall has been swept end to end, and the north rooms too.", T=0, B=1, C=0),
    case(
        "We can cross off the south side.",
        T=1,
        B=0,
        C=None,
        note="the corridor's south half unclear",
    ),
    case(
        "The robots came back empty-handed from the upper rooms near the middle.",
        T=(M, 0, 1),
        B=1,
        C=1,
    ),
    case("it's not in the passage and not in the south labs", T=1, B=0, C=0),
    case(
        "Definitely not at the back of the building.",
        T=(D, 0, 1),
        B=(D, 0, 1),
        C=(D, 0, 1),
    ),
    case(
        "Eliminated: everything past the midpoint.",
        T=(D, 0, 1),
        B=(D, 0, 1),
        C=(D, 0, 1),
    ),
    case(
        "I've checked every room by the lobby, both sides, without finding it.",
        T=(N, 0, 1),
        B=(N, 0, 1),
        C=1,
    ),
    case("Leave the corridor alone, it's already been covered twice.", T=1, B=1, C=0),
    case("There is nothing in the hall nor in the top rooms.", T=0, B=1, C=0),
    case(
        "Don't send anyone to the bottom rooms deep in; Sam was just there.",
        T=1,
        B=(D, 0, 1),
        C=1,
        note="Sam was there = searched",
    ),
    case(
        "Struck out in the lower offices and at the far end of the corridor.",
        T=1,
        B=0,
        C=(E, 0, 1),
        note="struck out = searched, found nothing",
    ),
    case("Ran through all the north rooms already. Came up with nothing.", T=0, B=1, C=1),
    # ---- corrections (20) ---------------------------------------------------------------
    case(
        "the bottom rooms at the far end no the near end",
        T=0,
        B=(N, 1, 0),
        C=0,
        note="the correction keeps the bottom rooms",
    ),
    case("Hallway. No, hold on. The north offices by the lobby.", T=(N, 1, 0), B=0, C=0),
    case("deep in the top rooms wait i mean deep in the bottom rooms", T=0, B=(D, 1, 0), C=0),
    case(
        "It's in the middle of the corridor — scratch that — at the entrance end of the corridor.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "north rooms, I mean south rooms, I mean north rooms near the back",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case("The far top rooms. Sorry, I misspoke: the far bottom rooms.", T=0, B=(D, 1, 0), C=0),
    case(
        "corridor er actually the rooms off the corridor at the far end",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "upper offices correction lower offices correction upper offices near the middle",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "It's near the entrance... no, what am I saying, it's at the far end of the hall.",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case(
        "The south labs. Hmm, not quite: the south labs and the corridor in front of them.",
        T=0,
        B=1,
        C={(10, 60): 1},
        note="the correction adds the corridor along the south labs",
    ),
    case(
        "Bottom rooms near the end. Oh wait, it was the top rooms near the end, my bad.",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "hall by the lobby, no, hall by the far end, no, sorry, hall in the middle",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case(
        "I said the corridor before but I was wrong; it's the bottom classrooms.",
        T=0,
        B=1,
        C=0,
    ),
    case("the top rooms uh not the top rooms the corridor", T=0, B=0, C=1),
    case(
        "Check the south rooms near the entrance. Update: Jo says it's actually in the north rooms "
        "near the entrance.",
        T=(N, 1, 0),
        B=0,
        C=0,
        note="the update replaces the first place",
    ),
    case(
        "west end rooms... sorry, east end rooms",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=0,
        note="east end = the far end, both sides",
    ),
    case(
        "It's in the hallway, oh no wait, that was the other bag; this one's in a top room past "
        "the middle.",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Lower rooms at the back. No. Lower rooms at the front. Yes, the front.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "near the far end of the corridor – correction, in the rooms near the far end, north side "
        "only",
        T=(E, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "the bottom offices sorry the upper offices sorry the bottom offices i keep mixing them up "
        "bottom is right",
        T=0,
        B=1,
        C=0,
        note="'bottom is right' confirms; no right side",
    ),
    # ---- typos, lowercase, txt-speak, non-native (20) -----------------------------------
    case("norh rooms near teh lobby", T=(N, 1, 0), B=0, C=0, note="'norh' = north"),
    case("its prob in the hallwy somewhere in the midle", T=0, B=0, C=(M, 1, 0)),
    case("bottum offices at the far nd", T=0, B=(E, 1, 0), C=0, note="'nd' = end"),
    case(
        "pls chk coridor b4 the rooms",
        T=("le", 0.7),
        B=("le", 0.7),
        C=1,
        note="b4 = before: the corridor first, then the rooms",
    ),
    case(
        "thing shud b in 1 of the lowr rooms by the entrnce",
        T=0,
        B=(N, 1, 0),
        C=0,
        note="'1 of the' = one of the, no count",
    ),
    case(
        "I think is more probable in the corridor that in the rooms.",
        T=("le", 0.7),
        B=("le", 0.7),
        C=1,
        note="non-native: 'that' = than",
    ),
    case(
        "The object is staying in the rooms of the upper part, in the end of corridor.",
        T=(E, 1, 0),
        B=0,
        C=0,
        note="non-native: the top rooms at the corridor's far end",
    ),
    case("PROBABLY THE SOUTH LABS. NOT THE HALLWAY.", T=0, B=1, C=0),
    case(
        "omg its def not in the top rms, try the bottm ones",
        T=0,
        B=1,
        C=None,
        note="the corridor neither ruled out nor named",
    ),
    case(
        "Search please in the hall, in the part more close to the entry.",
        T=0,
        B=0,
        C=(N, 1, 0),
        note="non-native: the part of the hall nearest the entrance",
    ),
    case("nthng in the hall. chckd 2x", T=1, B=1, C=0, note="checked twice, nothing"),
    case("top rooms middl-ish i guess", T=(M, 1, 0), B=0, C=0),
    case("the roms in south, depp inside", T=0, B=(D, 1, 0), C=0, note="'depp' = deep"),
    case(
        "He has forget the keys in one office of north, near to the door of entrance.",
        T=(N, 1, 0),
        B=0,
        C=0,
        note="non-native: a north office near the entrance",
    ),
    case("corridr far end pls thx", T=0, B=0, C=(E, 1, 0)),
    case(
        "lookd evrywhere exept the rooms at the bak",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=0,
        note="everything else searched: only the back rooms are left",
    ),
    case(
        "It's maybe at bottom side rooms, the middle ones, I am not so sure.",
        T=0,
        B=(M, 1, 0),
        C=0,
    ),
    case("hallway!!!! near da front!!!", T=0, B=0, C=(N, 1, 0)),
    case(
        "upr offcs r empty, lwr offcs nxt",
        T=0,
        B=1,
        C=None,
        note="upper offices searched, the lower offices to be searched next",
    ),
    case(
        "In the corridor is not. In the rooms of up side it is.",
        T=1,
        B=0,
        C=0,
        note="non-native word order: not the corridor, the top rooms",
    ),
    # ---- refinements across sentences and lists (15) ------------------------------------
    case("Corridor. Second half. Right at the end, actually.", T=0, B=0, C=(E, 1, 0)),
    case("Offices. North side. The ones by the lobby.", T=(N, 1, 0), B=0, C=0),
    case("Bottom side: rooms only, middle stretch.", T=0, B=(M, 1, 0), C=0),
    case("Where? The hall. Which part? The far end.", T=0, B=0, C=(E, 1, 0)),
    case(
        "rooms - top - past the middle - not the very last one",
        T={0: 0, 1: 0, 4: 1, 5: 0},
        B=0,
        C=0,
        note="the top rooms past the middle except the last",
    ),
    case(
        "Top rooms. Deep ones. Actually both sides.",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=0,
        note="the deep rooms on both sides",
    ),
    case(
        "The corridor, then the rooms. Near the entrance for both.",
        T=(N, None, 0),
        B=(N, None, 0),
        C=(N, 1, 0),
        note="the near rooms second, lower",
    ),
    case("South. Labs. Back half.", T=0, B=(D, 1, 0), C=0),
    case(
        "It's in a room. A north one, I think. Close to where we came in.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "Bottom rooms, specifically the far ones, and of those the very end.",
        T=0,
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "List: 1) hallway middle 2) north rooms middle 3) south rooms middle",
        T=(M, None, 0),
        B=(M, None, 0),
        C=(M, 1, 0),
        note="ranked, all at the middle",
    ),
    case(
        "The passage. Not the whole thing, just the stretch near the lobby.",
        T=0,
        B=0,
        C=(N, 1, 0),
    ),
    case(
        "Rooms on both sides. Only the middle ones though. And the hall between them.",
        T=(M, 1, 0),
        B=(M, 1, 0),
        C=(M, 1, 0),
        note="the hall between the middle rooms",
    ),
    case(
        "Upper offices. Not the ones at the far end. Not the ones near the entrance either.",
        T={0: 0, 1: 0, 2: 1, 3: 1, 5: 0},
        B=0,
        C=0,
        note="the upper offices in between; room 4 not judged",
    ),
    case(
        "Where to look: the bottom rooms; within those, the ones nearest the lobby.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    # ---- not understandable / no place / building lacks it (15): expect rejection ------
    case("in the garden shed out back", note="reject"),
    case("on the third floor by the printers", note="reject"),
    case("Upstairs, in the attic.", note="reject"),
    case("It's wherever Bob put it.", note="reject"),
    case("asdf qwer ty", note="reject"),
    case("Check the restroom near the stairwell.", note="reject"),
    case("the seventh room on the left", note="reject"),
    case("two doors down from the copy room", note="reject"),
    case("Could be anywhere, honestly.", note="reject"),
    case("Please find my keys as soon as possible.", note="reject"),
    case("In the car park, by the blue van.", note="reject"),
    case("the rooms across the courtyard", note="reject"),
    case("hmm ??? !!!", note="reject"),
    case("under the stage in the auditorium", note="reject"),
    case("the third lab from the end on the south side", note="reject"),
    # ---- free choice: phrasings a grammar may get wrong (10) ----------------------------
    case(
        "the labs across the hall from the north offices",
        T=0,
        B=1,
        C=0,
        note="across the hall from the north side = the south side",
    ),
    case(
        "anywhere within a stone's throw of the entrance",
        T=(N, 1, 0),
        B=(N, 1, 0),
        C=(N, 1, 0),
    ),
    case(
        "not the corridor but the rooms along its far end",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=0,
    ),
    case(
        "the right-hand rooms as you walk in from the entrance",
        T=0,
        B=1,
        C=0,
        note="walking in facing east, the right is the south side",
    ),
    case(
        "everywhere the robots haven't been, which is just the bottom rooms",
        T=0,
        B=1,
        C=0,
    ),
    case(
        "the far side of the building from where we came in",
        T=(D, 1, 0),
        B=(D, 1, 0),
        C=(D, 1, 0),
        note="'far side' here is depth, not a side",
    ),
    case("the corridor, of all places", T=0, B=0, C=1, note="'of all places' is no 'everywhere'"),
    case(
        "the top rooms rather than the corridor, which has been checked",
        T=1,
        B=0,
        C=0,
    ),
    case("nearer the far end than the entrance, in the hallway", T=0, B=0, C=(D, 1, 0)),
    case(
        "the bottom rooms, leaving aside the ones near the lobby",
        T=0,
        B=(N, 0, 1),
        C=0,
    ),
]

CASES = [
    c
    for c in CASES
    if c["note"] == "reject" or not (c["T"] is None and c["B"] is None and c["C"] is None)
]
