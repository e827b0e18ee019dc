"""Replay the expert on one route of a recorded run and print what it saw and did around given
times: its pose and speed, the obstacles it planned against, and the NPCs near it. For tracing a
low route of a results folder (an evaluation is deterministic per route seed).

    python benchmarks/replay_expert.py docs/results/expert_longest6-like_defaults_v2_seed1 --route 17 \
        --at 245 250 260 300
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agents.expert import ExpertAgent  # noqa: E402
from drivebench.agent import RoutePlan  # noqa: E402
from drivebench.env import make_env  # noqa: E402
from drivebench.runner.evaluate import read_run, run_world  # noqa: E402
from replay_trace import around_ego, replay_arguments  # noqa: E402 - benchmarks/ is the script's sys.path[0]


def describe(env, agent: ExpertAgent, obs: dict, radius: float) -> list[str]:
    ego = env.world.ego
    speed = float(obs["speed"][0])
    lines = [f"t={env.world.time:.1f} ego ({ego.position[0]:.1f}, {ego.position[1]:.1f}) heading "
             f"{np.degrees(ego.heading):.0f} deg speed {speed:.2f} m/s progress {agent.progress}/"
             f"{len(agent.route.points)} lane change {agent.change} holding {agent.holding}"]
    lines += [f"  obstacle {ob.reason}: {ob.distance:.1f} m ahead, {ob.speed:.1f} m/s"
              for ob in agent.obstacles(obs, speed)]
    lines += around_ego(env, radius)
    return lines


def main() -> None:
    args = replay_arguments(__doc__, ("results", "a results folder of the expert"), 25.0)
    folder = Path(args.results)
    run = read_run(folder / "run.json")
    record = json.loads((folder / "records" / f"route_{args.route}_rep{args.repetition}.json").read_text())
    scenarios = run["scenarios"]
    env = make_env(run["suite"], args.route, record["seed"], scenarios=scenarios, privileged=True,
                   world=run_world(run))
    obs, _ = env.reset(seed=record["seed"])
    agent = ExpertAgent()
    agent.reset(RoutePlan(env.route.id, env.route.town, env.route.waypoints, env.dense, env.options.world.ego))
    times, done = sorted(args.at), False
    while times and not done:
        obs, _, term, trunc, _ = env.step(agent.act(obs))
        done = term or trunc
        if env.world.time >= times[0] - 1e-6:
            print("\n".join(describe(env, agent, obs, args.radius)))
            times.pop(0)
    print(f"status at the end: {'ended' if done else 'running'}; record says {record['status']}")


if __name__ == "__main__":
    main()
