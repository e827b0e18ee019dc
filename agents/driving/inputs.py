"""One home for how sensor data becomes network input, imported by training (dataset.py) and by the
driving agent (agent.py), so that both feed the network identical tensors."""
from __future__ import annotations

import numpy as np
import torch

from agents.models.config import ModelConfig
from agents.models.geometric_fusion import camera_for_image
from drivebench.sensors.bev import BevSpec
from drivebench.sensors.camera import CameraSpec

BEV_AHEAD = 32.0      # [m] the BEV grid covers 32 m ahead and 16 m to each side (BevSpec)


def sensor_specs(cfg: ModelConfig) -> tuple[CameraSpec, BevSpec]:
    """The camera rig and BEV grid at a model's input sizes (compact: 48 x 192, 64 x 64)."""
    h, w = cfg.image_size
    return camera_for_image(h, w), BevSpec(pixels_per_meter=cfg.bev_size / BEV_AHEAD)


def network_inputs(rgb: np.ndarray, bev: np.ndarray, target_point: np.ndarray, speed: float,
                   bev_channels: int, previous_target: np.ndarray | None = None) -> dict[str, torch.Tensor]:
    """Unbatched inputs: rgb (H, W, 3) 0..255 -> (3, H, W) float (the network normalises it); the BEV
    histogram's first `bev_channels` channels; target point (2,) in the ego frame [m], followed by
    `previous_target` (the plan point before it, for a network with two target points: (4,)); speed (1,) [m/s]."""
    points = [target_point] if previous_target is None else [target_point, previous_target]
    return {"rgb": torch.from_numpy(np.ascontiguousarray(np.asarray(rgb, np.float32).transpose(2, 0, 1))),
            "bev": torch.from_numpy(np.ascontiguousarray(np.asarray(bev, np.float32)[:bev_channels])),
            "target_point": torch.from_numpy(np.concatenate([np.asarray(p, np.float32).reshape(2) for p in points])),
            "speed": torch.tensor([float(speed)], dtype=torch.float32)}
