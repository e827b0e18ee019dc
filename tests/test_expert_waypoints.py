"""The diagnostic agent that drives the expert's plan through TransFuser's controller."""
import numpy as np

from agents.driving.oracle import ExpertWaypointsAgent, planned_distances, route_points_at
from drivebench.agent import RoutePlan


def test_planned_distances_hold_speed_and_stop_without_reversing():
    assert np.allclose(planned_distances(10.0, 0.0), [5, 10, 15, 20])
    braking = planned_distances(4.0, -4.0)                 # stands after 1 s, 2 m on
    assert np.allclose(braking, [1.5, 2.0, 2.0, 2.0])
    assert np.allclose(planned_distances(0.0, -3.0), 0.0)


def test_route_points_are_interpolated_and_end_at_the_route_end():
    points = np.stack([np.arange(10.0), np.zeros(10)], 1)
    assert np.allclose(route_points_at(points, 2, np.array([0.5, 1.25, 30.0])), [[2.5, 0], [3.25, 0], [9, 0]])


def test_it_drives_a_mini_route_at_the_expert_speed():
    from drivebench.env import DriveEnv, EnvOptions
    from drivebench.routing.suites import load_suite
    route = load_suite("mini")[5]
    env = DriveEnv(route, 0, EnvOptions(privileged=True))
    obs, _ = env.reset(seed=0)
    agent = ExpertWaypointsAgent()
    agent.reset(RoutePlan(route.id, route.town, env.route.waypoints, env.dense))
    for _ in range(100):
        obs, *_ = env.step(agent.act(obs))
    assert float(obs["speed"][0]) > 3.0 and agent.predicted.shape == (4, 2)


def test_the_expert_s_plan_can_be_steered_by_pursuit_and_an_unknown_steering_is_refused():
    import pytest
    from agents.driving.oracle import ExpertWaypointsAgent
    agent = ExpertWaypointsAgent()
    agent.setup({"steering": "pursuit"})
    assert agent.controller_cfg.steering == "pursuit"
    with pytest.raises(ValueError, match="steering 'stanley': expected one of angle, pursuit"):
        ExpertWaypointsAgent().setup({"steering": "stanley"})


def test_the_expert_s_path_and_speed_drive_a_mini_route_in_its_lane_through_the_path_controller():
    """The control of the `--plan path` arm: a right path and speed keep the car on its route."""
    import pytest
    from drivebench.env import DriveEnv, EnvOptions
    from drivebench.routing.suites import load_suite
    route = load_suite("mini")[1]                 # a 90-degree turn in its first 40 s
    env = DriveEnv(route, 0, EnvOptions(privileged=True))
    obs, _ = env.reset(seed=0)
    agent = ExpertWaypointsAgent()
    agent.setup({"plan": "path"})
    agent.reset(RoutePlan(route.id, route.town, env.route.waypoints, env.dense))
    worst, fastest, headings = 0.0, 0.0, []
    for _ in range(400):
        obs, _, done, truncated, _ = env.step(agent.act(obs))
        pos = np.asarray(obs["position"], float)
        worst = max(worst, float(np.min(np.linalg.norm(env.dense.points - pos, axis=1))))
        fastest = max(fastest, float(obs["speed"][0]))
        headings.append(float(obs["heading"][0]))
        if done or truncated:
            break
    # within 1 m of the route's 1-m samples (0.5 m on a straight); aiming 12 m ahead instead cuts it by 2.1 m
    assert np.ptp(np.unwrap(headings)) > 1.4 and fastest > 3.0 and worst < 1.0
    with pytest.raises(ValueError, match="plan='spline': expected one of waypoints, path"):
        ExpertWaypointsAgent().setup({"plan": "spline"})
