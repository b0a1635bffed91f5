"""A phrasebook for the prior grammar: 152 phrasings judged on three maps, 22 that must be rejected.

The maps: H, the test building of ``test_prior`` (a horizontal corridor, starts at its left
end); T, its transpose (a vertical corridor; the side words of a phrasing are translated
top <-> left, bottom <-> right); M, a generated medium building. Every map is cut into rooms on
side A (above / left of the corridor), corridor segments and rooms on side B, ordered by depth
from the starts. An expectation says, for each part, whether its mean weight must be high
(> 0.5), low (< 0.15) or is not judged (parts near a ramp's edge); a ranked prior ("the bottom
rooms, then the top rooms") is judged as the first alternative at 0.75 or more and the next
one between 0.3 and 0.6 (``THEN``). Phrasings the grammar reads
differently from a person on purpose are listed with ``xfail(strict=True)`` and the reason,
so that a change that fixes (or breaks) them is noticed. (From a review of 2026-12-15.)
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
import pytest
from test_prior import STARTS, building

from comres.reasoning.prior import ground_prior
from comres.world.generator import SCALE_ROBOTS, generate_building
from comres.world.sampling import sample_starts

HOT, COLD = 0.5, 0.15
FIRST, NEXT = 0.75, (0.3, 0.6)  # a ranked prior's top alternative, and the one after it


@dataclass
class Part:
    name: str
    kind: str  # "room" | "corr"
    side: str  # "A" | "B" | "-"
    d: float
    a: float
    mask: np.ndarray


def parts_for(shape, corr_rows, rooms, origin):
    """rooms: list of (side, r0, c0, r1, c1) in the horizontal frame."""
    _h, w = shape
    reach = max(origin, w - 1 - origin)
    out = []
    for side, r0, c0, r1, c1 in rooms:
        m = np.zeros(shape, bool)
        m[r0:r1, c0:c1] = True
        cc = (c0 + c1 - 1) / 2
        out.append(Part(f"{side}{c0}", "room", side, abs(cc - origin) / reach, cc / (w - 1), m))
    edges = np.linspace(0, w, 7).astype(int)
    for k in range(6):
        m = np.zeros(shape, bool)
        m[corr_rows[0] + 1 : corr_rows[1] - 1, edges[k] : edges[k + 1]] = True
        cc = (edges[k] + edges[k + 1] - 1) / 2
        out.append(Part(f"C{k}", "corr", "-", abs(cc - origin) / reach, cc / (w - 1), m))
    return out


def maps():
    gt = building()
    rooms = [("A", 17, c0, 26, c0 + 9) for c0 in range(2, 74, 12)]
    rooms += [("B", 34, c0, 43, c0 + 9) for c0 in range(2, 74, 12)]
    ph = parts_for(gt.shape, (27, 33), rooms, 2.0)
    yield "H", gt, STARTS, ph, False, None
    yield "T", gt.T.copy(), [(c, r) for r, c in STARTS], ph, True, None
    world = generate_building("medium", 0)
    starts = sample_starts(
        world, SCALE_ROBOTS["medium"], np.random.default_rng([0, 0, 7]), mode="entrance"
    )
    g = world.ground_truth
    rs = []
    for r in world.rooms:
        rs.append(("A" if r.side == "top" else "B", r.row0, r.col0, r.row1, r.col1))
    origin = float(np.mean([c for _, c in starts]))
    pm = parts_for(g.shape, world.corridor_rows, rs, origin)
    for p in pm:  # only free cells of a room box count
        if p.kind == "room":
            p.mask &= g == 0
    yield "M", g, starts, pm, False, None


SWAP = {
    "top": "left",
    "left": "top",
    "bottom": "right",
    "right": "bottom",
    "upper": "left",
    "lower": "right",
    "north": "west",
    "west": "north",
    "south": "east",
    "east": "south",
    "northern": "western",
    "western": "northern",
    "southern": "eastern",
    "eastern": "southern",
}


def translate(text: str) -> str:
    def rep(m):
        w = m.group(0)
        t = SWAP.get(w.lower(), w)
        return t.capitalize() if w[0].isupper() else t

    return re.sub(r"[A-Za-z]+", rep, text)


# expectation helpers -------------------------------------------------------------------
def E(kind=None, side=None, dmin=None, dmax=None, cold_other=True, amax=None, amin=None):
    """hot: parts matching every given constraint; cold (if cold_other): parts clearly not."""

    def f(p):
        ok = True
        margin = False
        if kind is not None and p.kind not in kind:
            ok = False
        if side is not None and p.kind == "room" and p.side not in side:
            ok = False
        if side is not None and p.kind == "corr" and kind is None:
            return None  # "the south side": the corridor's half is a matter of taste
        if dmin is not None and p.d < dmin:
            ok = False
            margin |= p.d > dmin - 0.25
        if dmax is not None and p.d > dmax:
            ok = False
            margin |= p.d < dmax + 0.25
        if amax is not None and p.a > amax:
            ok = False
            margin |= p.a < amax + 0.2
        if amin is not None and p.a < amin:
            ok = False
            margin |= p.a > amin - 0.2
        if ok:
            return 1
        if margin or not cold_other:
            return None
        return 0

    return f


def NOT(f):
    return lambda p: None if f(p) is None else 1 - f(p)


def _combine(fs, decisive):
    """Three-valued OR (``decisive`` 1) or AND (``decisive`` 0) of expectations."""

    def g(p):
        vals = [f(p) for f in fs]
        if decisive in vals:
            return decisive
        return None if None in vals else 1 - decisive

    return g


def THEN(first, then):
    """A ranked prior: ``first``'s parts at the top weight (FIRST), ``then``'s one rank below
    (NEXT), the rest cold."""

    def g(p):
        a, b = first(p), then(p)
        if a == 1:
            return 2
        if b == 1:
            return 0.5
        return None if None in (a, b) else 0

    return g


def OR(*fs):
    return _combine(fs, 1)


def AND(*fs):
    return _combine(fs, 0)


ROOMS = ("room",)
CORR = ("corr",)
ANY = None
DEEP = dict(dmin=0.62)  # ramp 0.4..0.6
NEAR = dict(dmax=0.15)  # 1 - ramp 0.2..0.4
FRONT = dict(dmax=0.38)  # 1 - ramp 0.4..0.6: the nearer half
FAR = dict(dmin=0.85)  # ramp 0.7..0.85 (rooms straddle it; judged loosely)
MID_LO, MID_HI = 0.38, 0.62
LEFT = dict(amax=0.42)
RIGHT = dict(amin=0.58)
DEADENDS = None  # judged separately (map-specific)

# (text, expectation, transposed text or None = translate(text) or "same")
CASES = [
    # --- types / sides
    ("in the corridor", E(CORR), "same"),
    ("The target is somewhere in the hallway.", E(CORR), "same"),
    ("in one of the rooms", E(ROOMS), "same"),
    ("it's in an office", E(ROOMS), "same"),
    ("in the bottom rooms", E(ROOMS, "B"), None),
    ("Bottom rooms!", E(ROOMS, "B"), None),
    ("in the rooms on the south side", E(ROOMS, "B"), None),
    ("the southern offices", E(ROOMS, "B"), None),
    ("one of the upper rooms", E(ROOMS, "A"), None),
    ("the rooms north of the corridor", E(ROOMS, "A"), None),
    ("north of the corridor", E(ROOMS, "A"), None),
    ("south of the hallway", E(ROOMS, "B"), None),
    ("on the north side of the building", E(ROOMS, "A"), None),
    ("in the rooms below the corridor", E(ROOMS, "B"), "in the rooms to the right of the corridor"),
    ("below the corridor", E(ROOMS, "B"), "to the right of the corridor"),
    ("the rooms on either side of the corridor", E(ROOMS), "same"),
    ("rooms on both sides of the hallway", E(ROOMS), "same"),
    ("in the corridor or in one of the top rooms", OR(E(CORR), E(ROOMS, "A")), None),
    ("the corridor and the bottom rooms", OR(E(CORR), E(ROOMS, "B")), None),
    ("top and bottom rooms", E(ROOMS), None),
    ("in the north or south rooms", E(ROOMS), None),
    ("the left half of the building", E(ANY, **LEFT), None),
    ("the west wing", E(ANY, **LEFT), None),
    ("east side rooms", E(ROOMS, **RIGHT), None),
    ("in the lower right quadrant", E(ROOMS, "B", **RIGHT), None),
    ("the top-left room", E(ROOMS, "A", **LEFT), None),
    ("the southeast corner", E(ROOMS, "B", **FAR), None),
    ("in a corner room", OR(E(ROOMS, dmax=0.05), E(ROOMS, **FAR)), "same"),
    ("somewhere off the main corridor", E(ROOMS), "same"),
    ("in a side room off the hallway", E(ROOMS), "same"),
    ("in the rooms along the corridor", E(ROOMS), "same"),
    ("the central rooms", E(ROOMS, dmin=MID_LO, dmax=MID_HI), "same"),
    ("in the main hall", E(CORR), "same"),
    # --- depth
    ("deep in the corridor", E(CORR, **DEEP), "same"),
    ("far down the hallway", E(CORR, **DEEP), "same"),
    ("at the far end of the corridor", E(CORR, **FAR), "same"),
    ("at the end of the hall", E(CORR, **FAR), "same"),
    ("all the way at the end of the corridor", E(CORR, **FAR), "same"),
    ("at either end of the corridor", OR(E(CORR, **FAR), E(CORR, **NEAR)), "same"),
    ("in the room at the end of the corridor", E(ROOMS, dmin=0.75), "same"),
    ("the farthest rooms", E(ROOMS, dmin=0.75), "same"),
    ("in the back offices", E(ROOMS, **DEEP), "same"),
    ("towards the back of the building", E(ANY, **DEEP), "same"),
    ("halfway down the corridor", E(CORR, dmin=MID_LO, dmax=MID_HI), "same"),
    ("mid-corridor", E(CORR, dmin=MID_LO, dmax=MID_HI), "same"),
    ("in the middle rooms", E(ROOMS, dmin=MID_LO, dmax=MID_HI), "same"),
    ("in the first half of the corridor", E(CORR, dmax=0.35), "same"),
    ("near the entrance", E(ANY, **NEAR), "same"),
    ("close to where we came in", E(ANY, **NEAR), "same"),
    ("right next to the entrance", E(ANY, **NEAR), "same"),
    ("it was left near the entrance", E(ANY, **NEAR), "same"),
    ("by the front door", E(ANY, **NEAR), "same"),
    ("not far from the start", E(ANY, **NEAR), "same"),
    ("in the rooms near the lobby", E(ROOMS, **NEAR), "same"),
    ("far from the entrance", E(ANY, dmin=0.45), "same"),
    # "far from" inside an item rules out only its depth; "farthest from" measures from there
    ("the rooms far from the entrance", E(ROOMS, dmin=0.45), "same"),
    ("the bottom rooms that are far from where we came in", E(ROOMS, "B", dmin=0.45), None),
    ("the rooms furthest from the entrance", E(ROOMS, dmin=0.75), "same"),
    ("in the near rooms", E(ROOMS, **NEAR), "same"),
    ("in front of the entrance", E(ANY, **NEAR), "same"),
    ("the near end of the corridor", E(CORR, **NEAR), "same"),
    ("at one of the ends of the corridor", OR(E(CORR, **FAR), E(CORR, **NEAR)), "same"),
    # the end on a side: the starts' end or the far one
    ("the west end of the hallway", E(CORR, **NEAR), None),
    ("the east end of the corridor", E(CORR, **FAR), None),
    ("in the corridor, near the top rooms", E(CORR), None),
    ("the bottom rooms, but not deep in the corridor", E(ROOMS, "B", dmax=0.35), None),
    ("in the middle or toward the end of the corridor", E(CORR, dmin=MID_LO), "same"),
    # a second place to look, a hedge, emphasis
    (
        "check the bottom rooms. if not there, try the top rooms",
        THEN(E(ROOMS, "B"), E(ROOMS)),
        None,
    ),
    ("the bottom rooms, though it might be in the corridor", THEN(E(ROOMS, "B"), E(CORR)), None),
    ("not in the bottom rooms, try the top ones", E(ROOMS, "A"), None),
    ("mainly the bottom rooms", E(ROOMS, "B"), None),
    # ruling out a list, a negation in the subject, ordering words, "ones", the verb "left"
    ("anywhere except the top rooms and the corridor", E(ROOMS, "B"), None),
    ("everywhere but the corridor and the bottom rooms", E(ROOMS, "A"), None),
    ("unlikely to be in the top rooms", NOT(E(ROOMS, "A")), None),
    ("I doubt it is in the corridor", E(ROOMS), "same"),
    ("neither end of the corridor", E(CORR, dmin=MID_LO, dmax=MID_HI), "same"),
    ("in the top or bottom rooms near the entrance", E(ROOMS, **NEAR), None),
    ("start in the bottom rooms, then the corridor", THEN(E(ROOMS, "B"), E(CORR)), None),
    ("check the top rooms last", THEN(NOT(E(ROOMS, "A")), E(ROOMS, "A")), None),
    ("search from the entrance to the far end of the corridor", E(CORR), "same"),
    ("we already checked the corridor", E(ROOMS), "same"),
    (
        "maybe near the entrance, but more likely deep in the bottom rooms",
        THEN(E(ROOMS, "B", **DEEP), E(ANY, **NEAR)),
        None,
    ),
    ("the far rooms first, then the near ones", THEN(E(ROOMS, **DEEP), E(ROOMS, **NEAR)), "same"),
    ("We left the target in the bottom rooms.", E(ROOMS, "B"), "We left it in the right rooms."),
    ("the western end of the corridor, in the bottom rooms", E(ROOMS, "B", **NEAR), None),
    ("near the west end of the hall", E(CORR, **NEAR), None),
    (
        "likely the far end, possibly the middle",
        THEN(E(ANY, **FAR), E(ANY, dmin=MID_LO, dmax=MID_HI)),
        "same",
    ),
    (
        "stay out of the top rooms; the mug is somewhere near the far end",
        AND(E(ANY, **FAR), NOT(E(ROOMS, "A"))),
        None,
    ),
    # a contracted "not"
    ("it can't be in the corridor", E(ROOMS), "same"),
    ("it shouldn't be in the top rooms", NOT(E(ROOMS, "A")), None),
    # one side of the middle, "between" two depths, a count of rooms from the entrance
    ("beyond the middle of the corridor", E(CORR, **DEEP), "same"),
    ("past the halfway point", E(ANY, **DEEP), "same"),
    ("more than halfway down the hall", E(CORR, **DEEP), "same"),
    ("in the northern offices past the middle", E(ROOMS, "A", **DEEP), None),
    ("between the middle and the end of the corridor", E(CORR, **DEEP), "same"),
    ("before the middle", E(ANY, **FRONT), "same"),
    ("in the rooms before the middle of the corridor", E(ROOMS, **FRONT), "same"),
    ("between the entrance and the middle", E(ANY, **FRONT), "same"),
    ("the bottom rooms up to the middle", E(ROOMS, "B", **FRONT), None),
    ("in the first few rooms", E(ROOMS, **NEAR), "same"),
    ("the far rooms on either side", E(ROOMS, **DEEP), "same"),
    ("in the last few rooms", E(ROOMS, dmin=0.75), "same"),
    ("in the bottom rooms, not the first ones", E(ROOMS, "B", dmin=0.45), None),
    # a wall says which side or end, no more
    ("along the bottom wall", E(ROOMS, "B"), None),
    ("against the north wall", E(ROOMS, "A"), None),
    ("near the back wall", E(ANY, **DEEP), "same"),
    ("nowhere near the entrance", E(ANY, **DEEP), "same"),
    ("right at the far end of the corridor", E(CORR, **FAR), "same"),
    ("the bottom rooms deep along the corridor", E(ROOMS, "B", **DEEP), None),
    (
        "The object is likely located deep in the corridor and within the bottom rooms",
        E(ROOMS, "B", **DEEP),
        None,
    ),
    ("deep in the corridor, in one of the lower rooms", E(ROOMS, "B", **DEEP), None),
    ("in the far south-east", E(ROOMS, "B", **RIGHT), None),
    # a hand: walking down a left-right corridor from the starts, its left is the top; across
    # the transposed (vertical) corridor, left is the west, side A as well
    ("the last room on the left of the corridor at the far end", E(ROOMS, "A", dmin=0.75), "same"),
    ("the rooms on the right side of the hallway", E(ROOMS, "B"), "same"),
    ("upper rooms near the far end", E(ROOMS, "A", dmin=0.75), None),
    ("near the end of the corridor, on the south side", E(ANY, "B", **FAR), None),
    # --- negation / exception
    ("not in the corridor", E(ROOMS), "same"),
    ("anywhere except the top rooms", NOT(E(ROOMS, "A")), None),
    ("everywhere but the top rooms", NOT(E(ROOMS, "A")), None),
    ("anything but the corridor", E(ROOMS), "same"),
    ("avoid the corridor", E(ROOMS), "same"),
    ("not in any of the rooms", E(CORR), "same"),
    ("in the rooms, but not the ones near the entrance", E(ROOMS, dmin=0.45), "same"),
    ("bottom rooms, excluding those near the start", E(ROOMS, "B", dmin=0.45), None),
    ("the top rooms, not the bottom ones", E(ROOMS, "A"), None),
    ("not in the top or bottom rooms", E(CORR), None),
    ("neither the top rooms nor the corridor", E(ROOMS, "B"), None),
    ("not in the bottom rooms or the corridor", E(ROOMS, "A"), None),
    ("top rooms or bottom rooms, but not near the entrance", E(ROOMS, dmin=0.45), None),
    ("skip the corridor and the bottom rooms", E(ROOMS, "A"), None),
    ("away from the corridor", E(ROOMS), "same"),
    ("not deep", E(ANY, dmax=0.35), "same"),
    ("somewhere other than the hallway", E(ROOMS), "same"),
    ("stay out of the corridor", E(ROOMS), "same"),
    # --- or / then / punctuation
    (
        "first the bottom rooms, then the far end of the corridor",
        THEN(E(ROOMS, "B"), E(CORR, **FAR)),
        None,
    ),
    ("either the top rooms or deep in the corridor", OR(E(ROOMS, "A"), E(CORR, **DEEP)), None),
    ("Probably a bottom room; maybe a top room.", THEN(E(ROOMS, "B"), E(ROOMS)), None),
    # a ranking: the place to look next weighs less; hedges rank below, "more likely" above
    ("the top rooms or else the bottom rooms", THEN(E(ROOMS, "A"), E(ROOMS)), None),
    ("if it is not in the bottom rooms, check the top rooms", THEN(E(ROOMS, "B"), E(ROOMS)), None),
    (
        "if you don't find it in the bottom rooms, try the top rooms",
        THEN(E(ROOMS, "B"), E(ROOMS)),
        None,
    ),
    ("possibly the corridor, probably the bottom rooms", THEN(E(ROOMS, "B"), E(CORR)), None),
    ("the bottom rooms are more likely than the top rooms", THEN(E(ROOMS, "B"), E(ROOMS)), None),
    ("go down the hallway and then into the rooms at the far end", E(ROOMS, **FAR), "same"),
    ("probably the bottom rooms, maybe the corridor", THEN(E(ROOMS, "B"), E(CORR)), None),
    ("maybe the top rooms, maybe the bottom rooms", E(ROOMS), None),
    (
        "it may be in the corridor, but more likely in the bottom rooms",
        THEN(E(ROOMS, "B"), E(CORR)),
        None,
    ),
    (
        "first the rooms near the entrance, and after that the deep ones",
        THEN(E(ROOMS, **NEAR), E(ROOMS, **DEEP)),
        "same",
    ),
    ("in the corridor near the top rooms", E(CORR), None),
    ("in a dead end", None, "same"),  # judged by eye against the room doors
    # --- verbs / intensifiers that collide with side words
    ("I left it in the bottom rooms", E(ROOMS, "B"), "I left it in the right rooms"),
    ("over by the far end of the corridor", E(CORR, **FAR), "same"),
    ("all over the bottom rooms", E(ROOMS, "B"), None),
    ("beside the corridor", E(ROOMS), "same"),
]

MUST_REJECT = [
    "the object is red",
    "somewhere in the building",
    "in the kitchen",
    "next to the elevator",
    "on the third floor",
    "upstairs",
    "the second room on the left",
    "the first room on the left",
    "the third door on the right",
    "in room 204",
    "within 5 meters of the entrance",
    "in the top rooms but not in the top rooms",
    "near the entrance and at the far end of the corridor",
    "deep in the corridor, close to the start",
    "before the middle, near the far end",
    "the first one on the left",
    "I have no idea",
    "on the robots' left",
    "in the last room",
    "outside the building",
    "the top rooms or the bathroom",
    "in the storage closet at the end",
]


def profile(w, parts):
    def row(sel):
        return " ".join(
            f"{min(9, int(w[p.mask].mean() * 10)) if p.mask.any() else '-'}" for p in sel
        )

    a = [p for p in parts if p.kind == "room" and p.side == "A"]
    b = [p for p in parts if p.kind == "room" and p.side == "B"]
    c = [p for p in parts if p.kind == "corr"]
    return f"A[{row(a)}] C[{row(c)}] B[{row(b)}]"


def judge(g, parts, exp, transposed):
    w = g.weights.T if transposed else g.weights
    if g.source == "rejected":
        return "REJECTED", w
    if exp is None:
        return "?", w
    bad = []
    for p in parts:
        e = exp(p)
        if e is None or not p.mask.any():
            continue
        m = float(w[p.mask].mean())
        if e == 1 and m < HOT:
            bad.append(f"{p.name}={m:.2f}<hot")
        elif e == 2 and m < FIRST:
            bad.append(f"{p.name}={m:.2f}<first")
        elif e == 0.5 and not NEXT[0] <= m <= NEXT[1]:
            bad.append(f"{p.name}={m:.2f}!=next")
        elif e == 0 and m > COLD:
            bad.append(f"{p.name}={m:.2f}>cold")
    return ("ok" if not bad else "WRONG " + ",".join(bad[:6])), w


_MAPS = list(maps())

#: phrasings the grammar reads otherwise on purpose (or cannot read), with the reason
LIMITS = {
    "near the entrance and at the far end of the corridor": (
        "'and' lists both ends, as 'the top and bottom rooms' lists both sides"
    ),
    "in the last room": "read as the last room of each side (Layout.last_room)",
}


def _case_params() -> list:
    return [
        pytest.param(text, exp, ttext, id=text[:50], marks=_limit(text))
        for text, exp, ttext in CASES
        if exp is not None
    ]


def _limit(text: str) -> list:
    why = LIMITS.get(text)
    return [pytest.mark.xfail(strict=True, reason=why)] if why else []


@pytest.mark.parametrize(("text", "exp", "ttext"), _case_params())
def test_a_phrasing_grounds_where_a_person_would_expect(text, exp, ttext) -> None:
    wrong = []
    for name, grid, starts, parts, transposed, _ in _MAPS:
        t = text if not transposed or ttext == "same" else (ttext or translate(text))
        verdict, w = judge(ground_prior(t, grid, starts), parts, exp, transposed)
        if verdict != "ok":
            wrong.append(f"[{name}] {verdict} {t!r}: {profile(w, parts)}")
    assert not wrong, "\n".join(wrong)


@pytest.mark.parametrize("text", [pytest.param(t, id=t[:50], marks=_limit(t)) for t in MUST_REJECT])
def test_a_phrasing_that_cannot_be_grounded_is_rejected(text: str) -> None:
    _, grid, starts, parts, _, _ = _MAPS[0]
    g = ground_prior(text, grid, starts)
    assert g.source == "rejected" and g.warnings, profile(g.weights, parts)
