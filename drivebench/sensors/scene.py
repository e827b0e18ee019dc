"""The world as vertical boxes for sensors: vehicles, walkers and layout, each with a height, a
semantic class, a paint colour and a material (how the camera shades it). Besides the collidable
layout, the scene adds what only sensors see: stop-sign plates on their posts, lamp heads on the
street lights, the mast arms of far signal heads, and the signal heads themselves, whose lamps face
the lane they govern (the lit lamp's slot and colour give the state, as in CARLA)."""
from __future__ import annotations

from dataclasses import dataclass, fields
from functools import lru_cache

import numpy as np

from drivebench.world.town_model import SIGNAL_HEAD_SIZE
from drivebench.world.towns import load_town
from drivebench.world.walkers import WALKER_HEIGHT, WALKER_SIZE
from drivebench.world.world import PROP_ID_BASE, World

# semantic classes (seed paper, Table 2): 0 unlabeled, 1 vehicle, 2 road, 3 red light, 4 pedestrian,
# 5 road line, 6 sidewalk
UNLABELED, VEHICLE, ROAD, RED_LIGHT, PEDESTRIAN, ROAD_LINE, SIDEWALK = range(7)
# materials: how the camera shades a box (see shading.py)
# a signal head's material says which of its three lamps is lit: red on top, yellow, green at the bottom
PLAIN, CAR_BODY, PERSON, BUILDING, SIGN_PLATE, STREET_LAMP, PAVEMENT, SIGNAL_RED, SIGNAL_YELLOW, SIGNAL_GREEN = range(10)
SIGNAL_MATERIAL = {"red": SIGNAL_RED, "yellow": SIGNAL_YELLOW, "green": SIGNAL_GREEN}
LAMP_RGB = {"red": (230, 40, 40), "yellow": (235, 200, 30), "green": (60, 200, 60)}
MAST_SIZE = 0.15  # [m] thickness of a far head's mast arm
LAYOUT_RGB = {"sidewalk": (170, 170, 165), "barrier": (150, 150, 170), "pole": (90, 90, 90),
              "light_pole": (70, 70, 70), "sign_post": (110, 110, 110), "island": (80, 130, 80),
              "parked_vehicle": (160, 90, 60), "building": (150, 135, 120)}
LAYOUT_MATERIAL = {"sidewalk": PAVEMENT, "parked_vehicle": CAR_BODY, "building": BUILDING}
PLATE_BOTTOM, PLATE_SIZE, PLATE_THICKNESS = 1.6, 0.75, 0.05  # [m] a stop sign's octagon
LAMP_HEAD = (0.8, 0.4, 0.25)  # [m] length (over the road), width, height of a street lamp's head


@dataclass(frozen=True)
class SceneBoxes:
    center: np.ndarray   # (N, 2) world [m]
    heading: np.ndarray  # (N,)
    length: np.ndarray   # (N,)
    width: np.ndarray    # (N,)
    bottom: np.ndarray   # (N,) [m] above ground
    height: np.ndarray   # (N,)
    label: np.ndarray    # (N,) semantic class
    color: np.ndarray | None = None     # (N, 3) RGB uint8 for cameras (grey when None)
    material: np.ndarray | None = None  # (N,) how cameras shade it (PLAIN when None)

    def __len__(self) -> int:
        return len(self.center)


def _palette(ids: np.ndarray) -> np.ndarray:
    """A stable colour per actor id (cars come in a few dozen paints)."""
    rng = np.random.default_rng(7)
    table = rng.integers(40, 230, size=(64, 3))
    return table[np.asarray(ids, dtype=int) % 64]


def _boxes(xy, heading, length, width, bottom, height, label, color, material) -> SceneBoxes:
    """One SceneBoxes from per-box values or scalars broadcast to every box."""
    n = len(xy)
    flat = lambda v, dtype=float: np.broadcast_to(np.asarray(v, dtype), (n,)).copy()
    return SceneBoxes(np.asarray(xy, float).reshape(n, 2), flat(heading), flat(length), flat(width), flat(bottom),
                      flat(height), flat(label, int), np.broadcast_to(np.asarray(color, np.uint8), (n, 3)).copy(),
                      flat(material, int))


def concat(parts: list[SceneBoxes]) -> SceneBoxes:
    parts = [p for p in parts if len(p)]
    if not parts:
        return _boxes(np.zeros((0, 2)), 0, 0, 0, 0, 0, 0, (0, 0, 0), PLAIN)
    return SceneBoxes(*(np.concatenate([getattr(p, f.name) for p in parts]) for f in fields(SceneBoxes)))


def select(boxes: SceneBoxes, keep: np.ndarray) -> SceneBoxes:
    return SceneBoxes(*(getattr(boxes, f.name)[keep] for f in fields(SceneBoxes)))


def within(boxes: SceneBoxes, point: np.ndarray, radius: float) -> np.ndarray:
    """Boxes any part of which may lie within `radius` of a point: long boxes (barriers, sidewalks)
    count by their extent, not by their centre."""
    d = np.hypot(boxes.center[:, 0] - point[0], boxes.center[:, 1] - point[1])
    return d - np.hypot(boxes.length, boxes.width) / 2 <= radius


@lru_cache(maxsize=8)
def town_layout(town_name: str) -> SceneBoxes:
    """Every static object of a town, with the stop-sign plates and street-lamp heads sensors add."""
    objs = load_town(town_name).objects
    kinds = [o.kind for o in objs]
    layout = _boxes([o.center for o in objs], [o.heading for o in objs], [o.length for o in objs],
                    [o.width for o in objs], 0.0, [o.height for o in objs],
                    [SIDEWALK if k == "sidewalk" else (VEHICLE if k == "parked_vehicle" else UNLABELED) for k in kinds],
                    [LAYOUT_RGB.get(k, (120, 120, 120)) for k in kinds], [LAYOUT_MATERIAL.get(k, PLAIN) for k in kinds])
    posts = [o for o in objs if o.kind == "sign_post"]  # the plate faces traffic coming to the junction
    plates = _boxes([np.array(o.center) + 0.15 * np.array([np.cos(o.heading), np.sin(o.heading)]) for o in posts],
                    [o.heading for o in posts], PLATE_THICKNESS, PLATE_SIZE, PLATE_BOTTOM, PLATE_SIZE, UNLABELED,
                    (200, 25, 30), SIGN_PLATE)
    poles = [o for o in objs if o.kind == "pole"]
    heads = _boxes([o.center for o in poles], [o.heading for o in poles], LAMP_HEAD[0], LAMP_HEAD[1],
                   [o.height - LAMP_HEAD[2] for o in poles], LAMP_HEAD[2], UNLABELED, (200, 200, 190), STREET_LAMP)
    return concat([layout, plates, heads, _mast_arms(load_town(town_name).lights)])


def _mast_arms(lights) -> SceneBoxes:
    """The arm from a far head's pole over to the head, at the head's top."""
    hung = [h for light in lights for h in light.heads if h.mount is not None]
    a = np.array([h.mount for h in hung], float).reshape(-1, 2)
    b = np.array([h.position for h in hung], float).reshape(-1, 2)
    d = b - a
    return _boxes((a + b) / 2, np.arctan2(d[:, 1], d[:, 0]), np.hypot(d[:, 0], d[:, 1]) + MAST_SIZE, MAST_SIZE,
                  [h.bottom + SIGNAL_HEAD_SIZE[2] - MAST_SIZE for h in hung], MAST_SIZE, UNLABELED,
                  LAYOUT_RGB["light_pole"], PLAIN)


def signal_heads(lights, states: dict[int, str]) -> SceneBoxes:
    """Every head of every light in its current state: labelled red light while red or yellow (the
    camera labels only the lamp face so; seen from elsewhere it is housing, unlabeled)."""
    heads = [(h, states[light.id]) for light in lights for h in light.heads]
    if not heads:
        return concat([])
    depth, width, height = SIGNAL_HEAD_SIZE
    return _boxes([h.position for h, _ in heads], [h.facing for h, _ in heads], depth, width,
                  [h.bottom for h, _ in heads], height,
                  [RED_LIGHT if state in ("red", "yellow") else UNLABELED for _, state in heads],
                  [LAMP_RGB[state] for _, state in heads], [SIGNAL_MATERIAL[state] for _, state in heads])


def scene_boxes(world: World, radius: float = 90.0) -> SceneBoxes:
    """Every box within `radius` of the ego (the ego itself excluded), with label, colour and material."""
    parts = []
    npcs = world.traffic.npcs
    if npcs:
        xy, hd = world.traffic.poses()
        parts.append(_boxes(xy, hd, [n.length for n in npcs], [n.width for n in npcs], 0.0, [n.height for n in npcs],
                            VEHICLE, _palette([n.id for n in npcs]), CAR_BODY))
    w = world.walkers
    if len(w.ids):
        parts.append(_boxes(w.positions, w.headings, WALKER_SIZE, WALKER_SIZE, 0.0, WALKER_HEIGHT, PEDESTRIAN,
                            (_palette(w.ids) * 0.6).astype(int), PERSON))
    props = world.scenarios.props  # what scenarios place (the van that hides a walker)
    if props:
        parts.append(_boxes([p.center for p in props], [p.heading for p in props], [p.length for p in props],
                            [p.width for p in props], 0.0, [p.height for p in props], VEHICLE,
                            _palette([p.id + PROP_ID_BASE for p in props]), CAR_BODY))
    layout = town_layout(world.town.name)
    parts.append(select(layout, within(layout, world.ego.position, radius)))  # the static part first: most boxes
    parts.append(signal_heads(world.town.lights, world.light_states()))
    out = concat(parts)
    return select(out, within(out, world.ego.position, radius))
