"""ExpertAgent: follows the dense route with pure pursuit; IDM speed over every hazard ahead."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivebench.agent import Agent, RoutePlan, SensorSpec
from drivebench.routing.planner import LANE_CHANGE_LENGTH
from agents.expert.crossing_traffic import CrossingWatch
from agents.expert.controller import ControllerParams, control_from, pure_pursuit_steer
from agents.expert.hazards import Obstacle, actors_in_corridor, swept_conflict, yield_conflict
from agents.expert.lane_change import (COMMITTED, LaneChange, cars_in_lane, find_lane_change, lane_offsets,
                                       MERGE_LENGTH, MERGE_TIME, merge, merge_accel, merge_offsets, shifted_route,
                                       sideways_towards)
from drivebench.world.actor_tables import VehicleColumn as V
from drivebench.world.actor_tables import WalkerColumn as W
from drivebench.world.ego import Control, VehicleParams
from drivebench.world.geometry import to_local
from drivebench.world.signals import LightCode
from drivebench.world.towns import load_town
from drivebench.world.traffic import DriverParams, idm_accel

WALKER_TIMES = (0.0, 1.0, 2.0, 3.0)  # [s] walkers are checked where they will be
MERGE_HORIZON = 3.0                  # [s] of our speed (at least 25 m): lane changes this close are merged into
MERGE_LOOK_BACK = 60                 # [m] cars this far behind us in the target lane are watched
GAP_CONFIRM_STEPS = 5                # a gap must stay free this many steps (0.5 s) before we leave our lane for it
AT_GRADE = 20.0                      # [m] of a flyover lane from either end still at ground level
NPC_REACTION = 1.0                   # [s] CARLA-like traffic's reaction time: the car behind closes on us meanwhile


@dataclass(frozen=True)
class ExpertParams:
    speed_factor: float = 0.9        # of the lane's limit
    comfort_dec: float = 2.5         # [m/s^2] when slowing for a slower lane ahead
    stop_margin: float = 3.0         # [m] ego centre stops this far before a stop line
    vehicle_gap: float = 4.0         # [m] jam distance to a leader
    walker_gap: float = 3.0          # [m] from the walker to our front bumper
    horizon: int = 70                # [m] of route checked for hazards
    stop_sign_wait: float = 1.0      # [s] standing still at a stop sign before going
    yellow_dec: float = 6.0          # [m/s^2] on yellow, stop whenever this deceleration suffices


class ExpertAgent(Agent):
    """Privileged rule-based driver: obeys lights and stop signs, yields, keeps its gap."""

    privileged = True

    def __init__(self, params: ExpertParams = ExpertParams(), control: ControllerParams = ControllerParams()) -> None:
        super().__init__()
        self.params, self.ctl = params, control
        self.vehicle: VehicleParams | None = None   # the ego's dynamics, from the route plan at reset
        self.idm = DriverParams(comfort_acc=2.0, comfort_dec=3.0, distance_wanted=params.vehicle_gap,
                                time_wanted=1.2)
        self.predicted: np.ndarray | None = None

    def sensors(self) -> list[SensorSpec]:
        return [SensorSpec("measurements", "sensor.other.measurements"),
                SensorSpec("privileged", "sensor.other.privileged")]

    def reset(self, route: RoutePlan) -> None:
        self.vehicle = route.vehicle          # the ego's dynamics: what steering drives which curve
        self.route = route.dense
        self.town = load_town(route.town)
        self.progress = 0
        self.time = 0.0
        self.stopped: dict[int, float] = {}   # stop-sign gate -> time we came to a stop there
        self.committed: set[int] = set()      # gates we passed the decision point of
        self.limits = np.array([self.town.lanes[u].speed_limit for u in self.route.lane_of_point])
        self.levels = np.array([self.town.lanes[u].level for u in self.route.lane_of_point])
        self.route_index = {uid: k for k, uid in enumerate(self.route.lanes)}
        self.crossing = CrossingWatch(self.town, self.route)
        self.path = self.route                # what we steer along: the route, or beside it while we merge
        self.change: LaneChange | None = None  # the lane change we are merging into
        self.holding = False                  # keeping our lane beside the route until the target lane has a gap
        self.merge_stop: float | None = None  # [m] ahead: where we stop if that gap has not come
        self.next_change_from = 0             # route index from which the next lane change is looked for
        self.merge_span: tuple[int, int] | None = None  # route indices over which we move into the target lane after waiting
        self._offsets: dict[tuple[int, int], np.ndarray] = {}
        self.gap_seen = 0                     # steps the target lane's gap beside us has been free while we wait
        self.last_accel = 0.0                 # [m/s^2] planned last step
        self._reach_cache: tuple[float, np.ndarray] = (-1.0, np.zeros((0, 10)))

    # -- per step ------------------------------------------------------------------------
    def run_step(self, obs: dict) -> Control:
        pos = np.asarray(obs["position"], dtype=float)
        heading, speed = float(obs["heading"][0]), float(obs["speed"][0])
        accel = self.decide(obs)
        steer = pure_pursuit_steer(to_local(self.lookahead_point(speed), pos, heading), self.vehicle)
        return control_from(accel, steer, speed, self.vehicle)

    def decide(self, obs: dict) -> float:
        """One step of the plan: where we are on the route, which path we keep to (the route, or our
        lane beside it while we wait for a gap to change lanes) and the acceleration [m/s^2] we want."""
        self.time += 0.1
        pos, speed = np.asarray(obs["position"], dtype=float), float(obs["speed"][0])
        self.localize(pos)
        cap = self.plan_lane_change(obs, pos, speed)
        acc = self.plan_accel(obs, speed)
        self.last_accel = acc if cap is None else min(acc, cap)
        return self.last_accel

    def localize(self, pos: np.ndarray) -> None:
        lo, hi = max(self.progress - 2, 0), min(self.progress + 30, len(self.route.points))
        k = lo + int(np.argmin(np.linalg.norm(self.route.points[lo:hi] - pos, axis=1)))
        self.progress = max(self.progress, k)

    def lookahead_point(self, speed: float) -> np.ndarray:
        """The pure-pursuit target on our path."""
        c = self.ctl
        dist = min(c.lookahead_base + c.lookahead_gain * speed, c.lookahead_max)
        k = min(self.progress + int(round(dist)), len(self.path.points) - 1)
        self.predicted = self.path.points[self.progress:k + 1:max(1, int(dist) // 4)]
        return self.path.points[k]

    # -- lane changes --------------------------------------------------------------------
    def plan_lane_change(self, obs: dict, pos: np.ndarray, speed: float) -> float | None:
        """Merge into the next lane change of the route (`lane_change.merge`): choose the path (the
        route, or our lane beside it) and return the acceleration cap [m/s^2] that lets the car in the
        target lane pass, if any."""
        change = self.change
        merged = self.merge_span is None or self.progress >= self.merge_span[1]
        if change is not None and not self.holding and self.progress >= change.index and merged:
            self.next_change_from, change = change.index + 1, None     # done: we are on the route again
            self.merge_span, self.gap_seen = None, 0
        if change is None:   # the next change after the last one done (a late merge may have passed it)
            end = self.progress + int(max(25.0, MERGE_HORIZON * speed))
            change = find_lane_change(self.route, self.town, self.next_change_from, end - self.next_change_from)
            if change is None:
                self.next_change_from = max(self.next_change_from, end)   # none up to there
        was_holding = self.holding and change is self.change
        self.change, self.holding, self.merge_stop, self.path = change, False, None, self.route
        if change is None:
            return None
        stay, into = self.offsets(change, change.from_lane), self.offsets(change, change.target)
        priv = obs["privileged"]
        rows = self.vehicles_in_reach(priv)
        cars = cars_in_lane(self.route, into, self.progress - MERGE_LOOK_BACK, change.last + 1, rows[:, V.X:V.Y + 1],
                            rows[:, V.HEADING], rows[:, V.SPEED], rows[:, V.LENGTH])
        soon = max(speed + min(self.last_accel, 0.0) * NPC_REACTION, 0.0)   # if we keep braking as now
        plan = merge(change, cars, self.progress, speed, self.speed_limit(speed), self.vehicle.length, soon)
        if self.merge_span is not None or sideways_towards(self.route, stay, into, self.progress, pos) > COMMITTED:
            if self.merge_span is not None:   # begun: finished, turning back midway is worse
                self.path = shifted_route(self.route, merge_offsets(self.route, change, stay, into, *self.merge_span))
            return None
        if plan.go and not was_holding and self.progress < change.index - LANE_CHANGE_LENGTH / 2:
            return None   # a free gap before the route's own blend begins: follow the route into it
        self.gap_seen = self.gap_seen + 1 if plan.go else 0
        if self.gap_seen >= GAP_CONFIRM_STEPS:  # the gap beside us has stayed free: from our lane into it
            self.merge_span = (self.progress, self.progress + int(max(MERGE_LENGTH, MERGE_TIME * speed)))
            self.path = shifted_route(self.route, merge_offsets(self.route, change, stay, into, *self.merge_span))
            return None
        self.holding, self.merge_stop = True, plan.stop_at
        self.path = shifted_route(self.route, stay)
        return None if plan.target_speed is None else merge_accel(plan.target_speed, speed)

    def offsets(self, change: LaneChange, lane: int) -> np.ndarray:
        key = (change.index, lane)
        if key not in self._offsets:
            self._offsets[key] = lane_offsets(self.route, self.town, change, lane)
        return self._offsets[key]

    # -- speed ---------------------------------------------------------------------------
    def speed_limit(self, speed: float) -> float:
        p = self.params
        end = min(self.progress + p.horizon, len(self.limits))
        lim = self.limits[self.progress:end] * p.speed_factor
        d = np.arange(len(lim), dtype=float)
        return float(np.min(np.sqrt(lim ** 2 + 2 * p.comfort_dec * d)))

    def plan_accel(self, obs: dict, speed: float) -> float:
        v0 = self.speed_limit(speed)
        acc = float(idm_accel(speed, v0, np.inf, 0.0, self.idm))
        for ob in self.obstacles(obs, speed):
            gap = ob.distance if ob.reason == "vehicle" else ob.distance + self.idm.distance_wanted
            a = float(idm_accel(speed, v0, max(gap, 0.05), speed - ob.speed, self.idm))
            if ob.distance < 0.5 and ob.reason != "vehicle":
                a = -self.idm.max_brake
            acc = min(acc, a)
        return acc

    def obstacles(self, obs: dict, speed: float) -> list[Obstacle]:
        p, veh = self.params, self.vehicle
        out: list[Obstacle] = []
        priv = obs["privileged"]
        nw = int(priv["walker_count"][0])
        veh_rows, walker_rows = self.vehicles_in_reach(priv), priv["walkers"][:nw].astype(float)
        xy, heading, v, length, width = (veh_rows[:, V.X:V.Y + 1], veh_rows[:, V.HEADING], veh_rows[:, V.SPEED],
                                         veh_rows[:, V.LENGTH], veh_rows[:, V.WIDTH])
        for k, v_along, i in actors_in_corridor(self.path, self.progress, xy, heading, v, width / 2,
                                                veh.width / 2, p.horizon):
            rel = heading[i] - self.path.headings[min(self.progress + int(k), len(self.path.headings) - 1)]
            extent = abs(np.cos(rel)) * length[i] / 2 + abs(np.sin(rel)) * width[i] / 2  # along our route
            gap = k - extent - veh.length / 2
            if gap < self.idm.distance_wanted and v_along > speed + 1.0:
                continue  # just ahead or beside us and pulling away (it passes, or we merge behind it)
            out.append(Obstacle(gap, max(v_along, 0.0), "vehicle"))
        for k, _, i in actors_in_corridor(self.path, self.progress, walker_rows[:, W.X:W.Y + 1],
                                          walker_rows[:, W.HEADING], walker_rows[:, W.SPEED],
                                          np.full(len(walker_rows), 0.3), veh.width / 2, 40, WALKER_TIMES):
            out.append(Obstacle(k - veh.length / 2 - p.walker_gap, 0.0, "walker"))
        changing = self.lane_change_ahead()
        if swept_conflict(self.path, self.progress, speed, veh.length, veh.width, xy, heading, v, length, width,
                          np.asarray(obs["position"], float), float(obs["heading"][0]),
                          times=(0.5, 1.0, 1.5, 2.0) if changing else (0.5, 1.0), margin=1.0 if changing else 0.4):
            out.append(Obstacle(0.0, 0.0, "vehicle"))  # something is about to be where we will be
        out += self.gate_obstacles(obs, speed, veh_rows, out)
        if self.merge_stop is not None:
            out.append(Obstacle(max(self.merge_stop, 0.0), 0.0, "lane change gap"))  # end of the road: wait there
        out += [Obstacle(c.distance, 0.0, "crossing traffic")
                for c in self.crossing.conflicts(self.progress, speed, veh.length, veh_rows, priv["lights"])]
        out.append(Obstacle(len(self.route.points) - 1 - self.progress + 1.5, 0.0, "route end"))  # pass the last point
        return out

    def vehicles_in_reach(self, priv: dict) -> np.ndarray:
        """The privileged vehicle rows on our level (flyovers: what passes under or over us is not in our
        way), worked out once a step for the merge and the obstacles."""
        if self._reach_cache[0] != self.time:
            rows = priv["vehicles"][:int(priv["vehicle_count"][0])].astype(float)
            self._reach_cache = (self.time, rows[self.on_our_level(rows)])
        return self._reach_cache[1]

    def on_our_level(self, vehicles: np.ndarray) -> np.ndarray:
        """(N,) bool: the vehicle can be in our way. One on another deck level is, too, while it is
        near an end of its flyover lane, where that lane leaves (or rejoins) the ground beside ours
        (route 34 seed 1: a car turning onto a flyover connector, slowing on its first metres)."""
        level = self.levels[self.progress]
        keep = vehicles[:, V.LEVEL] == level
        for i in np.flatnonzero(~keep):
            for uid, s, _, _ in self.town.table.project(vehicles[i, V.X:V.Y + 1], vehicles[i, V.HEADING], radius=2.5,
                                                        max_angle=np.radians(30)):
                lane = self.town.lanes[uid]
                if lane.level == vehicles[i, V.LEVEL] and min(s, lane.length - s) < AT_GRADE:
                    keep[i] = True
                    break
        return keep

    def lane_change_ahead(self, horizon: int = 25) -> bool:
        """We are about to follow the route into a neighbour lane within `horizon` metres."""
        return self.change is not None and not self.holding and self.change.index - self.progress < horizon

    def gate_obstacles(self, obs: dict, speed: float, vehicles: np.ndarray, ahead: list[Obstacle]) -> list[Obstacle]:
        p, town = self.params, self.town
        out = []
        lights = obs["privileged"]["lights"]
        for dist, gid in self.route.gates:
            d = dist - self.progress
            if d < -1.0 or d > p.horizon or gid in self.committed:
                continue
            gate = town.gates[gid]
            stop_at = d - p.stop_margin
            box = 2 * town.junctions[gate.junction].stop_distance + 8.0
            if any(o.reason == "vehicle" and o.speed < 1.0 and d < o.distance < d + box for o in ahead):
                out.append(Obstacle(stop_at, 0.0, "blocked junction"))  # don't block the box
                continue
            if gate.kind == "signal":  # re-decided every step until the line is behind us
                state = int(lights[gate.light])
                can_stop = d - 0.5 > speed ** 2 / (2 * p.yellow_dec)  # before the line itself
                if d > 0.0 and (state == LightCode.RED or (state == LightCode.YELLOW and can_stop)):
                    out.append(Obstacle(max(stop_at, 0.0), 0.0, "red light"))  # past the stop point: stop now
            elif gate.kind == "stop":
                if gid not in self.stopped:
                    if speed < 0.05 and stop_at < 2.5:
                        self.stopped[gid] = self.time
                    out.append(Obstacle(stop_at, 0.0, "stop sign"))
                elif self.time - self.stopped[gid] < p.stop_sign_wait or self.junction_busy(gate.junction, vehicles):
                    out.append(Obstacle(stop_at, 0.0, "stop sign"))
                else:
                    self.committed.add(gid)
            elif gate.kind == "yield":
                k = self.route_index.get(gate.lane)
                nxt = self.route.lanes[k + 1] if k is not None and k + 1 < len(self.route.lanes) else None
                if nxt is not None and yield_conflict(town, nxt, vehicles):
                    out.append(Obstacle(stop_at, 0.0, "yield"))
                elif d < 1.0:
                    self.committed.add(gid)
        return out

    def junction_busy(self, junction: str, vehicles: np.ndarray) -> bool:
        j = self.town.junctions[junction]
        xy = vehicles[:, V.X:V.Y + 1]
        return bool(len(xy)) and bool((np.linalg.norm(xy - j.center, axis=1) < j.radius + 1.0).any())
