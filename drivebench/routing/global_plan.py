"""The global plan an agent steers by, as CARLA's leaderboard hands it to `set_global_plan`: the route
interpolated densely, each point with its road option, then `downsample_route(plan, 50)`: a point
wherever the road option changes (into and out of a junction's turn, at a lane change), at most 50 m
apart between them, and the last one. TransFuser's route planner takes its target point from these.

The older plan (`route`) was the route file's own sparse waypoints: on this suite 10 % of them are
more than 125 m apart (up to 826 m), so a target point could lie hundreds of metres ahead and tens of
metres to the side of a straight road, which CARLA never hands an agent.
"""
from __future__ import annotations

import numpy as np

from drivebench.routing.planner import DenseRoute, plan_route
from drivebench.routing.route_file import RouteSpec
from drivebench.world.geometry import to_local, to_world
from drivebench.world.town_model import Town
from drivebench.world.towns import load_town

PLANS = ("leaderboard", "route")
PLAN_SAMPLE_DISTANCE = 50.0   # [m] the leaderboard's downsample_route(global_plan, 50)
LANE_CHANGES = ("changelaneleft", "changelaneright")
JUNCTION_KINDS = ("signal", "stop", "roundabout", "interchange")  # CARLA junctions; a "curve" is a bend


def road_options(route: DenseRoute, town: Town) -> list[str]:
    """CARLA's RoadOption per dense point: the turn (left | right | straight) on a junction's
    connector, changelaneleft/right where the route moves to a neighbouring lane, else lanefollow."""
    options, prev = [], None
    for uid in map(int, route.lane_of_point):
        lane = town.lanes[uid]
        before = town.lanes[prev] if prev is not None else None
        if before is not None and uid != prev and uid in (before.left, before.right):
            options.append("changelaneleft" if uid == before.left else "changelaneright")
        elif lane.kind == "connector" and lane.junction is not None \
                and town.junctions[lane.junction].control in JUNCTION_KINDS:
            options.append(lane.turn)
        else:
            options.append("lanefollow")
        prev = uid
    return options


def downsample(points: np.ndarray, options: list[str], sample_distance: float = PLAN_SAMPLE_DISTANCE) -> np.ndarray:
    """Indices the leaderboard keeps (`downsample_route`, same rules in the same order)."""
    keep, prev, dist = [], None, 0.0
    for i, option in enumerate(options):
        if option in LANE_CHANGES:
            keep.append(i)
            dist = 0.0
        elif option != prev and prev not in LANE_CHANGES:
            keep.append(i)
            dist = 0.0
        elif dist > sample_distance:
            keep.append(i)
            dist = 0.0
        elif i == len(options) - 1:
            keep.append(i)
            dist = 0.0
        else:
            dist += float(np.linalg.norm(points[i] - points[i - 1]))
        prev = option
    return np.array(keep, dtype=int)


def plan_indices(route: DenseRoute, town: Town, plan: str, route_waypoints: np.ndarray) -> np.ndarray:
    """Dense-route indices of the plan's points: `leaderboard` (the default) or `route` (the route
    file's waypoints, each at its nearest dense point: the plan of data and networks made before)."""
    if plan == "leaderboard":
        return downsample(route.points, road_options(route, town))
    if plan == "route":
        return np.array([int(np.argmin(np.linalg.norm(route.points - wp[:2], axis=1))) for wp in route_waypoints])
    raise ValueError(f"target plan {plan!r}: expected one of {', '.join(PLANS)}")


def target_plan_points(route: RouteSpec, plan: str) -> np.ndarray:
    """(P, 2) world points of a route's target plan, as the world builds them for its agent: what a
    collected frame's target point is one of (its collection's recorded `target_plan`)."""
    town = load_town(route.town)
    dense = plan_route(town, route.waypoints, name=f"route {route.id}")
    return dense.points[plan_indices(dense, town, plan, np.asarray(route.waypoints))]


MATCH_DISTANCE = 0.05   # [m] a target point is one of the plan's points to within float rounding


def previous_plan_point(plan_points: np.ndarray, target: np.ndarray) -> np.ndarray | None:
    """The plan point before `target` (world frame; a target point is one of `plan_points`): with the
    target, the line of route the ego should be on, which one point alone does not give (it moves by
    the ego's offset plus its distance times the heading error). None when `target` is none of the
    plan's points, or its first (the route's start, which the target rule has always passed)."""
    gaps = np.linalg.norm(np.asarray(plan_points, float) - np.asarray(target, float)[:2], axis=1)
    j = int(np.argmin(gaps))
    return None if gaps[j] > MATCH_DISTANCE or j == 0 else np.asarray(plan_points[j - 1], float)


def previous_target_point(plan_points: np.ndarray, target: np.ndarray, position: np.ndarray,
                          heading: float) -> np.ndarray:
    """The plan point before an ego-frame target point (x forward, y left; the ego at `position`
    facing `heading`), in that ego frame: what a two-target-point network reads beside its target
    (ModelConfig.target_points), computed by this one rule for the world's observation and for a
    collected frame. The ego itself, (0, 0), where `previous_plan_point` finds none."""
    previous = previous_plan_point(plan_points, to_world(np.asarray(target, float), np.asarray(position, float), heading))
    return np.zeros(2) if previous is None else to_local(previous, np.asarray(position, float), heading)
