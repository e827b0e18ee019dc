"""DAgger data: a learned agent drives and the expert labels each frame (`drivebench collect --driver CKPT`).

Why: session 24 replayed the path arm's closed loop with the expert riding along
(`benchmarks/on_policy_plans.py`, docs/results.md). Off its line, the arm's plan does not steer back:
it makes 0.02-0.15 of the expert's correction, and a third of its frames are out of its lane. The
expert's own driving, even with recovery bursts, shows few such states. DAgger (Ross, Gordon and
Bagnell, AISTATS 2011) collects them: the learned agent drives, and the expert labels the states it
drives into.

- Labels: each kept frame's waypoints are the expert's plan on that state (its four waypoints 0.5 s
  apart along its path, at the acceleration it decides: `--agent expert-waypoints`'s plan), in the
  ego frame, and its control columns are the expert's control. The driven trajectory is the
  driver's, so it labels nothing (path labels, `--plan path`, are refused on such a folder).
  The plan's points lie on the expert's path at the planned distances, so from an offset they ask
  for the whole correction at once: a stronger correction than the expert's own driving back would
  be (its pursuit looks 2 m + 0.35 s x speed ahead).
- Takeover, as HG-DAgger gates its expert (Kelly et al., ICRA 2019): where the ego is more than
  `takeover` metres from its route, or the driver has stood still for STUCK_S where the expert would
  drive, the expert drives for TAKEOVER_HOLD_S. The states stay ones a good plan brings back from, and
  a route does not end blocked against what the driver ran into. Frames are kept while either drives.
- No recovery bursts: the driver makes its own errors.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from agents.driving.agent import LearnedAgent
from agents.training.checkpoints import read_meta
from drivebench.agent.registry import resolve

STUCK_S = 10.0          # [s] the driver standing while the expert would go hands over
TAKEOVER_HOLD_S = 3.0   # [s] the expert drives this long after the last reason to
STILL = 0.1             # [m/s] below this the ego stands


class DriverError(ValueError):
    """A driver checkpoint that cannot drive this collection, for the user to fix."""


@lru_cache(maxsize=2)
def driver_agent(checkpoint: str) -> LearnedAgent:
    """The learned agent of a checkpoint, set up once per process (its network export takes seconds)."""
    model = str(read_meta(checkpoint).get("model"))
    cls = resolve(model)                            # the agent registered under the network's name
    if not issubclass(cls, LearnedAgent):
        raise DriverError(f"--driver {checkpoint}: holds a {model!r} network, not a learned agent's")
    agent = cls()
    agent.setup({"checkpoint": checkpoint})
    return agent


@dataclass
class Takeover:
    """When the expert drives instead of the driver (module docstring)."""
    offset: float                 # [m] from its route beyond which the expert takes over
    until: float = -1.0           # [s] the expert drives until this time
    stood: float = 0.0            # [s] the driver has stood while the expert would go

    def expert_drives(self, t: float, route_offset: float, speed: float, expert_would_go: bool, dt: float) -> bool:
        """Whether the expert drives the step at time `t`."""
        self.stood = self.stood + dt if speed < STILL and expert_would_go else 0.0
        if abs(route_offset) > self.offset or self.stood > STUCK_S:
            self.until, self.stood = t + TAKEOVER_HOLD_S, 0.0
        return t < self.until


def check_driver_sensors(agent: LearnedAgent, camera, bev, cfg) -> None:
    """The driver must see what it was trained on: the collection's camera and BEV (the preset's sizes)
    and its data's target-point rule (`cfg`: the CollectConfig)."""
    from drivebench.sensors.rig import sensor_options
    rig = sensor_options((s.id, s.options) for s in agent.sensors())
    if rig["camera"] != camera or rig["bev"] != bev:
        raise DriverError(f"--driver {cfg.driver}: its sensors ({rig['camera']}, {rig['bev']}) are not preset "
                          f"{cfg.preset!r}'s ({camera}, {bev}); collect with its checkpoint's preset (--preset)")
    rule = (rig.get("target_min_distance", cfg.target_min_distance), rig.get("target_plan", cfg.target_plan))
    if rule != (cfg.target_min_distance, cfg.target_plan):
        raise DriverError(f"--driver {cfg.driver}: trained with target points {rule}, the collection gives "
                          f"{(cfg.target_min_distance, cfg.target_plan)}; pass --target-min-distance {rule[0]} "
                          f"--target-plan {rule[1]}")
