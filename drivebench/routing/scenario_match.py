"""Which scenario triggers a route meets, matched the way leaderboard 1.0's route parser does it.

A trigger belongs to a route when one of the route's dense points (1 m apart) lies within 2.0 m
of it with a heading within 10 degrees; the first such point is where it is met. The junction
types need the route's manoeuvre at the next junction after that point (Scenario4 a turn,
Scenario7 straight on, Scenario8 a left turn, Scenario9 a right turn); a type the route does not
make there is dropped. Triggers at one position (within 2.0 m and 10 degrees of each other) are
one position: one of their types is drawn per route and seed.
"""
from __future__ import annotations

import zlib
from dataclasses import dataclass

import numpy as np

from drivebench.routing.planner import DenseRoute
from drivebench.routing.scenario_file import ScenarioTrigger
from drivebench.world.geometry import wrap_angle
from drivebench.world.town_model import Town

MATCH_DISTANCE = 2.0   # [m]
MATCH_YAW = 10.0       # [deg]
MANOEUVRES = {"Scenario4": ("left", "right"), "Scenario7": ("straight",), "Scenario8": ("left",),
              "Scenario9": ("right",)}


@dataclass(frozen=True)
class RouteScenario:
    """A scenario a route meets."""
    type: str
    trigger: ScenarioTrigger
    index: int                # dense route point where it is met (metres along the route)
    manoeuvre: str | None     # the route's turn at the next junction (junction types), else None


def match_point(route: DenseRoute, trigger: ScenarioTrigger) -> int | None:
    """The first dense point within MATCH_DISTANCE and MATCH_YAW of the trigger, or None."""
    p = trigger.pose
    close = np.hypot(route.points[:, 0] - p.x, route.points[:, 1] - p.y) < MATCH_DISTANCE
    same_way = np.abs(np.degrees(wrap_angle(route.headings - np.radians(p.yaw)))) < MATCH_YAW
    hits = np.flatnonzero(close & same_way)
    return int(hits[0]) if len(hits) else None


def next_manoeuvre(route: DenseRoute, town: Town, index: int) -> str | None:
    """straight | left | right: the turn of the first junction connector the route takes after `index`."""
    for uid in route.lane_of_point[index:]:
        lane = town.lanes[int(uid)]
        if lane.kind == "connector" and lane.junction is not None:
            return lane.turn
    return None


def _same_position(a: ScenarioTrigger, b: ScenarioTrigger) -> bool:
    return (np.hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y) < MATCH_DISTANCE
            and abs(float(np.degrees(wrap_angle(np.radians(a.pose.yaw - b.pose.yaw))))) < MATCH_YAW)


def match_scenarios(route: DenseRoute, town: Town, triggers: list[ScenarioTrigger], route_id: str,
                    seed: int) -> list[RouteScenario]:
    """The scenarios a route meets, in route order; the same (route, seed) always gives the same ones."""
    found: list[RouteScenario] = []
    for trig in triggers:
        if trig.town != route.town:
            continue
        k = match_point(route, trig)
        if k is None:
            continue
        turn = next_manoeuvre(route, town, k) if trig.type in MANOEUVRES or trig.type == "Scenario10" else None
        if trig.type in MANOEUVRES and turn not in MANOEUVRES[trig.type]:
            continue
        found.append(RouteScenario(trig.type, trig, k, turn))
    positions: list[list[RouteScenario]] = []
    for sc in sorted(found, key=lambda s: (s.index, s.type)):
        group = next((g for g in positions if _same_position(g[0].trigger, sc.trigger)), None)
        if group is None:
            positions.append([sc])
        else:
            group.append(sc)
    rng = np.random.default_rng(zlib.crc32(f"{seed}:{route_id}".encode()))
    return [group[int(rng.integers(len(group)))] for group in positions]
