"""comres: coordinated multi-robot exploration and search with a VLM or offline reasoner as planner.

Positions are ``(row, col)`` in numpy order everywhere in code; row 0 is the top row of every
rendered image. Occupancy grids use the ROS codes in :mod:`comres.world.cells`.
"""

__version__ = "0.1.0"
