"""Re-make the CI DS gate's baseline: the shipped agent on `mini` and its jittered re-runs.

    python benchmarks/make_ds_gate_baseline.py [--agent lightfuser] [--jitter-runs 12] [--noise-only]

writes `docs/results/AGENT_compact_mini_seed0` (the baseline: the command tests/test_ds_gate.py runs)
and `..._jitterK` for K = 1..N (the same command with `--agent-option jitter_seed=K`: the network's
waypoints moved by a float rounding), whose spread is the gate's tolerance (`drivebench regress
--noise`). Each run resumes; traces are not kept (the records and routes.csv are what is gated).
Run it after shipping new weights, with nothing else on the cores only if you also quote its speed.
Twelve noise runs by default (session 40: with six, all made on one host, the gate of then failed five
of seven runs with nothing changed on another; `--noise-only` on a second host adds its runs to the same folders
with a higher `--jitter-runs`, which is how `_jitter7-12` of session 39's baseline were made).
"""
from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
RESULTS = REPO / "docs" / "results"


def baseline_folder(agent: str) -> Path:
    return RESULTS / f"{agent}_compact_mini_seed0"


def evaluate(agent: str, out: Path, options: list[str]) -> None:
    command = [sys.executable, "-m", "drivebench.cli", "evaluate", "--agent", agent, "--suite", "mini",
               "--workers", "2", "--seed", "0", *options, "--out", str(out), "--resume", "--quiet"]
    print(" ".join(command[2:]), flush=True)
    subprocess.run(command, cwd=REPO, check=True)
    shutil.rmtree(out / "traces", ignore_errors=True)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--agent", default="lightfuser")
    p.add_argument("--jitter-runs", type=int, default=12)
    p.add_argument("--noise-only", action="store_true", help="keep the baseline, (re-)make the jittered runs")
    args = p.parse_args()
    base = baseline_folder(args.agent)
    if not args.noise_only:
        evaluate(args.agent, base, [])
    for k in range(1, args.jitter_runs + 1):
        evaluate(args.agent, base.with_name(f"{base.name}_jitter{k}"), ["--agent-option", f"jitter_seed={k}"])


if __name__ == "__main__":
    main()
