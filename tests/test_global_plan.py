"""The global plan targets come from: the leaderboard's downsampled route (road-option changes, at
most 50 m apart, the last point), and the route file's waypoints for data and networks made before."""
import numpy as np
import pytest

import drivebench
from drivebench.env import target_point_at
from drivebench.routing.global_plan import downsample, plan_indices, previous_plan_point, road_options
from drivebench.routing.planner import plan_route
from drivebench.routing.suites import load_suite
from drivebench.world.towns import load_town


def test_downsample_keeps_option_changes_lane_changes_every_50_m_and_the_end():
    points = np.array([[float(x), 0.0] for x in range(200)])
    options = ["lanefollow"] * 80 + ["left"] * 20 + ["lanefollow"] * 40 + ["changelaneright"] + ["lanefollow"] * 59
    keep = downsample(points, options).tolist()
    # the start, 52 m on (51 m summed and the next point), the turn's entry and exit, the lane change,
    # no option-change point right after a lane change, 50 m sampling again, the end
    assert keep == [0, 52, 80, 100, 140, 192, 199]
    assert np.diff(keep).max() <= 53


def test_on_a_suite_route_the_plan_marks_each_junction_and_targets_stay_near():
    route = load_suite("longest6-like")[0]
    town = load_town(route.town)
    dense = plan_route(town, route.waypoints)
    plan = plan_indices(dense, town, "leaderboard", route.waypoints)
    options = road_options(dense, town)
    turns = [i for i in range(1, len(options)) if options[i] != options[i - 1]]
    assert set(turns) <= set(plan.tolist())                     # every entry into and exit from a turn
    assert np.diff(plan).max() <= 53 and plan[-1] == len(dense.points) - 1
    old = plan_indices(dense, town, "route", route.waypoints)
    far = [float(np.linalg.norm(target_point_at(dense.points, p, k, dense.points[k], float(dense.headings[k]))))
           for p in (plan, old) for k in range(0, len(dense.points) - 1, 7)]
    half = len(far) // 2
    assert max(far[:half]) <= 53.0 + 4.0      # never farther than the next plan point past the 4 m rule
    assert max(far[half:]) > max(far[:half])                     # the route file's waypoints lie farther apart
    with pytest.raises(ValueError, match="target plan 'dense'"):
        plan_indices(dense, town, "dense", route.waypoints)


def test_the_plan_is_a_measurements_option_and_old_data_keeps_the_route_files_points():
    from drivebench.env import recorded_target_plan
    from drivebench.sensors.rig import sensor_options
    assert sensor_options([("measurements", {"target_plan": "route"})])["target_plan"] == "route"
    with pytest.raises(ValueError, match="sensor 'measurements': target_plan 'dense'"):   # before any route runs
        sensor_options([("measurements", {"target_plan": "dense"})])
    assert recorded_target_plan({}) == "route" and recorded_target_plan({"target_plan": "leaderboard"}) == "leaderboard"
    env = drivebench.make_env("mini", 0, seed=0)
    legacy = drivebench.make_env("mini", 0, seed=0, target_plan="route")
    assert env.options.target_plan == "leaderboard" and len(env.plan_index) > len(legacy.plan_index)
    with pytest.raises(ValueError, match="target_plan 'gps'"):
        drivebench.make_env("mini", 0, seed=0, target_plan="gps")


def test_the_plan_point_before_a_target_is_found_by_the_target_s_place_and_none_off_the_plan():
    plan = np.array([[0.0, 0.0], [40.0, 0.0], [60.0, 20.0], [110.0, 20.0]])
    assert previous_plan_point(plan, np.array([60.0, 20.01])).tolist() == [40.0, 0.0]   # float rounding
    assert previous_plan_point(plan, np.array([110.0, 20.0, 0.0])).tolist() == [60.0, 20.0]
    assert previous_plan_point(plan, np.array([0.0, 0.0])) is None                      # the start
    assert previous_plan_point(plan, np.array([60.0, 21.0])) is None                    # not a plan point
