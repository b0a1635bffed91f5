"""Planners registered by name, so the CLI, the benchmark and user code find them the same way."""

from __future__ import annotations

import inspect
import re
from collections.abc import Callable
from typing import Any, TypeVar

from comres.planners.base import Coordinator

__all__ = ["available_planners", "make_planner", "register"]

_REGISTRY: dict[str, Callable[..., Coordinator]] = {}
_BUILTIN_MODULES = (
    "comres.planners.greedy",
    "comres.planners.hungarian",
    "comres.planners.burgard",
    "comres.planners.racer",
    "comres.planners.aep_dvc",
    "comres.planners.comres_vlm",
)

C = TypeVar("C", bound=type[Coordinator])


def register(name: str) -> Callable[[C], C]:
    """Class decorator: register a :class:`Coordinator` subclass under ``name``."""

    def deco(cls: C) -> C:
        if name in _REGISTRY and _REGISTRY[name] is not cls:
            raise ValueError(f"a planner named {name!r} is already registered")
        cls.name = name
        _REGISTRY[name] = cls
        return cls

    return deco


_loaded = False


def _load_builtins() -> None:
    """Import the built-in planners and those other packages declare as entry points.

    A package adds planners with ``[project.entry-points."comres.planners"]`` naming a module
    (or a Coordinator class) that registers them on import.
    """
    global _loaded
    if _loaded:
        return
    import importlib
    from importlib.metadata import entry_points

    for mod in _BUILTIN_MODULES:
        try:
            importlib.import_module(mod)
        except ModuleNotFoundError as exc:  # an optional extra missing
            if exc.name != mod:
                raise
    for ep in entry_points(group="comres.planners"):
        obj = ep.load()
        if isinstance(obj, type) and issubclass(obj, Coordinator) and ep.name not in _REGISTRY:
            register(ep.name)(obj)
    _loaded = True


def available_planners() -> list[str]:
    """Names of every registered planner, sorted."""
    _load_builtins()
    return sorted(_REGISTRY)


def make_planner(name: str, **options: Any) -> Coordinator:
    """Build the planner registered as ``name`` with keyword ``options``."""
    _load_builtins()
    if name not in _REGISTRY:
        raise ValueError(f"unknown planner {name!r}; available: {', '.join(sorted(_REGISTRY))}")
    factory = _REGISTRY[name]
    try:
        inspect.signature(factory).bind(**options)
    except TypeError as exc:
        params = [
            p.name
            for p in inspect.signature(factory).parameters.values()
            if p.kind in (p.KEYWORD_ONLY, p.POSITIONAL_OR_KEYWORD)
        ]
        raise ValueError(
            f"planner {name!r}: {exc}; its options are: {', '.join(params) or 'none'}"
        ) from None
    accepted = inspect.signature(factory).parameters
    for key, value in options.items():
        param = accepted.get(key)  # (None: taken by a **kwargs)
        why = _wrong_type(param.annotation, value) if param is not None else ""
        if why:
            raise ValueError(f"planner {name!r}: option {key}={value!r} must be {why}")
    return factory(**options)


def _wrong_type(annotation: Any, value: Any) -> str:
    """What ``value`` must be for a plainly annotated option ("" when it fits or the
    annotation says too little): a number, an integer, true / false, text or a mapping."""
    words = set(re.findall(r"\w+", annotation if isinstance(annotation, str) else ""))
    if value is None and "None" in words:
        return ""
    kinds = words - {"None"}
    if kinds == {"int"} and not (isinstance(value, int) and not isinstance(value, bool)):
        return "an integer"
    if kinds in ({"float"}, {"int", "float"}) and (
        isinstance(value, bool) or not isinstance(value, int | float)
    ):
        return "a number"
    if kinds == {"bool"} and not isinstance(value, bool):
        return "true or false"
    if kinds == {"str"} and not isinstance(value, str):
        return "text"
    if "dict" in kinds and kinds <= {"dict", "str", "Any"} and not isinstance(value, dict):
        return "a mapping"
    return ""
