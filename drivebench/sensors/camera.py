"""The RGB panorama with pixel-aligned depth and semantics: three 60-degree pinhole cameras at yaw
+60, 0, -60 degrees (left, front, right), 1.3 m ahead of the vehicle centre at 2.3 m, joined
left|front|right (960 x 160) and centre-cropped to 704 x 160 (TransFuser's input).

Each pixel is a ray. Vertical boxes (vehicles, walkers, sidewalks with their kerbs, buildings,
poles, signs, barriers) are hit with the shared prism caster, so occlusion is exact per pixel; the
ground plane is hit analytically and textured from the town's paint raster (asphalt, white and
yellow markings, stop lines, crosswalks, terrain). `shading.shade` colours the pixels. Depth is
planar (along the camera's optical axis, as CARLA's depth camera), 1000 m for the sky. Weather
and daylight change only the RGB.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from drivebench.routing.weather import Weather
from drivebench.sensors.ground_paint import LIGHT_SCALE, town_paint
from drivebench.sensors.prism_cast import first_hits
from drivebench.sensors.scene import SIGN_PLATE, SceneBoxes, within
from drivebench.sensors.shading import SKY_DEPTH, lighting, shade

__all__ = ["SKY_DEPTH", "CameraFrame", "CameraSpec", "pixel_rays", "render"]  # SKY_DEPTH: the sky's depth


@dataclass(frozen=True)
class CameraSpec:
    width: int = 320             # per camera, after TransFuser's 320 x 160 crop of 960 x 480 at 120 degrees
    height: int = 160
    fov: float = 60.0            # [deg] horizontal, per camera
    yaws: tuple[float, ...] = (60.0, 0.0, -60.0)  # [deg] left, front, right (counter-clockwise positive)
    crop: int = 704              # [px] centre crop of the joined panorama
    mount_x: float = 1.3         # [m]
    mount_z: float = 2.3         # [m]
    max_range: float = 120.0     # [m] boxes farther than this are not drawn


@lru_cache(maxsize=4)
def pixel_rays(spec: CameraSpec) -> dict[str, np.ndarray]:
    """Per panorama column: azimuth (ego frame), horizontal scale s = |(1, a)|, column order;
    per row: rise b = (cy - v) / f. A pixel ray is (1, a, b) in its camera's frame."""
    f = (spec.width / 2) / np.tan(np.radians(spec.fov / 2))
    u = np.arange(spec.width) + 0.5
    a = (spec.width / 2 - u) / f
    az = np.concatenate([np.radians(y) + np.arctan(a) for y in spec.yaws])
    scale = np.tile(np.sqrt(1 + a * a), len(spec.yaws))
    start = (len(az) - spec.crop) // 2
    az, scale = az[start:start + spec.crop], scale[start:start + spec.crop]
    rise = (spec.height / 2 - (np.arange(spec.height) + 0.5)) / f
    order = np.argsort(az)  # the caster wants increasing azimuth
    sorted_col = np.empty_like(order)
    sorted_col[order] = np.arange(len(order))
    # the ego's headlights light a cone ahead (full inside +-20 degrees, none beyond +-35)
    headlight_cols = np.clip((np.radians(35) - np.abs(az)) / np.radians(15), 0.0, 1.0)
    return {"az": az, "scale": scale, "rise": rise, "order": order, "sorted_col": sorted_col, "f": np.array(f),
            "cos_az": np.cos(az), "sin_az": np.sin(az), "headlight_cols": headlight_cols}


@dataclass
class CameraFrame:
    rgb: np.ndarray        # (H, W, 3) uint8, RGB order
    depth: np.ndarray      # (H, W) float32 [m]
    semantics: np.ndarray  # (H, W) uint8, 7 classes


def render(spec: CameraSpec, boxes: SceneBoxes, town_name: str, ego_xy: np.ndarray, ego_heading: float,
           weather: Weather | None = None, seed: int = 0) -> CameraFrame:
    """One panorama of the scene from the ego's camera rig (weather None: Cloudy Noon)."""
    rays = pixel_rays(spec)
    az, scale, rise, order = rays["az"], rays["scale"], rays["rise"], rays["order"]
    c, s = np.cos(ego_heading), np.sin(ego_heading)
    cam = np.asarray(ego_xy, float) + spec.mount_x * np.array([c, s])
    # boxes in the camera frame, within range
    rel = boxes.center - cam
    near = np.flatnonzero(within(boxes, cam, spec.max_range))
    rel = rel[near]
    center = np.ascontiguousarray(np.stack([rel[:, 0] * c + rel[:, 1] * s, -rel[:, 0] * s + rel[:, 1] * c], 1))
    yaw = boxes.heading[near] - ego_heading
    hl, hw = boxes.length[near] / 2, boxes.width[near] / 2
    z0, z1 = boxes.bottom[near] - spec.mount_z, boxes.bottom[near] + boxes.height[near] - spec.mount_z
    material = np.zeros(len(near), np.int64) if boxes.material is None else boxes.material[near].astype(np.int64)
    color = np.full((len(near), 3), 128.0) if boxes.color is None else boxes.color[near].astype(np.float64)
    dist, index = first_hits(center, yaw, hl, hw, z0, z1, az[order], rise, scale[order], full_circle=False,
                             octagon=material == SIGN_PLATE)
    paint, light = town_paint(town_name), lighting(weather)
    sun = light.sun
    sun_cam = np.array([sun[0] * c + sun[1] * s, -sun[0] * s + sun[1] * c, sun[2]])
    H, W = spec.height, spec.crop
    rgb, depth, sem = np.empty((H, W, 3), np.uint8), np.empty((H, W), np.float32), np.empty((H, W), np.uint8)
    shade(dist, index, rays["sorted_col"], rays["cos_az"], rays["sin_az"], np.cos(az + ego_heading),
          np.sin(az + ego_heading), scale, rise, spec.mount_z, cam[0], cam[1],
          center[:, 0].copy(), center[:, 1].copy(), np.cos(yaw), np.sin(yaw), hl, hw, z0, z1, color, material,
          boxes.label[near].astype(np.int64), paint.image, paint.x0, paint.y1, paint.scale, paint.light, LIGHT_SCALE,
          light.scalars, light.tint, sun_cam, light.sky_top, light.sky_horizon, light.fog, light.haze,
          light.headlight, light.sheen, rays["headlight_cols"], int(seed), rgb, depth, sem)
    return CameraFrame(rgb, depth, sem)
