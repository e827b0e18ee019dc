"""Infraction coefficients: the infraction score multiplies one coefficient per event."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Penalties:
    collisions_pedestrian: float = 0.50
    collisions_vehicle: float = 0.60
    collisions_layout: float = 0.65
    red_light: float = 0.70
    stop_infraction: float = 1.00   # Longest6 counts stop infractions but does not penalise them
    # outside_route_lanes multiplies by (1 - percentage / 100); route_dev, route_timeout and
    # vehicle_blocked end the route and carry no coefficient.

    def coefficient(self, key: str) -> float:
        return float(getattr(self, key, 1.0))


PRESETS = {"longest6": Penalties(), "leaderboard-1.0": Penalties(stop_infraction=0.80)}


def penalties(preset: str) -> Penalties:
    if preset not in PRESETS:
        raise ValueError(f"unknown penalty preset {preset!r}; expected one of {', '.join(PRESETS)}")
    return PRESETS[preset]
