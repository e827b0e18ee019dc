"""How a learned driver crosses signals' stop lines: driven over (it went on its own plan) or carried
over by TransFuser's stuck creep (`agents/driving/controller.py`: after 55 s below 0.1 m/s the
controller drives at 4 m/s for 1.5 s whatever the plan says), with the light's state then, and how
many blocked routes end in the junction such a creep entered.

    python benchmarks/light_crossings.py runs/geometricfusion_lamps_l6_s0 runs/transfuser_lamps_c2_l6_s0

A step is the creep's when the agent read its plan as a stop and still gave throttle with the brake
off (the trace's `plan_stop`, throttle and brake: nothing else in the controller throttles on a stop
plan). A crossing is the creep's when a creep step lies within `CREEP_REACH` before it and the ego did
not stand again in between. A driver that stands through a green light is carried over the line by
the creep 55 s later, often into the next red phase: each of those is a red-light infraction the
leaderboard counts like one run at speed. Inside the junction the cross traffic, whose light is now
green, waits for the ego to clear it (`drivebench/world/traffic.py`, `gate_gap`), and a driver that
stops there for the car it faces stands until the route's 180 s run out. Reads traces only.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agents.driving.controller import ControllerConfig  # noqa: E402
from drivebench.reports.road_exit import missing_traces  # noqa: E402
from drivebench.reports.route_end import ASKS_TO_MOVE, BLOCKED, stand_start  # noqa: E402
from drivebench.reports.tables import load_run  # noqa: E402
from drivebench.runner.trace import load_trace, trace_file  # noqa: E402

CREEP_REACH = 10.0     # [s] a crossing this soon after a creep step, with no stand between, is the creep's
SAME_JUNCTION = 30.0   # [m] driven between a crossing and the last stand's start: the stand is in that junction
STATES = ("red", "yellow", "green")


def creep_steps(trace: dict) -> np.ndarray:
    """Per step: the controller's stuck creep drove (a stop plan, throttle on, brake off)."""
    if "plan_stop" not in trace:
        raise ValueError("the trace holds no plan reading (`plan_stop`): written before session 33's traces; "
                         "re-run the evaluation to read its creeps")
    stop = np.nan_to_num(np.asarray(trace["plan_stop"], float)) > 0.5
    return stop & (np.asarray(trace["throttle"], float) > ASKS_TO_MOVE) & (np.asarray(trace["brake"], float) <= 0.0)


def carried_by_creep(creep: np.ndarray, speed: np.ndarray, step: int, reach: int, stuck_speed: float) -> bool:
    """A creep step within `reach` steps up to `step`, with no stand after it (walking back from the line,
    a creep step is met before a standing one)."""
    k = min(step, len(creep) - 1)
    for j in range(k, max(k - reach, 0) - 1, -1):
        if creep[j]:
            return True
        if j < k and speed[j] < stuck_speed:
            return False                   # stood again after any creep: it drove off on its own plan
    return False


def crossings(trace: dict, dt: float = ControllerConfig.dt, stuck_speed: float = ControllerConfig.stuck_speed
              ) -> list[dict]:
    """Each signal stop line the ego crossed: its step, light, state and whether the creep carried it."""
    creep = creep_steps(trace)
    speed = np.asarray(trace["speed"], float)
    reach = int(round(CREEP_REACH / dt))
    return [{"step": int(event["step"]), "light": int(c["id"]), "state": str(c["state"]),
             "entry": "creep" if carried_by_creep(creep, speed, int(event["step"]), reach, stuck_speed) else "driven"}
            for event in trace["events"] for c in event.get("crossings", []) if c.get("kind") == "light"]


def driven_between(trace: dict, first: int, last: int) -> float:
    """[m] the ego drove from step `first` to step `last`."""
    x, y = np.asarray(trace["x"], float)[first:last + 1], np.asarray(trace["y"], float)[first:last + 1]
    return float(np.hypot(np.diff(x), np.diff(y)).sum())


def ends_in_creep_junction(trace: dict, rows: list[dict]) -> bool:
    """The route's last stand began within SAME_JUNCTION metres of a line the creep carried it over
    (and no line crossed after that one)."""
    if not rows:
        return False
    last = max(rows, key=lambda r: r["step"])
    first = stand_start(np.asarray(trace["speed"], float))
    return last["entry"] == "creep" and last["step"] <= first and \
        driven_between(trace, last["step"], first) <= SAME_JUNCTION


def run_summary(folder: str | Path) -> dict:
    """Crossings by light state and entry, the red ones' creep share, and the blocked routes that end
    in a junction the creep entered, over every route of an evaluation folder with traces."""
    _, _, records = load_run(folder)
    if message := missing_traces(folder, records):
        raise SystemExit(message)
    counts = {f"{state} {entry}": 0 for state in STATES for entry in ("driven", "creep")}
    blocked = chained = 0
    for r in records:
        trace = load_trace(trace_file(folder, r.route_id, r.repetition))
        rows = crossings(trace)
        for row in rows:
            key = f"{row['state']} {row['entry']}"
            counts[key] = counts.get(key, 0) + 1
        if r.status == BLOCKED:
            blocked += 1
            chained += ends_in_creep_junction(trace, rows)
    red = counts["red driven"] + counts["red creep"]
    return {"run": Path(folder).name, **counts, "red creep share": round(counts["red creep"] / red, 2) if red else 0.0,
            "blocked": blocked, "blocked in a creep's junction": chained}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folders", nargs="+", help="evaluation folders with traces")
    args = parser.parse_args()
    pd.set_option("display.width", 250)
    print(pd.DataFrame([run_summary(f) for f in args.folders]).to_string(index=False))


if __name__ == "__main__":
    main()
