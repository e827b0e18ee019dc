"""A learned agent's closed-loop step, split into the simulator (world + sensors) and the network in
each runtime, measured side by side on the same observations.

    python benchmarks/agent_step.py [--agents transfuser,lightfuser] [--steps 300] [--route 12]

The onnxruntime agent drives route `--route` of longest6-like (Town03, dense traffic); at every step
each agent's network (onnxruntime and PyTorch eager, both on one thread, the order alternating) predicts
on the same observation. Prints the median ms per step of `env.step` (world, criteria, sensors at the
checkpoint's preset) and of each network, and the agent steps/s a worker would run with each runtime.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import drivebench  # noqa: E402
from drivebench.agent import RoutePlan, resolve  # noqa: E402
from drivebench.sensors.rig import sensor_options  # noqa: E402


def measure(name: str, steps: int, route: int, checkpoint: str | None) -> dict[str, float]:
    cls = resolve(name)
    config = {"checkpoint": checkpoint} if checkpoint else {}
    driver, eager = cls(), cls()
    driver.setup(config)
    eager.setup({**config, "runtime": "torch"})
    rig = sensor_options((s.id, s.options) for s in driver.sensors())
    env = drivebench.make_env("longest6-like", route, seed=0, privileged=False, **rig)
    obs, _ = env.reset(seed=0)
    driver.reset(RoutePlan(env.route.id, env.route.town, env.route.waypoints, env.dense))
    times: dict[str, list[float]] = {"env.step": [], "onnxruntime": [], "torch": []}
    for k in range(steps + 10):
        order = [(driver, "onnxruntime"), (eager, "torch")][:: 1 if k % 2 else -1]
        for agent, key in order:
            t0 = time.perf_counter()
            agent.predict(obs)
            if k >= 10:
                times[key].append(time.perf_counter() - t0)
        control = driver.act(obs)
        t0 = time.perf_counter()
        obs, _, terminated, truncated, _ = env.step(control)
        if k >= 10:
            times["env.step"].append(time.perf_counter() - t0)
        if terminated or truncated:
            break
    return {key: float(np.median(v)) * 1000 for key, v in times.items()}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--agents", default="transfuser,lightfuser")
    p.add_argument("--steps", type=int, default=300)
    p.add_argument("--route", type=int, default=12)
    p.add_argument("--checkpoint", default=None, help="weights for a single --agents entry (default: shipped)")
    args = p.parse_args()
    print(f"longest6-like route {args.route}, {args.steps} steps, medians [ms per step]")
    print(f"{'agent':12s} {'env.step':>9s} {'torch':>8s} {'onnxrt':>8s} {'net ratio':>10s} "
          f"{'steps/s torch':>14s} {'steps/s onnxrt':>15s}")
    for name in args.agents.split(","):
        t = measure(name, args.steps, args.route, args.checkpoint)
        per_torch, per_onnx = t["env.step"] + t["torch"], t["env.step"] + t["onnxruntime"]
        print(f"{name:12s} {t['env.step']:9.2f} {t['torch']:8.2f} {t['onnxruntime']:8.2f} "
              f"{t['torch'] / t['onnxruntime']:9.2f}x {1000 / per_torch:14.1f} {1000 / per_onnx:15.1f}")


if __name__ == "__main__":
    main()
