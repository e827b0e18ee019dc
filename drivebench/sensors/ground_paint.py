"""What is painted on a town's ground, as a raster: terrain, asphalt, white and yellow markings
(solid road edges, dashed lane dividers, double yellow centre lines, stop lines, zebra crosswalks),
and the pools of light the street lamps cast at night.

The camera textures the ground from it; the privileged BEV semantic labels are read from it too
(`PAINT_TO_BEV`), so pictures and labels cannot disagree. Built once per town and cached.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import cv2
import numpy as np

from drivebench.world.town_model import Town
from drivebench.world.towns import load_town

TERRAIN, ASPHALT, WHITE, YELLOW = 0, 1, 2, 3
PAINT_TO_BEV = np.array([0, 1, 2, 2], np.uint8)  # -> BEV labels other / road / lane marking
MARKING_WIDTH = 0.15     # [m]
STOP_LINE_WIDTH = 0.4    # [m]
DASH, GAP = 3.0, 6.0     # [m] of a dashed lane divider
STRIPE = 0.5             # [m] zebra stripe and gap
LAMP_REACH = 9.0         # [m] radius of a street lamp's pool of light
LIGHT_SCALE = 1.0        # [px/m] of the light map


@dataclass(frozen=True)
class GroundPaint:
    """North-up rasters of one town: world (x, y) -> pixel ((x - x0) * scale, (y1 - y) * scale)."""
    image: np.ndarray      # (H, W) uint8 paint class
    x0: float
    y1: float
    scale: float           # [px/m]
    light: np.ndarray      # (h, w) float32 in [0, 1]: street-lamp light at night, LIGHT_SCALE px/m


def on_asphalt(paint: GroundPaint, points: np.ndarray) -> np.ndarray:
    """Per world point (N, 2): whether the ground there is road (asphalt or a marking), as the camera
    and the BEV labels see it; points off the raster are terrain."""
    points = np.asarray(points, float).reshape(-1, 2)
    col = np.floor((points[:, 0] - paint.x0) * paint.scale + 0.5).astype(int)
    row = np.floor((paint.y1 - points[:, 1]) * paint.scale + 0.5).astype(int)
    h, w = paint.image.shape
    inside = (col >= 0) & (col < w) & (row >= 0) & (row < h)
    out = np.zeros(len(points), bool)
    out[inside] = paint.image[row[inside], col[inside]] != TERRAIN
    return out


@lru_cache(maxsize=2)
def town_paint(town_name: str, scale: float = 8.0) -> GroundPaint:
    town: Town = load_town(town_name)
    x0, y0, x1, y1 = town.bounds
    img = np.zeros((int((y1 - y0) * scale) + 1, int((x1 - x0) * scale) + 1), np.uint8)

    def px(xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, float).reshape(-1, 2)
        return np.round(np.stack([(xy[:, 0] - x0) * scale, (y1 - xy[:, 1]) * scale], 1)).astype(np.int32)

    t = town.table
    for lane in town.lanes:
        a, n = t.offset[lane.uid], t.count[lane.uid]
        cv2.polylines(img, [px(t.xy[a:a + n])], False, ASPHALT, max(1, int(round(lane.width * scale))))
    thin = max(1, int(round(MARKING_WIDTH * scale)))
    roads = {lane.road for lane in town.lanes if lane.kind == "road"}
    for lane in town.lanes:
        if lane.kind != "road":
            continue
        a, n = t.offset[lane.uid], t.count[lane.uid]
        xy, h, s = t.xy[a:a + n], t.heading[a:a + n], t.s[a:a + n]
        left = np.stack([-np.sin(h), np.cos(h)], 1)
        if lane.left is not None:      # a divider between lanes of one direction: dashed white
            edge = xy + (lane.width / 2) * left
            on = (s % (DASH + GAP)) < DASH
            runs = np.split(np.arange(n), np.flatnonzero(np.diff(on.astype(int))) + 1)
            cv2.polylines(img, [px(edge[r]) for r in runs if on[r[0]] and len(r) > 1], False, WHITE, thin)
        elif (lane.road[1], lane.road[0]) in roads:  # the centre of a two-way road: double yellow
            cv2.polylines(img, [px(xy + (lane.width / 2 - 0.15) * left)], False, YELLOW, thin)
        else:                          # the left edge of a one-way road
            cv2.polylines(img, [px(xy + (lane.width / 2) * left)], False, WHITE, thin)
        if lane.right is None:         # the road edge: solid white
            cv2.polylines(img, [px(xy - (lane.width / 2) * left)], False, WHITE, thin)
    for sign in list(town.lights) + list(town.stop_signs):
        a, b = px(sign.stop_line)
        cv2.line(img, tuple(a), tuple(b), WHITE, max(1, int(round(STOP_LINE_WIDTH * scale))))
    for cw in town.crosswalks:
        _zebra(img, np.asarray(cw.corners, float), px)
    return GroundPaint(img, x0, y1, scale, _light_map(town, x0, y1, img.shape, scale))


def _zebra(img: np.ndarray, corners: np.ndarray, px) -> None:
    """Stripes along the road across the crosswalk's span (corners: front-left, rear-left, ...)."""
    span = corners[1] - corners[0]            # across the road
    along = corners[3] - corners[0]           # the crosswalk's width, along the road
    n = int(np.linalg.norm(span) // (2 * STRIPE))
    unit = span / np.linalg.norm(span)
    for k in range(n):
        a = corners[0] + unit * (STRIPE / 2 + 2 * STRIPE * k)
        quad = np.array([a, a + unit * STRIPE, a + unit * STRIPE + along, a + along])
        cv2.fillConvexPoly(img, px(quad), WHITE)


def _light_map(town: Town, x0: float, y1: float, shape: tuple[int, int], scale: float) -> np.ndarray:
    """Sum of soft discs under every street lamp and signal pole, clipped at 1."""
    h, w = int(shape[0] / scale * LIGHT_SCALE) + 1, int(shape[1] / scale * LIGHT_SCALE) + 1
    light = np.zeros((h, w), np.float32)
    lamps = [o.center for o in town.objects if o.kind in ("pole", "light_pole")]
    r = int(np.ceil(LAMP_REACH * LIGHT_SCALE))
    yy, xx = np.mgrid[-r:r + 1, -r:r + 1] / LIGHT_SCALE
    disc = np.clip(1 - (xx ** 2 + yy ** 2) / LAMP_REACH ** 2, 0, 1).astype(np.float32) ** 2
    for cx, cy in lamps:
        c, q = int((cx - x0) * LIGHT_SCALE), int((y1 - cy) * LIGHT_SCALE)
        r0, r1, c0, c1 = max(q - r, 0), min(q + r + 1, h), max(c - r, 0), min(c + r + 1, w)
        if r0 < r1 and c0 < c1:
            light[r0:r1, c0:c1] += disc[r0 - q + r:r1 - q + r, c0 - c + r:c1 - c + r]
    return np.minimum(light, 1.0)
