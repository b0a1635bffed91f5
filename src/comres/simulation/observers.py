"""Episode observers shipped with the simulator: the JSON-lines log and the fan-out.

An observer is any object with some of ``on_start(sim)``, ``on_step(sim)`` and
``on_plan(sim, inp, plan)``; :func:`comres.simulation.episode.run_episode` calls them.
"""

from __future__ import annotations

import json
from typing import IO, Any

from comres.planners.base import CoordinationInput, Plan

__all__ = ["Fanout", "JsonlLog"]


class JsonlLog:
    """Observer writing a JSON-lines log of the episode."""

    def __init__(self, stream: IO[str]) -> None:
        self.stream = stream

    def write(self, record: dict[str, Any]) -> None:
        self.stream.write(json.dumps(record, separators=(",", ":")) + "\n")

    def on_plan(self, sim: Any, inp: CoordinationInput, plan: Plan) -> None:
        self.write(
            {
                "event": "plan",
                "step": sim.step,
                "waypoints": {str(k): [list(p) for p in v] for k, v in plan.waypoints.items()},
                "diagnostics": plan.diagnostics.to_dict(),
            }
        )

    def on_step(self, sim: Any) -> None:
        self.write(
            {
                "event": "step",
                "step": sim.step,
                "positions": [list(r.position) for r in sim.robots],
                "coverage": round(sim.coverage, 6),
            }
        )


class Fanout:
    """Observer passing every event to each observer that has a handler for it."""

    def __init__(self, observers: list[Any]) -> None:
        self.observers = observers

    def on_start(self, sim: Any) -> None:
        for o in self.observers:
            if hasattr(o, "on_start"):
                o.on_start(sim)

    def on_plan(self, sim: Any, inp: CoordinationInput, plan: Plan) -> None:
        for o in self.observers:
            if hasattr(o, "on_plan"):
                o.on_plan(sim, inp, plan)

    def on_step(self, sim: Any) -> None:
        for o in self.observers:
            if hasattr(o, "on_step"):
                o.on_step(sim)
