"""Text tables of a results folder: summary rows (DS, RC, IS, per-km) and the per-route table."""
from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from drivebench.scoring.records import LABELS, RouteRecord
from drivebench.scoring.statistics import route_frame, spread


def load_run(path: str | Path) -> tuple[dict, dict, list[RouteRecord]]:
    """(results JSON, run.json, records) of a results folder or of a results.json path."""
    path = Path(path)
    folder = path if path.is_dir() else path.parent
    results_file = folder / "results.json"
    if not results_file.exists():
        raise FileNotFoundError(f"{folder}: no results.json; pass the --out folder of `drivebench evaluate`")
    results = json.loads(results_file.read_text())
    run = json.loads((folder / "run.json").read_text()) if (folder / "run.json").exists() else {}
    records = [RouteRecord.from_json(json.loads(p.read_text())) for p in sorted((folder / "records").glob("*.json"))]
    return results, run, sorted(records, key=lambda r: r.index)


def summary_rows(results: dict) -> pd.DataFrame:
    return pd.DataFrame({"metric": LABELS, "value": results["values"]})


def summary_text(results: dict, run: dict, records: list[RouteRecord]) -> str:
    lines = [f"agent {run.get('agent', '?')} ({'privileged' if run.get('privileged') else 'sensors only'}) on "
             f"{run.get('suite', '?')}: {results['entry_status']}, {results['_checkpoint']['progress'][0]}/"
             f"{results['_checkpoint']['progress'][1]} routes"]
    reps = max(run.get("repetitions", 1), 1)
    routes_per_rep = len(run["jobs"]) // reps if run.get("jobs") else len({r.route_id for r in records})
    s = spread(records, max(routes_per_rep, 1))
    for name in ("DS", "RC", "IS"):
        x = s[name]
        lines.append(f"{name}: {x['mean']:.3f} +- {x['std_routes']:.3f} across routes"
                     + (f", +- {x['std_repetitions']:.3f} across {x['repetitions']} repetitions"
                        if x["repetitions"] > 1 else ""))
    lines.append(summary_rows(results).to_string(index=False))
    return "\n".join(lines)


def per_route_text(records: list[RouteRecord]) -> str:
    frame = route_frame(records)
    if frame.empty:
        return "(no finished routes)"
    keep = ["route", "repetition", "town", "weather", "daylight", "status", "DS", "RC", "IS", "length_m",
            "duration_game_s", "collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light",
            "stop_infraction", "outside_pct", "route_dev", "route_timeout", "vehicle_blocked"]
    short = {"collisions_pedestrian": "ped", "collisions_vehicle": "veh", "collisions_layout": "lay",
             "red_light": "red", "stop_infraction": "stop", "outside_pct": "off%", "route_dev": "dev",
             "route_timeout": "tout", "vehicle_blocked": "blk", "duration_game_s": "game_s", "repetition": "rep"}
    return frame[keep].rename(columns=short).to_string(index=False)


def markdown_table(frame: pd.DataFrame) -> str:
    cols = list(frame.columns)
    lines = ["| " + " | ".join(cols) + " |", "| " + " | ".join("---" for _ in cols) + " |"]
    lines += ["| " + " | ".join(str(v) for v in row) + " |" for row in frame.itertuples(index=False)]
    return "\n".join(lines)
