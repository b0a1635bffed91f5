"""The ``offline`` backend: COMRES with no model at all.

:class:`OfflineReasoner` reads exactly the Z_t a VLM backend is shown, in its structured form
(``req.inp``: the fused map, the frontier clusters, the robots, the task; ``req.prior_weights``:
the grounded prior), honours the view switches (no frontier list when ``switches.frontiers`` is
off: the targets are then derived from the map, as a model looking at the image would have to;
no prior when ``switches.prior`` is off) and answers with the same JSON plan text a model would
give, conforming to ``req.schema``. Deterministic, no network, milliseconds per call.

The reasoning itself lives in :mod:`comres.reasoning.structural`.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import replace
from typing import Any

import numpy as np

from comres.reasoning.backend import (
    Backend,
    BackendCapabilities,
    ModelRequest,
    ModelResponse,
    register_backend,
)
from comres.reasoning.schema import format_answer
from comres.reasoning.structural import StructuralConfig, plan_structural

__all__ = ["OfflineReasoner", "schema_limits"]


def schema_limits(schema: Mapping[str, Any]) -> tuple[list[int], int, bool]:
    """Robot ids, the waypoint limit K and whether ``frontier_ids`` is part of the answer.

    Raises
    ------
    ValueError
        When ``schema`` is not a comres answer schema.
    """
    try:
        a = schema["properties"]["assignments"]
        ids = [int(k) for k in a["required"]]
        k = int(next(iter(a["properties"].values()))["maxItems"])
    except (KeyError, TypeError, ValueError, StopIteration) as exc:
        raise ValueError(f"not a comres answer schema ({exc!r})") from None
    return ids, k, "frontier_ids" in schema.get("properties", {})


def _skeleton_ends(inp: Any) -> list[tuple[int, int]]:
    """End points of the skeleton graph of ``inp`` (built without the frontier attachment, so
    that the frontier list stays uncomputed when the view hides it)."""
    from comres.perception.skeleton import build_skeleton_graph

    graph = build_skeleton_graph(inp.skeleton, inp.global_map, ())
    return [n.position for n in graph.end_points]


@register_backend("offline")
class OfflineReasoner(Backend):
    """Deterministic structural reasoner behind the :class:`Backend` interface.

    Parameters
    ----------
    config : StructuralConfig, optional
        Parameters of the structural planner.
    **options
        Fields of :class:`StructuralConfig` given by name (e.g. ``max_waypoints=3``).
    """

    capabilities = BackendCapabilities(schema_enforcement=True, images=False, name="offline")

    def __init__(self, config: StructuralConfig | None = None, **options: Any) -> None:
        base = config or StructuralConfig()
        try:
            self.config = replace(base, **options)
        except TypeError as exc:
            raise ValueError(f"unknown offline reasoner option: {exc}") from None

    def describe(self) -> dict[str, Any]:
        """Name, capabilities and the structural parameters."""
        d = super().describe()
        d["model"] = "offline-structural"
        d["config"] = dict(self.config.__dict__)
        return d

    def complete(self, req: ModelRequest) -> ModelResponse:
        """Plan every robot from ``req.inp`` and answer in the schema's JSON form."""
        t0 = time.perf_counter()
        ids, k_max, with_fids = schema_limits(req.schema)
        inp = req.inp
        sw = req.switches
        frontiers = (
            [(c.representative, c.size, c.cells) for c in inp.frontiers] if sw.frontiers else None
        )
        weights = req.prior_weights if sw.prior else None
        if weights is not None:
            weights = np.asarray(weights, np.float32)
        robots = [(r.id, r.position) for r in inp.robots if r.id in set(ids)]
        cfg = replace(
            self.config,
            max_waypoints=min(self.config.max_waypoints, k_max),
            tour_horizon=self.config.horizon_for(
                inp.t_h, len(robots), explore=inp.task.kind == "explore"
            ),
        )
        plan = plan_structural(
            inp.global_map,
            robots,
            frontiers=frontiers,
            weights=weights,
            starts=inp.start_positions or tuple(r.position for r in inp.robots),
            config=cfg,
            skeleton_ends=_skeleton_ends(inp) if sw.skeleton and not sw.frontiers else None,
        )
        wps = {i: plan.waypoints.get(i, []) for i in ids}
        for i in ids:  # the schema asks for at least one waypoint per robot
            if not wps[i]:
                pos = next((r.position for r in inp.robots if r.id == i), (0, 0))
                wps[i] = [pos]
        text = format_answer(wps, frontier_ids={} if with_fids else None)
        return ModelResponse(
            text=text,
            finish_reason="stop",
            latency_seconds=time.perf_counter() - t0,
            model="offline-structural",
        )
