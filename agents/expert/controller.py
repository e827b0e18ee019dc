"""Low-level control for the expert: pure pursuit steering and an inverse longitudinal model."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivebench.world.ego import Control, VehicleParams


@dataclass(frozen=True)
class ControllerParams:
    lookahead_base: float = 2.0    # [m] short at low speed: tight urban turns are not cut
    lookahead_gain: float = 0.35   # [s] lookahead grows with speed
    lookahead_max: float = 12.0    # [m]


def pure_pursuit_steer(target_local: np.ndarray, vehicle: VehicleParams) -> float:
    """CARLA steer (positive = right) towards a point in the ego frame (x forward, y left)."""
    dist2 = float(target_local @ target_local)
    if dist2 < 1e-6:
        return 0.0
    curvature = 2.0 * target_local[1] / dist2
    wheel = np.arctan(curvature * vehicle.steering_base)
    return float(np.clip(-wheel / vehicle.max_steer, -1.0, 1.0))


def longitudinal_control(accel: float, speed: float, vehicle: VehicleParams) -> tuple[float, float]:
    """(throttle, brake) giving `accel` [m/s^2] at `speed`, inverting the ego model of world.ego."""
    coast = -vehicle.drag * speed
    if accel >= coast:
        gain = vehicle.max_accel * (1.0 - speed / vehicle.top_speed) + vehicle.drag * speed
        return float(np.clip((accel - coast) / max(gain, 1e-3), 0.0, 1.0)), 0.0
    return 0.0, float(np.clip((coast - accel) / vehicle.max_brake, 0.0, 1.0))


def control_from(accel: float, steer: float, speed: float, vehicle: VehicleParams) -> Control:
    throttle, brake = longitudinal_control(accel, speed, vehicle)
    if speed < 0.05 and accel <= 0:
        brake = 1.0  # hold still
    return Control(steer=steer, throttle=throttle, brake=brake)
