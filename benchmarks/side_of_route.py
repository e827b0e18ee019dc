"""Where beside its route a learned driver collides with vehicles, against where it spends its moving
time: per kind of place (a bend, a turn, road) and side of the route (the ego's lateral offset from
the route's line, left +; out of its lane beyond 1.75 m), the moving seconds, the vehicle collisions
(at any speed: a standing ego hit counts, its standing time does not) and their rate per moving minute. Vehicle collisions cost the learned drivers the most score
(`benchmarks/infraction_costs.py`); this says whether the ones out of its lane are many because the
ego is often there or because being there is dangerous (in right-hand traffic, left of the route is
the oncoming lane).

    python benchmarks/side_of_route.py runs/transfuser_lamps_dagger2_l6_s0 [more runs ...] [--other vehicle]

Reads each folder's records and traces (no simulation); the collisions are the evaluation report's
(`drivebench.reports.collision`: its place and offset at the step of contact), the exposure samples
every 0.5 s above 0.5 m/s (`collision.moving_samples`), the places as the road-exit report names them.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from drivebench.reports.collision import DT, OFF_ROUTE, SAMPLE_EVERY, collisions_of, moving_samples  # noqa: E402
from drivebench.reports.road_exit import missing_traces, place_of, route_point, route_traces  # noqa: E402
from drivebench.reports.tables import load_run  # noqa: E402
from drivebench.routing.global_plan import road_options  # noqa: E402
from drivebench.scoring.records import RouteRecord  # noqa: E402

IN_LANE = 0.5   # [m] closer to the route's line than this the ego is on it
SIDES = ("right, out of lane", "right", "on the line", "left", "left, out of lane")


def side(offset: np.ndarray | float) -> np.ndarray:
    """The side of the route for lateral offsets (left +): SIDES' index, out of lane beyond OFF_ROUTE."""
    return np.digitize(offset, [-OFF_ROUTE, -IN_LANE, IN_LANE, OFF_ROUTE])


def exposure_frame(folder: str | Path, run: dict, records: list[RouteRecord]) -> pd.DataFrame:
    """One row per moving sample of every traced route: its place and side."""
    rows = []
    for _, town, route, trace in route_traces(folder, run, records):
        xy = np.stack([trace["x"], trace["y"]], 1).astype(float)
        completion = np.asarray(trace["route_completion"], float)
        options = road_options(route, town)
        for k in moving_samples(trace):
            i = route_point(route, xy[k], float(completion[k]))
            rows.append((place_of(town, route, options, i), float(route.lateral_offset(xy[k], i))))
    frame = pd.DataFrame(rows, columns=["place", "route_offset"])
    return frame.assign(side=[SIDES[s] for s in side(frame["route_offset"].to_numpy())])


def gathered(folders: list[str], other: str = "vehicle") -> tuple[pd.DataFrame, pd.DataFrame]:
    """(moving samples, collisions with `other`) of every run, each with its place and side; every
    route of a run must have its trace."""
    time, hits = [], []
    for folder in folders:
        _, run, records = load_run(folder)
        if message := missing_traces(folder, records):
            raise SystemExit(message)
        time.append(exposure_frame(folder, run, records))
        found = collisions_of(folder, run, records)
        hits.append(found[found["other"] == other])
    hits = pd.concat(hits)
    return pd.concat(time), hits.assign(side=[SIDES[s] for s in side(hits["route_offset"].to_numpy())])


def side_table(time: pd.DataFrame, hits: pd.DataFrame, by: list[str]) -> pd.DataFrame:
    """Moving seconds, collisions and their rate per moving minute grouped `by` (place, side), with
    each group's share of the time and of the collisions, and a total row."""
    seconds = time.groupby(by).size() * SAMPLE_EVERY * DT
    count = hits.groupby(by).size()
    table = pd.DataFrame({"moving s": seconds, "collisions": count}).fillna(0.0)
    total = table.sum()
    table.loc[("all",) * len(by) if len(by) > 1 else "all", :] = total.values
    table["share of time"] = table["moving s"] / total["moving s"]
    table["share of collisions"] = table["collisions"] / max(total["collisions"], 1)
    table["per minute"] = table["collisions"] / (table["moving s"] / 60.0).where(table["moving s"] > 0)
    return table.astype({"collisions": int}).round(3)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folders", nargs="+", help="evaluation folders with traces (the same driver's seeds)")
    parser.add_argument("--other", default="vehicle", choices=("vehicle", "pedestrian", "layout"))
    args = parser.parse_args()
    pd.set_option("display.width", 200)
    time, hits = gathered(args.folders, args.other)
    print(side_table(time, hits, ["side"]).reindex([*SIDES, "all"]).to_string())
    table = side_table(time, hits, ["place", "side"])
    print()
    print(table[table["moving s"] > 0].to_string())


if __name__ == "__main__":
    main()
