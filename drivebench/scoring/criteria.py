"""One small class per leaderboard-1.0 rule. Each reads one agent step's `StepEvents` at a time.

A criterion returns the infractions the step produced and sets `failure` (the
status reason) when its rule ends the route. All thresholds are the leaderboard's
(see ../shared/reference/scoring.md). `RouteCriteria` is the one owner of route
progress, completion and timeout: the env and the runner read them from it.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from drivebench.routing.planner import DenseRoute
from drivebench.routing.progress import advance_progress
from drivebench.world.geometry import polyline_lengths
from drivebench.world.world import StepEvents

SCORING_RULES = 2   # the rules' version, in run.json: 2 since sidewalks stopped counting as collisions
                    # (session 12); 1 before (sidewalk contacts were layout collisions)

INFRACTION_KEYS = ("collisions_layout", "collisions_pedestrian", "collisions_vehicle", "outside_route_lanes",
                   "red_light", "route_dev", "route_timeout", "stop_infraction", "vehicle_blocked")


def at(pos) -> str:
    """The location suffix tools parse: 'at (x=..., y=..., z=...)'."""
    return f"at (x={pos[0]:.3f}, y={pos[1]:.3f}, z=0.000)"


@dataclass(frozen=True)
class Infraction:
    key: str                  # one of INFRACTION_KEYS
    message: str
    position: tuple[float, float]
    time: float


class Criterion:
    failure: str | None = None

    def update(self, ev: StepEvents) -> list[Infraction]:
        return []

    def finish(self, ev: StepEvents) -> list[Infraction]:
        return []


class RouteCompletion(Criterion):
    """RC = 100 x route distance up to the last passed point (1 m points, 2-point window per tick) /
    route length; exactly 100 once > 99 % is passed and the ego is within 10 m of the end."""

    def __init__(self, route: DenseRoute, ticks_per_step: int = 2) -> None:
        self.route, self.ticks = route, ticks_per_step  # the leaderboard scans once per 20 Hz tick
        self.s = polyline_lengths(route.points)
        self.progress = 0
        self.completed = False

    @property
    def distance(self) -> float:
        return float(self.s[self.progress])

    @property
    def percentage(self) -> float:
        return 100.0 if self.completed else 100.0 * self.distance / self.s[-1]

    def update(self, ev: StepEvents) -> list[Infraction]:
        self.progress = advance_progress(self.route.points, self.route.headings, self.progress, ev.ego.position,
                                         self.ticks)
        if self.distance > 0.99 * self.s[-1] and np.linalg.norm(ev.ego.position - self.route.points[-1]) < 10.0:
            self.completed = True
        return []


class OutsideRouteLanes(Criterion):
    """Outside = farther than lane_width/2 + 1.3 m from the nearest lane's centre, or against its
    direction (> 120 degrees). Route distance advanced while outside is summed; one event at the
    end with its percentage of the completed route; IS x (1 - percentage / 100)."""

    MARGIN = 1.3       # [m]
    MAX_ANGLE = 120.0  # [deg]

    def __init__(self, completion: RouteCompletion) -> None:
        self.completion = completion
        self.last = 0.0
        self.outside = 0.0
        self.percentage = 0.0

    def update(self, ev: StepEvents) -> list[Infraction]:
        lane = ev.lane
        out = lane.lane < 0 or abs(lane.lateral) > lane.width / 2 + self.MARGIN or lane.angle > self.MAX_ANGLE
        advanced = self.completion.distance - self.last
        self.last = self.completion.distance
        if out:
            self.outside += advanced
        return []

    def finish(self, ev: StepEvents) -> list[Infraction]:
        driven = self.completion.distance
        if self.outside <= 0.0 or driven <= 0.0:
            return []
        self.percentage = 100.0 * self.outside / driven
        msg = (f"Agent went outside its route lanes for about {self.outside:.3f} meters "
               f"({self.percentage:.2f}% of the completed route)")
        return [Infraction("outside_route_lanes", msg, tuple(ev.ego.position), ev.time)]


class RouteDeviation(Criterion):
    """Fails when >= 30 m from the closest of the next 5 route points, or after driving more than
    30 % of the route length while >= 15 m away from it."""

    MAX_DISTANCE, OFF_DISTANCE, OFF_FRACTION = 30.0, 15.0, 0.30

    def __init__(self, completion: RouteCompletion, route_length: float) -> None:
        self.completion, self.route_length = completion, route_length
        self.off_driven = 0.0

    def update(self, ev: StepEvents) -> list[Infraction]:
        pts = self.completion.route.points
        k = self.completion.progress
        d = float(np.min(np.linalg.norm(pts[k + 1:k + 6] - ev.ego.position, axis=1))) if k + 1 < len(pts) else 0.0
        if d >= self.OFF_DISTANCE:
            self.off_driven += ev.distance
        if d >= self.MAX_DISTANCE or self.off_driven > self.OFF_FRACTION * self.route_length:
            self.failure = "Agent deviated from the route"
            return [Infraction("route_dev", f"Agent deviated from the route {at(ev.ego.position)}",
                               tuple(ev.ego.position), ev.time)]
        return []


class AgentBlocked(Criterion):
    """Fails after 180 s of simulated time below 0.1 m/s."""

    MIN_SPEED, MAX_TIME = 0.1, 180.0

    def __init__(self) -> None:
        self.since: float | None = None

    def update(self, ev: StepEvents) -> list[Infraction]:
        if ev.ego.speed >= self.MIN_SPEED:
            self.since = None
            return []
        self.since = ev.time if self.since is None else self.since
        if ev.time - self.since >= self.MAX_TIME:
            self.failure = "Agent got blocked"
            return [Infraction("vehicle_blocked", f"Agent got blocked {at(ev.ego.position)}",
                               tuple(ev.ego.position), ev.time)]
        return []


def route_timeout(route_length: float) -> int:
    """Simulated-time budget [s] of a route: int(0.8 s/m x length + 5 s)."""
    return int(0.8 * route_length + 5.0)


class RouteTimeout(Criterion):
    def __init__(self, route_length: float) -> None:
        self.budget = route_timeout(route_length)

    def update(self, ev: StepEvents) -> list[Infraction]:
        if ev.time > self.budget:
            self.failure = "Agent timed out"
            return [Infraction("route_timeout", "Route timeout.", tuple(ev.ego.position), ev.time)]
        return []


COLLISION_KEYS = {"vehicle": "collisions_vehicle", "walker": "collisions_pedestrian", "layout": "collisions_layout"}


class Collisions(Criterion):
    """One event per new contact, as the leaderboard 1.0 CollisionTest counts them:
    - a sidewalk is not a collision (driving on it is an invasion, counted by OutsideRouteLanes);
    - not counted again: the actor of the last collision, until 5 s after the latest collision
      (the town's own geometry, CARLA's map mesh with id 0, never becomes that actor); and
      anything within 3 m of a remembered collision spot (forgotten beyond 5 m)."""

    SAME_ACTOR_TIME, SPOT_RADIUS, SPOT_FORGET = 5.0, 3.0, 5.0
    NOT_COLLISIONS = ("sidewalk",)   # scenario_runner: static types containing "sidewalk" are ignored

    def __init__(self) -> None:
        self.last_actor: tuple[str, int] | None = None   # (type, id) of the last spawned actor hit
        self.collision_time = 0.0                         # [s] of the latest counted collision
        self.spots: list[np.ndarray] = []

    def update(self, ev: StepEvents) -> list[Infraction]:
        self.spots = [s for s in self.spots if np.linalg.norm(ev.ego.position - s) <= self.SPOT_FORGET]
        if self.last_actor and ev.time - self.collision_time > self.SAME_ACTOR_TIME:
            self.last_actor = None
        out = []
        for c in ev.contacts:
            if c.other_type == "layout" and c.other_kind in self.NOT_COLLISIONS:
                continue
            if self.last_actor == (c.other_type, c.other_id):
                continue
            if any(np.linalg.norm(ev.ego.position - s) <= self.SPOT_RADIUS for s in self.spots):
                continue
            self.collision_time = ev.time
            self.spots.append(np.array(ev.ego.position, dtype=float))
            if not c.map_geometry:
                self.last_actor = (c.other_type, c.other_id)
            type_id = {"vehicle": f"vehicle.{c.other_kind}", "walker": "walker.pedestrian"}.get(
                c.other_type, f"static.{c.other_kind}")
            msg = f"Agent collided against object with type={type_id} and id={c.other_id} {at(c.position)}"
            out.append(Infraction(COLLISION_KEYS[c.other_type], msg, c.position, ev.time))
        return out


class RedLight(Criterion):
    """Crossing a signal's stop line while it shows red."""

    def update(self, ev: StepEvents) -> list[Infraction]:
        return [Infraction("red_light", f"Agent ran a red light {c.id} {at(c.position)}", c.position, ev.time)
                for c in ev.crossings if c.kind == "light" and c.state == "red"]


class StopSign(Criterion):
    """Leaving a stop sign's zone without ever going below 0.1 m/s inside it."""

    MIN_SPEED = 0.1

    def __init__(self) -> None:
        self.inside: dict[int, bool] = {}  # sign id -> stopped while inside

    def update(self, ev: StepEvents) -> list[Infraction]:
        out = []
        now = set(ev.stop_zones)
        for sign in now:
            stopped = self.inside.get(sign, False) or ev.ego.speed < self.MIN_SPEED
            self.inside[sign] = stopped
        for sign in [s for s in self.inside if s not in now]:
            if not self.inside.pop(sign):
                out.append(Infraction("stop_infraction", f"Agent ran a stop with id={sign} {at(ev.ego.position)}",
                                      tuple(ev.ego.position), ev.time))
        return out


@dataclass
class RouteCriteria:
    """All criteria of one route, updated together: the one owner of progress, completion and timeout."""
    route: DenseRoute
    route_length: float                     # leaderboard length (sparse waypoints) [m]
    ticks_per_step: int = 2                 # physics ticks per agent step (the progress window scans per tick)
    infractions: list[Infraction] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.completion = RouteCompletion(self.route, self.ticks_per_step)
        self.outside = OutsideRouteLanes(self.completion)
        self.timeout = RouteTimeout(self.route_length)
        self.criteria: list[Criterion] = [self.completion, self.outside,
                                          RouteDeviation(self.completion, self.route_length), AgentBlocked(),
                                          self.timeout, Collisions(), RedLight(), StopSign()]
        self.finished = False

    def update(self, ev: StepEvents) -> list[Infraction]:
        """Score one step; returns the infractions it produced."""
        new: list[Infraction] = []
        for c in self.criteria:
            new += c.update(ev)
        self.infractions += new
        return new

    @property
    def failure(self) -> str | None:
        return next((c.failure for c in self.criteria if c.failure), None)

    @property
    def timed_out(self) -> bool:
        return self.timeout.failure is not None

    @property
    def done(self) -> bool:
        return self.completion.completed or self.failure is not None

    def finish(self, ev: StepEvents) -> list[Infraction]:
        """End-of-route infractions (outside-lane share); once per route, whoever ends it."""
        if self.finished:
            return []
        self.finished = True
        new: list[Infraction] = []
        for c in self.criteria:
            new += c.finish(ev)
        self.infractions += new
        return new
