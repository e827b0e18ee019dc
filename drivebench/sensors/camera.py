"""The RGB panorama with pixel-aligned depth and semantics: three 60-degree pinhole cameras at yaw
+60, 0, -60 degrees (left, front, right), 1.3 m ahead of the vehicle centre at 2.3 m, joined
left|front|right (960 x 160) and centre-cropped to 704 x 160 (TransFuser's input).

Each pixel is a ray. The ground plane is hit analytically and textured from the town's label
raster (road, lane markings, stop lines; sidewalks, kerbs and every actor are boxes); vertical
boxes are hit with the shared prism caster, so occlusion is exact per pixel. Depth is planar
(along the camera's optical axis, as CARLA's depth camera), 1000 m for the sky. Weather and
daylight change only the RGB.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from drivebench.routing.weather import DAYLIGHTS, WEATHERS, Weather
from drivebench.sensors.labels import LANE_MARKING, ROAD as LABEL_ROAD, town_labels
from drivebench.sensors.prism_cast import first_hits
from drivebench.sensors.scene import ROAD, ROAD_LINE, UNLABELED, SceneBoxes

SKY_DEPTH = 1000.0  # [m]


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
    return {"az": az, "scale": scale, "rise": rise, "order": order, "f": np.array(f)}


@dataclass
class CameraFrame:
    rgb: np.ndarray        # (H, W, 3) uint8, RGB order
    depth: np.ndarray      # (H, W) float32 [m]
    semantics: np.ndarray  # (H, W) uint8, 7 classes


def render(spec: CameraSpec, boxes: SceneBoxes, town_name: str, ego_xy: np.ndarray, ego_heading: float,
           weather: Weather | None = None, seed: int = 0) -> CameraFrame:
    rays = pixel_rays(spec)
    az, scale, rise, order = rays["az"], rays["scale"], rays["rise"], rays["order"]
    c, s = np.cos(ego_heading), np.sin(ego_heading)
    cam = ego_xy + spec.mount_x * np.array([c, s])
    # boxes in the camera frame, nearest first within range
    rel = boxes.center - cam
    near = np.linalg.norm(rel, axis=1) < spec.max_range
    center = np.stack([rel[:, 0] * c + rel[:, 1] * s, -rel[:, 0] * s + rel[:, 1] * c], 1)[near]
    idx_map = np.flatnonzero(near)
    dist, hit = first_hits(center, boxes.heading[near] - ego_heading, boxes.length[near] / 2,
                           boxes.width[near] / 2, boxes.bottom[near] - spec.mount_z,
                           boxes.bottom[near] + boxes.height[near] - spec.mount_z,
                           az[order], rise, scale[order], full_circle=False)
    inv = np.empty_like(order)
    inv[order] = np.arange(len(order))
    dist, hit = dist[inv], hit[inv]                                   # (W, H) back in panorama order
    # the ground: horizontal distance where the ray meets z = 0
    with np.errstate(divide="ignore"):
        ground = np.where(rise[None, :] < 0, spec.mount_z * scale[:, None] / -rise[None, :], np.inf)
    on_ground = ground < dist
    h = np.minimum(dist, ground)
    sky = ~np.isfinite(h)
    depth = np.minimum(np.where(sky, SKY_DEPTH, h / scale[:, None]), SKY_DEPTH).T.astype(np.float32)  # planar
    # ground texture from the label raster
    raster = town_labels(town_name, 8.0)
    wa = az[:, None] + ego_heading
    valid = on_ground & np.isfinite(ground)
    g = np.where(valid, ground, 0.0)
    gx = cam[0] + g * np.cos(wa)
    gy = cam[1] + g * np.sin(wa)
    px = np.clip(((gx - raster.x0) * raster.scale).astype(int), 0, raster.image.shape[1] - 1)
    py = np.clip(((raster.y1 - gy) * raster.scale).astype(int), 0, raster.image.shape[0] - 1)
    ground_label = np.where(valid, raster.image[py, px], 0)
    sem = np.full(h.shape, UNLABELED, np.uint8)
    sem[valid & (ground_label == LABEL_ROAD)] = ROAD
    sem[valid & (ground_label == LANE_MARKING)] = ROAD_LINE
    box_hit = (hit >= 0) & ~on_ground
    hit_idx = idx_map[np.where(box_hit, hit, 0)]
    sem[box_hit] = boxes.label[hit_idx[box_hit]]
    rgb = _shade(spec, boxes, hit_idx, box_hit, valid, ground_label, sky, wa, rays, ego_heading, dist)
    rgb = _weather(rgb, depth.T, sky, valid & (ground_label != 0), weather, seed)
    return CameraFrame(np.ascontiguousarray(rgb.transpose(1, 0, 2)[:, :, ::-1]), depth, sem.T.copy())


GROUND_BGR = {0: (60, 105, 75), 1: (72, 72, 72), 2: (225, 225, 225)}  # terrain, road, marking


def _shade(spec, boxes, hit_idx, box_hit, ground_ok, ground_label, sky, wa, rays, heading, dist) -> np.ndarray:
    """Colours before weather: ground texture, sky gradient, boxes lit by the face they show."""
    W, H = sky.shape
    img = np.zeros((W, H, 3), np.float32)
    for label, color in GROUND_BGR.items():
        img[ground_ok & (ground_label == label)] = color
    img[~ground_ok & ~box_hit & ~sky] = GROUND_BGR[0]
    # sky: brighter towards the horizon
    t = np.clip(rays["rise"] / rays["rise"].max(), 0, 1)[None, :, None]
    sky_col = (235 * (1 - t) + 200 * t, 215 * (1 - t) + 160 * t, 190 * (1 - t) + 110 * t)
    sky_img = np.concatenate([np.broadcast_to(c, (W, H, 1)) for c in sky_col], 2)
    img = np.where(sky[..., None], sky_img, img)
    # boxes: their colour, lit by face (top faces brightest, sides by their normal's angle to the sun)
    if box_hit.any():
        cols = boxes.color[hit_idx].astype(np.float32)
        z_hit = rays["rise"][None, :] / rays["scale"][:, None] * dist + spec.mount_z
        top = np.abs(z_hit - (boxes.bottom + boxes.height)[hit_idx]) < 1e-3
        yaw = boxes.heading[hit_idx] - heading
        rel_dir = wa - heading - yaw                                    # ray azimuth in the box frame
        facing = np.abs(np.cos(rel_dir)) > np.abs(np.sin(rel_dir))      # hit an end face (else a side)
        light = np.where(top, 1.1, np.where(facing, 0.85, 0.65))
        img = np.where(box_hit[..., None], cols * light[..., None], img)
    return img


def _weather(img: np.ndarray, depth: np.ndarray, sky: np.ndarray, road: np.ndarray, weather: Weather | None,
             seed: int) -> np.ndarray:
    """Light level and colour by daylight, distance haze, rain darkening and streaks, wet-road sheen,
    headlights at night. Deterministic per seed; depth and semantics are never touched."""
    if weather is None:
        return np.clip(img, 0, 255).astype(np.uint8)
    cloud, rain, deposits, _ = WEATHERS[weather.weather]
    sun = DAYLIGHTS[weather.daylight]
    level = np.interp(sun, [-80, 0, 5, 15, 35, 75], [0.18, 0.45, 0.55, 0.7, 0.9, 1.0]) * (1 - 0.25 * cloud / 100)
    tint = np.array([1.0, 1.0, 1.0])
    if weather.daylight in ("Dawn", "Sunset", "Twilight"):
        tint = np.array([0.85, 0.95, 1.15])  # BGR: warmer
    out = img * level * tint
    W, H = depth.shape
    if weather.daylight == "Night":  # headlights on the road ahead, and a darker sky
        front = np.zeros((W, 1), np.float32)
        front[W // 2 - 160:W // 2 + 160] = 1.0
        out += img * 0.9 * front[..., None] * np.exp(-depth / 18.0)[..., None] * (~sky)[..., None]
        out = np.where(sky[..., None], out * 0.4, out)
    visibility = 600.0 / (1 + rain / 10 + cloud / 100)
    haze = (1 - np.exp(-np.minimum(depth, 1000.0) / visibility))[..., None]
    fog = np.array([190, 190, 185]) * level
    out = out * (1 - haze) + fog * haze
    if deposits > 0:  # wet road: darker, with a sheen along the road
        wet = road[..., None] * (deposits / 100)
        out = out * (1 - 0.25 * wet) + wet * 25 * np.exp(-depth / 40.0)[..., None]
    if rain > 0:
        rng = np.random.default_rng(seed)
        streaks = rng.random((W, H)) < rain / 2500.0
        length = 6
        mask = np.zeros((W, H), bool)
        for k in range(length):
            mask[:, k:] |= streaks[:, :H - k] if k else streaks
        out = np.where(mask[..., None], out * 0.7 + 70, out)
    return np.clip(out, 0, 255).astype(np.uint8)
