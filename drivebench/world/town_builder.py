"""Town builder: turn a town spec (junction nodes + roads) into lanes, junctions and layout.

A town is a graph of nodes (junctions of several kinds) joined by straight roads.
Every junction connects each incoming lane to at least one outgoing lane and never
by a U-turn, so routes and NPCs never dead-end. A spec is validated before anything
is built, so a typo names the town, the road or node, and the field.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np
from highway_env.road.lane import CircularLane, LineType, StraightLane
from highway_env.road.road import RoadNetwork

from drivebench.world.geometry import box_corners, boxes_overlap, cubic_bezier, to_local, wrap_angle
from drivebench.world.lanes import Lane, LaneTable, PolylineLane
from drivebench.world.town_model import (CONTROLS, CROSSWALK_WIDTH, ROAD_KINDS, SHOULDER_WIDTH, SIDEWALK_WIDTH,
                                         SPEED_LIMITS, URBAN_LANE_WIDTH, Arm, Crosswalk, Gate, Junction, RoadSpec,
                                         FAR_HEAD_BOTTOM, NEAR_HEAD_BOTTOM, SIGNAL_HEAD_SIZE, SignalHead, Sidewalk, StaticObject,
                                         StopSign, Town, TownSpec, TrafficLight, lane_width)

MAX_LATERAL_ACC = 2.0      # [m/s^2] sets the speed limit of curved lanes
ROUNDABOUT_RADIUS = 16.0   # [m] to the centre of the ring lane
BUILDING_SETBACK = (1.0, 4.0)   # [m] behind the sidewalk
BUILDING_DEPTH = (8.0, 16.0)    # [m]
BUILDING_FRONT = (10.0, 30.0)   # [m] along the street
BUILDING_GAP = (2.0, 8.0)       # [m] between neighbours
BUILDING_CLEARANCE = SIDEWALK_WIDTH + 0.5  # [m] from any lane's edge
FAR_HEAD_SETBACK = 1.0     # [m] beyond the far stop-line distance, across the junction
POLE_CLEARANCE = 0.75      # [m] from any lane's edge to a far head's pole


def _curve_speed(points: np.ndarray, limit: float) -> float:
    """Speed limit of a curved lane: min(road limit, sqrt(a_lat / max curvature))."""
    d = np.diff(points, axis=0)
    d = d[np.linalg.norm(d, axis=1) > 1e-6]
    h = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
    ds = np.linalg.norm(d, axis=1)
    if len(h) < 3:
        return limit
    kappa = np.abs(np.diff(h)) / np.maximum(ds[1:], 1e-6)
    k = float(np.convolve(kappa, np.ones(5) / 5, mode="same").max())
    return float(min(limit, np.sqrt(MAX_LATERAL_ACC / max(k, 1e-6))))


class TownSpecError(ValueError):
    """A town spec that cannot be built; the message names the town, the node or road, and the field."""


def validate_spec(spec: TownSpec) -> None:
    """Check a spec's names, kinds and counts before anything is built."""
    where = f"town {spec.name}"
    names = [n.name for n in spec.nodes]
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        raise TownSpecError(f"{where}: node name(s) {dupes} used twice; give every node its own name")
    for node in spec.nodes:
        if node.control not in CONTROLS:
            raise TownSpecError(f"{where}: node {node.name}: field 'control' is {node.control!r}; "
                                f"expected one of {CONTROLS}")
    known = set(names)
    for k, road in enumerate(spec.roads):
        label = f"{where}: road {k} ({road.a}-{road.b})"
        for fld in ("a", "b"):
            if getattr(road, fld) not in known:
                raise TownSpecError(f"{label}: field {fld!r} names unknown node {getattr(road, fld)!r}; "
                                    f"known nodes: {', '.join(sorted(known))}")
        if road.a == road.b:
            raise TownSpecError(f"{label}: fields 'a' and 'b' name the same node; a road joins two nodes")
        if road.kind not in ROAD_KINDS:
            raise TownSpecError(f"{label}: field 'kind' is {road.kind!r}; expected one of {ROAD_KINDS}")
        for fld in ("lanes_ab", "lanes_ba"):
            count = getattr(road, fld)
            if not isinstance(count, int) or count < 1:
                raise TownSpecError(f"{label}: field {fld!r} is {count!r}; every road needs at least 1 lane "
                                    "each way (an integer >= 1)")


class _Builder:
    """Mutable state while one town is built; `build_town` is the entry point."""

    def __init__(self, spec: TownSpec) -> None:
        self.spec = spec
        self.nodes = {n.name: n for n in spec.nodes}
        self.network = RoadNetwork()
        self.lanes: list[Lane] = []
        self.gates: list[Gate] = []
        self.lights: list[TrafficLight] = []
        self.signal_arms: list[tuple[Junction, Arm]] = []  # per light: where its far head goes
        self.stop_signs: list[StopSign] = []
        self.crosswalks: list[Crosswalk] = []
        self.sidewalks: list[Sidewalk] = []
        self.objects: list[StaticObject] = []
        self.junctions: dict[str, Junction] = {}
        self.frontages: list[tuple[np.ndarray, np.ndarray, float, np.ndarray]] = []  # start, along, length, outward
        self.rng = np.random.default_rng(spec.seed)

    # -- helpers ---------------------------------------------------------------------
    def add_lane(self, index: tuple[str, str, int], geom, kind: str, limit: float, **kw) -> Lane:
        self.network.add_lane(index[0], index[1], geom)
        lane = Lane(uid=len(self.lanes), index=index, geom=geom, kind=kind, speed_limit=limit, **kw)
        self.lanes.append(lane)
        return lane

    def add_object(self, kind: str, center, heading: float, length: float, width: float,
                   height: float) -> None:
        self.objects.append(StaticObject(len(self.objects), kind, (float(center[0]), float(center[1])),
                                         float(heading), float(length), float(width), float(height)))

    def link(self, a: int, b: int) -> None:
        self.lanes[a].successors.append(b)
        self.lanes[b].predecessors.append(a)

    # -- junction boxes ----------------------------------------------------------------
    def make_junctions(self) -> None:
        arms: dict[str, list[Arm]] = {n: [] for n in self.nodes}
        for road in self.spec.roads:
            pa, pb = self.pos(road.a), self.pos(road.b)
            ang = float(np.arctan2(*(pb - pa)[::-1]))
            arms[road.a].append(Arm(road, ang))
            arms[road.b].append(Arm(road, float(wrap_angle(ang + np.pi))))
        for name, node in self.nodes.items():
            arm_list = sorted(arms[name], key=lambda a: a.angle)
            if len(arm_list) < 2:
                raise TownSpecError(f"town {self.spec.name}: node {name} has {len(arm_list)} road(s); "
                                    "every node needs at least 2 so that no route dead-ends")
            half = max(max(a.road.lanes_ab, a.road.lanes_ba) * lane_width(a.road.kind) for a in arm_list)
            urban = all(a.road.kind == "urban" for a in arm_list)
            if node.control == "roundabout":
                radius = stop = ROUNDABOUT_RADIUS + 14.0
            elif node.control == "interchange":
                radius = stop = 32.0
            elif node.control == "curve":
                radius = stop = 35.0 if not urban else half + 8.0
            else:
                radius = half + (SIDEWALK_WIDTH if urban else SHOULDER_WIDTH) + 2.5
                stop = radius + (CROSSWALK_WIDTH + 0.5 if urban else 0.0)
            self.junctions[name] = Junction(name, self.pos(name), node.control, radius, stop, arm_list)

    def pos(self, name: str) -> np.ndarray:
        n = self.nodes[name]
        return np.array([n.x, n.y], dtype=float)

    def arm_of(self, junction: str, road: RoadSpec) -> Arm:
        return next(a for a in self.junctions[junction].arms if a.road is road)

    # -- roads -------------------------------------------------------------------------
    def make_roads(self) -> None:
        for road in self.spec.roads:
            pa, pb = self.pos(road.a), self.pos(road.b)
            u = (pb - pa) / np.linalg.norm(pb - pa)
            n = np.array([-u[1], u[0]])
            w = lane_width(road.kind)
            da, db = self.junctions[road.a].stop_distance, self.junctions[road.b].stop_distance
            if np.linalg.norm(pb - pa) < da + db + 10.0:
                raise TownSpecError(f"town {self.spec.name}: road {road.a}-{road.b} is too short for "
                                    "its junctions; move the nodes apart")
            for (src, dst, count, sign) in ((road.a, road.b, road.lanes_ab, -1.0),
                                            (road.b, road.a, road.lanes_ba, 1.0)):
                uids = []
                for slot in range(count):
                    off = sign * (slot + 0.5) * w * n
                    if sign < 0:
                        start, end = pa + u * da + off, pb - u * db + off
                    else:
                        start, end = pb - u * db + off, pa + u * da + off
                    lines = (LineType.STRIPED if slot > 0 else LineType.CONTINUOUS,
                             LineType.STRIPED if slot < count - 1 else LineType.CONTINUOUS)
                    geom = StraightLane(start, end, width=w, line_types=lines,
                                        speed_limit=SPEED_LIMITS[road.kind])
                    lane = self.add_lane((f"{src}>{dst}:s", f"{src}>{dst}:e", slot), geom, "road",
                                         SPEED_LIMITS[road.kind], road=(src, dst), slot=slot)
                    uids.append(lane.uid)
                for left, right in zip(uids[:-1], uids[1:]):
                    self.lanes[left].right = right
                    self.lanes[right].left = left
                self.arm_of(dst, road).lanes_in = uids
                self.arm_of(src, road).lanes_out = uids
            self.make_roadside(road, pa, pb, u, n, da, db)

    def make_roadside(self, road: RoadSpec, pa, pb, u, n, da, db) -> None:
        """Sidewalks and poles along urban roads; shoulders' barriers along highways."""
        w = lane_width(road.kind)
        length = float(np.linalg.norm(pb - pa))
        heading = float(np.arctan2(u[1], u[0]))
        if road.kind == "urban":
            ra, rb = self.junctions[road.a].radius, self.junctions[road.b].radius
            if self.junctions[road.a].control == "roundabout":
                ra = ROUNDABOUT_RADIUS + 8.0
            if self.junctions[road.b].control == "roundabout":
                rb = ROUNDABOUT_RADIUS + 8.0
            ids = []
            for side, lanes in ((-1.0, road.lanes_ab), (1.0, road.lanes_ba)):
                lat = side * (lanes * w + SIDEWALK_WIDTH / 2)
                start, end = pa + u * ra + n * lat, pb - u * rb + n * lat
                mid, seg = (start + end) / 2, length - ra - rb
                self.add_object("sidewalk", mid, heading, seg, SIDEWALK_WIDTH, 0.15)
                ids.append(len(self.sidewalks))
                self.sidewalks.append(Sidewalk(len(self.sidewalks), tuple(start), tuple(end), None, None))
                for t in np.arange(15.0, seg - 5.0, 35.0):  # street lamps at the kerb side
                    self.add_object("pole", start + u * t + n * side * 1.0, heading, 0.3, 0.3, 6.0)
                self.frontages.append((start + n * side * SIDEWALK_WIDTH / 2, u, seg, n * side))
            a, b = ids
            self.sidewalks[a] = Sidewalk(a, self.sidewalks[a].start, self.sidewalks[a].end, None, None, b)
            self.sidewalks[b] = Sidewalk(b, self.sidewalks[b].start, self.sidewalks[b].end, None, None, a)
        else:
            ra, rb = self.junctions[road.a].stop_distance, self.junctions[road.b].stop_distance
            seg = length - ra - rb
            mid = (pa + u * ra + pb - u * rb) / 2
            for side, lanes in ((-1.0, road.lanes_ab), (1.0, road.lanes_ba)):
                lat = side * (lanes * w + SHOULDER_WIDTH + 0.3)
                self.add_object("barrier", mid + n * lat, heading, seg, 0.5, 0.9)
            if road.lanes_ab and road.lanes_ba and road.kind == "highway":
                self.add_object("barrier", mid, heading, seg, 0.3, 0.9)
            for t in np.arange(60.0, seg - 60.0, 180.0):  # occasional car parked on the shoulder
                if self.rng.random() < 0.5:
                    side, lanes = (-1.0, road.lanes_ab) if self.rng.random() < 0.5 else (1.0, road.lanes_ba)
                    if lanes:
                        p = pa + u * (ra + t) + n * side * (lanes * w + SHOULDER_WIDTH / 2)
                        self.add_object("parked_vehicle", p, heading, 4.6, 1.9, 1.5)

    # -- junction internals ------------------------------------------------------------
    def connector(self, j: Junction, a_in: Arm, slot_in: int, a_out: Arm, slot_out: int,
                  turn: str) -> Lane:
        w_in, w_out = lane_width(a_in.road.kind), lane_width(a_out.road.kind)
        p0 = j.center + a_in.axis * j.stop_distance + a_in.normal * (slot_in + 0.5) * w_in
        p3 = j.center + a_out.axis * j.stop_distance - a_out.normal * (slot_out + 0.5) * w_out
        h0, h3 = a_in.angle + np.pi, a_out.angle
        d0, d3 = np.array([np.cos(h0), np.sin(h0)]), np.array([np.cos(h3), np.sin(h3)])
        if turn == "straight":
            k = float(np.linalg.norm(p3 - p0)) / 3
            pts = cubic_bezier(p0, p0 + k * d0, p3 - k * d3, p3, 60)
        else:  # run straight over the crosswalk to the box edge, curve only inside the box
            inset = j.stop_distance - j.radius
            q0, q3 = p0 + inset * d0, p3 - inset * d3
            k = 0.36 * float(np.linalg.norm(q3 - q0))
            pts = np.concatenate([[p0], cubic_bezier(q0, q0 + k * d0, q3 - k * d3, q3, 60), [p3]])
        limit = min(SPEED_LIMITS[a_in.road.kind], SPEED_LIMITS[a_out.road.kind])
        geom = PolylineLane(pts, w_out, limit)
        geom.speed_limit = _curve_speed(geom.points, limit)
        src = self.lanes[a_in.lanes_in[slot_in]].index[1]
        dst = self.lanes[a_out.lanes_out[slot_out]].index[0]
        k_id = len(self.network.graph.get(src, {}).get(dst, []))
        lane = self.add_lane((src, dst, k_id), geom, "connector", geom.speed_limit, junction=j.name,
                             turn=turn)
        self.link(a_in.lanes_in[slot_in], lane.uid)
        self.link(lane.uid, a_out.lanes_out[slot_out])
        j.connectors.append(lane.uid)
        return lane

    def make_junction_internals(self, j: Junction) -> None:
        if j.control == "roundabout":
            self.make_roundabout(j)
            return
        for a_in in j.arms:
            for a_out in j.arms:
                if a_out is a_in or not a_in.lanes_in or not a_out.lanes_out:
                    continue
                delta = float(wrap_angle(a_out.angle - (a_in.angle + np.pi)))
                if abs(delta) > np.radians(150):
                    continue  # never a U-turn
                turn = "straight" if abs(delta) < np.radians(35) else ("left" if delta > 0 else "right")
                if j.control == "curve":
                    pairs = [(i, min(i, len(a_out.lanes_out) - 1)) for i in range(len(a_in.lanes_in))]
                elif j.control == "interchange":
                    main_in, main_out = a_in.road.kind == "highway", a_out.road.kind == "highway"
                    if main_in and main_out and turn == "straight":
                        pairs = [(i, min(i, len(a_out.lanes_out) - 1)) for i in range(len(a_in.lanes_in))]
                    elif turn == "right" and main_in and not main_out:  # off-ramp
                        pairs = [(len(a_in.lanes_in) - 1, len(a_out.lanes_out) - 1)]
                    elif turn == "right" and main_out and not main_in:  # on-ramp, every lane
                        shift = len(a_out.lanes_out) - len(a_in.lanes_in)
                        pairs = [(i, i + shift) for i in range(len(a_in.lanes_in)) if i + shift >= 0]
                    elif turn == "left" and main_in != main_out:  # left-hand ramps: flyovers
                        pairs = [(0, 0)]
                    else:
                        continue
                elif turn == "straight":
                    pairs = [(i, min(i, len(a_out.lanes_out) - 1)) for i in range(len(a_in.lanes_in))]
                elif turn == "left":
                    pairs = [(0, 0)]
                else:
                    pairs = [(len(a_in.lanes_in) - 1, len(a_out.lanes_out) - 1)]
                for slot_in, slot_out in pairs:
                    lane = self.connector(j, a_in, slot_in, a_out, slot_out, turn)
                    if j.control == "interchange" and turn == "left":
                        lane.level = 1 if main_in else 2  # the two left flyovers cross: two decks
        if j.control == "interchange":  # ramps merging into the main road, and flyovers, yield
            for uid in j.connectors:
                lane = self.lanes[uid]
                out = lane.successors[0]
                if self.road_kind(lane.predecessors[0]) != "highway" or lane.level == 1:  # exit flyover too
                    lane.yield_to = [c for c in self.lanes[out].predecessors if c != uid]
            for arm in j.arms:  # main-road lanes with a flyover exit yield only for that exit
                if arm.road.kind == "highway" and arm.lanes_in:
                    first = self.lanes[arm.lanes_in[0]]
                    if any(self.lanes[c].yield_to for c in first.successors):
                        gate = Gate(len(self.gates), first.uid, j.name, "yield")
                        self.gates.append(gate)
                        first.gate = gate.id
        self.make_controls(j)

    def road_kind(self, uid: int) -> str:
        a, b = self.lanes[uid].road
        return next(r.kind for r in self.spec.roads if {r.a, r.b} == {a, b})

    def make_roundabout(self, j: Junction) -> None:
        """Single-lane counter-clockwise ring; entries yield to the ring."""
        delta = 0.32  # [rad] port offset either side of each arm
        ports = []
        for k, arm in enumerate(j.arms):
            ports.append((arm.angle - delta, "exit", k))
            ports.append((arm.angle + delta, "entry", k))
        ports.sort(key=lambda p: p[0] % (2 * np.pi))
        ring = []
        for i, (phi, kind, k) in enumerate(ports):
            nxt = ports[(i + 1) % len(ports)][0]
            end = phi + ((nxt - phi) % (2 * np.pi))
            geom = CircularLane(j.center, ROUNDABOUT_RADIUS, phi, end, clockwise=True,
                                width=URBAN_LANE_WIDTH, line_types=[LineType.CONTINUOUS, LineType.NONE])
            limit = float(np.sqrt(MAX_LATERAL_ACC * ROUNDABOUT_RADIUS))
            lane = self.add_lane((f"{j.name}:ring{i}", f"{j.name}:ring{(i + 1) % len(ports)}", 0), geom,
                                 "ring", limit, junction=j.name)
            ring.append(lane.uid)
            j.connectors.append(lane.uid)
        for i, uid in enumerate(ring):
            self.link(uid, ring[(i + 1) % len(ring)])
        for i, (phi, kind, k) in enumerate(ports):
            arm = j.arms[k]
            ring_pt = j.center + ROUNDABOUT_RADIUS * np.array([np.cos(phi), np.sin(phi)])
            tangent = phi + np.pi / 2
            starting, ending = ring[i], ring[i - 1]  # ring lanes starting / ending at this port
            if kind == "entry" and arm.lanes_in:
                p0 = j.center + arm.axis * j.stop_distance + arm.normal * 0.5 * URBAN_LANE_WIDTH
                h0 = arm.angle + np.pi
                pts = cubic_bezier(p0, p0 + 6 * np.array([np.cos(h0), np.sin(h0)]),
                                   ring_pt - 6 * np.array([np.cos(tangent), np.sin(tangent)]), ring_pt, 40)
                geom = PolylineLane(pts, URBAN_LANE_WIDTH, 8.0)
                geom.speed_limit = _curve_speed(geom.points, 8.0)
                src = self.lanes[arm.lanes_in[0]].index[1]
                lane = self.add_lane((src, f"{j.name}:ring{i}", 0), geom, "connector", geom.speed_limit,
                                     junction=j.name, turn="right")
                for slot_uid in arm.lanes_in:
                    self.link(slot_uid, lane.uid)
                self.link(lane.uid, starting)
                lane.yield_to = [ending, self.lanes[ending].predecessors[0]]
                j.connectors.append(lane.uid)
            elif kind == "exit" and arm.lanes_out:
                p3 = j.center + arm.axis * j.stop_distance - arm.normal * 0.5 * URBAN_LANE_WIDTH
                h3 = arm.angle
                pts = cubic_bezier(ring_pt, ring_pt + 6 * np.array([np.cos(tangent), np.sin(tangent)]),
                                   p3 - 6 * np.array([np.cos(h3), np.sin(h3)]), p3, 40)
                geom = PolylineLane(pts, URBAN_LANE_WIDTH, 8.0)
                geom.speed_limit = _curve_speed(geom.points, 8.0)
                dst = self.lanes[arm.lanes_out[0]].index[0]
                lane = self.add_lane((f"{j.name}:ring{i}", dst, 0), geom, "connector", geom.speed_limit,
                                     junction=j.name, turn="right")
                self.link(ending, lane.uid)
                self.link(lane.uid, arm.lanes_out[0])
                j.connectors.append(lane.uid)
        side = 2 * (ROUNDABOUT_RADIUS - 4.5) / np.sqrt(2)  # two squares make the island's octagon
        for angle in (0.0, np.pi / 4):
            self.add_object("island", j.center, angle, side, side, 0.2)
        for arm in j.arms:
            self.make_gate(j, arm, "yield")

    def make_gate(self, j: Junction, arm: Arm, kind: str, light: int | None = None,
                  stop_sign: int | None = None) -> None:
        for uid in arm.lanes_in:
            gate = Gate(len(self.gates), uid, j.name, kind, light, stop_sign)
            self.gates.append(gate)
            self.lanes[uid].gate = gate.id

    def stop_line(self, j: Junction, arm: Arm) -> tuple[tuple[float, float], tuple[float, float]]:
        w = lane_width(arm.road.kind)
        base = j.center + arm.axis * j.stop_distance
        a, b = base, base + arm.normal * len(arm.lanes_in) * w
        return (tuple(a), tuple(b))

    def make_controls(self, j: Junction) -> None:
        urban = all(a.road.kind == "urban" for a in j.arms)
        if j.control in ("signal", "stop"):
            for k, arm in enumerate(j.arms):
                if not arm.lanes_in:
                    continue
                line = self.stop_line(j, arm)
                w = lane_width(arm.road.kind)
                pole = j.center + arm.axis * (j.stop_distance - 0.5) + arm.normal * (len(arm.lanes_in) * w + 1.0)
                if j.control == "signal":
                    near = SignalHead(tuple(pole), arm.angle, NEAR_HEAD_BOTTOM)
                    light = TrafficLight(len(self.lights), j.name, k, tuple(pole), line, tuple(arm.lanes_in), (near,))
                    self.lights.append(light)
                    self.signal_arms.append((j, arm))
                    j.lights.append(light.id)
                    self.add_object("light_pole", pole, arm.angle, 0.3, 0.3, 5.0)
                    self.make_gate(j, arm, "signal", light=light.id)
                else:
                    sign = StopSign(len(self.stop_signs), j.name, tuple(pole), line, tuple(arm.lanes_in))
                    self.stop_signs.append(sign)
                    j.stop_signs.append(sign.id)
                    self.add_object("sign_post", pole, arm.angle, 0.2, 0.2, 2.2)
                    self.make_gate(j, arm, "stop", stop_sign=sign.id)
            j.phases = len(j.arms)
            if urban:
                self.make_crosswalks(j)
        elif j.control == "interchange":
            for arm in j.arms:
                if arm.lanes_in and arm.road.kind != "highway":
                    self.make_gate(j, arm, "yield")

    def make_crosswalks(self, j: Junction) -> None:
        for k, arm in enumerate(j.arms):
            w = lane_width(arm.road.kind)
            n_in, n_out = len(arm.lanes_in), len(arm.lanes_out)
            mid_along = j.radius + CROSSWALK_WIDTH / 2
            center = j.center + arm.axis * mid_along + arm.normal * (n_in - n_out) * w / 2
            span = (n_in + n_out) * w
            corners = box_corners(center, arm.angle + np.pi / 2, span, CROSSWALK_WIDTH)[0]
            a = j.center + arm.axis * mid_along + arm.normal * (n_in * w + SIDEWALK_WIDTH / 2)
            b = j.center + arm.axis * mid_along - arm.normal * (n_out * w + SIDEWALK_WIDTH / 2)
            phase = k if j.control == "signal" else None
            self.crosswalks.append(Crosswalk(len(self.crosswalks), j.name, corners, (tuple(a), tuple(b)), phase))

    def attach_crosswalks_to_sidewalks(self) -> None:
        """Each sidewalk end that meets a crosswalk remembers it, so walkers can cross."""
        ends = []
        for cw in self.crosswalks:
            for p in cw.walk:
                ends.append((np.array(p), cw.id))
        out = []
        for sw in self.sidewalks:
            def near(p):
                best = [cid for q, cid in ends if np.linalg.norm(q - np.array(p)) < SIDEWALK_WIDTH + CROSSWALK_WIDTH]
                return best[0] if best else None
            out.append(Sidewalk(sw.id, sw.start, sw.end, near(sw.start), near(sw.end), sw.opposite))
        self.sidewalks = out

    def make_buildings(self, table: LaneTable) -> None:
        """Blocks of buildings behind the sidewalks of urban streets, kept clear of every lane (corners
        and neighbouring streets included) and of every other object. Their own random stream, so
        the rest of the layout does not move when they change."""
        rng = np.random.default_rng(self.spec.seed + 1000)
        placed = self.object_boxes()
        for start, along, length, out in self.frontages:
            heading = float(np.arctan2(along[1], along[0]))
            t = rng.uniform(0.0, BUILDING_GAP[1])
            while True:
                front, depth = rng.uniform(*BUILDING_FRONT), rng.uniform(*BUILDING_DEPTH)
                if t + front > length:
                    break
                centre = start + along * (t + front / 2) + out * (rng.uniform(*BUILDING_SETBACK) + depth / 2)
                height = rng.uniform(*self.spec.building_height)
                box = box_corners(centre, heading, front, depth)[0]
                if self.clear_of_lanes(table, centre, heading, front, depth) and not boxes_overlap(box, placed).any():
                    self.add_object("building", centre, heading, front, depth, height)
                    placed = np.concatenate([placed, box[None]])
                t += front + rng.uniform(*BUILDING_GAP)

    def mount_far_heads(self, table: LaneTable) -> None:
        """A second head for every light, across the junction over the lanes it governs, facing them
        (as US towns and CARLA's hang them), on a mast arm from a pole beyond that side's kerb. The
        near-kerb head leaves a camera's view before the stop line (16 degrees above the horizon, 70
        to the side); this one stays in view at the stop line, 2 x stop distance ahead."""
        for i, (j, arm) in enumerate(self.signal_arms):
            w = lane_width(arm.road.kind)
            across = j.center - arm.axis * (j.stop_distance + FAR_HEAD_SETBACK)
            head = across + arm.normal * len(arm.lanes_in) * w / 2
            for offset in len(arm.lanes_in) * w + 1.0 + 0.5 * np.arange(13):
                pole = across + arm.normal * offset
                if self.clear_of_lanes(table, pole, arm.angle, 0.3, 0.3, POLE_CLEARANCE):
                    break
            else:
                raise ValueError(f"town {self.spec.name}: no room for the far signal pole of junction {j.name}")
            self.add_object("light_pole", pole, arm.angle, 0.3, 0.3, FAR_HEAD_BOTTOM + SIGNAL_HEAD_SIZE[2] + 0.3)
            far = SignalHead(tuple(head), arm.angle, FAR_HEAD_BOTTOM, mount=tuple(pole))
            self.lights[i] = replace(self.lights[i], heads=self.lights[i].heads + (far,))

    def clear_of_lanes(self, table: LaneTable, centre, heading: float, length: float, width: float,
                       clearance: float = BUILDING_CLEARANCE) -> bool:
        idx = table.samples_near(centre, np.hypot(length, width) / 2 + clearance + 6.0)
        if len(idx) == 0:
            return True
        local = to_local(table.xy[idx], centre, heading)
        gap = np.hypot(np.maximum(np.abs(local[:, 0]) - length / 2, 0), np.maximum(np.abs(local[:, 1]) - width / 2, 0))
        return bool((gap >= table.width[table.owner[idx]] / 2 + clearance).all())

    def object_boxes(self) -> np.ndarray:
        if not self.objects:
            return np.zeros((0, 4, 2))
        return box_corners(np.array([o.center for o in self.objects]), np.array([o.heading for o in self.objects]),
                           np.array([o.length for o in self.objects]), np.array([o.width for o in self.objects]))

    def build(self) -> Town:
        self.make_junctions()
        self.make_roads()
        for j in self.junctions.values():
            self.make_junction_internals(j)
        self.attach_crosswalks_to_sidewalks()
        for lane in self.lanes:
            if not lane.successors:
                raise ValueError(f"town {self.spec.name}: lane {lane.index} has no successor")
        table = LaneTable(self.lanes)
        self.make_buildings(table)
        self.mount_far_heads(table)  # last: every object placed before keeps its place
        boxes = self.object_boxes()
        lo, hi = table.xy.min(0) - 30, table.xy.max(0) + 30
        return Town(self.spec.name, self.spec, self.network, self.lanes, table, self.junctions, self.gates,
                    self.lights, self.stop_signs, self.crosswalks, self.sidewalks, self.objects, boxes,
                    (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])))


def build_town(spec: TownSpec) -> Town:
    """Build a town deterministically from its spec (validated first)."""
    validate_spec(spec)
    return _Builder(spec).build()
