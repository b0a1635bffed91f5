"""Switches for what the planner's view (image and text) contains: the paper's Table III."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["ABLATIONS", "ViewSwitches"]


@dataclass(frozen=True, slots=True)
class ViewSwitches:
    """Which inputs of Z_t are present; they change the image and the text consistently.

    ``vision`` is always on in the paper's ablation (its rows all include the map image).
    """

    vision: bool = True
    skeleton: bool = True
    prior: bool = True
    frontiers: bool = True

    @classmethod
    def named(cls, name: str) -> ViewSwitches:
        """One of :data:`ABLATIONS` by name."""
        try:
            return ABLATIONS[name]
        except KeyError:
            raise ValueError(
                f"unknown view preset {name!r}; choose one of {', '.join(ABLATIONS)}"
            ) from None


#: The paper's ablation rows (Table III), from the weakest input to the full one.
ABLATIONS: dict[str, ViewSwitches] = {
    "vision": ViewSwitches(vision=True, skeleton=False, prior=False, frontiers=False),
    "vision+skeleton": ViewSwitches(vision=True, skeleton=True, prior=False, frontiers=False),
    "vision+skeleton+prior": ViewSwitches(vision=True, skeleton=True, prior=True, frontiers=False),
    "full": ViewSwitches(vision=True, skeleton=True, prior=True, frontiers=True),
}
