"""One yield rule for NPCs and the expert, on hand-made gaps."""
import numpy as np
import pytest

from drivebench.world.right_of_way import YieldRule
from drivebench.world.traffic import DriverParams


def test_yield_rule_on_known_gaps():
    rule = YieldRule(merge_clear=10.0, min_distance=15.0, gap_time=4.0)
    none = np.zeros(0)
    assert not rule.must_yield(none, none, none)
    assert rule.must_yield([9.9], none, none)                  # a rear inside the merge zone
    assert not rule.must_yield([10.1], none, none)
    assert rule.must_yield(none, [14.0], [0.0])                # close, even standing
    assert rule.must_yield(none, [30.0], [8.0])                # there in 3.75 s < 4 s
    assert not rule.must_yield(none, [30.0], [7.0])            # 4.3 s away


def test_the_expert_is_the_npc_rule_plus_a_named_margin():
    from agents.expert.hazards import YIELD_MARGIN
    npc = DriverParams().yield_rule
    expert = npc.with_margin(YIELD_MARGIN)
    assert YIELD_MARGIN > 0
    assert expert.merge_clear == npc.merge_clear + YIELD_MARGIN and expert.gap_time == npc.gap_time
    assert expert.must_yield([npc.merge_clear + 0.5 * YIELD_MARGIN], [], [])   # more cautious, never less
    assert not npc.must_yield([npc.merge_clear + 0.5 * YIELD_MARGIN], [], [])


def test_a_faster_car_behind_us_in_our_lane_is_not_predicted_through_us():
    """It brakes for us; braking for it gets us rear-ended. A car ahead, or one beside us in the next
    lane that will cut in, is still in the corridor."""
    from agents.expert.hazards import actors_in_corridor
    from drivebench.routing.planner import DenseRoute
    xs = np.arange(0.0, 80.0)
    route = DenseRoute("Town01", (0,), np.stack([xs, np.zeros_like(xs)], 1), np.zeros_like(xs),
                       np.zeros(len(xs), int), (), 0)
    xy = np.array([[-6.0, 0.0], [20.0, 0.0], [-2.0, 3.0]])     # behind us, ahead, behind-beside
    heading = np.array([0.0, 0.0, -0.17])                          # the third turns into our lane
    found = {i for _, _, i in actors_in_corridor(route, 0, xy, heading, np.array([19.0, 5.0, 12.0]),
                                                  np.full(3, 1.0), 1.0)}
    assert found == {1, 2}


RAMP_CASES = [(100.0, 20.0), (150.0, 20.0), (200.0, 15.0)]   # (s on the highway lane, speed) of the priority car


def drive_ramp(blind: bool, s0: float, v: float):
    """Town06 interchange Y2: up the ramp (lane 70), through its yield gate and the 5.6 m/s right
    connector 173 onto the highway lane 44, which connector 171 from highway lane 38 also feeds."""
    from agents.expert import ExpertAgent
    from drivebench.agent import RoutePlan
    from drivebench.env import DriveEnv, EnvOptions
    from drivebench.routing.route_file import RouteSpec
    from drivebench.routing.weather import Weather
    from drivebench.world.towns import load_town
    from tests.conftest import EMPTY
    town = load_town("Town06")
    ramp, out = town.lanes[70], town.lanes[44]
    wps = np.array([[*ramp.geom.position(120, 0), 90.0], [*out.geom.position(120, 0), 0.0]])
    env = DriveEnv(RouteSpec("ramp", "Town06", wps, Weather("Cloudy", "Noon")), 0, EnvOptions(world=EMPTY))
    obs, _ = env.reset(seed=0)
    npc = env.world.traffic.add_scripted(38, s0, v, [171])
    agent = ExpertAgent()
    agent.reset(RoutePlan("ramp", "Town06", wps, env.dense))
    if blind:   # the gate's yield rule only: no watch on the merge behind it
        agent.crossing.conflicts = lambda *args, **kwargs: []
    hits, done, truncated = 0, False, False
    while not (done or truncated):
        obs, _, done, truncated, info = env.step(agent.act(obs))
        hits += sum(c.other_id == npc.id for c in info["events"].contacts)
    return hits, env.criteria.completion.completed


@pytest.mark.parametrize("s0,v", RAMP_CASES)
def test_the_expert_watches_the_merge_behind_a_ramps_yield_gate(s0, v):
    """The gate's 4 s gap is what NPCs use; the connector behind it is driven at 5.6 m/s, so a car
    that was 4+ s away at the gate can still meet us where the lanes join (route 31 seed 0)."""
    assert drive_ramp(False, s0, v) == (0, True)
    assert drive_ramp(True, s0, v)[0] > 0      # the gate's rule alone: hit where the lanes join


def test_at_an_interchange_only_the_merging_connector_is_watched():
    """On the priority side the ramp's cars give way to us (waiting for them blocked route 26 seed 2)."""
    from agents.expert.crossing_traffic import CrossingWatch
    from drivebench.routing.planner import plan_route
    from drivebench.world.towns import load_town
    town = load_town("Town06")
    ramp, out = town.lanes[70], town.lanes[44]
    wps = np.array([[*ramp.geom.position(120, 0), 90.0], [*out.geom.position(120, 0), 0.0]])
    watch = CrossingWatch(town, plan_route(town, wps))
    assert watch.watched(town.lanes[173])        # the ramp's right turn, yielding to 171
    assert not watch.watched(town.lanes[171])    # the highway's straight connector: priority
