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
  the LiDAR until it steps out;
- Scenario4, crossing after a turn: a walker stands at the kerb of the ego's exit lane, `exit_ahead`
  metres past the junction, and crosses it (sent as Scenario3's, with no occluder) as the ego turns;
- Scenario7, 8, 9, 10: a car from another approach crosses the ego's path through the junction
  without giving way (scenario_vehicles.py).
The env gives each event the lanes the ego's route takes from the trigger on (`path`) and the
other approaches' poses (`other_actors`, as in the scenario file), so the world needs no route.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from drivebench.world.ego import Control, EgoState
from drivebench.world.geometry import box_corners
from drivebench.world.lane_paths import arc_between, first_connector, locate
from drivebench.world.signals import GREEN, RED
from drivebench.world.scenario_vehicles import ADVERSARY_SIDES, CrossingVehicle, plan_crossing
from drivebench.world.town_model import Town
from drivebench.world.traffic import Traffic
from drivebench.world.walkers import Walkers

TRIGGER_RADIUS = 4.0          # [m] from the trigger pose
LIGHT_HOLD_MAX = 40.0         # [s] a junction scenario holds its lights at most this long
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
    exit_ahead: float = 8.0             # [m] Scenario4: from the start of the exit lane to the walker's line
    crossing_speed: float = 9.0         # [m/s] the junction adversary's cruise speed


@dataclass(frozen=True)
class ScenarioEvent:
    """One scenario on the ego's way, in world terms."""
    id: int
    type: str
    position: tuple[float, float]       # trigger [m]
    heading: float                      # [rad]
    lane: int                           # the lane the trigger lies on
    s: float                            # [m] arc length of the trigger on it
    path: tuple[int, ...] = ()          # the lanes the ego's route takes from `lane` on
    other_actors: tuple[tuple[str, float, float, float], ...] = ()  # (side, x, y, heading) of other approaches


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
    walker: int | None = None           # Scenario3/4's walker id
    crossing: tuple[int, float] | None = None  # Scenario3/4: where it enters the ego's path (index in path, s)
    walker_time: float = 0.0            # [s] from setting off to the ego's lane centre
    sent_at: float | None = None
    noise: list = field(default_factory=list)  # Scenario1: (until time, steer, throttle) segments
    vehicle: CrossingVehicle | None = None     # Scenario7-10's adversary
    adversary_id: int | None = None
    lights: dict[int, str] = field(default_factory=dict)  # signal states held while the ego crosses

    @property
    def path(self) -> tuple[int, ...]:
        return self.event.path or (self.event.lane,)

    @property
    def has_adversary(self) -> bool:
        return self.event.type == "Scenario1" or self.walker is not None or self.vehicle is not None


class ScenarioDirector:
    """Runs the adversaries of one world's scenarios; deterministic for a seed."""

    def __init__(self, town: Town, events: tuple[ScenarioEvent, ...], seed: int,
                 config: ScenarioConfig = ScenarioConfig(), dt: float = 0.05) -> None:
        self.town, self.config, self.dt = town, config, dt
        self.rng = np.random.default_rng([seed, 0x5CE])
        self.running = [_Running(e) for e in events]
        self.props: list[Prop] = []

    def place(self, walkers: Walkers) -> None:
        """Put every scenario's props and hidden actors in the world (at reset); plan the junction adversaries."""
        self.props = []
        for run in self.running:
            kind = run.event.type
            if kind == "Scenario3":
                lane = self.town.lanes[run.event.lane]
                self._place_walker(run, walkers, 0, min(run.event.s + self.config.occluder_ahead, lane.length - 1.0),
                                   occluded=True)
            elif kind == "Scenario4":
                exit_k = self._exit_lane(run.path)
                if exit_k is not None:
                    lane = self.town.lanes[run.path[exit_k]]
                    self._place_walker(run, walkers, exit_k, min(self.config.exit_ahead, lane.length - 1.0),
                                       occluded=False)
            elif kind in ADVERSARY_SIDES:
                plan = plan_crossing(self.town, kind, run.path, run.event.other_actors, self.rng)
                if plan is not None:
                    run.vehicle = CrossingVehicle(self.town, plan, run.path, self.config.crossing_speed)
        self.prop_boxes = box_corners(np.array([p.center for p in self.props]).reshape(-1, 2),
                                      np.array([p.heading for p in self.props]),
                                      np.array([p.length for p in self.props]),
                                      np.array([p.width for p in self.props])) if self.props else np.zeros((0, 4, 2))

    def _exit_lane(self, path: tuple[int, ...]) -> int | None:
        """Index in `path` of the first road lane after the first junction connector."""
        lanes = self.town.lanes
        k = first_connector(lanes, path)
        if k is None:
            return None
        return next((i for i in range(k + 1, len(path)) if lanes[path[i]].kind == "road"), None)

    def _place_walker(self, run: _Running, walkers: Walkers, k: int, s_walk: float, occluded: bool) -> None:
        """A walker standing at the kerb beside lane path[k] at s_walk (behind a van when occluded),
        to cross to the far sidewalk when sent."""
        c, lanes = self.config, self.town.lanes
        lane = lanes[run.path[k]]
        kerb = 0.0                                  # [m] from this lane's centre to the kerb-side lane's
        kerb_lane = lane
        while kerb_lane.right is not None:
            kerb_lane = lanes[kerb_lane.right]
            kerb += kerb_lane.width
        half, heading = lane.width / 2, float(lane.geom.heading_at(s_walk))
        if occluded:
            kind, length, width, height = OCCLUDER
            van = lane.geom.position(s_walk - length / 2 - 0.7, -(kerb + half + 0.3 + width / 2))  # at the kerb
            self.props.append(Prop(len(self.props), kind, (float(van[0]), float(van[1])), heading, length, width,
                                   height))
        hidden = lane.geom.position(s_walk, -(kerb + half + 1.6))                # behind the van's front
        near = walkers.nearest_sidewalk(hidden)
        far = self.town.sidewalks[near].opposite
        if far is not None:
            a, b = (np.array(p) for p in (self.town.sidewalks[far].start, self.town.sidewalks[far].end))
            f = np.clip(np.dot(hidden - a, b - a) / max(np.dot(b - a, b - a), 1e-9), 0, 1)
            target, far_sidewalk = a + (b - a) * f, far
        else:
            target, far_sidewalk = lane.geom.position(s_walk, half + 3.0), near
        run.walker = walkers.add_hidden(hidden, target, far_sidewalk, c.walker_speed)
        run.crossing = (k, s_walk)
        run.walker_time = (kerb + half + 1.6) / c.walker_speed

    def update(self, time: float, ego: EgoState, walkers: Walkers, traffic: Traffic) -> None:
        """Trigger scenarios the ego reaches; send hidden walkers and pace adversaries when their moment comes."""
        for run in self.running:
            if run.triggered_at is None and np.hypot(ego.x - run.event.position[0],
                                                     ego.y - run.event.position[1]) < TRIGGER_RADIUS:
                run.triggered_at = time
                if run.event.type == "Scenario1":
                    self._draw_noise(run, time)
                if run.vehicle is not None:
                    run.adversary_id = run.vehicle.start(traffic, ego).id
                    run.lights = self._held_lights(run)
            if run.triggered_at is None:
                continue
            if run.walker is not None and run.sent_at is None:
                at = locate(self.town.table, run.path, ego.position, reach=3.0)
                ahead = arc_between(self.town.table, run.path, at, run.crossing) if at is not None else np.inf
                reach = max(ego.speed * (run.walker_time + self.config.lead_time), self.config.min_send_distance)
                if 0.0 < ahead <= reach:
                    walkers.send(run.walker)
                    run.sent_at = time
            if run.vehicle is not None:
                run.vehicle.pace(ego, self.dt)
                if run.lights and (run.vehicle.ego_past_junction(ego) or time - run.triggered_at > LIGHT_HOLD_MAX):
                    run.lights = {}

    def _held_lights(self, run: _Running) -> dict[int, str]:
        """As CARLA's junction scenarios do: the ego's light green, every other light of the junction
        red, until the ego has crossed (signalised junctions only)."""
        town = self.town
        gate = town.lanes[run.vehicle.plan.ego_approach].gate
        if gate is None or town.gates[gate].kind != "signal":
            return {}
        ego_light = town.gates[gate].light
        return {l: GREEN if l == ego_light else RED for l in town.junctions[town.gates[gate].junction].lights}

    def light_overrides(self) -> dict[int, str]:
        """Signal states the running scenarios hold (light id -> state)."""
        out: dict[int, str] = {}
        for run in self.running:
            out.update(run.lights)
        return out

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
                 "adversary": r.has_adversary} for r in self.running]
