"""`drivebench compare A B ...`: per-route DS/RC/IS and infraction counts side by side, then summaries."""
from __future__ import annotations

from typing import Callable

import pandas as pd

from drivebench.reports.collision import collision_counts, collisions_of, exposure, lane_time_of
from drivebench.reports.road_exit import exit_counts, road_exits_of
from drivebench.reports.route_end import cause_counts, route_ends_of
from drivebench.reports.scenario_table import compare_scenarios
from drivebench.reports.tables import INFRACTION_SHORT, load_run
from drivebench.scoring.records import LABELS
from drivebench.scoring.statistics import route_frame

COUNTS = INFRACTION_SHORT


def compare(folders: list[str], png: str | None = None) -> str:
    """The comparison as text; with `png` a folder, also the runs' scenario heat maps there."""
    names = [chr(ord("A") + k) for k in range(len(folders))]
    frames, summaries, runs, ends, exits, hits, lanes = [], [], {}, {}, {}, {}, {}
    for name, folder in zip(names, folders):
        results, run, records = load_run(folder)
        runs[name] = records
        ends[name] = route_ends_of(folder, records)
        exits[name] = road_exits_of(folder, run, records)
        hits[name] = collisions_of(folder, run, records)
        lanes[name] = lane_time_of(folder, run, records)
        f = route_frame(records)
        if f.empty:
            f = pd.DataFrame(columns=["route", "repetition", "town", "DS", "RC", "IS"] + list(COUNTS))
        f = f[["route", "repetition", "town", "DS", "RC", "IS"] + list(COUNTS)].rename(columns=COUNTS)
        frames.append(f.set_index(["route", "repetition", "town"]).add_prefix(f"{name}."))
        summaries.append(pd.Series(results["values"], index=LABELS, name=name))
    table = pd.concat(frames, axis=1)
    for name in names[1:]:
        for col in ("DS", "RC", "IS") + tuple(COUNTS.values()):
            table[f"{name}-A.{col}"] = pd.to_numeric(table[f"{name}.{col}"]) - pd.to_numeric(table[f"A.{col}"])
    legend = "\n".join(f"{n}: {f}" for n, f in zip(names, folders))
    scenarios = compare_scenarios(runs) if any(r.scenarios for recs in runs.values() for r in recs) else ""
    summary = pd.concat(summaries, axis=1)
    for name in names[1:]:
        summary[f"{name}-A"] = (summary[name].astype(float) - summary["A"].astype(float)).map(lambda v: f"{v:+.3f}")
    out = f"{legend}\n\n{table.reset_index().to_string(index=False)}\n\n{summary.to_string()}"
    if png:
        from drivebench.reports.plots import write_scenario_comparison
        out += "".join(f"\nwrote {p}" for p in write_scenario_comparison(runs, png))
    out += f"\n\nscenarios (infractions within 15 s of the trigger):\n{scenarios}" if scenarios else ""
    return (out + ends_side_by_side(ends) + exits_side_by_side(exits) + collisions_side_by_side(hits)
            + exposure_side_by_side(hits, lanes))


def side_by_side(counts: dict[str, pd.Series | None]) -> pd.DataFrame:
    """Counts per key, a column per run: 0 where a run has none of a key, "-" where it has no data."""
    table = pd.DataFrame({n: c for n, c in counts.items() if c is not None}, dtype=float).fillna(0).astype(int)
    for name, c in counts.items():
        if c is None:
            table[name] = "-"
        elif name not in table:
            table[name] = 0
    return table[list(counts)].reset_index()


def counted_side_by_side(frames: dict[str, pd.DataFrame | None], count: Callable[[list[pd.DataFrame]], pd.DataFrame],
                         keys: list[str], column: str, heading: str) -> str:
    """One report table counted per `keys`, a column per run ("-": a run with neither traces nor the
    committed CSV; "" when no run has either), under `heading`."""
    if all(frame is None for frame in frames.values()):
        return ""
    table = side_by_side({name: None if frame is None else count([frame]).set_index(keys)[column]
                          for name, frame in frames.items()})
    return f"\n\n{heading}:\n{table.to_string(index=False)}"


def ends_side_by_side(ends: dict[str, pd.DataFrame | None]) -> str:
    """Blocked and timed-out routes per cause of their last stand."""
    return counted_side_by_side(ends, cause_counts, ["status", "cause"], "routes",
                                "how the blocked and timed-out routes ended (last stand, from the traces; -: a run "
                                "with neither traces nor route_ends.csv)")


def exits_side_by_side(exits: dict[str, pd.DataFrame | None]) -> str:
    """Road exits per (place, side)."""
    return counted_side_by_side(exits, exit_counts, ["place", "side"], "exits",
                                "where the ego left the road (from the traces and the route's map; -: a run with "
                                "neither traces nor road_exits.csv)")


def collisions_side_by_side(hits: dict[str, pd.DataFrame | None]) -> str:
    """Collisions per (other, where, by)."""
    return counted_side_by_side(hits, collision_counts, ["other", "where", "by"], "collisions",
                                "who ran into whom (the counted collisions, from the traces; where: the other around "
                                "the ego, by: who closed the gap; -: a run with neither traces nor collisions.csv)")


def exposure_side_by_side(hits: dict[str, pd.DataFrame | None], lanes: dict[str, pd.DataFrame | None]) -> str:
    """Where the collisions happened (off the route, on a sidewalk) beside the time spent there, a
    column per run ("-": a run without the tables; "" when no run has them)."""
    columns = {name: exposure(hits[name], lanes[name]) for name in hits
               if hits[name] is not None and lanes.get(name) is not None}
    if not columns:
        return ""
    found = {k for c in columns.values() for k in c.index}
    times = [k for k in ("moving (s)", "off its route (s)", "on a sidewalk (s)") if k in found]
    rows = times + sorted(found - set(times))

    def cell(column: pd.Series, row: str) -> str:
        if row in column:
            return f"{round(float(column[row]), 1):g}"
        knows_sidewalk = "on a sidewalk (s)" in column
        return "-" if "sidewalk" in row and not knows_sidewalk else "0"     # an older table / none of a kind
    table = pd.DataFrame({name: [cell(columns[name], r) if name in columns else "-" for r in rows]
                          for name in hits}, index=rows)
    return ("\n\nwhere the collisions happened, beside the moving time spent there (off its route: more than "
            f"1.75 m from it; -: a run without collisions.csv and lane_time.csv):\n{table.to_string()}")
