"""What ``comres run`` says about a prior before the episode, and where it puts the search
target when asked to draw it inside the prior's region (``--target-in-prior``).

The check grounds the prior twice: on a blank map (what the planner starts from: how the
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

__all__ = ["prior_messages", "target_in_prior", "target_message", "team", "team_starts"]

#: share of the reachable free cells above which a likely region hardly narrows a search
BROAD_SHARE = 0.9
_HEAD = "comres run: prior:"


def team(n: int, specs: Sequence[RobotSpec] | None) -> list[RobotSpec]:
    """One spec per robot, as the simulator builds the team (default specs when none)."""
    return list(specs) if specs else [RobotSpec() for _ in range(n)]


def team_starts(
    world: World, n: int, specs: Sequence[RobotSpec] | None, starts: Sequence[Position] | None
) -> list[Position]:
    """The start cells the simulator will use: the given ones, else its default."""
    from comres.simulation.starts import team_default_starts

    if starts:
        return [(int(r), int(c)) for r, c in starts]
    return team_default_starts(world, team(n, specs))


def _likely(task: Any, world: World, starts: Sequence[Position]) -> tuple[Any, np.ndarray]:
    """The prior grounded on the ground truth, and its likely reachable free cells."""
    from comres.reasoning.prior import ground_task_prior

    full = ground_task_prior(task, world.ground_truth, list(starts))
    return full, (full.weights >= 0.5) & world.reachable & full.informative


def _regions(grounded: Any) -> str:
    """``likely 'bottom rooms'; less likely 'top rooms' (weight 0.50); unlikely 'corridor'``."""
    out, peak = [], max((r.weight for r in grounded.regions if not r.excluded), default=1.0)
    # (a region's weight is its peak: a text region's 1, or RANK_WEIGHT per rank below)
    for r in grounded.regions:
        if r.excluded:
            out.append(f"unlikely '{r.name}'")
        elif r.weight < peak:
            out.append(f"less likely '{r.name}' (weight {r.weight:.2f})")
        else:
            out.append(f"likely '{r.name}'" + (f" (weight {r.weight:.2f})" if r.weight < 1 else ""))
    return "; ".join(out)


def _has_words(task: Any) -> bool:
    """Whether part of the prior is text (grounded anew on every coordination step's map),
    not only boxes, polygons and heat maps (fixed on the grid)."""
    regions = getattr(task, "prior_regions", ()) or ()
    return bool(getattr(task, "prior", None)) or any("text" in e for e in regions)


def prior_messages(
    task: Any,
    world: World,
    starts: Sequence[Position],
    *,
    target: Position | None = None,
    drawn_in_prior: bool = False,
) -> list[str]:
    """Lines for stderr: how the prior was understood, and what it means on this map.

    Parameters
    ----------
    task : TaskSpec
        With ``prior`` and/or ``prior_regions``.
    world : World
    starts : sequence of (row, col)
        The team's start cells.
    target, drawn_in_prior : optional
        A search target: the line of :func:`target_message` ends the list (one grounding
        on the ground truth serves both).

    Returns
    -------
    list of str
        Prefixed ``comres run: prior`` (warnings say ``warning:``).
    """
    from comres.reasoning.prior import ground_task_prior

    blank = ground_task_prior(task, np.full(world.shape, -1, np.int8), list(starts))
    full, likely = _likely(task, world, starts)
    out = _meaning(task, world, blank, full, likely)
    line = "" if target is None else _target_line(likely, target, drawn_in_prior)
    return out + ([line] if line else [])


def _meaning(task: Any, world: World, blank: Any, full: Any, likely: np.ndarray) -> list[str]:
    """The lines of :func:`prior_messages` but the target's."""
    from comres.reasoning.prior import is_ranked

    n_free, n_likely = int(world.reachable.sum()), int(likely.sum())
    out = [f"{_HEAD} {w}" for w in blank.warnings]
    if blank.informative and blank.regions:
        out.append(f"comres run: prior understood as: {_regions(blank)}")
    elif n_likely and full.regions:
        # the words name nothing on the blank map of step 0, but the planner grounds the
        # prior again on every coordination step's map
        out.append(
            f"comres run: prior understood as: {_regions(full)} (on the whole map; the "
            "planner uses it once its map shows such a region)"
        )
    if not full.informative and not blank.informative and full.regions:
        out.append(  # understood, but every cell is as likely as any other
            f"comres run: prior understood as: {_regions(full)}; that is every cell alike, so "
            "it does not guide the team"
        )
    if not full.informative:
        if blank.informative:
            why = "; ".join(full.warnings) or "uniform weights"
            out.append(
                f"{_HEAD} warning: on the whole map the prior names no region ({why}); it "
                "guides the team only while the map is partly known"
            )
        return out
    share = n_likely / max(n_free, 1)
    holds = (
        f"{_HEAD} on the whole map the likely region holds {n_likely} of the {n_free} "
        f"reachable free cells ({share:.1%})"
    )
    if is_ranked(full.regions):  # "the bottom rooms, then the top rooms": the first's share
        top, second = sorted({r.weight for r in full.regions if not r.excluded})[::-1][:2]
        n_first = int(((full.weights >= (top + second) / 2) & world.reachable).sum())
        holds += f", the most likely part {n_first} ({n_first / max(n_free, 1):.1%})"
    out.append(holds)
    if n_likely == 0 and _has_words(task):
        out.append(
            f"{_HEAD} warning: no reachable free cell of this map is likely once it is known: "
            "the words fit this building poorly and guide the team only while the map is "
            "partly known (a structured prior, --prior-regions, names places exactly)"
        )
    elif n_likely == 0:
        out.append(
            f"{_HEAD} warning: the structured prior weighs no reachable free cell 0.5 or more "
            "(its regions lie in walls or rock, or their weights are below 0.5), so it does "
            "not steer the team towards any place the target can be"
        )
    elif share >= BROAD_SHARE:
        out.append(
            f"{_HEAD} warning: the likely region covers {share:.0%} of the reachable space; "
            "the prior hardly narrows where the team looks on this map"
        )
    return out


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
    whose rule is the benchmark's own reading of the words, independent of the grounding."""
    return _target_line(_likely(task, world, starts)[1], target, drawn_in_prior)


def _target_line(likely: np.ndarray, target: Position, drawn_in_prior: bool) -> str:
    if not likely.any() or likely[target]:
        return ""
    where = f"{_HEAD} the target {tuple(target)} lies outside the likely region"
    if drawn_in_prior:
        return (
            f"{where} as the planner grounds it on the whole map, though inside the prior's "
            "region by the benchmark's own rule (an independent reading of the words; the "
            "two can disagree widely)"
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
) -> tuple[Position, bool]:
    """A seeded search target inside the region the prior names, as the benchmark draws one
    for ``target_region: prior`` (its own rule, independent of the planner's grounding;
    farther than the largest sensor range from every start when the region allows).

    Returns
    -------
    ((row, col), bool)
        The target, and whether the region is narrower than the whole reachable space (when
        the rule names nothing on this map the target is drawn anywhere).

    Raises
    ------
    ValueError
        The task has no prior.
    """
    from comres.benchmark.config import TaskEntry
    from comres.benchmark.scenarios import sample_scenario_target, task_region_mask

    prior = getattr(task, "prior", None)
    regions = list(getattr(task, "prior_regions", ()) or ())
    if not (prior or regions):
        raise ValueError("--target-in-prior needs a prior (--prior, --prior-regions, ...)")
    entry = TaskEntry.model_validate(
        {"kind": "search", "prior": prior, "prior_regions": regions, "target_region": "prior"}
    )
    region = task_region_mask(world, entry, starts)
    narrower = bool((world.reachable & ~region).any())
    reach = max(s.sensor_range for s in team(len(starts), specs))
    rng = np.random.default_rng(seed)
    return sample_scenario_target(world, starts, rng, region, reach + 1), narrower
