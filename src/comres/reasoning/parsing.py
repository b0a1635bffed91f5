"""Tolerant parsing of a model's answer into raw per-robot waypoint lists.

What real models send, and what this accepts:

* the bare JSON object; the object inside a fenced code block (```json ... ```); the object with
  prose before and after it (decoded with :meth:`json.JSONDecoder.raw_decode` from each ``{``,
  not first-``{``-to-last-``}`` slicing); trailing commas (removed, counted);
* ``assignments`` as a list of ``{"robot_id": .., "waypoints": [..]}`` (the schema's shape) or as
  an object keyed by robot (the reference's shape, ``{"0": [[r, c], ...]}``);
* robot keys ``0``, ``"0"``, ``"robot_0"``, ``"Robot 0"``, ``"R0"`` (normalised, counted); in
  the keyed shape the key names the robot (an inner ``robot_id`` naming another is ignored,
  with a note);
* a top-level ``"frontier_ids": {"0": [3], ...}`` object (the schema's frontier-id mode);
* a waypoint as ``[r, c]``, ``{"row": r, "col": c}`` (or ``"column"``; ``x``/``y`` keys are not
  accepted, the convention is row/col only) or the string ``"(r, c)"``; numbers as ints,
  integral floats or numeric strings (coerced, counted).

A malformed waypoint or robot entry (say ``"1": "none"``) is dropped and counted; only that
entry is lost. The whole
answer is rejected (:class:`AnswerFormatError`, whose message is fed back to the model on a
re-ask) when there is no JSON object, when the object has no usable ``assignments``, or when not
a single waypoint or frontier id could be read. Grid checks are not done here: see
:mod:`comres.reasoning.validate`.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass, field
from typing import Any

from pydantic import BaseModel, ConfigDict, ValidationError, field_validator

__all__ = ["AnswerFormatError", "ParsedAnswer", "extract_json_object", "parse_answer"]


class AnswerFormatError(ValueError):
    """The answer cannot be read as a plan; the message says why (shown to the model)."""


@dataclass
class ParsedAnswer:
    """A syntactically read answer, before any grid check.

    Attributes
    ----------
    waypoints : dict int -> list of (row, col)
        Per robot id, in the order given (ids not yet checked against the team).
    frontier_ids : dict int -> list of int
        Per robot id, frontier cluster ids (empty when unused).
    rationale : str or None
    coerced : int
        Numbers given as strings or integral floats.
    renamed_ids : int
        Robot keys normalised from a lenient form ("robot_0", "R0", ...).
    dropped : int
        Waypoints or robot entries that could not be read.
    repaired_syntax : int
        Syntax repairs (trailing commas).
    notes : list of str
    """

    waypoints: dict[int, list[tuple[int, int]]] = field(default_factory=dict)
    frontier_ids: dict[int, list[int]] = field(default_factory=dict)
    rationale: str | None = None
    coerced: int = 0
    renamed_ids: int = 0
    dropped: int = 0
    repaired_syntax: int = 0
    notes: list[str] = field(default_factory=list)


_FENCE = re.compile(r"```[A-Za-z0-9_-]*\s*\n?(.*?)```", re.DOTALL)
_TRAILING_COMMA = re.compile(r",(\s*[}\]])")
_ROBOT_KEY = re.compile(r"^\s*(?:robot|r)?[\s_#:-]*(\d+)\s*$", re.IGNORECASE)
_PAIR_STRING = re.compile(r"^\s*[\(\[]?\s*(-?\d+(?:\.0*)?)\s*,\s*(-?\d+(?:\.0*)?)\s*[\)\]]?\s*$")


def _decode_objects(text: str) -> list[dict[str, Any]]:
    """Every top-level JSON object decodable from a ``{`` in ``text``, in order.

    A ``{`` inside an object already decoded is skipped, so nested objects are not returned.
    """
    dec = json.JSONDecoder()
    found: list[dict[str, Any]] = []
    pos = text.find("{")
    while pos != -1:
        try:
            obj, end = dec.raw_decode(text, pos)
        except ValueError:  # JSONDecodeError, or int() refusing a number of > 4300 digits
            pos = text.find("{", pos + 1)
            continue
        if isinstance(obj, dict):
            found.append(obj)
        pos = text.find("{", end)
    return found


def _looks_like_answer(obj: dict[str, Any]) -> bool:
    return "assignments" in obj or any(_robot_id(k) is not None for k in obj)


def extract_json_object(text: str) -> tuple[dict[str, Any], int]:
    """The JSON object of the answer in ``text``, and the number of syntax repairs made.

    Fenced blocks are tried first, then the whole text; in each, top-level objects are decoded
    from every ``{`` in order (:meth:`json.JSONDecoder.raw_decode`). The first object that looks
    like an answer (has ``assignments`` or robot keys) wins; failing that the text is retried
    with trailing commas removed (one repair); failing that the first object found is returned
    (its fields are then reported as missing).

    Raises
    ------
    AnswerFormatError
        When no JSON object can be decoded.
    """
    if not text or not text.strip():
        raise AnswerFormatError("the answer was empty; reply with one JSON object")
    candidates = [m.group(1) for m in _FENCE.finditer(text)] + [text]
    first: dict[str, Any] | None = None
    for repaired in (False, True):
        for cand in candidates:
            src = _TRAILING_COMMA.sub(r"\1", cand) if repaired else cand
            if repaired and src == cand:
                continue
            for obj in _decode_objects(src):
                if _looks_like_answer(obj):
                    return obj, int(repaired)
                if first is None:
                    first = obj
    if first is not None:
        return first, 0
    if "{" not in text:
        raise AnswerFormatError("no JSON object found in the answer; reply with one JSON object")
    raise AnswerFormatError(
        "the answer contains no valid JSON object (unbalanced braces or invalid syntax); "
        "reply with one complete JSON object"
    )


def _as_int(v: Any) -> tuple[int, bool] | None:
    """``(value, coerced)`` for an int-like value, else None."""
    if isinstance(v, bool):
        return None
    if isinstance(v, int):
        return v, False
    if isinstance(v, float):
        if math.isfinite(v) and v == int(v):
            return int(v), True
        return None
    if isinstance(v, str):
        s = v.strip()
        try:
            f = float(s)
        except ValueError:
            return None
        if math.isfinite(f) and f == int(f):
            return int(f), True
    return None


def _robot_id(key: Any) -> tuple[int, bool] | None:
    """``(id, renamed)`` for a robot key, else None."""
    got = _as_int(key)
    if got is not None:
        return got[0], False
    if isinstance(key, str):
        m = _ROBOT_KEY.match(key)
        if m:
            try:
                return int(m.group(1)), True
            except ValueError:  # more digits than int() converts
                return None
    return None


class _Assignment(BaseModel):
    """One robot's entry after shape normalisation (items still raw)."""

    model_config = ConfigDict(extra="ignore")

    robot_id: Any
    waypoints: list[Any] = []
    frontier_ids: list[Any] | None = None

    @field_validator("waypoints", mode="before")
    @classmethod
    def _none_is_empty(cls, v: Any) -> Any:
        return [] if v is None else v


#: The answer's shape as the schema and the prompt's example give it (quoted on a re-ask).
KEYED_SHAPE = '{"assignments": {"0": [[row, col], ...], "1": [[row, col], ...]}}'


def _rationale_text(v: Any) -> str | None:
    return v if v is None or isinstance(v, str) else json.dumps(v)


def _normalise_assignments(obj: dict[str, Any], notes: list[str]) -> Any:
    """Bring the keyed (reference) shape into the list shape.

    An entry that is an object under a robot key keeps the key as its robot id: an inner
    ``robot_id`` that names another robot is ignored, with a note.
    """
    a = obj.get("assignments")
    if a is None:
        # Some models drop the wrapper and key robots at the top level.
        keyed = {k: v for k, v in obj.items() if _robot_id(k) is not None}
        if keyed:
            a = keyed
    if isinstance(a, dict):
        out = []
        for k, v in a.items():
            if isinstance(v, dict):
                inner = v.get("robot_id")
                if inner is not None and _robot_id(inner) != _robot_id(k):
                    notes.append(
                        f"robot {str(k)[:20]}: ignored the inner robot_id {str(inner)[:20]}; "
                        f"the key {str(k)[:20]} names the robot"
                    )
                out.append({**v, "robot_id": k})
            else:
                out.append({"robot_id": k, "waypoints": v})
        return out
    return a


def _read_waypoint(item: Any) -> tuple[tuple[int, int] | None, int]:
    """``((row, col) or None, n_coerced)``."""
    if isinstance(item, dict):
        keys = {str(k).lower(): v for k, v in item.items()}
        if "row" in keys and "col" in keys:
            item = [keys["row"], keys["col"]]
        elif "row" in keys and "column" in keys:
            item = [keys["row"], keys["column"]]
        else:
            return None, 0
    elif isinstance(item, str):
        m = _PAIR_STRING.match(item)
        if not m:
            return None, 0
        item = [m.group(1), m.group(2)]
    if not isinstance(item, list | tuple) or len(item) != 2:
        return None, 0
    r, c = _as_int(item[0]), _as_int(item[1])
    if r is None or c is None:
        return None, 0
    return (r[0], c[0]), int(r[1]) + int(c[1])


def parse_answer(text: str) -> ParsedAnswer:
    """Read an answer into per-robot raw waypoints.

    Parameters
    ----------
    text : str
        The model's raw answer.

    Returns
    -------
    ParsedAnswer

    Raises
    ------
    AnswerFormatError
        No JSON object, no usable ``assignments``, or nothing readable at all.
    """
    obj, repairs = extract_json_object(text)
    out = ParsedAnswer(repaired_syntax=repairs)
    if repairs:
        out.notes.append("removed trailing commas")
    shaped = _normalise_assignments(obj, out.notes)
    if shaped is None:
        raise AnswerFormatError(
            f'the JSON object has no "assignments" field; expected {KEYED_SHAPE}: one key per '
            "robot id, each waypoint an integer [row, col] pair"
        )
    if not isinstance(shaped, list):
        raise AnswerFormatError(
            f'"assignments" must be an object mapping each robot id to its waypoints: {KEYED_SHAPE}'
        )
    # Each entry is checked on its own: a bad one loses only that robot.
    entries: list[_Assignment] = []
    for e in shaped:
        if not isinstance(e, dict):
            out.dropped += 1
            out.notes.append(f"dropped an assignment that is not an object: {str(e)[:40]}")
            continue
        try:
            entries.append(_Assignment.model_validate(e))
        except ValidationError as exc:
            first = exc.errors()[0]
            loc = ".".join(str(p) for p in first["loc"])
            out.dropped += 1
            out.notes.append(
                f"robot {str(e.get('robot_id'))[:20]}: dropped the entry ({loc}: {first['msg']}; "
                f"got {str(e.get(loc, ''))[:30]!r})"
            )
    out.rationale = _rationale_text(obj.get("rationale"))
    readable = 0
    for entry in entries:
        rid = _robot_id(entry.robot_id)
        if rid is None:
            out.dropped += 1
            out.notes.append(f"dropped robot entry with unreadable id {str(entry.robot_id)[:20]!r}")
            continue
        robot, renamed = rid
        out.renamed_ids += int(renamed)
        if robot in out.waypoints:
            out.dropped += len(entry.waypoints)
            out.notes.append(f"robot {robot} listed twice; kept the first entry")
            continue
        wps: list[tuple[int, int]] = []
        for item in entry.waypoints:
            wp, n_coerced = _read_waypoint(item)
            if wp is None:
                out.dropped += 1
                out.notes.append(f"robot {robot}: unreadable waypoint {str(item)[:30]!r}")
                continue
            out.coerced += n_coerced
            wps.append(wp)
        fids: list[int] = []
        for f in entry.frontier_ids or []:
            got = _as_int(f)
            if got is None:
                out.dropped += 1
                out.notes.append(f"robot {robot}: unreadable frontier id {str(f)[:20]!r}")
                continue
            out.coerced += int(got[1])
            fids.append(got[0])
        out.waypoints[robot] = wps
        out.frontier_ids[robot] = fids
        readable += len(wps) + len(fids)
    top_fids = obj.get("frontier_ids")
    if isinstance(top_fids, dict):
        for key, vals in top_fids.items():
            rid = _robot_id(key)
            if rid is None or vals is None:
                continue
            robot = rid[0]
            fids = out.frontier_ids.setdefault(robot, [])
            out.waypoints.setdefault(robot, [])
            for f in vals if isinstance(vals, list) else [vals]:
                got = _as_int(f)
                if got is None:
                    out.dropped += 1
                    out.notes.append(f"robot {robot}: unreadable frontier id {str(f)[:20]!r}")
                    continue
                out.coerced += int(got[1])
                fids.append(got[0])
                readable += 1
    if readable == 0:
        raise AnswerFormatError(
            "the answer contains no readable waypoint; give each robot a list of [row, col] "
            "integer pairs"
        )
    return out
