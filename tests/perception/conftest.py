"""Fixtures of the perception tests."""

from __future__ import annotations

import pytest
from perception_maps import building, make_input, partial

from comres.planners.base import CoordinationInput


@pytest.fixture
def house_input() -> CoordinationInput:
    gt = building()
    return make_input(
        partial(gt, 35), [(20, 3), (21, 6)], kind="search", prior="Look in the rooms near the end."
    )
