"""What ``comres run`` says about a search prior before the episode, and where it puts the
target when asked to draw it inside the prior's region (``--target-in-prior``).

The check grounds the prior twice: on an unknown map (what the planner starts from: how the
words were understood) and on the simulator's ground truth (what they mean in this
building). The second is a diagnostic for the user only; no planner sees it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from comres.planners.base import RobotSpec
from comres.world.cells import Position
from comres.world.world import World

__all__ = ["prior_messages", "target_in_prior", "target_message", "team_starts"]

#: share of the reachable free cells above which a likely region hardly narrows a search
BROAD_SHARE = 0.9


def team_starts(
    world: World, n: int, specs: Sequence[RobotSpec] | None, starts: Sequence[Position] | None
) -> list[Position]:
    """The start cells the simulator will use: the given ones, else its default (the team at
    the entrance, the same gap as :class:`comres.simulation.episode.Episode`)."""
    from comres.simulation.starts import default_starts

    if starts:
        return [(int(r), int(c)) for r, c in starts]
    team = list(specs) if specs else [RobotSpec()]
    return default_starts(world, n, min_gap=max(2.0, max(s.d_safe for s in team)))


def prior_messages(task: Any, world: World, starts: Sequence[Position]) -> list[str]:
    """Lines for stderr: how the prior was understood, and what it means on this map.

    Parameters
    ----------
    task : TaskSpec
        With ``prior`` and/or ``prior_regions``.
    world : World
    starts : sequence of (row, col)
        The team's start cells.

    Returns
    -------
    list of str
        Each already prefixed ``comres run: prior:``; warnings say ``warning:``.
    """
    from comres.reasoning.prior import ground_task_prior

    head = "comres run: prior:"
    cells = list(starts)
    start_view = ground_task_prior(task, np.full(world.shape, -1, np.int8), cells)
    out = [f"{head} {w}" for w in start_view.warnings]
    if start_view.informative and start_view.regions:
        out.append(f"comres run: prior understood as: {_regions(start_view)}")
    full = ground_task_prior(task, world.ground_truth, cells)
    if not full.informative:
        if start_view.informative:
            why = "; ".join(full.warnings) or "uniform weights"
            out.append(
                f"{head} warning: on the whole map the prior names no region ({why}); the "
                "search is guided only while the map is partly known"
            )
        return out
    if not start_view.informative and full.regions:
        # the words name nothing on the blank map of step 0, but the planner grounds the
        # prior again on every coordination step's map
        out.append(
            f"comres run: prior understood as: {_regions(full)} (on the whole map; the "
            "planner uses it once its map shows such a region)"
        )
    free = world.reachable
    likely = (full.weights >= 0.5) & free
    n_free, n_likely = int(free.sum()), int(likely.sum())
    share = n_likely / max(n_free, 1)
    out.append(
        f"{head} on the whole map the likely region holds {n_likely} of the {n_free} "
        f"reachable free cells ({share:.1%})"
    )
    if n_likely == 0:
        out.append(
            f"{head} warning: no reachable free cell of this map is likely once it is known: "
            "the words fit this building poorly and guide the search only while the map is "
            "partly known (a structured prior, --prior-regions, names places exactly)"
        )
    elif share >= BROAD_SHARE:
        out.append(
            f"{head} warning: the likely region covers {share:.0%} of the reachable space; "
            "the prior hardly narrows the search on this map"
        )
    return out


def _regions(grounded: Any) -> str:
    return "; ".join(
        f"{'unlikely' if r.excluded else 'likely'} '{r.name}'" for r in grounded.regions
    )


def target_message(
    task: Any,
    world: World,
    starts: Sequence[Position],
    target: Position,
    *,
    drawn_in_prior: bool = False,
) -> str:
    """A line for stderr when the prior, grounded on the whole map, does not weigh the
    target's cell as likely ("" otherwise): such a search is expected to be slower with the
    prior than without it. ``drawn_in_prior``: the target came from :func:`target_in_prior`,
    whose rule is the benchmark's own and can differ from the grounding at the edges."""
    from comres.reasoning.prior import ground_task_prior

    full = ground_task_prior(task, world.ground_truth, list(starts))
    likely = (full.weights >= 0.5) & world.reachable
    if not full.informative or not likely.any() or likely[target]:
        return ""
    where = f"comres run: prior: the target {tuple(target)} lies outside the likely region"
    if drawn_in_prior:
        return (
            f"{where} as the planner grounds it on the whole map, though inside the prior's "
            "region by the benchmark's rule (the two differ at the edges)"
        )
    return (
        f"{where}, so the prior points the team away from it (--target-in-prior draws a "
        "target inside)"
    )


def target_in_prior(
    world: World,
    task: Any,
    starts: Sequence[Position],
    specs: Sequence[RobotSpec] | None,
    seed: int,
) -> Position:
    """A seeded search target inside the region the prior names, as the benchmark draws one
    for ``target_region: prior`` (its own rule, independent of the planner's grounding;
    farther than the largest sensor range from every start when the region allows).

    Raises
    ------
    ValueError
        The task has no prior.
    """
    from comres.benchmark.config import TaskEntry
    from comres.benchmark.scenarios import _sample_target, task_region_mask

    prior = getattr(task, "prior", None)
    regions = list(getattr(task, "prior_regions", ()) or ())
    if not (prior or regions):
        raise ValueError("--target-in-prior needs a prior (--prior, --prior-regions, ...)")
    entry = TaskEntry.model_validate(
        {"kind": "search", "prior": prior, "prior_regions": regions, "target_region": "prior"}
    )
    region = task_region_mask(world, entry, starts)
    reach = max(s.sensor_range for s in (list(specs) if specs else [RobotSpec()]))
    return _sample_target(world, starts, np.random.default_rng(seed), region, reach + 1)
