import numpy as np

from drivebench.world.geometry import (box_corners, boxes_overlap, overlap_depths, penetrations, point_segment_distance, resample_polyline,
                                       segment_crossed, to_local, to_world, wrap_angle)


def test_local_world_roundtrip():
    p = np.array([[3.0, 4.0], [-2.0, 7.5]])
    origin, h = np.array([1.0, -2.0]), 0.7
    assert np.allclose(to_world(to_local(p, origin, h), origin, h), p)
    # a point straight ahead of a vehicle facing +y is at local (d, 0)
    assert np.allclose(to_local(np.array([0.0, 5.0]), np.zeros(2), np.pi / 2), [5.0, 0.0])


def test_box_overlap_separating_axis():
    a = box_corners(np.zeros(2), 0.0, 4.0, 2.0)[0]
    others = box_corners(np.array([[3.9, 0.0], [4.1, 0.0], [0.0, 2.1], [3.0, 3.0], [2.5, 2.5]]),
                         np.array([0.0, 0.0, 0.0, np.pi / 4, np.pi / 4]), 4.0, 2.0)
    assert boxes_overlap(a, others).tolist() == [True, False, False, False, True]


def test_wrap_and_segments():
    assert np.isclose(wrap_angle(3 * np.pi), np.pi) or np.isclose(wrap_angle(3 * np.pi), -np.pi)
    assert segment_crossed(np.array([0, -1.0]), np.array([0, 1.0]), np.array([-1, 0.0]), np.array([1, 0.0]))
    assert not segment_crossed(np.array([2, -1.0]), np.array([2, 1.0]), np.array([-1, 0.0]), np.array([1, 0.0]))
    d = point_segment_distance(np.array([[0.0, 3.0]]), np.array([[-1.0, 0.0]]), np.array([[1.0, 0.0]]))
    assert np.isclose(d[0, 0], 3.0)
    pts = resample_polyline(np.array([[0.0, 0.0], [10.0, 0.0]]), 1.0)
    assert len(pts) == 11 and np.allclose(np.diff(pts[:, 0]), 1.0)


def test_overlap_depth_is_the_smallest_penetration_and_zero_apart():
    a = box_corners(np.array([0.0, 0.0]), 0.0, 2.0, 2.0)[0]
    others = box_corners(np.array([[1.8, 0.0], [5.0, 0.0], [0.0, 1.9], [0.0, 0.0]]), [0.0, 0.0, np.pi / 2, 0.3],
                         [2.0, 2.0, 2.0, 0.5], [2.0, 2.0, 2.0, 0.5])
    depth = overlap_depths(a, others)
    assert np.allclose(depth[:3], [0.2, 0.0, 0.1])
    assert np.isclose(depth[3], 0.5)                        # a small box inside: its own width on its axes
    assert (depth > 0).tolist() == boxes_overlap(a, others).tolist()


def test_penetration_points_out_of_the_other_box_along_its_shallowest_axis():
    a = box_corners(np.array([0.0, 0.0]), 0.0, 2.0, 2.0)[0]
    others = box_corners(np.array([[1.8, 0.0], [0.0, 1.9], [-1.7, 0.0], [5.0, 0.0]]), 0.0, 2.0, 2.0)
    depth, away = penetrations(a, others)
    assert np.allclose(depth, [0.2, 0.1, 0.3, 0.0])
    assert np.allclose(away[:3], [[-1.0, 0.0], [0.0, -1.0], [1.0, 0.0]])
    for k in range(3):  # moving by depth along `away` ends the overlap, half of it does not
        assert not boxes_overlap(a + away[k] * (depth[k] + 1e-9), others[k:k + 1])[0]
        assert boxes_overlap(a + away[k] * depth[k] / 2, others[k:k + 1])[0]
