"""Two target points (ModelConfig.target_points 2, `--target-points 2`): the plan point before the
target point, handed to the agent by the world and rebuilt for every collected frame by one rule
(routing/global_plan.py, `previous_target_point`), read by the waypoint GRU beside the target."""
import numpy as np
import pytest
import torch

import drivebench
from agents.models.builders import build_from_checkpoint, build_model
from agents.training.checkpoints import config_dict, read_meta, save_weights
from agents.training.collect import CollectConfig, collect
from agents.training.dataset import DrivingDataset
from agents.training.frames import MEASUREMENTS, TARGET_COLUMNS
from drivebench.env import DriveEnv
from drivebench.routing.global_plan import previous_target_point
from drivebench.routing.suites import load_suite
from drivebench.world.geometry import to_local, to_world


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    out = tmp_path_factory.mktemp("tp2") / "d"
    collect(CollectConfig(suite="mini", routes="0-2", out=str(out), max_steps=100, view_shift=True), progress=False)
    return out


def two_point_checkpoint(tmp_path, model: str = "transfuser", **overrides):
    torch.manual_seed(0)
    net = build_model(model, "compact", target_points=2, **overrides)
    path = tmp_path / f"{model}_tp2.safetensors"
    save_weights(path, net, {"model": model, "preset": "compact", "model_config": config_dict(net.cfg)})
    return path


def test_the_point_before_a_target_is_given_in_the_ego_frame_and_the_ego_where_there_is_none():
    plan = np.array([[0.0, 0.0], [40.0, 0.0], [60.0, 20.0], [110.0, 20.0]])
    position, heading = np.array([50.0, 10.0]), np.radians(45.0)
    target = to_local(np.array([60.0, 20.0]), position, heading)
    previous = previous_target_point(plan, target, position, heading)
    assert np.allclose(to_world(previous, position, heading), [40.0, 0.0])
    assert previous_target_point(plan, to_local(plan[0], position, heading), position, heading).tolist() == [0, 0]
    assert previous_target_point(plan, np.array([5.0, 5.0]), position, heading).tolist() == [0, 0]   # off the plan


def test_the_world_hands_the_plan_point_before_its_target_point():
    env = drivebench.make_env("mini", 0, seed=0, privileged=False)
    plan = env.unwrapped.dense.points[env.unwrapped.plan_index]
    obs, _ = env.reset(seed=0)
    seen = set()
    for _ in range(300):
        pos, h = obs["position"].astype(float), float(obs["heading"][0])
        target, previous = to_world(obs["target_point"], pos, h), to_world(obs["previous_target_point"], pos, h)
        j = int(np.argmin(np.linalg.norm(plan - target, axis=1)))
        assert np.linalg.norm(plan[j] - target) < 1e-3 and np.linalg.norm(plan[j - 1] - previous) < 1e-3
        seen.add(j)
        obs, _, terminated, truncated, _ = env.step(np.array([0.0, 0.6, 0.0]))
        if terminated or truncated:
            break
    assert len(seen) >= 2          # the target moved on, and the point before it with it


def test_a_collected_frame_s_points_are_on_the_plan_the_world_drove_by(folder):
    data = DrivingDataset(folder, "all", augment=None, target_points=2)
    for route in data.index.route.unique():
        env = DriveEnv(next(r for r in load_suite("mini") if str(r.id) == str(route)))
        assert np.allclose(data.route_plans.points(str(route)), env.plan_points)
    inputs = data.target_inputs(np.arange(len(data)))
    m = data.per_frame("measurements")
    assert np.allclose(inputs[:, :2], m[:, TARGET_COLUMNS])
    ix = MEASUREMENTS.index("x")
    for k in range(0, len(data), 7):
        plan = data.route_plans.points(str(data.index.route.iloc[k]))
        pos, h = m[k, ix:ix + 2].astype(float), float(m[k, ix + 2])
        j = int(np.argmin(np.linalg.norm(plan - to_world(inputs[k, :2], pos, h), axis=1)))
        assert np.allclose(to_world(inputs[k, 2:], pos, h), plan[j - 1], atol=1e-3)
    assert torch.allclose(data[3]["target_point"], torch.from_numpy(inputs[3]))
    with pytest.raises(ValueError, match="view_shift > 0"):
        data.target_inputs(np.arange(3), views=True)


def test_the_dataset_gives_the_agent_s_input_for_the_same_state(folder):
    """Preprocessing parity: a frame's point before its target, from its stored measurements (float32),
    is the one the world hands the agent in that state."""
    data = DrivingDataset(folder, "all", augment=None, target_points=2)
    env = drivebench.make_env("mini", 1, seed=0, privileged=False)
    obs, _ = env.reset(seed=0)
    behind = 0
    for step in range(250):
        if step % 10 == 0:
            m = np.zeros(len(MEASUREMENTS), np.float32)
            m[MEASUREMENTS.index("x"):MEASUREMENTS.index("heading") + 1] = [*obs["position"], obs["heading"][0]]
            m[TARGET_COLUMNS] = obs["target_point"]
            ours = data.route_plans.previous_target("1", m, obs["target_point"])
            assert np.allclose(ours, obs["previous_target_point"], atol=1e-3)
            behind += int(ours[0] < -1.0)          # a plan point behind the ego, not the start's (0, 0)
        obs, _, terminated, truncated, _ = env.step(np.array([0.0, 0.5, 0.0]))
        if terminated or truncated:
            break
    assert behind >= 3


def test_augmentation_and_views_move_both_points_as_one_rigid_pair(folder):
    plain = DrivingDataset(folder, "all", augment=None, target_points=2)
    seg = np.linalg.norm(plain.target_inputs(np.arange(len(plain)))[:, :2] - plain.target_inputs(np.arange(len(plain)))[:, 2:],
                         axis=1)
    one, two = DrivingDataset(folder, "train"), DrivingDataset(folder, "train", target_points=2)
    views = DrivingDataset(folder, "all", augment=None, view_shift=1.0, target_points=2)
    view_inputs = views.target_inputs(np.arange(len(views)), views=True)
    assert np.allclose(np.linalg.norm(view_inputs[:, :2] - view_inputs[:, 2:], axis=1), seg, atol=1e-3)
    assert not np.allclose(view_inputs, plain.target_inputs(np.arange(len(plain))))
    for i in range(0, len(two), 11):
        a, b = one[i]["target_point"], two[i]["target_point"]
        assert b.shape == (4,) and torch.allclose(a, b[:2])               # the same yaw turned both
        k = plain.index.index[(plain.index.route == two.index.route.iloc[i]) & (plain.index.frame == two.index.frame.iloc[i])][0]
        assert abs(float(torch.linalg.norm(b[:2] - b[2:])) - seg[k]) < 1e-3
    assert torch.allclose(views[5]["target_point"], torch.from_numpy(view_inputs[5]))


def test_a_two_point_network_reads_the_point_before_its_target_and_exports_to_onnx(tmp_path):
    from agents.export import export, parity, session
    from agents.profiling import example_inputs
    torch.manual_seed(0)
    net = build_model("transfuser", "compact", target_points=2).eval()
    assert net.waypoints.gru.input_size == 6
    rgb, bev, target, speed = example_inputs(net.cfg)
    assert target.shape == (1, 4)
    with torch.no_grad():
        a = net(rgb, bev, target, speed, heads="driving")["waypoints"]
        b = net(rgb, bev, target + torch.tensor([[0.0, 0.0, 0.0, 3.0]]), speed, heads="driving")["waypoints"]
    assert (a - b).abs().max() > 1e-5
    assert max(parity(net, session(export(net, tmp_path / "tp2.onnx"))).values()) < 1e-4
    path_plan = build_model("transfuser", "compact", target_points=2, plan="path")
    assert path_plan.plan.path.gru.input_size == 6
    with pytest.raises(ValueError, match="target_points 3"):
        build_model("transfuser", "compact", target_points=3)


def test_an_agent_of_a_two_point_checkpoint_drives_on_the_world_s_point_before_its_target(tmp_path):
    from agents.driving.agent import TransFuserAgent
    from drivebench.sensors.rig import sensor_options
    path = two_point_checkpoint(tmp_path)
    agent = TransFuserAgent()
    agent.setup({"checkpoint": str(path)})
    assert build_from_checkpoint(read_meta(path), str(path)).cfg.target_points == 2
    rig = sensor_options((s.id, s.options) for s in agent.sensors())
    env = drivebench.make_env("mini", 0, seed=0, privileged=False, **rig)
    obs, _ = env.reset(seed=0)
    for _ in range(30):
        obs, *_ = env.step(np.array([0.0, 0.6, 0.0]))
    moved = {**obs, "previous_target_point": obs["previous_target_point"] + np.float32([0.0, 3.0])}
    assert np.abs(agent.predict(obs)["waypoints"] - agent.predict(moved)["waypoints"]).max() > 1e-5


def test_train_distill_and_open_loop_read_two_target_points(folder, tmp_path):
    from agents.training.distill import DistillConfig, distill
    from agents.training.open_loop import OpenLoopConfig, open_loop
    from agents.training.train import TrainConfig, TrainError, train
    kw = dict(data=str(folder), epochs=1, batch_size=4, max_steps_per_epoch=1, val_samples=4)
    train(TrainConfig(out=str(tmp_path / "t"), target_points=2, **kw))
    teacher = tmp_path / "t" / "best.safetensors"
    meta = read_meta(teacher)
    assert meta["model_config"]["target_points"] == 2 and meta["train_config"]["target_points"] == 2
    with pytest.raises(TrainError, match="--target-points 2"):
        distill(DistillConfig(out=str(tmp_path / "s1"), teacher=str(teacher), **kw))
    distill(DistillConfig(out=str(tmp_path / "s2"), teacher=str(teacher), target_points=2, **kw))
    assert read_meta(tmp_path / "s2" / "best.safetensors")["model_config"]["target_points"] == 2
    disc = tmp_path / "disc.safetensors"                      # each network is fed what it reads
    net = build_model("transfuser", "compact", bev_channels=3)
    save_weights(disc, net, {"model": "transfuser", "preset": "compact", "model_config": config_dict(net.cfg)})
    table = open_loop([str(teacher), str(disc)], OpenLoopConfig(str(folder), split="all", frames=6, views=True,
                                                                 by_input=True))
    assert set(table.checkpoint) == {"best.safetensors", "disc.safetensors"}
    assert {"gain_sensors", "gain_target"} <= set(table.columns)
