"""The agent contract: what every driver (expert, TransFuser, LightFuser, a user's own) implements.

Shaped like the CARLA leaderboard's AutonomousAgent: `sensors()` declares what
the agent reads, `reset(route)` hands the global plan, `act(obs)` returns a
control. The base class times every `act` call, failing ones too. It lives in
`drivebench` so that the benchmark depends on the contract, never on the drivers.
"""
from __future__ import annotations

import abc
import time
from dataclasses import dataclass, field

import numpy as np

from drivebench.routing.planner import DenseRoute
from drivebench.world.ego import Control, VehicleParams

__all__ = ["Agent", "Control", "RoutePlan", "SensorSpec"]


@dataclass(frozen=True)
class SensorSpec:
    """One sensor an agent reads (cf. CARLA's sensors() entries)."""
    id: str        # key in the observation: rgb | depth | semantics | lidar | bev | measurements | privileged
    type: str      # e.g. "sensor.camera.rgb", "sensor.lidar.ray_cast", "sensor.other.privileged"
    options: dict = field(default_factory=dict, hash=False, compare=False)


@dataclass(frozen=True)
class RoutePlan:
    """The global plan handed to an agent when a route starts."""
    route_id: str
    town: str
    sparse: np.ndarray       # (N, 3) waypoints x, y, yaw [deg] as in the route file
    dense: DenseRoute        # the lane route every metre (what the criteria score against)
    vehicle: VehicleParams = VehicleParams()  # the ego's dynamics (CARLA: the hero's physics control)


class Agent(abc.ABC):
    """Base of every driver. Subclasses implement `sensors`, `reset` and `run_step`."""

    privileged: bool = False  # True for agents that read world state; written into results

    def __init__(self) -> None:
        self.act_times: list[float] = []  # [s] wall time of each act() call

    def setup(self, config: dict | None = None) -> None:
        """Load weights or parameters once per worker (before the first route)."""

    @abc.abstractmethod
    def sensors(self) -> list[SensorSpec]:
        """What this agent reads; the environment computes nothing else."""

    @abc.abstractmethod
    def reset(self, route: RoutePlan) -> None:
        """Start a route with its global plan."""

    @abc.abstractmethod
    def run_step(self, obs: dict) -> Control:
        """One control decision at 10 Hz."""

    def provenance(self) -> dict:
        """What identifies this driver beyond its name (e.g. the digest of the weights it loaded);
        written into run.json after `setup`, so that results say which weights drove."""
        return {}

    def plan_reading(self) -> tuple[float, bool] | None:
        """(the speed [m/s] the agent's own plan asked for on its last step, whether its controller read
        that as a stop), or None for a driver without such a plan. The trace keeps it, so that reports
        say whether a plan asked to stop by the agent's own rule, not one the harness copies."""
        return None

    def act(self, obs: dict) -> Control:
        start = time.perf_counter()
        try:
            return self.run_step(obs)
        finally:
            self.act_times.append(time.perf_counter() - start)

    def close(self) -> None:
        """Release resources at the end of the evaluation."""
