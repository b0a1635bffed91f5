"""The record of each backend call of one coordination step of the ``comres`` planner."""

from __future__ import annotations

from dataclasses import dataclass, field

from comres.reasoning.parsing import ParsedAnswer

__all__ = ["AttemptRecord", "Outcome"]


@dataclass
class AttemptRecord:
    """One backend call of a coordination step (kept in :attr:`ComresPlanner.last_attempts`)."""

    attempt: int
    outcome: str  # ok | invalid | truncated | refusal | content_filter | transient | fatal | error
    detail: str = ""
    max_tokens: int = 0
    tokens_in: int = 0
    tokens_out: int = 0
    latency_seconds: float = 0.0
    answer: str | None = None
    waited_seconds: float = 0.0
    model: str = ""
    backend_notes: list[str] = field(default_factory=list)

    def note(self) -> str:
        """One line for the plan's notes."""
        s = f"attempt {self.attempt}: {self.outcome}"
        if self.detail:
            s += f" ({self.detail[:200]})"
        if self.model:
            s += f", model {self.model}"
        if self.waited_seconds:
            s += f", waited {self.waited_seconds:.2f} s"
        return s


@dataclass
class Outcome:
    """What the query loop of one coordination step produced."""

    parsed: ParsedAnswer | None = None
    attempts: list[AttemptRecord] = field(default_factory=list)
