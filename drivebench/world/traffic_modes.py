"""Traffic modes: how NPC drivers behave, chosen per run (`drivebench evaluate --traffic`).

- `carla` (default): closer to CARLA's traffic manager than highway-env's textbook drivers. Each
  NPC re-decides its acceleration only every `reaction_time` (1.0 s, staggered), brakes at most
  6 m/s^2 and keeps a tailgater's 0.8 s headway, so a car that brakes hard in front of it (full
  brake from 14 m/s, just after the NPC's last decision) is rear-ended, one that brakes at 3 m/s^2 is not;
  the hard no-overlap clamp that keeps every NPC off its leader's rear does not protect the ego
  while it brakes harder than 4 m/s^2 (and for 1.5 s after): CARLA's traffic rear-ends a car that
  brakes hard, not one that merges or slows gently in front of it. NPCs change lanes
  next to the ego too (MOBIL still asks that the ego, as the new follower, need not brake harder
  than 2 m/s^2), so they cut in ahead of it at a plausible gap; and 1.25x the town's NPC density.
- `orderly`: highway-env's IDM/MOBIL defaults, reacting every tick, a hard clamp that keeps every
  NPC off its leader (the ego included), no lane change within 25 m of the ego, the town's density.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

from drivebench.world.traffic import DriverParams

TRAFFIC_MODES = ("carla", "orderly")


@dataclass(frozen=True)
class TrafficMode:
    driver: DriverParams
    density: float         # x the town's NPC density


def traffic_mode(name: str) -> TrafficMode:
    """The NPC driver parameters and density factor of a mode."""
    if name == "orderly":
        return TrafficMode(DriverParams(), 1.0)
    if name == "carla":
        return TrafficMode(replace(DriverParams(), reaction_time=1.0, max_brake=6.0, time_wanted=0.8,
                                   ego_clearance=0.0, shield_ego=False), 1.25)
    raise ValueError(f"unknown traffic mode {name!r}; choose one of {', '.join(TRAFFIC_MODES)}")
