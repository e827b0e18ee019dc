"""Scenario adversaries: what each Longest6 scenario type does in the world once the ego reaches it.

The env matches the route's scenarios (routing/scenario_match.py) and hands the world one
`ScenarioEvent` per scenario, in world terms (a pose on a lane); the world knows no routes. A
scenario is triggered when the ego passes within TRIGGER_RADIUS of its pose. Implemented so far:
- Scenario1, control loss: for `control_loss_time` seconds the ego's steering and throttle get
  noise (held for 0.3 s at a time, seeded);
- Scenario3, dynamic object crossing: a van is parked at the kerb 15 m past the trigger and a
  walker stands hidden behind it; when the ego is about `lead_time` seconds (at its speed) from the
  walker's crossing line beyond the time the walker needs to reach the ego's lane centre, the walker
  crosses to the far sidewalk at `walker_speed`. It does not give way: a driver that watches can
  stop, one that does not hits it. The van is a real box: it hides the walker from the camera and
  the LiDAR until it steps out.
Types 4 and 7-10 are met (records list them) but have no adversary yet.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from drivebench.world.ego import Control, EgoState
from drivebench.world.geometry import box_corners
from drivebench.world.town_model import Town
from drivebench.world.walkers import Walkers

TRIGGER_RADIUS = 4.0          # [m] from the trigger pose
WITH_ADVERSARY = ("Scenario1", "Scenario3")
OCCLUDER = ("van", 5.6, 2.1, 2.3)   # kind, length, width, height [m]


@dataclass(frozen=True)
class ScenarioConfig:
    control_loss_time: float = 2.5      # [s] of perturbed control after the trigger
    control_loss_steer: float = 0.04    # std of the steering noise (of full lock: 1.4 degrees of wheel)
    control_loss_throttle: float = 0.1  # std of the throttle noise
    occluder_ahead: float = 15.0        # [m] from the trigger to the crossing line
    walker_speed: float = 2.0           # [m/s] a brisk walk
    lead_time: float = 1.2              # [s] a watching driver gets between seeing the walker and it reaching its lane
    min_send_distance: float = 10.0     # [m] a slow ego still meets the walker


@dataclass(frozen=True)
class ScenarioEvent:
    """One scenario on the ego's way, in world terms."""
    id: int
    type: str
    position: tuple[float, float]       # trigger [m]
    heading: float                      # [rad]
    lane: int                           # the lane the trigger lies on
    s: float                            # [m] arc length of the trigger on it


@dataclass(frozen=True)
class Prop:
    """A static box a scenario places (the occluding van): collidable and seen by the sensors."""
    id: int
    kind: str
    center: tuple[float, float]
    heading: float
    length: float
    width: float
    height: float


@dataclass
class _Running:
    event: ScenarioEvent
    triggered_at: float | None = None
    walker: int | None = None           # Scenario3's walker id
    crossing: np.ndarray | None = None  # Scenario3: where it enters the ego's lane
    direction: np.ndarray | None = None  # the lane's direction there
    walker_time: float = 0.0            # [s] from setting off to the ego's lane centre
    sent_at: float | None = None
    noise: list = field(default_factory=list)  # Scenario1: (until time, steer, throttle) segments


class ScenarioDirector:
    """Runs the adversaries of one world's scenarios; deterministic for a seed."""

    def __init__(self, town: Town, events: tuple[ScenarioEvent, ...], seed: int,
                 config: ScenarioConfig = ScenarioConfig()) -> None:
        self.town, self.config = town, config
        self.rng = np.random.default_rng([seed, 0x5CE])
        self.running = [_Running(e) for e in events]
        self.props: list[Prop] = []

    def place(self, walkers: Walkers) -> None:
        """Put every scenario's props and hidden actors in the world (at reset)."""
        self.props = []
        for run in self.running:
            if run.event.type == "Scenario3":
                self._place_crossing(run, walkers)
        self.prop_boxes = box_corners(np.array([p.center for p in self.props]).reshape(-1, 2),
                                      np.array([p.heading for p in self.props]),
                                      np.array([p.length for p in self.props]),
                                      np.array([p.width for p in self.props])) if self.props else np.zeros((0, 4, 2))

    def _place_crossing(self, run: _Running, walkers: Walkers) -> None:
        c, lane = self.config, self.town.lanes[run.event.lane]
        s_walk = min(run.event.s + c.occluder_ahead, lane.length - 1.0)
        half, (kind, length, width, height) = lane.width / 2, OCCLUDER
        heading = float(lane.geom.heading_at(s_walk))
        van = lane.geom.position(s_walk - length / 2 - 0.7, -(half + 0.3 + width / 2))   # right of the lane
        self.props.append(Prop(len(self.props), kind, (float(van[0]), float(van[1])), heading, length, width, height))
        hidden = lane.geom.position(s_walk, -(half + 1.6))                              # behind the van's front
        k = walkers.nearest_sidewalk(hidden)
        far = self.town.sidewalks[k].opposite
        if far is not None:
            a, b = (np.array(p) for p in (self.town.sidewalks[far].start, self.town.sidewalks[far].end))
            f = np.clip(np.dot(hidden - a, b - a) / max(np.dot(b - a, b - a), 1e-9), 0, 1)
            target, far_sidewalk = a + (b - a) * f, far
        else:
            target, far_sidewalk = lane.geom.position(s_walk, half + 3.0), k
        run.walker = walkers.add_hidden(hidden, target, far_sidewalk, c.walker_speed)
        run.crossing = lane.geom.position(s_walk, 0.0)
        run.direction = np.array([np.cos(heading), np.sin(heading)])
        run.walker_time = (half + 1.6) / c.walker_speed

    def update(self, time: float, ego: EgoState, walkers: Walkers) -> None:
        """Trigger scenarios the ego reaches; send hidden walkers when their moment comes."""
        for run in self.running:
            if run.triggered_at is None and np.hypot(ego.x - run.event.position[0],
                                                     ego.y - run.event.position[1]) < TRIGGER_RADIUS:
                run.triggered_at = time
                if run.event.type == "Scenario1":
                    self._draw_noise(run, time)
            if run.walker is not None and run.triggered_at is not None and run.sent_at is None:
                ahead = float(np.dot(run.crossing - ego.position, run.direction))
                reach = max(ego.speed * (run.walker_time + self.config.lead_time), self.config.min_send_distance)
                if 0.0 < ahead <= reach:
                    walkers.send(run.walker)
                    run.sent_at = time

    def _draw_noise(self, run: _Running, time: float) -> None:
        c, t = self.config, time
        while t < time + c.control_loss_time:
            t += 0.3
            run.noise.append((t, float(self.rng.normal(0, c.control_loss_steer)),
                              float(self.rng.normal(0, c.control_loss_throttle))))

    def perturb(self, control: Control, time: float) -> Control:
        """The control the car executes: the agent's, plus any control-loss noise active now."""
        for run in self.running:
            for until, steer, throttle in run.noise:
                if run.triggered_at is not None and time < until:
                    return Control(control.steer + steer, control.throttle + throttle, control.brake).clipped()[0]
        return control

    def summary(self) -> list[dict]:
        """What each scenario did, for the route's record."""
        return [{"id": r.event.id, "type": r.event.type, "x": round(r.event.position[0], 3),
                 "y": round(r.event.position[1], 3), "triggered_at": r.triggered_at,
                 "adversary": r.event.type in WITH_ADVERSARY} for r in self.running]
