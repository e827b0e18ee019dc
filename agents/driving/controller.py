"""TransFuser's controller: predicted waypoints (ego frame, x forward, y left, 0.5 s apart) -> control,
with its stuck detector and creeping (constants in ../shared/reference/models.md).

- desired speed = 2 * |wp0 - wp1|; brake when desired < 0.4 m/s or speed / desired > 1.1;
- throttle = PID(5.0, 0.5, 1.0) on clip(desired - speed, 0, 0.25), clipped to [0, 0.75];
- steer = PID(1.25, 0.75, 0.3) on the angle to the mean of wp0 and wp1 [deg] / 90, clipped to
  [-1, 1]; CARLA steers right for positive values, so a point to the left gives a negative steer;
- the integral term is the mean of the last 20 errors (TransFuser's window);
- stuck: after 55 s below 0.1 m/s, creep at 4 m/s for 1.5 s (the first creeping step with zero
  steer); while creeping, a LiDAR point in the safety box just ahead brakes instead. TransFuser's
  box is 0-3 m ahead of its LiDAR sensor (mounted 1.3 m ahead of the car's centre, 2.5 m up),
  +-1.066 m to the side, 0.5-1.45 m above the ground; the world's points are in the ego frame (x
  from the car's centre, z above the ground, docs/world.md), so the box is 1.3-4.3 m ahead of the
  centre, up to 1.85 m beyond the bumper (controller version 2, CONTROLLER_VERSION). Version 1
  (until session 33) shifted the world's ego-frame points once more by the mount, which put the box
  below the ground: the check never fired, and every creep drove on into what stood ahead. It is kept
  behind `--agent-option controller=1` only so that the runs it drove can be replayed exactly (a
  replay of an earlier run reads the version from its run.json);
- steering is halved while braking or creeping (damped).

`steering="pursuit"` (a diagnostic, not TransFuser's; `--agent-option steering=pursuit`) replaces the
steering PID by pure pursuit on the same plan: the steer whose front-wheel angle drives the circle
through the ego and the aim point (the first waypoint at least `pursuit_min_aim` metres away, else
the last: a point on the plan itself, where TransFuser's mean of wp0 and wp1 lies inside a curve),
for the default ego (`VehicleParams`), not halved. TransFuser's
PID steers by the angle to its aim point, and a slow plan puts that point near, at a small angle for
the same curve: session 20 measured the ego driving a fifth of its plan's curvature below 2 m/s. The
circle's curvature does not shrink with the plan's speed, so this steering says how much of the
learned drivers' wide turns is that, rather than the shape of their plans.

A network with the path-and-speed plan (`plan: path`, agents/models/path_plan.py) gives its path and
target speed as well: the target speed replaces the desired speed read from the waypoints (the brake
and throttle rules stay), and the car steers by pure pursuit on the path at the expert's own lookahead
(`path_aim_base` + `path_aim_gain` x speed, at most `path_aim_max`), which does not move with the
plan's speed. That is the arm's controller, whatever `steering` says.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from agents.expert.controller import ControllerParams as ExpertLookahead
from drivebench.sensors.lidar import LidarSpec
from drivebench.world.ego import Control, VehicleParams

STEERINGS = ("angle", "pursuit")
CONTROLLER_VERSION = 2    # 2: the creep's LiDAR safety box reads the world's ego-frame points (session 34)
CONTROLLER_VERSIONS = (1, 2)
PURSUIT_NO_PLAN = 0.5   # [m] a plan whose aim point is nearer than this gives pursuit nothing to steer by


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
    # LiDAR safety box while creeping, in the ego frame of the world's points (metres: x ahead of the
    # car's centre, TransFuser's 0-3 m ahead of the sensor, which the world mounts 1.3 m ahead of it;
    # y to either side; z above the ground)
    box_x: tuple[float, float] = (LidarSpec.mount_x, LidarSpec.mount_x + 3.0)
    box_y: float = 1.066
    box_z: tuple[float, float] = (0.5, 1.45)
    steering: str = "angle"           # angle: TransFuser's PID; pursuit: the diagnostic above
    version: int = CONTROLLER_VERSION  # 1 replays runs before session 34 (the module docstring)
    pursuit_min_aim: float = 2.5      # [m] pursuit aims at a waypoint at least this far (a near aim point
                                      # turns waypoint noise into steering; about half the car's length)
    vehicle: VehicleParams = VehicleParams()   # what pursuit converts a curvature to a wheel angle for
    # a path plan's pursuit aims as far ahead as the expert's: base [m] + gain [s] x speed, at most max [m]
    path_aim_base: float = ExpertLookahead.lookahead_base
    path_aim_gain: float = ExpertLookahead.lookahead_gain
    path_aim_max: float = ExpertLookahead.lookahead_max

    def __post_init__(self) -> None:
        if self.steering not in STEERINGS:
            raise ValueError(f"steering {self.steering!r}: expected one of {', '.join(STEERINGS)} "
                             "(--agent-option steering=pursuit)")
        if self.version not in CONTROLLER_VERSIONS:
            raise ValueError(f"controller {self.version!r}: expected one of {', '.join(map(str, CONTROLLER_VERSIONS))} "
                             f"(--agent-option controller={CONTROLLER_VERSION}, the default)")


def controller_config(options: dict) -> ControllerConfig:
    """The controller an agent's options ask for (`--agent-option steering=pursuit`, `controller=1`),
    refused with the fix when unknown."""
    version = options.get("controller", CONTROLLER_VERSION)
    try:
        return ControllerConfig(steering=options.get("steering", "angle"),
                                version=int(version) if str(version).isdigit() else version)
    except ValueError as e:
        raise ValueError(f"--agent-option {e}") from None


def desired_speed(waypoints: np.ndarray) -> np.ndarray:
    """TransFuser's desired speed [m/s] of plans (..., 4, 2): the distance between the first two
    waypoints over their 0.5 s."""
    wp = np.asarray(waypoints, dtype=float)
    return 2.0 * np.linalg.norm(wp[..., 0, :] - wp[..., 1, :], axis=-1)


class ReadsControllerPlan:
    """Mixin for an agent that drives through a WaypointController: `Agent.plan_reading()` is the
    controller's reading of the last plan (None before the first step of a route), and its
    provenance names the controller's version (run.json: which rules turned the plans into control)."""

    controller: WaypointController | None = None
    controller_cfg: ControllerConfig               # set by the agent's __init__ and setup

    def plan_reading(self) -> tuple[float, bool] | None:
        return None if self.controller is None else self.controller.plan_reading()

    def provenance(self) -> dict:
        return {"controller": self.controller_cfg.version}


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
        self.plan_speed: float | None = None   # [m/s] the last plan's desired speed, before creeping
        self.plan_stop: bool | None = None     # whether that is below brake_speed (the plan asks to stop)

    def plan_reading(self) -> tuple[float, bool] | None:
        """(the last plan's desired speed, whether it asked to stop), None before the first step."""
        return None if self.plan_speed is None else (self.plan_speed, bool(self.plan_stop))

    def obstacle_ahead(self, lidar: np.ndarray | None) -> bool:
        """Any LiDAR point (the world's ego frame: x forward from the car's centre, y left, z above the
        ground) in the safety box just ahead."""
        if lidar is None or not len(lidar):
            return False
        c = self.cfg
        x, y, z = lidar[:, 0], lidar[:, 1], lidar[:, 2]
        box_x, box_y = c.box_x, c.box_y
        if c.version == 1:                 # read as sensor-frame points: a box below the ground, never entered
            x, z, box_x, box_y = x + LidarSpec.mount_x, z + LidarSpec.mount_z, (0.0, 3.0), 1.07
        inside = (x > box_x[0]) & (x < box_x[1]) & (np.abs(y) < box_y) & (z > c.box_z[0]) & (z < c.box_z[1])
        return bool(inside.any())

    def control(self, waypoints: np.ndarray, speed: float, lidar: np.ndarray | None = None,
                path: np.ndarray | None = None, target_speed: float | None = None) -> Control:
        """Control for a plan: TransFuser's waypoints, or a path plan's path and target speed [m/s]
        beside the waypoints it derives from them (the module docstring)."""
        c = self.cfg
        wp = np.asarray(waypoints, dtype=float)
        desired = float(desired_speed(wp)) if target_speed is None else float(target_speed)
        self.plan_speed, self.plan_stop = desired, desired < c.brake_speed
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
        if path is not None:
            steer = pursuit_steer(np.asarray(path, float), c, min(c.path_aim_base + c.path_aim_gain * speed, c.path_aim_max))
        elif c.steering == "pursuit":
            steer = pursuit_steer(wp, c)
        else:
            aim = (wp[0] + wp[1]) / 2.0
            angle = float(np.degrees(np.arctan2(aim[1], aim[0]))) / 90.0   # left positive
            steer = float(np.clip(self.turn.step(-angle), -1.0, 1.0))       # CARLA: positive steers right
        if creeping and self.first_creep:
            steer, self.first_creep = 0.0, False
        if (brake or creeping) and c.steering == "angle" and path is None:
            steer *= 0.5
        if brake:
            throttle = 0.0
        return Control(steer, throttle, 1.0 if brake else 0.0)


def pursuit_steer(waypoints: np.ndarray, c: ControllerConfig, aim: float | None = None) -> float:
    """Pure pursuit's steer for a plan in the ego frame (x forward, y left): the circle through the
    ego, tangent to its heading, and the aim point (the first point at least `aim` metres away,
    default `pursuit_min_aim`, else the last); CARLA's sign (positive steers right)."""
    far = np.flatnonzero(np.linalg.norm(waypoints, axis=1) >= (c.pursuit_min_aim if aim is None else aim))
    aim = waypoints[far[0] if len(far) else -1]
    d2 = float(aim @ aim)
    if d2 < PURSUIT_NO_PLAN ** 2:
        return 0.0                    # a standing plan: its points' noise would turn the wheels to the lock
    curvature = 2.0 * float(aim[1]) / d2
    return float(np.clip(-c.vehicle.wheel_for(curvature) / c.vehicle.max_steer, -1.0, 1.0))
