"""Typos in the words of a prior: "probly", "beleive", "pls", and "bottm", "coridor".

A word the lexicon does not know is read as a filler or likelihood word when it is one edit
(a letter added, dropped, changed, or two swapped) from exactly one of them, both are at
least six letters long (five letters are too often a real word: "spill" is no "still"), and
it is not one edit from any word that names a place; a few short forms ("pls", "prob",
"dont", "b4") are listed. A word of five letters or more is read as a place word when it is
one edit from exactly one of the place nouns and sides of six letters or more
(``_PLACE_NOUNS``: "bottm", "coridor", "entrnce", "midle") and from no filler or likelihood
word. No English word is read as another (:mod:`comres.reasoning.prior_english`: "officer"
is no "office", "riddle" no "middle", "carrier" no "carried"). The prior says what it read
("read 'bottm' as 'bottom'"), so nothing changes silently; a shorter place word ("nrth",
"romms") is never guessed.
"""

from __future__ import annotations

import re
from functools import lru_cache

from comres.reasoning.prior_english import REAL_WORDS as _REAL_WORDS
from comres.reasoning.prior_lexicon import FILLERS as _FILLERS
from comres.reasoning.prior_lexicon import PHRASES as _PHRASES
from comres.reasoning.prior_lexicon import PLACE_KINDS as _PLACE

__all__ = ["respell"]

#: short forms and typos too short for the edit rule
_SHORT = {
    "pls": "please", "plz": "please", "prob": "probably", "probs": "probably",
    "prolly": "probably", "probly": "probably", "probaly": "probably", "def": "definitely",
    "defo": "definitely", "deffo": "definitely", "hav": "have", "u": "you", "ur": "your",
    "im": "i", "ive": "i have", "id": "i would", "dont": "do not", "doesnt": "does not",
    "didnt": "did not", "isnt": "is not", "arent": "are not", "wasnt": "was not",
    "werent": "were not", "cant": "can not", "couldnt": "could not", "shouldnt": "should not",
    "wouldnt": "would not", "wont": "will not", "theres": "there is",
    "mayb": "maybe", "mabye": "maybe", "maby": "maybe", "thx": "thanks", "shure": "sure",
    "mybe": "maybe", "prety": "pretty", "chek": "check", "chekc": "check", "serach": "search",
    "proly": "probably", "frist": "first", "teh": "the", "hte": "the", "adn": "and",
    "likly": "likely", "lkely": "likely", "serched": "searched", "seached": "searched",
    "maybee": "maybe", "thn": "then", "shud": "should", "nt": "not", "cheked": "checked",
    "chcked": "checked", "b4": "before", "1st": "first", "2nd": "second", "3rd": "third",
    "1s": "ones", "wud": "would", "cud": "could", "coz": "because", "cuz": "because",
    "neer": "near", "romm": "room", "rooom": "room", "coridoor": "corridor",
    "enterence": "entrance", "hallwy": "hallway", "da": "the", "tpo": "top", "bottem": "bottom",
    "chekd": "checked", "rms": "rooms", "nothin": "nothing", "shld": "should",
    "lowwer": "lower", "norht": "north", "nrth": "north", "sth": "south", "norh": "north",
    "nd": "end", "chk": "check", "lowr": "lower", "nthng": "nothing", "chckd": "checked",
    "roms": "rooms", "depp": "deep", "lookd": "looked", "evrywhere": "everywhere",
    "exept": "except", "bak": "back", "upr": "upper", "offcs": "offices", "lwr": "lower",
    "nxt": "next", "2x": "twice", "thnk": "think", "bttm": "bottom", "rite": "right",
    "sotuh": "south", "souht": "south", "noth": "north", "begining": "beginning",
    "smwhere": "somewhere", "nr": "near", "endd": "end", "der": "there", "twds": "towards",
    "twd": "toward", "abit": "a bit", "chekked": "checked", "nuthin": "nothing",
    "uppr": "upper", "classrms": "classrooms", "bk": "back", "halwy": "hallway",
    "haflway": "halfway", "clasrooms": "classrooms", "clasroom": "classroom", "befor": "before",
    "middel": "middle", "hal": "hall", "botm": "bottom", "thr": "the", "bilding": "building",
    "offises": "offices",
}  # fmt: skip
#: the place words a typo may be read as (nouns and sides, six letters or more: a shorter
#: one, or a preposition such as "beside", is too often one edit from another word)
_PLACE_NOUN_TEXT = (
    "bottom middle corridor corridors hallway hallways entrance office offices center centre "
    "corner corners northern southern eastern western passage passages chamber chambers "
    "deepest farthest furthest nearest"
)
_PLACE_NOUNS = frozenset(_PLACE_NOUN_TEXT.split())
_KNOWN = frozenset(w for key in _PHRASES for w in key) | _FILLERS
#: single words a typo may be read as: fillers and likelihood words (a "not" is never guessed:
#: where it stands says what it rules out, "excluded" is no "exclude")
_TARGETS = tuple(
    sorted(
        {w for w in _FILLERS if (_PHRASES.get((w,)) or ("",))[0][:2] not in _PLACE}
        | {k[0] for k, v in _PHRASES.items() if len(k) == 1 and v and v[0][:2] == "M:"}
    )
)
_PLACE_WORDS = tuple(
    sorted({k[0] for k, v in _PHRASES.items() if len(k) == 1 and v and v[0][:2] in _PLACE})
)


def _one_edit(a: str, b: str) -> bool:
    """Whether ``a`` and ``b`` differ by one insertion, deletion, change or swap."""
    if a == b or abs(len(a) - len(b)) > 1:
        return False
    if len(a) == len(b):
        diff = [i for i in range(len(a)) if a[i] != b[i]]
        if len(diff) == 1:
            return True
        i = diff[0]
        return len(diff) == 2 and diff[1] == i + 1 and a[i] == b[i + 1] and a[i + 1] == b[i]
    short, long_ = (a, b) if len(a) < len(b) else (b, a)
    i = next((i for i in range(len(short)) if short[i] != long_[i]), len(short))
    return short[i:] == long_[i + 1 :]


@lru_cache(maxsize=4096)
def _reading(word: str) -> str | None:
    if word in _KNOWN:
        return None
    if word in _SHORT:
        return _SHORT[word]
    if not word.isalpha() or len(word) < 5 or word in _REAL_WORDS:
        return None
    places = [p for p in _PLACE_WORDS if _one_edit(word, p)]
    if places:
        # (one place, or words of the same meaning: "offics" is "office" or "offices")
        same = len({_PHRASES[(p,)] for p in places}) == 1
        only = places[-1] if same and all(p in _PLACE_NOUNS for p in places) else None
        if only is None or any(_one_edit(word, t) for t in _TARGETS):
            return None
        return only
    if len(word) < 6:
        return None  # (five letters are too often a real word: "spill" is no "still")
    near = [t for t in _TARGETS if len(t) >= 6 and _one_edit(word, t)]
    return near[0] if len(near) == 1 else None


def respell(text: str) -> tuple[str, list[str]]:
    """``text`` with its typos read (see the module), and a note of what was read, if any."""
    read: dict[str, str] = {}

    def one(match: re.Match[str]) -> str:
        word = match.group(0)
        new = _reading(word.lower())
        if new is None:
            return word
        read[word.lower()] = new
        return new

    out = re.sub(r"(?<!['\u2019])\b[A-Za-z0-9]*[A-Za-z][A-Za-z0-9]*\b(?!['\u2019])", one, text)
    if not read:
        return text, []
    said = ", ".join(f"{k!r} as {v!r}" for k, v in read.items())
    return out, [f"read {said}"]
