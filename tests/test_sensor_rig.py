"""Agents declare their sensors with options; the env builds exactly that rig."""
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import drivebench
from drivebench.sensors.rig import sensor_options


def test_declared_options_shape_the_observation():
    rig = sensor_options([("rgb", {"width": 160, "height": 80, "crop": 352}), ("depth", {}),
                          ("lidar", {"channels": 16, "columns": 512}), ("bev", {}), ("measurements", {})])
    assert rig["sensors"] == ("rgb", "depth", "lidar", "bev")       # not-env ids (measurements) ignored
    env = drivebench.make_env("mini", 0, seed=0, **rig)
    obs, _ = env.reset()
    assert obs["rgb"].shape == (80, 352, 3) and obs["depth"].shape == (80, 352)
    assert obs["lidar"].shape == (16 * 512, 3) and 0 < obs["lidar_count"][0] <= 16 * 512
    assert "semantics" not in obs
    check_env(env, skip_render_check=True)


def test_bad_sensor_options_name_the_sensor_and_the_option():
    with pytest.raises(ValueError, match=r"sensor 'lidar': unknown option\(s\) \['beams'\].*channels"):
        sensor_options([("lidar", {"beams": 32})])
    with pytest.raises(ValueError, match="share one rig"):
        sensor_options([("rgb", {"width": 160}), ("semantics", {"width": 320})])


def test_a_smaller_camera_sees_the_same_scene():
    camera = sensor_options([("semantics", {"width": 160, "height": 80, "crop": 352})])["camera"]
    small = drivebench.make_env("mini", 0, seed=0, sensors=("semantics",), camera=camera)
    full = drivebench.make_env("mini", 0, seed=0, sensors=("semantics",))
    a, b = small.reset()[0]["semantics"], full.reset()[0]["semantics"]
    share = lambda s, c: np.mean(s == c)
    for cls in (0, 2):                                               # sky/other and road, about the same share
        assert abs(share(a, cls) - share(b, cls)) < 0.05


def test_unknown_sensor_ids_are_refused_naming_the_known_ones():
    with pytest.raises(ValueError, match=r"unknown sensor id 'rgbb'; known ids: rgb, depth, semantics.*privileged"):
        sensor_options([("measurements", {}), ("rgbb", {})])
    with pytest.raises(ValueError, match="'privileged' takes no options"):
        sensor_options([("privileged", {"radius": 10})])


def test_the_target_point_rule_is_a_measurements_option():
    """Route points closer than `target_min_distance` are skipped: 4 m by default (TransFuser's agent),
    7.5 m for agents whose data was collected that way; a turn's entry point stays the target longer
    with 4 m (the target jumps to the turn's exit later)."""
    from drivebench.env import TARGET_MIN_DISTANCE, target_point_at
    assert TARGET_MIN_DISTANCE == 4.0 and "target_min_distance" not in sensor_options([("measurements", {})])
    assert sensor_options([("measurements", {"target_min_distance": 7.5})])["target_min_distance"] == 7.5
    with pytest.raises(ValueError, match=r"sensor 'measurements': unknown option\(s\) \['gps'\]"):
        sensor_options([("measurements", {"gps": True})])
    points = np.array([[float(x), 0.0] for x in range(20)] + [[19.0, -float(y)] for y in range(1, 20)])
    sparse = np.array([0, 19, 38])                       # start, the turn's entry, the turn's exit
    here = np.array([13.0, 0.0])                        # 6 m before the entry
    assert target_point_at(points, sparse, 13, here, 0.0, 4.0).tolist() == [6.0, 0.0]
    assert target_point_at(points, sparse, 13, here, 0.0, 7.5).tolist() == [6.0, -19.0]
    env = drivebench.make_env("mini", 0, seed=0, target_min_distance=7.5)
    assert env.options.target_min_distance == 7.5
