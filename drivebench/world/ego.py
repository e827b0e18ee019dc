"""The ego vehicle: CARLA-style control mapped onto a kinematic bicycle model."""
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
    steer_rate: float = np.radians(120.0)  # [rad/s] how fast the wheels turn
    max_accel: float = 3.5         # [m/s^2] at full throttle from standstill
    max_brake: float = 8.0         # [m/s^2] at full brake
    top_speed: float = 30.0        # [m/s]
    drag: float = 0.05             # [1/s] speed-proportional deceleration off throttle (engine, rolling)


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
    beta = np.arctan(0.5 * np.tan(wheel))  # slip angle at the centre of mass
    heading = state.heading + v / (p.wheelbase / 2) * np.sin(beta) * dt
    x = state.x + v * np.cos(state.heading + beta) * dt
    y = state.y + v * np.sin(state.heading + beta) * dt
    return EgoState(float(x), float(y), float((heading + np.pi) % (2 * np.pi) - np.pi), float(speed),
                    float(wheel), float((speed - state.speed) / dt))
