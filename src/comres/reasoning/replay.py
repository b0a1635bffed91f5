"""Record and replay at the backend seam: JSON-lines cassettes keyed by the canonical request.

:class:`RecordingBackend` wraps any backend and appends every exchange (the answer, or the
error class and message) to a cassette; :class:`ReplayBackend` (registered as ``replay``)
answers from a cassette with no network, so an episode re-runs identically, failures included.

Cassette lines (UTF-8 JSON, one object per line)::

    {"type": "header", "format": "comres-cassette", "version": 1, "backend": {...}}
    {"type": "image", "sha256": "...", "png_base64": "..."}          # once per distinct image
    {"type": "exchange", "key": "...", "image_sha256": "..." | null, "request": {...},
     "response": {...}}                                               # or "error": {...}

The request key is the SHA-256 of a canonical JSON of the prompt text, the schema, the sampling
parameters, the attempt number, the re-ask feedback and previous answer, and a digest of the
*render inputs* (fused map, robot poses, view switches, prior weights, image size) rather than
the PNG bytes, so a font or library change does not break replay; the PNG's own hash is stored
beside it for audit. Backend name and model are in the header, not in the key. A key recorded
several times is replayed in recording order. Nothing credential-like is ever written: backends
describe themselves without keys and every message passes through
:func:`comres.reasoning.redact.scrub` (answers too: the planner gets the answer as stored, so a
replay sees what the recorded run saw). Lines are written with ASCII escapes.
"""

from __future__ import annotations

import base64
import hashlib
import json
import struct
from collections import defaultdict, deque
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from comres.reasoning.backend import (
    Backend,
    BackendCapabilities,
    BackendConfigError,
    BackendError,
    FatalBackendError,
    ModelRequest,
    ModelResponse,
    TransientBackendError,
    error_type,
    register_backend,
)
from comres.reasoning.redact import redact, scrub

__all__ = ["CASSETTE_VERSION", "RecordingBackend", "ReplayBackend", "png_size", "request_key"]

CASSETTE_VERSION = 1
_FORMAT = "comres-cassette"


def png_size(png: bytes) -> tuple[int, int] | None:
    """``(width, height)`` from a PNG's IHDR chunk, or None when ``png`` is not a PNG."""
    if len(png) >= 24 and png[:8] == b"\x89PNG\r\n\x1a\n" and png[12:16] == b"IHDR":
        w, h = struct.unpack(">II", png[16:24])
        return int(w), int(h)
    return None


def _digest(arr: np.ndarray) -> str:
    a = np.ascontiguousarray(arr)
    h = hashlib.sha256(f"{a.dtype.str}{a.shape}".encode())
    h.update(a.tobytes())
    return h.hexdigest()


def _canonical_request(req: ModelRequest) -> dict[str, Any]:
    inp = req.inp
    sw = req.switches
    render: dict[str, Any] = {
        "map": _digest(inp.global_map),
        "robots": [[r.id, list(r.position), round(float(r.heading), 6)] for r in inp.robots],
        "switches": [bool(sw.vision), bool(sw.skeleton), bool(sw.prior), bool(sw.frontiers)],
        "prior_weights": None if req.prior_weights is None else _digest(req.prior_weights),
        "image": None if req.image_png is None else png_size(req.image_png) or "unknown",
    }
    return {
        "text": req.text,
        "schema": req.schema,
        "max_tokens": int(req.max_tokens),
        "temperature": float(req.temperature),
        "attempt": int(req.attempt),
        "feedback": req.feedback,
        "previous_answer": req.previous_answer,
        "render": render,
    }


def request_key(req: ModelRequest) -> str:
    """SHA-256 hex digest of the canonical form of ``req`` (see the module docstring)."""
    canon = json.dumps(_canonical_request(req), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canon.encode("utf-8")).hexdigest()


def _error_record(exc: BaseException) -> dict[str, Any]:
    # The message as the planner notes it (str(exc)); the type name beside it.
    rec: dict[str, Any] = {"message": scrub(str(exc)), "type": error_type(exc)}
    if isinstance(exc, TransientBackendError):
        rec.update({"class": "transient", "kind": exc.kind, "retry_after": exc.retry_after})
    elif isinstance(exc, FatalBackendError):
        rec.update({"class": "fatal", "kind": exc.kind, "stop_run": exc.stop_run})
    else:
        rec.update({"class": "error"})
    return rec


def _raise_recorded(rec: dict[str, Any]) -> None:
    msg = str(rec.get("message", "recorded backend error"))
    cls = rec.get("class")
    if cls == "transient":
        raise TransientBackendError(
            msg, retry_after=rec.get("retry_after"), kind=str(rec.get("kind", "transport"))
        )
    if cls == "fatal":
        kind = str(rec.get("kind", "bad_request"))
        if rec.get("stop_run"):
            raise BackendConfigError(msg, kind=kind)
        raise FatalBackendError(msg, kind=kind)
    err = BackendError(msg)
    err.recorded_type = str(rec["type"]) if rec.get("type") else None
    raise err


class RecordingBackend(Backend):
    """Wrap ``inner`` and append every exchange to the cassette at ``path``.

    Parameters
    ----------
    inner : Backend
    path : str or Path
        Cassette file; created with a header when missing or empty, appended to otherwise.
    """

    name = "recording"

    def __init__(self, inner: Backend, path: str | Path) -> None:
        self.inner = inner
        self.path = Path(path)
        self.capabilities = inner.capabilities
        self.path.parent.mkdir(parents=True, exist_ok=True)
        new = not self.path.exists() or self.path.stat().st_size == 0
        self._images: set[str] = set()
        self._notes: list[str] = []
        if not new:
            records, cut = _read_lines(self.path)
            if cut:  # a killed recording's half line: appending after it would break the file
                with self.path.open("r+b") as fh:
                    data = fh.read()
                    fh.truncate(data.rfind(b"\n") + 1)
                self._notes.append(cut)
            for rec in records:
                if rec.get("type") == "image":
                    self._images.add(str(rec.get("sha256")))
        if new:
            self._write(
                {
                    "type": "header",
                    "format": _FORMAT,
                    "version": CASSETTE_VERSION,
                    "backend": redact(inner.describe()),
                }
            )

    def _write(self, rec: dict[str, Any]) -> None:
        # Opened per record: nothing is lost if the run is killed, no handle is left open.
        # ASCII escapes: any string (a lone surrogate too) is written and read back unchanged.
        line = json.dumps(rec, sort_keys=True, ensure_ascii=True) + "\n"
        with self.path.open("a", encoding="utf-8") as fh:
            fh.write(line)

    def _try_write(self, rec: dict[str, Any]) -> bool:
        """Write ``rec``; a failure becomes a note, never an exception of the call."""
        try:
            self._write(rec)
        except Exception as exc:
            self._notes.append(
                scrub(
                    f"recording to {self.path} failed ({type(exc).__name__}: {exc}); the "
                    "exchange is missing from the cassette"
                )
            )
            return False
        return True

    def take_notes(self) -> list[str]:
        """Recording failures of the last call (then cleared)."""
        notes, self._notes = self._notes, []
        return notes

    def describe(self) -> dict[str, Any]:
        """The inner backend's description plus the cassette path."""
        d = self.inner.describe()
        d["recording_to"] = str(self.path)
        return d

    def complete(self, req: ModelRequest) -> ModelResponse:
        """Forward to the inner backend and record the answer or the error.

        The answer is returned as it is stored (scrubbed), so the live run and its replay see
        the same text. A failure to write is a note (:meth:`take_notes`), never an error.
        """
        key = request_key(req)
        img_hash = None
        if req.image_png is not None:
            img_hash = hashlib.sha256(req.image_png).hexdigest()
            if img_hash not in self._images:
                image = {
                    "type": "image",
                    "sha256": img_hash,
                    "png_base64": base64.b64encode(req.image_png).decode("ascii"),
                }
                if self._try_write(image):
                    self._images.add(img_hash)
        rec: dict[str, Any] = {
            "type": "exchange",
            "key": key,
            "step": int(req.inp.step),
            "image_sha256": img_hash,
            "request": redact(_canonical_request(req)),
        }
        try:
            resp = self.inner.complete(req)
        except Exception as exc:  # every failure, so a replay meets the same one
            rec["error"] = _error_record(exc)
            self._try_write(rec)
            raise
        out = resp.to_dict()
        out["text"] = scrub(out["text"])
        out["model"] = scrub(out["model"])
        if out.get("refusal"):
            out["refusal"] = scrub(str(out["refusal"]))
        rec["response"] = out
        self._try_write(rec)
        if out == resp.to_dict():
            return resp
        return replace(resp, text=out["text"], model=out["model"], refusal=out["refusal"])

    def close(self) -> None:
        """Close the inner backend (the cassette is closed after every record)."""
        self.inner.close()


def _read_lines(path: Path) -> tuple[list[dict[str, Any]], str]:
    """The cassette's records, and a note ("" if none) when its last line was cut off (a
    killed recording): that line is skipped, the good part kept. A broken line elsewhere is
    an error."""
    text = path.read_text(encoding="utf-8")
    lines = text.split("\n")
    out: list[dict[str, Any]] = []
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except json.JSONDecodeError as exc:
            if n == len(lines):  # the final line has no newline: it was being written
                return out, f"cassette {path}: its last line was cut off and is skipped"
            raise ValueError(f"cassette {path} line {n} is not JSON: {exc.msg}") from None
        if not isinstance(rec, dict):
            raise ValueError(f"cassette {path} line {n} is not a JSON object")
        out.append(rec)
    return out, ""


@register_backend("replay")
class ReplayBackend(Backend):
    """Answer from a cassette; no network.

    Parameters
    ----------
    cassette : str or Path
        A cassette written by :class:`RecordingBackend`.
    """

    def __init__(self, cassette: str | Path | None = None, **_ignored: Any) -> None:
        if cassette is None:
            raise ValueError("the replay backend needs a cassette path (--cassette FILE)")
        self.path = Path(cassette)
        if not self.path.is_file():
            raise FileNotFoundError(f"cassette not found: {self.path}")
        records, cut = _read_lines(self.path)
        self._notes = [cut] if cut else []
        if not records or records[0].get("format") != _FORMAT:
            raise ValueError(f"{self.path} is not a comres cassette (no header line)")
        if int(records[0].get("version", 0)) != CASSETTE_VERSION:
            raise ValueError(
                f"cassette {self.path} has version {records[0].get('version')}, "
                f"this comres reads version {CASSETTE_VERSION}"
            )
        self.header = records[0]
        self._queue: dict[str, deque[dict[str, Any]]] = defaultdict(deque)
        for rec in records[1:]:
            if rec.get("type") == "exchange":
                self._queue[str(rec["key"])].append(rec)
        caps = self.header.get("backend", {}).get("capabilities", {})
        self.capabilities = BackendCapabilities(
            schema_enforcement=bool(caps.get("schema_enforcement", False)),
            images=bool(caps.get("images", True)),
            name="replay",
        )

    def describe(self) -> dict[str, Any]:
        """The recorded backend's description and the cassette path."""
        d = super().describe()
        d["cassette"] = str(self.path)
        d["recorded_backend"] = self.header.get("backend")
        return d

    def take_notes(self) -> list[str]:
        """A note that the cassette's last line was cut off, once."""
        notes, self._notes = self._notes, []
        return notes

    def remaining(self) -> int:
        """Exchanges not replayed yet."""
        return sum(len(q) for q in self._queue.values())

    def complete(self, req: ModelRequest) -> ModelResponse:
        """The recorded answer (or error) for ``req``.

        Raises
        ------
        FatalBackendError
            (``stop_run``) when the cassette holds no (more) exchange for this request.
        """
        key = request_key(req)
        q = self._queue.get(key)
        if not q:
            raise BackendConfigError(
                f"replay miss: cassette {self.path} has no recorded answer for request key "
                f"{key[:16]}... (step {req.inp.step}, attempt {req.attempt}); the prompt, the "
                "map or the settings differ from the recorded run",
                kind="replay_miss",
            )
        rec = q.popleft()
        if "error" in rec:
            _raise_recorded(rec["error"])
        return ModelResponse.from_dict(rec["response"])
