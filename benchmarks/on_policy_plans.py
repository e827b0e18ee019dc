"""The learned agent's plans on the states it drove into, against the expert's plan on the same states.

    python benchmarks/on_policy_plans.py docs/results/transfuser_lamps_path_l6_s0 --runs runs/transfuser_lamps_path_l6_s0

`drivebench open-loop` compares a network's plan with the expert's on the expert's own frames. A closed
loop takes the car off the expert's line, and a plan that is right on the expert's frames may be
wrong there (session 24: the path arm makes 0.86-0.92 of the expert's lateral offset in turns open
loop, and cuts the inside of 45 right turns in closed loop). This replays each route of a finished
run from its trace (benchmarks/replay_trace.py: the world is deterministic and does not depend on
the sensors) with the expert riding along: at every 5th step (2 Hz, as the data) the expert's plan
on that state (`--agent expert-waypoints`, its four waypoints along the route) is set beside the
agent's planned points the trace kept for the same observation. The frames are split by what the
expert's plan does (left, right, straight, standing) and by how far the ego is from its route, and
scored by open loop's turn table (agents/training/open_loop.py): lateral gain above 1 turns more
than the expert (toward the inside), below 1 less.

The expert's plan here is its plan, not the trajectory it would then drive (the training labels), so
on the expert's line the two agree only as closely as the expert follows its own plan.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agents.driving.oracle import ExpertWaypointsAgent  # noqa: E402
from agents.training.frames import frame_kind  # noqa: E402
from agents.training.open_loop import turn_table  # noqa: E402
from drivebench.agent import RoutePlan  # noqa: E402
from drivebench.env import make_env  # noqa: E402
from drivebench.reports.road_exit import route_point  # noqa: E402
from drivebench.runner.evaluate import read_run, run_world  # noqa: E402
from drivebench.runner.trace import load_trace, trace_file  # noqa: E402
from drivebench.sensors.rig import sensor_options  # noqa: E402
from drivebench.world.ego import Control  # noqa: E402
from drivebench.world.geometry import to_local  # noqa: E402

EVERY = 5                  # agent steps between compared frames (2 Hz, the data's rate)
POSE_TOLERANCE = 1e-3      # [m] a replayed pose further than this from the traced one ends the route
OFF_LINE = (0.5, 1.75)     # [m] the ego's offset from its route: on its line, beside it, out of its lane


def route_frames(results: Path, traces: Path, route: str, repetition: int = 0) -> tuple[list[dict], int, float]:
    """Per compared step: the expert's and the agent's plan (ego frame, (4, 2)) and the ego's offset
    from its route; also the steps replayed and the worst pose error."""
    run = read_run(results / "run.json")
    record = json.loads((results / "records" / f"route_{route}_rep{repetition}.json").read_text())
    trace = load_trace(trace_file(traces, route, repetition))
    expert = ExpertWaypointsAgent()
    rig = sensor_options((s.id, s.options) for s in expert.sensors())
    env = make_env(run["suite"], route, record["seed"], scenarios=run["scenarios"], world=run_world(run), **rig)
    obs, _ = env.reset(seed=record["seed"])
    expert.reset(RoutePlan(env.route.id, env.route.town, env.route.waypoints, env.dense))
    predicted = trace.get("predicted")
    frames, worst = [], 0.0
    for k in range(len(trace["time"])):
        ego = env.world.ego
        pos, heading = np.array([ego.x, ego.y]), float(ego.heading)
        expert.act(obs)                                   # its plan on this observation, control unused
        agent = None if predicted is None else predicted[k, :4]
        if k % EVERY == 0 and agent is not None and not np.isnan(agent).any():
            completion = float(trace["route_completion"][k - 1]) if k else 0.0
            frames.append({"expert": to_local(expert.predicted, pos, heading), "agent": to_local(agent, pos, heading),
                           "offset": env.dense.lateral_offset(pos, route_point(env.dense, pos, completion))})
        obs, *_ = env.step(Control(float(trace["steer"][k]), float(trace["throttle"][k]), float(trace["brake"][k])))
        worst = max(worst, float(np.hypot(env.world.ego.x - trace["x"][k], env.world.ego.y - trace["y"][k])))
        if worst > POSE_TOLERANCE:
            return frames, k + 1, worst
    return frames, len(trace["time"]), worst


def line_of(offset: np.ndarray) -> np.ndarray:
    """on its line | beside it | out of its lane, by |offset| against OFF_LINE."""
    a = np.abs(offset)
    return np.where(a < OFF_LINE[0], "on its line", np.where(a < OFF_LINE[1], "beside it", "out of its lane"))


def on_policy_table(frames: list[dict]) -> pd.DataFrame:
    """Open loop's turn table per place of the ego (all frames, then by `line_of`)."""
    expert = np.stack([f["expert"] for f in frames])
    agent = np.stack([f["agent"] for f in frames])
    kinds = frame_kind(expert[:, -1])
    lines = line_of(np.array([f["offset"] for f in frames]))
    tables = []
    for name, mask in [("all", np.ones(len(frames), bool))] + [(line, lines == line) for line in
                                                              ("on its line", "beside it", "out of its lane")]:
        if mask.any():
            t = turn_table(expert[mask], agent[mask], kinds[mask])
            t.insert(0, "ego", name)
            tables.append(t)
    return pd.concat(tables, ignore_index=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", help="a finished run's folder (run.json, records/)")
    ap.add_argument("--runs", default=None, help="the folder holding its traces/ (default: the results folder)")
    ap.add_argument("--routes", nargs="*", default=None, help="route ids (default: every route with a trace)")
    ap.add_argument("--csv", default=None, help="also write the table to this CSV")
    args = ap.parse_args()
    results, traces = Path(args.results), Path(args.runs or args.results)
    routes = args.routes or sorted((p.stem.split("_")[1] for p in (traces / "traces").glob("route_*_rep0.npz")), key=int)
    frames = []
    for route in routes:
        got, steps, worst = route_frames(results, traces, route)
        frames += got
        note = "" if worst <= POSE_TOLERANCE else f", left the traced poses at step {steps} ({worst:.3f} m)"
        print(f"route {route}: {len(got)} frames over {steps} steps{note}", flush=True)
    table = on_policy_table(frames)
    print(table.to_string(index=False))
    if args.csv:
        from drivebench.scoring.records import write_csv_atomic
        write_csv_atomic(args.csv, table)


if __name__ == "__main__":
    main()
