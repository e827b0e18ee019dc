"""The world as vertical boxes for sensors: vehicles, walkers and layout, each with a height."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivebench.world.walkers import WALKER_HEIGHT, WALKER_SIZE
from drivebench.world.world import World

# semantic classes (seed paper, Table 2): 0 unlabeled, 1 vehicle, 2 road, 3 red light, 4 pedestrian,
# 5 road line, 6 sidewalk
VEHICLE, PEDESTRIAN, SIDEWALK, UNLABELED = 1, 4, 6, 0


@dataclass(frozen=True)
class SceneBoxes:
    center: np.ndarray   # (N, 2) world [m]
    heading: np.ndarray  # (N,)
    length: np.ndarray   # (N,)
    width: np.ndarray    # (N,)
    bottom: np.ndarray   # (N,) [m] above ground
    height: np.ndarray   # (N,)
    label: np.ndarray    # (N,) semantic class

    def __len__(self) -> int:
        return len(self.center)


def scene_boxes(world: World, radius: float = 90.0) -> SceneBoxes:
    """Every box within `radius` of the ego (the ego itself excluded)."""
    parts = []
    npcs = world.traffic.npcs
    if npcs:
        xy, hd = world.traffic.poses()
        parts.append((xy, hd, [n.length for n in npcs], [n.width for n in npcs], 0.0, [n.height for n in npcs],
                      VEHICLE))
    w = world.walkers
    if len(w.ids):
        parts.append((w.positions, w.headings, WALKER_SIZE, WALKER_SIZE, 0.0, WALKER_HEIGHT, PEDESTRIAN))
    objs = world.town.objects
    near = world.layout.near(world.ego.position, radius)
    if len(near):
        parts.append((np.array([objs[k].center for k in near]), np.array([objs[k].heading for k in near]),
                      [objs[k].length for k in near], [objs[k].width for k in near], 0.0,
                      [objs[k].height for k in near],
                      np.array([SIDEWALK if objs[k].kind == "sidewalk" else UNLABELED for k in near])))
    if not parts:
        z = np.zeros(0)
        return SceneBoxes(np.zeros((0, 2)), z, z, z, z, z, z.astype(int))
    cols = [[], [], [], [], [], [], []]
    for xy, hd, ln, wd, bot, ht, lab in parts:
        n = len(xy)
        for k, v in enumerate((xy, hd, ln, wd, bot, ht, lab)):
            cols[k].append(np.asarray(v, dtype=float).reshape(n, 2) if k == 0
                           else np.broadcast_to(np.asarray(v, dtype=float), (n,)))
    out = [np.concatenate(c) for c in cols]
    d = np.linalg.norm(out[0] - world.ego.position, axis=1)
    keep = d - np.hypot(out[2], out[3]) / 2 <= radius
    return SceneBoxes(*(c[keep] for c in out[:6]), out[6][keep].astype(int))
