"""What the expert must stop for, as distances along its route: leaders, walkers, signals, yields.

All inputs are the privileged observation (world coordinates) and the town map;
all outputs are (distance along the route to the stop point [m], speed of what is there [m/s]).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivebench.routing.planner import DenseRoute
from drivebench.world.actor_tables import VehicleColumn as V
from drivebench.world.geometry import box_corners, boxes_overlap, to_local
from drivebench.world.right_of_way import YieldRule
from drivebench.world.town_model import Town

CORRIDOR_MARGIN = 0.5     # [m] added to half-widths when deciding what is in our way
PREDICTION_TIME = 1.5     # [s] crossing actors are also checked where they will be
YIELD_MARGIN = 1.0        # [m] the expert waits for a little more room than NPCs need at yield gates


@dataclass(frozen=True)
class Obstacle:
    distance: float   # [m] along the route from the ego's centre to where its centre must stop
    speed: float      # [m/s] along the route
    reason: str


def route_window(route: DenseRoute, progress: int, horizon: int) -> tuple[np.ndarray, np.ndarray]:
    end = min(progress + horizon, len(route.points))
    return route.points[progress:end], route.headings[progress:end]


def actors_in_corridor(route: DenseRoute, progress: int, xy: np.ndarray, heading: np.ndarray,
                       speed: np.ndarray, half_width: np.ndarray, ego_half_width: float,
                       horizon: int = 60, times: tuple[float, ...] = (0.0, PREDICTION_TIME)
                       ) -> list[tuple[float, float, int]]:
    """Actors whose footprint, now or at the predicted `times` [s], lies on the route ahead.

    Returns (index offset along the route, its current speed along the route, actor row)."""
    pts, hds = route_window(route, progress, horizon)
    if len(pts) < 2 or len(xy) == 0:
        return []
    out = []
    forward = np.array([np.cos(hds[0]), np.sin(hds[0])])
    reach = half_width + ego_half_width + CORRIDOR_MARGIN
    # our follower (behind us now, in our lane) is not predicted through us: it brakes for us
    lateral_now = np.abs((xy - pts[0]) @ np.array([-forward[1], forward[0]]))
    follower = ((xy - pts[0]) @ forward <= 0) & (lateral_now < reach)
    for t in times:
        pos = xy + t * speed[:, None] * np.stack([np.cos(heading), np.sin(heading)], 1)
        d = np.linalg.norm(pos[:, None, :] - pts[None], axis=2)   # (N, W)
        k = d.argmin(1)
        lat = d[np.arange(len(xy)), k]
        inside = lat < reach
        ahead = (pos - pts[0]) @ forward > 0
        inside &= ahead & ~follower
        for i in np.flatnonzero(inside):
            along = speed[i] * np.cos(heading[i] - hds[k[i]])
            out.append((float(k[i]), float(along), int(i)))  # a car about to cut in is followed, not braked for
    return out


def yield_conflict(town: Town, connector: int, vehicles: np.ndarray,
                   rule: YieldRule = YieldRule().with_margin(YIELD_MARGIN)) -> bool:
    """The NPCs' yield rule (`right_of_way.YieldRule`, with the expert's margin) on the privileged
    vehicle table: each vehicle is placed on the lanes it overlaps."""
    lanes, length = town.lanes, town.table.length
    if not lanes[connector].yield_to:
        return False
    chain = {p: 0.0 for p in lanes[connector].yield_to}
    for p in lanes[connector].yield_to:
        for q in lanes[p].predecessors:
            chain[q] = length[p]
    out_lane = lanes[connector].successors[0]
    rears, distances, speeds = [], [], []
    for row in vehicles:
        for uid, s, _, _ in town.table.project(row[V.X:V.Y + 1], row[V.HEADING], radius=3.0,
                                               max_angle=np.radians(60)):
            if uid == out_lane:
                rears.append(s - row[V.LENGTH] / 2)
            if uid in chain:
                distances.append(length[uid] - s + chain[uid])
                speeds.append(row[V.SPEED])
    return rule.must_yield(rears, distances, speeds)


def swept_conflict(route: DenseRoute, progress: int, speed: float, ego_length: float, ego_width: float,
                   xy: np.ndarray, heading: np.ndarray, speed_v: np.ndarray, length: np.ndarray,
                   width: np.ndarray, ego_xy: np.ndarray, ego_heading: float,
                   times: tuple[float, ...] = (0.5, 1.0), margin: float = 0.4) -> bool:
    """Whether our footprint, carried along the route for `times` seconds at the current speed,
    would overlap a vehicle (constant velocity) that is not behind us."""
    if len(xy) == 0:
        return False
    rel = to_local(xy, ego_xy, ego_heading)
    keep = (rel[:, 0] > -1.0) & (np.linalg.norm(rel, axis=1) < 30.0)
    if not keep.any():
        return False
    xy, heading, speed_v, length, width = xy[keep], heading[keep], speed_v[keep], length[keep], width[keep]
    for t in times:
        k = min(progress + int(round(max(speed, 1.0) * t)), len(route.points) - 1)
        ego = box_corners(route.points[k], route.headings[k], ego_length + margin, ego_width + margin)[0]
        pos = xy + t * speed_v[:, None] * np.stack([np.cos(heading), np.sin(heading)], 1)
        if boxes_overlap(ego, box_corners(pos, heading, length, width)).any():
            return True
    return False
