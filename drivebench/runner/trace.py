"""The compact per-step trace of one route: pose, speed, controls, events (npz, atomic)."""
from __future__ import annotations

import json
import os
from dataclasses import asdict
from pathlib import Path

import numpy as np

COLUMNS = ("time", "x", "y", "heading", "speed", "accel", "steer", "throttle", "brake", "clipped", "route_completion")


class TraceWriter:
    def __init__(self) -> None:
        self.rows: list[tuple] = []
        self.events: list[dict] = []

    def add(self, row: tuple, events) -> None:
        self.rows.append(row)
        if events.contacts or events.crossings or events.stop_zones:
            self.events.append({"step": len(self.rows) - 1, "contacts": [asdict(c) for c in events.contacts],
                                "crossings": [asdict(c) for c in events.crossings],
                                "stop_zones": list(events.stop_zones)})

    def save(self, path: Path) -> None:
        data = np.array(self.rows, dtype=np.float32).reshape(-1, len(COLUMNS))
        tmp = path.with_name(f".{path.name}.tmp.npz")
        np.savez_compressed(tmp, columns=np.array(COLUMNS), data=data, events=np.array(json.dumps(self.events)))
        os.replace(tmp, path)


def load_trace(path: str | Path) -> dict:
    """Columns as arrays plus the list of steps with events."""
    with np.load(path) as z:
        cols = [str(c) for c in z["columns"]]
        out = {c: z["data"][:, k] for k, c in enumerate(cols)}
        out["events"] = json.loads(str(z["events"]))
    return out


def comfort_metrics(trace: dict, dt: float = 0.1) -> dict:
    """Mean absolute longitudinal acceleration, jerk and yaw rate (Bench2Drive-style comfort)."""
    v, h = trace["speed"].astype(float), np.unwrap(trace["heading"].astype(float))
    acc = np.diff(v) / dt
    jerk = np.diff(acc) / dt
    yaw_rate = np.diff(h) / dt
    return {"mean_abs_accel": float(np.abs(acc).mean()) if len(acc) else 0.0,
            "mean_abs_jerk": float(np.abs(jerk).mean()) if len(jerk) else 0.0,
            "mean_abs_yaw_rate": float(np.abs(yaw_rate).mean()) if len(yaw_rate) else 0.0}
