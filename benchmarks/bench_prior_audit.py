"""The prior grammar against eleven audits of natural-language priors (issue 8).

Audits 6 to 16 (``benchmarks/prior_audit/``) are 185, 188, 203, 184 and 7 x 200 prior texts
that a helper wrote as users would (terse, chatty, hedged, ranked, negated, "already
searched", corrected, with typos, counts, stories, texts to reject), each with what a careful
reader means written down before it was run: per part of the test building of
``tests/reasoning/test_prior.py`` (T the top rooms, B the bottom rooms, C the corridor) a
mean weight, or hot and cold rooms / corridor bands of a depth profile (see ``PROFILES``);
``note="reject"`` marks a text nobody could place, whose rejection is the right answer.
Audit 6 was read while its rules were written; audits 7 to 15 were held out (written against
frozen copies) until their faults were read; audit 16 (written against 2ba7388, measured at
0f09342) has not been read.

Each text is classed:

- A: the reading matches (within 0.1 on every judged part; a text to reject: it was
  rejected); its warnings, if any, were
  read and only name dropped asides or typos that were read (``audit*_warn_ok.json``);
  ``A?`` is a correct reading with a warning nobody has read yet;
- C: rejected (uniform weights with a warning) although a person understands it;
- D: a silent misreading (grounded, no warning, contradicting the meaning);
- E: a misreading with a warning.

Printed: the counts per audit, and with ``--show D,E`` the texts of those classes with what
was expected and what came out.

    python benchmarks/bench_prior_audit.py [--audits 6,...,16] [--show D,E] [--json out.json]
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests" / "reasoning"))
sys.path.insert(0, str(HERE / "prior_audit"))  # (the case files share _cases.py)

from test_prior import STARTS, building  # noqa: E402

from comres.reasoning.prior import ground_prior  # noqa: E402

ROOM_COLS = [2, 14, 26, 38, 50, 62]
TOP_R, BOT_R, CORR_R = slice(17, 26), slice(34, 43), slice(28, 32)
#: profile -> (hot rooms, cold rooms, hot corridor bands, cold corridor bands); rooms and bands
#: where a depth ramp is still rising are judged by neither
PROFILES: dict[str, tuple[list[int], list[int], Any, Any]] = {
    "deep": ([4, 5], [0, 1, 2], [(56, 80)], [(0, 30)]),
    "end": ([5], [0, 1, 2, 3], [(70, 80)], [(0, 40)]),
    "last": ([5], [0, 1, 2], [(70, 80)], [(0, 40)]),
    "near": ([0, 1], [3, 4, 5], [(0, 16)], [(36, 80)]),
    "mid": ([2, 3], [0, 5], [(34, 46)], [(0, 12), (66, 80)]),
    "away": ([3, 4, 5], [0, 1], [(36, 80)], [(0, 16)]),
    "notend": ([0, 1, 2, 3], [5], [(0, 50)], [(72, 80)]),
    "nearhalf": ([0, 1, 2], [4, 5], [(0, 30)], [(56, 80)]),
    "corners": ([0, 5], [2, 3], None, None),
    "dead": ([2, 3, 4, 5], [0, 1], None, None),
}
TOLERANCE = 0.1


def room_mean(w: np.ndarray, rows: slice, idx: Any) -> float:
    return float(np.mean([w[rows, ROOM_COLS[i] : ROOM_COLS[i] + 9].mean() for i in idx]))


def band_mean(w: np.ndarray, bands: list[tuple[int, int]]) -> float:
    return float(np.concatenate([w[CORR_R, a:b].ravel() for a, b in bands]).mean())


def judge(w: np.ndarray, part: str, spec: Any) -> list[tuple[str, float, float]]:
    """The checks of one part: (label, expected, got)."""
    if spec is None:
        return []
    rows = {"T": TOP_R, "B": BOT_R}.get(part)
    whole = room_mean(w, rows, range(6)) if rows else band_mean(w, [(0, 80)])
    if isinstance(spec, (int, float)):
        return [(part, float(spec), whole)]
    if isinstance(spec, tuple) and spec[0] == "le":  # at most
        return [(part + "<=", float(spec[1]), whole if whole > spec[1] else float(spec[1]))]
    if isinstance(spec, tuple):
        prof, hot, cold = spec
        hr, cr, hb, cb = PROFILES[prof]
        out = []
        for lab, val, rr, bb in (("hot", hot, hr, hb), ("cold", cold, cr, cb)):
            if val is not None:
                got = room_mean(w, rows, rr) if rows else band_mean(w, bb)
                out.append((f"{part}.{prof}.{lab}", float(val), got))
        return out
    return [
        (f"{part}[{k}]", float(v), room_mean(w, rows, [k]) if rows else band_mean(w, [k]))
        for k, v in spec.items()
    ]


def load(n: int) -> tuple[list[dict[str, Any]], dict[str, bool]]:
    """Audit ``n``'s cases and its reviewed warnings."""
    spec = importlib.util.spec_from_file_location(
        f"audit{n}", HERE / "prior_audit" / f"audit{n}.py"
    )
    if spec is None or spec.loader is None:
        raise ValueError(f"no audit {n} in {HERE / 'prior_audit'}")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    ok = json.loads((HERE / "prior_audit" / f"audit{n}_warn_ok.json").read_text())
    return list(module.CASES), ok


def classify(case: dict[str, Any], warn_ok: dict[str, bool], grid: np.ndarray) -> dict[str, Any]:
    g = ground_prior(case["text"], grid, STARTS)
    checks = [c for p in "TBC" for c in judge(g.weights, p, case[p])]
    bad = [c for c in checks if abs(c[1] - c[2]) > TOLERANCE + 1e-6]
    if case["note"] == "reject":  # nobody could say where: a rejection is the right answer
        cls = "A" if g.source != "text" else ("E" if g.warnings else "D")
    elif g.source != "text":
        cls = "C"
    elif bad:
        cls = "E" if g.warnings else "D"
    elif not g.warnings:
        cls = "A"
    else:
        cls = {True: "A", False: "B"}.get(warn_ok.get(case["text"]), "A?")  # type: ignore[arg-type]
    return {
        "text": case["text"],
        "cls": cls,
        "warnings": list(g.warnings),
        "bad": [(a, b, round(x, 2)) for a, b, x in bad],
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--audits", default="6,7,8,9,10,11,12,13,14,15,16")
    ap.add_argument("--show", default="", help="classes whose texts to print, e.g. D,E")
    ap.add_argument("--json", default=None, help="write every case's class here")
    args = ap.parse_args(argv)
    grid = building()
    show = set(filter(None, args.show.split(",")))
    everything = {}
    for n in (int(a) for a in args.audits.split(",")):
        cases, warn_ok = load(n)
        rows = [classify(c, warn_ok, grid) for c in cases]
        counts = {k: sum(r["cls"] == k for r in rows) for k in ("A", "A?", "B", "C", "D", "E")}
        print(f"audit {n}: {len(rows)} texts, " + ", ".join(f"{k} {v}" for k, v in counts.items()))
        for r in rows:
            if r["cls"] in show:
                print(
                    f"  {r['cls']} {r['text']!r}: "
                    + "; ".join(f"{a} {b} got {x}" for a, b, x in r["bad"])
                )
                for w in r["warnings"]:
                    print(f"      warning: {w}")
        everything[f"audit{n}"] = rows
    if args.json:
        Path(args.json).write_text(json.dumps(everything, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
