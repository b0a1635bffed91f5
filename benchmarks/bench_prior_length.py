"""How long a prior in words takes to ground, by its length (issue 8).

Long priors must not stall a run: a comma list of hundreds of places, a long description,
the paper's sentence repeated. Each text is grounded on a generated large building (150 x
150) with its entrance starts; printed per text: its length in characters, and the median
and minimum wall-clock seconds of ``--repeats`` groundings (the layout inference included,
as every coordination call pays it).

    python benchmarks/bench_prior_length.py [--sizes 10,100,1000] [--repeats 5]
"""

from __future__ import annotations

import argparse
import statistics
import time

from _machine import machine_line  # benchmarks/ is on sys.path

from comres.reasoning.prior import ground_prior
from comres.world.generator import SCALE_ROBOTS, generate_building
from comres.world.sampling import sample_starts

PAPER = "the object is likely located deep in the corridor and within the bottom rooms"
SHAPES = {
    "comma list of depths": lambda n: ", ".join(["deep"] * n),
    "comma list of places": lambda n: ", ".join(["the corridor, deep"] * n),
    "'or' list": lambda n: " or ".join(["the top rooms near the entrance"] * n),
    "sentences": lambda n: " ".join([PAPER + "."] * n),
}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="10,100,1000", help="items per text, comma-separated")
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
    world = generate_building("large", 0)
    starts = sample_starts(world, SCALE_ROBOTS["large"], 0)
    print(machine_line())
    print(f"{'text':24s} {'items':>6s} {'chars':>7s} {'median s':>9s} {'min s':>7s}")
    for name, make in SHAPES.items():
        for n in sizes:
            text = make(n)
            times = []
            for _ in range(args.repeats):
                t0 = time.perf_counter()
                ground_prior(text, world.ground_truth, starts)
                times.append(time.perf_counter() - t0)
            print(
                f"{name:24s} {n:6d} {len(text):7d} {statistics.median(times):9.3f}"
                f" {min(times):7.3f}"
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
