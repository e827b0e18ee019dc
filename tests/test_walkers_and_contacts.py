"""Pedestrians cross; NPCs yield to them; contact events name each actor type."""
from dataclasses import replace

import numpy as np
import pytest

from drivebench.world.geometry import box_corners, overlap_depths
from drivebench.world.ego import Control
from drivebench.world.walkers import CROSSING, WALKER_HEIGHT
from drivebench.world.world import World
from drivebench.world.towns import load_town
from tests.conftest import EMPTY, empty_world, far_lane, place_ego


def test_walkers_cross_at_crosswalks_and_midblock():
    world = World(load_town("Town01"), seed=3)
    lane = next(l for l in world.town.lanes if l.kind == "road")
    place_ego(world, lane.uid, 10.0)
    crossed_at_crosswalk = crossed_midblock = 0
    for _ in range(600):
        world.step(Control(brake=1.0))
        w = world.walkers
        crossing = w.mode == CROSSING
        crossed_at_crosswalk += int((crossing & (w.crosswalk >= 0)).sum())
        crossed_midblock += int((crossing & (w.crosswalk < 0)).sum())
    assert crossed_at_crosswalk > 0 and crossed_midblock > 0
    assert WALKER_HEIGHT == 1.8 and len(set(world.walkers.ids)) == len(world.walkers.ids)


def test_npc_yields_to_crossing_walker():
    world = empty_world("Town01")
    lane = next(l for l in world.town.lanes if l.kind == "road" and l.length > 70)
    place_ego(world, far_lane(world.town, lane.geom.position(0, 0)), 5.0)
    npc = world.traffic.new_npc(lane.uid, 5.0, 10.0)
    world.traffic.npcs.append(npc)
    p = lane.geom.position(45.0, 0.0)
    n = np.array([-np.sin(lane.geom.heading_at(45.0)), np.cos(lane.geom.heading_at(45.0))])
    w = world.walkers
    w._append(p - 1.5 * n, p + 6 * n, CROSSING, 0, True)
    w.speed[:] = 0.2  # slow, so it stays on the lane for a while
    fronts = []
    for _ in range(100):
        world.step(Control(brake=1.0))
        fronts.append(npc.s + npc.length / 2)
    assert max(fronts) < 45.0 - 0.3 and npc.speed < 0.3


def _ego_on(world, xy, heading=0.0):
    world.reset(float(xy[0]), float(xy[1]), heading)


def test_contact_with_vehicle_walker_and_layout():
    world = empty_world("Town01")
    lane = next(l for l in world.town.lanes if l.kind == "road" and l.length > 40)
    place_ego(world, lane.uid, 20.0)
    npc = world.traffic.new_npc(lane.uid, 23.0, 0.0)
    world.traffic.npcs.append(npc)
    ev = world.step(Control(brake=1.0))
    assert [(c.other_type, c.other_id) for c in ev.contacts] == [("vehicle", npc.id)]

    world = empty_world("Town01")
    place_ego(world, lane.uid, 20.0)
    p = lane.geom.position(21.5, 0.0)
    world.walkers._append(p, p + 0.01, CROSSING, 0, True)
    ev = world.step(Control(brake=1.0))
    assert [c.other_type for c in ev.contacts] == ["walker"] and ev.contacts[0].other_kind == "pedestrian"

    world = empty_world("Town01")
    sidewalk = next(o for o in world.town.objects if o.kind == "sidewalk")
    _ego_on(world, np.array(sidewalk.center), sidewalk.heading)
    ev = world.step(Control(brake=1.0))
    assert ("layout", sidewalk.id, "sidewalk") in {(c.other_type, c.other_id, c.other_kind) for c in ev.contacts}
    assert all(c.map_geometry for c in ev.contacts)          # the town's own objects: CARLA's map mesh


def test_a_contact_carries_the_others_state_before_the_impact_stops_it():
    world = empty_world("Town01")
    lane = next(l for l in world.town.lanes if l.kind == "road" and l.length > 80)
    place_ego(world, lane.uid, 20.0)
    npc = world.traffic.new_npc(lane.uid, 23.0, 6.0)
    world.traffic.npcs.append(npc)
    c = world.step(Control(brake=1.0)).contacts[0]
    centre = lane.geom.position(npc.s, 0.0)
    assert c.other_speed > 5.0 and npc.speed < 1.0                 # the speed it hit with, not the one after
    assert np.allclose(c.other_position, centre, atol=0.05)
    assert abs(np.cos(c.other_heading - lane.geom.heading_at(npc.s))) > 0.99

    world = empty_world("Town01")
    place_ego(world, lane.uid, 20.0)
    p = lane.geom.position(21.5, 0.0)
    world.walkers._append(p, p + [0.0, 3.0], CROSSING, 0, True, speed=1.3, scripted=True)  # does not give way
    c = world.step(Control(brake=1.0)).contacts[0]
    assert c.other_speed == 1.3 and abs(c.other_heading - np.pi / 2) < 1e-6


def test_red_light_crossing_event_carries_state():
    world = empty_world("Town01")
    town = world.town
    light = town.lights[0]
    lane = town.lanes[light.lanes[0]]
    place_ego(world, lane.uid, lane.length - 6.0, speed=8.0)
    crossings = []
    for _ in range(20):
        crossings += world.step(Control(throttle=0.5)).crossings
    assert [(c.kind, c.id) for c in crossings] == [("light", light.id)]
    assert crossings[0].state in ("red", "yellow", "green")


def test_after_a_collision_the_npc_is_stopped_once_and_then_drives_on():
    world = empty_world("Town01")
    lane = next(l for l in world.town.lanes if l.kind == "road" and l.length > 80)
    place_ego(world, lane.uid, 20.0)
    npc = world.traffic.new_npc(lane.uid, 23.0, 6.0)      # overlapping the ego's front: an impact
    world.traffic.npcs.append(npc)
    ev = world.step(Control(brake=1.0))
    assert [c.other_id for c in ev.contacts] == [npc.id] and npc.speed < 1.0
    touching = 1
    for _ in range(50):                                    # 5 s: it pulls away instead of standing welded
        touching += bool(world.step(Control(brake=1.0)).contacts)
    assert npc.s > 28.0 and npc.speed > 1.0 and touching <= 30


def _beside_a_building(model: str, facing_it: bool = False):
    """An empty Town01 world with the ego touching a long building: along its side (0.1 m into it)
    or, `facing_it`, nose first (0.1 m in), both models' first tick already past the impact."""
    world = World(load_town("Town01"), 0, replace(EMPTY, contact_model=model))
    ego = world.config.ego
    b = next(o for o in world.town.objects if o.kind == "building" and o.length > 20)
    along = np.array([np.cos(b.heading), np.sin(b.heading)])
    normal = np.array([-along[1], along[0]])
    if facing_it:
        p = np.array(b.center) + normal * (b.width / 2 + ego.length / 2 - 0.1)
        world.reset(float(p[0]), float(p[1]), float(b.heading - np.pi / 2), 0.0)
    else:
        p = np.array(b.center) - along * 5.0 + normal * (b.width / 2 + ego.width / 2 - 0.1)
        world.reset(float(p[0]), float(p[1]), float(b.heading), 0.0)
    return world, b


def test_the_pin_model_holds_an_ego_scraping_a_wall_the_slide_model_lets_it_drive_on():
    moved = {}
    for model in ("pin", "slide"):
        world, b = _beside_a_building(model)
        start = world.ego.position
        touched = [any(c.other_id == b.id for c in world.step(Control(throttle=0.7)).contacts) for _ in range(30)]
        moved[model] = float(np.linalg.norm(world.ego.position - start))
        assert touched[0]                                    # it scrapes the wall from the first step
    assert moved["pin"] < 0.5 and moved["slide"] > 3.0, moved  # 3 s of throttle along the wall


def test_the_slide_model_never_lets_the_ego_push_into_a_wall():
    world, b = _beside_a_building("slide", facing_it=True)
    start = world.ego.position
    for _ in range(30):
        ev = world.step(Control(throttle=1.0))
        assert any(c.other_id == b.id for c in ev.contacts)
    assert np.linalg.norm(world.ego.position - start) < 0.05 and world.ego.speed == 0.0


def test_the_slide_model_lets_an_ego_angled_into_a_wall_slide_along_it_never_deeper():
    world, b = _beside_a_building("slide")
    ego = world.config.ego
    along = np.array([np.cos(b.heading), np.sin(b.heading)])
    e = world.ego
    world.reset(e.x, e.y, float(b.heading - np.radians(15)), 0.0)   # 15 degrees into the wall
    box = lambda: box_corners(world.ego.position, world.ego.heading, ego.length, ego.width)
    world.step(Control(throttle=0.7))   # the impact (never pushed back: it is made and counted)
    start, first = world.ego.position, overlap_depths(box()[0], box_corners(b.center, b.heading, b.length, b.width))[0]
    for _ in range(30):
        world.step(Control(throttle=0.7))
        depth = overlap_depths(box()[0], box_corners(b.center, b.heading, b.length, b.width))[0]
        assert 0 < depth <= first + 1e-6    # in contact all along, never pushed in deeper
    assert (world.ego.position - start) @ along > 2.0 and world.ego.speed > 0.5


def test_an_unknown_contact_model_is_refused_by_name():
    with pytest.raises(ValueError, match="contact_model 'rubber'"):
        World(load_town("Town01"), 0, replace(EMPTY, contact_model="rubber"))
