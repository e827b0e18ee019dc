"""benchmarks/replay_trace.py: a run's trace replays its route without the agent, pose for pose."""
import shutil

import numpy as np

from tests.benchmark_scripts import load_benchmark
from tests.test_runner import run, short_suite  # noqa: F401 - the fixture

replay_trace = load_benchmark("replay_trace")


def test_a_trace_replays_its_route_pose_for_pose_and_a_changed_control_is_caught(short_suite, tmp_path):  # noqa: F811
    out = tmp_path / "kerb"
    run(short_suite, out, agent="tests.fake_agents:KerbAgent", routes="2", contact_model="slide")
    trace = np.load(out / "traces" / "route_2_rep0.npz")
    seen = []
    env, steps, worst = replay_trace.replay(out, "2", at=(3.0,), visit=lambda e: seen.append(e.world.time))
    assert worst <= replay_trace.POSE_TOLERANCE and seen and abs(seen[0] - 3.0) < 0.11
    env, steps, worst = replay_trace.replay(out, "2")
    assert steps == len(trace["data"]) and worst <= replay_trace.POSE_TOLERANCE
    assert "touching" in replay_trace.describe(env)[0]
    tampered = tmp_path / "tampered"            # the same run with one step's steering changed
    shutil.copytree(out, tampered)
    data, columns = trace["data"].copy(), [str(c) for c in trace["columns"]]
    data[20:, columns.index("steer")] += 0.5
    np.savez(tampered / "traces" / "route_2_rep0.npz", columns=trace["columns"], data=data, events=trace["events"])
    _, steps, worst = replay_trace.replay(tampered, "2")
    assert worst > replay_trace.POSE_TOLERANCE and steps < len(data)
