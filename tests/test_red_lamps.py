"""benchmarks/red_lamps.py's frame groups and rows: a frame below walking pace whose expert plan leaves
is a move-off, read like a standing frame (does the controller brake on the plan), on hand-made labels."""
import numpy as np

from tests.benchmark_scripts import load_benchmark


def plan_to(distance: float) -> np.ndarray:
    """Four waypoints straight ahead, the last at `distance` metres."""
    return np.stack([np.linspace(distance / 4, distance, 4), np.zeros(4)], axis=1)


def test_standing_moving_off_and_slowing_frames_are_told_apart():
    rl = load_benchmark("red_lamps")
    labels = np.stack([plan_to(0.5), plan_to(4.0), plan_to(4.0), plan_to(4.0), plan_to(30.0)])
    speed = np.array([0.0, 0.2, 0.2, 5.0, 8.0])
    red = np.array([3, 0, 5, 0, 0])
    groups = rl.frame_groups(labels, speed, red)
    assert groups["standing, red lamp in view"].tolist() == [True, False, False, False, False]
    assert groups["moving off, no red lamp"].tolist() == [False, True, False, False, False]
    assert groups["moving off, red lamp in view"].tolist() == [False, False, True, False, False]
    assert groups["slowing, no red lamp"].tolist() == [False, False, False, True, False]   # 4 of 10 m in 2 s
    assert sum(m.sum() for m in groups.values()) == 4          # 30 m in 2 s at 8 m/s is in no group


def test_a_move_off_row_says_how_often_the_controller_brakes_on_each_plan():
    rl = load_benchmark("red_lamps")
    expert = np.stack([plan_to(4.0)] * 4)                      # 2 m/s desired: the controller drives
    network = np.stack([plan_to(0.5), plan_to(0.5), plan_to(0.5), plan_to(4.0)])   # 0.25 m/s: it brakes
    row = rl.group_row("moving off, red lamp in view", expert, network, np.array([0.25, 0.25, 0.25, 2.0]),
                       np.zeros(4), np.array([1, 2, 3, 12]))
    assert row["expert_brakes"] == 0.0 and row["network_brakes"] == 0.75
    assert row["1-2 px"] == "1.00 / 0.00 (2)" and row["9-more px"] == "0.00 / 0.00 (1)"
