# ruff: noqa
"""Audit 7: ~150 new prior texts, expectations written BEFORE running.

Each case: text, and per part T (top rooms), B (bottom rooms), C (corridor) one of
  - a number v: the mean over the whole part must be v (+-0.1)
  - (profile, hot, cold): the rooms / corridor bands of that depth profile must be `hot`,
    those of the opposite depth `cold` (None: not judged); see PROFILES in run.py
  - a dict {room index 0..5: v} (rooms) or {(col0, col1): v} (corridor bands)
  - None: not judged.
Rooms are indexed 0..5 by depth (cols 2, 14, 26, 38, 50, 62); the entrance is at col 2.
"""


def case(text, T=None, B=None, C=None, note=""):
    return dict(text=text, T=T, B=B, C=C, note=note)


D = "deep"
E = "end"
L = "last"
N = "near"
M = "mid"
AW = "away"
NE = "notend"
NH = "nearhalf"
FAR = {0: 0, 4: 1, 5: 1}  # "far from the entrance": deep or not-near agree here
NOTNEAR = {0: 0, 3: 1, 4: 1, 5: 1}

CASES = [
    # ---- terse / ordinary ---------------------------------------------------------------
    case("lower rooms, way at the back", T=0, B=(D, 1, 0), C=0),
    case("hallway only", T=0, B=0, C=1),
    case("north offices near the front door", T=(N, 1, 0), B=0, C=0),
    case("the corridor, around the halfway mark", T=0, B=0, C=(M, 1, 0)),
    case("rooms on the south side of the hallway", T=0, B=1, C=0),
    case("Target zone: the deep half of the corridor.", T=0, B=0, C=(D, 1, 0)),
    case("in the far top rooms", T=(D, 1, 0), B=0, C=0),
    case("a room near the entrance, upper side", T=(N, 1, 0), B=0, C=0),
    case("The lower rooms toward the middle", T=0, B=(M, 1, 0), C=0),
    case("rooms at the far end, either side", T=(E, 1, 0), B=(E, 1, 0), C=0),
    case("the end of the hall", T=0, B=0, C=(E, 1, 0)),
    case("close to where the robots start, in a top room", T=(N, 1, 0), B=0, C=0),
    case("the hallway near the start", T=0, B=0, C=(N, 1, 0)),
    case("top rooms deep in the building", T=(D, 1, 0), B=0, C=0),
    case("any bottom room past the midpoint", T=0, B=(D, 1, 0), C=0),
    case("the first few rooms on the bottom", T=0, B=(N, 1, 0), C=0),
    case("the farthest rooms on the north side", T=(E, 1, 0), B=0, C=0),
    case("in the central part of the hallway", T=0, B=0, C=(M, 1, 0)),
    case("south rooms, nearer half", T=0, B=(NH, 1, 0), C=0),
    case("somewhere in the north offices", T=1, B=0, C=0),
    case("corridor, close to the entrance", T=0, B=0, C=(N, 1, 0)),
    case("deep inside the corridor", T=0, B=0, C=(D, 1, 0)),
    case("on the top side, at the far end", T=(E, 1, 0), B=0),
    case("the rooms at the near end", T=(N, 1, 0), B=(N, 1, 0), C=0),
    case("It should be in the corridor or one of the north rooms.", T=1, B=0, C=1),
    case("The corridor and the top rooms, near the entrance.", T=(N, 1, 0), B=0, C=(N, 1, 0)),
    case("top or bottom rooms at the far end", T=(E, 1, 0), B=(E, 1, 0), C=0),
    case("one of the rooms halfway down the hall", T=(M, 1, 0), B=(M, 1, 0), C=0),
    case("the rooms along the corridor's far half", T=(D, 1, 0), B=(D, 1, 0), C=0),
    case("in a room, not the corridor, somewhere past the middle", T=(D, 1, 0), B=(D, 1, 0), C=0),
    case("the deepest part of the corridor", T=0, B=0, C={(70, 80): 1, (0, 30): 0}),
    case("Deep top rooms or near bottom rooms.", T=(D, 1, 0), B=(N, 1, 0), C=0),
    case("the top rooms except the last one", T=(NE, 1, 0), B=0, C=0),
    case("the middle of the building, in the bottom rooms", T=0, B=(M, 1, 0), C=0),
    case("close to the entrance, in one of the south offices", T=0, B=(N, 1, 0), C=0),
    case(
        "It's around the far end somewhere, could be a room or the corridor",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=(E, 1, 0),
    ),
    case(
        "rooms at both ends of the corridor",
        T={0: 1, 3: 0, 5: 1},
        B={0: 1, 3: 0, 5: 1},
        C=0,
        note="corrected after the run: room 2 was judged 0 but lies in the near ramp's transition "
        "zone (not judged in the near profile either); got 0.19",
    ),
    case("a south room near the end of the hall", T=0, B=(E, 1, 0), C=0),
    case("Go to the corridor's far end.", T=0, B=0, C=(E, 1, 0)),
    case("the top rooms, all of them", T=1, B=0, C=0),
    case("anywhere on the south side except the corridor", T=0, B=1, C=0),
    case("the offices in the east wing", T=(D, 1, 0), B=(D, 1, 0), C=0),
    case("hallway's west end", T=0, B=0, C=(N, 1, 0)),
    case("the south-east rooms", T=0, B=(D, 1, 0), C=0),
    case("Make sure to check the corridor near the entrance", T=0, B=0, C=(N, 1, 0)),
    case("Honestly no clue, but if I had to guess, the south rooms", T=0, B=1, C=0),
    case(
        "the lower rooms, more toward the entrance than the end",
        T=0,
        B={0: 1, 1: 1, 4: 0, 5: 0},
        C=0,
    ),
    case(
        "Last known position: corridor, about two thirds of the way down.",
        T=0,
        B=0,
        C={(48, 60): 1, (0, 20): 0},
    ),
    case("Upper rooms at the back of the building.", T=(D, 1, 0), B=0, C=0),
    case("bottom side rooms close to the lobby", T=0, B=(N, 1, 0), C=0),
    # ---- negations ----------------------------------------------------------------------
    case("It's definitely not in the hallway.", T=1, B=1, C=0),
    case("Look anywhere except in the upper rooms.", T=0, B=1, C=1),
    case("Don't bother with the corridor. It's in a room.", T=1, B=1, C=0),
    case("bottom rooms, but not the ones at the very end", T=0, B=(NE, 1, 0), C=0),
    case("not near the far end", T=(NE, 1, 0), B=(NE, 1, 0), C=(NE, 1, 0)),
    case("It's not in any of the rooms.", T=0, B=0, C=1),
    case("Neither the top nor the bottom rooms.", T=0, B=0, C=1),
    case("Avoid the south side.", T=1, B=0),
    case("it isn't in the north rooms, and it isn't in the corridor", T=0, B=1, C=0),
    case("Theres no way its in the corridor", T=1, B=1, C=0),
    case(
        "not in the first couple of top rooms; the rest of the top rooms are fair game",
        T=NOTNEAR,
        B=0,
        C=0,
    ),
    case("the north rooms are off limits, look in the south rooms", T=0, B=1, C=0),
    case("Definitely not the hall. Probably not the top rooms either.", T=0, B=1, C=0),
    case(
        "the robots don't need to go into the corridor at all; it's in the top rooms", T=1, B=0, C=0
    ),
    case(
        "somewhere in the bottom rooms, not the one closest to the entrance",
        T=0,
        B={0: 0, 2: 1, 3: 1, 4: 1, 5: 1},
        C=0,
    ),
    case("the corridor, but not the far end of it", T=0, B=0, C=(NE, 1, 0)),
    # ---- already searched ---------------------------------------------------------------
    case("we searched the north rooms yesterday, nothing", T=0, B=1, C=1),
    case("The corridor and the south offices have both been checked.", T=1, B=0, C=0),
    case("Priya already looked through the bottom rooms and the hallway.", T=1, B=0, C=0),
    case("The top rooms were swept this morning, try elsewhere", T=0, B=1, C=1),
    case("nothing in the bottom rooms, nothing in the corridor", T=1, B=0, C=0),
    case("The hall is empty - we looked.", T=1, B=1, C=0),
    case("Searched so far: corridor, north offices.", T=0, B=1, C=0),
    case(
        "We've been through the top rooms and the bottom rooms; only the hallway remains.",
        T=0,
        B=0,
        C=1,
    ),
    case("Team 1 did the corridor. Team 2 did the top rooms.", T=0, B=1, C=0),
    case(
        "Robots already covered the first half of the corridor.",
        T=1,
        B=1,
        C={(0, 30): 0, (56, 80): 1},
    ),
    case("the corridor has been checked, and so have the south rooms", T=1, B=0, C=0),
    case("we swept the hallway and the top rooms already, nothing", T=0, B=1, C=0),
    case("Top rooms: done. Corridor: done.", T=0, B=1, C=0),
    case("Already checked the near rooms on both sides.", T=NOTNEAR, B=NOTNEAR, C=1),
    case("we checked the south offices and the far end of the corridor", T=1, B=0, C=(NE, 1, 0)),
    case("Nobody has found anything in the top rooms so far.", T=0, B=1, C=1),
    case("The bottom rooms were searched twice. Nothing.", T=1, B=0, C=1),
    case("Checked the corridor. Checked the north offices. Still missing.", T=0, B=1, C=0),
    # ---- rankings -----------------------------------------------------------------------
    case("bottom rooms first, then the hallway", T=0, B=1, C=0.5),
    case("Top rooms are my best guess, the corridor second.", T=1, B=0, C=0.5),
    case("Likely the corridor; less likely the south offices", T=0, B=0.5, C=1),
    case("Deep bottom rooms first; after that, all of the top rooms.", T=0.5, B=(D, 1, 0), C=0),
    case("corridor > top rooms", T=0.5, B=0, C=1),
    case("Plan A: the north offices. Plan B: the hallway.", T=1, B=0, C=0.5),
    case("south rooms are likelier than the north rooms", T=0.5, B=1, C=0),
    case("the hallway is more probable than any of the rooms", T=0.5, B=0.5, C=1),
    case(
        "probably the bottom rooms, possibly the top rooms, and definitely not the corridor",
        T=0.5,
        B=1,
        C=0,
    ),
    case("Order of search: corridor, bottom rooms, top rooms.", T=0.25, B=0.5, C=1),
    case("the top rooms, and as a last resort the corridor", T=1, B=0, C=0.5),
    case(
        "Most likely deep in the hallway, otherwise one of the far rooms",
        T=(D, 0.5, 0),
        B=(D, 0.5, 0),
        C=(D, 1, 0),
    ),
    case("1. bottom rooms near the entrance 2. the corridor", T=0, B=(N, 1, 0), C=0.5),
    case("First choice the corridor, second choice the top rooms", T=0.5, B=0, C=1),
    case("If I had to bet: the north rooms. Outside chance: the hall.", T=1, B=0, C=0.5),
    case("top rooms, maybe the corridor too", T=1, B=0, C=0.5),
    case("it's most probably in a south room, but it could be in the corridor", T=0, B=1, C=0.5),
    case("Search the lower offices, and if time allows the upper offices", T=0.5, B=1, C=0),
    case("Either the corridor or the bottom rooms, corridor more likely", T=0, B=0.5, C=1),
    case(
        "the far end of the hallway is my top guess, then the rooms near it",
        T=(E, 0.5, 0),
        B=(E, 0.5, 0),
        C=(E, 1, 0),
    ),
    case(
        "Check the middle top rooms, then the middle bottom rooms.", T=(M, 1, 0), B=(M, 0.5, 0), C=0
    ),
    case("bottom rooms (most likely), top rooms (less likely)", T=0.5, B=1, C=0),
    case("The corridor ranks above the north rooms.", T=0.5, B=0, C=1),
    case("north rooms, then south rooms, and the corridor last", T=1, B=0.5, C=0.25),
    case("I'd put my money on the hallway, with the top rooms a distant second", T=0.5, B=0, C=1),
    case("more likely in the corridor than in the rooms", T=0.5, B=0.5, C=1),
    case("The bottom rooms are a better bet than the top rooms.", T=0.5, B=1, C=0),
    case("The hall seems less likely than the south rooms", T=0, B=1, C=0.5),
    case("the rooms, with the corridor as a backup", T=1, B=1, C=0.5),
    case("Not the top rooms. Probably the corridor, maybe the bottom rooms.", T=0, B=0.5, C=1),
    case(
        "We looked in the corridor already, so now try the top rooms, then the bottom rooms.",
        T=1,
        B=0.5,
        C=0,
    ),
    case(
        "top rooms near the entrance, failing that top rooms further in",
        T={0: 1, 1: 1, 4: 0.5, 5: 0.5},
        B=0,
        C=0,
    ),
    case("Start in the north offices; the south offices come second.", T=1, B=0.5, C=0),
    case("high chance: bottom rooms. low chance: corridor.", T=0, B=1, C=0.5),
    # ---- hedges that narrow a place -----------------------------------------------------
    case("the top rooms, probably toward the far end", T=(E, 1, 0.5), B=0, C=0),
    case("south offices, likely the ones near the entrance", T=0, B=(N, 1, 0.5), C=0),
    case("somewhere in the corridor, maybe in the middle", T=0, B=0, C=(M, 1, 0.5)),
    case("the hall, most likely near the far end", T=0, B=0, C=(E, 1, 0.5)),
    case("The upper rooms, mostly the middle ones", T=(M, 1, 0.5), B=0, C=0),
    case("I'd focus on the lower rooms, particularly the deep ones", T=0, B=(D, 1, 0.5), C=0),
    case("Anna's laptop: bottom rooms, the middle ones probably.", T=0, B=(M, 1, 0.5), C=0),
    # ---- conditions ---------------------------------------------------------------------
    case("if the hallway comes up empty, go through the north offices", T=0.5, B=0, C=1),
    case(
        "If there's nothing in the bottom rooms, try the corridor near the end.",
        T=0,
        B=1,
        C=(E, 0.5, 0),
    ),
    case(
        "Should the north rooms turn out empty, look deep in the corridor.", T=1, B=0, C=(D, 0.5, 0)
    ),
    case(
        "if it isn't at the far end of the corridor it'll be in a bottom room",
        T=0,
        B=0.5,
        C=(E, 1, 0),
    ),
    case("When you're done with the top rooms, do the bottom rooms.", T=1, B=0.5, C=0),
    case(
        "if not in the south offices, then the north offices, and if not there either, the hallway",
        T=0.5,
        B=1,
        C=0.25,
    ),
    case(
        "Try the corridor. If it's not there, the rooms near the entrance.",
        T=(N, 0.5, 0),
        B=(N, 0.5, 0),
        C=1,
    ),
    case(
        "It's probably in the hallway. If not, one of the bottom rooms near the middle.",
        T=0,
        B=(M, 0.5, 0),
        C=1,
    ),
    case(
        "If the far top rooms are empty, check the far bottom rooms.",
        T=(D, 1, 0),
        B=(D, 0.5, 0),
        C=0,
    ),
    # ---- corrections --------------------------------------------------------------------
    case("The lower rooms -- oops, I meant the upper rooms.", T=1, B=0, C=0),
    case("deep in the hallway, wait no, near the entrance of the hallway", T=0, B=0, C=(N, 1, 0)),
    case(
        "top rooms at the far end. Correction: bottom rooms at the far end.", T=0, B=(E, 1, 0), C=0
    ),
    case("It's in the corridor. Actually no, it's in one of the south rooms.", T=0, B=1, C=0),
    case(
        "Near the start... no, sorry, far from the start, in the corridor.", T=0, B=0, C=(AW, 1, 0)
    ),
    case("north rooms, my mistake, south rooms", T=0, B=1, C=0),
    case("the corridor near the entrance - no, the far end, sorry", T=0, B=0, C=(E, 1, 0)),
    # ---- questions ----------------------------------------------------------------------
    case("Did anyone check the bottom rooms? It's probably there.", T=0, B=1, C=0),
    case("Could it be near the far end of the corridor?", T=0, B=0, C=(E, 1, 0)),
    case("Is it in the corridor? No. The top rooms? Also no. So bottom rooms.", T=0, B=1, C=0),
    case("What about the north offices near the lobby?", T=(N, 1, 0), B=0, C=0),
    case("Why don't you try the deep end of the corridor?", T=0, B=0, C=(E, 1, 0)),
    # ---- typos in ordinary words --------------------------------------------------------
    case("the tablet is defenitely in the bottom rooms", T=0, B=1, C=0),
    case("I'm prety sure it's in the hallway, somewhere near the middle", T=0, B=0, C=(M, 1, 0)),
    case("probabaly one of the north offices", T=1, B=0, C=0),
    case("chek the south rooms first, then the corridor", T=0, B=1, C=0.5),
    case("the bag shuold be deep in the corridor", T=0, B=0, C=(D, 1, 0)),
    case("it was definately left in a top room near the entrance", T=(N, 1, 0), B=0, C=0),
    case("Somwhere in the lower offices, I wuold say", T=0, B=1, C=0),
    case("we allready checked the corridor, so its in a room", T=1, B=1, C=0),
    # ---- punctuation --------------------------------------------------------------------
    case("bottom rooms!!!", T=0, B=1, C=0),
    case("corridor (far end)", T=0, B=0, C=(E, 1, 0)),
    case("South rooms -- deep ones.", T=0, B=(D, 1, 0), C=0),
    case("... the hallway, I guess?", T=0, B=0, C=1),
    case("TOP ROOMS, FAR END.", T=(E, 1, 0), B=0, C=0),
    case("the corridor; the far half.", T=0, B=0, C=(D, 1, 0)),
    case("Bottom rooms: the ones by the entrance.", T=0, B=(N, 1, 0), C=0),
    case("corridor?? maybe??", T=0, B=0, C=1),
    case("top rooms... the ones near the middle... I think", T=(M, 1, 0), B=0, C=0),
    # ---- asides, names, narrative, experiment configs -----------------------------------
    case(
        "Hi, this is Kenji from facilities. The pallet jack is in the hallway, around the middle.",
        T=0,
        B=0,
        C=(M, 1, 0),
    ),
    case("For run 14, set the prior to the deep south rooms.", T=0, B=(D, 1, 0), C=0),
    case("Experiment config: target hidden in a north room, far from the start.", T=FAR, B=0, C=0),
    case("Note to self: the beacon is in the corridor near the robots.", T=0, B=0, C=(N, 1, 0)),
    case(
        "um so the, the box is in one of the bottom rooms, near the far end I think",
        T=0,
        B=(E, 1, None),
        C=0,
    ),
    case("Our PI wants the prior to be: corridor, far end.", T=0, B=0, C=(E, 1, 0)),
    case(
        "The visitor badge fell out somewhere between the entrance and the middle of the hallway.",
        T=0,
        B=0,
        C=(NH, 1, 0),
    ),
    case(
        "Heads up, the corridor lights are out near the far end. The target is in a top room "
        "near the entrance.",
        T=(N, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The cleaning crew emptied the bottom rooms this morning, so it's in a top room.",
        T=1,
        B=0,
        C=0,
    ),
    case(
        "Condition B of the study: object placed in the corridor, near its far end.",
        T=0,
        B=0,
        C=(E, 1, 0),
    ),
    case("Trial 3 - prior: bottom rooms, deep.", T=0, B=(D, 1, 0), C=0),
    case(
        "According to Luis, who was here last night, the toolbox is in a south office by the "
        "entrance.",
        T=0,
        B=(N, 1, 0),
        C=0,
    ),
    case(
        "Recording note: the hidden marker sits in one of the northern rooms, towards the back.",
        T=(D, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "FYI the door to the last bottom room sticks. Anyway, the spare key is in the top rooms.",
        T=1,
        B=0,
        C=0,
    ),
    case("So, uh, basically the hallway. Deep in the hallway.", T=0, B=0, C=(D, 1, 0)),
    case(
        "Thanks in advance! The crate should be in one of the upper rooms near the midpoint.",
        T=(M, 1, 0),
        B=0,
        C=0,
    ),
    case(
        "The drone (the small grey one) landed in the corridor, quite far from the start.",
        T=0,
        B=0,
        C=(AW, 1, 0),
    ),
    case(
        "Building manager here: nothing is stored in the corridor, so look in the offices on "
        "the south side.",
        T=0,
        B=1,
        C=0,
    ),
    case("Setup for the ablation: uniform over the top rooms.", T=1, B=0, C=0),
    case(
        "Jo reckons bottom rooms, but Sam is sure it's the corridor.",
        T=None,
        B=None,
        C=None,
        note="dropped: who to believe is ambiguous",
    ),
    # ---- lists --------------------------------------------------------------------------
    case(
        "the hall, the top rooms and the bottom rooms near the entrance",
        T=None,
        B=(N, 1, 0),
        C=None,
        note="near-entrance scope over hall/top ambiguous: judge B",
    ),
    case("top rooms and the far end of the corridor", T=1, B=0, C=(E, 1, 0)),
    case("Candidates: north offices; south offices near the lobby.", T=1, B=(N, 1, 0), C=0),
    case(
        "the corridor plus the two rooms at its far end",
        T=(E, 1, 0),
        B=(E, 1, 0),
        C=1,
        note="two rooms: last top and last bottom",
    ),
    case("Possible spots: deep corridor, deep bottom rooms.", T=0, B=(D, 1, 0), C=(D, 1, 0)),
    case("check the corridor and the south rooms, in that order", T=0, B=0.5, C=1),
]

CASES = [c for c in CASES if not (c["T"] is None and c["B"] is None and c["C"] is None)]
