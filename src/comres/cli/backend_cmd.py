"""``comres check-backend``: what a model server really does with an image + schema request.

One tiny request: a solid red 32 x 32 PNG, a strict JSON schema ``{"colour": enum of
red/green/blue, "code": enum [7321]}``, and a prompt that asks for one sentence of prose and
*no* JSON. The code 7321 appears only in the schema, so an answer that is valid JSON with
``code == 7321`` shows that the server constrained decoding to the schema; an answer naming red
shows that the model saw the image. The report compares that with the capability table
(:data:`comres.reasoning.openai_backend.SERVER_PROFILES`).
"""

from __future__ import annotations

import argparse
import io
import json
import re
from typing import Any

__all__ = ["PROBE_CODE", "probe_backend", "register"]

#: The value only the schema knows.
PROBE_CODE = 7321
_PROBE_PROMPT = (
    "What is the main colour of this image? Answer in one short English sentence of plain "
    "prose. Do not use JSON, code blocks or lists."
)


def _probe_png() -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.new("RGB", (32, 32), (255, 0, 0)).save(buf, format="PNG")
    return buf.getvalue()


def _probe_schema() -> dict[str, Any]:
    return {
        "type": "object",
        "properties": {
            "colour": {"type": "string", "enum": ["red", "green", "blue"]},
            "code": {"type": "integer", "enum": [PROBE_CODE]},
        },
        "required": ["colour", "code"],
        "additionalProperties": False,
    }


def probe_backend(backend: Any, *, max_tokens: int = 64) -> dict[str, Any]:
    """Send the probe through ``backend`` (an :class:`OpenAIBackend`) and judge the answer.

    Returns
    -------
    dict
        ``ok``, ``error``, ``schema_enforced`` (bool or None when the request failed),
        ``images`` ("yes", "no" or "unclear"), the claimed capabilities, ``finish_reason``,
        tokens, latency, the requested and reported model, downgrades and the raw answer.
    """
    from comres.reasoning.backend import BackendError

    report: dict[str, Any] = {
        "backend": backend.describe(),
        "claimed": {
            "schema_enforcement": bool(backend.capabilities.schema_enforcement),
            "images": bool(backend.capabilities.images),
        },
        "ok": False,
        "error": None,
        "schema_enforced": None,
        "images": "unclear",
    }
    messages = backend.chat_messages(_PROBE_PROMPT, _probe_png(), None, None)
    try:
        resp = backend.send(messages, _probe_schema(), max_tokens, 0.0)
    except BackendError as exc:
        report["error"] = f"{type(exc).__name__}: {exc}"
        report["backend"] = backend.describe()
        return report
    text = resp.text or ""
    report.update(
        ok=True,
        finish_reason=resp.finish_reason,
        tokens_in=resp.tokens_in,
        tokens_out=resp.tokens_out,
        latency_seconds=round(resp.latency_seconds, 3),
        model_reported=resp.model,
        answer=text[:300],
        backend=backend.describe(),
    )
    try:
        obj = json.loads(text)
    except json.JSONDecodeError:
        obj = None
    enforced = (
        isinstance(obj, dict)
        and set(obj) == {"colour", "code"}
        and obj.get("code") == PROBE_CODE
        and obj.get("colour") in ("red", "green", "blue")
    )
    report["schema_enforced"] = bool(enforced)
    colour = obj.get("colour") if isinstance(obj, dict) else None
    report["images"] = _images_seen(colour, text)
    return report


_OTHER_COLOURS = frozenset({"green", "blue", "black", "white", "yellow", "grey", "gray"})
_NEGATIONS = frozenset({"no", "not", "cannot", "unable", "without", "never", "neither", "nor"})


def _images_seen(colour: Any, text: str) -> str:
    """Whether the answer named the probe's red: ``"yes"``, ``"no"`` or ``"unclear"``.

    The schema's ``colour`` decides when present; prose is judged by whole words (``red`` in
    "rendered" does not count), and a negation ("not red", "I can't see") makes it unclear.
    """
    if colour == "red":
        return "yes"
    if colour in ("green", "blue"):
        return "no"
    words = set(re.findall(r"[a-z]+(?:'[a-z]+)?", text.lower().replace("\u2019", "'")))
    if words & _NEGATIONS or any(w.endswith("n't") for w in words):
        return "unclear"
    red, other = "red" in words, bool(words & _OTHER_COLOURS)
    if red and not other:
        return "yes"
    if other and not red:
        return "no"
    return "unclear"


def _yn(v: Any) -> str:
    return "unknown" if v is None else ("yes" if v else "no")


def _print_report(r: dict[str, Any]) -> None:
    b = r["backend"]
    where = b.get("base_url") or "https://api.openai.com/v1 (default)"
    print(f"backend: {b.get('backend')} | server kind: {b.get('server')} | model: {b.get('model')}")
    print(f"base URL: {where}")
    if not r["ok"]:
        print(f"request: FAILED: {r['error']}")
        return
    print(
        f"request: accepted; finish reason {r['finish_reason']}; tokens in/out "
        f"{r['tokens_in']}/{r['tokens_out']}; {r['latency_seconds']:.2f} s; "
        f"model reported {r['model_reported'] or '?'}"
    )
    print(f"response_format sent: {b.get('response_format')}; token field: {b.get('token_field')}")
    for d in b.get("downgrades", []):
        print(f"downgraded: {d}")
    print(
        f"schema enforcement: claimed {_yn(r['claimed']['schema_enforcement'])}, "
        f"observed {_yn(r['schema_enforced'])}"
    )
    print(f"images: claimed {_yn(r['claimed']['images'])}, observed {r['images']}")
    print(f"answer: {r['answer']!r}")
    if r["claimed"]["schema_enforcement"] and not r["schema_enforced"]:
        print(
            "warning: the server did not enforce the schema; comres still validates every "
            "answer, but expect more re-asks"
        )


def check_backend(args: argparse.Namespace) -> int:
    """Run the probe; exit 0 when the request went through, 1 when it failed."""
    from comres.reasoning.openai_backend import OpenAIBackend

    opts: dict[str, Any] = {
        "model": args.model,
        "base_url": args.base_url,
        "api_key_env": args.api_key_env,
        "image_detail": args.detail,
        "timeout": args.timeout,
        "response_format": args.response_format,
    }
    if args.server:
        opts["server"] = args.server
    backend = OpenAIBackend(**opts)
    try:
        report = probe_backend(backend)
    finally:
        backend.close()
    if args.json:
        print(json.dumps(report, sort_keys=True))
    else:
        _print_report(report)
    return 0 if report["ok"] else 1


def register(sub: Any) -> None:
    """Add the ``check-backend`` sub-command."""
    from comres.reasoning.openai_backend import SERVER_PROFILES

    p = sub.add_parser(
        "check-backend",
        help="send one tiny image + schema request and report what the server enforces",
        description="Probe an OpenAI-compatible server (OpenAI, vLLM, Ollama, llama.cpp, LM "
        "Studio) with one tiny image + strict-schema request and compare what it really does "
        "with the capability table. The API key is read from the environment, never printed.",
    )
    p.add_argument("--model", default="gpt-4o")
    p.add_argument("--base-url", default=None, help="server URL ending in /v1")
    p.add_argument(
        "--api-key-env", default="OPENAI_API_KEY", help="environment variable holding the key"
    )
    p.add_argument("--server", choices=sorted(SERVER_PROFILES), default=None)
    p.add_argument(
        "--response-format",
        choices=("auto", "json_schema", "json_object", "none"),
        default="auto",
    )
    p.add_argument("--detail", choices=("high", "low", "auto"), default="low")
    p.add_argument("--timeout", type=float, default=60.0, help="seconds")
    p.add_argument("--json", action="store_true", help="print the report as one JSON object")
    p.set_defaults(func=check_backend)
