"""NPC traffic: IDM car-following and MOBIL lane changes on lane coordinates.

highway-env's IDMVehicle scans every vehicle for neighbours and every lane for
its position each tick; here NPCs live in lane coordinates (lane uid, arc length
s, lateral offset r) and find leaders in a per-lane occupancy table, so a step
costs O(N). The IDM/MOBIL constants are highway-env's defaults, read, never changed.
NPCs are spawned and retired in a radius around the ego, so cost stays bounded.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, NamedTuple

import numpy as np
from highway_env.vehicle.behavior import IDMVehicle
from highway_env.vehicle.controller import ControlledVehicle

from drivebench.world.right_of_way import YieldRule
from drivebench.world.town_model import Town
from drivebench.world.signals import RED, YELLOW


@dataclass(frozen=True)
class DriverParams:
    """IDM + MOBIL parameters; defaults from highway-env's IDMVehicle class."""
    comfort_acc: float = float(IDMVehicle.COMFORT_ACC_MAX)      # [m/s^2]
    comfort_dec: float = float(-IDMVehicle.COMFORT_ACC_MIN)     # [m/s^2]
    # highway-env measures gaps centre to centre (its DISTANCE_WANTED includes a car length);
    # here gaps are bumper to bumper, so the jam distance s0 is DISTANCE_WANTED - LENGTH
    distance_wanted: float = float(IDMVehicle.DISTANCE_WANTED - ControlledVehicle.LENGTH)  # [m] s0
    time_wanted: float = float(IDMVehicle.TIME_WANTED)          # [s] headway T
    delta: float = float(IDMVehicle.DELTA)
    politeness: float = float(IDMVehicle.POLITENESS)
    lane_change_gain: float = float(IDMVehicle.LANE_CHANGE_MIN_ACC_GAIN)  # [m/s^2]
    lane_change_max_brake: float = float(IDMVehicle.LANE_CHANGE_MAX_BRAKING_IMPOSED)  # [m/s^2]
    max_brake: float = 8.0           # [m/s^2] emergency limit
    lateral_speed: float = 1.0       # [m/s] during a lane change (at most a quarter of the forward speed)
    look_ahead: float = 60.0         # [m] leader search range
    yield_rule: YieldRule = YieldRule()  # when to wait at yield gates (shared with the expert)
    lane_change_period: float = 1.0  # [s] between MOBIL decisions of one NPC
    reaction_time: float = 0.0       # [s] between an NPC's acceleration decisions (0: every tick)
    ego_clearance: float = 25.0      # [m] no NPC lane change this close to the ego
    shield_ego: bool = True          # the hard no-overlap clamp protects the ego too (False: not while it brakes hard)


CROSSING_OVERLAP = 0.8  # [m] an NPC further than this from its new lane's centre is on the old lane too
EGO_STOPPED = 0.5       # [m/s] a scenario's adversary brakes for an ego slower than this in its path


class EgoMark(NamedTuple):
    """Where the ego's footprint lies across one lane (any angle): NPCs on that lane brake for it."""
    lane: int
    centre: float   # [m] arc length of the ego's centre, projected on the lane
    rear: float     # [m] arc length of the footprint's near edge (for a car coming along the lane)
    speed: float    # [m/s] the ego's speed along the lane (>= 0)


@dataclass(frozen=True)
class TrafficConfig:
    spawn_radius: float = 90.0      # [m] NPCs are kept within this radius of the ego
    retire_radius: float = 115.0    # [m]
    min_spawn_distance: float = 40.0  # [m] new NPCs after the first tick appear beyond this
    spacing: float = 30.0           # [m] of lane per NPC (dense: Longest6 fills every spawn point)
    max_vehicles: int = 60


# (name, length, width, height, probability): a few sizes, as CARLA's blueprint mix
VEHICLE_TYPES = (("car", 4.5, 1.9, 1.5, 0.55), ("suv", 4.9, 2.0, 1.8, 0.25),
                 ("van", 5.6, 2.1, 2.3, 0.12), ("truck", 8.0, 2.5, 3.2, 0.08))


@dataclass
class NPC:
    id: int
    kind: str
    length: float
    width: float
    height: float
    lane: int
    s: float
    speed: float
    speed_factor: float        # fraction of the lane's limit this driver aims for
    plan: list[int] = field(default_factory=list)  # the next lanes, at least two
    r: float = 0.0             # lateral offset (left +), decays to 0 after a lane change
    stopped_gate: int | None = None  # the stop-sign gate it has stopped at
    accel: float = 0.0
    next_decision: float = 0.0  # [s] time of its next MOBIL decision
    scripted: bool = False     # a scenario's adversary: runs its gates, keeps `target_speed`, no lane changes
    target_speed: float | None = None  # [m/s] replaces the lane-limit desired speed while set
    next_reaction: float = 0.0  # [s] time of its next acceleration decision (finite reaction)


def lateral_rate(speed: float, p: DriverParams) -> float:
    """[m/s] sideways during a lane change: `lateral_speed`, less at walking pace (a car does not crab)."""
    return min(p.lateral_speed, 0.25 * speed)


def idm_accel(v, v0, gap, dv, p: DriverParams) -> np.ndarray:
    """IDM acceleration [m/s^2]. gap: bumper-to-bumper [m] (inf = free road); dv = v - v_leader."""
    v, v0, gap, dv = (np.asarray(x, dtype=float) for x in (v, v0, gap, dv))
    a, b = p.comfort_acc, p.comfort_dec
    free = 1.0 - np.power(np.clip(v / np.maximum(v0, 0.1), 0, None), p.delta)
    s_star = p.distance_wanted + np.maximum(0.0, v * p.time_wanted + v * dv / (2 * np.sqrt(a * b)))
    inter = np.where(np.isfinite(gap), (s_star / np.maximum(gap, 0.1)) ** 2, 0.0)
    return np.clip(a * (free - inter), -p.max_brake, a)


class Occupancy:
    """Who is on which lane this tick: lane uid -> [(s, half length, speed, actor id)]."""

    def __init__(self, lane_length: np.ndarray) -> None:
        self.length = lane_length
        self.by_lane: dict[int, list[tuple[float, float, float, int]]] = {}

    def add(self, lane: int, s: float, half_length: float, speed: float, actor: int) -> None:
        self.by_lane.setdefault(lane, []).append((s, half_length, speed, actor))

    def on(self, lane: int) -> list[tuple[float, float, float, int]]:
        return self.by_lane.get(lane, [])

    def leader(self, path: list[int], s: float, actor: int, look_ahead: float, ignore: int | None = None
               ) -> tuple[float, float, int | None]:
        """Nearest actor ahead along a lane path from s, other than `ignore`: (distance to its rear, speed, id)."""
        base = -s
        for k, lane in enumerate(path):
            best = None
            for (so, hl, v, aid) in self.by_lane.get(lane, ()):
                if aid == actor or aid == ignore or (k == 0 and so <= s):
                    continue
                d = base + so - hl
                if best is None or d < best[0]:
                    best = (d, v, aid)
            if best is not None:
                return best
            base += self.length[lane]
            if base > look_ahead:
                break
        return np.inf, 0.0, None

    def follower(self, lane: int, s: float, actor: int) -> tuple[float, float, int | None]:
        """Nearest actor behind s on one lane: (distance to its front, speed, id)."""
        best = (np.inf, 0.0, None)
        for (so, hl, v, aid) in self.by_lane.get(lane, ()):
            if aid != actor and so <= s and s - so - hl < best[0]:
                best = (s - so - hl, v, aid)
        return best


@dataclass(frozen=True)
class TrafficContext:
    """What NPCs read from the rest of the world in one tick."""
    time: float
    light_state: Callable[[int], str]
    walkers_xy: np.ndarray          # (M, 2) walkers on the road (crossing)
    junction_busy: Callable[[str, int], bool]  # any other actor inside junction (name, asking actor)
    junction_conflict: Callable[[str, tuple, int], bool]  # an actor from another approach inside
    ego_xy: np.ndarray | None = None   # NPCs make no lane change close to the ego
    ego_marks: tuple[EgoMark, ...] = ()  # lanes the ego stands or drives across (NPCs brake for it)
    ego_speed: float = 0.0             # [m/s]
    ego_id: int | None = None          # the ego's id in the occupancy (adversaries do not follow it)
    ego_braking_hard: bool = False     # the ego braked harder than HARD_BRAKE within the last HARD_BRAKE_MEMORY s


class Traffic:
    """All NPC vehicles of one world."""

    def __init__(self, town: Town, rng: np.random.Generator, config: TrafficConfig,
                 driver: DriverParams = DriverParams(), first_id: int = 1000) -> None:
        self.town, self.rng, self.config, self.driver = town, rng, config, driver
        self.npcs: list[NPC] = []
        self.next_id = first_id
        self.lane_length = town.table.length
        self.limits = np.array([lane.speed_limit for lane in town.lanes])
        self.spawnable = np.array([lane.kind == "road" for lane in town.lanes])
        self._version = 0                 # bumped whenever NPCs move or the population changes
        self._pose_cache: tuple | None = None

    # -- population ------------------------------------------------------------------
    def new_npc(self, lane: int, s: float, speed: float) -> NPC:
        probs = np.array([t[4] for t in VEHICLE_TYPES])
        if self.town.lanes[lane].speed_limit < 20.0:  # trucks keep to highways: they off-track in town
            probs = np.where([t[0] == "truck" for t in VEHICLE_TYPES], 0.0, probs)
            probs = probs / probs.sum()
        kind, length, width, height, _ = VEHICLE_TYPES[int(self.rng.choice(len(VEHICLE_TYPES), p=probs))]
        npc = NPC(self.next_id, kind, length, width, height, lane, s, speed,
                  float(self.rng.uniform(0.8, 1.0)))
        npc.next_decision = float(self.rng.uniform(0, self.driver.lane_change_period))
        if self.driver.reaction_time > 0:
            npc.next_reaction = float(self.rng.uniform(0, self.driver.reaction_time))
        self.next_id += 1
        self.extend_plan(npc)
        return npc

    def extend_plan(self, npc: NPC) -> None:
        while len(npc.plan) < 2:
            last = npc.plan[-1] if npc.plan else npc.lane
            succ = self.town.lanes[last].successors
            npc.plan.append(succ[0] if len(succ) == 1 else succ[int(self.rng.integers(len(succ)))])

    def populate(self, ego_xy: np.ndarray, occupancy_xy: list[np.ndarray], initial: bool) -> None:
        """Retire far NPCs; spawn new ones on free road lanes until the density target is met."""
        cfg = self.config
        if self.npcs:
            xy, _ = self.poses()
            far = np.linalg.norm(xy - ego_xy, axis=1) > cfg.retire_radius
            self.npcs = [n for n, f in zip(self.npcs, far) if not f]
            self._version += 1
        t = self.town.table
        idx = t.samples_near(ego_xy, cfg.spawn_radius)
        if len(idx) == 0:
            return
        d = np.linalg.norm(t.xy[idx] - ego_xy, axis=1)
        lo = 12.0 if initial else cfg.min_spawn_distance
        ok = (d <= cfg.spawn_radius) & self.spawnable[t.owner[idx]]
        target = min(cfg.max_vehicles, int(ok.sum() * 1.0 / cfg.spacing))  # ~1 m per sample
        cand = idx[ok & (d >= lo)]
        missing = target - len(self.npcs)
        if missing <= 0 or len(cand) == 0:
            return
        taken = np.concatenate([np.asarray(p).reshape(-1, 2) for p in occupancy_xy] +
                               [self.poses()[0] if self.npcs else np.zeros((0, 2))])
        order = self.rng.permutation(len(cand))[: 6 * missing]
        for i in cand[order]:
            if missing <= 0:
                break
            p = t.xy[i]
            if len(taken) and np.min(np.linalg.norm(taken - p, axis=1)) < 14.0:
                continue
            lane = int(t.owner[i])
            s = float(t.s[i])
            if s < 5.0 or s > self.lane_length[lane] - 8.0:
                continue
            npc = self.new_npc(lane, s, 0.6 * self.limits[lane])
            self.npcs.append(npc)
            self._version += 1
            taken = np.vstack([taken, p])
            missing -= 1

    # -- kinematics -------------------------------------------------------------------
    def poses(self) -> tuple[np.ndarray, np.ndarray]:
        """World positions and headings of all NPCs, computed once per state (several readers a tick)."""
        if not self.npcs:
            return np.zeros((0, 2)), np.zeros(0)
        key = (self._version, len(self.npcs))
        if self._pose_cache is None or self._pose_cache[0] != key:
            r = np.array([n.r for n in self.npcs])
            xy, heading = self.town.table.pose(np.array([n.lane for n in self.npcs]), np.array([n.s for n in self.npcs]), r)
            if r.any():  # a car changing lanes points where it goes: r glides to 0 at `lateral_speed`
                speed = np.array([n.speed for n in self.npcs])
                rate = np.array([lateral_rate(v, self.driver) for v in speed])
                heading = heading - np.sign(r) * np.arctan2(rate, np.maximum(speed, 0.1))
            self._pose_cache = (key, (xy, heading))
        return self._pose_cache[1]

    def leaving(self, npc: NPC) -> int | None:
        """The lane an NPC changing lanes is still partly on (it occupies both), or None."""
        if abs(npc.r) <= CROSSING_OVERLAP:
            return None
        lane = self.town.lanes[npc.lane]
        return lane.left if npc.r > 0 else lane.right

    def fill_occupancy(self, occ: Occupancy) -> None:
        for n in self.npcs:
            occ.add(n.lane, n.s, n.length / 2, n.speed, n.id)
            side = self.leaving(n)
            if side is not None:
                occ.add(side, n.s, n.length / 2, n.speed, n.id)

    def leader(self, occ: Occupancy, path: list[int], npc: NPC, ctx: TrafficContext) -> tuple[float, float, int | None]:
        """The NPC's leader along `path`: (distance to its rear, speed, id). An adversary does not
        follow the ego; nor does an NPC already overlapping it (a touch: stopped once by the impact, it
        drives on, as CARLA's traffic does once the cars are pushed apart; held, it deadlocked with an
        ego waiting for it to move)."""
        p = self.driver
        found = occ.leader(path, npc.s, npc.id, p.look_ahead, ctx.ego_id if npc.scripted else None)
        if ctx.ego_id is not None and found[2] == ctx.ego_id and found[0] < npc.length / 2:
            found = occ.leader(path, npc.s, npc.id, p.look_ahead, ctx.ego_id)
        return found

    def ego_ahead(self, path: list[int], s: float, marks: dict[int, EgoMark]) -> tuple[float, float]:
        """(distance to the ego's near edge, its speed along the path) where the ego lies across the
        NPC's path ahead, or (inf, 0): the occupancy holds the ego only on lanes near its own heading."""
        base = -s
        for k, lane in enumerate(path[:3]):
            m = marks.get(lane)
            if m is not None and (k > 0 or m.centre > s):
                return base + m.rear, m.speed
            base += self.lane_length[lane]
            if base > self.driver.look_ahead:
                break
        return np.inf, 0.0

    def gate_gap(self, npc: NPC, ctx: TrafficContext, occ: Occupancy) -> float:
        """Distance to the stop line the NPC must stop at (inf when it may go)."""
        if npc.scripted:
            return np.inf  # a scenario's adversary does not give way (red light, stop sign, busy box)
        town, lanes = self.town, self.town.lanes
        path = [npc.lane] + npc.plan
        dist = -npc.s
        for k, uid in enumerate(path[:2]):
            dist += self.lane_length[uid]
            lane = lanes[uid]
            if lane.kind == "road" and self.exit_blocked(path[k + 1:], npc, occ):
                return dist  # don't block the box: wait until the exit has room
            if lane.gate is None:
                if dist > self.driver.look_ahead:
                    return np.inf
                continue
            gate = town.gates[lane.gate]
            if gate.kind == "signal":
                state = ctx.light_state(gate.light)
                if state == RED or (state == YELLOW and dist > npc.speed ** 2 / (2 * self.driver.comfort_dec) + 2):
                    return dist
                if k == 0 and ctx.junction_conflict(gate.junction, lane.road, npc.id):
                    return dist  # stragglers of the last phase still inside: let them clear
            elif gate.kind == "stop":
                if npc.stopped_gate != gate.id:
                    if k == 0 and dist - npc.length / 2 < 3.0 and npc.speed < 0.1:  # a full stop, front at the line
                        npc.stopped_gate = gate.id
                    else:
                        return dist
                if ctx.junction_busy(gate.junction, npc.id):
                    return dist
            elif gate.kind == "yield":
                nxt = path[k + 1]
                if self.must_yield(nxt, occ, npc.id):
                    return dist
            return np.inf
        return np.inf

    def exit_blocked(self, ahead: list[int], npc: NPC, occ: Occupancy) -> bool:
        """The road lane after the next junction has a slow actor too close to its start."""
        lanes = self.town.lanes
        for uid in ahead[:3]:
            if lanes[uid].kind == "road":
                return any(so - hl < npc.length + 2.0 and v < 2.0 and aid != npc.id
                           for (so, hl, v, aid) in occ.on(uid))
        return False

    def must_yield(self, connector: int, occ: Occupancy, actor: int) -> bool:
        """Whether the lane merged into is occupied near its start or priority traffic is too close."""
        lanes = self.town.lanes
        if not lanes[connector].yield_to:
            return False
        out = lanes[connector].successors[0]
        rears = [so - hl for (so, hl, v, aid) in occ.on(out) if aid != actor]
        distances, speeds = [], []
        for pri in lanes[connector].yield_to:
            chain = [(pri, 0.0)] + [(p, self.lane_length[pri]) for p in lanes[pri].predecessors]
            for lane, extra in chain:
                for (so, hl, v, aid) in occ.on(lane):
                    if aid != actor:
                        distances.append(self.lane_length[lane] - so + extra)
                        speeds.append(v)
        return self.driver.yield_rule.must_yield(rears, distances, speeds)

    def walker_gap(self, xy: np.ndarray, heading: np.ndarray, widths: np.ndarray, walkers: np.ndarray) -> np.ndarray:
        """Distance to the nearest crossing walker in each NPC's corridor (inf if none)."""
        if len(walkers) == 0 or len(xy) == 0:
            return np.full(len(xy), np.inf)
        d = walkers[None, :, :] - xy[:, None, :]
        c, s = np.cos(heading)[:, None], np.sin(heading)[:, None]
        along = d[..., 0] * c + d[..., 1] * s
        lat = -d[..., 0] * s + d[..., 1] * c
        inside = (along > 0) & (along < 30.0) & (np.abs(lat) < widths[:, None] / 2 + 1.2)
        return np.where(inside, along, np.inf).min(1)

    def step(self, dt: float, ctx: TrafficContext, occ: Occupancy) -> None:
        """One physics tick for every NPC."""
        if not self.npcs:
            return
        p = self.driver
        xy, heading = self.poses()
        n = len(self.npcs)
        gap = np.empty(n); dv = np.empty(n); v0 = np.empty(n); room = np.empty(n); lead_speed = np.empty(n)
        leader_id: list[int | None] = [None] * n
        v = np.array([x.speed for x in self.npcs])
        half = np.array([x.length / 2 for x in self.npcs])
        wgap = self.walker_gap(xy, heading, np.array([x.width for x in self.npcs]), ctx.walkers_xy)
        marks = {m.lane: m for m in ctx.ego_marks}
        for i, npc in enumerate(self.npcs):
            path = [npc.lane] + npc.plan
            lead_d, lead_v, leader_id[i] = self.leader(occ, path, npc, ctx)
            side = self.leaving(npc)
            if side is not None:  # half still in the lane it leaves: what stands there is in its way too
                old = self.leader(occ, [side], npc, ctx)
                if old[0] < lead_d:
                    lead_d, lead_v, leader_id[i] = old
            g = lead_d - half[i]
            room[i], lead_speed[i] = g, lead_v
            dvi = npc.speed - lead_v
            # stop points (lines, walkers): the IDM jam distance is added back so that the
            # front bumper comes to rest 1 m (lines) or 2 m (walkers) before them
            stop = self.gate_gap(npc, ctx, occ) - half[i] - 1.0 + p.distance_wanted
            if stop < g:
                g, dvi = stop, npc.speed
            w = wgap[i] - half[i] - 2.0 + p.distance_wanted
            if w < g:
                g, dvi = w, npc.speed
            gap[i], dv[i] = g, dvi
            # slow down before a slower (curved) lane ahead: v^2 = v_next^2 + 2 b d
            rem = self.lane_length[npc.lane] - npc.s
            vn = self.limits[npc.plan[0]] * npc.speed_factor
            v0[i] = min(self.limits[npc.lane] * npc.speed_factor, np.sqrt(vn ** 2 + 2 * p.comfort_dec * max(rem, 0)))
            if npc.target_speed is not None:
                v0[i] = npc.target_speed
            if marks and (not npc.scripted or ctx.ego_speed < EGO_STOPPED):
                d, ve = self.ego_ahead(path, npc.s, marks)
                ahead = d - half[i]  # < 0: the ego is already beside its nose (a touch): it drives on, as before
                if 0.0 <= ahead < gap[i]:  # the ego across its path: a leader (an adversary: only if stopped)
                    gap[i], dv[i] = ahead, npc.speed - ve
                if 0.0 <= ahead < room[i]:
                    room[i], lead_speed[i], leader_id[i] = ahead, ve, ctx.ego_id
        acc = idm_accel(v, v0, gap, dv, p)
        for i, npc in enumerate(self.npcs):
            if npc.scripted or ctx.time >= npc.next_reaction:  # finite reaction: decide, then hold
                npc.accel = float(acc[i])
                npc.next_reaction = ctx.time + p.reaction_time
            npc.speed = max(0.0, npc.speed + npc.accel * dt)
            advance = npc.speed * dt
            shielded = p.shield_ego or leader_id[i] != ctx.ego_id or not ctx.ego_braking_hard
            if shielded and advance > room[i] - 0.3:  # never drive into the leader's rear (hard safety clamp)
                advance = max(room[i] - 0.3, 0.0)
                npc.speed = min(npc.speed, lead_speed[i])
            npc.s += advance
            if npc.r:
                step = lateral_rate(npc.speed, p) * dt
                npc.r = 0.0 if abs(npc.r) <= step else npc.r - np.sign(npc.r) * step
            while npc.s > self.lane_length[npc.lane]:
                npc.s -= self.lane_length[npc.lane]
                left_junction = self.town.lanes[npc.lane].kind == "connector"
                npc.lane = npc.plan.pop(0)
                npc.stopped_gate = None if self.town.lanes[npc.lane].kind == "road" else npc.stopped_gate
                if npc.scripted and left_junction and self.town.lanes[npc.lane].kind == "road":
                    npc.scripted, npc.target_speed = False, None  # past its junction: drives on like the others
                self.extend_plan(npc)
        near_ego = (np.linalg.norm(xy - ctx.ego_xy, axis=1) < p.ego_clearance if ctx.ego_xy is not None
                    else np.zeros(n, dtype=bool))
        self.change_lanes(ctx.time, occ, near_ego)
        self._version += 1  # everyone moved

    def add_scripted(self, lane: int, s: float, speed: float, plan: list[int]) -> NPC:
        """A scenario's adversary on `lane` at `s`, driving `plan` (then on at random); it joins the traffic."""
        kind, length, width, height, _ = VEHICLE_TYPES[0]
        npc = NPC(self.next_id, kind, length, width, height, lane, s, speed, 1.0, list(plan),
                  next_decision=np.inf, scripted=True, target_speed=speed)
        self.next_id += 1
        self.extend_plan(npc)
        self.npcs.append(npc)
        self._version += 1
        return npc

    def clear(self, lanes: set[int], keep: int | None = None) -> None:
        """Retire every NPC on these lanes (a scenario makes room for its adversary)."""
        self.npcs = [n for n in self.npcs if n.lane not in lanes or n.id == keep]
        self._version += 1

    def change_lanes(self, t: float, occ: Occupancy, near_ego: np.ndarray) -> None:
        """MOBIL: move to a neighbour lane when it pays and the new follower can take it."""
        p, lanes = self.driver, self.town.lanes
        for npc, close in zip(self.npcs, near_ego):
            if t < npc.next_decision or npc.r or close or npc.scripted:
                continue
            npc.next_decision = t + p.lane_change_period
            lane = lanes[npc.lane]
            if lane.kind != "road" or self.lane_length[npc.lane] - npc.s < 40.0 or npc.s < 5.0:
                continue
            path = [npc.lane] + npc.plan
            d, lv, _ = occ.leader(path, npc.s, npc.id, p.look_ahead)
            v0 = self.limits[npc.lane] * npc.speed_factor
            a_old = float(idm_accel(npc.speed, v0, d - npc.length / 2, npc.speed - lv, p))
            for side, offset in ((lane.left, -lane.width), (lane.right, lane.width)):
                if side is None:
                    continue
                fd, fv, fid = occ.follower(side, npc.s, npc.id)
                fd -= npc.length / 2
                a_fol_new = float(idm_accel(fv, self.limits[side], fd, fv - npc.speed, p)) if fid is not None else 0.0
                if fd < 3.0 or a_fol_new < -p.lane_change_max_brake:
                    continue
                nd, nv, _ = occ.leader([side] + [lanes[side].successors[0]], npc.s, npc.id, p.look_ahead)
                if nd - npc.length / 2 < 5.0:
                    continue
                a_new = float(idm_accel(npc.speed, self.limits[side] * npc.speed_factor, nd - npc.length / 2,
                                        npc.speed - nv, p))
                if a_new - a_old + p.politeness * min(a_fol_new, 0.0) > p.lane_change_gain:
                    npc.lane, npc.r = side, offset  # starts where it was, glides over
                    npc.plan = []
                    self.extend_plan(npc)
                    break
