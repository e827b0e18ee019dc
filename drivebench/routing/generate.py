"""Candidate routes: random walks over a town's roads, turned into sparse CARLA-style waypoints.

A walk goes road -> junction -> road, never driving the same directed road twice;
its sparse waypoints sit just before and just after every junction, as in CARLA
route files, so the dense planner recovers the walk exactly.
"""
from __future__ import annotations

import numpy as np

from drivebench.routing.planner import plan_route
from drivebench.routing.route_file import RouteSpec
from drivebench.routing.weather import Weather
from drivebench.world.town_model import Town

WAYPOINT_MARGIN = 2.0  # [m] from the lane's end where a junction waypoint sits


def _roads(town: Town) -> dict[tuple[str, str], list[int]]:
    roads: dict[tuple[str, str], list[int]] = {}
    for lane in town.lanes:
        if lane.kind == "road":
            roads.setdefault(lane.road, []).append(lane.uid)
    return roads


def _exits(town: Town, road_lanes: list[int]) -> list[tuple[int, int, list[int]]]:
    """(incoming lane, connector chain..., next road lane) options at a road's end junction."""
    out = []
    for uid in road_lanes:
        for first in town.lanes[uid].successors:
            chain, lane = [first], town.lanes[first]
            while lane.kind != "road":  # through a roundabout: follow the ring to each exit
                if len(chain) > 20:
                    break
                nxt = [n for n in lane.successors]
                if len(nxt) > 1:  # ring lane with an exit: branch
                    for n in nxt:
                        if town.lanes[n].kind == "connector":
                            exit_road = town.lanes[n].successors[0]
                            out.append((uid, exit_road, chain + [n]))
                    nxt = [n for n in nxt if town.lanes[n].kind == "ring"]
                chain.append(nxt[0])
                lane = town.lanes[nxt[0]]
            else:
                out.append((uid, chain[-1], chain[:-1]))
    return out


def random_walk(town: Town, rng: np.random.Generator, target_length: float) -> np.ndarray | None:
    """Sparse waypoints (N, 3) of one walk of about `target_length` metres, or None if stuck."""
    roads = _roads(town)
    keys = sorted(roads)
    road = keys[int(rng.integers(len(keys)))]
    lane = roads[road][int(rng.integers(len(roads[road])))]
    lanes = town.lanes
    def wp(uid: int, s: float) -> list[float]:
        p = lanes[uid].geom.position(s, 0.0)
        return [float(p[0]), float(p[1]), float(np.degrees(lanes[uid].geom.heading_at(s)))]
    points = [wp(lane, min(WAYPOINT_MARGIN, lanes[lane].length / 2))]
    used = {road}
    length = lanes[lane].length
    while length < target_length:
        options = [o for o in _exits(town, roads[road]) if lanes[o[1]].road not in used]
        if not options:
            return None
        inc, nxt, chain = options[int(rng.integers(len(options)))]
        points.append(wp(inc, lanes[inc].length - WAYPOINT_MARGIN))
        for uid in chain[1:-1]:  # roundabout: one waypoint on the ring so the right exit is taken
            if lanes[uid].kind == "ring":
                points.append(wp(uid, lanes[uid].length / 2))
        points.append(wp(nxt, WAYPOINT_MARGIN))
        length += sum(lanes[c].length for c in chain) + lanes[nxt].length
        road = lanes[nxt].road
        used.add(road)
    end_lane = nxt if len(points) > 1 else lane
    points.append(wp(end_lane, max(lanes[end_lane].length * 0.5, lanes[end_lane].length - 10.0)))
    return np.array(points)


def route_key(waypoints: np.ndarray) -> tuple:
    """Identity of a route's geometry (to keep training routes apart from evaluation ones)."""
    return tuple(np.round(waypoints[:, :2]).astype(int).ravel())


def make_routes(town: Town, count: int, length_range: tuple[float, float], rng: np.random.Generator,
                weathers: list[Weather], first_id: int, pool: int = 8,
                exclude: set[tuple] = frozenset(), bins: int | None = None) -> list[RouteSpec]:
    """`count` routes whose lengths spread over `length_range`: the range is cut into
    `bins` equal bins (default: one per route), and route k is the longest of `pool`
    candidate walks that fall inside bin k % bins."""
    lo, hi = length_range
    bins = bins or count
    edges = np.linspace(lo, hi, bins + 1)
    routes = []
    taken = set(exclude)
    for n in range(count):
        k = n % bins
        found: list[RouteSpec] = []
        for _ in range(pool * 40):
            wps = random_walk(town, rng, float(rng.uniform(edges[k], edges[k + 1])))
            if wps is None:
                continue
            spec = RouteSpec("", town.name, wps, weathers[0])
            if not edges[k] <= spec.length <= edges[k + 1] or route_key(wps) in taken:
                continue
            plan_route(town, wps)  # every route must plan
            found.append(spec)
            if len(found) == pool:
                break
        best = max(found, key=lambda r: r.length) if found else None
        if best is None:
            raise RuntimeError(f"{town.name}: no route of {edges[k]:.0f}-{edges[k + 1]:.0f} m found; "
                               "the town is too small for this length range")
        taken.add(route_key(best.waypoints))
        routes.append(RouteSpec(str(first_id + n), town.name, best.waypoints, weathers[n % len(weathers)]))
    return routes
