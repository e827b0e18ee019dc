"""The world as vertical boxes for sensors: vehicles, walkers and layout, each with a height."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivebench.world.walkers import WALKER_HEIGHT, WALKER_SIZE
from drivebench.world.world import World

# semantic classes (seed paper, Table 2): 0 unlabeled, 1 vehicle, 2 road, 3 red light, 4 pedestrian,
# 5 road line, 6 sidewalk
UNLABELED, VEHICLE, ROAD, RED_LIGHT, PEDESTRIAN, ROAD_LINE, SIDEWALK = range(7)
LAMP_BOTTOM, LAMP_HEIGHT = 4.0, 1.0  # [m] the signal head on top of a light pole
LAMP_BGR = {"red": (40, 40, 230), "yellow": (30, 200, 235), "green": (60, 200, 60)}
LAYOUT_BGR = {"sidewalk": (165, 170, 170), "barrier": (170, 150, 150), "pole": (90, 90, 90),
              "light_pole": (70, 70, 70), "sign_post": (40, 40, 200), "island": (80, 130, 80),
              "parked_vehicle": (60, 90, 160)}


@dataclass(frozen=True)
class SceneBoxes:
    center: np.ndarray   # (N, 2) world [m]
    heading: np.ndarray  # (N,)
    length: np.ndarray   # (N,)
    width: np.ndarray    # (N,)
    bottom: np.ndarray   # (N,) [m] above ground
    height: np.ndarray   # (N,)
    label: np.ndarray    # (N,) semantic class
    color: np.ndarray | None = None  # (N, 3) BGR uint8 for cameras

    def __len__(self) -> int:
        return len(self.center)


def _palette(ids: np.ndarray) -> np.ndarray:
    """A stable colour per actor id (cars come in a few dozen paints)."""
    rng = np.random.default_rng(7)
    table = rng.integers(40, 230, size=(64, 3))
    return table[np.asarray(ids, dtype=int) % 64]


def scene_boxes(world: World, radius: float = 90.0) -> SceneBoxes:
    """Every box within `radius` of the ego (the ego itself excluded), with label and colour."""
    parts = []  # (xy, heading, length, width, bottom, height, label, color)
    npcs = world.traffic.npcs
    if npcs:
        xy, hd = world.traffic.poses()
        parts.append((xy, hd, [n.length for n in npcs], [n.width for n in npcs], 0.0, [n.height for n in npcs],
                      VEHICLE, _palette([n.id for n in npcs])))
    w = world.walkers
    if len(w.ids):
        parts.append((w.positions, w.headings, WALKER_SIZE, WALKER_SIZE, 0.0, WALKER_HEIGHT, PEDESTRIAN,
                      (_palette(w.ids) * 0.6).astype(int)))
    objs = world.town.objects
    near = world.layout.near(world.ego.position, radius)
    if len(near):
        kinds = [objs[k].kind for k in near]
        parts.append((np.array([objs[k].center for k in near]), np.array([objs[k].heading for k in near]),
                      [objs[k].length for k in near], [objs[k].width for k in near], 0.0,
                      [objs[k].height for k in near],
                      np.array([SIDEWALK if kind == "sidewalk" else (VEHICLE if kind == "parked_vehicle" else UNLABELED)
                                for kind in kinds]),
                      np.array([LAYOUT_BGR.get(kind, (120, 120, 120)) for kind in kinds])))
    states = world.light_states()
    lights = [l for l in world.town.lights if np.linalg.norm(np.array(l.position) - world.ego.position) < radius]
    if lights:
        parts.append((np.array([l.position for l in lights]), 0.0, 0.5, 0.5, LAMP_BOTTOM, LAMP_HEIGHT,
                      np.array([RED_LIGHT if states[l.id] in ("red", "yellow") else UNLABELED for l in lights]),
                      np.array([LAMP_BGR[states[l.id]] for l in lights])))
    if not parts:
        z = np.zeros(0)
        return SceneBoxes(np.zeros((0, 2)), z, z, z, z, z, z.astype(int), np.zeros((0, 3), np.uint8))
    cols: list[list] = [[] for _ in range(8)]
    for part in parts:
        n = len(part[0])
        for k, v in enumerate(part):
            if k == 0:
                cols[k].append(np.asarray(v, dtype=float).reshape(n, 2))
            elif k == 7:
                cols[k].append(np.broadcast_to(np.asarray(v), (n, 3)))
            else:
                cols[k].append(np.broadcast_to(np.asarray(v, dtype=float), (n,)))
    out = [np.concatenate(c) for c in cols]
    d = np.linalg.norm(out[0] - world.ego.position, axis=1)
    keep = d - np.hypot(out[2], out[3]) / 2 <= radius
    return SceneBoxes(*(c[keep] for c in out[:6]), out[6][keep].astype(int), out[7][keep].astype(np.uint8))
