"""Answer schema and tolerant parsing: what real models send."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from comres.reasoning.parsing import AnswerFormatError, extract_json_object, parse_answer
from comres.reasoning.schema import (
    answer_instruction,
    answer_schema,
    format_answer,
    response_format,
)


def _walk(node, path=""):
    """Yield (path, object schema) for every object node."""
    if isinstance(node, dict):
        if node.get("type") == "object":
            yield path, node
        for k, v in node.items():
            yield from _walk(v, f"{path}/{k}")
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _walk(v, f"{path}/{i}")


@pytest.mark.parametrize("fids", [None, [0, 3, 4]])
def test_schema_is_strict_mode_compatible(fids):
    s = answer_schema([0, 1, 2], (20, 30), max_waypoints=5, frontier_ids=fids)
    objects = list(_walk(s))
    assert objects
    for path, obj in objects:
        assert obj["additionalProperties"] is False, path
        assert sorted(obj["required"]) == sorted(obj["properties"]), path
    a = s["properties"]["assignments"]
    assert a["required"] == ["0", "1", "2"]
    wp = a["properties"]["1"]
    assert wp["maxItems"] == 5
    assert wp["minItems"] == (1 if fids is None else 0)
    assert wp["items"]["minItems"] == wp["items"]["maxItems"] == 2
    assert wp["items"]["items"] == {"type": "integer", "minimum": 0, "maximum": 29}
    if fids is not None:
        f = s["properties"]["frontier_ids"]["properties"]["0"]["anyOf"]
        assert f[0]["items"]["enum"] == [0, 3, 4]
        assert f[1] == {"type": "null"}
    for banned in ("allOf", "not", "if", "then", "patternProperties"):
        assert banned not in json.dumps(s)


def test_response_format_nested_form():
    s = answer_schema([0], (5, 5))
    rf = response_format(s)
    assert rf["type"] == "json_schema"
    assert rf["json_schema"]["strict"] is True
    assert rf["json_schema"]["schema"] == s
    assert rf["json_schema"]["name"] == "comres_plan"


def test_schema_rejects_bad_input():
    with pytest.raises(ValueError, match="robot id"):
        answer_schema([], (5, 5))
    with pytest.raises(ValueError, match="shape"):
        answer_schema([0], (0, 5))
    with pytest.raises(ValueError, match="max_waypoints"):
        answer_schema([0], (5, 5), max_waypoints=0)


def test_instruction_states_limits():
    text = answer_instruction(answer_schema([0, 1], (20, 30), max_waypoints=6))
    assert "1 to 6 waypoints" in text and "(0, 1)" in text
    text = answer_instruction(answer_schema([0, 1], (20, 30), frontier_ids=[2]))
    assert "frontier_ids" in text
    example = text[text.index("Example: ") + 9 :]
    assert json.loads(example)["frontier_ids"]["1"] is None


PLAN = '{"assignments": {"0": [[3, 4], [5, 6]], "1": [[7, 8]]}}'


@pytest.mark.parametrize(
    "text",
    [
        PLAN,
        f"```json\n{PLAN}\n```",
        f"```\n{PLAN}\n```",
        f"Here is the plan:\n{PLAN}\nI spread the robots over the map {{as asked}}.",
        f"Sure {{not json}} then {PLAN} done",
        '{"assignments": [{"robot_id": 0, "waypoints": [[3, 4], [5, 6]]},'
        ' {"robot_id": 1, "waypoints": [{"row": 7, "col": 8}]}], "rationale": "ok"}',
    ],
)
def test_parse_accepts_what_models_send(text):
    p = parse_answer(text)
    assert p.waypoints == {0: [(3, 4), (5, 6)], 1: [(7, 8)]}
    assert p.dropped == 0 and p.coerced == 0 and p.repaired_syntax == 0


def test_parse_counts_coercions_renames_and_trailing_commas():
    text = '{"assignments": {"robot_0": [["3", 4.0], [5, 6],], "R1": ["(7, 8)"]},}'
    p = parse_answer(text)
    assert p.waypoints == {0: [(3, 4), (5, 6)], 1: [(7, 8)]}
    assert p.coerced == 4  # "3", 4.0, "7", "8"
    assert p.renamed_ids == 2
    assert p.repaired_syntax == 1


def test_parse_drops_only_the_bad_parts():
    text = json.dumps(
        {
            "assignments": {
                "0": [[1, 2], [1.5, 2], "north", [1, 2, 3], {"x": 1, "y": 2}, [None, 3]],
                "robot zero": [[1, 1]],
                "1": [[4, 4]],
            }
        }
    )
    p = parse_answer(text)
    assert p.waypoints == {0: [(1, 2)], 1: [(4, 4)]}
    assert p.dropped == 6  # five bad waypoints and the unreadable robot key
    assert any("robot zero" in n for n in p.notes)


def test_parse_first_entry_wins_for_a_repeated_robot():
    text = '{"assignments": [{"robot_id": 0, "waypoints": [[1, 1]]},' + (
        ' {"robot_id": "0", "waypoints": [[2, 2], [3, 3]]}]}'
    )
    p = parse_answer(text)
    assert p.waypoints == {0: [(1, 1)]}
    assert p.dropped == 2


def test_parse_frontier_ids():
    p = parse_answer('{"assignments": {"0": [], "1": [[2, 2]]}, "frontier_ids": {"0": [3, "4"]}}')
    assert p.waypoints == {0: [], 1: [(2, 2)]}
    assert p.frontier_ids[0] == [3, 4]
    assert p.coerced == 1


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("", "empty"),
        ("   \n", "empty"),
        ("I cannot help with that.", "no JSON object"),
        ('{"assignments": {"0": [[1, 2], [3', "no valid JSON"),  # truncated
        ('{"plan": [[1, 2]]}', 'no "assignments"'),
        ('{"assignments": 5}', "must be an object"),
        ('{"assignments": {"0": "north", "1": []}}', "schema violation|no readable"),
        ('{"assignments": {"0": [["a", "b"]]}}', "no readable waypoint"),
        ('{"assignments": {}}', "no readable waypoint"),
    ],
)
def test_parse_rejects_unusable_answers(text, match):
    with pytest.raises(AnswerFormatError, match=match):
        parse_answer(text)


def test_parse_huge_numbers_are_answer_errors_not_crashes():
    # int() refuses > 4300 digits with a plain ValueError, which used to escape the parser
    huge = "9" * 5000
    with pytest.raises(AnswerFormatError, match="no valid JSON"):
        parse_answer('{"assignments": {"0": [[' + huge + ', 25]], "1": [[15, 15]]}}')
    p = parse_answer('{"assignments": {"robot_' + huge + '": [[1, 2]], "1": [[4, 4]]}}')
    assert p.waypoints == {1: [(4, 4)]} and p.dropped == 1


@pytest.mark.parametrize("bad", ['"none"', "7", "true", '{"waypoints": "north"}'])
def test_parse_a_non_list_entry_drops_only_that_robot(bad):
    p = parse_answer('{"assignments": {"0": [[5, 25]], "1": ' + bad + "}}")
    assert p.waypoints == {0: [(5, 25)]}
    assert p.dropped == 1
    assert any(n.startswith("robot 1:") and "dropped" in n for n in p.notes)


def test_parse_the_key_wins_over_an_inner_robot_id():
    text = '{"assignments": {"0": {"robot_id": 1, "waypoints": [[5, 25]]}, "1": [[15, 15]]}}'
    p = parse_answer(text)
    assert p.waypoints == {0: [(5, 25)], 1: [(15, 15)]}
    assert any("robot_id 1" in n and "key 0" in n for n in p.notes)


@pytest.mark.parametrize("text", ['{"plan": [[1, 2]]}', '{"assignments": 5}'])
def test_reask_feedback_quotes_the_keyed_shape(text):
    with pytest.raises(AnswerFormatError) as ei:
        parse_answer(text)
    msg = str(ei.value)
    assert '{"assignments": {"0": [[row, col], ...], "1": [[row, col], ...]}}' in msg
    assert "rationale" not in msg and "robot_id" not in msg  # the strict schema forbids both


def test_extract_prefers_the_answer_object_over_nested_ones():
    obj, repairs = extract_json_object('x {"assignments": {"0": [{"row": 1, "col": 2},]}} y')
    assert "assignments" in obj and repairs == 1


waypoint_lists = st.lists(
    st.tuples(st.integers(0, 199), st.integers(0, 199)), min_size=1, max_size=8
)


@settings(max_examples=60, deadline=None)
@given(st.dictionaries(st.integers(0, 9), waypoint_lists, min_size=1, max_size=6))
def test_format_parse_round_trip(plan):
    p = parse_answer(format_answer(plan))
    assert p.waypoints == {k: list(v) for k, v in plan.items()}
    assert p.dropped == p.coerced == p.renamed_ids == 0
