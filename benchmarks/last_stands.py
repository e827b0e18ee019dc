"""Where a learned driver's blocked routes end, and what its plan asked for there: for each route the
leaderboard ends as blocked (180 s below 0.1 m/s), the place its last stand began (a junction's turn, a
bend, straight on through a junction, road), the ego's offset from its route there, the route
completion, the speed its plan asked for through the stand and the share of the stand the agent read
its plan as a stop, beside the stand's cause as `route_ends.csv` gives it (braking: standing by its own
choice touching nothing; pushing against X; ...).

    python benchmarks/last_stands.py runs/latefusion_lamps_l6_s0 runs/transfuser_lamps_c2_l6_s0

A stand the plan asks for on open road, in the ego's lane, is a false stop (or a hazard the driver sees
and the trace does not name); one that begins beside the route or in a turn is a driver that lost its
line and stopped. `benchmarks/why_stopped.py` replays a route with the expert for its verdict; this
reads the traces only, so it runs in seconds on a busy machine.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from drivebench.reports.collision import OFF_ROUTE, plan_at  # noqa: E402
from drivebench.reports.road_exit import missing_traces, place_of, route_point, route_traces  # noqa: E402
from drivebench.reports.route_end import BLOCKED, last_stand, stand_start  # noqa: E402
from drivebench.reports.tables import load_run  # noqa: E402
from drivebench.routing.global_plan import road_options  # noqa: E402


def plan_through(trace: dict, first: int) -> tuple[float, float]:
    """(median planned speed [m/s], share of steps read as a stop) from step `first` to the end; NaNs
    where the trace holds no plan."""
    plans = [p for p in (plan_at(trace, s) for s in range(first, len(trace["speed"]))) if p is not None]
    if not plans:
        return float("nan"), float("nan")
    return float(np.median([p[0] for p in plans])), float(np.mean([p[1] for p in plans]))


def stand_rows(folder: str | Path) -> pd.DataFrame:
    """One row per blocked route with a trace in `folder`: where its last stand began and what the plan said."""
    _, run, records = load_run(folder)
    if message := missing_traces(folder, records):
        raise SystemExit(message)
    rows = []
    blocked = [r for r in records if r.status == BLOCKED]
    for r, town, route, trace in route_traces(folder, run, blocked):
        speed = np.asarray(trace["speed"], float)
        first = min(stand_start(speed), len(speed) - 1)
        xy = np.array([trace["x"][first], trace["y"][first]], float)
        completion = float(trace["route_completion"][first])
        i = route_point(route, xy, completion)
        plan_speed, plan_stop = plan_through(trace, first)
        rows.append({"route": r.route_id, "rep": r.repetition, "cause": last_stand(trace).cause,
                     "place": place_of(town, route, road_options(route, town), i),
                     "offset_m": round(float(route.lateral_offset(xy, i)), 2), "completion": round(completion, 1),
                     "plan_speed": round(plan_speed, 2), "plan_stop": round(plan_stop, 2)})
    return pd.DataFrame(rows, columns=["route", "rep", "cause", "place", "offset_m", "completion", "plan_speed",
                                       "plan_stop"])


def summary(rows: pd.DataFrame) -> pd.DataFrame:
    """Per cause: blocked routes, how many began out of the ego's lane (|offset| > OFF_ROUTE) and in a
    junction's turn, the median |offset| and the plan's median speed and stop share."""
    g = rows.assign(off=rows["offset_m"].abs() > OFF_ROUTE, turn=rows["place"].str.endswith("turn"),
                    abs_offset=rows["offset_m"].abs()).groupby("cause")
    return pd.DataFrame({"routes": g.size(), "out of lane": g["off"].sum(), "in a turn": g["turn"].sum(),
                         "median |offset| m": g["abs_offset"].median().round(2),
                         "plan speed m/s": g["plan_speed"].median().round(2), "plan stop": g["plan_stop"].mean().round(2)})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folders", nargs="+", help="evaluation folders with traces")
    args = parser.parse_args()
    pd.set_option("display.width", 200)
    for folder in args.folders:
        rows = stand_rows(folder)
        print(f"{Path(folder).name}: {len(rows)} blocked routes\n{rows.to_string(index=False)}\n")
        if len(rows):
            print(summary(rows).to_string(), "\n")


if __name__ == "__main__":
    main()
