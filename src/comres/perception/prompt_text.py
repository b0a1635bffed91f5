"""The text half of the planner's input Z_t, built from the same data as the rendered image.

Structure (a paraphrase of the reference prompt, reference-code.md §8.2, fixed order):

1. Mission paragraph for ``explore`` or ``search``; with the image on it names the image's
   colours and markers that are actually drawn (skeleton hint only with the skeleton switch,
   frontier hint only with the frontier switch).
2. With the prior switch and a non-empty ``inp.task.prior``: the prior verbatim under the heading
   ``Environment description:``; then grounded guidance under ``Spatial guidance:`` when there
   is any (a structured prior alone, regions or a heat map, has only this part).
3. Grid size and the coordinate convention, in the same words as the image title
   (:data:`comres.perception.render.CONVENTION`).
4. Robot states, one line per robot: id, position, heading.
5. With the frontier switch: the frontier clusters, one line per cluster in id order:
   id, representative and size (the same ids as the image labels).
6. The output instruction with a strictly valid JSON example.
"""

from __future__ import annotations

import json
import math

from comres.perception.render import CONVENTION
from comres.perception.view import ViewSwitches
from comres.planners.base import CoordinationInput, RobotState

__all__ = ["build_prompt_text", "heading_words"]

_DIRECTIONS = (
    "right (+col)",
    "down-right (+row, +col)",
    "down (+row)",
    "down-left (+row, -col)",
    "left (-col)",
    "up-left (-row, -col)",
    "up (-row)",
    "up-right (-row, +col)",
)


def heading_words(heading: float) -> str:
    """The nearest of 8 directions of ``heading`` (radians, ``atan2(d_row, d_col)``), in words."""
    if not math.isfinite(heading):
        raise ValueError(f"heading must be finite, got {heading}")
    k = round(heading / (math.pi / 4)) % 8
    return _DIRECTIONS[k]


def _robot_line(r: RobotState, heterogeneous: bool) -> str:
    row, col = r.position
    line = f"Robot {r.id}: position ({row}, {col}), heading {heading_words(r.heading)}"
    if heterogeneous:
        line += (
            f", sensor range {r.spec.sensor_range:g} cells, "
            f"field of view {math.degrees(r.spec.fov):.0f} degrees, speed {r.spec.v_max} cell/step"
        )
    return line


def _example(inp: CoordinationInput) -> str:
    h, w = inp.shape
    ids = [r.id for r in inp.robots][:2] or [0]
    demo = {}
    for k, rid in enumerate(ids):
        r1, c1 = (h // 4 + 3 * k) % h, (w // 3 + 5 * k) % w
        r2, c2 = (h // 2 + 3 * k) % h, (2 * w // 3 + 5 * k) % w
        demo[str(rid)] = [[r1, c1], [r2, c2]]
    return json.dumps({"assignments": demo})


def build_prompt_text(
    inp: CoordinationInput,
    switches: ViewSwitches = ViewSwitches(),  # noqa: B008 (frozen, immutable default)
    *,
    prior_guidance: str | None = None,
    prior_overlay: bool = False,
    plan_drawn: bool = False,
) -> str:
    """Build the prompt text for one coordination step.

    Parameters
    ----------
    inp : CoordinationInput
        The same input the image is rendered from.
    switches : ViewSwitches
        Which parts of Z_t are present; must match the switches used for the image.
    prior_guidance : str, optional
        Spatial guidance grounded from the prior (e.g. named regions); included under its own
        heading when the prior switch is on.
    prior_overlay : bool
        The image carries the prior weight overlay (``render_map_png(prior_weights=...)``);
        the text then explains the red tint (only with the vision and prior switches).
    plan_drawn : bool
        The image shows the last plan's waypoints (``render_map_png(plan=...)``); the text
        then explains them (only with the vision switch).

    Returns
    -------
    str
        The prompt text (newline-separated, ends with a newline).
    """
    h, w = inp.shape
    n = len(inp.robots)
    vision, skel = switches.vision, switches.vision and switches.skeleton
    fronts = switches.frontiers
    parts: list[str] = []
    prior = (inp.task.prior or "").strip()
    # guidance belongs to a prior of the task's: its text or its structured regions
    guidance = (prior_guidance or "").strip() if prior or inp.task.prior_regions else ""
    # a structured prior alone (regions, a heat map) has no text: the guidance carries it
    described_in = (
        "the spatial guidance" if guidance and not prior else "the environment description"
    )

    if inp.task.kind == "search":
        mission = (
            f"You coordinate {n} robots searching an unknown indoor environment on a 2-D grid for "
            "a hidden target object. Find it as fast as possible: give each robot an ordered list "
            "of waypoints (row, col) so that the team covers the places where the target is most "
            "likely first."
        )
        if switches.prior and (prior or guidance):
            mission += f" Prioritise the areas named in {described_in}."
    else:
        mission = (
            f"You coordinate {n} robots exploring an unknown indoor environment on a 2-D grid. "
            "Explore as much of it as possible, as efficiently as possible: give each robot an "
            "ordered list of waypoints (row, col)."
        )
    if vision:
        mission += (
            " The image shows the shared map: white cells are unknown, grey cells are known free "
            "space, black cells are walls; robots are coloured circles labelled R<id> with a "
            "heading tick."
        )
    if vision and plan_drawn:
        mission += (
            " Small squares joined by a line in a robot's colour are the waypoints it was given "
            "last time."
        )
    if vision and switches.prior and prior_overlay:
        mission += (
            f" Red-tinted cells are where {described_in} suggests looking first "
            "(darker red = more likely)."
        )
    if skel:
        mission += (
            " Yellow lines are the topological skeleton of the known free space: favour skeleton "
            "junctions that act as room entrances leading to unexplored space, and give robots "
            "separate branches."
        )
    if fronts:
        where = " (blue triangles labelled with their id in the image)" if vision else ""
        mission += (
            f" Frontier clusters{where} mark the border between known free space and unknown "
            "space; use them as candidate targets and favour larger ones."
        )
    mission += (
        " Spread the robots over different regions, never give two robots the same waypoint, "
        "never send a robot into a wall, and aim at unknown space rather than at areas that are "
        "already explored."
    )
    parts.append(mission)

    if switches.prior and prior:
        parts.append("Environment description:\n" + prior)
    if switches.prior and guidance:
        parts.append("Spatial guidance:\n" + guidance)

    parts.append(f"Grid: {h} rows x {w} cols, 0-indexed; {CONVENTION}.")

    hetero = len({r.spec for r in inp.robots}) > 1
    parts.append(
        f"Robots (step {inp.step}):\n" + "\n".join(_robot_line(r, hetero) for r in inp.robots)
    )

    if fronts:
        clusters = inp.frontiers
        if clusters:
            lines = [
                f"Frontier {fc.id}: ({fc.representative[0]}, {fc.representative[1]}), "
                f"{fc.size} cells"
                for fc in clusters
            ]
            parts.append(
                "Frontier clusters (id: representative (row, col), size):\n" + "\n".join(lines)
            )
        else:
            parts.append("Frontier clusters: none.")

    ids = ", ".join(f'"{r.id}"' for r in inp.robots)
    parts.append(
        "Answer with one JSON object and nothing else (no markdown, no comments). Its key "
        f'"assignments" maps each robot id ({ids}) to a list of waypoints; each waypoint is '
        f"[row, col] with integers 0 <= row < {h} and 0 <= col < {w}. Each robot's waypoints "
        "should form a spatially coherent path along one corridor or skeleton branch. Example of "
        "the format (the numbers are placeholders):\n" + _example(inp)
    )
    return "\n\n".join(parts) + "\n"
