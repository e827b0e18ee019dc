"""The expert's merge: it finds the route's lane change, sees the cars of the target lane beside the
route, waits in its own lane (matching speed) for a gap instead of stopping at the change point, and
changes into the gap without a contact."""
import numpy as np
import pytest

from agents.expert import ExpertAgent
from agents.expert.lane_change import (LATE_MARGIN, LATER_CHANGE_ROOM, PASS_MARGIN, LaneCar, cars_in_lane, find_lane_change,
                                       lane_offsets, merge)
from drivebench.agent import RoutePlan
from drivebench.routing.planner import plan_route
from drivebench.world.towns import load_town

MEDIAN, MIDDLE, KERB = 0, 1, 2   # Town06: a 333 m three-lane highway, lanes by uid


@pytest.fixture(scope="module")
def highway():
    """Town06 and a route from the middle lane (s = 20) to the kerb lane (s = 300) of one road."""
    town = load_town("Town06")
    a, b = town.lanes[MIDDLE], town.lanes[KERB]
    wps = np.array([[*a.geom.position(20, 0), np.degrees(a.geom.heading_at(20))],
                    [*b.geom.position(300, 0), np.degrees(b.geom.heading_at(300))]])
    return town, plan_route(town, wps), wps


def test_the_lane_change_is_found_with_the_stretch_where_the_lanes_run_side_by_side(highway):
    town, route, _ = highway
    change = find_lane_change(route, town, 0, 50)
    assert (change.from_lane, change.target) == (MIDDLE, KERB)
    assert route.lane_of_point[change.index] == KERB and route.lane_of_point[change.index - 1] == MIDDLE
    assert change.last == len(route.points) - 1          # the whole road: the route ends on it
    assert find_lane_change(route, town, change.index + 1, 50) is None
    assert find_lane_change(route, town, 0, change.index - 1) is None   # beyond the horizon


def test_lane_offsets_follow_the_routes_blend_from_one_lane_into_the_other(highway):
    town, route, _ = highway
    change = find_lane_change(route, town, 0, 50)
    stay, into = lane_offsets(route, town, change, MIDDLE), lane_offsets(route, town, change, KERB)
    width = town.lanes[KERB].width
    assert stay[0] == pytest.approx(0.0, abs=0.01) and into[0] == pytest.approx(-width, abs=0.01)  # kerb: right
    assert stay[-1] == pytest.approx(width, abs=0.01) and into[-1] == pytest.approx(0.0, abs=0.01)
    assert np.all(np.diff(stay) >= -1e-6)                 # the route drifts right monotonically


def kerb_lane_cars(highway, places: list[tuple[int, float]], heading: np.ndarray, speed: np.ndarray):
    """`cars_in_lane` for the fixture's change into the kerb lane, cars at (lane, s) of 4.5 m."""
    town, route, _ = highway
    change = find_lane_change(route, town, 0, 50)
    into = lane_offsets(route, town, change, KERB)
    xy = np.array([town.lanes[uid].geom.position(s, 0) for uid, s in places])
    return cars_in_lane(route, into, 0, len(route.points), xy, heading, speed, np.full(len(places), 4.5))


def test_cars_in_the_target_lane_are_placed_along_the_route_and_no_others(highway):
    heading = np.array([0.0, 0.0, 0.0, np.pi])           # the last drives against the lane
    cars = kerb_lane_cars(highway, [(KERB, 30), (MIDDLE, 40), (MEDIAN, 30), (KERB, 200)], heading,
                          np.array([5.0, 6.0, 7.0, 8.0]))
    assert [c.speed for c in cars] == [5.0]
    assert cars[0].along == pytest.approx(30 - 20, abs=1.0)   # the route starts at s = 20 (and blends sideways)


def test_a_car_changing_into_the_target_lane_counts_as_in_it_and_one_changing_elsewhere_does_not(highway):
    drift = -np.arctan2(1.0, 14.0)                       # an NPC's lane change at 14 m/s: 1 m/s to the right
    heading = np.array([drift, drift, 0.0])              # into the kerb lane; into the middle one; straight on
    cars = kerb_lane_cars(highway, [(MIDDLE, 60), (MEDIAN, 60), (MIDDLE, 80)], heading, np.full(3, 14.0))
    assert [round(c.along) for c in cars] == [60 - 20]


@pytest.mark.parametrize("car,go,target", [
    (None, True, None),                                   # empty lane
    (LaneCar(100.0, 15.0, 4.5), False, 15.0 - PASS_MARGIN),   # beside us at our pace: drop behind it
    (LaneCar(92.0, 18.0, 4.5), False, 18.0 - PASS_MARGIN),    # behind, faster: let it pass
    (LaneCar(92.0, 10.0, 4.5), False, None),              # behind, much slower: the gap opens by itself
    (LaneCar(103.0, 3.0, 4.5), False, None),              # just ahead, much slower: pass it, then change
    (LaneCar(103.0, 25.0, 4.5), False, None),             # just ahead, much faster: the gap opens by itself
    (LaneCar(130.0, 15.0, 4.5), True, None),              # far enough ahead
    (LaneCar(60.0, 15.0, 4.5), True, None),               # far enough behind, not closing
    (LaneCar(60.0, 30.0, 4.5), False, 30.0 - PASS_MARGIN),   # ... closing at 15 m/s
    (LaneCar(92.8, 0.0, 4.5), True, None),                # 2.5 m behind, standing: in front of it
    (LaneCar(92.8, 3.0, 4.5), False, None),               # 2.5 m behind, moving: not (the gap opens)
])
def test_merge_goes_into_a_gap_and_otherwise_matches_speed(car, go, target):
    from agents.expert.lane_change import LaneChange
    change = LaneChange(index=50, from_lane=MIDDLE, target=KERB, last=400)
    plan = merge(change, [] if car is None else [car], progress=100, speed=15.0, cruise=15.0, ego_length=4.9)
    assert plan.go == go
    assert plan.target_speed == (None if target is None else pytest.approx(target))
    assert plan.stop_at == pytest.approx(400 - LATE_MARGIN - 100)


@pytest.mark.parametrize("progress,speed,stop_at", [
    (300, 15.0, 400 - LATE_MARGIN - 300),        # far from the road's end: LATE_MARGIN before it
    (380, 10.0, 10.0 ** 2 / (2 * 3.0)),          # 10 m before that point at 10 m/s: a comfortable stop past it
    (396, 12.0, 400 - 396 - 4.9 / 2),            # ... but no further than the road goes
])
def test_the_wait_for_a_gap_stops_before_the_roads_end_without_a_full_brake(progress, speed, stop_at):
    from agents.expert.lane_change import LaneChange
    change = LaneChange(index=50, from_lane=MIDDLE, target=KERB, last=400)
    plan = merge(change, [LaneCar(progress, speed, 4.5)], progress=progress, speed=speed, cruise=15.0,
                 ego_length=4.9)
    assert not plan.go and plan.stop_at == pytest.approx(stop_at)


class RouteFollower(ExpertAgent):
    """The expert without its merge: it follows the route into the target lane at the change point."""

    def plan_lane_change(self, obs, pos, speed):
        return None


def highway_env(wps):
    from drivebench.env import DriveEnv, EnvOptions
    from drivebench.routing.route_file import RouteSpec
    from drivebench.routing.weather import Weather
    from tests.conftest import EMPTY
    return DriveEnv(RouteSpec("merge", "Town06", wps, Weather("Cloudy", "Noon")), 0, EnvOptions(world=EMPTY))


def drive(highway, agent_cls, npc_speed: float):
    town, _, wps = highway
    env = highway_env(wps)
    obs, _ = env.reset(seed=0)
    npc = env.world.traffic.add_scripted(KERB, 0.0, npc_speed, [])  # in the target lane, 20 m behind us
    agent = agent_cls()
    agent.reset(RoutePlan("merge", "Town06", wps, env.dense))
    contacts, lateral_at_change, done, truncated = [], None, False, False
    change = find_lane_change(env.dense, town, 0, 50)
    while not (done or truncated):
        obs, _, done, truncated, info = env.step(agent.act(obs))
        contacts += [c for c in info["events"].contacts if c.other_id == npc.id]
        if lateral_at_change is None and agent.progress >= change.index:
            lateral_at_change = float(town.lanes[MIDDLE].geom.local_coordinates(env.world.ego.position)[1])
    return contacts, lateral_at_change, env.criteria.completion.completed


def test_the_expert_lets_the_car_in_the_target_lane_pass_and_changes_behind_it(highway):
    contacts, lateral, completed = drive(highway, ExpertAgent, npc_speed=8.0)
    assert contacts == [] and completed
    assert abs(lateral) < 1.0        # at the route's change point it was still in its own lane


def test_a_driver_that_follows_the_route_into_the_target_lane_hits_that_car(highway):
    contacts, lateral, _ = drive(highway, RouteFollower, npc_speed=8.0)
    assert contacts


def test_the_first_of_two_changes_on_a_road_stops_early_enough_to_leave_room_for_the_second():
    town = load_town("Town06")
    a, b = town.lanes[MEDIAN], town.lanes[KERB]
    route = plan_route(town, np.array([[*a.geom.position(20, 0), 0.0], [*b.geom.position(300, 0), 0.0]]))
    first = find_lane_change(route, town, 0, 200)
    second = find_lane_change(route, town, first.index + 1, 200)
    assert (first.target, first.later, second.target, second.later) == (MIDDLE, 1, KERB, 0)
    assert first.last == second.last
    early = merge(first, [LaneCar(100.0, 15.0, 4.5)], progress=100, speed=15.0, cruise=15.0, ego_length=4.9)
    late = merge(second, [LaneCar(100.0, 15.0, 4.5)], progress=100, speed=15.0, cruise=15.0, ego_length=4.9)
    assert late.stop_at - early.stop_at == pytest.approx(LATER_CHANGE_ROOM)


def test_two_lane_changes_in_a_row_each_wait_for_their_own_gap():
    """Median to kerb: two changes 25 m apart. A car in the middle lane makes the expert wait past the
    second change point; the second change is then merged into too (it used to jump straight onto the
    route's kerb-lane points, into the car there)."""
    town = load_town("Town06")
    a, b = town.lanes[MEDIAN], town.lanes[KERB]
    wps = np.array([[*a.geom.position(20, 0), 0.0], [*b.geom.position(300, 0), 0.0]])
    env = highway_env(wps)
    obs, _ = env.reset(seed=0)
    npcs = [env.world.traffic.add_scripted(MIDDLE, 0.0, 8.0, []), env.world.traffic.add_scripted(KERB, 0.0, 11.0, [])]
    agent = ExpertAgent()
    agent.reset(RoutePlan("merge", "Town06", wps, env.dense))
    contacts, waited_for, done, truncated = [], set(), False, False
    while not (done or truncated):
        obs, _, done, truncated, info = env.step(agent.act(obs))
        contacts += [c for c in info["events"].contacts if c.other_id in {n.id for n in npcs}]
        if agent.holding:
            waited_for.add(agent.change.target)
    assert contacts == [] and env.criteria.completion.completed
    assert waited_for == {MIDDLE, KERB}
