"""`drivebench compare A B ...`: per-route DS/RC/IS and infraction counts side by side, then summaries."""
from __future__ import annotations

import pandas as pd

from drivebench.reports.scenario_table import compare_scenarios
from drivebench.reports.tables import INFRACTION_SHORT, load_run
from drivebench.scoring.records import LABELS
from drivebench.scoring.statistics import route_frame

COUNTS = INFRACTION_SHORT


def compare(folders: list[str], png: str | None = None) -> str:
    """The comparison as text; with `png` a folder, also the runs' scenario heat maps there."""
    names = [chr(ord("A") + k) for k in range(len(folders))]
    frames, summaries, runs = [], [], {}
    for name, folder in zip(names, folders):
        results, _, records = load_run(folder)
        runs[name] = records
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
    return out + (f"\n\nscenarios (infractions within 15 s of the trigger):\n{scenarios}" if scenarios else "")
