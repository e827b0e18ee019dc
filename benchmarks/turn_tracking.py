"""How much of its plan's curve the ego drives in turns, by speed: from the traces of finished runs.

    python benchmarks/turn_tracking.py runs/expert_waypoints_l6_s0 runs/lightfuser_lamps_l6_s0 ... [--routes 0 4 8]

In every step inside a junction turn or a bend (the route's own curvature above 0.02 1/m), with the
ego moving above 0.5 m/s within 1.5 m of the route: the curvature of the circle from the ego through
its plan's 1-s point, the curvature the ego drove (heading change over distance, 0.4 s around the
step) and their ratio. Prints the medians per speed bin. TransFuser's controller steers in
proportion to the angle to a point 0.75 s of plan ahead, so at a lower speed the same curve asks
for less steering.

A second table, per place (junction turn or bend) and direction, gives the ego's median offset
from the route toward the turn's inside: a positive offset cuts the corner, which in a right turn
(right-hand traffic, the tight one) leads over the inside kerb.

A third table (`--lateral`), per place including straight road, gives the ego's signed offset from
the route (left positive) and its plan's 1-s point's, whatever the turn: a driver that sits right of
its route everywhere (right-hand traffic: the kerb and the buildings are on the right) shows it on
straight road, where the turn's inside does not enter.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from drivebench.reports.road_exit import place_of, route_point, route_traces  # noqa: E402
from drivebench.reports.tables import load_run  # noqa: E402
from drivebench.routing.global_plan import road_options  # noqa: E402
from drivebench.world.geometry import to_local  # noqa: E402

SPEED_BINS = [0.5, 1, 2, 3, 4, 6, 12]   # [m/s]
MIN_ROUTE_CURVATURE = 0.02              # [1/m] inside the curved part of a turn or bend
NEAR_ROUTE = 1.5                        # [m]
STRIDE = 3                              # steps between samples
LATERAL_MIN_SPEED = 2.0                 # [m/s] the lateral table: driving, not creeping or queueing
LATERAL_REACH = (1.0, 3.0)              # [m] along, across: matched to the route, not off the road


def traced_routes(folder: str, routes: set[str] | None = None):
    """(town, planned route, its road options, trace, the ego's xy) of every traced route of the run,
    only `routes` if given (runs with traces of different routes compared on the same ones)."""
    _, run, records = load_run(folder)
    records = [r for r in records if routes is None or r.route_id in routes]
    for _, town, route, t in route_traces(folder, run, records):
        yield town, route, road_options(route, town), t, np.stack([t["x"], t["y"]], 1).astype(float)


def turn_samples(folder: str, routes: set[str] | None = None) -> pd.DataFrame:
    """One row per sampled step in a turn: where (turn or bend, left or right), speed, the distance
    from the route and the offset toward the turn's inside, the route's, the plan's and the ego's
    curvature (signed toward the turn). `routes`: only these route ids (runs with traces of
    different routes compared on the same ones)."""
    rows = []
    for town, route, options, t, xy in traced_routes(folder, routes):
        headings = np.unwrap(route.headings)
        yaw = np.unwrap(np.asarray(t["heading"], float))
        for k in range(2, len(xy) - 2, STRIDE):
            if t["speed"][k] < 0.5 or np.isnan(t["predicted"][k, 1, 0]):
                continue
            i = route_point(route, xy[k], float(t["route_completion"][k]))
            place = place_of(town, route, options, i)
            if not ("turn" in place or "bend" in place):
                continue
            sign = 1.0 if place.startswith("left") else -1.0
            offset = to_local(xy[k:k + 1], route.points[i], float(route.headings[i]))[0]
            lo, hi = max(i - 3, 0), min(i + 3, len(headings) - 1)
            k_route = sign * (headings[hi] - headings[lo]) / max(hi - lo, 1)
            if k_route < MIN_ROUTE_CURVATURE:
                continue
            aim = to_local(t["predicted"][k, 1:2].astype(float), xy[k], float(t["heading"][k]))[0]
            k_plan = sign * 2.0 * aim[1] / max(float(aim @ aim), 1e-6)
            travelled = float(np.linalg.norm(np.diff(xy[k - 2:k + 3], axis=0), axis=1).sum())
            k_ego = sign * (yaw[k + 2] - yaw[k - 2]) / max(travelled, 1e-3)
            rows.append((place, float(t["speed"][k]), float(np.hypot(*offset)), sign * float(offset[1]),
                         k_route, k_plan, k_ego))
    return pd.DataFrame(rows, columns=["place", "speed", "distance", "inside", "route", "plan", "ego"])


def lateral_samples(folder: str, routes: set[str] | None = None) -> pd.DataFrame:
    """One row per sampled step above LATERAL_MIN_SPEED within LATERAL_REACH of the route: the place,
    the ego's signed offset from the route (left +) and its plan's 1-s point's from the route where
    that point lies (NaN for a driver that records no plan)."""
    rows = []
    for town, route, options, t, xy in traced_routes(folder, routes):
        for k in range(0, len(xy), STRIDE):
            if t["speed"][k] < LATERAL_MIN_SPEED:
                continue
            completion = float(t["route_completion"][k])
            i = route_point(route, xy[k], completion)
            along, left = to_local(xy[k:k + 1], route.points[i], float(route.headings[i]))[0]
            if abs(along) > LATERAL_REACH[0] or abs(left) > LATERAL_REACH[1]:
                continue
            aim = t["predicted"][k, 1:2].astype(float)
            plan_left = np.nan
            if not np.isnan(aim).any():
                j = route_point(route, aim[0], completion)
                plan_left = float(to_local(aim, route.points[j], float(route.headings[j]))[0][1])
            rows.append((place_of(town, route, options, i), float(left), plan_left))
    return pd.DataFrame(rows, columns=["place", "ego_left", "plan_left"])


def by_place_signed(samples: pd.DataFrame, beyond: float = 0.5) -> pd.DataFrame:
    """Per place: samples, the ego's median signed offset (left +), the shares more than `beyond` m
    right and left of the route, and the plan's 1-s point's median signed offset."""
    s = samples.assign(right=samples.ego_left < -beyond, left=samples.ego_left > beyond)
    return s.groupby("place").agg(samples=("ego_left", "size"), ego_left=("ego_left", "median"),
                                  beyond_right=("right", "mean"), beyond_left=("left", "mean"),
                                  plan_left=("plan_left", "median")).round(3)


def by_speed(samples: pd.DataFrame) -> pd.DataFrame:
    """Medians per speed bin: samples, the plan's and the ego's curvature, and ego / plan."""
    s = samples.assign(ratio=samples.ego / samples.plan.clip(lower=1e-3),
                       speed_bin=pd.cut(samples.speed, SPEED_BINS))
    return s.groupby("speed_bin", observed=True).agg(samples=("speed", "size"), plan=("plan", "median"),
                                                     ego=("ego", "median"), ego_over_plan=("ratio", "median")).round(3)


def by_place(samples: pd.DataFrame) -> pd.DataFrame:
    """Per place: samples, the median offset toward the inside, the share of samples more than 1 m
    inside, and the median plan / route curvature."""
    s = samples.assign(cut=samples.inside > 1.0, over=samples.plan / samples.route.clip(lower=1e-3))
    return s.groupby("place").agg(samples=("speed", "size"), inside=("inside", "median"),
                                  beyond_1m_inside=("cut", "mean"), plan_over_route=("over", "median")).round(3)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+", help="run folders with traces/")
    parser.add_argument("--routes", nargs="+", help="only these route ids")
    parser.add_argument("--lateral", action="store_true", help="only the signed lateral table, every place")
    args = parser.parse_args()
    for folder in args.folders:
        if args.lateral:
            samples = lateral_samples(folder, set(args.routes) if args.routes else None)
            print(f"{folder}: signed offset from the route (left +), {len(samples)} steps above "
                  f"{LATERAL_MIN_SPEED} m/s:")
            print(by_place_signed(samples).to_string(), "\n")
            continue
        samples = turn_samples(folder, set(args.routes) if args.routes else None)
        near = samples[samples.distance <= NEAR_ROUTE]
        print(f"{folder}: {len(near)} steps in turns within {NEAR_ROUTE} m of the route, "
              f"median speed {near.speed.median():.2f} m/s")
        print(by_speed(near).to_string(), "\n")
        print(f"offset toward the inside, all {len(samples)} steps in turns:")
        print(by_place(samples).to_string(), "\n")


if __name__ == "__main__":
    main()
