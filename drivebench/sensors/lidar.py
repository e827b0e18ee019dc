"""A rotating LiDAR ray-cast against the ground plane and vertical boxes, with correct occlusion.

Boxes are vertical prisms, so a ray's horizontal entry/exit of a footprint is the same for all
channels; each beam then hits where its height band [bottom, top] overlaps that interval. Only
(column, box) pairs whose azimuth spans meet are tested, and the nearest hit per ray is a
grouped minimum, so no Python runs per ray.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivebench.sensors.scene import SceneBoxes


@dataclass(frozen=True)
class LidarSpec:
    channels: int = 64
    columns: int = 1024               # azimuth steps per full sweep (one sweep per agent step)
    upper_fov: float = 10.0           # [deg]
    lower_fov: float = -30.0          # [deg]
    range: float = 85.0               # [m]
    mount_x: float = 1.3              # [m] ahead of the vehicle centre
    mount_z: float = 2.5              # [m] above the ground


def cast(spec: LidarSpec, boxes: SceneBoxes, ego_xy: np.ndarray, ego_heading: float) -> np.ndarray:
    """Points (N, 3) in the ego frame (x forward, y left, z up from the ground)."""
    c, s = np.cos(ego_heading), np.sin(ego_heading)
    sensor = ego_xy + spec.mount_x * np.array([c, s])
    az = -np.pi + (np.arange(spec.columns) + 0.5) * (2 * np.pi / spec.columns)   # sensor frame
    elev = np.radians(np.linspace(spec.upper_fov, spec.lower_fov, spec.channels))
    slope = np.tan(elev)                                                           # dz per horizontal m
    t_max = spec.range * np.cos(elev)                                              # horizontal reach
    with np.errstate(divide="ignore"):
        ground = np.where(slope < 0, spec.mount_z / -slope, np.inf)
    best = np.broadcast_to(np.minimum(ground, np.inf), (spec.columns, spec.channels)).copy()
    if len(boxes):
        best = np.minimum(best, _box_hits(spec, boxes, sensor, ego_heading, az, slope))
    hit = best <= t_max[None]
    col, ch = np.nonzero(hit)
    t = best[col, ch]
    local = np.stack([t * np.cos(az[col]) + spec.mount_x, t * np.sin(az[col]), spec.mount_z + t * slope[ch]], 1)
    local[:, 2] = np.maximum(local[:, 2], 0.0)  # ground hits sit exactly on the ground
    return local


def _box_hits(spec: LidarSpec, b: SceneBoxes, sensor: np.ndarray, heading: float, az: np.ndarray,
              slope: np.ndarray) -> np.ndarray:
    c, s = np.cos(heading), np.sin(heading)
    rel = b.center - sensor
    center = np.stack([rel[:, 0] * c + rel[:, 1] * s, -rel[:, 0] * s + rel[:, 1] * c], 1)  # sensor frame
    yaw = b.heading - heading
    hl, hw = b.length / 2, b.width / 2
    # azimuth span of each footprint
    cy, sy = np.cos(yaw), np.sin(yaw)
    corners = np.stack([center + np.stack([sx * hl * cy - sw * hw * sy, sx * hl * sy + sw * hw * cy], 1)
                        for sx, sw in ((1, 1), (-1, 1), (-1, -1), (1, -1))], 1)       # (B, 4, 2)
    mid = np.arctan2(center[:, 1], center[:, 0])
    da = np.angle(np.exp(1j * (np.arctan2(corners[..., 1], corners[..., 0]) - mid[:, None])))
    lo, hi = mid + da.min(1), mid + da.max(1)
    local = np.stack([center[:, 0] * cy + center[:, 1] * sy, -center[:, 0] * sy + center[:, 1] * cy], 1)
    inside = (np.abs(local[:, 0]) <= hl) & (np.abs(local[:, 1]) <= hw)               # sensor within footprint
    step = 2 * np.pi / spec.columns
    first = np.floor((lo + np.pi) / step).astype(int)
    count = np.where(inside, spec.columns, np.ceil((hi + np.pi) / step).astype(int) - first + 1)
    count = np.clip(count, 0, spec.columns)
    box_of = np.repeat(np.arange(len(b)), count)
    offsets = np.arange(len(box_of)) - np.repeat(np.cumsum(count) - count, count)
    col = (np.repeat(np.where(inside, 0, first), count) + offsets) % spec.columns
    # slab test in each box frame; the ray starts at the sensor (origin)
    k = box_of
    dx, dy = np.cos(az[col] - yaw[k]), np.sin(az[col] - yaw[k])
    ox, oy = -local[k, 0], -local[k, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        tx1, tx2 = (-hl[k] - ox) / dx, (hl[k] - ox) / dx
        ty1, ty2 = (-hw[k] - oy) / dy, (hw[k] - oy) / dy
    t_in = np.maximum(np.maximum(np.minimum(tx1, tx2), np.minimum(ty1, ty2)), 0.0)
    t_out = np.minimum(np.maximum(tx1, tx2), np.maximum(ty1, ty2))
    ok = t_in <= t_out
    col, k, t_in, t_out = col[ok], k[ok], t_in[ok], t_out[ok]
    # vertical band of each beam inside [bottom, top]
    z0 = b.bottom[k][:, None] - spec.mount_z
    z1 = (b.bottom[k] + b.height[k])[:, None] - spec.mount_z
    sl = slope[None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        a, c2 = z0 / sl, z1 / sl
        lo_t = np.where(sl > 0, a, np.where(sl < 0, c2, np.where(z0 <= 0, -np.inf, np.inf)))
        hi_t = np.where(sl > 0, c2, np.where(sl < 0, a, np.where(z1 >= 0, np.inf, -np.inf)))
    t_hit = np.maximum(t_in[:, None], lo_t)
    t_hit = np.where(t_hit <= np.minimum(t_out[:, None], hi_t), t_hit, np.inf)        # (P, K)
    out = np.full((spec.columns, len(slope)), np.inf)
    if len(col):
        order = np.argsort(col, kind="stable")
        col, t_hit = col[order], t_hit[order]
        starts = np.flatnonzero(np.r_[True, col[1:] != col[:-1]])
        out[col[starts]] = np.minimum.reduceat(t_hit, starts, axis=0)
    return out
