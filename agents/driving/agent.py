"""Learned agents: the full fused network every step (heads="driving": waypoints and the BEV
detector, as TransFuser's agent at test time) and TransFuser's controller on the waypoints.

`drivebench evaluate --agent lightfuser [--checkpoint PATH]`: without --checkpoint the agent loads
its shipped weights (`agents/weights/<name>_compact.safetensors`); the preset and model come from the
checkpoint's metadata, so the sensors match what the network was trained on. A checkpoint of
another model, or one that does not fit, is an error naming the file and the tensors. The network
runs in onnxruntime (`--agent-option runtime=torch`: PyTorch's eager mode; agents/driving/runtime.py).

`--agent-option steering=pursuit` steers by pure pursuit instead of TransFuser's steering PID (a
diagnostic, agents/driving/controller.py); the default, `angle`, is TransFuser's.

A network trained with `--plan path` (agents/models/path_plan.py) is driven on its path and target
speed (agents/driving/controller.py); its trace keeps the waypoints it derives from them.

`--agent-option brake_probability=P` (a path plan only): the target speed is the standing bin's where
that bin is more probable than P (TransFuser++'s agent: 0.5), else the expectation over the bins;
the default, 1.0, is the expectation alone (agents/models/path_plan.py, `target_speed`).

`--agent-option jitter_seed=K` adds Gaussian noise of JITTER_M to the predicted waypoints, seeded by K
and the route: a difference of the size another CPU's float rounding makes. A closed loop amplifies
such a difference into other routes, so runs jittered with a few seeds measure how far a driving
score moves when nothing that matters changed: the CI gate's tolerance (drivebench regress --noise).
"""
from __future__ import annotations

import zlib
from pathlib import Path

import numpy as np
import torch

from agents.driving.controller import ControllerConfig, ReadsControllerPlan, WaypointController, controller_config
from agents.driving.inputs import network_inputs, sensor_specs
from agents.driving.runtime import network_runtime
from agents.models.builders import build_from_checkpoint
from agents.models.path_plan import target_speed
from agents.training.checkpoints import CheckpointError, load_weights, read_meta
from drivebench.agent import Agent, RoutePlan, SensorSpec
from drivebench.env import recorded_target_plan, recorded_target_rule
from drivebench.runner.jobs import file_digest
from drivebench.world.ego import Control

WEIGHTS_DIR = Path(__file__).resolve().parents[1] / "weights"
JITTER_M = 1e-6   # [m] float32 rounding of a 10 m waypoint: the size of a platform's difference


def jitter_seed(config: dict) -> int | None:
    """The `jitter_seed` agent option as an integer (None: no jitter)."""
    value = config.get("jitter_seed")
    if value is None:
        return None
    try:
        return int(value)
    except ValueError:
        raise ValueError(f"--agent-option jitter_seed={value!r}: expected an integer seed (e.g. jitter_seed=1)") from None


def brake_probability(config: dict, plan: str) -> float:
    """The `brake_probability` agent option (1.0: off), refused with the fix when it is not a
    probability or the network has no speed classes to read it on."""
    value = config.get("brake_probability")
    if value is None:
        return 1.0
    try:
        p = float(value)
    except ValueError:
        p = float("nan")
    if not 0.0 < p <= 1.0:
        raise ValueError(f"--agent-option brake_probability={value!r}: expected a probability in (0, 1], "
                         "e.g. brake_probability=0.5 (TransFuser++'s)")
    if plan != "path":
        raise ValueError(f"--agent-option brake_probability={value}: the checkpoint's plan is {plan!r}; the "
                         "option reads a path plan's speed classes (a network trained with --plan path)")
    return p


def shipped_weights(model: str) -> Path:
    return WEIGHTS_DIR / f"{model}_compact.safetensors"


class LearnedAgent(ReadsControllerPlan, Agent):
    """Base of the four learned drivers; subclasses name their model."""

    model_name = "lightfuser"

    def __init__(self) -> None:
        super().__init__()
        self.model = None
        self.predicted: np.ndarray | None = None   # world-frame waypoints of the last step (trace, video)
        self.jitter_seed: int | None = None
        self.jitter: np.random.Generator | None = None
        self.brake_probability = 1.0
        self.controller_cfg = ControllerConfig()
        self.controller: WaypointController | None = None

    def setup(self, config: dict | None = None) -> None:
        config = config or {}
        self.jitter_seed = jitter_seed(config)
        self.controller_cfg = controller_config(config)
        path = Path(config.get("checkpoint") or shipped_weights(self.model_name))
        if not path.exists():
            raise FileNotFoundError(f"{path}: no weights for agent {self.model_name!r} (none shipped yet, see "
                                    "agents/weights/README.md); pass --checkpoint PATH (a .safetensors from "
                                    "`drivebench train` or `drivebench distill`, docs/training.md)")
        meta = read_meta(path)
        if meta.get("model") != self.model_name:
            raise CheckpointError(f"{path} holds a {meta.get('model')!r} network, not {self.model_name!r}; "
                                  f"use --agent {meta.get('model')} or another --checkpoint")
        torch.set_num_threads(1)                    # one core per worker process
        self.model = build_from_checkpoint(meta, str(path))
        load_weights(path, self.model)
        self.model.eval()
        self.brake_probability = brake_probability(config, self.model.cfg.plan)
        self.network = network_runtime(config.get("runtime", "onnxruntime"), self.model, str(path))
        self.checkpoint, self.meta = str(path), meta

    def provenance(self) -> dict:
        self._ready()
        return {"weights": self.checkpoint, "weights_sha256": file_digest(Path(self.checkpoint)),
                "runtime": self.network.name, **super().provenance()}

    def _ready(self) -> None:
        if self.model is None:
            self.setup({})

    def sensors(self) -> list[SensorSpec]:
        self._ready()
        camera, bev = sensor_specs(self.model.cfg)
        cam = {"width": camera.width, "height": camera.height, "crop": camera.crop}
        grid = {"pixels_per_meter": bev.pixels_per_meter}
        data = self.meta.get("data", {})
        target = {"target_min_distance": recorded_target_rule(data), "target_plan": recorded_target_plan(data)}
        return [SensorSpec("rgb", "sensor.camera.rgb", cam), SensorSpec("bev", "sensor.lidar.bev_histogram", grid),
                SensorSpec("lidar", "sensor.lidar.ray_cast"),
                SensorSpec("measurements", "sensor.other.measurements", target)]  # the target rule of its data

    def reset(self, route: RoutePlan) -> None:
        self._ready()
        self.controller = WaypointController(self.controller_cfg)
        if self.jitter_seed is not None:     # per route, so a route's jitter does not depend on the worker
            self.jitter = np.random.default_rng([self.jitter_seed, zlib.crc32(route.route_id.encode())])

    def predict(self, obs: dict) -> dict[str, np.ndarray]:
        """The network's plan for one observation, in the ego frame: waypoints (4, 2), and for a path
        plan its path (P, 2) and target speed [m/s] (the expectation over its speed bins)."""
        x = network_inputs(obs["rgb"], obs["bev"], obs["target_point"], float(obs["speed"][0]),
                           self.model.cfg.bev_channels,
                           obs["previous_target_point"] if self.model.cfg.target_points == 2 else None)
        plan = self.network.plan(x)
        if "target_speed" in plan:
            plan["target_speed"] = target_speed(plan["target_speed"], self.model.cfg.speed_bins, self.brake_probability)
        if self.jitter is not None:
            for key in ("waypoints", "path"):
                if key in plan:
                    plan[key] = plan[key] + self.jitter.normal(0.0, JITTER_M, plan[key].shape)
        return plan

    def run_step(self, obs: dict) -> Control:
        plan = self.predict(obs)
        wps = plan["waypoints"]
        pos, h = np.asarray(obs["position"], float), float(obs["heading"][0])
        c, s = np.cos(h), np.sin(h)
        self.predicted = pos + wps @ np.array([[c, s], [-s, c]])
        lidar = obs["lidar"][: int(obs["lidar_count"][0])] if "lidar" in obs else None
        return self.controller.control(wps, float(obs["speed"][0]), lidar, path=plan.get("path"),
                                       target_speed=plan.get("target_speed"))


class TransFuserAgent(LearnedAgent):
    model_name = "transfuser"


class LightFuserAgent(LearnedAgent):
    model_name = "lightfuser"


class LateFusionAgent(LearnedAgent):
    model_name = "latefusion"


class GeometricFusionAgent(LearnedAgent):
    model_name = "geometricfusion"
