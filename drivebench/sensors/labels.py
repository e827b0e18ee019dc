"""Privileged training labels from the world: the BEV semantic map on the LiDAR grid (0 other,
1 road, 2 lane marking) and the object list in the ego frame (for CenterNet targets)."""
from __future__ import annotations

import cv2
import numpy as np

from drivebench.sensors.bev import BevSpec
from drivebench.sensors.ground_paint import PAINT_TO_BEV, TERRAIN, town_paint
from drivebench.world.actor_tables import VehicleColumn as V
from drivebench.world.actor_tables import WalkerColumn as W
from drivebench.world.world import World

OTHER, ROAD, LANE_MARKING = 0, 1, 2  # BEV classes


Pose = tuple[np.ndarray, float]   # (x, y) [m] and heading [rad] in the world frame


def ego_pose(world: World, pose: Pose | None = None) -> Pose:
    """`pose`, or the ego's own: labels may be taken from a pose beside the ego (view shifts)."""
    return (world.ego.position, world.ego.heading) if pose is None else (np.asarray(pose[0], float), float(pose[1]))


def bev_semantics(world: World, spec: BevSpec = BevSpec(), pose: Pose | None = None) -> np.ndarray:
    """(H, W) uint8 labels on the LiDAR BEV grid (row 0 = 32 m ahead, column 0 = 16 m left) around the
    ego, or around `pose`."""
    raster = town_paint(world.town.name, spec.pixels_per_meter)
    h, w = spec.size
    (ex, ey), heading = ego_pose(world, pose)
    c, s = np.cos(heading), np.sin(heading)
    k = spec.pixels_per_meter
    # BEV pixel (col, row) -> ego (x, y) = ((h - 0.5 - row) / k, half_width - (col + 0.5) / k) -> world -> raster
    ax = np.array([[0.0, -1.0 / k, (h - 0.5) / k], [-1.0 / k, 0.0, spec.half_width - 0.5 / k]])  # ego from bev
    rot = np.array([[c, -s, ex], [s, c, ey]])                                                    # world from ego
    ras = np.array([[raster.scale, 0.0, -raster.x0 * raster.scale], [0.0, -raster.scale, raster.y1 * raster.scale]])
    m = ras @ np.vstack([rot, [0, 0, 1]]) @ np.vstack([ax, [0, 0, 1]])
    return PAINT_TO_BEV[_warp(raster.image, m[:2], (w, h))]


def _warp(image: np.ndarray, bev_to_raster: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Sample `image` at raster = M @ (col, row, 1) for every BEV pixel (nearest neighbour)."""
    return cv2.warpAffine(image, bev_to_raster, size, flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP,
                          borderMode=cv2.BORDER_CONSTANT, borderValue=TERRAIN)


OBJECT_COLUMNS = ("class", "x", "y", "length", "width", "height", "yaw", "speed", "braking")


def object_list(world: World, radius: float = 50.0, pose: Pose | None = None) -> np.ndarray:
    """(N, 9) vehicles (class 1) and walkers (class 4) in the ego frame (or `pose`'s): centre, extent,
    yaw, speed, braking. Those within `radius` of the ego are listed."""
    near = world.actors_near(radius)
    position, heading = ego_pose(world, pose)
    rows = []
    for cls, table in ((1, near["vehicles"]), (4, near["walkers"])):
        for r in table:  # X, Y, HEADING and SPEED are the same columns in both tables
            rel = r[V.X:V.Y + 1] - position
            x = rel[0] * np.cos(heading) + rel[1] * np.sin(heading)
            y = -rel[0] * np.sin(heading) + rel[1] * np.cos(heading)
            yaw = (r[V.HEADING] - heading + np.pi) % (2 * np.pi) - np.pi
            if cls == 1:
                rows.append([cls, x, y, r[V.LENGTH], r[V.WIDTH], r[V.HEIGHT], yaw, r[V.SPEED], r[V.BRAKING]])
            else:
                rows.append([cls, x, y, 0.6, 0.6, 1.8, yaw, r[W.SPEED], 0.0])
    return np.array(rows, dtype=np.float32).reshape(-1, len(OBJECT_COLUMNS))
