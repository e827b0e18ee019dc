"""TransFuser's controller on the expert's own plan: the closed-loop score of a network whose waypoints
were exactly the expert's, so that a learned agent's failures can be split into the network's and the
controller's (`drivebench evaluate --agent expert-waypoints`).

Each step the expert decides its acceleration from the privileged view; its plan becomes four
waypoints 0.5 s apart on the route (constant acceleration, never reversing), in the ego frame, as the
network predicts them; the same WaypointController as the learned agents turns them into control.

`--agent-option plan=path`: the expert's plan as a path-and-speed network gives it (agents/models/
path_plan.py): 12 points 1 m apart along its path and the target speed its waypoints ask for, through
the controller that drives such a network. The control of the `--plan path` arm: what its controller
does with a right plan.
"""
from __future__ import annotations

import numpy as np

from agents.driving.controller import (ControllerConfig, ReadsControllerPlan, WaypointController, controller_config,
                                       desired_speed)
from agents.expert import ExpertAgent
from agents.models.path_plan import PATH_POINTS, PATH_SPACING, PLANS
from agents.training.frames import WAYPOINT_DT, WAYPOINTS
from drivebench.agent import Agent, RoutePlan, SensorSpec
from drivebench.world.ego import Control
from drivebench.world.geometry import to_local


def planned_distances(speed: float, accel: float, count: int = WAYPOINTS, dt: float = WAYPOINT_DT) -> np.ndarray:
    """Distances [m] travelled after dt, 2 dt, ... at constant acceleration, standing once stopped."""
    t = dt * np.arange(1, count + 1)
    if accel < 0:
        t = np.minimum(t, speed / -accel)
    return np.maximum(speed * t + 0.5 * accel * t ** 2, 0.0)


def route_points_at(points: np.ndarray, start: int, distances: np.ndarray) -> np.ndarray:
    """Points of a route sampled every metre (`points`), `distances` metres on from index `start`,
    interpolated between samples (the controller reads speed from the gap between waypoints)."""
    at = np.minimum(start + distances, len(points) - 1.0)
    lo = np.floor(at).astype(int)
    hi = np.minimum(lo + 1, len(points) - 1)
    frac = (at - lo)[:, None]
    return points[lo] * (1 - frac) + points[hi] * frac


def expert_plan(expert: ExpertAgent, speed: float) -> np.ndarray:
    """The expert's plan after its last decision (world frame, (4, 2)): its waypoints 0.5 s apart
    along the path it keeps to, at the acceleration it decided, as a network would predict them."""
    return route_points_at(expert.path.points, expert.progress, planned_distances(speed, expert.last_accel))


class ExpertWaypointsAgent(ReadsControllerPlan, Agent):
    """Privileged: the expert's plan as waypoints, driven by TransFuser's controller."""

    privileged = True

    def __init__(self, controller: ControllerConfig = ControllerConfig()) -> None:
        super().__init__()
        self.expert, self.controller_cfg, self.plan = ExpertAgent(), controller, "waypoints"
        self.predicted: np.ndarray | None = None
        self.controller: WaypointController | None = None

    def setup(self, config: dict | None = None) -> None:
        """`--agent-option steering=pursuit`: the expert's plan through pure pursuit instead (the
        control of the learned agents' pursuit diagnostic: what that steering does with a right plan)."""
        if config and ("steering" in config or "controller" in config):
            self.controller_cfg = controller_config(config)
        if config and "plan" in config:
            if config["plan"] not in PLANS:
                raise ValueError(f"--agent-option plan={config['plan']!r}: expected one of {', '.join(PLANS)}")
            self.plan = config["plan"]

    def sensors(self) -> list[SensorSpec]:
        return self.expert.sensors()

    def reset(self, route: RoutePlan) -> None:
        self.expert.reset(route)
        self.controller = WaypointController(self.controller_cfg)

    def run_step(self, obs: dict) -> Control:
        pos, heading, speed = np.asarray(obs["position"], float), float(obs["heading"][0]), float(obs["speed"][0])
        self.expert.decide(obs)
        world = expert_plan(self.expert, speed)
        self.predicted = world
        wps = to_local(world, pos, heading)
        if self.plan == "path":
            ahead = route_points_at(self.expert.path.points, self.expert.progress,
                                    PATH_SPACING * np.arange(1, PATH_POINTS + 1))
            return self.controller.control(wps, speed, path=to_local(ahead, pos, heading),
                                           target_speed=float(desired_speed(wps)))
        return self.controller.control(wps, speed)
