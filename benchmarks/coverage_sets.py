"""Why the observable set is free space plus one wall layer (docs/deviations.md, D1).

Runs the greedy planner for a fixed number of steps without stopping and prints, per scale,
the share of known cells under two candidate denominators: the reachable free space dilated by
the radius-2 disc (the spec's literal reading) and by one cell (comres's observable set).

    python benchmarks/coverage_sets.py [--steps 700] [--map-seed 0]
"""

from __future__ import annotations

import argparse

import numpy as np
from scipy import ndimage

from comres.planners.registry import make_planner
from comres.simulation.episode import EpisodeConfig, Simulator
from comres.world.generator import generate_building
from comres.world.world import GUARANTEED_RADIUS, disc_offsets


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=700)
    ap.add_argument("--map-seed", type=int, default=0)
    args = ap.parse_args()
    r = GUARANTEED_RADIUS
    disc = np.zeros((2 * r + 1, 2 * r + 1), bool)
    off = disc_offsets(r)
    disc[off[:, 0] + r, off[:, 1] + r] = True
    for scale in ("small", "medium", "large"):
        world = generate_building(scale, args.map_seed)
        disc_set = ndimage.binary_dilation(world.reachable, structure=disc)
        sim = Simulator(world, make_planner("greedy"), EpisodeConfig(seed=0))
        for _ in range(args.steps):
            sim.advance()
        known = sim.known_union
        print(
            f"{scale:6s} after {args.steps} steps: known / disc-dilated set "
            f"{(known & disc_set).sum() / disc_set.sum():.3f}, known / observable (3x3) "
            f"{(known & world.observable).sum() / world.observable.sum():.3f}"
        )


if __name__ == "__main__":
    main()
