"""Scenario type x infraction: how often each scenario type was met, triggered, and which infractions
fell within its window, across the routes of one run or side by side across runs."""
from __future__ import annotations

import pandas as pd

from drivebench.reports.tables import INFRACTION_SHORT
from drivebench.scoring.records import RouteRecord

SHORT = {**INFRACTION_SHORT, "outside_route_lanes": "off"}
COUNTS = ("met", "triggered", "with_infraction")


def column_order(columns, every_kind: bool = False) -> list[str]:
    """The counts first, then the infraction columns in SHORT's order, then any other key sorted: one
    order for every run, so that two runs' tables read column for column. every_kind: every infraction
    column, present or not (a heat map's fixed grid)."""
    known = [c for c in (*COUNTS, *SHORT.values()) if c in columns or (every_kind and c in SHORT.values())]
    return known + sorted(c for c in columns if c not in known)


def type_order(types) -> list[str]:
    """Scenario1, Scenario2, ..., Scenario10 by number, not as strings; other names last."""
    return sorted(types, key=lambda t: int(t[len("Scenario"):]) if t[len("Scenario"):].isdigit() else 99)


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
    return summed([pd.DataFrame(rows).fillna(0).groupby("type").sum()])


def summed(tables: list[pd.DataFrame]) -> pd.DataFrame:
    """Scenario tables (of several seeds of one run, or one run's rows grouped by type) added up,
    in the canonical row and column order."""
    kept = [t for t in tables if not t.empty]
    if not kept:
        return pd.DataFrame()
    total = pd.concat(kept).fillna(0).groupby(level=0).sum()
    return total.loc[type_order(total.index), column_order(total.columns)].astype(int)


def side_by_side(tables: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Several runs' scenario tables in one frame, each run's columns prefixed by its name. Every run
    gets the same columns in the same order (a kind one run never had reads 0), so A.ped sits under
    the same heading as B.ped."""
    tables = {name: t for name, t in tables.items() if not t.empty}
    if not tables:
        return pd.DataFrame()
    columns = column_order(set().union(*(t.columns for t in tables.values())))
    types = type_order(set().union(*(t.index for t in tables.values())))
    aligned = [t.reindex(index=types, columns=columns, fill_value=0).add_prefix(f"{name}.")
               for name, t in tables.items()]
    return pd.concat(aligned, axis=1).astype(int).rename_axis("type")


def scenario_text(records: list[RouteRecord]) -> str:
    table = scenario_table(records)
    if table.empty:
        return "(no scenarios: the run drove with --scenarios none)"
    return "scenarios (infractions within 15 s of the trigger):\n" + table.reset_index().to_string(index=False)


def compare_scenarios(runs: dict[str, list[RouteRecord]]) -> str:
    """The scenario tables of several runs side by side, columns prefixed by run name."""
    table = side_by_side({name: scenario_table(recs) for name, recs in runs.items()})
    if table.empty:
        return "(no scenarios in these runs)"
    return table.reset_index().to_string(index=False)
