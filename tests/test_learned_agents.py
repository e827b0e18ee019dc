"""The learned drivers: TransFuser's controller on hand-made waypoints, training/agent input parity,
checkpoint errors, and each agent driving a mini route with tiny random weights."""
import numpy as np
import pytest
import torch

from agents.driving.agent import GeometricFusionAgent, LateFusionAgent, LightFuserAgent, TransFuserAgent
from agents.driving.controller import ControllerConfig, WaypointController
from agents.driving.inputs import network_inputs
from agents.models.builders import build_model
from agents.training.checkpoints import CheckpointError, config_dict, save_weights
from drivebench.agent import RoutePlan
from drivebench.sensors.rig import sensor_options


def straight(speed_mps: float) -> np.ndarray:
    d = speed_mps / 2                                      # waypoints 0.5 s apart
    return np.array([[d * (k + 1), 0.0] for k in range(4)])


def test_controller_straight_stop_turn_and_creep():
    c = WaypointController()
    go = c.control(straight(6.0), speed=3.0)
    assert go.throttle > 0 and go.brake == 0 and abs(go.steer) < 1e-9
    stop = WaypointController().control(np.zeros((4, 2)), speed=3.0)
    assert stop.brake == 1.0 and stop.throttle == 0.0
    left = WaypointController().control(np.array([[2.0, 1.0], [3.5, 2.5], [4.5, 4.0], [5.0, 6.0]]), speed=3.0)
    assert left.steer < 0                                  # CARLA: negative steers left
    overspeed = WaypointController().control(straight(4.0), speed=6.0)
    assert overspeed.brake == 1.0                          # speed / desired > 1.1
    cfg = ControllerConfig()
    c = WaypointController(cfg)
    for _ in range(int(cfg.stuck_time / cfg.dt) + 2):      # 55 s standing with "stay" waypoints
        out = c.control(np.zeros((4, 2)), speed=0.0)
    assert out.throttle > 0 and out.brake == 0             # creeping
    blocked = c.control(np.zeros((4, 2)), speed=0.0, lidar=np.array([[3.5, 0.0, 1.0]]))  # ego frame: 1 m beyond the bumper, 1 m up
    assert blocked.brake == 1.0


def test_the_controller_s_plan_reading_is_its_desired_speed_and_brake_rule_not_the_creep():
    c = WaypointController()
    assert c.plan_reading() is None                        # before its first step
    c.control(straight(6.0), speed=8.0)                    # braking for overspeed: the plan still goes
    assert c.plan_reading() == (pytest.approx(6.0), False)
    c.control(straight(6.0), speed=0.0, path=straight(6.0), target_speed=0.3)
    assert c.plan_reading() == (pytest.approx(0.3), True)  # a path plan's target speed is its desired speed
    cfg = ControllerConfig()
    for _ in range(int(cfg.stuck_time / cfg.dt) + 2):      # creeping overrides the control, not the plan
        c.control(np.zeros((4, 2)), speed=0.0)
    assert c.creep_left > 0 and c.plan_reading() == (0.0, True)


def arc(curvature: float, step: float) -> np.ndarray:
    """Four waypoints `step` metres apart along a circle of `curvature` (left +) from the ego."""
    t = curvature * step * np.arange(1, 5)
    return np.stack([np.sin(t), 1.0 - np.cos(t)], 1) / curvature


def test_pursuit_steers_the_wheel_angle_that_drives_the_plans_circle_at_any_plan_speed():
    from agents.driving.controller import pursuit_steer
    cfg = ControllerConfig(steering="pursuit")
    wheel = lambda steer: -steer * cfg.vehicle.max_steer            # noqa: E731  CARLA: negative steers left
    for step in (0.5, 1.5, 3.0):                                    # 1, 3 and 6 m/s plans on one 0.08 1/m curve
        steer = pursuit_steer(arc(0.08, step), cfg)
        assert steer < 0 and cfg.vehicle.curvature(wheel(steer)) == pytest.approx(0.08, rel=0.02)
    assert pursuit_steer(arc(-0.05, 2.0), cfg) > 0                  # a right curve steers right
    assert pursuit_steer(arc(0.4, 2.0), cfg) == pytest.approx(-1.0)  # beyond the lock (0.23 1/m): full lock
    assert pursuit_steer(np.zeros((4, 2)), cfg) == 0.0              # no plan ahead
    assert pursuit_steer(np.full((4, 2), 0.05), cfg) == 0.0         # a standing plan's noise: no steer
    # TransFuser's angle PID on the same curve steers less the slower the plan is
    slow, fast = (abs(WaypointController().control(arc(0.08, s), speed=2 * s).steer) for s in (0.5, 3.0))
    assert slow < 0.5 * fast


def test_pursuit_is_an_agent_option_and_an_unknown_steering_is_refused_with_the_fix(tmp_path):
    ckpt = str(random_checkpoint(tmp_path, "lightfuser"))
    agent = LightFuserAgent()
    agent.setup({"checkpoint": ckpt, "steering": "pursuit", "runtime": "torch"})
    agent.reset(RoutePlan("0", "Town01", np.zeros((2, 3)), None))
    assert agent.controller.cfg.steering == "pursuit"
    with pytest.raises(ValueError, match="steering 'stanley': expected one of angle, pursuit"):
        LightFuserAgent().setup({"checkpoint": ckpt, "steering": "stanley"})


def test_training_and_the_agent_feed_the_network_identical_tensors(tmp_path):
    from agents.training.collect import CollectConfig, collect
    from agents.training.dataset import DrivingDataset
    from agents.training.frames import read_archive
    collect(CollectConfig(suite="mini", routes="0-2", out=str(tmp_path / "d"), max_steps=60), progress=False)
    ds = DrivingDataset(tmp_path / "d", "all", augment=None)
    row = ds.index.iloc[3]
    a = read_archive(tmp_path / "d" / "routes" / row.file)
    k = int(row.frame)
    m = a["measurements"][k]
    agent_side = network_inputs(a["rgb"][k], a["lidar_bev"][k].astype(np.float32), m[4:6], float(m[0]), 2)
    sample = ds[3]
    for key in ("rgb", "bev", "target_point", "speed"):
        assert torch.equal(sample[key], agent_side[key]), key


def random_checkpoint(tmp_path, model: str):
    net = build_model(model, "compact")
    path = tmp_path / f"{model}.safetensors"
    save_weights(path, net, {"model": model, "preset": "compact"})
    return path


def test_a_checkpoint_of_another_model_is_refused_by_name(tmp_path):
    path = random_checkpoint(tmp_path, "transfuser")
    with pytest.raises(CheckpointError, match="holds a 'transfuser' network"):
        LightFuserAgent().setup({"checkpoint": str(path)})
    with pytest.raises(FileNotFoundError, match="--checkpoint"):
        LightFuserAgent().setup({"checkpoint": str(tmp_path / "none.safetensors")})


def test_the_agent_asks_for_the_target_point_rule_of_its_training_data(tmp_path):
    net = build_model("lightfuser", "compact")
    for data, rule, plan in (({}, 7.5, "route"), ({"target_min_distance": 4.0, "target_plan": "leaderboard"}, 4.0,
                                                   "leaderboard")):
        path = tmp_path / f"s{rule}.safetensors"
        save_weights(path, net, {"model": "lightfuser", "preset": "compact", "data": data})
        agent = LightFuserAgent()
        agent.setup({"checkpoint": str(path)})
        rig = sensor_options((s.id, s.options) for s in agent.sensors())
        assert (rig["target_min_distance"], rig["target_plan"]) == (rule, plan)


def test_a_checkpoint_is_built_from_the_config_it_carries_not_todays_preset(tmp_path):
    """A preset re-sized after a network was trained must not break its weights (the shipped ones)."""
    from dataclasses import asdict
    net = build_model("lightfuser", "compact", fusion={"layers": [3, 1, 1]})   # unlike the preset
    path = tmp_path / "resized.safetensors"
    config = __import__("json").loads(__import__("json").dumps(asdict(net.cfg), default=list))
    save_weights(path, net, {"model": "lightfuser", "preset": "compact", "model_config": config})
    agent = LightFuserAgent()
    agent.setup({"checkpoint": str(path), "runtime": "torch"})
    assert agent.model.cfg.fusion.layers == (3, 1, 1)
    assert all(torch.equal(a, b) for a, b in zip(agent.model.state_dict().values(), net.state_dict().values()))


def test_run_json_names_the_weights_that_drove(tmp_path):
    """Results say which weights drove, and a resume after the file at the same path changed is refused,
    so that records of two networks never mix and a stale baseline is never taken for the shipped agent."""
    import json
    from drivebench.runner.evaluate import RunConfig, RunError, describe_run, prepare_out
    from drivebench.runner.jobs import file_digest, make_jobs
    from drivebench.routing.suites import load_suite
    path = random_checkpoint(tmp_path, "lightfuser")
    cfg = RunConfig(agent="lightfuser", suite="mini", checkpoint=str(path), out=str(tmp_path / "out"), resume=True)
    jobs = make_jobs(load_suite("mini")[:1], 1, 0)
    first = describe_run(cfg, jobs, LightFuserAgent, 1)
    from agents.driving.controller import CONTROLLER_VERSION
    assert first["agent_provenance"] == {"weights": str(path), "weights_sha256": file_digest(path),
                                         "runtime": "onnxruntime", "controller": CONTROLLER_VERSION}
    from drivebench.code_version import code_commit
    assert first["code"] == code_commit() and code_commit()    # the commit (or version) that drove
    assert (first["target_min_distance"], first["target_plan"]) == (7.5, "route")  # what its data (none: old) used
    prepare_out(cfg, first)
    (tmp_path / "out" / "run.json").write_text(json.dumps(first))
    torch.manual_seed(1)
    random_checkpoint(tmp_path, "lightfuser")                  # other weights at the same path
    second = describe_run(cfg, jobs, LightFuserAgent, 1)
    assert second["agent_provenance"]["weights_sha256"] != first["agent_provenance"]["weights_sha256"]
    with pytest.raises(RunError, match="agent_provenance"):
        prepare_out(cfg, second)


@pytest.mark.parametrize("cls", [TransFuserAgent, LightFuserAgent, LateFusionAgent, GeometricFusionAgent])
def test_each_learned_agent_drives_a_mini_route_with_random_weights(tmp_path, cls):
    from drivebench.env import DriveEnv, EnvOptions
    from drivebench.routing.suites import load_suite
    agent = cls()
    agent.setup({"checkpoint": str(random_checkpoint(tmp_path, cls.model_name))})
    rig = sensor_options((s.id, s.options) for s in agent.sensors())
    route = load_suite("mini")[0]
    env = DriveEnv(route, 0, EnvOptions(privileged=False, **rig))
    obs, _ = env.reset(seed=0)
    assert obs["rgb"].shape == (48, 192, 3) and obs["bev"].shape[1:] == (64, 64)
    agent.reset(RoutePlan(route.id, route.town, env.route.waypoints, env.dense))
    for _ in range(15):
        control = agent.act(obs)
        assert np.isfinite([control.steer, control.throttle, control.brake]).all()
        obs, *_ = env.step(control)
    assert agent.predicted.shape == (4, 2)
    assert agent.plan_reading() == agent.controller.plan_reading() and agent.plan_reading() is not None


def test_a_network_trained_with_the_target_disc_reads_the_disc_the_agent_draws(tmp_path):
    import drivebench
    path = tmp_path / "disc.safetensors"
    torch.manual_seed(0)
    net = build_model("transfuser", "compact", bev_channels=3)
    save_weights(path, net, {"model": "transfuser", "preset": "compact", "model_config": config_dict(net.cfg)})
    agent = TransFuserAgent()
    agent.setup({"checkpoint": str(path)})
    rig = sensor_options((s.id, s.options) for s in agent.sensors())
    env = drivebench.make_env("mini", 0, seed=0, privileged=False, **rig)
    obs, _ = env.reset(seed=0)
    for _ in range(200):             # until the target point is inside the BEV's 32 m
        if np.hypot(*obs["target_point"]) < 28:
            break
        obs, *_ = env.step(np.array([0.0, 0.6, 0.0]))
    assert obs["bev"].shape[0] == 3 and obs["bev"][2].sum() > 0
    without = {**obs, "bev": obs["bev"] * np.array([1, 1, 0], np.float32)[:, None, None]}
    assert np.abs(agent.predict(obs)["waypoints"] - agent.predict(without)["waypoints"]).max() > 1e-5


@pytest.mark.parametrize("cls", [TransFuserAgent, LightFuserAgent, LateFusionAgent, GeometricFusionAgent])
def test_onnxruntime_and_pytorch_drive_with_the_same_waypoints(tmp_path, cls):
    """The default runtime is an export of the loaded weights: on a real observation it predicts what
    PyTorch's eager mode predicts, and the runtime is part of the run's provenance."""
    import drivebench
    path = str(random_checkpoint(tmp_path, cls.model_name))
    onnx, eager = cls(), cls()
    onnx.setup({"checkpoint": path})
    eager.setup({"checkpoint": path, "runtime": "torch"})
    assert (onnx.provenance()["runtime"], eager.provenance()["runtime"]) == ("onnxruntime", "torch")
    rig = sensor_options((s.id, s.options) for s in onnx.sensors())
    env = drivebench.make_env("mini", 0, seed=0, privileged=False, **rig)
    obs, _ = env.reset(seed=0)
    for _ in range(20):
        obs, *_ = env.step(np.array([0.0, 0.6, 0.0]))
    a, b = onnx.predict(obs)["waypoints"], eager.predict(obs)["waypoints"]
    assert a.shape == (4, 2) and np.abs(a - b).max() < 1e-4


def test_an_unknown_runtime_or_option_is_refused_with_the_fix(tmp_path):
    import argparse
    from drivebench.cli.main import agent_option
    with pytest.raises(ValueError, match="runtime 'tensorrt' is not one of onnxruntime, torch"):
        LightFuserAgent().setup({"checkpoint": str(random_checkpoint(tmp_path, "lightfuser")), "runtime": "tensorrt"})
    assert agent_option("runtime=torch") == ("runtime", "torch")
    with pytest.raises(argparse.ArgumentTypeError, match="KEY=VALUE"):
        agent_option("torch")


def test_a_run_from_before_runtimes_resumes_as_the_pytorch_runtime(tmp_path):
    import json
    from drivebench.runner.evaluate import read_run
    old = {"agent": "lightfuser", "agent_provenance": {"weights": "w.safetensors", "weights_sha256": "ab"}}
    (tmp_path / "run.json").write_text(json.dumps(old))
    run = read_run(tmp_path / "run.json")
    assert run["agent_provenance"]["runtime"] == "torch" and run["agent_options"] == {}


def test_the_trace_keeps_the_predicted_waypoints_nan_padded(tmp_path):
    from types import SimpleNamespace
    from drivebench.runner.trace import TraceWriter, load_trace
    quiet = SimpleNamespace(contacts=[], crossings=[], stop_zones=[])
    writer = TraceWriter()
    writer.add(tuple(float(k) for k in range(11)), quiet, np.arange(8.0).reshape(4, 2), (0.25, True))
    writer.add(tuple(float(k) for k in range(11)), quiet, None)
    writer.save(tmp_path / "t.npz")
    trace = load_trace(tmp_path / "t.npz")
    p = trace["predicted"]
    assert p.shape == (2, 8, 2) and p[0, :4].tolist() == np.arange(8.0).reshape(4, 2).tolist()
    assert np.isnan(p[0, 4:]).all() and np.isnan(p[1]).all()
    assert trace["plan_speed"][0] == 0.25 and trace["plan_stop"][0] == 1.0     # the agent's plan reading
    assert np.isnan(trace["plan_speed"][1]) and np.isnan(trace["plan_stop"][1])


@pytest.mark.parametrize("model", ["transfuser", "lightfuser"])
def test_shipped_weights_load_into_their_agent_with_their_provenance(model):
    """Each shipped file is what `--agent NAME` loads by default, with its config, logs and commands."""
    import json
    from agents.driving.agent import shipped_weights
    path = shipped_weights(model)
    if not path.exists():
        pytest.skip(f"{path.name} is not shipped yet")
    agent = {"transfuser": TransFuserAgent, "lightfuser": LightFuserAgent}[model]()
    agent.setup({})
    assert agent.checkpoint == str(path) and path.stat().st_size <= 25e6
    card = json.loads(path.with_suffix(".json").read_text())
    assert card["model"] == model and any(c.startswith("drivebench collect") for c in card["commands"])
    assert path.with_name(f"{model}_compact.epochs.csv").exists()


def test_jitter_moves_the_waypoints_by_a_float_rounding_the_same_on_every_run(tmp_path):
    """--agent-option jitter_seed=K: the CI gate's noise runs (drivebench regress --noise)."""
    import drivebench
    from agents.driving.agent import JITTER_M
    path = str(random_checkpoint(tmp_path, "lightfuser"))
    plain, jittered = LightFuserAgent(), LightFuserAgent()
    plain.setup({"checkpoint": path, "runtime": "torch"})
    jittered.setup({"checkpoint": path, "runtime": "torch", "jitter_seed": "3"})
    rig = sensor_options((s.id, s.options) for s in plain.sensors())
    env = drivebench.make_env("mini", 0, seed=0, privileged=False, **rig)
    obs, _ = env.reset(seed=0)
    route = RoutePlan("0", "Town01", np.zeros((2, 3)), None)
    runs = []
    for _ in range(2):
        plain.reset(route)
        jittered.reset(route)
        runs.append([jittered.predict(obs)["waypoints"] - plain.predict(obs)["waypoints"] for _ in range(3)])
    diff = np.array(runs)
    assert 0 < np.abs(diff).max() < 10 * JITTER_M
    assert np.array_equal(diff[0], diff[1]) and not np.array_equal(diff[0][0], diff[0][1])
    with pytest.raises(ValueError, match="jitter_seed='x': expected an integer"):
        LightFuserAgent().setup({"checkpoint": path, "jitter_seed": "x"})


def test_the_creeps_safety_box_sees_what_the_worlds_lidar_puts_just_ahead():
    """The world's LiDAR points (ego frame, z above the ground) of a wall or a walker up to 1.85 m beyond
    the bumper stop a creep, as TransFuser's box 0-3 m ahead of its sensor does; the ground, a wall 3 m
    beyond the bumper or one beside the car's path do not (controller version 1 read these points as
    sensor-frame ones and never saw anything)."""
    from drivebench.sensors.lidar import LidarSpec, cast
    from drivebench.sensors.scene import SceneBoxes
    from drivebench.world.ego import VehicleParams

    def box(x, y, length, width, height):
        a = lambda v: np.array([v], float)
        return SceneBoxes(np.array([[x, y]], float), a(0.0), a(length), a(width), a(0.0), a(height), np.array([1]))

    bumper = VehicleParams().length / 2
    c = WaypointController()
    spec = LidarSpec()
    seen = lambda scene: c.obstacle_ahead(cast(spec, scene, np.zeros(2), 0.0))
    assert not seen(box(100.0, 40.0, 1.0, 1.0, 1.0))                        # ground only
    assert seen(box(bumper + 1.0 + 0.5, 0.0, 1.0, 6.0, 3.0))                 # a wall whose face is 1 m beyond
    assert seen(box(bumper + 1.5 + 0.25, 0.3, 0.5, 0.5, 1.8))                # a walker 1.5 m beyond
    assert not seen(box(bumper + 3.0 + 0.5, 0.0, 1.0, 6.0, 3.0))             # a wall 3 m beyond
    assert not seen(box(bumper + 1.0, 3.0, 2.0, 1.0, 3.0))                   # beside the path


def test_controller_version_1_is_kept_only_to_replay_its_runs_and_is_named_in_run_json(tmp_path):
    """`--agent-option controller=1` reproduces the runs before session 34 (its safety box saw nothing),
    the default is version 2, and an unknown version is refused with the option that fixes it."""
    import pytest
    from agents.driving.controller import CONTROLLER_VERSION, controller_config
    from drivebench.sensors.lidar import LidarSpec, cast
    from drivebench.sensors.scene import SceneBoxes
    a = lambda v: np.array([v], float)
    wall = cast(LidarSpec(), SceneBoxes(np.array([[3.95, 0.0]]), a(0.0), a(1.0), a(6.0), a(0.0), a(3.0), np.array([1])),
                np.zeros(2), 0.0)
    assert WaypointController(controller_config({})).obstacle_ahead(wall)
    assert not WaypointController(controller_config({"controller": "1"})).obstacle_ahead(wall)
    with pytest.raises(ValueError, match="--agent-option controller 3.*controller=2"):
        controller_config({"controller": "3"})
    agent = LightFuserAgent()
    agent.setup({"checkpoint": str(random_checkpoint(tmp_path, "lightfuser")), "controller": "1"})
    assert agent.provenance()["controller"] == 1 and CONTROLLER_VERSION == 2
