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


def spread(records: list[RouteRecord], total_jobs: int, repetitions: int = 1) -> dict:
    """DS/RC/IS over every job of the run, as the leaderboard's global record counts them (a job
    that never ran counts 0): the mean, its std across routes over the same jobs, the std of the
    per-repetition means; and, apart, the mean over the finished jobs only."""
    out = {}
    total, reps = max(total_jobs, len(records), 1), max(repetitions, 1)
    for name, get in (("DS", lambda r: r.score_composed), ("RC", lambda r: r.score_route),
                      ("IS", lambda r: r.score_penalty)):
        finished = np.array([get(r) for r in records], dtype=float)
        values = np.concatenate([finished, np.zeros(total - len(records))])
        per_rep = [sum(get(r) for r in records if r.repetition == k) / max(total // reps, 1) for k in range(reps)]
        out[name] = {"mean": float(values.mean()), "std_routes": float(values.std()),
                     "std_repetitions": float(np.std(per_rep)) if reps > 1 else 0.0, "repetitions": reps,
                     "jobs": total, "finished": len(records),
                     "finished_mean": float(finished.mean()) if len(finished) else 0.0}
    return out
