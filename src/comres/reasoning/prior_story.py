"""The story before a place: "My cat got out of her carrier and I saw her run straight into
one of the bottom rooms near the far end".

A clause whose words before a place phrase (a preposition and, within four words, a side,
depth, region type or the entrance) hold a word the lexicon does not know, and nothing that
says where, how likely, "not" or "then", is the teller's story: :func:`story_breaks` ends a
sentence before the preposition, so that the prior grammar drops the story as an aside, with
a warning that names its words ("cannot ground 'cat, got, out'; that part is ignored"), and
reads the place. Before, the unknown words had rejected the whole prior. A story needs a
teller or a doer (a person, or a verb: "the intruder dropping a backpack in the hallway");
a bare noun phrase ("the storage closet at the end", "the third door on the right") is no
story, and what the robots do says nothing of the target. A sentence with a word that may
turn its meaning around ("never", "nobody", "nothing", "surprised", "wrong", "patrolled",
...) is left as it is (and rejected), as is a place that comes "out of" or "away from" the
story, and a phrase of the lexicon is never cut ("nowhere near", "close to").
"""

from __future__ import annotations

from comres.reasoning.prior_lexicon import MAX_PHRASE as _MAX_PHRASE
from comres.reasoning.prior_lexicon import PHRASES as _PHRASES
from comres.reasoning.prior_lexicon import PLACE_KINDS as _PLACE
from comres.reasoning.prior_lexicon import lex as _lex
from comres.reasoning.prior_lexicon import names_place, sentence_end, sentence_start

__all__ = ["story_breaks"]

#: prepositions that open the place of a story ("ran into", "left it in", "was working in")
_PREPOSITIONS = frozenset(
    {"in", "into", "inside", "at", "near", "by", "on", "to", "toward", "towards", "within"}
    | {"down", "through", "around", "along"}
)
#: words that end a clause: the story is looked for after the last of them
_CLAUSE_ENDS = frozenset({".", ";", ",", ":", "and", "but", "so", "then", "because"})
#: words before the preposition that make its place the one the target left ("out of")
_AWAY = frozenset({"out", "away", "far", "apart", "from", "of", "off"})
#: words that may turn a story around: such a clause is not dropped
_TURNS = frozenset(
    {"never", "nobody", "noone", "none", "nothing", "neither", "nor", "hardly", "barely"}
    | {"rarely", "seldom", "without", "surprised", "doubt", "doubts", "wrong", "false"}
    | {"lie", "lied", "lying", "except", "besides", "instead", "rather", "unless", "until"}
    | {"if", "whether", "wish", "no", "not", "unlikely", "impossible", "only"}
    | {"before", "after", "than", "else", "elsewhere", "other", "another", "either"}
    # searching verbs: "the guard walked the corridor" (the lexicon reads some as "searched")
    | {"patrolled", "scoured", "combed", "inspected", "cleaned", "mopped", "vacuumed"}
    | {"emptied", "tidied", "cleared", "walked", "toured", "surveyed", "ransacked"}
)
#: the symbol kinds that say something of where or how: a clause with one is no story
_SAYS = _PLACE | {"N:", "C:", "M:", "R:", "P:", "F:", "H:"}
#: a story has a teller or a doer: a person ("I saw her run ...") or a verb that reads as one
#: ("the intruder dropping a backpack", "the package was delivered"); a bare noun phrase
#: ("the storage closet at the end", "the third door on the right") is none
_PEOPLE = frozenset(
    {"i", "we", "he", "she", "they", "you", "someone", "somebody", "my", "our", "his", "her"}
    | {"their", "your", "me", "us", "him", "them"}
)
_VERBS = frozenset(
    {"got", "saw", "seen", "ran", "run", "put", "left", "had", "was", "were", "is", "are"}
    | {"went", "came", "took", "keeps", "keep", "kept", "spent", "lent", "lost", "fell"}
)
#: what the robots do ("the robots are parked at the entrance") says nothing of the target,
#: and an order ("move to the top rooms") is no story
_NOT_STORIES = frozenset({"robot", "robots", "team", "move", "check", "search", "look", "go"})


def _opens_place(words: list[str], k: int) -> bool:
    """Whether the preposition ``words[k]`` has a place word within four words after it."""
    for w in words[k + 1 : k + 5]:
        if w in _CLAUSE_ENDS:
            return False
        if names_place(w):
            return True
    return False


def _is_story(story: list[str]) -> bool:
    """Whether the words ``story`` before a place phrase are a story to drop (see the module)."""
    if len(story) < 2 or story[0] in _PREPOSITIONS or any(x in _NOT_STORIES for x in story):
        return False
    symbols = _lex(story)
    unknown = [s[1:] for s in symbols if s.startswith("?") and s[1:] in story]
    told = any(
        x in _PEOPLE or x in _VERBS or (len(x) > 4 and x.endswith(("ed", "ing"))) for x in story
    )
    return (
        bool(unknown)
        and told
        and not any(s[:2] in _SAYS or (s.startswith("?") and s[1:] not in story) for s in symbols)
    )


def _spans(out: list[str], rest: list[str]) -> bool:
    """Whether a phrase of the lexicon runs from the end of ``out`` into ``rest`` ("nowhere
    near", "close to", "move on to"): no sentence may end inside it."""
    joined = out[-_MAX_PHRASE:] + rest[:_MAX_PHRASE]
    cut = len(joined) - len(rest[:_MAX_PHRASE])
    return any(
        tuple(joined[i : i + n]) in _PHRASES
        for i in range(cut)
        for n in range(cut - i + 1, _MAX_PHRASE + 1)
    )


def _sentence_turns(words: list[str], k: int) -> bool:
    """Whether the sentence around ``words[k]`` has a word that may turn it around ("The
    guard patrolled in the corridor all night and saw nothing")."""
    a = sentence_start(words, k)
    b = sentence_end(words, k)
    return any(x in _TURNS for x in words[a:b])


def story_breaks(words: list[str]) -> list[str]:
    """``words`` (tokens) with a sentence end between each story clause and its place."""
    out: list[str] = []
    start = 0  # where the current clause starts in ``out``
    for k, w in enumerate(words):
        if (
            w in _PREPOSITIONS
            and len(out) > start
            and out[-1] not in _AWAY
            and _opens_place(words, k)
            and _is_story(out[start:])
            and not _spans(out, words[k:])
            and not _sentence_turns(words, k)
        ):
            out.append(".")
            start = len(out)
        out.append(w)
        if w in _CLAUSE_ENDS:
            start = len(out)
    return out
