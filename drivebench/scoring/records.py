"""Route records and the leaderboard-1.0 checkpoint JSON, key for key.

Layout (sorted keys, indent 4) as in ../shared/reference/data/autopilot_longest6.json:
{"_checkpoint": {"global_record", "progress": [done, total], "records": [...]},
 "entry_status", "eligible", "labels", "sensors", "values"}.
"""
from __future__ import annotations

import json
import os
import shutil
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from drivebench.scoring.criteria import INFRACTION_KEYS, Infraction
from drivebench.scoring.penalties import Penalties

STATUS_COMPLETED = "Completed"
STATUS_FAILED = "Failed"
STATUS_AGENT_CRASHED = "Failed - Agent crashed"
STATUS_SIM_CRASHED = "Failed - Simulation crashed"

LABELS = ["Avg. driving score", "Avg. route completion", "Avg. infraction penalty", "Collisions with pedestrians",
          "Collisions with vehicles", "Collisions with layout", "Red lights infractions", "Stop sign infractions",
          "Off-road infractions", "Route deviations", "Route timeouts", "Agent blocked"]
VALUE_KEYS = ["collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light", "stop_infraction",
              "outside_route_lanes", "route_dev", "route_timeout", "vehicle_blocked"]


@dataclass
class RouteRecord:
    """The outcome of one (route, repetition)."""
    route_id: str
    index: int                      # position in the run's job list
    repetition: int
    seed: int
    town: str
    weather: str
    daylight: str
    status: str
    route_length: float             # [m] leaderboard length (sparse waypoints)
    score_route: float              # RC
    score_penalty: float            # IS
    duration_game: float            # [s] simulated
    duration_system: float          # [s] wall
    infractions: list[dict] = field(default_factory=list)  # {key, message, position, time}
    outside_percentage: float = 0.0
    clipped_controls: int = 0
    message: str = ""               # what went wrong (crashes)
    scenarios: list[dict] = field(default_factory=list)  # met: {id, type, x, y, triggered_at, adversary, infractions}

    @property
    def score_composed(self) -> float:
        return max(self.score_route * self.score_penalty, 0.0)

    @property
    def km_driven(self) -> float:
        return self.score_route / 100.0 * self.route_length / 1000.0

    def count(self, key: str) -> int:
        return sum(1 for i in self.infractions if i["key"] == key)

    def to_leaderboard(self) -> dict:
        return {"index": self.index, "route_id": f"RouteScenario_{self.route_id}", "status": self.status,
                "infractions": {k: [i["message"] for i in self.infractions if i["key"] == k] for k in INFRACTION_KEYS},
                "scores": {"score_route": self.score_route, "score_penalty": self.score_penalty,
                           "score_composed": self.score_composed},
                "meta": {"route_length": self.route_length, "duration_game": self.duration_game,
                         "duration_system": self.duration_system}}

    def to_json(self) -> dict:
        return asdict(self)

    @classmethod
    def from_json(cls, data: dict) -> "RouteRecord":
        return cls(**data)


SCENARIO_WINDOW = 15.0  # [s] after a scenario's trigger in which an infraction counts as the scenario's


def scenario_outcomes(scenarios: list[dict], infractions: list[dict]) -> list[dict]:
    """Each met scenario with the infraction keys that fell within its window (trigger to +15 s)."""
    out = []
    for sc in scenarios:
        t0 = sc.get("triggered_at")
        hit = [] if t0 is None else [i["key"] for i in infractions if t0 <= i["time"] <= t0 + SCENARIO_WINDOW]
        out.append({**sc, "infractions": hit})
    return out


def infraction_json(inf: Infraction) -> dict:
    """An infraction as a record stores it."""
    return {"key": inf.key, "message": inf.message, "position": [float(inf.position[0]), float(inf.position[1])],
            "time": float(inf.time)}


def infractions_from_json(items: list[dict]) -> list[Infraction]:
    """Infractions as the criteria found them, from `infraction_json`'s form (a record's, a heartbeat's)."""
    return [Infraction(i["key"], i["message"], tuple(i["position"]), i["time"]) for i in items]


def infraction_score(infractions: list[Infraction], outside_percentage: float, p: Penalties) -> float:
    """IS = product of one coefficient per event, times (1 - off-route percentage / 100)."""
    score = 1.0
    for inf in infractions:
        if inf.key != "outside_route_lanes":
            score *= p.coefficient(inf.key)
    return score * (1.0 - outside_percentage / 100.0)


def route_status(completed: bool, failure: str | None) -> str:
    if failure:
        return f"{STATUS_FAILED} - {failure}"
    return STATUS_COMPLETED if completed else STATUS_FAILED


def global_record(records: list[RouteRecord], total_jobs: int) -> dict:
    """Means over every job of the run (a job that never ran counts 0) and infractions per km."""
    n = max(total_jobs, 1)
    ds = sum(r.score_composed for r in records) / n
    rc = sum(r.score_route for r in records) / n
    is_ = sum(r.score_penalty for r in records) / n  # a missing route contributes 0
    km = sum(r.km_driven for r in records)
    per_km = {}
    for key in INFRACTION_KEYS:
        if key == "outside_route_lanes":  # reported as % of the distance driven
            off = sum(r.outside_percentage / 100.0 * r.km_driven for r in records)
            per_km[key] = 100.0 * off / km if km > 0 else 0.0
        else:
            per_km[key] = sum(r.count(key) for r in records) / km if km > 0 else 0.0
    all_done = len(records) == total_jobs and all(r.status == STATUS_COMPLETED for r in records)
    return {"index": -1, "route_id": -1, "status": STATUS_COMPLETED if all_done else STATUS_FAILED,
            "infractions": per_km,
            "scores": {"score_composed": ds, "score_route": rc, "score_penalty": is_},
            "meta": {"exceptions": [[f"RouteScenario_{r.route_id}", r.index, r.status] for r in records]}}


def checkpoint(records: list[RouteRecord], total_jobs: int, sensors: list[str], privileged: bool) -> dict:
    """The whole leaderboard-1.0 results file."""
    records = sorted(records, key=lambda r: r.index)
    g = global_record(records, total_jobs)
    if len(records) < total_jobs:
        entry = "Finished with missing data"
    elif any(r.status != STATUS_COMPLETED for r in records):
        entry = "Finished with agent errors"
    else:
        entry = "Finished"
    values = [g["scores"]["score_composed"], g["scores"]["score_route"], g["scores"]["score_penalty"]]
    values += [g["infractions"][k] for k in VALUE_KEYS]
    return {"_checkpoint": {"global_record": g, "progress": [len(records), total_jobs],
                            "records": [r.to_leaderboard() for r in records]},
            "entry_status": entry, "eligible": not privileged, "sensors": sensors,
            "values": [f"{v:.3f}" for v in values], "labels": LABELS}


def all_routes_done(results: str | Path) -> bool:
    """Whether the results file `results` (written by `checkpoint`) exists and records every job."""
    results = Path(results)
    if not results.exists():
        return False
    done, total = read_json(results)["_checkpoint"]["progress"]
    return done >= total


def read_json(path: str | Path) -> dict:
    """A JSON file written by drivebench; a truncated or corrupt one is an error naming the file."""
    path = Path(path)
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as err:
        raise ValueError(f"{path}: not valid JSON ({err.msg} at line {err.lineno}); the file is truncated or "
                         "corrupt: delete it (a record is re-driven by --resume) or restore it") from err


def replace_atomically(path: str | Path, write: Callable[[Path], None]) -> None:
    """Call `write` on a temporary file beside `path`, then rename it to `path`: a killed writer leaves
    the old file, never half of one."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        write(tmp)
    except BaseException:
        tmp.unlink(missing_ok=True)     # a failed write leaves neither half a file nor its leftovers
        raise
    os.replace(tmp, path)


def write_json_atomic(path: str | Path, data: dict) -> None:
    """Write JSON with sorted keys and indent 4 (flushed to disk before the rename)."""
    def write(tmp: Path) -> None:
        with open(tmp, "w") as f:
            json.dump(data, f, indent=4, sort_keys=True, default=_plain)
            f.flush()
            os.fsync(f.fileno())
    replace_atomically(path, write)


def write_text_atomic(path: str | Path, text: str) -> None:
    """Write text via a temporary file and a rename."""
    replace_atomically(path, lambda tmp: tmp.write_text(text))


def write_csv_atomic(path: str | Path, frame) -> None:
    """Write a pandas frame as CSV (no index), via a temporary file and a rename."""
    replace_atomically(path, lambda tmp: frame.to_csv(tmp, index=False))


def copy_file_atomic(source: str | Path, path: str | Path) -> None:
    """Copy a file via a temporary file and a rename (weights and logs shipped beside their card)."""
    replace_atomically(path, lambda tmp: shutil.copyfile(source, tmp))


def _plain(value):
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"cannot serialise {type(value).__name__}")
