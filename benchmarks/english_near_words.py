"""Regenerate ``src/comres/reasoning/prior_english.py``'s word list (prints it).

Needs pyspellchecker 0.9.1 (``pip install pyspellchecker==0.9.1``; it is no dependency of
the package): the English words of frequency 50 or more that the prior lexicon does not know
and that are one edit from a word the typo reader may read a typo as.

    python benchmarks/english_near_words.py
"""

from __future__ import annotations

import gzip
import json
from importlib import resources

from comres.reasoning.prior_spelling import _KNOWN, _PLACE_NOUNS, _TARGETS, _one_edit


def main() -> int:
    data = resources.files("spellchecker") / "resources" / "en.json.gz"
    freq = json.loads(gzip.decompress(data.read_bytes()))
    fillers = [t for t in _TARGETS if len(t) >= 6]
    near = {
        w
        for w, n in freq.items()
        if n >= 50
        and w.isalpha()
        and w not in _KNOWN
        and (
            (len(w) >= 6 and any(_one_edit(w, t) for t in fillers))
            or (len(w) >= 5 and any(_one_edit(w, p) for p in _PLACE_NOUNS))
        )
    }
    print(" ".join(sorted(near)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
