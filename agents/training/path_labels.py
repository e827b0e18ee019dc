"""Labels of the path-and-speed plan (`--plan path`, agents/models/path_plan.py), from what a route's
archive already holds: no re-collection.

- **Path**: points every PATH_SPACING metres of arc length along the trajectory the expert actually
  drove from the frame on, in the frame's ego frame (x forward, y left). That trajectory is known
  without a gap over the run of consecutive kept frames the frame belongs to (their poses, 0.5 s
  apart) and then the last one's own four waypoints (2 s more). Frames are dropped around a recovery
  burst (collect.py), so a run ends there: the steering noise is not the expert's, and its path is not
  a label. Points beyond what is known (a route's end, a burst) are masked out.
- **Target speed**: the speed TransFuser's controller reads from the expert's waypoints, 2 |wp1 - wp0|
  [m/s] (the mean speed from 0.5 to 1.0 s), so that the plan's speed channel has the waypoint plan's
  target and an arm differs from it in the representation only.

Between the 2 Hz poses the path is their chord: about 0.05 m inside a 10 m radius turn at 4 m/s.
"""
from __future__ import annotations

import numpy as np

from agents.driving.controller import desired_speed
from agents.models.path_plan import PATH_POINTS, PATH_SPACING
from drivebench.world.geometry import to_local, to_world


def runs_of(steps: np.ndarray, every: int) -> np.ndarray:
    """Per frame, the index of the last frame of its run of consecutive kept frames (`every` agent
    steps apart)."""
    n = len(steps)
    last = np.arange(n)
    for i in range(n - 2, -1, -1):
        if steps[i + 1] - steps[i] == every:
            last[i] = last[i + 1]
    return last


def along(polyline: np.ndarray, distances: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points of a polyline at arc lengths `distances` from its first point, and whether each is
    within its length (points beyond it: the last point)."""
    seg = np.linalg.norm(np.diff(polyline, axis=0), axis=1)
    keep = np.concatenate([[True], seg > 1e-6])            # standing: repeated points add no length
    pts, arc = polyline[keep], np.concatenate([[0.0], np.cumsum(seg[seg > 1e-6])])
    inside = distances <= arc[-1] + 1e-9
    if len(pts) == 1:
        return np.repeat(pts, len(distances), axis=0), inside & (distances <= 0)
    xy = np.stack([np.interp(distances, arc, pts[:, k]) for k in range(2)], axis=1)
    return xy, inside


def route_paths(poses: np.ndarray, waypoints: np.ndarray, steps: np.ndarray, every: int,
                points: int = PATH_POINTS, spacing: float = PATH_SPACING) -> tuple[np.ndarray, np.ndarray]:
    """Path labels (N, points, 2) and their mask (N, points) of one route's kept frames, from their
    poses (N, 3: x, y, heading in the world), their waypoint labels (N, 4, 2, ego frame) and agent
    steps (N,), `every` agent steps between kept frames."""
    n = len(poses)
    paths = np.zeros((n, points, 2), np.float32)
    masks = np.zeros((n, points), bool)
    if not n:
        return paths, masks
    last = runs_of(np.asarray(steps), every)
    distances = spacing * np.arange(1, points + 1)
    for i in range(n):
        j = last[i]
        x, y, h = poses[j]
        tail = to_local(to_world(waypoints[j], np.array([x, y]), float(h)), poses[i, :2], float(poses[i, 2]))
        driven = to_local(poses[i:j + 1, :2], poses[i, :2], float(poses[i, 2]))
        xy, inside = along(np.concatenate([driven, tail]), distances)
        paths[i], masks[i] = xy, inside
    return paths, masks


def target_speeds(waypoints: np.ndarray) -> np.ndarray:
    """(N,) the expert's target speed [m/s] of each frame: TransFuser's desired speed of its labels."""
    return desired_speed(waypoints).astype(np.float32)
