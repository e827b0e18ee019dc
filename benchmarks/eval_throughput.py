"""Closed-loop evaluation throughput of finished runs: agent steps per second of one worker (world,
sensors and the agent's network together), from each route's simulated and wall durations, and
the wall time a suite takes on N workers at that rate.

    python benchmarks/eval_throughput.py runs/lf_mini runs/tf_mini --workers 2

Reads only the records, so it can be run on committed result folders; the figures are those of the
machine and the load the runs had (compare runs made side by side).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from drivebench.reports.tables import load_run  # noqa: E402

AGENT_DT = 0.1   # [s] of simulated time per agent step (10 Hz)


def throughput(folder: str) -> dict:
    _, run, records = load_run(folder)
    steps = sum(r.duration_game for r in records) / AGENT_DT
    wall = sum(r.duration_system for r in records)
    return {"run": folder, "agent": run["agent"], "suite": run["suite"], "routes": len(records),
            "agent_steps": int(round(steps)), "worker_wall_s": wall, "steps_per_s": steps / wall if wall else 0.0}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", nargs="+", help="finished results folders")
    ap.add_argument("--workers", type=int, default=2, help="workers to project the suite's wall time for")
    args = ap.parse_args()
    print(f"{'run':50s} {'agent':12s} {'suite':14s} routes  steps   steps/s/worker  wall on {args.workers} workers")
    for folder in args.results:
        t = throughput(folder)
        print(f"{t['run']:50s} {t['agent']:12s} {t['suite']:14s} {t['routes']:6d} {t['agent_steps']:7d} "
              f"{t['steps_per_s']:14.1f}  {t['worker_wall_s'] / args.workers / 60:6.1f} min")


if __name__ == "__main__":
    main()
