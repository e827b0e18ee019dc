"""Summary statistics of a run: per-route table, mean +- std across routes and repetitions."""
from __future__ import annotations

import numpy as np
import pandas as pd

from drivebench.scoring.criteria import INFRACTION_KEYS
from drivebench.scoring.records import RouteRecord


def route_frame(records: list[RouteRecord]) -> pd.DataFrame:
    """One row per (route, repetition): the per-route CSV."""
    rows = []
    for r in sorted(records, key=lambda r: r.index):
        row = {"route": r.route_id, "repetition": r.repetition, "seed": r.seed, "town": r.town,
               "weather": r.weather, "daylight": r.daylight, "status": r.status,
               "DS": round(r.score_composed, 3), "RC": round(r.score_route, 3), "IS": round(r.score_penalty, 4),
               "length_m": round(r.route_length, 1), "km_driven": round(r.km_driven, 4),
               "duration_game_s": round(r.duration_game, 1), "duration_system_s": round(r.duration_system, 1),
               "outside_pct": round(r.outside_percentage, 2), "clipped_controls": r.clipped_controls}
        row.update({k: r.count(k) for k in INFRACTION_KEYS})
        rows.append(row)
    return pd.DataFrame(rows)


def spread(records: list[RouteRecord], total_per_rep: int) -> dict:
    """DS/RC/IS means with std across routes and across repetitions (per-repetition means)."""
    out = {}
    reps = sorted({r.repetition for r in records})
    for name, get in (("DS", lambda r: r.score_composed), ("RC", lambda r: r.score_route),
                      ("IS", lambda r: r.score_penalty)):
        values = np.array([get(r) for r in records])
        per_rep = [sum(get(r) for r in records if r.repetition == k) / max(total_per_rep, 1) for k in reps]
        out[name] = {"mean": float(np.mean(per_rep)) if per_rep else 0.0,
                     "std_routes": float(values.std()) if len(values) else 0.0,
                     "std_repetitions": float(np.std(per_rep)) if len(per_rep) > 1 else 0.0,
                     "repetitions": len(reps)}
    return out
