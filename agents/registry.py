"""Agents by name ("expert", later "transfuser", "lightfuser") or as "package.module:Class"."""
from __future__ import annotations

import importlib

from agents.base import Agent

REGISTRY = {
    "expert": "agents.expert:ExpertAgent",
}


def resolve(name: str) -> type[Agent]:
    """The agent class for a registered name or an import path 'package.module:Class'."""
    path = REGISTRY.get(name, name)
    if ":" not in path:
        raise ValueError(f"unknown agent {name!r}; registered: {', '.join(sorted(REGISTRY))}, "
                         "or give an import path such as mypackage.mymodule:MyAgent")
    module_name, cls_name = path.split(":", 1)
    try:
        module = importlib.import_module(module_name)
    except ImportError as err:
        raise ValueError(f"agent {name!r}: cannot import module {module_name!r} ({err})") from err
    cls = getattr(module, cls_name, None)
    if not (isinstance(cls, type) and issubclass(cls, Agent)):
        raise ValueError(f"agent {name!r}: {module_name} has no Agent subclass named {cls_name!r}")
    return cls
