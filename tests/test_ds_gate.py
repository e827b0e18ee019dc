"""The CI gate on driving score: the shipped LightFuser drives `mini` and `drivebench regress` compares
it with the committed baseline run, so that a change that makes the shipped agent drive worse fails CI
with a per-route report.

The baseline is the committed result folder of the same command (docs/results/, see docs/results.md),
made with the shipped weights, with its jittered re-runs (`..._jitterK`, the network's waypoints moved
by a float rounding): the same weights and code on another CPU drive other routes (under the old
collision rule mini DS 14.03 on one machine, 10.81 on an AMD EPYC with AVX2 only), so a new run is gated
against the mean over those runs with allowed drops at least the one-sided prediction bound (alpha
0.001) of a new run from their scores; the route completion is gated the same way (`--max-rc-drop`),
since routes 2 and 5 end at the same RC in every committed run (session 39's baseline: 83.3 and 100). The
baseline is driven by the agents' controller version too (session 34). Routes are gated one by one only
where every committed run ends them alike (routes 2 and 5 here): session 40's clean-clone CI on another
AMD EPYC drove route 1 blocked at RC 14.6, finished in six of the seven committed runs, and a normal
bound from their spread failed it with nothing changed (`..._machine1`, kept as a test); of six more
jittered runs on that host (`_jitter7-12`, now part of the noise) the old rule failed four (route 5's DS
100 -> 60 in three, route 1 in one). Shipping new
weights means committing a new baseline and noise runs with them, which the first test checks so that a
stale baseline fails loudly instead of gating the wrong thing.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from agents.driving.agent import shipped_weights
from agents.driving.controller import CONTROLLER_VERSION
from drivebench.runner.jobs import file_digest

ROOT = Path(__file__).resolve().parents[1]
AGENT = "lightfuser"
BASELINE = ROOT / "docs" / "results" / f"{AGENT}_compact_mini_seed0"
NOISE = sorted(BASELINE.parent.glob(f"{BASELINE.name}_jitter*"))
MACHINES = sorted(BASELINE.parent.glob(f"{BASELINE.name}_machine*"))   # the baseline's command on other hosts
MIN_NOISE_RUNS = 4
MAX_DS_DROP = 2.0       # [DS points] on the suite's driving score, at least
MAX_ROUTE_DROP = 20.0   # [DS points] on any one route, at least
MAX_RC_DROP = 20.0      # [RC points] on the suite and on any one route, at least
NOISE_ALPHA = 0.001     # probability that a run with nothing changed falls below the allowed drop
STEADY_ROUTE = 2        # a `mini` route the shipped LightFuser ends at the same RC in the baseline and every noise run
REMAKE = (f"rm -r {BASELINE.relative_to(ROOT)} {BASELINE.relative_to(ROOT)}_jitter* && "
          f"python benchmarks/make_ds_gate_baseline.py --agent {AGENT}")

pytestmark = pytest.mark.skipif(not shipped_weights(AGENT).exists(),
                                reason=f"no shipped {AGENT} weights (agents/weights/README.md)")


def test_the_baseline_was_made_with_the_shipped_weights():
    assert len(NOISE) >= MIN_NOISE_RUNS, (f"{BASELINE}_jitter*: {len(NOISE)} noise runs, the gate needs "
                                          f"{MIN_NOISE_RUNS}; make them: {REMAKE}")
    shipped = file_digest(shipped_weights(AGENT))
    for folder in (BASELINE, *NOISE):
        run = json.loads((folder / "run.json").read_text())
        made_with = run.get("agent_provenance", {}).get("weights_sha256")
        assert made_with == shipped, (
            f"{folder}/run.json: driven by weights {made_with}, the shipped {shipped_weights(AGENT).name} is "
            f"{shipped}; after shipping new weights, remake the baseline ({REMAKE}) and commit it")
        runtime = run["agent_provenance"].get("runtime", "torch")
        assert runtime == "onnxruntime", (
            f"{folder}/run.json: the network ran in {runtime}, the agent's default is onnxruntime; "
            f"remake the baseline ({REMAKE}) and commit it")
        controller = run["agent_provenance"].get("controller", 1)
        assert controller == CONTROLLER_VERSION, (
            f"{folder}/run.json: driven by controller version {controller}, the agents' is {CONTROLLER_VERSION} "
            f"(agents/driving/controller.py); remake the baseline ({REMAKE}) and commit it")


def test_the_committed_gate_fails_a_lightfuser_that_stops_driving(tmp_path):
    """What the gate can catch with the committed noise (session 39's baseline and 12 jittered runs: a
    suite DS below 7.97 or RC below 59.2, and the RC of routes 2 and 5, which every run ends alike): a run
    that scores nothing on any route must fail, or the noise has made the gate one that cannot fail."""
    from drivebench.reports.regress import regress
    from tests.test_reliability import planted
    routes = len(list((BASELINE / "records").glob("*.json")))
    stopped = planted(BASELINE, tmp_path / "stopped", [0.0] * routes,
                      weights=json.loads((BASELINE / "run.json").read_text())["agent_provenance"]["weights_sha256"])
    result = regress(str(BASELINE), str(stopped), max_ds_drop=MAX_DS_DROP, max_route_drop=MAX_ROUTE_DROP,
                     noise=[str(n) for n in NOISE], noise_alpha=NOISE_ALPHA)
    assert not result.ok, result.report


def test_the_committed_gate_fails_a_lightfuser_newly_stuck_half_way_on_a_route_it_always_ends_alike(tmp_path):
    """Route 2 of `mini` ends at RC 83.3 in the baseline and every jittered run (session 39: the DAgger-2
    student), blocked: a LightFuser stuck half-way to there loses a few DS points on one route, which the
    suite's DS bound lets through, and the completion gate fails it."""
    import shutil
    from drivebench.reports.regress import regress
    rcs = {json.loads((f / "records" / f"route_{STEADY_ROUTE}_rep0.json").read_text())["score_route"]
           for f in (BASELINE, *NOISE)}
    assert len(rcs) == 1, f"route {STEADY_ROUTE} ends at RC {sorted(rcs)} across the baseline and noise: pick another route"
    stuck = tmp_path / "stuck"
    shutil.copytree(BASELINE, stuck)
    record = stuck / "records" / f"route_{STEADY_ROUTE}_rep0.json"
    rec = json.loads(record.read_text())
    was, half = rec["score_route"], rec["score_route"] / 2
    rec["score_route"] = half                  # a route's DS is its RC x its penalty (records keep both)
    record.write_text(json.dumps(rec))
    results = json.loads((stuck / "results.json").read_text())
    scores = results["_checkpoint"]["global_record"]["scores"]
    routes = len(list((stuck / "records").glob("*.json")))
    scores["score_route"] -= half / routes
    scores["score_composed"] -= rec["score_penalty"] * half / routes
    (stuck / "results.json").write_text(json.dumps(results))
    gate = dict(max_ds_drop=MAX_DS_DROP, max_route_drop=MAX_ROUTE_DROP, noise=[str(n) for n in NOISE],
                noise_alpha=NOISE_ALPHA)
    assert regress(str(BASELINE), str(stuck), **gate).ok          # the DS gate alone lets it through
    result = regress(str(BASELINE), str(stuck), **gate, max_rc_drop=MAX_RC_DROP)
    assert not result.ok and f"route {STEADY_ROUTE} (rep 0" in result.report
    assert f"RC {was:.1f} -> {half:.1f}" in result.report, result.report


@pytest.mark.parametrize("machine", MACHINES, ids=[m.name for m in MACHINES])
def test_the_committed_gate_passes_the_baselines_command_run_on_another_machine(machine):
    """Runs of this test's own command on other hosts with nothing changed (session 40, `_machine1`: route
    1 blocked at RC 14.6 where every committed run but one finished it) must pass: a gate that fails
    them fails CI by chance."""
    from drivebench.reports.regress import regress
    run = json.loads((machine / "run.json").read_text())
    assert run["agent_provenance"]["weights_sha256"] == file_digest(shipped_weights(AGENT)), (
        f"{machine}: driven by other weights than the shipped ones; rename it with its baseline when shipping")
    result = regress(str(BASELINE), str(machine), max_ds_drop=MAX_DS_DROP, max_route_drop=MAX_ROUTE_DROP,
                     noise=[str(n) for n in NOISE], noise_alpha=NOISE_ALPHA, max_rc_drop=MAX_RC_DROP)
    assert result.ok, result.report


def test_the_shipped_lightfuser_drives_mini_no_worse_than_its_baseline(tmp_path):
    out = tmp_path / "mini"
    evaluate = [sys.executable, "-m", "drivebench.cli", "evaluate", "--agent", AGENT, "--suite", "mini",
                "--workers", "2", "--seed", "0", "--out", str(out), "--quiet"]
    done = subprocess.run(evaluate, cwd=ROOT, capture_output=True, text=True, timeout=1200)
    assert done.returncode == 0, done.stderr[-3000:]
    gate = subprocess.run([sys.executable, "-m", "drivebench.cli", "regress", "--baseline", str(BASELINE),
                           "--results", str(out),
                           "--max-ds-drop", str(MAX_DS_DROP), "--max-route-drop", str(MAX_ROUTE_DROP),
                           "--max-rc-drop", str(MAX_RC_DROP),
                           "--noise", *map(str, NOISE), "--noise-alpha", str(NOISE_ALPHA)],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert gate.returncode == 0, f"the DS gate failed:\n{gate.stdout}{gate.stderr}"
