"""TransFuser's controller: predicted waypoints (ego frame, x forward, y left, 0.5 s apart) -> control,
with its stuck detector and creeping (constants in ../shared/reference/models.md).

- desired speed = 2 * |wp0 - wp1|; brake when desired < 0.4 m/s or speed / desired > 1.1;
- throttle = PID(5.0, 0.5, 1.0) on clip(desired - speed, 0, 0.25), clipped to [0, 0.75];
- steer = PID(1.25, 0.75, 0.3) on the angle to the mean of wp0 and wp1 [deg] / 90, clipped to
  [-1, 1]; CARLA steers right for positive values, so a point to the left gives a negative steer;
- the integral term is the mean of the last 20 errors (TransFuser's window);
- stuck: after 55 s below 0.1 m/s, creep at 4 m/s for 1.5 s (the first creeping step with zero
  steer); while creeping, a LiDAR point in the safety box just ahead brakes instead;
- steering is halved while braking or creeping (damped).
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from drivebench.world.ego import Control


@dataclass(frozen=True)
class ControllerConfig:
    turn_kp: float = 1.25
    turn_ki: float = 0.75
    turn_kd: float = 0.3
    speed_kp: float = 5.0
    speed_ki: float = 0.5
    speed_kd: float = 1.0
    window: int = 20
    brake_speed: float = 0.4          # [m/s] desired speed below which it brakes
    brake_ratio: float = 1.1          # speed / desired above which it brakes
    clip_delta: float = 0.25
    clip_throttle: float = 0.75
    stuck_speed: float = 0.1          # [m/s]
    stuck_time: float = 55.0          # [s] standing before it creeps
    creep_speed: float = 4.0          # [m/s]
    creep_time: float = 1.5           # [s]
    dt: float = 0.1                   # [s] between agent steps
    # LiDAR safety box while creeping, in the ego frame (metres; z above the ground)
    box_x: tuple[float, float] = (0.0, 3.0)
    box_y: float = 1.07
    box_z: tuple[float, float] = (0.5, 1.45)
    lidar_mount: tuple[float, float] = (1.3, 2.5)   # sensor x ahead of the centre, z above the ground


class PID:
    def __init__(self, kp: float, ki: float, kd: float, window: int) -> None:
        self.kp, self.ki, self.kd = kp, ki, kd
        self.errors: deque[float] = deque([0.0] * window, maxlen=window)

    def step(self, error: float) -> float:
        self.errors.append(error)
        integral = float(np.mean(self.errors))
        derivative = self.errors[-1] - self.errors[-2]
        return self.kp * error + self.ki * integral + self.kd * derivative


class WaypointController:
    """Stateful per route: PIDs, the stuck counter and the creeping timer."""

    def __init__(self, cfg: ControllerConfig = ControllerConfig()) -> None:
        self.cfg = cfg
        self.turn = PID(cfg.turn_kp, cfg.turn_ki, cfg.turn_kd, cfg.window)
        self.speed = PID(cfg.speed_kp, cfg.speed_ki, cfg.speed_kd, cfg.window)
        self.stuck_for = 0.0          # [s] standing still
        self.creep_left = 0.0         # [s] of creeping left
        self.first_creep = False

    def obstacle_ahead(self, lidar: np.ndarray | None) -> bool:
        """Any LiDAR point (sensor frame: x forward, y left, z up) in the safety box just ahead."""
        if lidar is None or not len(lidar):
            return False
        c = self.cfg
        x = lidar[:, 0] + c.lidar_mount[0]
        z = lidar[:, 2] + c.lidar_mount[1]
        inside = (x > c.box_x[0]) & (x < c.box_x[1]) & (np.abs(lidar[:, 1]) < c.box_y) & (z > c.box_z[0]) & (z < c.box_z[1])
        return bool(inside.any())

    def control(self, waypoints: np.ndarray, speed: float, lidar: np.ndarray | None = None) -> Control:
        c = self.cfg
        wp = np.asarray(waypoints, dtype=float)
        desired = 2.0 * float(np.linalg.norm(wp[0] - wp[1]))
        # stuck detection and creeping
        self.stuck_for = self.stuck_for + c.dt if speed < c.stuck_speed else 0.0
        if self.creep_left <= 0 and self.stuck_for > c.stuck_time:
            self.creep_left, self.first_creep, self.stuck_for = c.creep_time, True, 0.0
        creeping = self.creep_left > 0
        if creeping:
            self.creep_left -= c.dt
            desired = c.creep_speed
        brake = desired < c.brake_speed or (desired > 0 and speed / desired > c.brake_ratio)
        if creeping and self.obstacle_ahead(lidar):
            brake = True
        delta = float(np.clip(desired - speed, 0.0, c.clip_delta))
        throttle = float(np.clip(self.speed.step(delta), 0.0, c.clip_throttle))
        aim = (wp[0] + wp[1]) / 2.0
        angle = float(np.degrees(np.arctan2(aim[1], aim[0]))) / 90.0   # left positive
        steer = float(np.clip(self.turn.step(-angle), -1.0, 1.0))       # CARLA: positive steers right
        if creeping and self.first_creep:
            steer, self.first_creep = 0.0, False
        if brake or creeping:
            steer *= 0.5
        if brake:
            throttle = 0.0
        return Control(steer, throttle, 1.0 if brake else 0.0)
