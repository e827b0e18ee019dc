"""benchmarks/on_policy_plans.py: the expert's plan beside the agent's on the states the agent drove."""
import numpy as np

from tests.benchmark_scripts import load_benchmark
from tests.test_runner import run, short_suite  # noqa: F401 - the fixture

on_policy = load_benchmark("on_policy_plans")


def test_the_expert_s_own_plan_replayed_beside_itself_agrees_step_for_step(short_suite, tmp_path):  # noqa: F811
    """An agent that drives on the expert's plan: the replayed expert plans what the trace kept, for
    the same observation (a step off, and a moving car's plans differ by its 0.1 s of travel)."""
    out = tmp_path / "oracle"
    run(short_suite, out, agent="expert-waypoints", routes="2", contact_model="slide")
    frames, steps, worst = on_policy.route_frames(out, out, "2")
    assert worst <= on_policy.POSE_TOLERANCE and len(frames) > 10
    gap = max(float(np.abs(f["agent"] - f["expert"]).max()) for f in frames)
    assert gap < 1e-3
    moving = [f for f in frames if f["expert"][-1, 0] > 1.0]
    assert moving and all(abs(f["offset"]) < 0.5 for f in moving)
    table = on_policy.on_policy_table(frames)
    assert set(table["ego"]) <= {"all", "on its line", "beside it", "out of its lane"}
    assert (table["l1"] < 1e-3).all()


def test_the_ego_s_offset_splits_frames_on_its_line_beside_it_and_out_of_its_lane():
    assert on_policy.line_of(np.array([0.2, -1.0, 2.5])).tolist() == ["on its line", "beside it", "out of its lane"]
