"""The evaluation runner end to end on short routes: errors, watchdog, resume, shards, regress."""
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from drivebench.reports.regress import regress
from drivebench.routing.route_file import RouteSpec, write_routes
from drivebench.routing.weather import Weather
from drivebench.runner.evaluate import RunConfig, RunError, evaluate
from drivebench.runner.merge import merge
from drivebench.runner.trace import comfort_metrics, load_trace
from drivebench.world.towns import load_town

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def short_suite(tmp_path_factory) -> Path:
    """Three short routes on straight Town06 highway lanes."""
    routes = []
    for k, (town_name, slot) in enumerate([("Town06", 1), ("Town06", 2), ("Town01", 0)]):
        town = load_town(town_name)
        lane = [l for l in town.lanes if l.kind == "road" and l.slot == slot and l.length > 70][k % 2]
        pts = [(lane.geom.position(s, 0.0), np.degrees(lane.geom.heading_at(s))) for s in (5.0, lane.length - 8.0)]
        wps = np.array([[p[0], p[1], h] for p, h in pts])
        routes.append(RouteSpec(str(k), town_name, wps, Weather("Cloudy", "Noon")))
    path = tmp_path_factory.mktemp("suite") / "short.xml"
    write_routes(path, routes)
    return path


def strip_wall(results: dict) -> dict:
    for r in results["_checkpoint"]["records"]:
        r["meta"].pop("duration_system")
    return results


def run(suite, out, **kw) -> dict:
    return evaluate(RunConfig(agent=kw.pop("agent", "expert"), suite=str(suite), out=str(out), **kw), progress=False)


def test_run_writes_leaderboard_results_and_is_deterministic(short_suite, tmp_path):
    a = run(short_suite, tmp_path / "a", workers=2)
    b = run(short_suite, tmp_path / "b", workers=1)
    assert a["_checkpoint"]["progress"] == [3, 3]
    assert strip_wall(a) == strip_wall(b)
    assert [r["status"] for r in a["_checkpoint"]["records"]] == ["Completed"] * 3
    assert (tmp_path / "a" / "routes.csv").read_text().count("\n") == 4
    trace = load_trace(tmp_path / "a" / "traces" / "route_0_rep0.npz")
    assert len(trace["time"]) > 10 and comfort_metrics(trace)["mean_abs_accel"] > 0
    assert trace["predicted"].shape == (len(trace["time"]), 8, 2) and np.isfinite(trace["predicted"][:, 0]).all()
    with pytest.raises(RunError, match="--resume"):
        run(short_suite, tmp_path / "a")  # never overwrites a finished run


def test_agent_that_raises_or_returns_nan_is_marked_and_suite_goes_on(short_suite, tmp_path):
    res = run(short_suite, tmp_path / "r", agent="tests.fake_agents:RaisingAgent", routes="0,1")
    assert [r["status"] for r in res["_checkpoint"]["records"]] == ["Failed - Agent crashed"] * 2
    assert res["entry_status"] == "Finished with agent errors"
    rec = json.loads((tmp_path / "r" / "records" / "route_0_rep0.json").read_text())
    assert "boom" in rec["message"] and 0 < rec["score_route"] < 100
    res = run(short_suite, tmp_path / "n", agent="tests.fake_agents:NaNAgent", routes="2")
    assert res["_checkpoint"]["records"][0]["status"] == "Failed - Agent crashed"


def test_hung_agent_is_caught_by_the_watchdog(short_suite, tmp_path):
    start = time.monotonic()
    res = run(short_suite, tmp_path / "h", agent="tests.fake_agents:HangingAgent", routes="0,1", step_timeout=3.0,
              workers=2)
    assert [r["status"] for r in res["_checkpoint"]["records"]] == ["Failed - Agent crashed"] * 2
    assert time.monotonic() - start < 60
    saved = sorted(p.name for p in (tmp_path / "h" / "records").glob("*.json"))
    assert saved == ["route_0_rep0.json", "route_1_rep0.json"]  # parent-made records persist too
    rec = json.loads((tmp_path / "h" / "records" / "route_0_rep0.json").read_text())
    assert rec["duration_game"] == pytest.approx(0.9)  # the 9 steps driven before the hang are kept


def test_a_slow_starting_worker_is_not_taken_for_a_hung_agent(short_suite, tmp_path):
    """The step watchdog starts with the worker's first message; before it, the startup limit applies."""
    res = run(short_suite, tmp_path / "s", agent="tests.fake_agents:SlowSetupAgent", routes="0", step_timeout=2.0)
    assert res["_checkpoint"]["records"][0]["status"] == "Completed"
    res = run(short_suite, tmp_path / "t", agent="tests.fake_agents:SlowSetupAgent", routes="0", step_timeout=2.0,
              startup_timeout=1.0)
    assert res["_checkpoint"]["records"][0]["status"] == "Failed - Agent crashed"
    rec = json.loads((tmp_path / "t" / "records" / "route_0_rep0.json").read_text())
    assert "starting worker" in rec["message"]


def test_video_has_camera_and_bev_panels(short_suite, tmp_path):
    import cv2
    run(short_suite, tmp_path / "v", routes="0", video=True)
    cap = cv2.VideoCapture(str(tmp_path / "v" / "videos" / "route_0_rep0.mp4"))
    ok, frame = cap.read()
    assert ok and frame.shape == (480, 704, 3) and int(cap.get(cv2.CAP_PROP_FRAME_COUNT)) > 10
    assert frame[:160].std() > 5 and frame[160:].std() > 5  # both panels drawn


def test_shards_merge_to_the_single_run(short_suite, tmp_path):
    whole = run(short_suite, tmp_path / "whole", repetitions=2)
    parts = [tmp_path / f"s{i}" for i in range(3)]
    for i, p in enumerate(parts):
        part = run(short_suite, p, repetitions=2, shard=f"{i}/3")
        assert part["_checkpoint"]["progress"][1] == 2
    merged = merge(tmp_path / "merged", parts)
    assert strip_wall(merged) == strip_wall(whole)
    seeds = {json.loads(p.read_text())["seed"] for p in (tmp_path / "whole" / "records").glob("*.json")}
    assert len(seeds) == 6  # distinct seed per (route, repetition)


def test_resume_after_kill_mid_route_gives_the_same_results(short_suite, tmp_path):
    reference = run(short_suite, tmp_path / "ref")
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "drivebench.cli", "evaluate", "--agent", "expert", "--suite", str(short_suite),
           "--out", str(out), "--quiet"]
    proc = subprocess.Popen(cmd, cwd=ROOT, start_new_session=True)
    deadline = time.monotonic() + 120
    while not list((out / "records").glob("*.json")) and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(0.5)  # now inside the second route
    import os
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    done = len(list((out / "records").glob("*.json")))
    assert 1 <= done < 3
    resumed = run(short_suite, out, resume=True)
    assert strip_wall(resumed) == strip_wall(reference)


def test_bad_inputs_are_named_and_lose_nothing(short_suite, tmp_path):
    run(short_suite, tmp_path / "ok", routes="0")
    before = (tmp_path / "ok" / "results.json").read_text()
    with pytest.raises(ValueError, match="unknown agent 'pilot'"):
        run(short_suite, tmp_path / "ok", agent="pilot", resume=True)
    with pytest.raises(ValueError, match="unknown route id"):
        run(short_suite, tmp_path / "x", routes="7")
    with pytest.raises(RunError, match="no such file"):
        run(short_suite, tmp_path / "x", checkpoint=str(tmp_path / "missing.pt"))
    with pytest.raises(RunError, match="different settings"):
        run(short_suite, tmp_path / "ok", routes="1", resume=True)
    assert (tmp_path / "ok" / "results.json").read_text() == before


def test_regress_fails_on_a_real_drop_and_passes_without(short_suite, tmp_path):
    base = tmp_path / "base"
    run(short_suite, base)
    same = tmp_path / "same"
    run(short_suite, same)
    assert regress(str(base), str(same), max_ds_drop=1.0, max_route_drop=5.0).ok
    worse = tmp_path / "worse"
    run(short_suite, worse, agent="tests.fake_agents:RaisingAgent")
    result = regress(str(base), str(worse), max_ds_drop=1.0, max_route_drop=5.0)
    assert not result.ok and "FAIL" in result.report and "route 0" in result.report
    cli = subprocess.run([sys.executable, "-m", "drivebench.cli", "regress", "--baseline", str(base), "--results",
                          str(worse), "--max-ds-drop", "1"], cwd=ROOT, capture_output=True, text=True)
    assert cli.returncode == 1 and "FAIL" in cli.stdout


def test_a_misspelt_sensor_stops_the_run_before_any_route(short_suite, tmp_path):
    with pytest.raises(RunError, match=r"unknown sensor id 'rgbb'; known ids: rgb"):
        run(short_suite, tmp_path / "s", agent="tests.fake_agents:MisspeltSensorAgent", routes="0")
    assert not (tmp_path / "s" / "records").exists()
