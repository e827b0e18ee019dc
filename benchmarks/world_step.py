"""Agent steps per second (10 Hz steps, sensors off) with the expert driving, per town.

    python benchmarks/world_step.py [--steps 1500] [--suite longest6-like] [--scenarios none|suite|both]
                                    [--traffic carla|orderly|both]

Runs in one process (one core). Prints, per town: agent steps/s of the whole loop
(world + env + expert), of the world step alone, and the mean NPC / walker count.
Target (issues 2 and 12): >= 200 agent steps/s per core in every town, with scenarios on too
(`--scenarios both` runs each town without and with them, interleaved; `--traffic both` likewise
for the traffic modes).
"""
from __future__ import annotations

import argparse
import time

import numpy as np

import drivebench
from drivebench.agent import RoutePlan
from agents.expert import ExpertAgent
from drivebench.routing.suites import load_suite
from drivebench.world.world import WorldConfig


def run_town(suite: str, route_id: str, steps: int, scenarios: str = "none", traffic: str = "carla") -> dict:
    env = drivebench.make_env(suite, route_id, seed=0, scenarios=scenarios, world=WorldConfig(traffic_mode=traffic))
    obs, _ = env.reset()
    agent = ExpertAgent()
    agent.reset(RoutePlan(env.route.id, env.route.town, env.route.waypoints, env.dense))
    world_time, npcs, walkers, n = 0.0, [], [], 0
    start = time.perf_counter()
    for n in range(1, steps + 1):
        control = agent.act(obs)
        t0 = time.perf_counter()
        obs, _, done, truncated, _ = env.step(control)
        world_time += time.perf_counter() - t0
        npcs.append(len(env.world.traffic.npcs))
        walkers.append(len(env.world.walkers.ids))
        if done or truncated:
            break
    total = time.perf_counter() - start
    return {"town": env.route.town, "route": route_id, "scenarios": scenarios, "traffic": traffic, "steps": n,
            "loop_sps": n / total,
            "env_sps": n / world_time, "npcs": float(np.mean(npcs)), "walkers": float(np.mean(walkers))}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=1500, help="agent steps per town (10 Hz)")
    parser.add_argument("--suite", default="longest6-like")
    parser.add_argument("--scenarios", default="suite", choices=("none", "suite", "both"))
    parser.add_argument("--traffic", default="carla", choices=("carla", "orderly", "both"))
    args = parser.parse_args()
    modes = [(sc, tr) for sc in (("none", "suite") if args.scenarios == "both" else (args.scenarios,))
             for tr in (("orderly", "carla") if args.traffic == "both" else (args.traffic,))]
    first = {}
    for r in load_suite(args.suite):
        first.setdefault(r.town, r.id)
    print(f"{'town':8s} {'route':>5s} {'scenarios':>9s} {'traffic':>8s} {'steps':>6s} {'loop steps/s':>13s} "
          f"{'env steps/s':>12s} {'NPCs':>6s} {'walkers':>8s}")
    rows = [run_town(args.suite, rid, args.steps, sc, tr) for rid in first.values() for sc, tr in modes]
    for r in rows:
        print(f"{r['town']:8s} {r['route']:>5s} {r['scenarios']:>9s} {r['traffic']:>8s} {r['steps']:6d} "
              f"{r['loop_sps']:13.0f} {r['env_sps']:12.0f} {r['npcs']:6.1f} {r['walkers']:8.1f}")
    for sc, tr in modes:
        slowest = min(r['loop_sps'] for r in rows if (r['scenarios'], r['traffic']) == (sc, tr))
        print(f"slowest town, scenarios {sc}, traffic {tr}: {slowest:.0f} agent steps/s (target >= 200)")


if __name__ == "__main__":
    main()
