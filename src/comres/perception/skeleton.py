"""Topological skeleton of the known free space (Zhang–Suen thinning via scikit-image)."""

from __future__ import annotations

from typing import Any

import numpy as np
from skimage.morphology import skeletonize

from comres.world.cells import FREE

__all__ = ["SkeletonGraph", "build_skeleton_graph", "skeletonize_free"]

SkeletonGraph = Any  # refined in the planner's-view work


def skeletonize_free(grid: np.ndarray) -> np.ndarray:
    """Zhang–Suen skeleton of ``grid == FREE``; ``(H, W)`` bool."""
    out: np.ndarray = skeletonize(grid == FREE)
    return out


def build_skeleton_graph(skeleton: np.ndarray, grid: np.ndarray, frontiers: Any) -> SkeletonGraph:
    """Placeholder until the skeleton graph lands."""
    raise NotImplementedError("skeleton graph not built yet")
