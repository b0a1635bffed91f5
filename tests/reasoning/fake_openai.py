"""A real HTTP server on 127.0.0.1 speaking the OpenAI chat-completions protocol from a script.

Each incoming ``POST /v1/chat/completions`` takes the next scripted :class:`Reply` (or the
``default`` once the script is used up), records the request, and answers. Used by the tests of
the openai backend, the planner and the CLI; started and stopped by pytest fixtures.
"""

from __future__ import annotations

import json
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any


@dataclass
class Reply:
    """One scripted answer: an HTTP status with a JSON (or raw) body, optionally delayed.

    ``content_type`` overrides the header (raw bodies default to text/plain); ``trickle`` sends
    the body one byte at a time with that many seconds between bytes.
    """

    status: int = 200
    body: Any = None
    raw: bytes | None = None
    delay: float = 0.0
    headers: dict[str, str] = field(default_factory=dict)
    content_type: str | None = None
    trickle: float = 0.0


def completion(
    content: str | None,
    *,
    finish_reason: str = "stop",
    refusal: str | None = None,
    prompt_tokens: int = 120,
    completion_tokens: int = 30,
    model: str = "gpt-4o-2024-08-06",
) -> Reply:
    """A 200 chat completion with one choice."""
    return Reply(
        body={
            "id": "chatcmpl-test",
            "object": "chat.completion",
            "created": 1,
            "model": model,
            "choices": [
                {
                    "index": 0,
                    "message": {"role": "assistant", "content": content, "refusal": refusal},
                    "finish_reason": finish_reason,
                }
            ],
            "usage": {
                "prompt_tokens": prompt_tokens,
                "completion_tokens": completion_tokens,
                "total_tokens": prompt_tokens + completion_tokens,
            },
        }
    )


def error(status: int, message: str, **headers: str) -> Reply:
    """An OpenAI-style error body."""
    return Reply(
        status=status,
        body={"error": {"message": message, "type": "test_error", "code": None}},
        headers=dict(headers),
    )


class FakeOpenAI:
    """The server; ``base_url`` points a client at it."""

    def __init__(self) -> None:
        self.script: deque[Reply] = deque()
        self.default: Reply | None = None
        self.requests: list[dict[str, Any]] = []
        self.headers: list[dict[str, str]] = []
        self._lock = threading.Lock()
        self._stop = threading.Event()
        fake = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args: Any) -> None:  # keep pytest output clean
                pass

            def do_POST(self) -> None:
                n = int(self.headers.get("Content-Length", "0"))
                body = self.rfile.read(n)
                with fake._lock:
                    try:
                        fake.requests.append(json.loads(body))
                    except json.JSONDecodeError:
                        fake.requests.append({"_raw": body.decode("utf-8", "replace")})
                    fake.headers.append({k.lower(): v for k, v in self.headers.items()})
                    reply = fake.script.popleft() if fake.script else fake.default
                if reply is None:
                    reply = error(500, "script exhausted")
                if not self.path.endswith("/chat/completions"):
                    reply = error(404, f"no route {self.path}")
                if reply.delay:
                    fake._stop.wait(reply.delay)
                data = reply.raw if reply.raw is not None else json.dumps(reply.body).encode()
                try:
                    self.send_response(reply.status)
                    ctype = "application/json" if reply.raw is None else "text/plain"
                    self.send_header("Content-Type", reply.content_type or ctype)
                    self.send_header("Content-Length", str(len(data)))
                    for k, v in reply.headers.items():
                        self.send_header(k, v)
                    self.end_headers()
                    if not reply.trickle:
                        self.wfile.write(data)
                    for i in range(len(data) if reply.trickle else 0):
                        if fake._stop.wait(reply.trickle):
                            break
                        self.wfile.write(data[i : i + 1])
                        self.wfile.flush()
                except (BrokenPipeError, ConnectionResetError):  # the client timed out
                    pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.thread = threading.Thread(
            target=self.httpd.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True
        )

    @property
    def base_url(self) -> str:
        host, port = self.httpd.server_address[:2]
        return f"http://{host}:{port}/v1"

    def push(self, *replies: Reply) -> FakeOpenAI:
        """Append replies to the script."""
        with self._lock:
            self.script.extend(replies)
        return self

    def start(self) -> FakeOpenAI:
        self.thread.start()
        return self

    def stop(self) -> None:
        self._stop.set()
        self.httpd.shutdown()
        self.httpd.server_close()
        self.thread.join(timeout=5)
        time.sleep(0)  # let handler threads see the stop event
