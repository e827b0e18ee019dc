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
