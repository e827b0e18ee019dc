"""Replay one route of a run from its trace, without the agent, and print the world around given
times: the ego, what it touches, the lanes NPCs see it across, and the NPCs near it.

    python benchmarks/replay_trace.py runs/lightfuser_shipped_l6_s0 --route 2 --at 370 460

The world is deterministic per route seed and does not depend on the sensors, so stepping it with
the trace's applied controls (after clipping and any scenario noise is re-applied by the world)
drives the ego through the same poses: a learned agent's failure can be inspected at any moment
without its network. The replay checks every traced pose and stops where one differs.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from drivebench.env import DriveEnv, make_env  # noqa: E402
from drivebench.runner.evaluate import read_run, run_world  # noqa: E402
from drivebench.runner.trace import load_trace, trace_file  # noqa: E402
from drivebench.world.ego import Control  # noqa: E402
from drivebench.world.geometry import to_local  # noqa: E402

POSE_TOLERANCE = 1e-3   # [m] a replayed pose further than this from the traced one ends the replay


def run_env(folder: Path, route: str, repetition: int = 0) -> tuple[DriveEnv, dict]:
    """A reset env for the route as the run drove it (suite, seed, scenarios, traffic, contact model)."""
    run = read_run(folder / "run.json")
    record = json.loads((folder / "records" / f"route_{route}_rep{repetition}.json").read_text())
    env = make_env(run["suite"], route, record["seed"], scenarios=run["scenarios"],
                   privileged=False, world=run_world(run))
    env.reset(seed=record["seed"])
    return env, record


def replay(folder: Path, route: str, repetition: int = 0, at: tuple[float, ...] = (),
           visit=lambda env: None) -> tuple[DriveEnv, int, float]:
    """Step the route with its traced controls, calling `visit(env)` at each time in `at`; returns
    the env, the steps replayed and the largest distance between a replayed and a traced pose."""
    trace = load_trace(trace_file(folder, route, repetition))
    env, _ = run_env(folder, route, repetition)
    times, worst = sorted(at), 0.0
    for k in range(len(trace["time"])):
        env.step(Control(float(trace["steer"][k]), float(trace["throttle"][k]), float(trace["brake"][k])))
        ego = env.world.ego
        worst = max(worst, float(np.hypot(ego.x - trace["x"][k], ego.y - trace["y"][k])))
        while times and env.world.time >= times[0] - 1e-6:
            visit(env)
            times.pop(0)
        if worst > POSE_TOLERANCE or (at and not times):
            return env, k + 1, worst
    return env, len(trace["time"]), worst


def describe(env: DriveEnv, radius: float = 20.0) -> list[str]:
    """The ego, what it touches, then `around_ego`."""
    world = env.world
    ego = world.ego
    return [f"t={world.time:.2f} ego ({ego.x:.2f}, {ego.y:.2f}) heading {np.degrees(ego.heading):.0f} deg "
            f"speed {ego.speed:.2f} m/s, touching {sorted(world._ego_touching) or 'nothing'}", *around_ego(env, radius)]


def around_ego(env: DriveEnv, radius: float = 20.0) -> list[str]:
    """The lanes NPCs see the ego across (world.ego_marks) and the NPCs within `radius` of it."""
    world = env.world
    ego = world.ego
    lines = []
    marks = world.ego_marks()
    if marks:
        lines.append("  ego across lanes: " + ", ".join(f"{m.lane} (near edge s={m.rear:.1f})" for m in marks))
    xy, heading = world.traffic.poses()
    for npc, p, h in zip(world.traffic.npcs, xy, heading):
        local = to_local(p, ego.position, ego.heading)
        if np.hypot(*local) < radius:
            lane = world.town.lanes[npc.lane]
            lines.append(f"  npc {npc.id} {npc.kind}: ego frame ({local[0]:+.1f}, {local[1]:+.1f}) m, heading "
                         f"{np.degrees(h - ego.heading):+.0f} deg, speed {npc.speed:.2f} m/s, accel {npc.accel:+.2f}, "
                         f"lane {npc.lane} ({lane.kind}{', junction ' + lane.junction if lane.junction else ''}) "
                         f"s={npc.s:.1f}/{world.traffic.lane_length[npc.lane]:.1f}, next {npc.plan[:2]}")
    return lines


def replay_arguments(doc: str, folder: tuple[str, str], radius: float) -> argparse.Namespace:
    """The command line of a replay script: a results folder, its route and repetition, the
    simulated times to describe and the radius of the NPCs listed."""
    ap = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    ap.add_argument(folder[0], help=folder[1])
    ap.add_argument("--route", required=True)
    ap.add_argument("--repetition", type=int, default=0)
    ap.add_argument("--at", type=float, nargs="+", required=True, help="simulated times [s] to describe")
    ap.add_argument("--radius", type=float, default=radius, help="[m] NPCs listed within this distance")
    return ap.parse_args()


def main() -> None:
    args = replay_arguments(__doc__, ("run", "a run's folder with records/ and traces/"), 20.0)
    _, steps, worst = replay(Path(args.run), args.route, args.repetition, tuple(args.at),
                             lambda env: print("\n".join(describe(env, args.radius))))
    if worst > POSE_TOLERANCE:
        sys.exit(f"{args.run}: route {args.route} left the traced poses at step {steps} ({worst:.3f} m); "
                 "was the run made by other code (run.json 'code')?")
    print(f"replayed {steps} steps, every pose within {POSE_TOLERANCE} m of the trace")


if __name__ == "__main__":
    main()
