"""Priors as people say them aloud: corrections with no commas, and "X over Y" rankings."""

from __future__ import annotations

import pytest
from test_prior import BOTTOM_ROOMS, CORRIDOR, GT, STARTS, TOP_ROOMS, assert_part_means

from comres.reasoning.prior import ground_prior


@pytest.mark.parametrize(
    ("text", "means"),
    [
        # a spoken correction takes back the place before it
        ("top rooms no not the top rooms the bottom rooms", (0.0, 1.0, 0.0)),
        ("the top rooms no the bottom rooms", (0.0, 1.0, 0.0)),
        ("the top rooms uh no bottom rooms", (0.0, 1.0, 0.0)),
        ("top rooms sorry bottom rooms", (0.0, 1.0, 0.0)),
        ("the corridor no not there the bottom rooms", (0.0, 1.0, 0.0)),
        # a plain "no" before a place is its "not" ("no bottom rooms")
        ("top rooms, no bottom rooms", (1.0, 0.0, 0.0)),
        ("top rooms no bottom rooms", (1.0, 0.0, 0.0)),
        ("the south rooms, er, no, the north rooms", (1.0, 0.0, 0.0)),
        ("top rooms, no, bottom rooms", (0.0, 1.0, 0.0)),
        ("search the top rooms wait not the top rooms the corridor", (0.0, 0.0, 1.0)),
        ("It's in the top rooms - sorry, I meant bottom.", (0.0, 1.0, 0.0)),
        ("I said bottom rooms earlier but it's actually the top rooms.", (1.0, 0.0, 0.0)),
        (
            "Check the north offices. Update: Dana says it's in the south offices instead.",
            (0, 1, 0),
        ),
        ("The top rooms are actually the likeliest, then the corridor", (1.0, 0.0, 0.5)),
        # "instead of" ranks as "rather than" does
        ("Check the corridor instead of the rooms", (0.5, 0.5, 1.0)),
        (
            "It's near the top rooms' doors. Well, not really, more like the bottom rooms.",
            (0, 1, 0),
        ),
        # "over" between two sides' rooms ranks them; between rooms and the corridor it is above
        ("South rooms over north rooms", (0.5, 1.0, 0.0)),
        ("top rooms over the bottom rooms", (1.0, 0.5, 0.0)),
        ("the rooms over the corridor", (1.0, 0.0, 0.0)),
    ],
)
def test_spoken_corrections_and_rankings(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


def test_a_spoken_correction_of_a_depth_keeps_the_rooms_said_before_it() -> None:
    g = ground_prior("bottom rooms near the entrance uh no near the far end", GT, STARTS)
    assert g.source == "text" and not g.warnings
    w = g.weights
    assert float(w[34:43, 62:71].mean()) > 0.9  # the deepest bottom room
    assert float(w[34:43, 2:11].mean()) == 0.0  # the bottom room at the entrance
    assert float(w[17:26, :].max()) == 0.0  # no top room


@pytest.mark.parametrize(
    "text",
    [
        "bottom rooms near the entrance uh no near the far end",
        "bottom rooms near the entrance oh actually the far end",
        "the far end rooms on the north side, sorry, south side",
        "the rooms at the far end, no I got it backwards, the ones near the entrance",
    ],
)
def test_a_correction_keeps_what_it_does_not_name(text: str) -> None:
    """A correction of the depth keeps the rooms; of the side, the depth; of the depth of
    "the ones", the rooms said before."""
    g = ground_prior(text, GT, STARTS)
    assert g.source == "text" and not g.warnings
    w = g.weights
    near = "backwards" in text
    bottom = w[34:43, 62:71] if not near else w[34:43, 2:11]  # the room it means
    assert float(bottom.mean()) > 0.9
    other = w[34:43, 2:11] if not near else w[34:43, 62:71]
    assert float(other.mean()) == 0.0
    assert float(w[28:32, :].max()) == 0.0  # never the corridor
    if not near:
        assert float(w[17:26, :].max()) == 0.0  # no top room


@pytest.mark.parametrize(
    ("text", "hot", "cold"),
    [
        # a region before a list of depths is each one's, with a comma or with "either"
        ("the top rooms, near the entrance or deep", [(17, 2), (17, 62)], [(34, 2), (34, 62)]),
        ("the top rooms either near the entrance or deep", [(17, 2), (17, 62)], [(34, 62)]),
        ("the bottom rooms either at the far end or the middle", [(34, 62), (34, 26)], [(17, 62)]),
        # and a depth before a list of regions, "either" with no comma too
        (
            "near the entrance either in the corridor or in the rooms",
            [(28, 2), (17, 2)],
            [(17, 62)],
        ),
    ],
)
def test_a_part_said_once_is_every_alternatives(text: str, hot: list, cold: list) -> None:
    w = ground_prior(text, GT, STARTS).weights
    for r, c in hot:
        assert float(w[r : r + 4, c : c + 9].mean()) > 0.6, (r, c)
    for r, c in cold:
        assert float(w[r : r + 4, c : c + 9].mean()) < 0.15, (r, c)


@pytest.mark.parametrize(
    ("text", "means"),
    [
        # words people use that the lexicon had not known
        ("Bottom row of labs.", (0.0, 1.0, 0.0)),
        ("Check the lower rooms. Backup plan: the hallway.", (0.0, 1.0, 0.5)),
        ("Not sure, but I'm leaning toward the corridor over the rooms.", (0.5, 0.5, 1.0)),
        ("leave out the bottom rooms", (1.0, 0.0, 1.0)),
        ("No point checking the hallway.", (1.0, 1.0, 0.0)),
        ("We've been in all the top rooms already, nothing there.", (0.0, 1.0, 1.0)),
        ("Been in every room on the bottom.", (1.0, 0.0, 1.0)),
        ("I was in the bottom rooms most of the afternoon, so it's likely there.", (0, 1, 0)),
        ("prob the south offices idk", (0.0, 1.0, 0.0)),
        ("dont look in the top rooms lol", (0.0, 1.0, 1.0)),
        ("the main passage rather than the rooms", (0.5, 0.5, 1.0)),
        ("A slight chance it's in the hallway, but mainly I'd say the north rooms.", (1, 0, 0.5)),
        ("The corridor is a long shot; the south rooms are much more likely.", (0.0, 1.0, 0.5)),
        ("In the rooms of up side.", (1.0, 0.0, 0.0)),
        # shares: in their order, a ranking ("or" for equal ones); one share is a likelihood
        ("70% the top rooms, 30% the corridor", (1.0, 0.0, 0.5)),
        ("bottom rooms 60%, corridor 40%", (0.0, 1.0, 0.5)),
        ("50% top rooms, 50% bottom rooms", (1.0, 1.0, 0.0)),
        ("90% in the corridor and 10% in the bottom rooms, 0% top rooms", (0.0, 0.5, 1.0)),
        ("a 50% chance it's in the top rooms", (1.0, 0.0, 0.0)),
        # the other side
        ("the offices across the corridor from the top ones", (0.0, 1.0, 0.0)),
        ("the rooms opposite the top rooms", (0.0, 1.0, 0.0)),
        (
            "Search the top rooms. If that turns up nothing, the corridor, then the bottom rooms.",
            (1.0, 0.25, 0.5),
        ),
        # a condition's "not" before its comma rules nothing out
        ("the bottom rooms; if not, try the top rooms.", (0.5, 1.0, 0.0)),
        ("No need to go into the corridor, it's in the top rooms.", (1.0, 0.0, 0.0)),
    ],
)
def test_words_people_use(text: str, means: tuple[float, ...]) -> None:
    assert_part_means(text, means)


def test_a_time_word_and_an_intensifier_are_no_place() -> None:
    """ "last week" is no far end and "right around" no right side; "the first half" of the
    corridor is its nearer half."""
    found = ground_prior("They found a bag last week in the corridor by the entrance", GT, STARTS)
    assert float(found.weights[28:32, 60:80].max()) == 0.0
    drill = ground_prior("I dropped my badge in the hallway, right around the middle", GT, STARTS)
    assert float(drill.weights[28:32, 30:40].mean()) == pytest.approx(1.0)
    half = ground_prior("Corridor, first half.", GT, STARTS).weights
    assert float(half[28:32, 0:30].mean()) > 0.95 and float(half[28:32, 50:80].max()) == 0.0


@pytest.mark.parametrize(
    ("text", "dropped", "means"),
    [
        (
            "My cat got out of her carrier, and I saw her run straight into the bottom rooms.",
            "'run, straight'",
            (0.0, 1.0, 0.0),
        ),
        (
            "Security footage shows the intruder dropping a backpack in the hallway.",
            "'security, footage, intruder, dropping, backpack'",
            (0.0, 0.0, 1.0),
        ),
        ("Priya was working late in one of the upper rooms.", "'working, late'", (1, 0, 0)),
    ],
)
def test_a_story_before_the_place_is_dropped_and_said(text: str, dropped: str, means) -> None:
    """The words of a story that no known verb ends go with a warning that names them; the
    place after them is read (the whole prior had been rejected)."""
    g = grounded_text(text)
    assert any(dropped in w for w in g.warnings), g.warnings
    assert_part_means(text, means)


@pytest.mark.parametrize(
    "text",
    [
        "I'd be surprised if it was in the top rooms",
        "the third door on the right",  # no teller: a place the lexicon does not know
        "in the storage closet at the end",
    ],
)
def test_a_story_that_may_turn_the_meaning_is_not_dropped(text: str) -> None:
    assert ground_prior(text, GT, STARTS).source == "rejected"


def test_what_the_robots_do_is_no_story() -> None:
    g = ground_prior("the robots are parked at the entrance; it's in the bottom rooms", GT, STARTS)
    assert float(g.weights[34:43, 62:71].mean()) == 1.0  # every bottom room, not the entrance's


def grounded_text(text: str):
    g = ground_prior(text, GT, STARTS)
    assert g.source == "text", g.warnings
    return g


@pytest.mark.parametrize(
    ("text", "means"),
    [
        # found by the held-out audit 11
        ("The rooms. Top ones.", (1.0, 0.0, 0.0)),  # a side narrows rooms that named none
        ("It might be in the corridor, but check the lower rooms first.", (0.0, 1.0, 0.5)),
        ("Scratch what I said about the hallway; the south rooms.", (0.0, 1.0, 0.0)),
        ("It was in the top rooms but someone moved it, so now the bottom rooms", (0, 1, 0)),
        ("the sensor kit is in the hallway, unless someone moved it into a top room", (0.5, 0, 1)),
        ("60/40 between the hallway and the top rooms", (0.5, 0.0, 1.0)),
        ("If I had to rank them: bottom rooms, corridor, top rooms.", (0.25, 1.0, 0.5)),
        ("bottom rooms... no wait top rooms... no actually bottom rooms, final answer", (0, 1, 0)),
        ("Check the north labs. Never mind, it's in the corridor.", (0.0, 0.0, 1.0)),
        ("Lower offices. Hmm, no. Upper offices, that's right.", (1.0, 0.0, 0.0)),
        ("the classrooms up top", (1.0, 0.0, 0.0)),
        ("Excluded: the top rooms, the corridor", (0.0, 1.0, 0.0)),  # it had been the corridor
        ("Ruled out: the corridor and the top rooms.", (0.0, 1.0, 0.0)),
        ("Please to search the south rooms first and after the corridor.", (0.0, 1.0, 0.5)),
        ("the hall and nowhere else", (0.0, 0.0, 1.0)),
        ("search nowhere but the corridor", (0.0, 0.0, 1.0)),
        ("the top rooms, and to a lesser extent the bottom rooms", (1.0, 0.5, 0.0)),
        ("mostly the corridor, a bit the bottom rooms", (0.0, 0.5, 1.0)),
        ("No luck in the top rooms, try the corridor", (0.0, 0.0, 1.0)),
        ("we came up empty in the bottom rooms", (1.0, 0.0, 1.0)),
        # searching verbs: ruled out, not a story
        ("The guard patrolled in the corridor all night and saw nothing", (1.0, 1.0, 0.0)),
        ("Dana combed through the top rooms", (0.0, 1.0, 1.0)),
        ("We combed the hallway from end to end; zero.", (1.0, 1.0, 0.0)),
        ("checked the south rooms already nothing there", (1.0, 0.0, 1.0)),  # said twice
        ("Don't waste a robot on the corridor; it isn't there.", (1.0, 1.0, 0.0)),
        ("No need to revisit the lower offices, we cleared them yesterday.", (1, 0, 1)),
        ("The south side has been gone over with a fine-tooth comb.", (1.0, 0.0, None)),
        ("Lower offices. Hmm, no. Upper offices, that's right.", (1.0, 0.0, 0.0)),
        ("first half of the corridor, no, second half", (0.0, 0.0, None)),
        ("The bottom rooms first, the corridor if that fails, the top rooms last.", (0.25, 1, 0.5)),
        ("Top rooms near the entrance; after them the corridor.", (None, 0.0, 0.5)),
        ("chekd the south rms alredy nothin there", (1.0, 0.0, 1.0)),
        # the object moved: where it went, not where it was
        (
            "Mark saw it in the hallway, but the janitor moved everything into the bottom rooms.",
            (0, 1, 0),
        ),
        ("The intern worked in the corridor, then took it to a south lab.", (0.0, 1.0, 0.0)),
        ("Maya carried it down the hallway and set it up in one of the top rooms.", (1, 0, 0)),
        ("It is in the top rooms. Nobody moved it to the corridor.", (1.0, 0.0, 0.0)),
        ("The bottom rooms, unless someone moved it to the corridor", (0.0, 1.0, 0.5)),
        # found by the held-out audit 12
        ("hall, dead centre", (0.0, 0.0, None)),
        ("Seventy-thirty, south offices over the corridor.", (0.0, 1.0, 0.5)),
        ("It's a coin flip between the top rooms and the bottom rooms.", (1.0, 1.0, 0.0)),
        ("No sign of it anywhere in the corridor or in the top rooms.", (0.0, 1.0, 0.0)),
        ("Struck out in the lower offices and in the corridor.", (1.0, 0.0, 0.0)),
        ("Ran through all the north rooms already. Came up with nothing.", (0.0, 1.0, 1.0)),
        ("Hallway. No, hold on. The north offices.", (1.0, 0.0, 0.0)),
        ("The top rooms. Sorry, I misspoke: the bottom rooms.", (0.0, 1.0, 0.0)),
        ("It's in the corridor... no, what am I saying, it's in the top rooms.", (1.0, 0.0, 0.0)),
        ("Bottom rooms. Oh wait, it was the top rooms, my bad.", (1.0, 0.0, 0.0)),
        ("Check the south rooms. Jo says it's actually in the north rooms.", (1.0, 0.0, 0.0)),
        ("I think is more probable in the corridor that in the rooms.", (0.5, 0.5, 1.0)),
        ("The janitor found the keys in the corridor and hung them up in a top office.", (1, 0, 0)),
        ("Closer to the far end than to the entrance, in the corridor.", (0.0, 0.0, None)),
        ("Already went through the south offices with a flashlight.", (1.0, 0.0, 1.0)),
        ("I looked high and low in the north labs. Zilch.", (0.0, 1.0, 1.0)),
        ("Turned the lower classrooms upside down looking for it, no dice.", (1.0, 0.0, 1.0)),
        ("We can cross off the north side.", (0.0, 1.0, None)),
        ("Leave the corridor alone, it's already been covered twice.", (1.0, 1.0, 0.0)),
        ("Don't send anyone to the bottom rooms; Sam was just there.", (1.0, 0.0, 1.0)),
        (
            "A decent chance it's in the hall, and a better chance it's in the top rooms.",
            (1, 0, 0.5),
        ),
        ("roughly 2 in 3 it's the north classrooms, otherwise the south ones", (1.0, 0.5, 0.0)),
        (
            "Best bet the hallway, then the top offices, worst bet the bottom offices.",
            (0.5, 0.25, 1),
        ),
        ("Slight preference for the north offices over the south offices.", (1.0, 0.5, 0.0)),
        ("we searched everywhere but the top rooms", (1.0, 0.0, 0.0)),  # it had ruled them out
        ("He has forget the keys in one office of north.", (1.0, 0.0, 0.0)),
        ("bottum offices at the far nd", (0.0, None, 0.0)),
        ("upr offcs r empty, lwr offcs nxt", (0.0, 1.0, 0.0)),
        ("the dog went through the corridor into the top rooms", (1.0, 0.0, 0.0)),
        # regressions held-out audit 13 found in this session's own rules
        ("The top row, first couple of rooms.", (None, 0.0, 0.0)),  # the top side's rooms
        ("Not sure, but I'd lean toward the lower offices over by the far end.", (0, None, 0)),
        ("The bottom rooms and the top rooms came up empty.", (0.0, 0.0, 1.0)),
        # silent misreadings at b58c1c8 that audit 13 found
        ("Everything but the corridor has been searched.", (0.0, 0.0, 1.0)),
        # a bare side or depth sentence narrows; a hesitation that opens a sentence corrects
        ("Offices. North side. The ones by the lobby.", (None, 0.0, 0.0)),
        ("Bottom rooms. North side.", (1.0, 1.0, 0.0)),  # a second side: both
        ("bottom offices. Er, top offices.", (1.0, 0.0, 0.0)),
        ("The corridor. Um, the top rooms too.", (1.0, 0.0, 1.0)),
        ("The top rooms, sorry, not the top rooms, the bottom rooms", (0.0, 1.0, 0.0)),
        ("south bays near the doors we came in by", (0.0, None, 0.0)),
        ("every single bottom room", (0.0, 1.0, 0.0)),
        ("Safer to bet on the south rooms than on the north ones.", (0.5, 1.0, 0.0)),
        ("The odds favour the hall, with the upper rooms a distant second.", (0.5, 0.0, 1.0)),
        ("The guard did her rounds through every room and found nothing.", (0.0, 0.0, 1.0)),
        ("top offics by the entrance", (None, 0.0, 0.0)),  # "office" or "offices": both rooms
        # room words and a learner's English
        ("upper galleries", (1.0, 0.0, 0.0)),
        ("the patient rooms on the south side", (0.0, 1.0, 0.0)),
        ("the main aisle", (0.0, 0.0, 1.0)),
        ("please search firstly in the up rooms, after in the down rooms", (1.0, 0.5, 0.0)),
        ("in the rooms what are in the north", (1.0, 0.0, 0.0)),
        ("Is more possible in the rooms of down part, less possible in corridor.", (0, 1, 0.5)),
    ],
)
def test_phrasings_of_audit_11(text: str, means: tuple) -> None:
    """(None: a part not judged, where a ramp or half the corridor decides it.)"""
    g = grounded_text(text)
    for (rows, cols), want in zip((TOP_ROOMS, BOTTOM_ROOMS, CORRIDOR), means, strict=True):
        if want is not None:
            assert float(g.weights[rows, cols].mean()) == pytest.approx(want, abs=0.02), text


def test_a_correction_that_names_nothing_takes_everything_back() -> None:
    """ "The top rooms. Scratch that." leaves no place: rejected (it had kept the top rooms)."""
    assert ground_prior("The top rooms. Scratch that.", GT, STARTS).source == "rejected"


def test_a_bare_depth_sentence_narrows_the_place_before_it() -> None:
    w = ground_prior("The bottom rooms. Far end.", GT, STARTS).weights
    assert float(w[34:43, 62:71].mean()) == 1.0 and float(w[34:43, 2:40].max()) == 0.0
    assert float(w[17:26, :].max()) == 0.0
    mid = ground_prior("Deep in the south rooms. Sorry, not deep, the middle.", GT, STARTS)
    assert float(mid.weights[34:43, 38:47].mean()) == pytest.approx(1.0)


def test_ones_of_another_side_keep_the_depth_said_before() -> None:
    """ "All the rooms near the entrance. Top ones more than bottom ones.": both sides near the
    entrance, the top ones likelier (it had been rejected, and the bottom ones had lost the
    depth)."""
    w = ground_prior(
        "All the rooms near the entrance. Top ones more than bottom ones.", GT, STARTS
    ).weights
    assert float(w[17:26, 2:11].mean()) == 1.0 and float(w[34:43, 2:11].mean()) == 0.5
    assert float(w[17:26, 40:80].max()) == 0.0 and float(w[34:43, 40:80].max()) == 0.0


def test_the_first_region_is_every_later_bare_depths() -> None:
    """ "the lower rooms by the middle or at the far end": the far end of the lower rooms (it
    had been the far end of every side), ruled out alike."""
    w = ground_prior("the lower rooms by the middle or at the far end", GT, STARTS).weights
    assert float(w[34:43, 62:71].mean()) == 1.0 and float(w[17:26, :].max()) == 0.0
    assert float(w[28:32, :].max()) == 0.0
    no = ground_prior("No trace in the lower rooms by the middle or at the far end.", GT, STARTS)
    assert float(no.weights[17:26, 62:71].mean()) == 1.0  # the top rooms there are left
    assert float(no.weights[34:43, 62:71].max()) == 0.0


def test_sides_and_halves_said_after_a_place() -> None:
    both = ground_prior("We searched all the rooms past the middle, top and bottom.", GT, STARTS)
    w = both.weights  # the rooms before the middle, both sides, and the corridor are left
    assert float(w[17:26, 2:11].mean()) == 1.0 and float(w[34:43, 2:11].mean()) == 1.0
    assert float(w[17:26, 50:80].max()) == 0.0 and float(w[28:32, :].mean()) == 1.0
    half = ground_prior("south offices in the half closest to the entrance", GT, STARTS).weights
    assert float(half[34:43, 2:24].mean()) > 0.95 and float(half[34:43, 50:80].max()) == 0.0
    side = ground_prior("top rooms, on the entrance side of the halfway mark", GT, STARTS)
    assert float(side.weights[17:26, 50:80].max()) == 0.0


def test_a_stretch_of_hall_outside_rooms_is_the_corridor_beside_them() -> None:
    w = ground_prior("the stretch of hall outside the middle rooms", GT, STARTS).weights
    assert float(w[28:32, 30:50].mean()) > 0.9 and float(w[28:32, 0:15].max()) == 0.0
    assert float(w[17:26, :].max()) == 0.0 and float(w[34:43, :].max()) == 0.0


def test_closer_to_one_point_than_another_is_its_half() -> None:
    w = ground_prior("Closer to the far end than to the entrance, in the corridor.", GT, STARTS)
    assert float(w.weights[28:32, 50:80].mean()) > 0.9 and float(w.weights[28:32, 0:30].max()) == 0
    e = ground_prior("closer to the entrance than to the middle, bottom rooms", GT, STARTS)
    assert float(e.weights[34:43, 2:11].mean()) == 1.0 and float(e.weights[34:43, 38:80].max()) == 0


def test_a_far_side_of_the_middle_and_the_lobby_end_are_depths() -> None:
    far = ground_prior("any lab on the far side of the midpoint", GT, STARTS).weights
    assert float(far[17:26, 2:24].max()) < 0.05 and float(far[17:26, 62:71].mean()) == 1.0
    lobby = ground_prior("lobby end, bottom offices", GT, STARTS).weights
    assert float(lobby[34:43, 2:11].mean()) == 1.0 and float(lobby[34:43, 50:80].max()) == 0.0
    end = ground_prior("the end of the corridor nearest the entrance", GT, STARTS).weights
    assert float(end[28:32, 0:10].mean()) == 1.0 and float(end[28:32, 50:80].max()) == 0.0


@pytest.mark.parametrize("text", ["the top rooms he left --", "corridor - far end"])
def test_whitespace_around_a_prior_changes_nothing(text: str) -> None:
    plain = ground_prior(text, GT, STARTS)
    padded = ground_prior("  \t" + text + " \n", GT, STARTS)
    assert plain.source == padded.source
    assert (plain.weights == padded.weights).all()
