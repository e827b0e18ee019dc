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
