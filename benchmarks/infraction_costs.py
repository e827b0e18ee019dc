"""What each infraction type costs a run's driving score: the DS the run would have had with that
type forgiven (its coefficient 1, or no time off the route lanes), every route's completion as it was
driven. DS = mean over routes of RC x IS and IS is a product of one coefficient per event, so the
gain of forgiving a type is where the score goes, type by type; `RC only` forgives every infraction
(mean RC) and `IS only` completes every route with the IS it drove (100 x mean IS): the two sides
of the product.

    python benchmarks/infraction_costs.py docs/results/transfuser_lamps_dagger2_l6_s0 [--creep runs/...]

A lower bound on what the type costs, not a prediction: a driver without those infractions would
also drive on from where it was blocked or timed out, and would meet others. `--creep FOLDER...`
(evaluation folders with traces) adds `red creep`: only the red lights that TransFuser's stuck creep
carried the ego over (`benchmarks/light_crossings.py`) forgiven, a red-light event per such crossing.
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from light_crossings import crossings  # noqa: E402
from drivebench.reports.road_exit import missing_traces  # noqa: E402
from drivebench.reports.tables import load_run  # noqa: E402
from drivebench.runner.trace import load_trace, trace_file  # noqa: E402
from drivebench.scoring.penalties import Penalties, penalties  # noqa: E402
from drivebench.scoring.records import RouteRecord, global_record, infraction_score, infractions_from_json  # noqa: E402

PENALISED = ("collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light", "stop_infraction",
             "outside_route_lanes")
SHORT = {"collisions_pedestrian": "Ped", "collisions_vehicle": "Veh", "collisions_layout": "Lay",
         "red_light": "Red", "stop_infraction": "Stop", "outside_route_lanes": "Off"}


def forgiven_is(rec: RouteRecord, p: Penalties, forgive: str | None = None, fewer_red: int = 0) -> float:
    """The route's IS with every `forgive` event counted at coefficient 1 (`outside_route_lanes`: no
    time off the lanes) and `fewer_red` of its red-light events left out (which ones does not matter:
    each multiplies by the same coefficient)."""
    found = infractions_from_json(rec.infractions)
    if fewer_red:
        reds = [i for i, inf in enumerate(found) if inf.key == "red_light"][:fewer_red]
        found = [inf for i, inf in enumerate(found) if i not in reds]
    outside = 0.0 if forgive == "outside_route_lanes" else rec.outside_percentage
    if forgive and forgive != "outside_route_lanes":
        p = replace(p, **{forgive: 1.0})
    return infraction_score(found, outside, p)


def driving_score(records: list[RouteRecord], total: int, scores: list[float]) -> float:
    """The leaderboard's DS of these routes with these IS (a route that never ran counts 0): the global
    record's own mean, on the records with their IS replaced."""
    redone = [replace(r, score_penalty=s) for r, s in zip(records, scores)]
    return global_record(redone, total)["scores"]["score_composed"]


def creep_reds(folder: str | Path, records: list[RouteRecord]) -> dict[str, int]:
    """Per route (`route_id/repetition`): the red lights the stuck creep carried the ego over."""
    if message := missing_traces(folder, records):
        raise SystemExit(message)
    counts = {}
    for r in records:
        rows = crossings(load_trace(trace_file(folder, r.route_id, r.repetition)))
        counts[route_key(r)] = sum(row["state"] == "red" and row["entry"] == "creep" for row in rows)
    return counts


def run_costs(folder: str | Path, creep: bool = False) -> dict:
    """DS as driven and the DS gained by forgiving each type, on one evaluation folder (`creep`: also
    only the creep's red lights, from the folder's traces)."""
    _, run, records = load_run(folder)
    p, total = penalties(run["penalties"]), int(run["all_jobs"])
    driven = driving_score(records, total, [r.score_penalty for r in records])
    row = {"run": Path(folder).name, "DS": round(driven, 2),
           "RC only": round(sum(r.score_route for r in records) / max(total, 1), 2),
           "IS only": round(100.0 * sum(r.score_penalty for r in records) / max(total, 1), 2)}
    for key in PENALISED:
        forgiven = driving_score(records, total, [forgiven_is(r, p, key) for r in records])
        row[f"+{SHORT[key]}"] = round(forgiven - driven, 2)
    if creep:
        reds = creep_reds(folder, records)
        forgiven = driving_score(records, total, [forgiven_is(r, p, fewer_red=reds[route_key(r)]) for r in records])
        row["+red creep"] = round(forgiven - driven, 2)
    return row


def route_key(rec: RouteRecord) -> str:
    return f"{rec.route_id}/{rec.repetition}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folders", nargs="+", help="evaluation folders (records and run.json)")
    parser.add_argument("--creep", action="store_true",
                        help="also forgive only the creep's red lights (the folders must hold traces)")
    args = parser.parse_args()
    pd.set_option("display.width", 250)
    rows = [run_costs(folder, args.creep) for folder in args.folders]
    print(pd.DataFrame(rows).to_string(index=False))


if __name__ == "__main__":
    main()
