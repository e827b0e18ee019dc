"""The ego vehicle: CARLA-style control mapped onto a kinematic bicycle model.

How far a steer command turns the ego is a choice of the world (`EGO_MODELS`): `bicycle` is the
MKZ-sized bicycle with a 35 degree wheel lock the world began with; `carla-fit` is CARLA's vehicle
as World on Rails fitted it to driving data (wheel angle 0.3685 rad per unit steer, the slip point
and yaw arm of its fit), the kinematics TransFuser's own agent filters its GPS with. TransFuser's
steering PID was tuned against that vehicle; for small angles `bicycle` turns 0.76 as far per unit
steer (0.211 against 0.278 1/m).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Control:
    """CARLA VehicleControl: steer in [-1, 1] (positive = right, as in CARLA), throttle, brake in [0, 1]."""
    steer: float = 0.0
    throttle: float = 0.0
    brake: float = 0.0

    def clipped(self) -> tuple["Control", bool]:
        """The control clipped to its ranges, and whether anything was out of range."""
        c = Control(float(np.clip(self.steer, -1, 1)), float(np.clip(self.throttle, 0, 1)),
                    float(np.clip(self.brake, 0, 1)))
        return c, c != self

    def is_finite(self) -> bool:
        return bool(np.isfinite([self.steer, self.throttle, self.brake]).all())


@dataclass(frozen=True)
class VehicleParams:
    length: float = 4.9            # [m] a Lincoln MKZ, CARLA's default ego
    width: float = 2.1             # [m]
    height: float = 1.5            # [m]
    wheelbase: float = 2.9         # [m]
    max_steer: float = np.radians(35.0)   # [rad] front-wheel angle at |steer| = 1
    front_arm: float = 1.45        # [m] reference point to the front axle (slip: rear / (front + rear))
    rear_arm: float = 1.45         # [m] reference point to the rear axle (yaw rate: v sin(slip) / rear)
    steer_rate: float = np.radians(120.0)  # [rad/s] how fast the wheels turn
    max_accel: float = 3.5         # [m/s^2] at full throttle from standstill
    max_brake: float = 8.0         # [m/s^2] at full brake
    top_speed: float = 30.0        # [m/s]
    drag: float = 0.05             # [1/s] speed-proportional deceleration off throttle (engine, rolling)

    def slip(self, wheel: float) -> float:
        """[rad] the reference point's slip angle at a front-wheel angle."""
        return np.arctan(self.rear_arm / (self.front_arm + self.rear_arm) * np.tan(wheel))

    def curvature(self, wheel: float) -> float:
        """[1/m] of the path the reference point drives at a front-wheel angle (left +)."""
        return float(np.sin(self.slip(wheel)) / self.rear_arm)

    def wheel_for(self, curvature: float) -> float:
        """[rad] the front-wheel angle that drives a path of `curvature` [1/m] (left +): the inverse of
        `curvature`, at the wheel lock where the curvature is beyond the vehicle's reach."""
        reach = abs(self.curvature(self.max_steer))
        k = float(np.clip(curvature, -reach, reach))
        slip = np.arcsin(np.clip(k * self.rear_arm, -1.0, 1.0))
        return float(np.clip(np.arctan(np.tan(slip) * (self.front_arm + self.rear_arm) / self.rear_arm),
                             -self.max_steer, self.max_steer))

    @property
    def steering_base(self) -> float:
        """[m] the wheelbase the steering acts over: small angles drive a curvature of wheel / this."""
        return self.front_arm + self.rear_arm


EGO_MODELS = {
    "bicycle": VehicleParams(),
    "carla-fit": VehicleParams(max_steer=0.36848336, front_arm=-0.090769015, rear_arm=1.4178275),
}
DEFAULT_EGO_MODEL = "bicycle"
BEFORE_EGO_MODELS = "bicycle"   # what runs and data from before the choice existed drove


@dataclass(frozen=True)
class EgoState:
    x: float
    y: float
    heading: float   # [rad], counter-clockwise from +x
    speed: float     # [m/s], never negative (no reverse)
    wheel: float = 0.0   # [rad] current front-wheel angle
    accel: float = 0.0   # [m/s^2] last longitudinal acceleration

    @property
    def position(self) -> np.ndarray:
        return np.array([self.x, self.y])


def step_ego(state: EgoState, control: Control, dt: float, p: VehicleParams = VehicleParams()) -> EgoState:
    """Advance the bicycle model (rear-axle reference at the centre) by dt [s]."""
    target_wheel = -control.steer * p.max_steer  # CARLA: positive steer turns right (clockwise)
    dw = np.clip(target_wheel - state.wheel, -p.steer_rate * dt, p.steer_rate * dt)
    wheel = state.wheel + dw
    accel = control.throttle * p.max_accel * (1.0 - state.speed / p.top_speed) \
        - control.brake * p.max_brake - p.drag * state.speed * (1.0 - control.throttle)
    speed = max(0.0, state.speed + accel * dt)
    v = 0.5 * (state.speed + speed)
    beta = p.slip(wheel)
    heading = state.heading + v / p.rear_arm * np.sin(beta) * dt
    x = state.x + v * np.cos(state.heading + beta) * dt
    y = state.y + v * np.sin(state.heading + beta) * dt
    return EgoState(float(x), float(y), float((heading + np.pi) % (2 * np.pi) - np.pi), float(speed),
                    float(wheel), float((speed - state.speed) / dt))
