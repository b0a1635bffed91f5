"""The JSON answer the central planner asks for, built per call.

Shape (the reference's, which the prompt text of :mod:`comres.perception.prompt_text` shows;
strict-mode compatible: the robot ids are enumerated as required property names,
``additionalProperties: false``)::

    {"assignments": {"0": [[12, 30], [14, 41]], "1": [[40, 8]]}}

A waypoint is an integer ``[row, col]`` pair (0-indexed, row 0 at the top); each robot gets 1
to ``K`` waypoints in visiting order. With ``frontier_ids`` (an ablation, off by default: the
paper has the model emit coordinates) the answer also carries
``"frontier_ids": {"0": [3, 5] | null, ...}`` drawn from the enumerated cluster ids; the planner
visits the listed clusters' representatives after the coordinate waypoints, and a robot's
coordinate list may then be empty.

The schema is sent as a strict ``json_schema`` response format where the backend enforces it,
and the prompt describes the same shape in words for every backend (:func:`answer_instruction`
adds the limits the prompt text does not state).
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
        The team's robot ids (enumerated as the required keys of ``assignments``).
    shape : (H, W)
        Grid shape; coordinates are bounded by ``0 .. max(H, W) - 1`` in the schema (a pair's
        items share one item schema) and checked per axis by the validator.
    max_waypoints : int
        K, the most waypoints one robot may get.
    frontier_ids : sequence of int or None
        When given, the answer gets a ``frontier_ids`` object (per robot a nullable list drawn
        from this enum) and a robot's waypoint list may be empty.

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
        "items": {"type": "integer", "minimum": 0, "maximum": max(h, w) - 1},
        "minItems": 2,
        "maxItems": 2,
    }
    keys = [str(i) for i in ids]
    waypoints = {
        "type": "array",
        "items": pair,
        "minItems": 0 if frontier_ids is not None else 1,
        "maxItems": int(max_waypoints),
    }
    props: dict[str, Any] = {
        "assignments": {
            "type": "object",
            "properties": {k: waypoints for k in keys},
            "required": keys,
            "additionalProperties": False,
        }
    }
    if frontier_ids is not None:
        fids = sorted({int(i) for i in frontier_ids})
        item: dict[str, Any] = {"type": "integer"}
        if fids:
            item["enum"] = fids
        nullable = {
            "anyOf": [
                {"type": "array", "items": item, "maxItems": int(max_waypoints)},
                {"type": "null"},
            ]
        }
        props["frontier_ids"] = {
            "type": "object",
            "properties": {k: nullable for k in keys},
            "required": keys,
            "additionalProperties": False,
        }
    return {
        "type": "object",
        "properties": props,
        "required": list(props),
        "additionalProperties": False,
    }


def response_format(schema: Mapping[str, Any], *, strict: bool = True) -> dict[str, Any]:
    """The OpenAI ``response_format`` for ``schema`` (nested form, which llama.cpp also needs)."""
    return {
        "type": "json_schema",
        "json_schema": {"name": SCHEMA_NAME, "strict": bool(strict), "schema": dict(schema)},
    }


def _schema_facts(schema: Mapping[str, Any]) -> tuple[list[int], int, bool]:
    try:
        a = schema["properties"]["assignments"]
        ids = [int(k) for k in a["required"]]
        k = int(next(iter(a["properties"].values()))["maxItems"])
    except (KeyError, TypeError, ValueError, StopIteration) as exc:
        raise ValueError(f"not a comres answer schema ({exc!r})") from None
    return ids, k, "frontier_ids" in schema["properties"]


def answer_instruction(schema: Mapping[str, Any]) -> str:
    """The limits of ``schema`` in words, appended to the prompt's own format instruction.

    Parameters
    ----------
    schema : dict
        From :func:`answer_schema`.
    """
    ids, k, with_fids = _schema_facts(schema)
    lines = [
        f"Give every robot ({', '.join(map(str, ids))}) 1 to {k} waypoints, in visiting order."
    ]
    if with_fids:
        example = json.dumps(
            {"frontier_ids": {str(i): ([0] if n == 0 else None) for n, i in enumerate(ids[:2])}}
        )
        lines.append(
            'You may also add a key "frontier_ids" mapping each robot id to a list of frontier '
            "ids (or null); the robot visits those frontiers after its waypoints, so its "
            f"waypoint list may then be empty. Example: {example}"
        )
    return "\n".join(lines)


def format_answer(
    waypoints: Mapping[int, Sequence[Position]],
    *,
    frontier_ids: Mapping[int, Sequence[int]] | None = None,
) -> str:
    """Serialise a plan as an answer conforming to :func:`answer_schema` (for offline backends).

    Parameters
    ----------
    waypoints : mapping robot id -> sequence of (row, col)
    frontier_ids : mapping robot id -> sequence of frontier ids, or None
        When given, the answer carries ``frontier_ids`` for every robot of ``waypoints`` (null
        for robots absent from the mapping); use it when the schema was built with
        ``frontier_ids``.
    """
    out: dict[str, Any] = {
        "assignments": {
            str(int(rid)): [[int(r), int(c)] for r, c in waypoints[rid]]
            for rid in sorted(waypoints)
        }
    }
    if frontier_ids is not None:
        out["frontier_ids"] = {
            str(int(rid)): (
                None if frontier_ids.get(rid) is None else [int(x) for x in frontier_ids[rid]]
            )
            for rid in sorted(waypoints)
        }
    return json.dumps(out, separators=(",", ":"))
