"""The shipped conformance check: every registered planner passes; broken planners fail."""

from __future__ import annotations

import inspect
import random

import numpy as np
import pytest

from comres.planners.base import CoordinationInput, Coordinator, LocalInput, Plan
from comres.planners.registry import available_planners
from comres.testing.conformance import ConformanceError, building_map, check_planner
from comres.world.cells import FREE, OCCUPIED


@pytest.mark.parametrize("name", available_planners())
def test_registered_planner_conforms(name: str) -> None:
    check_planner(name, rng=0)


class _Fixed(Coordinator):
    """Sends every robot to ``self.wp``."""

    wp: object = (14, 10)

    def plan(self, inp: CoordinationInput) -> Plan:
        return Plan(waypoints={r.id: [self.wp] for r in inp.robots})  # type: ignore[list-item]


def _fixed(wp: object) -> type[_Fixed]:
    return type("Fixed", (_Fixed,), {"wp": wp})


@pytest.mark.parametrize(
    ("wp", "match"),
    [
        ((14, 48), "outside the 30x48 map"),
        ((-1, 3), "outside"),
        ((14.0, 3.0), "not a \\(row, col\\) int pair"),
        ((True, 3), "not a \\(row, col\\) int pair"),
        ((1, 2, 3), "not a \\(row, col\\) int pair"),
    ],
)
def test_bad_waypoints_are_reported(wp: object, match: str) -> None:
    with pytest.raises(ConformanceError, match=match):
        check_planner(_fixed(wp), episodes=False)


def test_unknown_robot_id_is_reported() -> None:
    class Ghost(Coordinator):
        def plan(self, inp: CoordinationInput) -> Plan:
            return Plan(waypoints={len(inp.robots): [(14, 10)]})

    with pytest.raises(ConformanceError, match="known robots are"):
        check_planner(Ghost, episodes=False)


def test_crash_without_frontiers_is_reported_with_the_scenario() -> None:
    class NeedsFrontiers(Coordinator):
        def plan(self, inp: CoordinationInput) -> Plan:
            rep = inp.frontiers[0].representative  # IndexError on a fully known map
            return Plan(waypoints={r.id: [rep] for r in inp.robots})

    with pytest.raises(ConformanceError, match=r"no frontiers.*IndexError"):
        check_planner(NeedsFrontiers, episodes=False)


def test_writing_into_the_input_map_is_reported() -> None:
    class Scribbler(Coordinator):
        def plan(self, inp: CoordinationInput) -> Plan:
            inp.global_map[0, 0] = FREE
            return Plan()

    with pytest.raises(ConformanceError, match="wrote into its input map"):
        check_planner(Scribbler, episodes=False)


def test_unseeded_randomness_is_reported() -> None:
    class Dice(Coordinator):
        def plan(self, inp: CoordinationInput) -> Plan:
            col = random.randrange(1, 40)  # global, unseeded: forbidden
            return Plan(waypoints={r.id: [(14, col)] for r in inp.robots})

    with pytest.raises(ConformanceError, match="determinism"):
        check_planner(Dice, episodes=False)


def test_seeded_randomness_is_fine() -> None:
    class SeededDice(Coordinator):
        def plan(self, inp: CoordinationInput) -> Plan:
            col = int(self.rng.integers(1, 40))
            return Plan(waypoints={r.id: [(14, col)] for r in inp.robots})

    check_planner(SeededDice, episodes=False)


def test_reading_the_ground_truth_is_caught() -> None:
    pytest.importorskip("comres.simulation.episode")

    class Peeker(Coordinator):
        """Finds the simulator on the call stack and looks at a far corner of the world."""

        def plan(self, inp: CoordinationInput) -> Plan:
            gt = None
            for frame in inspect.stack():
                sim = frame.frame.f_locals.get("self")
                if sim is not None and hasattr(sim, "world") and hasattr(sim, "robots"):
                    gt = sim.world.ground_truth
                    break
            up = gt is None or gt[0, -1] == OCCUPIED
            target = (5, 8) if up else (24, 8)
            return Plan(waypoints={r.id: [target] for r in inp.robots})

        def local_plan(self, inp: LocalInput) -> list[tuple[int, int]]:
            return []

    with pytest.raises(ConformanceError, match="ground-truth independence"):
        check_planner(Peeker)


def test_building_map_is_connected_and_sized() -> None:
    from scipy import ndimage

    for n in (3, 6):
        gt = building_map(n)
        assert gt.shape == (30, 3 + 15 * n)
        _, k = ndimage.label(gt == FREE, structure=np.ones((3, 3), bool))
        assert k == 1
    with pytest.raises(ValueError, match="n_rooms"):
        building_map(1)


def test_bad_argument_is_reported() -> None:
    with pytest.raises(ConformanceError, match="planner name or factory"):
        check_planner(42)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="unknown planner"):
        check_planner("no-such-planner")
