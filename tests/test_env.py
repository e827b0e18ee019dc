"""The gymnasium env: conformance, determinism, input errors."""
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import drivebench
from drivebench.world.ego import Control


def test_check_env_passes():
    env = drivebench.make_env("mini", 0, seed=0)
    check_env(env, skip_render_check=True)


def test_registered_id():
    env = gym.make("drivebench/Route-v0", suite="mini", route=2, seed=1)
    obs, info = env.reset(seed=1)
    assert info["town"] == "Town03" and obs["target_point"].shape == (2,)


def _trajectory(seed: int, steps: int = 120) -> np.ndarray:
    env = drivebench.make_env("mini", 2, seed=seed)
    obs, _ = env.reset(seed=seed)
    out = []
    for k in range(steps):
        obs, *_ = env.step(Control(steer=0.05 * np.sin(k / 10), throttle=0.4))
        v = obs["privileged"]["vehicles"][: int(obs["privileged"]["vehicle_count"][0])]
        out.append(np.concatenate([obs["position"], obs["speed"], v[:, 1:3].ravel()]))
    return np.concatenate(out)


TRAJECTORY_SCRIPT = """
import sys; sys.path.insert(0, {root!r})
from tests.test_env import _trajectory
import numpy as np, hashlib
print(hashlib.sha256(_trajectory(5).tobytes()).hexdigest())
"""


def test_same_seed_same_trajectory_in_one_and_many_processes():
    import hashlib
    from pathlib import Path
    a, b = _trajectory(5), _trajectory(5)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, _trajectory(6)) if len(a) == len(_trajectory(6)) else True
    root = str(Path(__file__).resolve().parents[1])
    out = subprocess.run([sys.executable, "-c", TRAJECTORY_SCRIPT.format(root=root)], capture_output=True,
                         text=True, check=True).stdout.strip()
    assert out == hashlib.sha256(a.tobytes()).hexdigest()


def test_bad_inputs_are_named():
    with pytest.raises(TypeError, match="privilegd"):
        drivebench.make_env("mini", 0, privilegd=True)
    env = drivebench.make_env("mini", 0)
    env.reset()
    with pytest.raises(ValueError, match="non-finite"):
        env.step(np.array([np.nan, 0.0, 0.0]))
    _, _, _, _, info = env.step(np.array([2.0, 0.5, 0.0]))
    assert info["clipped"] and info["control"].steer == 1.0


def test_events_and_target_point():
    env = drivebench.make_env("mini", 5, seed=0)
    obs, _ = env.reset()
    assert obs["target_point"][0] > 0  # ahead of the ego
    _, reward, _, _, info = env.step(Control(throttle=1.0))
    ev = info["events"]
    assert ev.lane.lane >= 0 and ev.lane.angle < 10 and ev.time == pytest.approx(0.1)
    assert ev.distance >= 0 and reward >= 0


def test_sensors_plug_into_the_env_and_pass_check_env():
    sensors = ("rgb", "depth", "semantics", "lidar", "bev", "bev_semantics", "objects")
    env = drivebench.make_env("mini", 2, seed=0, sensors=sensors, privileged=False)
    check_env(env, skip_render_check=True)
    obs, _ = env.reset(seed=0)
    assert obs["rgb"].shape == (160, 704, 3) and obs["bev"].shape == (3, 256, 256)
    assert 0 < int(obs["lidar_count"][0]) <= obs["lidar"].shape[0]
    assert "privileged" not in obs
    with pytest.raises(ValueError, match="radar"):
        drivebench.make_env("mini", 0, sensors=("radar",))
    cheap = drivebench.make_env("mini", 2, seed=0)
    assert "rgb" not in cheap.reset(seed=0)[0]  # nothing computed that was not asked for


def test_the_route_criteria_decide_when_an_episode_ends():
    """terminated when the route fails (here: blocked for 180 s), with the criteria's own reason."""
    env = drivebench.make_env("mini", 0, seed=0)
    env.reset(seed=0)
    terminated = truncated = False
    steps = 0
    while not (terminated or truncated):
        _, reward, terminated, truncated, info = env.step(Control(brake=1.0))
        steps += 1
        assert reward == 0.0
    assert terminated and not truncated and env.criteria.failure == "Agent got blocked"
    assert [i.key for i in info["infractions"]] == ["vehicle_blocked"]
    # standing from the first step (t = 0.1 s), blocked 180 s later
    assert steps == 1801 and info["route_completion"] == env.criteria.completion.percentage == 0.0
    assert info["events"].ego.speed == 0.0 and info["events"].time == pytest.approx(180.1)


def test_privileged_tables_follow_their_named_columns():
    from drivebench.world.actor_tables import VEHICLE_COLUMNS, WALKER_COLUMNS, VehicleColumn, WalkerColumn
    env = drivebench.make_env("mini", 2, seed=1)
    obs, _ = env.reset(seed=1)
    priv = obs["privileged"]
    n = int(priv["vehicle_count"][0])
    assert n > 0 and priv["vehicles"].shape[1] == len(VEHICLE_COLUMNS)
    assert priv["walkers"].shape[1] == len(WALKER_COLUMNS)
    npcs = {v.id: v for v in env.world.traffic.npcs}
    for row in priv["vehicles"][:n]:
        npc = npcs[int(row[VehicleColumn.ID])]
        assert row[VehicleColumn.LENGTH] == pytest.approx(npc.length) and row[VehicleColumn.SPEED] == pytest.approx(npc.speed)
        assert row[VehicleColumn.LEVEL] == env.town.lanes[npc.lane].level
    for name in ("X", "Y", "HEADING", "SPEED"):   # the pose columns the label code reads from both tables
        assert VehicleColumn[name] == WalkerColumn[name]


@pytest.mark.parametrize("action, message", [
    (np.array([0.0, 0.5]), r"shape \(2,\)"), (np.zeros(4), r"shape \(4,\)"), (0.5, "expected a Control"),
    ({"steer": 0.0}, "expected a Control"), (["a", "b", "c"], "expected numbers")])
def test_actions_outside_the_action_space_are_refused(action, message):
    env = drivebench.make_env("mini", 0)
    env.reset()
    with pytest.raises(ValueError, match=message):
        env.step(action)
    env.step(np.array([0.0, 0.5, 0.0], np.float32))      # the action space's own arrays are fine


def test_reset_options_route_ranges_and_stepping_past_the_end_are_refused():
    env = drivebench.make_env("mini", 0)
    with pytest.raises(ValueError, match=r"takes no options, got \['route'\]"):
        env.reset(options={"route": 3})
    with pytest.raises(ValueError, match="picks 3 routes"):
        drivebench.make_env("mini", "0-2")
    env.reset()
    while True:
        *_, terminated, truncated, _ = env.step(Control(brake=1.0))
        if terminated or truncated:
            break
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(Control())
    env.reset()
    env.step(Control())
