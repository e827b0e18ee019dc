"""Top-down town pictures: lanes, junctions, lights, stop signs, crosswalks, layout."""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from drivebench.world.town_model import Town

COLORS = {  # BGR
    "ground": (70, 95, 70), "island": (80, 130, 80), "road": (60, 60, 60), "junction": (75, 75, 75), "sidewalk": (170, 170, 165),
    "line": (230, 230, 230), "centre": (0, 200, 230), "barrier": (140, 140, 200), "pole": (30, 30, 30),
    "parked_vehicle": (160, 90, 40), "crosswalk": (245, 245, 245), "stop": (40, 40, 220),
    "light_pole": (30, 30, 30), "sign_post": (40, 40, 220), "route": (255, 120, 0), "building": (120, 130, 150),
}
LIGHT_BGR = {"green": (60, 200, 60), "yellow": (0, 210, 240), "red": (40, 40, 230)}


@dataclass(frozen=True)
class MapView:
    """World-to-pixel transform of a top-down picture (y up in the world, down in the image)."""
    x0: float
    y1: float
    scale: float  # [px/m]

    def px(self, xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, dtype=float)
        return np.stack([(xy[..., 0] - self.x0) * self.scale, (self.y1 - xy[..., 1]) * self.scale], -1)

    def pts(self, xy: np.ndarray) -> np.ndarray:
        return np.round(self.px(xy)).astype(np.int32)


def draw_town(town: Town, scale: float | None = None, light_states: dict[int, str] | None = None,
              max_side: int = 2400) -> tuple[np.ndarray, MapView]:
    """Render a town; returns the BGR image and the view used (to overlay routes, events)."""
    x0, y0, x1, y1 = town.bounds
    if scale is None:
        scale = min(3.0, max_side / max(x1 - x0, y1 - y0))
    view = MapView(x0, y1, scale)
    img = np.full((int((y1 - y0) * scale) + 1, int((x1 - x0) * scale) + 1, 3), COLORS["ground"], np.uint8)
    t = town.table
    for lane in town.lanes:  # road surface: each lane as a thick polyline
        a = t.offset[lane.uid]
        pts = view.pts(t.xy[a:a + t.count[lane.uid]])
        color = COLORS["road"] if lane.kind == "road" else COLORS["junction"]
        cv2.polylines(img, [pts], False, color, max(1, int(round(lane.width * scale))) + 1, cv2.LINE_AA)
    for obj, corners in zip(town.objects, town.object_boxes):
        if obj.kind in ("sidewalk", "island", "barrier", "parked_vehicle", "building"):
            cv2.fillPoly(img, [view.pts(corners)], COLORS[obj.kind], cv2.LINE_AA)
    for cw in town.crosswalks:
        c = cw.corners
        for k in range(6):  # zebra stripes across the crosswalk
            f0, f1 = k / 6 + 0.02, (k + 0.5) / 6
            stripe = np.array([c[1] + (c[0] - c[1]) * f0, c[1] + (c[0] - c[1]) * f1,
                               c[2] + (c[3] - c[2]) * f1, c[2] + (c[3] - c[2]) * f0])
            cv2.fillPoly(img, [view.pts(stripe)], COLORS["crosswalk"], cv2.LINE_AA)
    for lane in town.lanes:  # lane markings on road lanes: left edge of each lane
        if lane.kind != "road":
            continue
        a = t.offset[lane.uid]
        xy, h = t.xy[a:a + t.count[lane.uid]], t.heading[a:a + t.count[lane.uid]]
        edge = xy + (lane.width / 2) * np.stack([-np.sin(h), np.cos(h)], 1)
        color = COLORS["centre"] if lane.slot == 0 else COLORS["line"]
        if lane.slot == 0:
            cv2.polylines(img, [view.pts(edge)], False, color, 1, cv2.LINE_AA)
        else:
            for k in range(0, len(edge) - 3, 6):
                cv2.polylines(img, [view.pts(edge[k:k + 3])], False, color, 1, cv2.LINE_AA)
    lines = [(ln.stop_line, COLORS["line"]) for ln in town.lights] + [(s.stop_line, COLORS["stop"]) for s in town.stop_signs]
    for (a, b), color in lines:
        cv2.line(img, tuple(view.pts(np.array(a))), tuple(view.pts(np.array(b))), color, max(2, int(scale * 0.5)))
    for obj, corners in zip(town.objects, town.object_boxes):
        if obj.kind in ("pole",):
            cv2.fillPoly(img, [view.pts(corners)], COLORS["pole"])
    r = max(2, int(scale * 1.2))
    for light in town.lights:
        state = (light_states or {}).get(light.id, "red")
        cv2.circle(img, tuple(view.pts(np.array(light.position))), r, LIGHT_BGR[state], -1, cv2.LINE_AA)
        cv2.circle(img, tuple(view.pts(np.array(light.position))), r, (0, 0, 0), 1, cv2.LINE_AA)
    for sign in town.stop_signs:
        c = view.pts(np.array(sign.position))
        octagon = np.array([[c[0] + r * np.cos(a), c[1] + r * np.sin(a)] for a in np.arange(8) * np.pi / 4 + np.pi / 8])
        cv2.fillPoly(img, [octagon.astype(np.int32)], COLORS["stop"], cv2.LINE_AA)
    return img, view


def save_png(path: str, img: np.ndarray) -> None:
    """Atomic PNG write (write to a temporary name, then rename)."""
    import os
    tmp = f"{path}.tmp.png"
    if not cv2.imwrite(tmp, img):
        raise OSError(f"could not write image {path}")
    os.replace(tmp, path)
