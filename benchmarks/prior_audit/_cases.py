"""What the audit case files share: ``case()`` and the names of the depth profiles.

A case is a text and, per part, T (top rooms), B (bottom rooms), C (corridor) one of: a
number v (the part's mean must be v, within 0.1); a tuple (profile, hot, cold) (the rooms or
corridor bands of that depth profile must be ``hot``, those of the opposite depth ``cold``;
None: not judged; ``PROFILES`` in ``bench_prior_audit.py``); a dict {room index 0..5: v}
(rooms) or {(col0, col1): v} (corridor bands); ("le", v) (at most v); None (not judged).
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
CO = "corners"
DE = "dead"
