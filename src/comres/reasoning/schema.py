"""The JSON answer the central planner asks for, built per call.

Shape (strict-mode compatible: every property required, ``additionalProperties: false``,
optional values as a union with null)::

    {
      "assignments": [
        {"robot_id": 0, "waypoints": [[12, 30], [14, 41]]},
        {"robot_id": 1, "waypoints": [[40, 8]]}
      ],
      "rationale": "short text or null"
    }

``robot_id`` is an ``enum`` of the team's ids, a waypoint is an integer ``[row, col]`` pair
(0-indexed, row 0 at the top), each robot gets 1 to ``K`` waypoints. With ``frontier_ids=True``
(an ablation, off by default: the paper has the model emit coordinates) every assignment also
carries ``"frontier_ids"``: a list of frontier cluster ids from the enumerated set, or null; the
planner visits the listed clusters' representatives after the coordinate waypoints, and then a
robot may have zero coordinate waypoints.

The schema is sent as a strict ``json_schema`` response format where the backend enforces it,
and :func:`answer_instruction` describes the same shape in words for every backend.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from typing import Any

from comres.world.cells import Position

__all__ = [
    "DEFAULT_MAX_WAYPOINTS",
    "SCHEMA_NAME",
    "answer_instruction",
    "answer_schema",
    "format_answer",
    "response_format",
]

#: Name under which the schema is sent (``json_schema.name``).
SCHEMA_NAME = "comres_plan"
#: Default upper bound K on waypoints per robot.
DEFAULT_MAX_WAYPOINTS = 8


def answer_schema(
    robot_ids: Sequence[int],
    shape: tuple[int, int],
    *,
    max_waypoints: int = DEFAULT_MAX_WAYPOINTS,
    frontier_ids: Sequence[int] | None = None,
) -> dict[str, Any]:
    """JSON schema of the answer for one coordination call.

    Parameters
    ----------
    robot_ids : sequence of int
        The team's robot ids (the ``robot_id`` enum).
    shape : (H, W)
        Grid shape; coordinates are bounded by ``0 .. max(H, W) - 1`` in the schema (a pair's
        items share one item schema) and checked per axis by the validator.
    max_waypoints : int
        K, the most waypoints one robot may get.
    frontier_ids : sequence of int or None
        When given, each assignment gets a nullable ``frontier_ids`` list drawn from this enum
        and ``waypoints`` may be empty.

    Returns
    -------
    dict
        A JSON schema (draft 2020-12 subset accepted by OpenAI strict mode).
    """
    ids = sorted({int(i) for i in robot_ids})
    if not ids:
        raise ValueError("answer_schema needs at least one robot id")
    if min(ids) < 0:
        raise ValueError(f"robot ids must be >= 0, got {ids}")
    h, w = (int(shape[0]), int(shape[1]))
    if h < 1 or w < 1:
        raise ValueError(f"grid shape must be positive, got {shape}")
    if max_waypoints < 1:
        raise ValueError(f"max_waypoints must be >= 1, got {max_waypoints}")
    pair = {
        "type": "array",
        "description": "[row, col], 0-indexed, row 0 at the top",
        "items": {"type": "integer", "minimum": 0, "maximum": max(h, w) - 1},
        "minItems": 2,
        "maxItems": 2,
    }
    assignment_props: dict[str, Any] = {
        "robot_id": {"type": "integer", "enum": ids},
        "waypoints": {
            "type": "array",
            "items": pair,
            "minItems": 0 if frontier_ids is not None else 1,
            "maxItems": int(max_waypoints),
        },
    }
    if frontier_ids is not None:
        fids = sorted({int(i) for i in frontier_ids})
        item: dict[str, Any] = {"type": "integer"}
        if fids:
            item["enum"] = fids
        assignment_props["frontier_ids"] = {
            "anyOf": [
                {"type": "array", "items": item, "maxItems": int(max_waypoints)},
                {"type": "null"},
            ]
        }
    return {
        "type": "object",
        "properties": {
            "assignments": {
                "type": "array",
                "items": {
                    "type": "object",
                    "properties": assignment_props,
                    "required": list(assignment_props),
                    "additionalProperties": False,
                },
                "minItems": 1,
                "maxItems": len(ids),
            },
            "rationale": {"anyOf": [{"type": "string"}, {"type": "null"}]},
        },
        "required": ["assignments", "rationale"],
        "additionalProperties": False,
    }


def response_format(schema: Mapping[str, Any], *, strict: bool = True) -> dict[str, Any]:
    """The OpenAI ``response_format`` for ``schema`` (nested form, which llama.cpp also needs)."""
    return {
        "type": "json_schema",
        "json_schema": {"name": SCHEMA_NAME, "strict": bool(strict), "schema": dict(schema)},
    }


def _schema_facts(schema: Mapping[str, Any]) -> tuple[list[int], int, int, bool]:
    try:
        item = schema["properties"]["assignments"]["items"]["properties"]
        ids = [int(i) for i in item["robot_id"]["enum"]]
        k = int(item["waypoints"]["maxItems"])
        hi = int(item["waypoints"]["items"]["items"]["maximum"])
    except (KeyError, TypeError) as exc:
        raise ValueError(f"not a comres answer schema (missing {exc})") from None
    return ids, k, hi, "frontier_ids" in item


def answer_instruction(schema: Mapping[str, Any], shape: tuple[int, int]) -> str:
    """The answer format in words, with a strictly valid JSON example, for every backend.

    Parameters
    ----------
    schema : dict
        From :func:`answer_schema`.
    shape : (H, W)
        Grid shape, stated in the text.
    """
    ids, k, _, with_fids = _schema_facts(schema)
    h, w = int(shape[0]), int(shape[1])
    example: dict[str, Any] = {
        "assignments": [
            {"robot_id": i, "waypoints": [[0, 0], [1, 1]]}
            | ({"frontier_ids": None} if with_fids else {})
            for i in ids[:2]
        ],
        "rationale": "one short sentence",
    }
    ex = json.dumps(example).replace("[0, 0], [1, 1]", "[row, col], ...")
    lines = [
        "Answer format:",
        "Reply with exactly one JSON object and nothing else (no markdown, no code fences).",
        f"Coordinates are (row, col) on a grid of {h} rows x {w} cols, 0-indexed, row 0 at the "
        "top, rows increase downward, columns increase to the right.",
        f"Give one entry per robot with robot_id in {ids}; each robot gets 1 to {k} waypoints "
        f"as [row, col] integer pairs with 0 <= row <= {h - 1} and 0 <= col <= {w - 1}, "
        "in the order the robot should visit them.",
    ]
    if with_fids:
        lines.append(
            "Instead of (or after) coordinates you may list frontier ids in "
            '"frontier_ids" (null when unused); the robot visits those frontiers after its '
            "waypoints."
        )
    lines += [
        'Keep "rationale" to one short sentence (or null).',
        f"Example shape: {ex}",
    ]
    return "\n".join(lines)


def format_answer(
    waypoints: Mapping[int, Sequence[Position]],
    *,
    rationale: str | None = None,
    frontier_ids: Mapping[int, Sequence[int]] | None = None,
) -> str:
    """Serialise a plan as an answer conforming to :func:`answer_schema` (for offline backends).

    Parameters
    ----------
    waypoints : mapping robot id -> sequence of (row, col)
    rationale : str or None
    frontier_ids : mapping robot id -> sequence of frontier ids, or None
        When given, every assignment carries a ``frontier_ids`` value (null for robots absent
        from the mapping); use it when the schema was built with ``frontier_ids``.
    """
    out = []
    for rid in sorted(waypoints):
        entry: dict[str, Any] = {
            "robot_id": int(rid),
            "waypoints": [[int(r), int(c)] for r, c in waypoints[rid]],
        }
        if frontier_ids is not None:
            f = frontier_ids.get(rid)
            entry["frontier_ids"] = None if f is None else [int(x) for x in f]
        out.append(entry)
    return json.dumps({"assignments": out, "rationale": rationale}, separators=(",", ":"))
