"""How much of its plan's curve the ego drives in turns, by speed: from the traces of finished runs.

    python benchmarks/turn_tracking.py runs/expert_waypoints_l6_s0 runs/lightfuser_lamps_l6_s0 ...

In every step inside a junction turn or a bend (the route's own curvature above 0.02 1/m), with the
ego moving above 0.5 m/s within 1.5 m of the route: the curvature of the circle from the ego through
its plan's 1-s point, the curvature the ego drove (heading change over distance, 0.4 s around the
step) and their ratio. Prints the medians per speed bin. TransFuser's controller steers in
proportion to the angle to a point 0.75 s of plan ahead, so at a lower speed the same curve asks
for less steering.
"""
from __future__ import annotations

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


def turn_samples(folder: str) -> pd.DataFrame:
    """One row per sampled step in a turn: speed, the route's, the plan's and the ego's curvature
    (signed toward the turn)."""
    _, run, records = load_run(folder)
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
            if np.linalg.norm(route.points[i] - xy[k]) > NEAR_ROUTE or not ("turn" in place or "bend" in place):
                continue
            sign = 1.0 if place.startswith("left") else -1.0
            lo, hi = max(i - 3, 0), min(i + 3, len(headings) - 1)
            k_route = sign * (headings[hi] - headings[lo]) / max(hi - lo, 1)
            if k_route < MIN_ROUTE_CURVATURE:
                continue
            aim = to_local(t["predicted"][k, 1:2].astype(float), xy[k], float(t["heading"][k]))[0]
            k_plan = sign * 2.0 * aim[1] / max(float(aim @ aim), 1e-6)
            travelled = float(np.linalg.norm(np.diff(xy[k - 2:k + 3], axis=0), axis=1).sum())
            k_ego = sign * (yaw[k + 2] - yaw[k - 2]) / max(travelled, 1e-3)
            rows.append((float(t["speed"][k]), k_route, k_plan, k_ego))
    return pd.DataFrame(rows, columns=["speed", "route", "plan", "ego"])


def by_speed(samples: pd.DataFrame) -> pd.DataFrame:
    """Medians per speed bin: samples, the plan's and the ego's curvature, and ego / plan."""
    s = samples.assign(ratio=samples.ego / samples.plan.clip(lower=1e-3),
                       speed_bin=pd.cut(samples.speed, SPEED_BINS))
    return s.groupby("speed_bin", observed=True).agg(samples=("speed", "size"), plan=("plan", "median"),
                                                     ego=("ego", "median"), ego_over_plan=("ratio", "median")).round(3)


def main() -> None:
    for folder in sys.argv[1:]:
        samples = turn_samples(folder)
        print(f"{folder}: {len(samples)} steps in turns, median speed {samples.speed.median():.2f} m/s")
        print(by_speed(samples).to_string(), "\n")


if __name__ == "__main__":
    main()
