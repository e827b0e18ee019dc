"""The target plans of a collection's routes, rebuilt as the world built them for its agent, and the
plan point before a frame's target point: the second input of a network with two target points
(ModelConfig.target_points). A collected frame stores its pose and target point, not the plan, so the
plan is rebuilt from the collection's suite and recorded target plan, and the point is found by the
one rule the world uses for its observation (routing/global_plan.py, `previous_target_point`)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from agents.training.frames import MEASUREMENTS
from agents.training.view_shift import shifted_pose
from drivebench.routing.global_plan import previous_target_point, target_plan_points
from drivebench.routing.suites import load_suite


class RoutePlans:
    """Route id -> its target plan's world points, each built on first use. `source` (the collection's
    collect.json) names where the suite came from in errors."""

    def __init__(self, source: Path, suite: str, plan: str) -> None:
        self.source, self.suite, self.plan = source, suite, plan
        self.plans: dict[str, np.ndarray] = {}

    def points(self, route: str) -> np.ndarray:
        route = str(route)
        if route not in self.plans:
            specs = {str(r.id): r for r in load_suite(self.suite)}
            if route not in specs:
                raise ValueError(f"{self.source}: suite {self.suite!r} has no route {route}; two target points "
                                 "rebuild each route's plan from the collection's suite: re-collect the folder")
            self.plans[route] = target_plan_points(specs[route], self.plan)
        return self.plans[route]

    def previous_target(self, route: str, measurements: np.ndarray, target: np.ndarray,
                        shift: np.ndarray | None = None) -> np.ndarray:
        """The plan point before a frame's target point, in the frame's ego frame (its `measurements`
        give the pose), or in its shifted view's (`shift`, the view's lateral offset and yaw; `target`
        then the view's own)."""
        x, y, heading = (float(v) for v in measurements[MEASUREMENTS.index("x"):MEASUREMENTS.index("heading") + 1])
        position, heading = (np.array([x, y]), heading) if shift is None else shifted_pose(x, y, heading, shift)
        return previous_target_point(self.points(route), target, position, heading).astype(np.float32)
