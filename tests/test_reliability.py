"""The CI gate cannot pass by mistake, bad input is refused before anything runs, summaries agree."""
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from drivebench.reports.regress import regress
from drivebench.reports.tables import load_run, summary_text
from drivebench.routing.route_file import RouteFileError, RouteSpec, write_routes
from drivebench.routing.weather import Weather
from drivebench.runner.evaluate import RunConfig, RunError
from drivebench.runner.merge import merge
from drivebench.runner.rescore import rescore
from tests.test_runner import ROOT, run, short_suite  # noqa: F401 - the fixture


@pytest.fixture(scope="module")
def base_and_partial(short_suite, tmp_path_factory):  # noqa: F811
    """A 3-route baseline and a run of route 0 only, both by the expert."""
    root = tmp_path_factory.mktemp("gate")
    run(short_suite, root / "base", workers=2)
    run(short_suite, root / "partial", routes="0")
    return root / "base", root / "partial"


def test_regress_fails_when_routes_are_missing_unless_allowed(base_and_partial):
    base, partial = base_and_partial
    result = regress(str(base), str(partial), max_ds_drop=100.0)
    assert not result.ok and "2 route(s) missing from the results: 1 (rep 0), 2 (rep 0)" in result.report
    assert "differ in" not in result.report   # same agent, suite, seed and penalties
    assert regress(str(base), str(partial), max_ds_drop=100.0, allow_missing=True).ok
    extra = regress(str(partial), str(base), max_ds_drop=100.0)
    assert not extra.ok and "2 route(s) not in the baseline" in extra.report


def test_regress_refuses_runs_that_cannot_be_compared(base_and_partial, short_suite, tmp_path):  # noqa: F811
    base, _ = base_and_partial
    other = tmp_path / "seed1"
    run(short_suite, other, seed=1, routes="0,1,2")
    result = regress(str(base), str(other), max_ds_drop=100.0)
    assert not result.ok and "the runs differ in seed: baseline 0, results 1" in result.report


def test_a_path_without_a_run_is_an_error_naming_it(base_and_partial):
    base, _ = base_and_partial
    with pytest.raises(FileNotFoundError, match=f"{base / 'typo'}: no such results folder"):
        load_run(base / "typo")
    cli = subprocess.run([sys.executable, "-m", "drivebench.cli", "regress", "--baseline", str(base),
                          "--results", str(base / "typo"), "--max-ds-drop", "1"], cwd=ROOT, capture_output=True,
                         text=True)
    assert cli.returncode == 2 and f"{base / 'typo'}: no such results folder" in cli.stderr


def test_regress_on_an_empty_run_fails_cleanly(base_and_partial, tmp_path):
    base, partial = base_and_partial
    empty = tmp_path / "empty"
    shutil.copytree(partial, empty)
    shutil.rmtree(empty / "records")
    result = regress(str(base), str(empty), max_ds_drop=1.0)
    assert not result.ok and "3 route(s) missing" in result.report
    with pytest.raises(ValueError, match="the baseline holds no finished route"):
        regress(str(empty), str(base), max_ds_drop=1.0)


def test_a_truncated_file_is_named(base_and_partial, tmp_path):
    _, partial = base_and_partial
    broken = tmp_path / "broken"
    shutil.copytree(partial, broken)
    text = (broken / "run.json").read_text()
    (broken / "run.json").write_text(text[: len(text) // 2])
    with pytest.raises(ValueError, match=f"{broken / 'run.json'}: not valid JSON"):
        load_run(broken)


@pytest.mark.parametrize("selection", ["5-3", ",", ""])
def test_an_empty_route_selection_is_refused_before_anything_runs(short_suite, tmp_path, selection):  # noqa: F811
    with pytest.raises(RouteFileError, match="--routes"):
        run(short_suite, tmp_path / "e", routes=selection)
    assert not (tmp_path / "e").exists()


@pytest.mark.parametrize("field, value", [("workers", 0), ("workers", -1), ("step_timeout", 0.0),
                                          ("retries", -1), ("repetitions", 0)])
def test_nonsense_run_settings_are_refused(field, value):
    with pytest.raises(RunError, match="expected"):
        RunConfig(agent="expert", **{field: value})


def test_negative_allowed_drops_are_refused(base_and_partial):
    base, _ = base_and_partial
    with pytest.raises(ValueError, match="--max-ds-drop -5"):
        regress(str(base), str(base), max_ds_drop=-5)


def test_merge_refuses_its_own_input_as_output_and_a_shard_twice(short_suite, tmp_path):  # noqa: F811
    parts = [tmp_path / f"s{i}" for i in range(2)]
    for i, p in enumerate(parts):
        run(short_suite, p, routes="0,1", shard=f"{i}/2")
    before = (parts[0] / "run.json").read_text()
    with pytest.raises(RunError, match="is one of the shards"):
        merge(parts[0], parts)
    assert (parts[0] / "run.json").read_text() == before
    with pytest.raises(RunError, match="given twice"):
        merge(tmp_path / "m", [parts[0], parts[0], parts[1]])
    copy = tmp_path / "copy"
    shutil.copytree(parts[0], copy)
    with pytest.raises(RunError, match="shard 0/2 appears in more than one folder"):
        merge(tmp_path / "m", [parts[0], copy, parts[1]])
    # a merge that lacks a shard says one thing: the leaderboard's DS over all jobs, the finished apart
    merged = merge(tmp_path / "half", [parts[0]])
    results, run_info, records = load_run(tmp_path / "half")
    text = summary_text(results, run_info, records)
    ds = float(results["values"][0])
    assert merged["_checkpoint"]["progress"] == [1, 2] and ds == pytest.approx(50.0, abs=0.5)
    assert f"DS: {ds:.3f} +- " in text and "across 2 routes (1 not run count 0" in text


def _suite(tmp_path, town: str, waypoints) -> Path:
    path = tmp_path / "bad.xml"
    write_routes(path, [RouteSpec("7", town, np.array(waypoints, float), Weather("Cloudy", "Noon"))])
    return path


def test_route_file_problems_stop_the_run_in_the_parent(tmp_path):
    with pytest.raises(RunError, match=r"route 7: unknown town 'Town99'"):
        run(_suite(tmp_path, "Town99", [[0, 0, 0], [50, 0, 0]]), tmp_path / "t")
    with pytest.raises(RunError, match=r"route 7: route 7 waypoint #0 at \(x=5000.0.*move it onto a lane"):
        run(_suite(tmp_path, "Town01", [[5000, 5000, 0], [5100, 5000, 0]]), tmp_path / "w")
    assert not (tmp_path / "t").exists() and not (tmp_path / "w").exists()
    cli = subprocess.run([sys.executable, "-m", "drivebench.cli", "evaluate", "--agent", "expert", "--suite",
                          str(tmp_path / "bad.xml"), "--out", str(tmp_path / "c"), "--quiet"], cwd=ROOT,
                         capture_output=True, text=True)
    assert cli.returncode == 2 and "waypoint #0" in cli.stderr and "Traceback" not in cli.stderr


def test_an_agent_that_cannot_be_set_up_is_reported_with_its_own_error(short_suite, tmp_path):  # noqa: F811
    cli = subprocess.run([sys.executable, "-m", "drivebench.cli", "evaluate", "--agent",
                          "tests.fake_agents:BrokenSetupAgent", "--suite", str(short_suite), "--out",
                          str(tmp_path / "b"), "--quiet"], cwd=ROOT, capture_output=True, text=True)
    assert cli.returncode == 2 and "Traceback" not in cli.stderr
    assert ("could not be set up: FileNotFoundError: weights.safetensors not found" in cli.stderr)


def test_a_second_writer_is_refused_and_a_stale_lock_taken_over(base_and_partial, short_suite, tmp_path):  # noqa: F811
    import os
    import socket

    from drivebench.runner.lock import LOCK_FILE, FolderLocked
    _, partial = base_and_partial
    out = tmp_path / "locked"
    shutil.copytree(partial, out)
    lock = out / LOCK_FILE
    lock.write_text(json.dumps({"pid": os.getpid(), "host": socket.gethostname(), "since": "now"}))
    with pytest.raises(FolderLocked, match=f"being written by another drivebench \\(pid {os.getpid()}"):
        run(short_suite, out, routes="0", resume=True)
    lock.write_text(json.dumps({"pid": 2 ** 22 + 12345, "host": socket.gethostname(), "since": "long ago"}))
    res = run(short_suite, out, routes="0", resume=True)   # its writer is gone: the lock is stale
    assert res["_checkpoint"]["progress"] == [1, 1] and not lock.exists()


def test_agent_faults_are_the_agents_and_keep_what_was_driven(short_suite, tmp_path):  # noqa: F811
    res = run(short_suite, tmp_path / "x", agent="tests.fake_agents:ExitingAgent", routes="0")
    rec = res["_checkpoint"]["records"][0]
    saved = json.loads((tmp_path / "x" / "records" / "route_0_rep0.json").read_text())
    assert rec["status"] == "Failed - Agent crashed" and "while the agent was running" in saved["message"]
    assert saved["score_route"] > 0 and saved["duration_game"] == pytest.approx(1.4)   # 14 steps driven, no retry
    res = run(short_suite, tmp_path / "n", agent="tests.fake_agents:NoneAgent", routes="0")
    saved = json.loads((tmp_path / "n" / "records" / "route_0_rep0.json").read_text())
    assert saved["status"] == "Failed - Agent crashed" and "returned NoneType None" in saved["message"]
    assert saved["score_route"] > 0 and saved["duration_game"] == pytest.approx(1.1)
    assert (tmp_path / "n" / "logs" / "route_0_rep0.log").read_text().startswith("Traceback")


def test_ctrl_c_says_what_was_saved_and_how_to_resume(short_suite, tmp_path):  # noqa: F811
    import os
    import signal
    import time
    out = tmp_path / "int"
    proc = subprocess.Popen([sys.executable, "-m", "drivebench.cli", "evaluate", "--agent", "expert", "--suite",
                             str(short_suite), "--out", str(out), "--quiet"], cwd=ROOT, stderr=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True, start_new_session=True,
                            # a shell's background job (`cmd &`) inherits SIGINT ignored: restore the default
                            # so that the child's Python turns Ctrl-C into KeyboardInterrupt as in a terminal
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 120
    while not list((out / "records").glob("*.json")) and time.monotonic() < deadline:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGINT)       # as a terminal's Ctrl-C: the whole process group
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "Traceback" not in err
    assert "finished route(s) are saved in" in err and f"--out {out} --quiet --resume" in err


def test_a_parent_made_record_keeps_the_reported_infractions(short_suite):  # noqa: F811
    from drivebench.routing.suites import load_suite
    from drivebench.runner.evaluate import RunningJob, failed_record
    from drivebench.runner.jobs import make_jobs
    job = make_jobs(load_suite(str(short_suite)), 1, 0)[0]
    running = RunningJob(job, process=None, last_beat=0.0, sim_time=12.3, rc=40.0)
    running.infractions.append({"key": "collisions_vehicle", "message": "Agent collided ...", "position": [1.0, 2.0],
                                "time": 11.0})
    rec = failed_record(running, "Failed - Agent crashed", "watchdog", "longest6")
    assert (rec.score_route, rec.duration_game, rec.count("collisions_vehicle")) == (40.0, 12.3, 1)
    assert rec.score_penalty == pytest.approx(0.6)      # the vehicle-collision coefficient


def test_regress_says_whether_the_same_weights_drove(base_and_partial, tmp_path):
    base, _ = base_and_partial
    for name, digest in (("old", "aaaa"), ("new", "bbbb")):
        shutil.copytree(base, tmp_path / name)
        run_info = json.loads((tmp_path / name / "run.json").read_text())
        run_info["agent_provenance"] = {"weights": "w.safetensors", "weights_sha256": digest}
        (tmp_path / name / "run.json").write_text(json.dumps(run_info))
    assert "weights: baseline aaaa, results bbbb (different)" in regress(str(tmp_path / "old"), str(tmp_path / "new"),
                                                                         max_ds_drop=0.0).report
    assert "weights:" not in regress(str(base), str(base), max_ds_drop=0.0).report


def test_a_baseline_from_before_the_penalties_rename_still_gates(base_and_partial, tmp_path):
    base, _ = base_and_partial
    old = tmp_path / "old"
    shutil.copytree(base, old)
    run_info = json.loads((old / "run.json").read_text())
    run_info["preset"] = run_info.pop("penalties")
    (old / "run.json").write_text(json.dumps(run_info))
    assert load_run(old)[1]["penalties"] == "longest6"
    assert regress(str(old), str(base), max_ds_drop=0.0).ok


def test_a_baseline_scored_by_older_rules_fails_until_rescored(base_and_partial, tmp_path):
    base, _ = base_and_partial
    old = tmp_path / "old"
    shutil.copytree(base, old)
    run_info = json.loads((old / "run.json").read_text())
    del run_info["scoring_rules"]                         # written before the rules had a version
    (old / "run.json").write_text(json.dumps(run_info))
    result = regress(str(old), str(base), max_ds_drop=100.0)
    assert not result.ok and "the runs differ in scoring_rules: baseline 1, results 2" in result.report
    rescore(old, tmp_path / "rescored")                    # its traces replay today's rules
    assert regress(str(tmp_path / "rescored"), str(base), max_ds_drop=0.0).ok


def planted(base: Path, out: Path, penalties: list[float], weights: str = "aaaa") -> Path:
    """A copy of `base` whose routes score RC x the given infraction scores, driven by `weights`."""
    shutil.copytree(base, out)
    scores = []
    for path, penalty in zip(sorted((out / "records").glob("*.json")), penalties, strict=True):
        rec = json.loads(path.read_text())
        rec["score_penalty"] = penalty
        path.write_text(json.dumps(rec))
        scores.append(rec["score_route"] * penalty)
    res = json.loads((out / "results.json").read_text())
    res["_checkpoint"]["global_record"]["scores"]["score_composed"] = float(np.mean(scores))
    (out / "results.json").write_text(json.dumps(res))
    run_info = json.loads((out / "run.json").read_text())
    run_info["agent_provenance"] = {"weights": "w.safetensors", "weights_sha256": weights}
    (out / "run.json").write_text(json.dumps(run_info))
    return out


def planted_completion(base: Path, out: Path, completions: list[float], penalty: float = 0.5) -> Path:
    """A copy of `base` whose routes reach the given route completions, each at infraction score
    `penalty` (DS = RC x penalty)."""
    shutil.copytree(base, out)
    for path, rc in zip(sorted((out / "records").glob("*.json")), completions, strict=True):
        rec = json.loads(path.read_text())
        rec.update(score_route=rc, score_penalty=penalty)         # DS is their product (RouteRecord)
        path.write_text(json.dumps(rec))
    res = json.loads((out / "results.json").read_text())
    res["_checkpoint"]["global_record"]["scores"].update(score_route=float(np.mean(completions)),
                                                         score_composed=float(np.mean(completions)) * penalty)
    (out / "results.json").write_text(json.dumps(res))
    run_info = json.loads((out / "run.json").read_text())
    run_info["agent_provenance"] = {"weights": "w.safetensors", "weights_sha256": "aaaa"}
    (out / "run.json").write_text(json.dumps(run_info))
    return out


def test_the_completion_gate_catches_a_route_newly_left_unfinished_where_ds_cannot(base_and_partial, tmp_path):
    """Route 0's completion is chaotic across the noise runs, routes 1 and 2 always finish: a run
    stuck half-way on route 1 fails the completion gate while its DS drop (25 points of a route
    whose DS the noise moves) passes the DS gate; the same drop on route 0 passes both."""
    base, _ = base_and_partial
    ref = planted_completion(base, tmp_path / "ref", [60.0, 100.0, 100.0], penalty=0.2)
    noise = [str(planted_completion(base, tmp_path / f"jitter{k}", [rc, 100.0, 100.0], penalty=pen))
             for k, (rc, pen) in enumerate(((20.0, 0.6), (100.0, 0.1), (40.0, 0.5), (80.0, 0.9)))]
    stuck = planted_completion(base, tmp_path / "stuck", [60.0, 50.0, 100.0], penalty=0.2)
    ds_only = regress(str(ref), str(stuck), max_ds_drop=20.0, max_route_drop=20.0, noise=noise)
    assert ds_only.ok, ds_only.report
    gated = regress(str(ref), str(stuck), max_ds_drop=20.0, max_route_drop=20.0, noise=noise, max_rc_drop=20.0)
    assert not gated.ok and "route 1 (rep 0" in gated.report and "RC 100.0 -> 50.0" in gated.report
    assert "route 0 " not in gated.report.split("FAIL", 1)[1]
    chaotic = planted_completion(base, tmp_path / "chaotic", [20.0, 100.0, 100.0], penalty=0.2)
    assert regress(str(ref), str(chaotic), max_ds_drop=20.0, noise=noise, max_rc_drop=20.0).ok
    with pytest.raises(ValueError, match="max-rc-drop"):
        regress(str(ref), str(ref), max_ds_drop=2.0, max_rc_drop=-1.0)


def test_noise_runs_widen_the_gate_only_where_the_noise_moves_the_score(base_and_partial, tmp_path):
    """A route that jitter moves (route 0 here) may move as much in the results; a route that no
    jitter moves is gated as tightly as without noise runs, and so is the suite when the noise is small."""
    base, _ = base_and_partial
    ref = planted(base, tmp_path / "ref", [0.5, 0.5, 0.5])
    noise = [str(planted(base, tmp_path / f"jitter{k}", [p, 0.5, 0.5])) for k, p in enumerate((0.1, 0.9, 0.3))]
    chaotic = planted(base, tmp_path / "chaotic", [0.2, 0.5, 0.5])       # route 0 -30 DS: within its noise
    assert not regress(str(ref), str(chaotic), max_ds_drop=2.0, max_route_drop=20.0).ok
    gated = regress(str(ref), str(chaotic), max_ds_drop=2.0, max_route_drop=20.0, noise=noise)
    assert gated.ok, gated.report
    assert "jittered re-run(s)" in gated.report
    stable = planted(base, tmp_path / "stable", [0.5, 0.25, 0.5])        # route 1 -25 DS: no jitter moved it
    result = regress(str(ref), str(stable), max_ds_drop=20.0, max_route_drop=20.0, noise=noise)
    assert not result.ok and "route 1 " in result.report
    tight = [str(planted(base, tmp_path / f"tight{k}", [p, 0.5, 0.5]))
             for k, p in enumerate((0.495, 0.505, 0.498, 0.502, 0.5))]
    small = regress(str(ref), str(chaotic), max_ds_drop=2.0, noise=tight)  # suite -10 DS, noise std 0.1
    assert not small.ok and "more than 2.000" in small.report


def test_a_route_the_noise_runs_end_otherwise_is_gated_only_through_the_suite(base_and_partial, tmp_path):
    """Session 40's false alarm: a route finished in all runs but one (a normal bound from their spread
    is about 30 points below 100) ended blocked early on another machine with nothing changed; such a
    route is a mixture, so it is not gated alone, while a route every run ends alike still is, and
    the run's host difference is reported."""
    base, _ = base_and_partial
    ref = planted_completion(base, tmp_path / "ref", [100.0, 100.0, 100.0])
    noise = [str(planted_completion(base, tmp_path / f"jitter{k}", [rc, 100.0, 100.0]))
             for k, rc in enumerate((100.0, 100.0, 68.7, 100.0, 100.0, 100.0))]
    blocked = planted_completion(base, tmp_path / "blocked", [14.6, 100.0, 100.0])
    run_info = json.loads((blocked / "run.json").read_text())
    host = {**run_info["environment"], "cpu": "another CPU"}
    (blocked / "run.json").write_text(json.dumps({**run_info, "environment": host}))
    gate = dict(max_ds_drop=20.0, max_route_drop=20.0, max_rc_drop=30.0, noise=noise)  # one route: 1/3 of the suite
    result = regress(str(ref), str(blocked), **gate)
    assert result.ok, result.report
    assert "the 1 route(s) the noise runs end otherwise, allowed inf, only through the suite" in result.report
    assert f"host: cpu: {run_info['environment']['cpu']} -> another CPU" in result.report
    stuck = planted_completion(base, tmp_path / "stuck", [100.0, 50.0, 100.0])   # route 1: 100 in every run
    failed = regress(str(ref), str(stuck), **gate)
    assert not failed.ok and "route 1 (rep 0" in failed.report
    stopped = planted_completion(base, tmp_path / "stopped", [0.0, 0.0, 0.0])
    assert not regress(str(ref), str(stopped), **gate).ok


def test_a_new_run_is_gated_against_the_noises_mean_not_the_baselines_own_draw(base_and_partial, tmp_path):
    """The baseline is one draw of the runs with nothing changed: when it happens to be the lowest,
    gating against it would let a run as low pass however tight the other draws lie."""
    base, _ = base_and_partial
    ref = planted(base, tmp_path / "ref", [0.5, 0.5, 0.5])
    noise = [str(planted(base, tmp_path / f"high{k}", [0.6, 0.5, 0.5])) for k in range(5)]
    assert regress(str(ref), str(ref), max_ds_drop=2.0).ok                    # no noise runs: the baseline itself
    result = regress(str(ref), str(ref), max_ds_drop=2.0, noise=noise, noise_alpha=0.4)
    assert not result.ok and "below the mean of the baseline and its noise runs, 52.778" in result.report


def test_the_noise_bound_is_students_prediction_bound():
    from drivebench.reports.regress import t_quantile
    assert t_quantile(0.999, 4) == pytest.approx(7.173, abs=2e-3)      # tables of Student's t
    assert t_quantile(0.975, 10) == pytest.approx(2.228, abs=2e-3)
    assert t_quantile(0.999, 1) == pytest.approx(318.31, rel=1e-3)


def test_noise_runs_must_repeat_the_baseline(base_and_partial, tmp_path):
    base, partial = base_and_partial
    ref = planted(base, tmp_path / "ref", [0.5, 0.5, 0.5])
    other = planted(base, tmp_path / "other", [0.5, 0.5, 0.5], weights="bbbb")
    with pytest.raises(ValueError, match="other/run.json: driven by weights bbbb"):
        regress(str(ref), str(ref), max_ds_drop=2.0, noise=[str(other)])
    short = tmp_path / "short"
    shutil.copytree(partial, short)
    run_info = json.loads((short / "run.json").read_text())
    run_info["agent_provenance"] = {"weights": "w.safetensors", "weights_sha256": "aaaa"}
    (short / "run.json").write_text(json.dumps(run_info))
    with pytest.raises(ValueError, match="short: a noise run must hold every route"):
        regress(str(ref), str(ref), max_ds_drop=2.0, noise=[str(short)])


def test_the_ego_model_is_recorded_and_a_resume_with_another_is_refused(short_suite, tmp_path):  # noqa: F811
    out = tmp_path / "fit"
    run(short_suite, out, agent="tests.fake_agents:KerbAgent", routes="2", ego_model="carla-fit")
    assert json.loads((out / "run.json").read_text())["ego_model"] == "carla-fit"
    with pytest.raises(RunError, match="ego_model"):
        run(short_suite, out, agent="tests.fake_agents:KerbAgent", routes="2", resume=True)
    with pytest.raises(RunError, match="--ego-model 'go-kart'"):
        run(short_suite, tmp_path / "bad", agent="tests.fake_agents:KerbAgent", routes="2", ego_model="go-kart")


def test_the_contact_model_is_recorded_and_a_resume_with_another_is_refused(short_suite, tmp_path):  # noqa: F811
    out = tmp_path / "kerb"
    res = run(short_suite, out, agent="tests.fake_agents:KerbAgent", routes="2", contact_model="pin")
    assert json.loads((out / "run.json").read_text())["contact_model"] == "pin"
    assert res["_checkpoint"]["progress"] == [1, 1]
    with pytest.raises(RunError, match="contact_model"):
        run(short_suite, out, agent="tests.fake_agents:KerbAgent", routes="2", resume=True, contact_model="slide")


def test_a_resumed_run_keeps_the_commit_and_host_it_began_with_and_names_each_later_writer(short_suite, tmp_path):  # noqa: F811
    from drivebench.code_version import code_commit
    from drivebench.environment import environment
    out = tmp_path / "parked"
    run(short_suite, out, agent="tests.fake_agents:KerbAgent", routes="1,2")
    began = {**json.loads((out / "run.json").read_text()), "code": "0ld", "environment": {"cpu": "old CPU"}}
    (out / "run.json").write_text(json.dumps(began))                 # as if begun elsewhere by other code
    run(short_suite, out, agent="tests.fake_agents:KerbAgent", routes="1,2", resume=True)
    assert json.loads((out / "run.json").read_text()) == began       # finished: its file stays as it is
    (out / "records" / "route_2_rep0.json").unlink()                  # parked with a route left to drive
    for _ in range(2):
        run(short_suite, out, agent="tests.fake_agents:KerbAgent", routes="1,2", resume=True)
        (out / "records" / "route_2_rep0.json").unlink()
    resumed = json.loads((out / "run.json").read_text())
    assert resumed["code"] == "0ld" and resumed["environment"] == {"cpu": "old CPU"}
    assert resumed["resumed_by"] == [{"code": code_commit(), "environment": environment()}]   # named once


def test_the_same_weights_in_another_checkout_resume_the_same_run_and_other_weights_do_not():
    from drivebench.runner.evaluate import run_differences
    def run(path: str, digest: str) -> dict:
        return {"agent": "transfuser", "seed": 0, "checkpoint": path,
                "agent_provenance": {"runtime": "onnxruntime", "weights": path, "weights_sha256": digest}}
    here = run("/work/run/agents/weights/candidates/t.safetensors", "2665")
    assert run_differences(here, run("/elsewhere/agents/weights/candidates/t.safetensors", "2665")) == []
    assert run_differences(here, run("/work/run/agents/weights/candidates/t.safetensors", "9999")) == [
        "checkpoint", "agent_provenance"]
    assert run_differences({"agent": "expert"}, {"agent": "expert", "seed": 1}) == ["seed"]
    host = {**here, "environment": {"cpu": "another CPU", "libraries": {"onnxruntime": "0.1"}}}
    assert run_differences(here, host) == []        # a parked run resumes on the next machine


def test_a_worker_whose_parent_is_gone_stops_without_logging_a_simulator_fault(tmp_path):
    """A session's end kills the evaluation's parent; its workers' next heartbeat meets a closed pipe.
    That is no fault of the route: the worker exits (SystemExit, which run_logged does not catch or log)."""
    import multiprocessing
    from drivebench.runner.worker import parent_beat
    parent, child = multiprocessing.Pipe()
    beat = parent_beat(child)
    beat("act", 1.0, 2.0)
    assert parent.recv() == ("act", 1.0, 2.0, [])         # a live parent hears it
    parent.close()
    with pytest.raises(SystemExit):
        for _ in range(100):                               # the OS may buffer a send or two first
            beat("act", 1.0, 2.0, [{"key": "x"}] * 1000)
