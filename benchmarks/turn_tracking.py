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


def turn_samples(folder: str, routes: set[str] | None = None) -> pd.DataFrame:
    """One row per sampled step in a turn: where (turn or bend, left or right), speed, the distance
    from the route and the offset toward the turn's inside, the route's, the plan's and the ego's
    curvature (signed toward the turn). `routes`: only these route ids (runs with traces of
    different routes compared on the same ones)."""
    _, run, records = load_run(folder)
    records = [r for r in records if routes is None or r.route_id in routes]
    rows = []
    for _, town, route, t in route_traces(folder, run, records):
        options, headings = road_options(route, town), np.unwrap(route.headings)
        xy = np.stack([t["x"], t["y"]], 1).astype(float)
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
    args = parser.parse_args()
    for folder in args.folders:
        samples = turn_samples(folder, set(args.routes) if args.routes else None)
        near = samples[samples.distance <= NEAR_ROUTE]
        print(f"{folder}: {len(near)} steps in turns within {NEAR_ROUTE} m of the route, "
              f"median speed {near.speed.median():.2f} m/s")
        print(by_speed(near).to_string(), "\n")
        print(f"offset toward the inside, all {len(samples)} steps in turns:")
        print(by_place(samples).to_string(), "\n")


if __name__ == "__main__":
    main()
