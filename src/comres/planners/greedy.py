"""``greedy``: every robot to its nearest frontier cluster, conflicts avoided by default.

Robots choose in id order; each takes the reachable cluster representative with the smallest
Euclidean distance (the reference's backup-controller rule) among those not yet taken, so two
robots never head for the same cluster while there are enough clusters. Reachability is the
connected component of the robot on the fused map with unknown cells passable.

The nearest-frontier baseline of the paper's related work (aep-dvc-greedy.md section 6) is
uncoordinated: every robot takes its nearest cluster, taken or not. ``coordinated=False`` gives
that rule. The default keeps the claims: it is the stronger baseline (about 6-9% fewer steps on
small and medium in a review's measurement), so comparisons against it are conservative
(docs/deviations.md D12).
"""

from __future__ import annotations

import numpy as np

from comres.navigation.astar import passable_components
from comres.planners.base import REACHED_DISTANCE, CoordinationInput, Coordinator, Plan
from comres.planners.registry import register

__all__ = ["GreedyPlanner"]


@register("greedy")
class GreedyPlanner(Coordinator):
    """Nearest frontier per robot, without two robots on one cluster unless ``coordinated``
    is False."""

    def __init__(self, *, coordinated: bool = True) -> None:
        super().__init__()
        self.coordinated = bool(coordinated)

    def plan(self, inp: CoordinationInput) -> Plan:
        """One waypoint per robot: its nearest untaken frontier representative."""
        clusters = inp.frontiers
        if not clusters:
            return Plan()
        reps = np.array([c.representative for c in clusters])
        taken: set[int] = set()
        waypoints = {}
        labels = passable_components(inp.global_map)
        rep_label = labels[reps[:, 0], reps[:, 1]]
        for robot in inp.robots:
            d = ((reps - np.asarray(robot.position)) ** 2).sum(axis=1).astype(float)
            d[(rep_label != labels[robot.position]) | (d < REACHED_DISTANCE**2)] = np.inf
            if self.coordinated and len(taken) < len(clusters):
                d[list(taken)] = np.inf
            k = int(np.argmin(d))
            if not np.isfinite(d[k]):
                continue
            taken.add(k)
            waypoints[robot.id] = [(int(reps[k, 0]), int(reps[k, 1]))]
        return Plan(waypoints=waypoints)
