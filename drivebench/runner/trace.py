"""The compact per-step trace of one route: pose, speed, controls, events (npz, atomic)."""
from __future__ import annotations

import json
import os
from dataclasses import asdict
from pathlib import Path

import numpy as np

PREDICTED_POINTS = 8  # the agent's planned points kept per step (world frame; NaN where it has fewer)
COLUMNS = ("time", "x", "y", "heading", "speed", "accel", "steer", "throttle", "brake", "clipped", "route_completion")


class TraceWriter:
    def __init__(self) -> None:
        self.rows: list[tuple] = []
        self.events: list[dict] = []
        self.predicted: list[np.ndarray] = []
        self.plan: list[tuple[float, float]] = []

    def add(self, row: tuple, events, predicted=None, plan: tuple[float, bool] | None = None) -> None:
        """One step; `predicted`: the agent's planned points (world x, y), e.g. a learned agent's waypoints;
        `plan`: its `Agent.plan_reading()` (the speed its plan asked for, whether that is a stop)."""
        self.rows.append(row)
        self.plan.append((np.nan, np.nan) if plan is None else (float(plan[0]), float(plan[1])))
        points = np.full((PREDICTED_POINTS, 2), np.nan, np.float32)
        if predicted is not None and len(predicted):
            given = np.asarray(predicted, np.float32).reshape(-1, 2)[:PREDICTED_POINTS]
            points[:len(given)] = given
        self.predicted.append(points)
        if events.contacts or events.crossings or events.stop_zones:
            self.events.append({"step": len(self.rows) - 1, "contacts": [asdict(c) for c in events.contacts],
                                "crossings": [asdict(c) for c in events.crossings],
                                "stop_zones": list(events.stop_zones)})

    def save(self, path: Path) -> None:
        data = np.array(self.rows, dtype=np.float32).reshape(-1, len(COLUMNS))
        tmp = path.with_name(f".{path.name}.tmp.npz")
        predicted = np.array(self.predicted, np.float32).reshape(-1, PREDICTED_POINTS, 2)
        plan = np.array(self.plan, np.float32).reshape(-1, 2)
        np.savez_compressed(tmp, columns=np.array(COLUMNS), data=data, events=np.array(json.dumps(self.events)),
                            predicted=predicted, plan_speed=plan[:, 0], plan_stop=plan[:, 1])
        os.replace(tmp, path)


def trace_file(folder: str | Path, route_id: str, repetition: int) -> Path:
    """Where a run's folder keeps the trace of one (route, repetition)."""
    return Path(folder) / "traces" / f"route_{route_id}_rep{repetition}.npz"


def load_trace(path: str | Path) -> dict:
    """Columns as arrays, the list of steps with events, `predicted` (steps, 8, 2): the agent's
    planned points in the world frame (NaN-padded), and `plan_speed`, `plan_stop` (steps,): its
    `Agent.plan_reading()` (NaN where it had none); each absent from traces written before it existed."""
    with np.load(path) as z:
        cols = [str(c) for c in z["columns"]]
        out = {c: z["data"][:, k] for k, c in enumerate(cols)}
        out["events"] = json.loads(str(z["events"]))
        for key in ("predicted", "plan_speed", "plan_stop"):
            if key in z.files:
                out[key] = z[key]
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
