"""benchmarks/route_line.py on hand-made geometry: a view's pose, and its place from a plan's line."""
import numpy as np

from agents.training.view_shift import shifted_pose
from drivebench.world.geometry import to_world
from tests.benchmark_scripts import load_benchmark


def test_a_view_shifted_left_of_a_line_is_that_far_left_of_it_and_turned_by_its_yaw():
    line = load_benchmark("route_line")
    heading = np.radians(30.0)
    driven = (10.0, 5.0, heading)                      # on the line through these two points
    previous = np.array([10.0, 5.0]) - 20 * np.array([np.cos(heading), np.sin(heading)])
    target = np.array([10.0, 5.0]) + 30 * np.array([np.cos(heading), np.sin(heading)])
    position, view_heading = shifted_pose(*driven, np.array([0.8, -0.1]))
    offset, yaw = line.place_from_line((*position, view_heading), previous, target)
    assert abs(offset - 0.8) < 1e-9 and abs(yaw + 0.1) < 1e-9
    ahead = to_world(np.array([25.0, 0.0]), np.array(driven[:2]), heading)   # ego-frame points back in the world
    left = to_world(np.array([3.0, -1.5]), np.array(driven[:2]), heading)    # 1.5 m to the right
    assert abs(line.place_from_line((*ahead, heading), previous, target)[0]) < 1e-9
    assert abs(line.place_from_line((*left, heading), previous, target)[0] + 1.5) < 1e-9
