"""The open-loop turn table on hand-made waypoints: which frames are turns, and how much of the
expert's turn a network's waypoints make."""
import numpy as np

from agents.training.frames import frame_kind
from agents.training.open_loop import curvature, pick_frames, turn_table


def arc(curv: float, length: float) -> np.ndarray:
    """Four waypoints along a circle of curvature `curv` (left +), the last `length` metres on."""
    s = np.linspace(length / 4, length, 4)
    if curv == 0:
        return np.stack([s, np.zeros(4)], 1)
    return np.stack([np.sin(curv * s) / curv, (1 - np.cos(curv * s)) / curv], 1)


def test_frames_are_named_by_the_expert_s_last_waypoint():
    last = np.array([[10.0, 2.0], [10.0, -2.0], [10.0, 0.1], [1.0, 0.0], [10.0, 0.6]])
    assert frame_kind(last).tolist() == ["left", "right", "straight", "standing", ""]


def test_curvature_of_a_point_on_a_circle_is_the_circle_s():
    assert np.isclose(curvature(arc(0.05, 12.0)[-1:])[0], 0.05)
    assert np.isclose(curvature(arc(-0.1, 8.0)[-1:])[0], -0.1)


def test_a_network_that_turns_half_as_sharply_has_half_the_gain_toward_either_side():
    expert = np.stack([arc(0.05, 12.0)] * 3 + [arc(-0.05, 12.0)] * 3 + [arc(0.0, 12.0)] * 2)
    network = np.stack([arc(0.025, 12.0)] * 3 + [arc(-0.025, 12.0)] * 3 + [arc(0.0, 12.0)] * 2)
    table = turn_table(expert, network, frame_kind(expert[:, -1])).set_index("kind")
    assert np.isclose(table.loc["left", "curvature_gain"], 0.5, atol=0.01)
    assert np.isclose(table.loc["right", "curvature_gain"], 0.5, atol=0.01)
    assert 0.4 < table.loc["right", "lateral_gain"] < 0.6 and table.loc["right", "expert_lateral"] > 0
    assert table.loc["straight", "l1"] == 0.0 and np.isnan(table.loc["straight", "lateral_gain"])


def test_a_slower_plan_on_the_same_circle_keeps_its_curvature_but_not_its_lateral_offset():
    expert, network = arc(0.05, 12.0)[None], arc(0.05, 6.0)[None]
    row = turn_table(expert, network, np.array(["left"])).iloc[0]
    assert np.isclose(row.curvature_gain, 1.0, atol=0.01) and row.lateral_gain < 0.3


def test_frames_are_drawn_up_to_a_number_of_each_kind():
    kinds = np.array(["left"] * 5 + ["straight"] * 50 + [""] * 3)
    picked = pick_frames(kinds, 4, seed=0)
    assert len(picked) == 8 and (kinds[picked] != "").all() and np.array_equal(picked, pick_frames(kinds, 4, seed=0))


def test_a_plan_that_creeps_where_the_expert_stood_does_not_make_the_controller_brake():
    standing = np.zeros((4, 4, 2))
    creeping = np.stack([arc(0.0, 1.2)] * 2 + [np.zeros((4, 2))] * 2)     # 0.3 m per 0.5 s: 0.6 m/s
    row = turn_table(standing, creeping, np.array(["standing"] * 4)).iloc[0]
    assert row.expert_brakes == 1.0 and row.network_brakes == 0.5


def test_a_path_plan_s_own_speed_decides_its_brakes_not_its_derived_waypoints():
    """A path plan derives creeping waypoints from its expectation; its agent's stop rule may still
    stop it, and the table reads the speed the agent would ask for."""
    standing = np.zeros((4, 4, 2))
    creeping = np.stack([arc(0.0, 1.2)] * 4)                            # 0.6 m/s each
    row = turn_table(standing, creeping, np.array(["standing"] * 4), np.array([0.0, 0.0, 0.0, 0.6])).iloc[0]
    assert row.network_brakes == 0.75


def test_red_lamps_groups_and_rows_read_braking_and_reach():
    from tests.benchmark_scripts import load_benchmark
    lamps = load_benchmark("red_lamps")
    standing = np.zeros((4, 2))                                   # every waypoint at the car: standing
    keeping = np.stack([np.arange(1, 5) * 2.5, np.zeros(4)], 1)   # 10 m in 2 s at 5 m/s: reach 1
    slowing = np.stack([np.array([1.0, 1.8, 2.4, 3.0]), np.zeros(4)], 1)   # reach 0.3 at 5 m/s
    labels = np.stack([standing, standing, slowing, slowing, keeping])
    speed = np.array([0.0, 0.0, 5.0, 5.0, 5.0])
    red = np.array([4, 0, 12, 0, 3])
    groups = lamps.frame_groups(labels, speed, red)
    assert [np.flatnonzero(m).tolist() for m in groups.values()] == [[0], [1], [], [], [2], [3]]   # no move-off
    assert np.allclose(lamps.reach(labels[2:], speed[2:]), [0.3, 0.3, 1.0])
    row = lamps.group_row("standing, red lamp in view", labels[[0, 0]], np.stack([standing, keeping]),
                          np.array([0.0, 5.0]), speed[[0, 0]], np.array([2, 4]))
    assert row["expert_brakes"] == 1.0 and row["network_brakes"] == 0.5
    assert row["1-2 px"] == "1.00 / 1.00 (1)" and row["3-4 px"] == "0.00 / 1.00 (1)" and row["5-8 px"] == ""
    row = lamps.group_row("slowing, no red lamp", labels[[2, 3]], np.stack([slowing, keeping]),
                          np.zeros(2), speed[[2, 3]], red[[2, 3]])
    assert row["expert_reach"] == 0.3 and row["network_reach"] == 0.65 and row["network_slows"] == 0.5
    assert "1-2 px" not in row


def test_red_lamps_tells_a_move_off_from_standing_and_reads_it_like_standing():
    """A frame below walking pace whose expert plan leaves is a move-off: does the controller brake on
    each plan there, as on a standing frame."""
    from tests.benchmark_scripts import load_benchmark
    lamps = load_benchmark("red_lamps")
    plan_to = lambda d: np.stack([np.linspace(d / 4, d, 4), np.zeros(4)], axis=1)   # noqa: E731
    labels = np.stack([plan_to(0.5), plan_to(4.0), plan_to(4.0), plan_to(4.0), plan_to(30.0)])
    groups = lamps.frame_groups(labels, np.array([0.0, 0.2, 0.2, 5.0, 8.0]), np.array([3, 0, 5, 0, 0]))
    assert [np.flatnonzero(m).tolist() for m in groups.values()] == [[0], [], [2], [1], [], [3]]
    expert = np.stack([plan_to(4.0)] * 4)                      # 2 m/s desired: the controller drives
    network = np.stack([plan_to(0.5)] * 3 + [plan_to(4.0)])    # 0.25 m/s: it brakes
    row = lamps.group_row("moving off, red lamp in view", expert, network, np.array([0.25, 0.25, 0.25, 2.0]),
                          np.zeros(4), np.array([1, 2, 3, 12]))
    assert row["expert_brakes"] == 0.0 and row["network_brakes"] == 0.75
    assert row["1-2 px"] == "1.00 / 0.00 (2)" and row["9-more px"] == "0.00 / 0.00 (1)"


def test_open_loop_errors_keep_the_side_of_a_lateral_error():
    """A plan 1 m left of the expert's on one frame and 1 m right on another: the absolute error is 1 m
    on both, the signed mean 0; two frames left of it give +1."""
    import numpy as np
    import pandas as pd
    from tests.benchmark_scripts import load_benchmark
    errors = load_benchmark("open_loop_errors")
    truth = np.tile(np.array([[2.0, 0.0], [4.0, 0.0], [6.0, 0.0], [8.0, 0.0]]), (2, 1, 1))
    frames = pd.DataFrame({"command": ["follow"] * 2, "target": ["ahead"] * 2, "expert": ["driving"] * 2,
                           "speed_bin": ["5-10"] * 2})
    both = truth + np.array([[[0.0, 1.0]], [[0.0, -1.0]]])
    table = errors.error_table(frames, truth, both)
    assert table.loc["all", "across"] == 1.0 and table.loc["all", "left"] == 0.0
    table = errors.error_table(frames, truth, truth + np.array([0.0, 1.0]))
    assert table.loc["command=follow", "left"] == 1.0
