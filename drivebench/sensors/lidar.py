"""A rotating LiDAR ray-cast against the ground plane and vertical boxes, with correct occlusion.

Boxes are vertical prisms, so a ray's horizontal entry/exit of a footprint is the same for all
channels; each beam then hits where its height band [bottom, top] overlaps that interval. Only
(column, box) pairs whose azimuth spans meet are tested, and the nearest hit per ray is a
grouped minimum, so no Python runs per ray.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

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


@lru_cache(maxsize=8)
def ray_table(spec: LidarSpec) -> dict[str, np.ndarray]:
    """Per-spec constants: azimuths (sensor frame), beam slopes, ground-hit and range distances."""
    az = -np.pi + (np.arange(spec.columns) + 0.5) * (2 * np.pi / spec.columns)
    elev = np.radians(np.linspace(spec.upper_fov, spec.lower_fov, spec.channels))
    slope = np.tan(elev)                                                  # dz per horizontal metre
    with np.errstate(divide="ignore"):
        ground = np.where(slope < 0, spec.mount_z / -slope, np.inf)
    t_max = spec.range * np.cos(elev)                                     # horizontal reach
    return {"az": az, "cos": np.cos(az), "sin": np.sin(az), "slope": slope,
            "ground": np.where(ground <= t_max, ground, np.inf), "t_max": t_max}


def cast(spec: LidarSpec, boxes: SceneBoxes, ego_xy: np.ndarray, ego_heading: float) -> np.ndarray:
    """Points (N, 3) in the ego frame (x forward, y left, z up from the ground)."""
    rays = ray_table(spec)
    sensor = ego_xy + spec.mount_x * np.array([np.cos(ego_heading), np.sin(ego_heading)])
    best = np.broadcast_to(rays["ground"], (spec.columns, spec.channels))
    if len(boxes):
        best = np.minimum(best, _box_hits(spec, boxes, sensor, ego_heading, rays["az"], rays["slope"]))
    col, ch = np.nonzero(best <= rays["t_max"][None])
    t = best[col, ch]
    z = np.maximum(spec.mount_z + t * rays["slope"][ch], 0.0)  # ground hits sit exactly on the ground
    return np.stack([t * rays["cos"][col] + spec.mount_x, t * rays["sin"][col], z], 1)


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
    # channels that can hit each (column, box) pair: the beam must be inside [bottom, top] somewhere
    # in [t_in, t_out]. Slopes fall with the channel index, so the candidates form one index range.
    z0 = b.bottom[k] - spec.mount_z
    z1 = b.bottom[k] + b.height[k] - spec.mount_z
    t_far = np.maximum(t_out, 1e-6)
    t_near = np.maximum(t_in, 1e-6)
    s_hi = np.maximum(z1 / t_near, z1 / t_far)   # steepest upward slope still under the top
    s_lo = np.minimum(z0 / t_near, z0 / t_far)   # steepest downward slope not yet below the bottom
    desc = -slope                                  # ascending, for searchsorted
    k_first = np.searchsorted(desc, -s_hi, side="left")
    k_last = np.searchsorted(desc, -s_lo, side="right")
    n = np.maximum(k_last - k_first, 0)
    rep = np.repeat(np.arange(len(col)), n)
    ch = np.repeat(k_first, n) + (np.arange(len(rep)) - np.repeat(np.cumsum(n) - n, n))
    sl = slope[ch]
    za, zb = z0[rep], z1[rep]
    with np.errstate(divide="ignore", invalid="ignore"):
        lo_t = np.where(sl > 0, za / sl, np.where(sl < 0, zb / sl, np.where(za <= 0, -np.inf, np.inf)))
        hi_t = np.where(sl > 0, zb / sl, np.where(sl < 0, za / sl, np.where(zb >= 0, np.inf, -np.inf)))
    t_hit = np.maximum(t_in[rep], lo_t)
    good = t_hit <= np.minimum(t_out[rep], hi_t)
    flat = col[rep[good]] * len(slope) + ch[good]
    out = np.full(spec.columns * len(slope), np.inf)
    if len(flat):
        order = np.argsort(flat, kind="stable")
        flat, vals = flat[order], t_hit[good][order]
        starts = np.flatnonzero(np.r_[True, flat[1:] != flat[:-1]])
        out[flat[starts]] = np.minimum.reduceat(vals, starts)
    out = out.reshape(spec.columns, len(slope))
    return out
