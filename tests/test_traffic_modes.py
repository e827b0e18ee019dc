"""Traffic modes: CARLA-like NPCs react late enough to rear-end a car that brakes hard and cut in
next to the ego; orderly ones do neither."""
import numpy as np
import pytest

from drivebench.world.ego import Control
from drivebench.world.traffic_modes import traffic_mode
from drivebench.world.world import World
from tests.conftest import EMPTY, place_ego
from drivebench.world.towns import load_town
from dataclasses import replace

LANE, MIDDLE, LEFT = 2, 1, 0  # Town06: a 333 m three-lane highway, kerb-side to median


def world(mode: str) -> World:
    return World(load_town("Town06"), 0, replace(EMPTY, traffic_mode=mode))


def npc_behind(w: World, lane: int, s: float, speed: float):
    npc = w.traffic.new_npc(lane, s, speed)
    npc.kind, npc.length, npc.width = "car", 4.5, 1.9
    w.traffic.npcs.append(npc)
    return npc


@pytest.mark.parametrize("mode,brake,rear_ended", [("carla", 1.0, True), ("carla", 0.375, False),
                                                   ("orderly", 1.0, False)])
def test_a_follower_at_its_own_headway_rear_ends_an_ego_that_brakes_hard_only_in_carla_traffic(mode, brake,
                                                                                               rear_ended):
    w = world(mode)
    p, v = traffic_mode(mode).driver, 14.0
    place_ego(w, LANE, 150.0, v)
    gap = p.distance_wanted + v * p.time_wanted                  # the follower's desired bumper gap
    npc = npc_behind(w, LANE, 150.0 - w.config.ego.length / 2 - gap - npc_half(), v)
    npc.next_decision = np.inf                                   # it stays in its lane
    for _ in range(10):                                          # both cruising
        w.step(Control(throttle=0.35))
    hits = []
    npc.next_reaction = w.time + p.reaction_time                 # it has just decided: it reacts a full delay late
    for _ in range(60):                                          # full brake: 8 m/s^2; 0.375: 3 m/s^2
        hits += [c for c in w.step(Control(brake=brake)).contacts if c.other_id == npc.id]
    assert bool(hits) == rear_ended


def npc_half() -> float:
    return 4.5 / 2


@pytest.mark.parametrize("mode,cuts_in", [("carla", True), ("orderly", False)])
def test_npcs_change_lanes_next_to_the_ego_only_in_carla_traffic(mode, cuts_in):
    w = world(mode)
    place_ego(w, MIDDLE, 100.0, 12.0)
    slow = npc_behind(w, LEFT, 150.0, 3.0)                       # a crawler in the median lane ahead
    slow.speed_factor = 0.1
    fast = npc_behind(w, LEFT, 122.0, 13.0)                      # ... makes this one want our lane, 22 m ahead
    moved_at = None
    for _ in range(40):
        w.step(Control(throttle=0.3))
        if fast.lane == MIDDLE and moved_at is None:
            moved_at = float(np.linalg.norm(w.traffic.poses()[0][w.traffic.npcs.index(fast)] - w.ego.position))
    assert (moved_at is not None and moved_at < 25.0) == cuts_in


def test_unknown_traffic_mode_is_refused_with_the_choices():
    with pytest.raises(ValueError, match="carla, orderly"):
        world("calm")


@pytest.mark.parametrize("mode", ["carla", "orderly"])
def test_an_npc_changing_lanes_away_from_behind_a_stopped_ego_waits_behind_it(mode):
    """Half of it is still in the lane it leaves: what stands there is in its way (route 25 seed 0:
    a van gliding out of the ego's lane at 1 m/s sideways hit the ego standing in a queue)."""
    w = world(mode)
    place_ego(w, MIDDLE, 150.0, 0.0)
    npc = npc_behind(w, MIDDLE, 150.0 - 14.0, 8.0)               # 14 m behind us, closing at 8 m/s ...
    npc.next_decision = np.inf
    npc.lane, npc.r = LEFT, -w.town.lanes[LEFT].width            # ... as it starts to glide into the median lane
    npc.plan = []
    w.traffic.extend_plan(npc)
    hits = []
    for _ in range(80):                                          # we stand still: it stops behind us
        hits += [c for c in w.step(Control(brake=1.0)).contacts if c.other_id == npc.id]
    assert hits == [] and npc.speed == pytest.approx(0.0, abs=0.1)
    for _ in range(150):                                         # we drive off: it finishes its change
        hits += [c for c in w.step(Control(throttle=0.5)).contacts if c.other_id == npc.id]
    assert hits == [] and npc.r == 0.0 and npc.lane == LEFT


def stand_across(w: World, connector: int, s: float) -> None:
    """The ego standing square across a junction connector at arc length s (as after an emergency stop)."""
    lane = w.town.lanes[connector]
    p = lane.geom.position(s, 0.0)
    w.reset(float(p[0]), float(p[1]), float(lane.geom.heading_at(s)) + np.pi / 2, 0.0)


@pytest.mark.parametrize("mode", ["carla", "orderly"])
def test_an_npc_brakes_for_an_ego_standing_across_its_junction_connector_and_goes_once_it_drives_off(mode):
    """Route 14 seed 1: the expert stopped inside a junction for a crossing car and a turning NPC drove
    into its side: NPCs saw the ego as a leader only on lanes within 60 degrees of its heading."""
    w = World(load_town("Town01"), 0, replace(EMPTY, traffic_mode=mode))
    straight = 33                                                # Town01 junction A01, 25 m straight across
    stand_across(w, straight, 15.0)
    npc = w.traffic.new_npc(straight, 0.5, 6.0)                  # entering the junction at 6 m/s, 14.5 m away
    npc.kind, npc.length, npc.width = "car", 4.5, 1.9
    npc.plan = [w.town.lanes[straight].successors[0]]
    w.traffic.extend_plan(npc)
    w.traffic.npcs.append(npc)
    hits = []
    for _ in range(60):                                          # we stand: it stops short of our side
        hits += [c for c in w.step(Control(brake=1.0)).contacts if c.other_id == npc.id]
    assert hits == [] and npc.lane == straight and npc.speed == pytest.approx(0.0, abs=0.1)
    assert npc.s + npc.length / 2 < 15.0 - 1.9 / 2
    for _ in range(80):                                          # we drive off sideways: it goes on
        hits += [c for c in w.step(Control(throttle=0.6)).contacts if c.other_id == npc.id]
    assert hits == [] and (npc.lane != straight or npc.s > 15.0)


def test_an_ego_across_a_lane_marks_it_and_a_parallel_neighbour_lane_stays_free():
    """The marks cover lanes whose centre runs through the ego's footprint, at any angle, and not the
    lane beside the ego's own (a car there passes beside it)."""
    w = World(load_town("Town06"), 0, EMPTY)
    place_ego(w, MIDDLE, 150.0, 0.0)
    assert {m.lane for m in w.ego_marks()} == {MIDDLE}
    mark = w.ego_marks()[0]
    assert mark.centre == pytest.approx(150.0, abs=0.2) and mark.rear == pytest.approx(150.0 - w.config.ego.length / 2, abs=0.2)
    w2 = World(load_town("Town01"), 0, EMPTY)
    stand_across(w2, 33, 15.0)
    marks = {m.lane: m for m in w2.ego_marks()}
    assert 33 in marks and marks[33].rear == pytest.approx(15.0 - w2.config.ego.width / 2, abs=0.3)


@pytest.mark.parametrize("angle,offset,seen_as", [(70, 1.0, "mark"), (10, 2.0, "leader")])
def test_an_npc_whose_nose_is_already_past_the_ego_drives_on_instead_of_freezing(angle, offset, seen_as):
    """An ego angled into the next lane beside an NPC's nose is not ahead of it: the NPC drives on (a
    learned agent pressing into a car's side held it still for 30 s, colliding again and again; after
    a side-swipe the expert waited for a car that waited for it: route 28 seed 1, blocked). At 70
    degrees the NPC sees the ego through its mark, at 10 degrees as a leader in its lane."""
    w = World(load_town("Town06"), 0, EMPTY)
    lane = w.town.lanes[LANE]
    h = float(lane.geom.heading_at(150.0))
    p = lane.geom.position(150.0, 0.0) + offset * np.array([-np.sin(h), np.cos(h)])  # towards MIDDLE
    w.reset(float(p[0]), float(p[1]), h + np.radians(angle), 0.0)
    assert (MIDDLE in {u for u, _ in w.ego_lanes()}) == (seen_as == "leader")
    assert seen_as == "leader" or MIDDLE in {m.lane for m in w.ego_marks()}
    npc = npc_behind(w, MIDDLE, 148.0, 5.0)                      # beside us, its nose past our near edge
    npc.next_decision = np.inf
    for _ in range(40):                                          # a touch stops it once; it re-decides in 1 s
        w.step(Control(brake=1.0))
    assert npc.s > 148.0 + 5.0
