"""The path-and-speed plan arm (`--plan path`): its labels from a route's own frames, its two-hot
speed targets, the waypoints it derives, its controller, and a network that trains and drives."""
import csv

import numpy as np
import pytest
import torch

from agents.driving.controller import ControllerConfig, WaypointController
from agents.models.builders import build_model
from agents.models.path_plan import SPEED_BINS, expected_speed, target_speed, two_hot, waypoints_along
from agents.training.checkpoints import read_meta, save_weights
from agents.training.collect import CollectConfig, collect
from agents.training.dataset import DrivingDataset, path_labels_for
from agents.training.distill import DistillConfig, distill
from agents.training.path_labels import route_paths, target_speeds
from agents.training.train import TrainConfig, TrainError, train, with_defaults

EVERY = 5   # agent steps between frames at 2 Hz


def straight_route(frames: int, speed: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Poses, waypoint labels and steps of a car driving east at `speed`, a frame every 0.5 s."""
    t = 0.5 * np.arange(frames)
    poses = np.stack([speed * t, np.zeros(frames), np.zeros(frames)], 1)
    wps = np.stack([np.stack([speed * 0.5 * k * np.ones(frames), np.zeros(frames)], 1) for k in range(1, 5)], 1)
    return poses, wps, EVERY * np.arange(frames)


def test_a_straight_drive_gives_points_a_metre_apart_and_masks_what_lies_beyond_the_known_trajectory():
    poses, wps, steps = straight_route(10, 2.0)          # 1 m per 0.5 s: 9 m of frames, then 4 m of labels
    paths, masks = route_paths(poses, wps, steps, EVERY)
    assert np.allclose(paths[0], np.stack([np.arange(1, 13), np.zeros(12)], 1), atol=1e-6)
    assert masks[0].all()                                 # 9 + 4 = 13 m known from the first frame
    assert masks[-1].sum() == 4                           # the last frame knows only its own 4 m of labels
    steps[5:] += 100                                      # a burst dropped frames between frames 4 and 5
    paths, masks = route_paths(poses, wps, steps, EVERY)
    assert masks[0].sum() == 8                            # frames 0-4 (4 m) and frame 4's labels (4 m)
    assert masks[5].sum() == 8                            # frames 5-9 and frame 9's labels


def test_the_path_follows_a_turn_in_the_frame_of_each_frame():
    r, speed, n = 10.0, 4.0, 24                           # a left circle of 10 m radius at 4 m/s
    t = 0.5 * np.arange(n + 4)
    a = speed * t / r
    world = np.stack([r * np.sin(a), r * (1 - np.cos(a)), a], 1)
    poses, steps = world[:n], EVERY * np.arange(n)
    wps = np.stack([np.stack([r * np.sin(a[i + k] - a[i]), r * (1 - np.cos(a[i + k] - a[i]))], 1)[:, :]
                    for i in range(n) for k in [np.arange(1, 5)]])
    paths, masks = route_paths(poses, wps, steps, EVERY)
    radius = np.linalg.norm(paths[3] - np.array([0.0, r]), axis=1)
    assert masks[3].all() and np.abs(radius - r).max() < 0.1      # on the circle, within the 2 Hz chords
    assert paths[3][-1, 1] > 5.0                                  # to the left, in frame 3's own frame


def test_two_hot_targets_average_back_to_the_speed_and_clip_to_the_bins():
    bins = torch.tensor(SPEED_BINS)
    speeds = torch.tensor([0.0, 0.4, 3.0, 11.5, 40.0])
    soft = two_hot(speeds, bins)
    assert torch.allclose(soft.sum(1), torch.ones(5))
    assert torch.allclose((soft * bins).sum(1), torch.tensor([0.0, 0.4, 3.0, 11.5, 23.0]))
    assert torch.allclose(expected_speed(torch.log(soft + 1e-9), bins), (soft * bins).sum(1), atol=1e-4)
    assert np.allclose(target_speeds(np.array([[[1.0, 0.0], [2.5, 0.0], [4.0, 0.0], [5.0, 0.0]]])), [3.0])


def test_the_target_speed_is_the_expectation_unless_standing_is_likely_enough():
    """Half stop, half 4.5 m/s: the expectation is 2.25 m/s; above TransFuser++'s 0.5 on the
    standing bin, the plan stops; the default rule (1.0) never does."""
    logits = np.log(np.array([0.55, 0, 0, 0.45, 0, 0, 0, 0, 0]) + 1e-12)
    assert target_speed(logits, SPEED_BINS) == pytest.approx(0.45 * 4.5, abs=1e-6)
    assert target_speed(logits, SPEED_BINS, 0.5) == 0.0
    assert target_speed(logits, SPEED_BINS, 0.6) == pytest.approx(0.45 * 4.5, abs=1e-6)
    assert target_speed(logits, SPEED_BINS) == pytest.approx(
        float(expected_speed(torch.tensor(logits)[None], torch.tensor(SPEED_BINS, dtype=torch.float64))), abs=1e-9)


def test_waypoints_are_read_along_the_path_at_the_speed_and_extrapolated_past_its_end():
    path = torch.stack([torch.arange(1, 13).float(), 0.5 * torch.arange(1, 13).float()], 1)[None]
    got = waypoints_along(path, torch.tensor([[0.0, 0.5, 6.25, 14.0]]), 1.0)[0]
    assert torch.allclose(got, torch.tensor([[0.0, 0.0], [0.5, 0.25], [6.25, 3.125], [14.0, 7.0]]))


def test_the_path_controller_steers_along_the_path_and_brakes_for_a_standing_target():
    ctl = WaypointController(ControllerConfig())
    left = np.stack([np.arange(1, 13), 0.1 * np.arange(1, 13) ** 2], 1).astype(float)
    wps = np.array([[1.0, 0.0], [2.0, 0.0], [3.0, 0.0], [4.0, 0.0]])    # straight: the path decides
    turn = ctl.control(wps, 3.0, path=left, target_speed=4.0)
    assert turn.steer < -0.05 and turn.brake == 0.0 and turn.throttle > 0    # CARLA: negative steers left
    stop = WaypointController(ControllerConfig()).control(wps, 3.0, path=left, target_speed=0.2)
    assert stop.brake == 1.0 and stop.throttle == 0.0
    assert WaypointController(ControllerConfig()).control(wps, 3.0).steer == pytest.approx(0.0)


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    out = tmp_path_factory.mktemp("path") / "d"
    collect(CollectConfig(suite="mini", routes="0-1", out=str(out), max_steps=120), progress=False)
    return out


def test_collected_frames_give_path_labels_that_start_on_their_own_waypoints(data):
    cfg = build_model("transfuser", "compact", plan="path").cfg
    ds = DrivingDataset(data, "all", augment=None, path=path_labels_for(cfg))
    sample = ds[0]
    wps, path, mask = sample["waypoints"].numpy(), sample["path"].numpy(), sample["path_mask"].numpy()
    assert path.shape == (12, 2) and sample["target_speed"].shape == (len(SPEED_BINS),)
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(np.vstack([[0, 0], wps]), axis=0), axis=1))])
    within = (np.arange(1, 13) <= arc[-1]) & (mask > 0)
    for p in path[within]:          # on the polyline of its own waypoints
        d = min(np.linalg.norm(p - q) for q in np.linspace(np.vstack([[0, 0], wps])[:-1], wps, 50).reshape(-1, 2))
        assert d < 0.05
    assert "path" not in DrivingDataset(data, "all", augment=None)[0]


def test_a_path_network_trains_on_path_and_speed_logs_the_derived_waypoint_loss_and_distils_within_its_plan(data, tmp_path):
    cfg = TrainConfig(data=str(data), out=str(tmp_path / "run"), epochs=1, batch_size=4, max_steps_per_epoch=2,
                      plan="path")
    train(cfg)
    row = list(csv.DictReader((tmp_path / "run" / "epochs.csv").open()))[0]
    assert {"train_path", "train_target_speed", "val_path", "val_waypoints"} <= set(row)
    meta = read_meta(tmp_path / "run" / "best.safetensors")
    assert meta["model_config"]["plan"] == "path" and meta["train_config"]["plan"] == "path"
    teacher = str(tmp_path / "run" / "best.safetensors")
    with pytest.raises(TrainError, match="the teacher plans 'path', the student would plan 'waypoints'"):
        distill(DistillConfig(data=str(data), out=str(tmp_path / "kd"), teacher=teacher, epochs=1, batch_size=4,
                              max_steps_per_epoch=1))
    distill(DistillConfig(data=str(data), out=str(tmp_path / "kd"), teacher=teacher, epochs=1, batch_size=4,
                          max_steps_per_epoch=2, plan="path", regime="full"))
    row = list(csv.DictReader((tmp_path / "kd" / "epochs.csv").open()))[0]
    assert float(row["train_kd_waypoints"]) > 0 and read_meta(tmp_path / "kd" / "best.safetensors")["model_config"]["plan"] == "path"
    from agents.training.open_loop import OpenLoopConfig, open_loop   # read with its agent's stop rule
    stops = open_loop([teacher], OpenLoopConfig(str(data), "all", frames=3, brake_probability=1e-9))
    assert (stops["network_brakes"] == 1.0).all()


def test_a_path_transfuser_drives_a_mini_route_on_its_path(tmp_path):
    import drivebench
    from agents.driving.agent import TransFuserAgent
    from drivebench.agent import RoutePlan
    from drivebench.sensors.rig import sensor_options
    net = build_model("transfuser", "compact", plan="path")
    path = tmp_path / "path.safetensors"
    save_weights(path, net, {"model": "transfuser", "preset": "compact", "model_config": _config(net)})
    agent = TransFuserAgent()
    agent.setup({"checkpoint": str(path)})                  # onnxruntime, checked against PyTorch
    rig = sensor_options((s.id, s.options) for s in agent.sensors())
    env = drivebench.make_env("mini", 0, seed=0, privileged=False, **rig)
    obs, _ = env.reset(seed=0)
    agent.reset(RoutePlan(env.route.id, env.route.town, env.route.waypoints, env.dense))
    for _ in range(5):
        plan = agent.predict(obs)
        assert plan["path"].shape == (12, 2) and 0.0 <= plan["target_speed"] <= SPEED_BINS[-1]
        obs, *_ = env.step(agent.act(obs))
    assert agent.predicted.shape == (4, 2)
    stopping = TransFuserAgent()                            # TransFuser++'s rule: a likely stop stops
    stopping.setup({"checkpoint": str(path), "runtime": "torch", "brake_probability": "1e-9"})
    stopping.reset(RoutePlan(env.route.id, env.route.town, env.route.waypoints, env.dense))
    assert stopping.predict(obs)["target_speed"] == 0.0
    assert stopping.act(obs).brake == 1.0 and stopping.plan_reading() == (0.0, True)


def test_brake_probability_is_refused_off_a_path_plan_or_outside_0_1(tmp_path):
    from agents.driving.agent import TransFuserAgent
    net = build_model("transfuser", "compact")
    path = tmp_path / "wp.safetensors"
    save_weights(path, net, {"model": "transfuser", "preset": "compact", "model_config": _config(net)})
    with pytest.raises(ValueError, match="plan is 'waypoints'.*--plan path"):
        TransFuserAgent().setup({"checkpoint": str(path), "brake_probability": "0.5"})
    with pytest.raises(ValueError, match=r"probability in \(0, 1\]"):
        TransFuserAgent().setup({"checkpoint": str(path), "brake_probability": "1.5"})


def _config(net) -> dict:
    from agents.training.checkpoints import config_dict
    return config_dict(net.cfg)


def test_a_run_saved_before_a_setting_existed_resumes_with_its_default():
    saved = {"model": "transfuser", "weights": {"waypoints": 1.0}}
    full = with_defaults(saved, {"model": "x", "plan": "waypoints", "weights": {"waypoints": 2.0, "path": 1.0}})
    assert full == {"model": "transfuser", "plan": "waypoints", "weights": {"waypoints": 1.0, "path": 1.0}}
