"""The world: one town, its signals, NPC traffic, walkers and the ego, stepped at 20 Hz.

It knows nothing of routes, sensors or scores: each agent step it returns the
raw events (ego pose, contacts, stop-line crossings, lane status, distance) that
the scoring criteria consume.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from drivebench.world.actor_tables import VEHICLE_COLUMNS, WALKER_COLUMNS
from drivebench.world.ego import EGO_MODELS, Control, EgoState, VehicleParams, step_ego
from drivebench.world.contact_models import CONTACT_MODELS, DEFAULT_CONTACT_MODEL, NOT_SOLID
from drivebench.world.geometry import box_corners, boxes_overlap, overlap_depths, penetrations, to_local
from drivebench.world.scenario_director import ScenarioConfig, ScenarioDirector, ScenarioEvent
from drivebench.world.signals import RED, SignalTiming, light_state
from drivebench.world.town_model import Town
from drivebench.world.traffic import EgoMark, Occupancy, Traffic, TrafficConfig, TrafficContext
from drivebench.world.traffic_modes import traffic_mode
from drivebench.world.walkers import HIDDEN, WAITING, WALKER_SIZE, WalkerConfig, Walkers

EGO_ID = 1
HARD_BRAKE = 4.0          # [m/s^2] an ego decelerating harder than this is braking hard ...
HARD_BRAKE_MEMORY = 1.5   # [s] ... for this long after: CARLA-like NPCs may then rear-end it
NPC_HALF_WIDTH = 1.2      # [m] a lane's centre line this close to the ego's footprint: a car on it would touch
CONTACT_RADIUS = 8.0      # [m] centres further apart cannot touch (half diagonals: truck 4.2, ego 2.7, props less)


SLIDE_ITERATIONS = 3      # push-outs per tick: out of one box may be into another one already touched


@dataclass(frozen=True)
class WorldConfig:
    physics_dt: float = 0.05         # [s] 20 Hz physics
    substeps: int = 2                # physics ticks per agent step: the agent acts at 10 Hz
    populate_period: float = 0.5     # [s] between NPC / walker spawn-and-retire passes
    traffic_mode: str = "carla"      # NPC behaviour: carla | orderly (world/traffic_modes.py)
    contact_model: str = DEFAULT_CONTACT_MODEL  # the ego against what it touches (world/contact_models.py)
    traffic_density: float = 1.0     # x the town's NPC density (0: no NPC vehicles), times the mode's
    pedestrian_density: float = 1.0  # x the town's walker count (0: no walkers)
    traffic: TrafficConfig = field(default_factory=TrafficConfig)
    walkers: WalkerConfig = field(default_factory=WalkerConfig)
    signals: SignalTiming = field(default_factory=SignalTiming)
    ego: VehicleParams = field(default_factory=VehicleParams)
    scenarios: ScenarioConfig = field(default_factory=ScenarioConfig)

    @property
    def agent_dt(self) -> float:
        return self.physics_dt * self.substeps

    @classmethod
    def named(cls, traffic: str, contact_model: str, ego_model: str) -> "WorldConfig":
        """The world a run or a collection names by its options (`--traffic`, `--contact-model`, `--ego-model`)."""
        return cls(traffic_mode=traffic, contact_model=contact_model, ego=EGO_MODELS[ego_model])


PROP_ID_BASE = 10_000   # scenario props (spawned, as CARLA spawns them) are numbered from here; town objects below


@dataclass(frozen=True)
class Contact:
    other_type: str                  # vehicle | walker | layout (CARLA: vehicle.*, walker.*, static.*)
    other_id: int
    other_kind: str                  # car, suv, ..., pedestrian, sidewalk, barrier, pole, ...
    position: tuple[float, float]    # ego position at contact
    map_geometry: bool = False       # part of the town itself (CARLA: the map mesh, actor id 0), not a spawned prop
    # the other's state as the contact began its tick (before an impact stops it), for saying who ran
    # into whom (drivebench/reports/collision.py): its centre, heading [rad] and speed [m/s]
    other_position: tuple[float, float] | None = None
    other_heading: float | None = None
    other_speed: float | None = None


@dataclass(frozen=True)
class LineCrossing:
    kind: str                        # light | stop
    id: int                          # light or stop-sign id
    state: str                       # light state when crossed (stop signs: "stop")
    position: tuple[float, float]


@dataclass(frozen=True)
class LaneStatus:
    lane: int                        # nearest lane uid (-1: none within 8 m)
    lateral: float                   # [m] from its centre line
    width: float                     # [m]
    angle: float                     # [deg] between ego heading and lane direction
    in_junction: bool


@dataclass(frozen=True)
class StepEvents:
    """What one agent step produced: everything the scoring criteria read."""
    time: float                      # [s] simulated time after the step
    ego: EgoState                    # pose and speed after the step
    contacts: tuple[Contact, ...]
    crossings: tuple[LineCrossing, ...]
    stop_zones: tuple[int, ...]      # stop signs whose zone holds the ego
    lane: LaneStatus
    distance: float                  # [m] driven in this step


class BoxGrid:
    """Uniform grid over static boxes, for the ego's layout-contact checks."""

    def __init__(self, boxes: np.ndarray, cell: float = 10.0) -> None:
        self.boxes, self.cell = boxes, cell
        self.cells: dict[tuple[int, int], list[int]] = {}
        for k, b in enumerate(boxes):
            lo, hi = np.floor(b.min(0) / cell).astype(int), np.floor(b.max(0) / cell).astype(int)
            for i in range(lo[0], hi[0] + 1):
                for j in range(lo[1], hi[1] + 1):
                    self.cells.setdefault((i, j), []).append(k)

    def near(self, point: np.ndarray, radius: float) -> np.ndarray:
        lo = np.floor((point - radius) / self.cell).astype(int)
        hi = np.floor((point + radius) / self.cell).astype(int)
        found = {k for i in range(lo[0], hi[0] + 1) for j in range(lo[1], hi[1] + 1) for k in self.cells.get((i, j), ())}
        return np.array(sorted(found), dtype=int)


class World:
    """Steps one town with its actors; deterministic for a given seed."""

    def __init__(self, town: Town, seed: int, config: WorldConfig = WorldConfig(),
                 scenarios: tuple[ScenarioEvent, ...] = ()) -> None:
        if config.contact_model not in CONTACT_MODELS:
            raise ValueError(f"contact_model {config.contact_model!r}: expected one of {', '.join(CONTACT_MODELS)}")
        self.town, self.config = town, config
        self.rng = np.random.default_rng(seed)
        mode = traffic_mode(config.traffic_mode)
        density = config.traffic_density * mode.density
        traffic_cfg = TrafficConfig(**{**config.traffic.__dict__,
                                       "spacing": town.spec.npc_spacing / max(density, 1e-9),
                                       "max_vehicles": config.traffic.max_vehicles if config.traffic_density > 0 else 0})
        walker_cfg = WalkerConfig(**{**config.walkers.__dict__,
                                     "count": int(round(town.spec.pedestrians * config.pedestrian_density))})
        self.traffic = Traffic(town, np.random.default_rng(self.rng.integers(2 ** 32)), traffic_cfg, mode.driver)
        self.walkers = Walkers(town, np.random.default_rng(self.rng.integers(2 ** 32)), walker_cfg)
        self.scenarios = ScenarioDirector(town, scenarios, seed, config.scenarios, config.physics_dt)
        self.time = 0.0
        self.ego = EgoState(0.0, 0.0, 0.0, 0.0)
        self.layout = BoxGrid(town.object_boxes)
        self._source_road = [town.lanes[l.predecessors[0]].road if l.predecessors else None for l in town.lanes]
        self._lines, self._line_dir, self._line_meta = self._stop_lines()
        self._zones = self._stop_zones()
        self._light_cache: tuple[float, dict[int, str]] = (-1.0, {})
        self._next_populate = 0.0
        self._hard_brake_at = -np.inf   # [s] when the ego last braked harder than HARD_BRAKE
        self._touching: set[int] = set()  # NPCs overlapping the ego at the last physics tick
        self._ego_touching: set[tuple[str, int]] = set()  # everything but sidewalks, at the last tick
        self._ego_lanes_cache: tuple[tuple | None, list[tuple[int, float]]] = (None, [])

    # -- static tables -----------------------------------------------------------------
    def _stop_lines(self):
        lines, dirs, meta = [], [], []
        for kind, items in (("light", self.town.lights), ("stop", self.town.stop_signs)):
            for item in items:
                lane = self.town.lanes[item.lanes[0]]
                lines.append(item.stop_line)
                dirs.append(lane.geom.heading_at(lane.length))
                meta.append((kind, item.id))
        return np.array(lines, dtype=float).reshape(-1, 2, 2), np.array(dirs), meta

    def _stop_zones(self) -> list[tuple[int, np.ndarray, float, float, float]]:
        zones = []
        for sign in self.town.stop_signs:
            a, b = (np.array(p) for p in sign.stop_line)
            lane = self.town.lanes[sign.lanes[0]]
            h = lane.geom.heading_at(lane.length)
            d = np.array([np.cos(h), np.sin(h)])
            center = (a + b) / 2 - d * sign.zone_length / 2
            zones.append((sign.id, center, h, sign.zone_length, float(np.linalg.norm(b - a))))
        return zones

    # -- state ---------------------------------------------------------------------------
    def reset(self, x: float, y: float, heading: float, speed: float = 0.0) -> None:
        self.ego = EgoState(x, y, heading, speed)
        self.time = 0.0
        self._next_populate = 0.0
        self._hard_brake_at = -np.inf
        self._touching = set()
        self._ego_touching = set()
        self._populate(initial=True)
        self.scenarios.place(self.walkers)

    def light_states(self) -> dict[int, str]:
        if self._light_cache[0] != self.time:
            town, timing = self.town, self.config.signals
            states = {l.id: light_state(self.time, l.phase, town.junctions[l.junction].phases, l.junction, timing)
                      for l in town.lights}
            self._light_cache = (self.time, states)
        held = self.scenarios.light_overrides()
        return {**self._light_cache[1], **held} if held else self._light_cache[1]

    def ego_lanes(self, margin: float = 1.2) -> list[tuple[int, float]]:
        """Lanes the ego's centre overlaps (uid, s): how NPCs see the ego as a leader."""
        e = self.ego
        key = (e.x, e.y, e.heading, margin)
        if self._ego_lanes_cache[0] != key:  # read several times a tick (occupancy, deck level, contacts)
            found = self.town.table.project(e.position, e.heading, radius=4.0, max_angle=np.radians(60))
            self._ego_lanes_cache = (key, [(uid, s) for uid, s, lat, ang in found
                                           if abs(lat) < self.town.lanes[uid].width / 2 + margin])
        return self._ego_lanes_cache[1]

    def ego_marks(self) -> tuple[EgoMark, ...]:
        """Lanes of the ego's deck, at any angle, whose centre line runs through its footprint (widened
        by a car's half width), with where the footprint lies along each: NPCs brake for an ego standing
        or crossing in their path, as CARLA's traffic manager does (`ego_lanes` sees only lanes near
        the ego's heading, so a car could drive into an ego standing across its junction connector)."""
        e, p = self.ego, self.config.ego
        lanes = self.town.lanes
        level = self.ego_level()
        marks = []
        reach = p.length / 2 + NPC_HALF_WIDTH + 1.0
        for uid, s, lat, ang in self.town.table.project(e.position, e.heading, radius=reach):
            c, si = abs(np.cos(ang)), abs(np.sin(ang))
            # the lane's line meets the footprint where |lat| is within the footprint's half extent across the lane
            if abs(lat) < p.length / 2 * si + p.width / 2 * c + NPC_HALF_WIDTH and lanes[uid].level == level:
                extent = p.length / 2 * c + p.width / 2 * si   # ... and along it
                marks.append(EgoMark(uid, float(s), float(s - extent), float(max(e.speed * np.cos(ang), 0.0))))
        return tuple(marks)

    def ego_level(self) -> int:
        return max((self.town.lanes[uid].level for uid, _ in self.ego_lanes()), default=0)

    def _occupancy(self) -> Occupancy:
        occ = Occupancy(self.traffic.lane_length)
        self.traffic.fill_occupancy(occ)
        for uid, s in self.ego_lanes():
            occ.add(uid, s, self.config.ego.length / 2, self.ego.speed, EGO_ID)
        return occ

    def _populate(self, initial: bool = False) -> None:
        self.traffic.populate(self.ego.position, [self.ego.position], initial)
        self.walkers.populate(self.ego.position)

    def _crossing_allowed(self, cw: int) -> bool:
        crosswalk = self.town.crosswalks[cw]
        if crosswalk.phase is None:
            return True
        j = self.town.junctions[crosswalk.junction]
        states = self.light_states()
        return all(states[l] == RED for l in j.lights if self.town.lights[l].phase == crosswalk.phase)

    def _vehicle_centres(self) -> np.ndarray:
        xy, _ = self.traffic.poses()
        return np.vstack([xy, self.ego.position[None]])

    def _road_clear(self, point: np.ndarray, radius: float = 30.0) -> bool:
        return bool((np.linalg.norm(self._vehicle_centres() - point, axis=1) > radius).all())

    def _walkers_paused(self) -> np.ndarray | None:
        """Crossing walkers stop for the ego and for moving NPCs (they step around stopped ones)."""
        if not self.walkers.on_road.any():
            return None
        xy, hd = self.traffic.poses()
        npcs, e, p = self.traffic.npcs, self.ego, self.config.ego
        moving = np.array([n.speed > 0.5 for n in npcs], dtype=bool)
        half_l = np.array([n.length / 2 for n in npcs] + [p.length / 2])
        half_w = np.array([n.width / 2 for n in npcs] + [p.width / 2])
        keep = np.append(moving, True)
        return self.walkers.blocked_by(np.vstack([xy, e.position[None]])[keep], np.append(hd, e.heading)[keep],
                                       half_l[keep], half_w[keep])

    # -- stepping ------------------------------------------------------------------------
    def step(self, control: Control) -> StepEvents:
        """One agent step (`substeps` physics ticks) under a held control."""
        contacts: dict[tuple[str, int], Contact] = {}
        crossings: list[LineCrossing] = []
        start = self.ego.position
        dt = self.config.physics_dt
        for _ in range(self.config.substeps):
            occ = self._occupancy()
            busy = self._busy_junctions(occ)
            walkers_xy = self.walkers.positions[self.walkers.on_road]
            states = self.light_states()
            ctx = TrafficContext(self.time, states.__getitem__, walkers_xy,
                                 lambda j, actor: any(a != actor for a in busy.get(j, {})),
                                 lambda j, road, actor: any(a != actor and r != road
                                                            for a, r in busy.get(j, {}).items()),
                                 self.ego.position, self.ego_marks(), self.ego.speed, EGO_ID,
                                 self.time - self._hard_brake_at <= HARD_BRAKE_MEMORY)
            self.traffic.step(dt, ctx, occ)
            self.walkers.step(dt, self._crossing_allowed, self._road_clear, self._walkers_paused())
            before = self.ego
            prev = before.position
            self.ego = step_ego(before, self.scenarios.perturb(control, self.time), dt, self.config.ego)
            if self.config.contact_model == "slide":
                self.ego = self._slide_along(before, self.ego)
            if self.ego.accel < -HARD_BRAKE:
                self._hard_brake_at = self.time
            self.time = round(self.time + dt, 6)
            self.scenarios.update(self.time, self.ego, self.walkers, self.traffic)
            crossings += self._line_crossings(prev, self.ego.position, states)
            for c in self._contacts():
                contacts.setdefault((c.other_type, c.other_id), c)
        if self.time >= self._next_populate:
            self._populate()
            self._next_populate = self.time + self.config.populate_period
        return StepEvents(self.time, self.ego, tuple(contacts.values()), tuple(crossings), self._in_stop_zones(),
                          self.lane_status(), float(np.linalg.norm(self.ego.position - start)))

    def _busy_junctions(self, occ: Occupancy) -> dict[str, dict[int, tuple | None]]:
        """Actors inside each junction, with the road they came from."""
        busy: dict[str, dict[int, tuple | None]] = {}
        lanes = self.town.lanes
        for uid, items in occ.by_lane.items():
            j = lanes[uid].junction
            if j is not None and items:
                src = self._source_road[uid]
                busy.setdefault(j, {}).update({a: src for *_, a in items})
        return busy

    def _npcs_near(self, position: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Indices of the NPCs near enough to `position` to touch a car there, on the ego's deck
        (flyovers pass over level-0 traffic), and their corners (N, 4, 2)."""
        npcs = self.traffic.npcs
        if not npcs:
            return np.zeros(0, dtype=int), np.zeros((0, 4, 2))
        xy, hd = self.traffic.poses()
        level = self.ego_level()
        near = np.flatnonzero((np.linalg.norm(xy - position, axis=1) < CONTACT_RADIUS) &
                              (np.array([self.town.lanes[n.lane].level for n in npcs]) == level))
        if not len(near):
            return near, np.zeros((0, 4, 2))
        return near, box_corners(xy[near], hd[near], [npcs[i].length for i in near], [npcs[i].width for i in near])

    def _props_near(self, position: np.ndarray) -> np.ndarray:
        """Indices of the scenario props near enough to `position` to touch a car there."""
        boxes = self.scenarios.prop_boxes
        return np.flatnonzero(np.linalg.norm(boxes.mean(1) - position, axis=1) < CONTACT_RADIUS) if len(boxes) \
            else np.zeros(0, dtype=int)

    def _contacts(self) -> list[Contact]:
        e, p = self.ego, self.config.ego
        box = box_corners(e.position, e.heading, p.length, p.width)[0]
        pos = (float(e.x), float(e.y))
        out = []
        npcs = self.traffic.npcs
        near, boxes = self._npcs_near(e.position)
        touched = near[boxes_overlap(box, boxes)]
        xy, hd = self.traffic.poses() if len(touched) else (None, None)   # cached: _npcs_near read them
        for i in touched:
            out.append(Contact("vehicle", npcs[i].id, npcs[i].kind, pos,
                               other_position=(float(xy[i, 0]), float(xy[i, 1])), other_heading=float(hd[i]),
                               other_speed=float(npcs[i].speed)))
            if npcs[i].id not in self._touching:
                npcs[i].speed = 0.0  # the impact stops it; then it drives on, as CARLA traffic does
        self._touching = {c.other_id for c in out}
        w = self.walkers
        if len(w.ids):
            wxy = w.positions
            near = np.flatnonzero(np.linalg.norm(wxy - e.position, axis=1) < 4.0)
            if len(near):
                boxes = box_corners(wxy[near], w.headings[near], WALKER_SIZE, WALKER_SIZE)
                walking = w.walking
                for i in near[boxes_overlap(box, boxes)]:
                    out.append(Contact("walker", int(w.ids[i]), "pedestrian", pos,
                                       other_position=(float(wxy[i, 0]), float(wxy[i, 1])),
                                       other_heading=float(w.headings[i]),
                                       other_speed=float(w.speed[i]) if walking[i] else 0.0))
                    w.hit[i] = True
        props = self.scenarios.props
        near = self._props_near(e.position)
        for k in near[boxes_overlap(box, self.scenarios.prop_boxes[near])]:
            centre = self.scenarios.prop_boxes[k].mean(0)
            out.append(Contact("layout", PROP_ID_BASE + props[k].id, props[k].kind, pos,
                               other_position=(float(centre[0]), float(centre[1])), other_speed=0.0))
        cand = self.layout.near(e.position, 4.0)
        if len(cand):
            for k in cand[boxes_overlap(box, self.town.object_boxes[cand])]:
                obj = self.town.objects[k]
                centre = self.town.object_boxes[k].mean(0)
                out.append(Contact("layout", obj.id, obj.kind, pos, map_geometry=True,
                                   other_position=(float(centre[0]), float(centre[1])), other_speed=0.0))
        solid = {(c.other_type, c.other_id) for c in out if c.other_type != "layout" or c.other_kind not in NOT_SOLID}
        impact = solid - self._ego_touching if self.config.contact_model == "slide" else solid
        self._ego_touching = solid
        if impact:
            self.ego = EgoState(e.x, e.y, e.heading, e.speed * 0.2, e.wheel, e.accel)  # an impact
        return out

    def _solid_boxes(self, position: np.ndarray) -> np.ndarray:
        """Corners (N, 4, 2) of what the ego cannot drive through near `position`: NPC vehicles on its
        level, scenario props and the town's layout objects but sidewalks (walkers are not here: a
        struck walker stands, and the ego is not held by one)."""
        cand = [k for k in self.layout.near(position, 4.0) if self.town.objects[k].kind not in NOT_SOLID]
        return np.concatenate([self._npcs_near(position)[1], self.scenarios.prop_boxes[self._props_near(position)],
                               self.town.object_boxes[cand].reshape(-1, 4, 2)])

    def _slide_along(self, before: EgoState, after: EgoState) -> EgoState:
        """The `slide` contact model: what a tick's move takes the ego deeper into something it was
        already touching is pushed back out along that contact's normal (the separating axis), as a
        rigid contact does; the move across the normal stands, and the speed keeps only the part of
        the move that stood. A first impact is never pushed back, so that every collision is still
        made and counted."""
        if not self._ego_touching:   # touching nothing at the last tick: nothing to push into
            return after
        boxes = self._solid_boxes(after.position)
        p = self.config.ego
        depths = overlap_depths(box_corners(before.position, before.heading, p.length, p.width)[0], boxes)
        held, was = boxes[depths > 0], depths[depths > 0]
        if not len(held):
            return after
        position = after.position
        for _ in range(SLIDE_ITERATIONS):   # out of one box may be into another one it touches
            depth, away = penetrations(box_corners(position, after.heading, p.length, p.width)[0], held)
            excess = depth - was
            k = int(excess.argmax())
            if excess[k] <= 1e-9:
                break
            position = position + away[k] * excess[k]
        if np.array_equal(position, after.position):
            return after
        dt = self.config.physics_dt
        forward = np.array([np.cos(after.heading), np.sin(after.heading)])
        speed = float(np.clip((position - before.position) @ forward / dt, 0.0, after.speed))
        return EgoState(float(position[0]), float(position[1]), after.heading, speed, after.wheel,
                        (speed - before.speed) / dt)

    def _line_crossings(self, prev: np.ndarray, now: np.ndarray, states: dict[int, str]) -> list[LineCrossing]:
        if len(self._lines) == 0 or np.allclose(prev, now):
            return []
        a, b = self._lines[:, 0], self._lines[:, 1]
        def side(p):
            return (b[:, 0] - a[:, 0]) * (p[1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (p[0] - a[:, 0])
        s0, s1 = side(prev), side(now)
        ab = b - a
        t = ((now - a) * ab).sum(1) / np.maximum((ab * ab).sum(1), 1e-9)
        move = now - prev
        forward = move[0] * np.cos(self._line_dir) + move[1] * np.sin(self._line_dir) > 0
        hit = (s0 * s1 <= 0) & (s0 != s1) & (t >= -0.05) & (t <= 1.05) & forward
        out = []
        for k in np.flatnonzero(hit):
            kind, ident = self._line_meta[k]
            state = states[ident] if kind == "light" else "stop"
            out.append(LineCrossing(kind, ident, state, (float(now[0]), float(now[1]))))
        return out

    def _in_stop_zones(self) -> tuple[int, ...]:
        e = self.ego.position
        inside = []
        for ident, center, h, length, width in self._zones:
            local = to_local(e, center, h)
            if abs(local[0]) <= length / 2 and abs(local[1]) <= width / 2:
                inside.append(ident)
        return tuple(inside)

    def lane_status(self) -> LaneStatus:
        e = self.ego
        found = self.town.table.project(e.position, e.heading, radius=8.0)
        if not found:
            return LaneStatus(-1, float("inf"), 0.0, 180.0, False)
        # prefer a lane going our way among those containing us
        best = min(found, key=lambda f: (abs(f[2]) > self.town.lanes[f[0]].width / 2, f[3] > np.radians(90), abs(f[2])))
        uid, s, lat, ang = best
        lane = self.town.lanes[uid]
        return LaneStatus(uid, float(lat), lane.width, float(np.degrees(ang)), lane.junction is not None)

    # -- privileged view -------------------------------------------------------------------
    def actors_near(self, radius: float) -> dict[str, np.ndarray]:
        """Vehicles and walkers within radius of the ego, nearest first, in world coordinates
        (columns: `actor_tables.VehicleColumn`, `WalkerColumn`)."""
        e = self.ego.position
        out = {}
        npcs = self.traffic.npcs
        if npcs:
            xy, hd = self.traffic.poses()
            d = np.linalg.norm(xy - e, axis=1)
            order = [i for i in np.argsort(d, kind="stable") if d[i] <= radius]
            lanes = self.town.lanes
            out["vehicles"] = np.array([[npcs[i].id, xy[i, 0], xy[i, 1], hd[i], npcs[i].speed, npcs[i].length,
                                         npcs[i].width, npcs[i].height, npcs[i].accel < -1.0,
                                         lanes[npcs[i].lane].level] for i in order],
                                       dtype=float).reshape(-1, len(VEHICLE_COLUMNS))
        else:
            out["vehicles"] = np.zeros((0, len(VEHICLE_COLUMNS)))
        w = self.walkers
        if len(w.ids):
            wxy = w.positions
            d = np.linalg.norm(wxy - e, axis=1)
            order = [i for i in np.argsort(d, kind="stable") if d[i] <= radius]
            hd = w.headings
            sp = np.where(np.isin(w.mode, (WAITING, HIDDEN)) | w.hit, 0.0, w.speed)
            out["walkers"] = np.array([[w.ids[i], wxy[i, 0], wxy[i, 1], hd[i], sp[i], w.on_road[i]] for i in order],
                                      dtype=float).reshape(-1, len(WALKER_COLUMNS))
        else:
            out["walkers"] = np.zeros((0, len(WALKER_COLUMNS)))
        return out
