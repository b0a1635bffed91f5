"""Per-call overhead of the comres planner outside the model: request building, parsing, checks.

Prints the median (of several runs) milliseconds of building the request (render + prompt + prior
grounding + schema), parsing a K-waypoint answer, and validating it, on the fused map of a greedy
episode at step 50 for each scale. Usage: ``python benchmarks/comres_vlm_overhead.py``.
"""

from __future__ import annotations

import functools
import statistics
import time

from comres.benchmark.protocols import PAPER_PRIOR
from comres.planners.base import TaskSpec
from comres.planners.comres_vlm import ComresPlanner
from comres.planners.greedy import GreedyPlanner
from comres.reasoning.parsing import parse_answer
from comres.reasoning.schema import format_answer
from comres.reasoning.validate import validate_plan
from comres.simulation.episode import EpisodeConfig, run_episode
from comres.world.generator import generate_building


class _Grab:
    def __init__(self, step: int) -> None:
        self.step, self.inp = step, None

    def on_plan(self, sim, inp, plan) -> None:
        if inp.step == self.step:
            self.inp = inp


def _median_ms(fn, n: int = 7) -> float:
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1000 * statistics.median(times)


def main() -> None:
    print("scale   robots  H x W     build_request  parse   validate  image_kB  (median ms)")
    for scale in ("small", "medium", "large"):
        world = generate_building(scale, 0)
        grab = _Grab(50)
        task = TaskSpec("explore", prior=PAPER_PRIOR)
        cfg = EpisodeConfig(task=task, seed=0, max_steps=51)
        run_episode(world, GreedyPlanner(), cfg, observer=grab)
        inp = grab.inp
        assert inp is not None
        planner = ComresPlanner(backend="offline")
        req = planner.build_request(inp)
        reps = [c.representative for c in inp.frontiers] or [inp.robots[0].position]
        answer = format_answer({r.id: reps[:8] for r in inp.robots})
        parsed = parse_answer(answer)
        t_build = _median_ms(functools.partial(planner.build_request, inp))
        t_parse = _median_ms(functools.partial(parse_answer, answer), n=50)
        t_val = _median_ms(functools.partial(validate_plan, parsed, inp), n=20)
        kb = len(req.image_png or b"") / 1024
        h, w = inp.shape
        print(
            f"{scale:7s} {len(inp.robots):6d}  {h:3d} x {w:3d}  {t_build:13.1f}  {t_parse:5.2f}"
            f"  {t_val:8.2f}  {kb:8.1f}"
        )


if __name__ == "__main__":
    main()
