"""Checks that any registered coordinator must pass (shipped for users who add planners).

>>> from comres.testing import check_planner
>>> check_planner("greedy")  # raises ConformanceError naming the broken rule
"""

from comres.testing.conformance import ConformanceError, check_planner

__all__ = ["ConformanceError", "check_planner"]
