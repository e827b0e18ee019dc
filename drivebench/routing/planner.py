"""Dense routes: sparse waypoints -> lane sequence (weighted shortest path) -> points every metre.

highway-env's `RoadNetwork.shortest_path` enumerates all simple paths
(exponential); this is Dijkstra over lanes, where following a lane costs its
length and moving to a neighbour lane costs LANE_CHANGE_COST.
"""
from __future__ import annotations

import heapq
from dataclasses import dataclass

import numpy as np

from drivebench.world.geometry import polyline_lengths, resample_polyline, to_local
from drivebench.world.town_model import Town

LANE_CHANGE_COST = 15.0     # [m] equivalent distance of one lane change
LANE_CHANGE_LENGTH = 20.0   # [m] over which a lane change blends from one lane to the next
LANE_CHANGE_LEAD = 15.0     # [m] after entering a road: the middle of its first lane change
SNAP_RADIUS = 6.0           # [m] a waypoint must lie this close to a lane going its way


class RoutePlanningError(ValueError):
    """Waypoints that do not lie on lanes, or that no lane path joins."""


@dataclass(frozen=True)
class DenseRoute:
    town: str
    lanes: tuple[int, ...]      # lanes in driving order (lane changes: consecutive neighbours)
    points: np.ndarray          # (M, 2) one per metre
    headings: np.ndarray        # (M,) [rad]
    lane_of_point: np.ndarray   # (M,) lane uid of each point
    gates: tuple[tuple[float, int], ...]  # (distance along the route [m], gate id) of stop lines passed
    junctions: int              # junctions the route drives through

    @property
    def length(self) -> float:
        return float(len(self.points) - 1)

    def lateral_offset(self, xy: np.ndarray, index: int) -> float:
        """[m] a position's lateral offset (left +) from the route at point `index`: in its lane or not."""
        return float(to_local(np.asarray(xy, float)[None], self.points[index], float(self.headings[index]))[0, 1])


def snap(town: Town, x: float, y: float, yaw_deg: float, where: str = "waypoint") -> tuple[int, float]:
    """The lane (uid, s) a waypoint lies on: nearest lane within 60 degrees of its yaw."""
    found = town.table.project(np.array([x, y]), np.radians(yaw_deg), radius=SNAP_RADIUS,
                               max_angle=np.radians(60))
    if not found:
        raise RoutePlanningError(f"{where} at (x={x:.1f}, y={y:.1f}, yaw={yaw_deg:.0f}) is not within "
                                 f"{SNAP_RADIUS} m of a lane of {town.name} going that way; move it onto a lane")
    uid, s, _, _ = found[0]
    return uid, s


def lane_path(town: Town, start: int, goal: int) -> list[int]:
    """Cheapest lane sequence from `start` to `goal` (successors and lane changes).

    start == goal asks for a loop back to the same lane."""
    lanes, length = town.lanes, town.table.length

    def moves(uid: int, cost: float):
        lane = lanes[uid]
        yield from ((n, cost + length[uid]) for n in lane.successors)
        yield from ((n, cost + LANE_CHANGE_COST) for n in (lane.left, lane.right) if n is not None)

    best: dict[int, float] = {}
    back: dict[int, int] = {}
    heap = []
    for nxt, c in moves(start, 0.0):
        if c < best.get(nxt, np.inf):
            best[nxt], back[nxt] = c, start
            heapq.heappush(heap, (c, nxt))
    while heap:
        cost, uid = heapq.heappop(heap)
        if uid == goal:
            break
        if cost > best.get(uid, np.inf):
            continue
        for nxt, c in moves(uid, cost):
            if c < best.get(nxt, np.inf):
                best[nxt], back[nxt] = c, uid
                heapq.heappush(heap, (c, nxt))
    if goal not in back:
        raise RoutePlanningError(f"no lane path in {town.name} from lane {lanes[start].index} "
                                 f"to lane {lanes[goal].index}")
    path, node = [goal], back[goal]
    while node != start:
        path.append(node)
        node = back[node]
    path.append(start)
    return path[::-1]


def _is_neighbour(town: Town, a: int, b: int) -> bool:
    return b in (town.lanes[a].left, town.lanes[a].right)


def _pieces(town: Town, seq: list[int], s_start: float, end_snap: tuple[int, float]) -> list[list]:
    """Split the lane sequence into (lane, s_from, s_to, change_to, blend) pieces.

    A run of k lane changes on one road is made as early as the blends allow (the first centred
    LANE_CHANGE_LEAD metres after entering, the next ones a blend and 5 m apart), so that the
    route is in its turning lane before the queue at the road's end; on a road too short for that
    the changes are spread evenly. Each blends over at most LANE_CHANGE_LENGTH metres."""
    pieces, s_in, k = [], s_start, 0
    while k < len(seq):
        run = [seq[k]]
        while k + len(run) < len(seq) and _is_neighbour(town, run[-1], seq[k + len(run)]):
            run.append(seq[k + len(run)])
        end = float(town.table.length[run[-1]])
        # n changes at s_in + step * (i + 1), step = room / (n + 1): blends never overlap
        step = (end - s_in) / len(run)
        blend = min(LANE_CHANGE_LENGTH, 0.8 * step)
        early = [s_in + LANE_CHANGE_LEAD + (LANE_CHANGE_LENGTH + 5.0) * i for i in range(len(run) - 1)]
        cuts = [min(e, s_in + step * (i + 1)) for i, e in enumerate(early)]
        bounds = [s_in] + cuts + [end]
        for i, uid in enumerate(run):
            change_to = run[i + 1] if i + 1 < len(run) else None
            pieces.append([uid, bounds[i], bounds[i + 1], change_to, blend if change_to is not None else 0.0])
        s_in = 0.0
        k += len(run)
    if seq[-1] == end_snap[0]:
        pieces[-1][2] = end_snap[1]
    return pieces


def plan_route(town: Town, waypoints: np.ndarray, name: str = "route") -> DenseRoute:
    """Expand sparse (x, y, yaw_deg) waypoints into a dense lane route."""
    snaps = [snap(town, *wp, where=f"{name} waypoint #{k}") for k, wp in enumerate(waypoints)]
    seq: list[int] = [snaps[0][0]]
    for (ua, sa), (ub, sb) in zip(snaps[:-1], snaps[1:]):
        if ua == ub and sb >= sa:
            continue
        seq += lane_path(town, ua, ub)[1:]
    pieces = _pieces(town, seq, snaps[0][1], snaps[-1])
    pts, owners, gates_at, junctions = [], [], [], []
    travelled = 0.0
    prev_blend = None
    for uid, s0, s1, change_to, blend in pieces:
        n = max(int(np.ceil((s1 - s0) / 0.5)), 1)
        s = np.linspace(s0, s1, n + 1)
        p, _ = town.table.pose(np.full(len(s), uid), s)
        if prev_blend is not None:  # second half of a lane change: blend in from the old lane
            old, s_c, half = prev_blend
            q, _ = town.table.pose(np.full(len(s), old), s)
            a = np.clip((s - s_c) / half, 0, 1)
            a = 0.5 + 0.5 * (a * a * (3 - 2 * a))
            p = np.where((s < s_c + half)[:, None], q * (1 - a[:, None]) + p * a[:, None], p)
        if change_to is not None:   # first half of a lane change: blend toward the new lane
            q, _ = town.table.pose(np.full(len(s), change_to), s)
            a = np.clip((s - (s1 - blend / 2)) / (blend / 2), 0, 1)
            a = 0.5 * (a * a * (3 - 2 * a))
            p = p * (1 - a[:, None]) + q * a[:, None]
            prev_blend = (uid, s1, blend / 2)
        else:
            prev_blend = None
        if pts:
            p = p[1:] if np.linalg.norm(p[0] - pts[-1][-1]) < 1e-6 else p
        pts.append(p)
        owners.append(np.full(len(p), uid))
        travelled += s1 - s0
        lane = town.lanes[uid]
        if lane.gate is not None and change_to is None and s1 >= lane.length - 1e-6:
            gates_at.append((travelled, lane.gate))
        if lane.junction is not None and (not junctions or junctions[-1] != lane.junction):
            junctions.append(lane.junction)
    raw = np.concatenate(pts)
    own = np.concatenate(owners)
    keep = np.concatenate([[True], np.linalg.norm(np.diff(raw, axis=0), axis=1) > 1e-6])
    raw, own = raw[keep], own[keep]
    dense = resample_polyline(raw, 1.0)
    s_raw = polyline_lengths(raw)
    s_dense = polyline_lengths(dense)
    lane_of = own[np.clip(np.searchsorted(s_raw, s_dense), 0, len(own) - 1)]
    d = np.diff(dense, axis=0)
    h = np.arctan2(d[:, 1], d[:, 0])
    headings = np.concatenate([h, h[-1:]])
    scale = s_dense[-1] / max(travelled, 1e-6)  # gate distances in dense-polyline metres
    return DenseRoute(town.name, tuple(seq), dense, headings, lane_of,
                      tuple((float(g * scale), gid) for g, gid in gates_at), len(junctions))
