"""The expert's watch on crossing traffic at signalised and stop-controlled junctions, and on the
priority traffic a ramp merges into at an interchange (the yield gate's 4 s gap does not cover a
ramp connector driven at its 5.6 m/s limit).

A car whose lane leads into a connector that meets ours (crossing or merging, `lane_paths`) is a
threat when, at its current speed (speeding up to its lane's limit if it accelerates), it would be
at the conflict point while we are (a time window
with a margin), unless it is stopping on schedule for its own red light or stop sign (its
deceleration, estimated from its speed over the last step, is what stopping at its line takes).
Once a car has been a threat it stays one until it stands still or has passed: a car that ran a
red light is not trusted again because it eases off. Against a threat the expert stops before
the conflict point (before the junction, where the conflict starts at its edge) if it still can,
and otherwise keeps going to clear it.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from drivebench.routing.planner import DenseRoute
from drivebench.world.actor_tables import VehicleColumn as V
from drivebench.world.lane_paths import meeting_point
from drivebench.world.signals import LightCode
from drivebench.world.town_model import Town

WATCHED_CONTROLS = ("signal", "stop")   # and, at interchanges, the merge behind a ramp's yield gate
CONFLICT_DISTANCE = 3.0   # [m] between centre lines: the cars' bodies meet (parallel lanes are 3.5 m apart)
LOOK_AHEAD = 50           # [m] of route searched for junction connectors
TIME_MARGIN = 1.5         # [s] on either side of our window at the conflict point
ON_SCHEDULE = 1.0         # [m/s^2] slack when judging whether a car is stopping at its line
MAX_STOP_DECEL = 6.0      # [m/s^2] beyond this we cannot stop before the conflict: go on
MIN_ACCEL = 0.3           # [m/s^2] a crossing car accelerating harder than this is predicted speeding up
OVERSHOOT = 2.0           # [m] past our stop point we still wait for a car we were stopping for
TOP_SPEED = 12.0          # [m/s] we are predicted to speed up to this through a junction (or its connector's limit)


@dataclass(frozen=True)
class Conflict:
    distance: float       # [m] along our route from our centre to the conflict point
    actor: int


@dataclass
class CrossingWatch:
    """Per-route state of the watch (speeds seen last step, cars that have been threats)."""
    town: Town
    route: DenseRoute
    dt: float = 0.1
    last_speed: dict[int, float] = field(default_factory=dict)
    threats: set[int] = field(default_factory=set)
    yielding_to: set[int] = field(default_factory=set)   # threats we have started to stop for
    _pairs: dict[tuple[int, int], tuple[float, float] | None] = field(default_factory=dict)

    def our_connectors(self, progress: int) -> list[tuple[int, int]]:
        """(route index of its first point, connector uid) of watched junction connectors ahead."""
        lanes, out, seen = self.town.lanes, [], set()
        stop = min(progress + LOOK_AHEAD, len(self.route.points))
        for k in range(max(progress - 30, 0), stop):
            uid = int(self.route.lane_of_point[k])
            lane = lanes[uid]
            if uid not in seen and lane.kind == "connector" and lane.junction is not None \
                    and self.watched(lane):
                seen.add(uid)
                out.append((k, uid))
        return out

    def watched(self, connector) -> bool:
        """Signalised and stop-controlled junctions; at an interchange, only a connector that yields
        (the ramp's merge): on the priority side the merging cars give way to us."""
        control = self.town.junctions[connector.junction].control
        return control in WATCHED_CONTROLS or (control == "interchange" and bool(connector.yield_to))

    def pair(self, a: int, b: int) -> tuple[float, float] | None:
        """Where lane a starts to come within CONFLICT_DISTANCE of lane b (cached)."""
        if (a, b) not in self._pairs:
            self._pairs[(a, b)] = meeting_point(self.town.table, a, b, CONFLICT_DISTANCE)
        return self._pairs[(a, b)]

    def stopping_on_schedule(self, lane: int, s: float, speed: float, accel: float, lights: np.ndarray) -> bool:
        """It must stop at the end of `lane` (red, yellow, stop sign) and is decelerating as that takes."""
        town = self.town
        gate = town.lanes[lane].gate
        if town.lanes[lane].kind != "road" or gate is None:
            return False
        g = town.gates[gate]
        must = g.kind == "stop" or (g.kind == "signal" and int(lights[g.light]) in (LightCode.RED, LightCode.YELLOW))
        to_line = float(town.table.length[lane]) - s
        if not must or to_line < 1.0:
            return False
        return speed ** 2 / (2 * to_line) <= max(-accel, 0.0) + ON_SCHEDULE

    def conflicts(self, progress: int, speed: float, ego_length: float, vehicles: np.ndarray,
                  lights: np.ndarray) -> list[Conflict]:
        """Threats to our path through the next watched junction, as distances to stop before."""
        speeds = {int(r[V.ID]): float(r[V.SPEED]) for r in vehicles}
        accel = {i: (v - self.last_speed.get(i, v)) / self.dt for i, v in speeds.items()}
        self.last_speed = speeds
        ours = self.our_connectors(progress)
        if not ours:
            self.threats &= set(speeds)
            return []
        route_lanes = set(int(u) for u in self.route.lane_of_point[progress:progress + LOOK_AHEAD])
        lanes, table, out = self.town.lanes, self.town.table, []
        for row in vehicles:
            ident, v = int(row[V.ID]), float(row[V.SPEED])
            if v < 0.5:
                self.threats.discard(ident)
                continue
            found = table.project(row[V.X:V.Y + 1], row[V.HEADING], radius=3.0, max_angle=np.radians(30))
            if not found or found[0][0] in route_lanes:
                continue
            uid, s = found[0][0], found[0][1]
            if lanes[uid].kind == "connector":  # connectors of one approach overlap at first: any of them
                options = [(f[0], -f[1]) for f in found if lanes[f[0]].kind == "connector" and abs(f[2]) < 1.0]
            else:
                options = [(c, float(table.length[uid]) - s) for c in lanes[uid].successors]
            hit = None
            for c, offset in options:
                for start, mine in ours:
                    if c == mine or lanes[c].junction != lanes[mine].junction:
                        continue
                    theirs, ours_first = self.pair(c, mine), self.pair(mine, c)
                    if theirs is not None and offset + theirs[0] > -row[V.LENGTH]:
                        s_c, s_e = theirs[0], ours_first[0]
                        ours_at = start - progress + s_e
                        if hit is None or ours_at < hit[0]:
                            hit = (ours_at, offset + s_c, start - progress, float(lanes[mine].speed_limit))
            if hit is None:
                self.threats.discard(ident)
                continue
            ours_at, theirs_at, entry, our_limit = hit
            clear = ego_length / 2 + row[V.WIDTH] / 2 + 1.0
            top = min(TOP_SPEED, our_limit)   # a tight ramp connector holds us to its limit
            t_in, t_out = travel_time(ours_at - clear, speed, top=top), travel_time(ours_at + clear, speed, top=top)
            a, top = accel.get(ident, 0.0), max(float(lanes[uid].speed_limit), v)
            a_in = arrival_time(theirs_at - row[V.LENGTH] / 2 - 2.0, v, a, top)
            a_out = arrival_time(theirs_at + row[V.LENGTH] / 2 + 2.0, v, a, top)
            meets = a_in < t_out + TIME_MARGIN and a_out > t_in - TIME_MARGIN
            if ident not in self.threats and meets and \
                    not self.stopping_on_schedule(uid, s, v, accel.get(ident, 0.0), lights):
                self.threats.add(ident)
            if ident in self.threats and theirs_at + row[V.LENGTH] / 2 > 0:
                stop_at = ours_at - clear - 1.0
                if stop_at <= 0:  # the conflict starts at the junction's edge (a left turn across): wait before it
                    stop_at = max(stop_at, entry - ego_length / 2 - 1.0)
                if ident in self.yielding_to and stop_at > -OVERSHOOT:
                    out.append(Conflict(max(stop_at, 0.0), ident))   # keep waiting, even a little past the point
                elif stop_at > 0 and speed ** 2 / (2 * stop_at) < MAX_STOP_DECEL:
                    self.yielding_to.add(ident)
                    out.append(Conflict(stop_at, ident))
        self.threats &= set(speeds)
        self.yielding_to &= self.threats
        return out


def arrival_time(distance: float, speed: float, accel: float, top: float) -> float:
    """[s] until a crossing car covers `distance` (negative: it is past that point already): at its
    speed, or speeding up to `top` when it accelerates (a car that pulls away from its red line
    arrives much sooner than its speed says)."""
    if distance <= 0 or accel < MIN_ACCEL:
        return distance / speed
    return travel_time(distance, speed, accel, top)


def travel_time(distance: float, speed: float, accel: float = 2.0, top: float = 12.0) -> float:
    """[s] to cover `distance` from `speed`, accelerating at `accel` up to `top` (0 if already there)."""
    if distance <= 0:
        return 0.0
    v = max(speed, 0.0)
    d_acc = max(top ** 2 - v ** 2, 0.0) / (2 * accel)
    if distance <= d_acc:
        return float((-v + np.sqrt(v ** 2 + 2 * accel * distance)) / accel)
    return float((top - v) / accel + (distance - d_acc) / top)
