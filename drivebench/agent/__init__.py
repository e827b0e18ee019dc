"""The agent contract (`Agent`, `Control`, `SensorSpec`, `RoutePlan`) and the registry of agents by name."""
from drivebench.agent.interface import Agent, Control, RoutePlan, SensorSpec
from drivebench.agent.registry import ENTRY_POINT_GROUP, registered_agents, resolve

__all__ = ["Agent", "Control", "ENTRY_POINT_GROUP", "RoutePlan", "SensorSpec", "registered_agents", "resolve"]
