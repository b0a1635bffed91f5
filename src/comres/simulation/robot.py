"""A simulated robot: spec, pose, own belief map, waypoint queue and current path."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from comres.planners.base import RobotSpec, RobotState
from comres.world.cells import Position, new_unknown_map

__all__ = ["Robot"]


@dataclass(eq=False)
class Robot:
    """Live state of one robot (owned by the simulator; planners get :class:`RobotState`)."""

    id: int
    position: Position
    heading: float
    spec: RobotSpec
    local_map: np.ndarray
    waypoints: list[Position] = field(default_factory=list)
    path: list[Position] = field(default_factory=list)
    path_goal: Position | None = None
    path_length: float = 0.0
    failures: int = 0
    blocked_steps: int = 0
    on_fallback: bool = False
    map_version: int = 0
    idle_at_version: int = -1

    @classmethod
    def spawn(
        cls, rid: int, position: Position, heading: float, spec: RobotSpec, shape: tuple[int, int]
    ) -> Robot:
        """A robot with an all-unknown map."""
        return cls(rid, position, heading, spec, new_unknown_map(shape))

    def snapshot(self) -> RobotState:
        """Immutable view for planners."""
        return RobotState(
            id=self.id,
            position=self.position,
            heading=self.heading,
            spec=self.spec,
            waypoints=tuple(self.waypoints),
            path_length=self.path_length,
        )

    def set_waypoints(self, waypoints: list[Position], *, fallback: bool = False) -> None:
        """Replace the queue; the path is replanned on the next move."""
        self.waypoints = list(waypoints)
        self.path = []
        self.path_goal = None
        self.failures = 0
        self.on_fallback = fallback
