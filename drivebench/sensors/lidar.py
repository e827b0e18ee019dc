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
from numba import njit

from drivebench.sensors.prism_cast import first_hits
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
    """Points (N, 3) in the ego frame (x forward, y left, z up from the ground), column by column."""
    rays = ray_table(spec)
    sensor = ego_xy + spec.mount_x * np.array([np.cos(ego_heading), np.sin(ego_heading)])
    if len(boxes):
        hits = _box_hits(spec, boxes, sensor, ego_heading, rays["az"], rays["slope"])
    else:
        hits = np.full((spec.columns, spec.channels), np.inf)
    out = np.empty((spec.columns * spec.channels, 3))
    n = _points(hits, rays["ground"], rays["t_max"], rays["cos"], rays["sin"], rays["slope"], spec.mount_x,
                spec.mount_z, out)
    return out[:n]


@njit(cache=True)
def _points(hits, ground, t_max, cos, sin, slope, mount_x, mount_z, out):
    """The nearest of box and ground per ray, within range, as ego-frame points; returns the count."""
    n = 0
    for col in range(hits.shape[0]):
        for ch in range(hits.shape[1]):
            t = min(hits[col, ch], ground[ch])
            if t <= t_max[ch]:
                out[n, 0] = t * cos[col] + mount_x
                out[n, 1] = t * sin[col]
                out[n, 2] = max(mount_z + t * slope[ch], 0.0)  # ground hits sit exactly on the ground
                n += 1
    return n


def _box_hits(spec: LidarSpec, b: SceneBoxes, sensor: np.ndarray, heading: float, az: np.ndarray,
              slope: np.ndarray) -> np.ndarray:
    c, s = np.cos(heading), np.sin(heading)
    rel = b.center - sensor
    center = np.stack([rel[:, 0] * c + rel[:, 1] * s, -rel[:, 0] * s + rel[:, 1] * c], 1)  # sensor frame
    dist, _ = first_hits(center, b.heading - heading, b.length / 2, b.width / 2, b.bottom - spec.mount_z,
                         b.bottom + b.height - spec.mount_z, az, slope)
    return dist
