"""Keeping secrets out of everything written down: logs, result files, databases, replays.

API keys are only ever read from the environment, but a key can still travel inside a value:
``http://user:password@host/v1`` as a ``base_url``, an ``sk-...`` string in an error message,
or an ``api_key`` entry in someone's experiment file. :func:`redact` removes all three from
any JSON-like value before it is stored.
"""

from __future__ import annotations

import re
from typing import Any
from urllib.parse import urlsplit, urlunsplit

__all__ = ["redact", "scrub", "strip_userinfo"]

# Key-shaped strings, each starting at a word start (so "risk-aware" is prose, not a key): an
# OpenAI-style key (sk-, 20 or more key characters), its masked echo ("sk-ab***wxyz"), and a
# bearer token of 8 or more characters.
_KEY_PATTERN = re.compile(
    r"(?<![A-Za-z0-9])sk-[A-Za-z0-9_-]{20,}"
    r"|(?<![A-Za-z0-9])sk-[A-Za-z0-9_-]*\*{3,}[A-Za-z0-9_*-]*"
    r"|(?<![A-Za-z0-9])Bearer\s+[A-Za-z0-9_\-.~+/=*]{7,}[A-Za-z0-9_\-~+/=*]"
)
# userinfo runs to the last "@" before the path, as urlsplit reads it ("bob:p@ss@host")
_URL_WITH_USERINFO = re.compile(r"[A-Za-z][A-Za-z0-9+.\-]*://[^\s/]*@")
_SECRET_NAMES = frozenset(
    {"api_key", "apikey", "key", "token", "access_token", "auth_token", "bearer", "secret"}
    | {"client_secret", "password", "passwd", "authorization", "openai_api_key"}
)


def scrub(text: str, secret: str | None = None, *, fragments: bool = True) -> str:
    """``text`` with ``secret`` and anything shaped like an API key replaced by ``***``.

    With ``fragments`` (error messages) the secret's first 6 and last 4 characters go too, as
    servers echo keys masked ("sk-ab***wxyz"). Without (a model's answer, which must stay
    parseable) only the whole secret goes, and only when it is 12 characters or longer, so a
    short local key such as "ents" cannot cut words out of an answer. Idempotent
    (``scrub(scrub(t)) == scrub(t)``), so text scrubbed once (a recorded answer) is unchanged
    when scrubbed again (on replay, in a log).
    """
    if secret and (fragments or len(secret) >= 12):
        text = text.replace(secret, "***")
        if fragments and len(secret) > 12:
            text = text.replace(secret[:6], "***").replace(secret[-4:], "***")
    return _KEY_PATTERN.sub("***", text)


def strip_userinfo(url: str) -> str:
    """``url`` without its ``user:password@`` part."""
    parts = urlsplit(url)
    if "@" not in parts.netloc:
        return url
    return urlunsplit(parts._replace(netloc=parts.netloc.rsplit("@", 1)[1]))


def redact(obj: Any) -> Any:
    """A copy of a JSON-like value with the secrets taken out.

    Strings lose the ``user:password@`` of every URL in them and anything shaped like an API
    key; a mapping entry whose name says it holds a secret (``api_key``, ``token``,
    ``password``, ...) becomes ``"***"`` (``api_key_env``, which names a variable, is kept).
    """
    if isinstance(obj, str):
        text = _URL_WITH_USERINFO.sub(lambda m: m.group(0).split("://")[0] + "://", obj)
        return scrub(text)
    if isinstance(obj, dict):
        return {
            k: "***"
            if isinstance(k, str) and k.lower() in _SECRET_NAMES and v not in (None, "")
            else redact(v)
            for k, v in obj.items()
        }
    if isinstance(obj, list | tuple):
        return [redact(v) for v in obj]
    return obj
