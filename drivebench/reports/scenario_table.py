"""Scenario type x infraction: how often each scenario type was met, triggered, and which infractions
fell within its window, across the routes of one run or side by side across runs."""
from __future__ import annotations

import pandas as pd

from drivebench.reports.tables import INFRACTION_SHORT
from drivebench.scoring.records import RouteRecord

SHORT = {**INFRACTION_SHORT, "outside_route_lanes": "off"}


def scenario_table(records: list[RouteRecord]) -> pd.DataFrame:
    """One row per scenario type: met, triggered, with any infraction, and a count per infraction key."""
    rows = []
    for r in records:
        for sc in r.scenarios:
            row = {"type": sc["type"], "met": 1, "triggered": int(sc.get("triggered_at") is not None),
                   "with_infraction": int(bool(sc.get("infractions")))}
            for key in sc.get("infractions", []):
                row[SHORT.get(key, key)] = row.get(SHORT.get(key, key), 0) + 1
            rows.append(row)
    if not rows:
        return pd.DataFrame()
    frame = pd.DataFrame(rows).fillna(0).groupby("type").sum()
    order = sorted(frame.index, key=lambda t: int(t[len("Scenario"):]) if t[len("Scenario"):].isdigit() else 99)
    return frame.loc[order].astype(int)


def scenario_text(records: list[RouteRecord]) -> str:
    table = scenario_table(records)
    if table.empty:
        return "(no scenarios: the run drove with --scenarios none)"
    return "scenarios (infractions within 15 s of the trigger):\n" + table.reset_index().to_string(index=False)


def compare_scenarios(runs: dict[str, list[RouteRecord]]) -> str:
    """The scenario tables of several runs side by side, columns prefixed by run name."""
    tables = [scenario_table(recs).add_prefix(f"{name}.") for name, recs in runs.items()]
    tables = [t for t in tables if not t.empty]
    if not tables:
        return "(no scenarios in these runs)"
    return pd.concat(tables, axis=1).fillna(0).astype(int).reset_index().to_string(index=False)
