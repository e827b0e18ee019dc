"""End to end: the privileged expert drives every mini route to its end without a collision."""
import pytest

import drivebench
from drivebench.agent import RoutePlan
from agents.expert import ExpertAgent


def drive(route: str, seed: int = 0):
    env = drivebench.make_env("mini", route, seed=seed)
    obs, _ = env.reset()
    agent = ExpertAgent()
    agent.reset(RoutePlan(env.route.id, env.route.town, env.route.waypoints, env.dense))
    contacts, red = [], []
    while True:
        obs, _, done, truncated, info = env.step(agent.act(obs))
        contacts += info["events"].contacts
        red += [c for c in info["events"].crossings if c.kind == "light" and c.state == "red"]
        if done or truncated:
            return done, info["route_completion"], contacts, red


@pytest.mark.slow
@pytest.mark.parametrize("route", ["0", "1", "2", "3", "4", "5"])
def test_expert_finishes_mini_route(route):
    done, rc, contacts, red = drive(route)
    assert done and rc > 99.0
    assert contacts == [] and red == []


def test_the_expert_stops_at_a_red_light_it_reaches_slowly_and_goes_on_green():
    """It used to creep over the line: past its stop point the stop target jumped to the line itself."""
    import numpy as np

    from drivebench.env import DriveEnv, EnvOptions
    from drivebench.routing.route_file import RouteSpec
    from drivebench.routing.weather import Weather
    from drivebench.world.towns import load_town
    from tests.conftest import EMPTY
    town = load_town("Town01")
    lane = town.lanes[0]                         # into a signalised T-junction, red for the first 25 s
    assert town.gates[lane.gate].kind == "signal"
    straight = next(c for c in lane.successors if town.lanes[c].turn == "straight")
    exit_lane = town.lanes[town.lanes[straight].successors[0]]
    wps = np.array([[*lane.geom.position(lane.length - 45, 0), np.degrees(lane.geom.heading_at(lane.length - 45))],
                    [*exit_lane.geom.position(30, 0), np.degrees(exit_lane.geom.heading_at(30))]])
    env = DriveEnv(RouteSpec("red", "Town01", wps, Weather("Cloudy", "Noon")), 0, EnvOptions(world=EMPTY))
    obs, _ = env.reset(seed=0)
    agent = ExpertAgent()
    agent.reset(RoutePlan("red", "Town01", wps, env.dense))
    keys, done, truncated = [], False, False
    while not (done or truncated):
        obs, _, done, truncated, info = env.step(agent.act(obs))
        keys += [i.key for i in info["infractions"]]
    assert keys == [] and env.criteria.completion.completed and env.world.time > 25.0


def test_a_car_near_either_end_of_a_flyover_lane_is_in_our_way_one_on_its_deck_is_not():
    """A flyover connector leaves the ground beside the road it branches off: a car slowing on its
    first metres is still at grade (route 34 seed 1 hit one the level filter had dropped)."""
    import numpy as np

    from drivebench.routing.planner import plan_route
    from drivebench.world.actor_tables import VEHICLE_COLUMNS
    from drivebench.world.actor_tables import VehicleColumn as V
    from drivebench.world.towns import load_town
    town = load_town("Town06")
    flyover = town.lanes[103]                        # a left turn at X0 up onto the deck (level 1)
    road = town.lanes[flyover.predecessors[0]]       # the ground-level road it branches off
    assert flyover.level == 1 and road.level == 0
    wps = np.array([[*road.geom.position(100, 0), np.degrees(road.geom.heading_at(100))],
                    [*road.geom.position(300, 0), np.degrees(road.geom.heading_at(300))]])
    agent = ExpertAgent()
    agent.reset(RoutePlan("r", "Town06", wps, plan_route(town, wps)))
    rows = np.zeros((3, len(VEHICLE_COLUMNS)))
    for row, s in zip(rows, (5.0, flyover.length / 2, flyover.length - 5.0)):
        row[V.X:V.Y + 1] = flyover.geom.position(s, 0)
        row[V.HEADING], row[V.LEVEL] = flyover.geom.heading_at(s), flyover.level
    assert agent.on_our_level(rows).tolist() == [True, False, True]
