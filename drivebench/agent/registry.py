"""Agents by name, found through entry points, or as an import path "package.module:Class".

Packages register agents the way gymnasium and pytest find plug-ins: an entry point in
the `drivebench.agents` group (`[project.entry-points."drivebench.agents"]` in their
pyproject.toml, e.g. `expert = "agents.expert:ExpertAgent"`). drivebench itself never
imports a driver by name, so the benchmark does not depend on any one of them.
"""
from __future__ import annotations

import importlib
from importlib.metadata import EntryPoint, entry_points

from drivebench.agent.interface import Agent

ENTRY_POINT_GROUP = "drivebench.agents"


def registered_agents() -> dict[str, EntryPoint]:
    """Every agent name registered by an installed package; two packages claiming one name is an error."""
    found: dict[str, EntryPoint] = {}
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        other = found.get(ep.name)
        if other is not None and other.value != ep.value:
            raise ValueError(f"agent name {ep.name!r} is registered twice ({other.value} and {ep.value}); "
                             f"rename one of the '{ENTRY_POINT_GROUP}' entry points")
        found[ep.name] = ep
    return found


def _check(name: str, cls: object, where: str) -> type[Agent]:
    if not (isinstance(cls, type) and issubclass(cls, Agent)):
        raise ValueError(f"agent {name!r}: {where} is not a subclass of drivebench.agent.Agent")
    return cls


def resolve(name: str) -> type[Agent]:
    """The agent class for a registered name or an import path 'package.module:Class'."""
    registry = registered_agents()
    if name in registry:
        ep = registry[name]
        try:
            cls = ep.load()
        except (ImportError, AttributeError) as err:
            raise ValueError(f"agent {name!r}: entry point {ep.value} cannot be loaded ({err})") from err
        return _check(name, cls, ep.value)
    if ":" not in name:
        raise ValueError(f"unknown agent {name!r}; registered: {', '.join(sorted(registry)) or 'none'}, "
                         "or give an import path such as mypackage.mymodule:MyAgent")
    module_name, cls_name = name.split(":", 1)
    try:
        module = importlib.import_module(module_name)
    except ImportError as err:
        raise ValueError(f"agent {name!r}: cannot import module {module_name!r} ({err})") from err
    return _check(name, getattr(module, cls_name, None), f"{module_name}.{cls_name}")
