"""Benchmark of the planner's view: fuse + frontiers + skeleton + graph + render + text.

Large generated building (150 x 150), 6 robots, states reached by running the simulator with
the greedy planner. Prints per-stage and total wall-clock medians (ms) over repeated runs, the
minimum total, the median thread CPU time of the whole pass (what the pass costs when the
machine is shared), the image size in pixels and bytes, and the estimated GPT-4o image tokens
at detail "high".

    python benchmarks/bench_view.py [--steps 0 50 150 300] [--repeats 30] [--seed 0]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from comres.cli.render_cmd import load_world, simulate_to_step
from comres.perception.frontiers import extract_frontier_clusters
from comres.perception.prompt_text import build_prompt_text
from comres.perception.render import compute_layout, estimate_image_tokens, render_map_png
from comres.perception.skeleton import build_skeleton_graph, skeletonize_free
from comres.perception.view import ViewSwitches
from comres.planners.base import CoordinationInput, TaskSpec


def one_pass(local_maps: list[np.ndarray], sim: object, plan: object) -> tuple[dict, bytes, str]:
    c0 = time.thread_time()
    t0 = time.perf_counter()
    fused = np.maximum.reduce(local_maps)
    t1 = time.perf_counter()
    inp = CoordinationInput(
        step=sim.step,  # type: ignore[attr-defined]
        global_map=fused,
        robots=tuple(r.snapshot() for r in sim.robots),  # type: ignore[attr-defined]
        task=TaskSpec("search", prior="The object is likely deep in the corridor."),
    )
    fr = tuple(extract_frontier_clusters(fused, c_max=inp.c_max))
    t2 = time.perf_counter()
    sk = skeletonize_free(fused)
    t3 = time.perf_counter()
    build_skeleton_graph(sk, fused, fr)
    t4 = time.perf_counter()
    # hand the computed parts to the input's caches, as a planner reusing them would
    inp.__dict__["frontiers"] = fr
    inp.__dict__["skeleton"] = sk
    png = render_map_png(inp, ViewSwitches(), plan=plan)  # type: ignore[arg-type]
    t5 = time.perf_counter()
    text = build_prompt_text(inp, ViewSwitches(), prior_guidance="rows 86-103, cols 100-149")
    t6 = time.perf_counter()
    c6 = time.thread_time()
    t = {
        "cpu": c6 - c0,
        "fuse": t1 - t0,
        "frontiers": t2 - t1,
        "skeleton": t3 - t2,
        "graph": t4 - t3,
        "render": t5 - t4,
        "text": t6 - t5,
        "total": t6 - t0,
    }
    return t, png, text


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, nargs="+", default=[0, 50, 150, 300])
    ap.add_argument("--repeats", type=int, default=30)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    world = load_world("large", None, args.seed, "reference")
    print(f"world {world.name} {world.shape[0]}x{world.shape[1]}, seed {args.seed}, 6 robots")
    stages = ["fuse", "frontiers", "skeleton", "graph", "render", "text", "total"]
    print(
        "step  clusters  "
        + "  ".join(f"{s:>9}" for s in stages)
        + "  total-min  total-cpu   (median wall ms; min wall; median thread CPU ms)"
    )
    for step in args.steps:
        sim, plan = simulate_to_step(world, step, seed=args.seed, n_robots=6)
        maps = [r.local_map.copy() for r in sim.robots]
        one_pass(maps, sim, plan)  # warm caches (fonts, frame, ray tables)
        runs = [one_pass(maps, sim, plan) for _ in range(args.repeats)]
        med = {s: 1e3 * statistics.median(r[0][s] for r in runs) for s in stages}
        png, text = runs[-1][1], runs[-1][2]
        n_fr = len(extract_frontier_clusters(np.maximum.reduce(maps)))
        best = 1e3 * min(r[0]["total"] for r in runs)
        cpu = 1e3 * statistics.median(r[0]["cpu"] for r in runs)
        print(
            f"{sim.step:4d}  {n_fr:8d}  "
            + "  ".join(f"{med[s]:9.2f}" for s in stages)
            + f"  {best:9.2f}  {cpu:9.2f}"
        )
    lay = compute_layout(world.shape)
    print(
        f"image {lay.width}x{lay.height} px ({lay.cell_px} px/cell), {len(png)} bytes at the "
        f"last step; estimated image tokens: high {estimate_image_tokens(lay.width, lay.height)}, "
        f"low {estimate_image_tokens(lay.width, lay.height, 'low')}; prompt text {len(text)} chars"
    )


if __name__ == "__main__":
    main()
