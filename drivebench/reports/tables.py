"""Text tables of a results folder: summary rows (DS, RC, IS, per-km) and the per-route table."""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from drivebench.runner.evaluate import RUN_FILE, read_run
from drivebench.scoring.records import LABELS, RouteRecord, read_json
from drivebench.scoring.statistics import route_frame, spread


# short column names of the infraction counts, for every table that prints them
INFRACTION_SHORT = {"collisions_pedestrian": "ped", "collisions_vehicle": "veh", "collisions_layout": "lay",
                    "red_light": "red", "stop_infraction": "stop", "route_dev": "dev", "route_timeout": "tout",
                    "vehicle_blocked": "blk"}


def load_run(path: str | Path) -> tuple[dict, dict, list[RouteRecord]]:
    """(results JSON, run.json, records) of a results folder or of its results.json path."""
    path = Path(path)
    if path.is_file() and path.name == "results.json":
        folder = path.parent
    elif path.is_dir():
        folder = path
    else:
        raise FileNotFoundError(f"{path}: no such results folder; pass the --out folder of `drivebench evaluate`")
    results_file = folder / "results.json"
    if not results_file.exists():
        raise FileNotFoundError(f"{folder}: no results.json, so no run; pass the --out folder of "
                                "`drivebench evaluate`")
    results = read_json(results_file)
    run = read_run(folder / RUN_FILE) if (folder / RUN_FILE).exists() else {}
    records = [RouteRecord.from_json(read_json(p)) for p in sorted((folder / "records").glob("*.json"))]
    return results, run, sorted(records, key=lambda r: r.index)


def summary_rows(results: dict) -> pd.DataFrame:
    return pd.DataFrame({"metric": LABELS, "value": results["values"]})


def summary_text(results: dict, run: dict, records: list[RouteRecord]) -> str:
    lines = [f"agent {run.get('agent', '?')} ({'privileged' if run.get('privileged') else 'sensors only'}) on "
             f"{run.get('suite', '?')}: {results['entry_status']}, {results['_checkpoint']['progress'][0]}/"
             f"{results['_checkpoint']['progress'][1]} routes"]
    s = spread(records, results["_checkpoint"]["progress"][1], run.get("repetitions", 1))
    for name in ("DS", "RC", "IS"):
        x = s[name]
        missing = x["jobs"] - x["finished"]
        lines.append(f"{name}: {x['mean']:.3f} +- {x['std_routes']:.3f} across {x['jobs']} routes"
                     + (f", +- {x['std_repetitions']:.3f} across {x['repetitions']} repetitions"
                        if x["repetitions"] > 1 else "")
                     + (f" ({missing} not run count 0, as in the leaderboard's global record; "
                        f"{x['finished_mean']:.3f} over the {x['finished']} finished)" if missing else ""))
    lines.append(summary_rows(results).to_string(index=False))
    return "\n".join(lines)


def per_route_text(records: list[RouteRecord]) -> str:
    frame = route_frame(records)
    if frame.empty:
        return "(no finished routes)"
    keep = ["route", "repetition", "town", "weather", "daylight", "status", "DS", "RC", "IS", "length_m",
            "duration_game_s", "collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light",
            "stop_infraction", "outside_pct", "route_dev", "route_timeout", "vehicle_blocked"]
    short = {**INFRACTION_SHORT, "outside_pct": "off%", "duration_game_s": "game_s", "repetition": "rep"}
    return frame[keep].rename(columns=short).to_string(index=False)


def markdown_table(frame: pd.DataFrame) -> str:
    cols = list(frame.columns)
    lines = ["| " + " | ".join(cols) + " |", "| " + " | ".join("---" for _ in cols) + " |"]
    lines += ["| " + " | ".join(str(v) for v in row) + " |" for row in frame.itertuples(index=False)]
    return "\n".join(lines)
