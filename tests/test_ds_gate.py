"""The CI gate on driving score: the shipped LightFuser drives `mini` and `drivebench regress` compares
it with the committed baseline run, so that a change that makes the shipped agent drive worse fails CI
with a per-route report.

The baseline is the committed result folder of the same command (docs/results/, see docs/results.md),
made with the shipped weights; shipping new weights means committing a new baseline with them, which
the first test checks so that a stale baseline fails loudly instead of gating the wrong thing.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from agents.driving.agent import shipped_weights
from drivebench.runner.jobs import file_digest

ROOT = Path(__file__).resolve().parents[1]
AGENT = "lightfuser"
BASELINE = ROOT / "docs" / "results" / f"{AGENT}_compact_mini_seed0"
MAX_DS_DROP = 2.0       # [DS points] on the suite's driving score
MAX_ROUTE_DROP = 20.0   # [DS points] on any one route
REMAKE = (f"python -m drivebench.cli evaluate --agent {AGENT} --suite mini --workers 2 --seed 0 "
          f"--out {BASELINE.relative_to(ROOT)}")

pytestmark = pytest.mark.skipif(not shipped_weights(AGENT).exists(),
                                reason=f"no shipped {AGENT} weights (agents/weights/README.md)")


def test_the_baseline_was_made_with_the_shipped_weights():
    run = json.loads((BASELINE / "run.json").read_text())
    made_with = run.get("agent_provenance", {}).get("weights_sha256")
    shipped = file_digest(shipped_weights(AGENT))
    assert made_with == shipped, (
        f"{BASELINE}/run.json: the baseline was driven by weights {made_with}, the shipped "
        f"{shipped_weights(AGENT).name} is {shipped}; after shipping new weights, remake the baseline "
        f"(rm -r {BASELINE.relative_to(ROOT)} && {REMAKE}) and commit it")
    runtime = run["agent_provenance"].get("runtime", "torch")
    assert runtime == "onnxruntime", (
        f"{BASELINE}/run.json: the baseline ran its network in {runtime}, the agent's default is onnxruntime; "
        f"remake it (rm -r {BASELINE.relative_to(ROOT)} && {REMAKE}) and commit it")


def test_the_shipped_lightfuser_drives_mini_no_worse_than_its_baseline(tmp_path):
    out = tmp_path / "mini"
    evaluate = [sys.executable, "-m", "drivebench.cli", "evaluate", "--agent", AGENT, "--suite", "mini",
                "--workers", "2", "--seed", "0", "--out", str(out), "--quiet"]
    done = subprocess.run(evaluate, cwd=ROOT, capture_output=True, text=True, timeout=1200)
    assert done.returncode == 0, done.stderr[-3000:]
    gate = subprocess.run([sys.executable, "-m", "drivebench.cli", "regress", "--baseline", str(BASELINE),
                           "--results", str(out),
                           "--max-ds-drop", str(MAX_DS_DROP), "--max-route-drop", str(MAX_ROUTE_DROP)],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert gate.returncode == 0, f"the DS gate failed:\n{gate.stdout}{gate.stderr}"
