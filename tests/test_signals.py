"""Light cycles, NPCs stopping at red and at stop signs."""
import numpy as np

from drivebench.world.signals import GREEN, RED, YELLOW, SignalTiming, light_state
from tests.conftest import empty_world, far_lane, place_ego, signal_lane


def test_cycle_has_green_yellow_red_and_all_red_gap():
    timing = SignalTiming()
    times = np.arange(0.0, 4 * timing.slot, 0.1)
    states = np.array([[light_state(t, p, 4, "J", timing) for p in range(4)] for t in times])
    assert ((states != RED).sum(1) <= 1).all()           # never two approaches moving together
    all_red = (states == RED).all(1)
    assert all_red.any() and not all_red.all()
    seq = [s for s in states[:, 0]]
    changes = [seq[i] for i in range(1, len(seq)) if seq[i] != seq[i - 1]]
    for a, b in zip(changes, changes[1:]):
        assert (a, b) in {(GREEN, YELLOW), (YELLOW, RED), (RED, GREEN)}
    # each approach is green for `green` seconds per cycle
    assert np.isclose((states[:, 2] == GREEN).mean() * 4 * timing.slot, timing.green, atol=0.2)


def _npc_in_front_of_gate(world, lane_uid, distance):
    traffic = world.traffic
    npc = traffic.new_npc(lane_uid, world.town.lanes[lane_uid].length - distance, 8.0)
    traffic.npcs.append(npc)
    return npc


def _run(world, seconds, ctx_light=None):
    from drivebench.world.ego import Control
    for _ in range(int(seconds / world.config.agent_dt)):
        world.step(Control(brake=1.0))


def test_npc_stops_at_red_and_goes_on_green():
    world = empty_world("Town01")
    town = world.town
    lane = signal_lane(town, "signal")
    place_ego(world, far_lane(town, town.lanes[lane].geom.position(0, 0)), 5.0)
    light = town.lights[town.gates[town.lanes[lane].gate].light]
    j = town.junctions[light.junction]
    timing = world.config.signals
    # start the world just as this light turns red, with the NPC 40 m before its line
    t0 = next(t for t in np.arange(0, 200, 0.05) if light_state(t, light.phase, j.phases, j.name, timing) == RED
              and light_state(t - 0.05, light.phase, j.phases, j.name, timing) == YELLOW)
    world.time = round(float(t0), 6)
    npc = _npc_in_front_of_gate(world, lane, 40.0)
    red_for = next(dt for dt in np.arange(0, 100, 0.05)
                   if light_state(t0 + dt, light.phase, j.phases, j.name, timing) == GREEN)
    _run(world, red_for - 1.0)
    assert npc.lane == lane and npc.speed < 0.1
    front = npc.s + npc.length / 2
    assert town.lanes[lane].length - 3.0 < front <= town.lanes[lane].length  # at the line, not past it
    _run(world, 8.0)
    assert npc.lane != lane  # green: it went


def test_npc_stops_at_stop_sign_then_goes():
    world = empty_world("Town01")
    town = world.town
    lane = signal_lane(town, "stop")
    place_ego(world, far_lane(town, town.lanes[lane].geom.position(0, 0)), 5.0)
    npc = _npc_in_front_of_gate(world, lane, 30.0)
    gate = town.lanes[lane].gate
    min_speed, went = np.inf, False
    from drivebench.world.ego import Control
    for _ in range(200):
        world.step(Control(brake=1.0))
        if npc.lane == lane and npc.length / 2 + npc.s > town.lanes[lane].length - 4.0:
            min_speed = min(min_speed, npc.speed)
        if npc.lane != lane:
            went = True
            break
    assert min_speed < 0.15 and went and npc.stopped_gate in (gate, None)
