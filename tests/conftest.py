"""Shared helpers: quiet worlds where a test places actors itself."""
from __future__ import annotations

import numpy as np
import pytest

from drivebench.world.towns import load_town
from drivebench.world.traffic import TrafficConfig
from drivebench.world.walkers import WalkerConfig
from drivebench.world.world import World, WorldConfig

# no spawning, and actors a test places are never retired
EMPTY = WorldConfig(traffic_density=0.0, pedestrian_density=0.0, traffic=TrafficConfig(retire_radius=1e6),
                    walkers=WalkerConfig(retire_radius=1e6))


def empty_world(town_name: str = "Town01", seed: int = 0) -> World:
    return World(load_town(town_name), seed, EMPTY)


def place_ego(world: World, lane_uid: int, s: float, speed: float = 0.0) -> None:
    lane = world.town.lanes[lane_uid]
    p = lane.geom.position(s, 0.0)
    world.reset(float(p[0]), float(p[1]), float(lane.geom.heading_at(s)), speed)


@pytest.fixture
def town01():
    return load_town("Town01")


def signal_lane(town, kind: str = "signal") -> int:
    """A road lane ending at a gate of this kind."""
    return next(l.uid for l in town.lanes if l.gate is not None and town.gates[l.gate].kind == kind)


def far_lane(town, point: np.ndarray, distance: float = 150.0) -> int:
    return next(l.uid for l in town.lanes if l.kind == "road"
                and np.linalg.norm(l.geom.position(0, 0) - point) > distance)


def ego_on_road(town_name: str = "Town01", s: float = 10.0, min_length: float = 70.0):
    """An empty world with the ego on the first road lane longer than `min_length`: (world, lane)."""
    world = empty_world(town_name)
    lane = next(l for l in world.town.lanes if l.kind == "road" and l.length > min_length)
    place_ego(world, lane.uid, s)
    return world, lane
