"""The ``openai`` backend: any server speaking the OpenAI chat-completions protocol.

One client (the official ``openai`` SDK) covers OpenAI, vLLM, Ollama, llama.cpp server and LM
Studio through ``base_url``. The request is one user message, image part first (a PNG data URL
with ``detail``), then the text; on a re-ask the previous answer and a short message naming the
validation error follow. The SDK's own retries are off (``max_retries=0``): the planner retries
by failure class.

The API key is read from an environment variable (``OPENAI_API_KEY`` unless ``api_key_env``
names another), never taken as an argument, and scrubbed from every error message and answer.
A missing key is a ``ValueError`` saying what to set; servers on a loopback address need none.
``timeout`` is a wall-clock deadline per call (:mod:`comres.reasoning.deadline`), not per read.
"""

from __future__ import annotations

import base64
import functools
import ipaddress
import json
import os
import re
import time
from dataclasses import asdict, dataclass
from typing import Any, Literal
from urllib.parse import urlsplit

from comres.reasoning.backend import (
    Backend,
    BackendCapabilities,
    BackendConfigError,
    FatalBackendError,
    ModelRequest,
    ModelResponse,
    TransientBackendError,
    register_backend,
)
from comres.reasoning.deadline import DeadlineExceeded, call_with_deadline
from comres.reasoning.redact import scrub, strip_userinfo
from comres.reasoning.schema import response_format as schema_response_format

__all__ = ["SERVER_PROFILES", "OpenAIBackend", "ServerProfile", "detect_server", "scrub"]

ResponseFormatMode = Literal["json_schema", "json_object", "none"]
_DOWNGRADE: dict[str, ResponseFormatMode] = {"json_schema": "json_object", "json_object": "none"}


@dataclass(frozen=True)
class ServerProfile:
    """What a server kind is documented to do (``comres check-backend`` measures the truth).

    Attributes
    ----------
    strict_schema : bool
        Decoding is constrained to a ``json_schema`` response format.
    json_mode : bool
        ``{"type": "json_object"}`` is accepted.
    images : bool
        ``image_url`` parts are accepted (with a vision model).
    token_field : str
        ``"max_completion_tokens"`` or ``"max_tokens"``.
    note : str
    """

    strict_schema: bool
    json_mode: bool
    images: bool
    token_field: str
    note: str = ""


#: Capability table per server kind (vlm-practice.md §3.5). Always validated client-side.
SERVER_PROFILES: dict[str, ServerProfile] = {
    "openai": ServerProfile(True, True, True, "max_completion_tokens", "strict json_schema"),
    "vllm": ServerProfile(True, True, True, "max_tokens", "grammar backend enforces the schema"),
    "ollama": ServerProfile(True, True, True, "max_tokens", "response_format on /v1; verify"),
    "llamacpp": ServerProfile(
        False, True, True, "max_tokens", "nested json_schema form only; may fail open"
    ),
    "lmstudio": ServerProfile(True, True, True, "max_tokens", "json_schema; verify"),
    "generic": ServerProfile(False, False, True, "max_tokens", "unknown server; best effort"),
}


def _content_text(content: Any) -> str:
    """A message's text: a string as it is, a list of content parts (as some servers send)
    joined from their ``text`` fields, anything else by ``str``."""
    if content is None:
        return ""
    if isinstance(content, str):
        return content
    if isinstance(content, list):
        parts = []
        for part in content:
            text = part.get("text") if isinstance(part, dict) else getattr(part, "text", None)
            if isinstance(text, str):
                parts.append(text)
        return "".join(parts)
    return str(content)


def _is_loopback(url: str | None) -> bool:
    if not url:
        return False
    host = urlsplit(url).hostname or ""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def detect_server(base_url: str | None) -> str:
    """Server kind from the base URL: ``openai`` by default, by well-known port otherwise."""
    if not base_url:
        return "openai"
    parts = urlsplit(base_url)
    if (parts.hostname or "").endswith("openai.com"):
        return "openai"
    return {11434: "ollama", 8000: "vllm", 8080: "llamacpp", 1234: "lmstudio"}.get(
        parts.port or -1, "generic"
    )


def _count(value: Any) -> int:
    """A token count as reported, 0 when it is missing or unreadable (``"n/a"``, null)."""
    if isinstance(value, bool):
        return 0
    try:
        return max(0, int(value or 0))
    except (TypeError, ValueError, OverflowError):
        return 0


def _retry_after(exc: Any) -> float | None:
    resp = getattr(exc, "response", None)
    headers = getattr(resp, "headers", None)
    if headers is None:
        return None
    for name, scale in (("retry-after-ms", 1e-3), ("retry-after", 1.0)):
        value = headers.get(name)
        if value is None:
            continue
        try:
            return max(0.0, float(value) * scale)
        except ValueError:
            continue
    return None


@register_backend("openai")
class OpenAIBackend(Backend):
    """OpenAI-compatible chat completions via the official SDK.

    Parameters
    ----------
    model : str
        Model name sent to the server (default ``gpt-4o``, the paper's model).
    base_url : str or None
        Server URL ending in ``/v1``; ``None``: ``$OPENAI_BASE_URL`` or OpenAI itself.
    api_key_env : str
        Name of the environment variable holding the key.
    image_detail : {"high", "low", "auto"}
        ``detail`` of the image part (paper/reference: high).
    timeout : float
        Wall-clock seconds per HTTP call (connect, send, wait and read together): a call still
        running then is abandoned, its connection closed, and it counts as a timeout.
    server : str or None
        Row of :data:`SERVER_PROFILES`; ``None`` detects it from ``base_url``.
    response_format : {"auto", "json_schema", "json_object", "none"}
        ``auto``: strict ``json_schema`` (nested form). A 400 naming the response format or the
        schema downgrades it one level (``json_schema`` -> ``json_object`` -> ``none``) and the
        request is resent at once; each downgrade is recorded in :attr:`downgrades`.
    token_field : {"auto", "max_tokens", "max_completion_tokens"}
    require_key : bool or None
        ``None``: a key is required unless ``base_url`` is a loopback address.
    seed : int or None
        Best-effort sampling seed sent to the server.
    client : object or None
        An injected SDK-like client (tests); built lazily otherwise.
    """

    def __init__(
        self,
        *,
        model: str = "gpt-4o",
        base_url: str | None = None,
        api_key_env: str = "OPENAI_API_KEY",
        image_detail: str = "high",
        timeout: float = 60.0,
        server: str | None = None,
        response_format: str = "auto",
        token_field: str = "auto",
        require_key: bool | None = None,
        seed: int | None = None,
        client: Any = None,
    ) -> None:
        if not model:
            raise ValueError("model must be a non-empty name")
        if client is None:
            try:
                import openai  # noqa: F401  (fail here, once, not as fallbacks in every call)
            except ImportError:
                raise BackendConfigError(
                    "the openai backend needs the openai package: pip install -e '.[vlm]'",
                    kind="config",
                ) from None
        if image_detail not in ("high", "low", "auto"):
            raise ValueError(f"image_detail must be high, low or auto, got {image_detail!r}")
        if not (timeout > 0):
            raise ValueError(f"timeout must be > 0 seconds, got {timeout}")
        if not api_key_env or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", api_key_env):
            raise ValueError(f"api_key_env must name an environment variable, got {api_key_env!r}")
        self.model = model
        self.base_url = base_url or os.environ.get("OPENAI_BASE_URL") or None
        if self.base_url:
            parts = urlsplit(self.base_url)
            if parts.scheme not in ("http", "https") or not parts.hostname:
                shown = strip_userinfo(self.base_url)
                raise ValueError(f"base_url {shown!r} is not an http:// or https:// URL")
        self.server = server or detect_server(self.base_url)
        if self.server not in SERVER_PROFILES:
            raise ValueError(
                f"unknown server kind {self.server!r}; choose one of {', '.join(SERVER_PROFILES)}"
            )
        self.profile = SERVER_PROFILES[self.server]
        # auto: always ask for the strict schema; a server that rejects it with a 400 is
        # downgraded (json_schema -> json_object -> none) and the downgrade recorded.
        mode = "json_schema" if response_format == "auto" else response_format
        if mode not in ("json_schema", "json_object", "none"):
            raise ValueError(
                f"response_format must be auto, json_schema, json_object or none, got {mode!r}"
            )
        self.response_format_mode: ResponseFormatMode = mode  # type: ignore[assignment]
        tf = self.profile.token_field if token_field == "auto" else token_field
        if tf not in ("max_tokens", "max_completion_tokens"):
            raise ValueError(f"token_field must be max_tokens or max_completion_tokens, got {tf!r}")
        self.token_field = tf
        self.image_detail = image_detail
        self.timeout = float(timeout)
        self.seed = seed
        self.api_key_env = api_key_env
        needs_key = (not _is_loopback(self.base_url)) if require_key is None else require_key
        key = os.environ.get(api_key_env, "").strip()
        if not key and needs_key and client is None:
            raise ValueError(
                f"the openai backend needs an API key: set the environment variable {api_key_env}"
                " (or name another variable with the api_key_env option; servers on localhost "
                "need none)"
            )
        self._key = key or "not-needed"
        self._secret = key or None  # what answers are scrubbed of ("not-needed" is no secret)
        self._client = client
        self._owns_client = client is None
        self.downgrades: list[str] = []
        self._refresh_capabilities()

    def _refresh_capabilities(self) -> None:
        self.capabilities = BackendCapabilities(
            schema_enforcement=self.profile.strict_schema
            and self.response_format_mode == "json_schema",
            images=self.profile.images,
            name=self.server,
        )

    def describe(self) -> dict[str, Any]:
        """Credential-free description (no key, no user-info in the URL)."""
        d = super().describe()
        d.update(
            model=self.model,
            base_url=strip_userinfo(self.base_url) if self.base_url else None,
            server=self.server,
            profile=asdict(self.profile),
            response_format=self.response_format_mode,
            token_field=self.token_field,
            image_detail=self.image_detail,
            timeout=self.timeout,
            downgrades=list(self.downgrades),
        )
        return d

    def _get_client(self) -> Any:
        if self._client is None:
            import openai

            self._client = openai.OpenAI(
                api_key=self._key,
                base_url=self.base_url,
                timeout=self.timeout,
                max_retries=0,
            )
        return self._client

    def close(self) -> None:
        """Close the HTTP client."""
        if self._client is not None and hasattr(self._client, "close"):
            self._client.close()
        self._client = None

    # -- request --------------------------------------------------------------------------
    def build_messages(self, req: ModelRequest) -> list[dict[str, Any]]:
        """The chat messages for ``req`` (image part first, then text; re-ask turns after)."""
        return self.chat_messages(req.text, req.image_png, req.previous_answer, req.feedback)

    def chat_messages(
        self, text: str, image_png: bytes | None, previous: str | None, feedback: str | None
    ) -> list[dict[str, Any]]:
        """One user message (image part, then text), then the re-ask turns if any."""
        content: list[dict[str, Any]] = []
        if image_png is not None:
            b64 = base64.b64encode(image_png).decode("ascii")
            content.append(
                {
                    "type": "image_url",
                    "image_url": {
                        "url": f"data:image/png;base64,{b64}",
                        "detail": self.image_detail,
                    },
                }
            )
        content.append({"type": "text", "text": text})
        messages: list[dict[str, Any]] = [{"role": "user", "content": content}]
        if previous is not None:
            messages.append({"role": "assistant", "content": previous})
        if feedback:
            messages.append(
                {
                    "role": "user",
                    "content": f"Your previous answer could not be used: {feedback} "
                    "Reply again with exactly one JSON object in the required format.",
                }
            )
        return messages

    def request_params(self, req: ModelRequest) -> dict[str, Any]:
        """Keyword arguments of ``chat.completions.create`` for ``req`` (no credentials)."""
        return self._params(self.build_messages(req), req.schema, req.max_tokens, req.temperature)

    def _params(
        self,
        messages: list[dict[str, Any]],
        schema: dict[str, Any] | None,
        max_tokens: int,
        temperature: float,
    ) -> dict[str, Any]:
        params: dict[str, Any] = {
            "model": self.model,
            "messages": messages,
            "temperature": temperature,
            self.token_field: int(max_tokens),
        }
        if schema is not None and self.response_format_mode == "json_schema":
            params["response_format"] = schema_response_format(schema, strict=True)
        elif schema is not None and self.response_format_mode == "json_object":
            params["response_format"] = {"type": "json_object"}
        if self.seed is not None:
            params["seed"] = int(self.seed)
        return params

    def complete(self, req: ModelRequest) -> ModelResponse:
        """Send ``req``; see :class:`~comres.reasoning.backend.Backend`."""
        return self.send(self.build_messages(req), req.schema, req.max_tokens, req.temperature)

    def send(
        self,
        messages: list[dict[str, Any]],
        schema: dict[str, Any] | None,
        max_tokens: int,
        temperature: float,
    ) -> ModelResponse:
        """One chat completion with error classification and response-format downgrade."""
        import openai

        client = self._get_client()
        swapped_tokens = False
        while True:
            params = self._params(messages, schema, max_tokens, temperature)
            t0 = time.perf_counter()
            try:
                resp = call_with_deadline(
                    functools.partial(client.chat.completions.create, **params),
                    self.timeout,
                    on_expiry=self._drop_client,
                )
            except DeadlineExceeded:
                raise TransientBackendError(
                    f"request timed out after {self.timeout:g} s (deadline per call)",
                    kind="timeout",
                ) from None
            except openai.BadRequestError as exc:
                msg = scrub(str(exc), self._key)
                low = msg.lower()
                if (
                    "response_format" in params
                    and ("response_format" in low or "schema" in low)
                    and self.response_format_mode in _DOWNGRADE
                ):
                    old = self.response_format_mode
                    self.response_format_mode = _DOWNGRADE[old]
                    self.downgrades.append(f"{old} -> {self.response_format_mode}: {msg[:160]}")
                    self._refresh_capabilities()
                    continue
                if not swapped_tokens and ("max_tokens" in low or "max_completion_tokens" in low):
                    swapped_tokens = True
                    self.token_field = (
                        "max_tokens"
                        if self.token_field == "max_completion_tokens"
                        else "max_completion_tokens"
                    )
                    self.downgrades.append(f"token field -> {self.token_field}")
                    continue
                raise FatalBackendError(f"bad request (HTTP 400): {msg}") from None
            except openai.APITimeoutError:
                raise TransientBackendError(
                    f"request timed out after {self.timeout:g} s", kind="timeout"
                ) from None
            except openai.APIConnectionError as exc:
                raise TransientBackendError(
                    f"connection error: {scrub(str(exc), self._key)}", kind="transport"
                ) from None
            except (openai.AuthenticationError, openai.PermissionDeniedError) as exc:
                raise BackendConfigError(
                    f"the server rejected the credentials (HTTP {exc.status_code}); check the "
                    f"key in {self.api_key_env}: {scrub(str(exc), self._key)}",
                    kind="auth",
                ) from None
            except openai.NotFoundError as exc:
                raise BackendConfigError(
                    f"not found (HTTP 404; unknown model {self.model!r} or wrong base URL): "
                    f"{scrub(str(exc), self._key)}",
                    kind="not_found",
                ) from None
            except openai.APIStatusError as exc:
                code = int(exc.status_code)
                msg = scrub(str(exc), self._key)
                if code == 429:
                    raise TransientBackendError(
                        f"rate limited (HTTP 429): {msg}",
                        retry_after=_retry_after(exc),
                        kind="rate_limit",
                    ) from None
                if code >= 500 or code in (408, 409):
                    raise TransientBackendError(
                        f"server error (HTTP {code}): {msg}",
                        retry_after=_retry_after(exc),
                        kind="server",
                    ) from None
                raise FatalBackendError(f"HTTP {code}: {msg}") from None
            except (openai.APIError, json.JSONDecodeError, UnicodeDecodeError) as exc:
                # malformed body: a protocol error, HTML or non-UTF-8 bytes under a JSON type
                # (not any ValueError: a local one, such as a key httpx cannot encode, would
                # fail the same way on every retry)
                raise TransientBackendError(
                    f"unusable response: {type(exc).__name__}: {scrub(str(exc), self._key)}",
                    kind="malformed",
                ) from None
            latency = time.perf_counter() - t0
            return self._to_response(resp, latency)

    def _drop_client(self) -> None:
        """Close the client of a call past its deadline; the next call opens a new one."""
        if self._owns_client:
            client, self._client = self._client, None
            if client is not None:
                client.close()

    def _to_response(self, resp: Any, latency: float) -> ModelResponse:
        choices = getattr(resp, "choices", None) or []
        if not isinstance(choices, list) or not choices:
            raise TransientBackendError("the server returned no choices", kind="malformed")
        choice = choices[0]
        msg = getattr(choice, "message", None)
        text = _content_text(getattr(msg, "content", None))
        text = scrub(text, self._secret, fragments=False)  # an answer may echo the key
        refusal = getattr(msg, "refusal", None) or None
        if refusal:
            refusal = scrub(str(refusal), self._secret, fragments=False)
        raw_finish = str(getattr(choice, "finish_reason", None) or "stop")
        if refusal:
            finish = "refusal"
        elif raw_finish in ("length", "content_filter"):
            finish = raw_finish
        else:
            finish = "stop"
        usage = getattr(resp, "usage", None)
        return ModelResponse(
            text=text,
            finish_reason=finish,
            tokens_in=_count(getattr(usage, "prompt_tokens", 0)),
            tokens_out=_count(getattr(usage, "completion_tokens", 0)),
            latency_seconds=latency,
            refusal=refusal or None,
            model=scrub(str(getattr(resp, "model", "") or ""), self._secret, fragments=False),
        )
