"""One robot's navigation and motion inside a step: reached test, A* replanning, safe moves.

Rules (DESIGN.md "Time and motion"): at most ``v_max`` 8-connected moves per step; never into a
wall, never onto another robot, never closer than ``d_safe`` to one, never crossing a diagonal
another robot took in the same move (no passing through each other). A step is ``max(v_max)``
moves in lockstep: in each, every robot that still has a move left makes one, one after the
other against already-updated positions, in an order that rotates every step, so no robot loses
its turn forever and two fast robots never pass through each other within a step; a robot
blocked for ``SIDESTEP_AFTER`` steps steps aside.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from comres.navigation.astar import cost_grid, find_path
from comres.planners.base import REACHED_DISTANCE
from comres.simulation.robot import Robot
from comres.world.cells import FREE, OCCUPIED, Position

__all__ = ["MAX_FAILURES", "REACHED_DISTANCE", "Mover"]

#: Consecutive failed plans before a waypoint is dropped.
MAX_FAILURES = 5
#: Steps blocked by other robots before a robot steps aside.
SIDESTEP_AFTER = 3

_NEIGHBOURS = ((-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (-1, 1), (1, -1), (1, 1))


class Mover:
    """Moves the robots of one world; counts dropped waypoints."""

    def __init__(
        self, walls: np.ndarray, on_move: Callable[[Robot], None], *, soft_penalties: bool = True
    ) -> None:
        self.walls = walls
        self.soft_penalties = soft_penalties
        self.shape = walls.shape
        self.on_move = on_move
        self.dropped = 0
        self._moves: set[tuple[Position, Position]] = set()

    def begin_step(self) -> None:
        """Forget the moves of the previous lockstep move."""
        self._moves.clear()

    def pop_reached(self, robot: Robot) -> list[Position]:
        """Drop the waypoints at the front of the queue that the robot has reached; return
        them, in queue order."""
        r, c = robot.position
        reached: list[Position] = []
        while robot.waypoints:
            gr, gc = robot.waypoints[0]
            if (gr - r) ** 2 + (gc - c) ** 2 < REACHED_DISTANCE**2:
                reached.append(robot.waypoints.pop(0))
                robot.path = []
                robot.path_goal = None
                robot.failures = 0
            else:
                break
        return reached

    def _path_valid(self, robot: Robot, goal: Position) -> bool:
        if robot.path_goal != goal or len(robot.path) < 2 or robot.path[0] != robot.position:
            return False
        arr = np.asarray(robot.path[1:])
        return not bool((robot.local_map[arr[:, 0], arr[:, 1]] == OCCUPIED).any())

    def _can_enter(self, robot: Robot, cell: Position, others: list[Robot]) -> bool:
        r, c = cell
        h, w = self.shape
        if not (0 <= r < h and 0 <= c < w) or self.walls[r, c]:
            return False
        if robot.local_map[r, c] != FREE:
            return False
        d2 = robot.spec.d_safe**2
        for o in others:
            orow, ocol = o.position
            if (orow, ocol) == cell:
                return False
            dist2 = (orow - r) ** 2 + (ocol - c) ** 2
            if dist2 < max(d2, o.spec.d_safe**2):
                return False
        pr, pc = robot.position
        # a diagonal move may not cross the opposite diagonal another robot took this step
        if pr == r or pc == c:
            return True
        return ((pr, c), (r, pc)) not in self._moves and ((r, pc), (pr, c)) not in self._moves

    def _move(self, robot: Robot, cell: Position) -> None:
        pr, pc = robot.position
        self._moves.add((robot.position, cell))
        robot.heading = math.atan2(cell[0] - pr, cell[1] - pc)
        robot.path_length += math.hypot(cell[0] - pr, cell[1] - pc)
        robot.position = cell
        if robot.path and robot.path[0] == (pr, pc):
            robot.path.pop(0)
        self.on_move(robot)

    def _sidestep(self, robot: Robot, others: list[Robot]) -> None:
        best: Position | None = None
        best_d = -1.0
        for dr, dc in _NEIGHBOURS:
            cell = (robot.position[0] + dr, robot.position[1] + dc)
            if not self._can_enter(robot, cell, others):
                continue
            d = min(
                ((o.position[0] - cell[0]) ** 2 + (o.position[1] - cell[1]) ** 2) for o in others
            )
            if d > best_d:
                best, best_d = cell, d
        if best is not None:
            self._move(robot, best)
            robot.path = []
            robot.blocked_steps = 0

    def advance(self, robot: Robot, others: list[Robot]) -> bool:
        """Make at most one move of ``robot`` towards its first waypoint.

        Returns
        -------
        bool
            True if it moved; False if it cannot move again this step (no waypoint left, no
            path, or blocked).
        """
        while True:
            self.pop_reached(robot)
            if not robot.waypoints:
                return False
            goal = robot.waypoints[0]
            if not self._path_valid(robot, goal):
                if robot.local_map[goal] == OCCUPIED:  # seen to be a wall: drop, try the next
                    robot.waypoints.pop(0)
                    self.dropped += 1
                    continue
                # plan with the largest safety distance of each pair, as _can_enter enforces
                d_safe = max([robot.spec.d_safe] + [o.spec.d_safe for o in others])
                positions = [o.position for o in others]
                costs = cost_grid(
                    robot.local_map, positions, d_safe=d_safe, soft_penalty=self.soft_penalties
                )
                path = find_path(costs, robot.position, goal)
                if path is None and others:  # blocked by robots only: head on and wait there
                    path = find_path(cost_grid(robot.local_map), robot.position, goal)
                if path is None:
                    robot.failures += 1
                    if robot.failures >= MAX_FAILURES:
                        robot.waypoints.pop(0)
                        robot.failures = 0
                        self.dropped += 1
                    return False
                robot.path = path
                robot.path_goal = goal
                robot.failures = 0
            nxt = robot.path[1]
            if not self._can_enter(robot, nxt, others):
                robot.path = []  # replan around the blocker next time
                robot.blocked_steps += 1
                if robot.blocked_steps >= SIDESTEP_AFTER and others:
                    self._sidestep(robot, others)
                return False
            self._move(robot, nxt)
            robot.blocked_steps = 0
            return True
