"""LiDAR hits on a box at the right range and none through it; BEV counts for known points."""
import numpy as np

from drivebench.sensors.bev import BevSpec, cell_of, histogram
from drivebench.sensors.lidar import LidarSpec, cast
from drivebench.sensors.scene import SceneBoxes


def one_box(x, y=0.0, length=4.0, width=2.0, height=1.5, heading=0.0):
    a = lambda v: np.array([v], dtype=float)
    return SceneBoxes(np.array([[x, y]], float), a(heading), a(length), a(width), a(0.0), a(height),
                      np.array([1]))


def empty():
    z = np.zeros(0)
    return SceneBoxes(np.zeros((0, 2)), z, z, z, z, z, z.astype(int))


def test_ground_only_ring_distances():
    spec = LidarSpec(channels=8, columns=360)
    pts = cast(spec, empty(), np.zeros(2), 0.0)
    assert np.allclose(pts[:, 2], 0.0)  # every hit is on the ground
    r = np.hypot(pts[:, 0] - spec.mount_x, pts[:, 1])
    elev = np.radians(np.linspace(spec.upper_fov, spec.lower_fov, spec.channels))
    expected = {round(spec.mount_z / np.tan(-e), 3) for e in elev if e < 0 and spec.mount_z / np.tan(-e) <= 85 * np.cos(e)}
    assert {round(v, 3) for v in r} <= expected | {round(v + 1e-3, 3) for v in r}


def test_box_is_hit_at_its_face_and_occludes_what_is_behind():
    spec = LidarSpec(channels=32, columns=720)
    x_face = 20.0 - 2.0  # box centre 20 m ahead of the ego centre, 4 m long
    pts = cast(spec, one_box(20.0 + spec.mount_x), np.zeros(2), 0.0)
    ahead = pts[(np.abs(pts[:, 1]) < 0.5) & (pts[:, 0] > spec.mount_x)]
    on_box = ahead[ahead[:, 2] > 0.05]
    assert len(on_box) > 0
    face = x_face + spec.mount_x
    front = np.isclose(on_box[:, 0], face, atol=0.05)
    roof = np.isclose(on_box[:, 2], 1.5, atol=1e-6) & (on_box[:, 0] <= face + 4.0)
    assert front.any() and (front | roof).all()           # the front face, or the roof seen from above
    assert on_box[:, 2].max() <= 1.5 + 1e-6
    below_roof_behind = (ahead[:, 0] > face + 0.1) & (ahead[:, 2] < 1.5 - 1e-6)
    assert not below_roof_behind.any()                    # nothing seen through the box


def test_rotated_ego_frame():
    spec = LidarSpec(channels=16, columns=720)
    # an ego facing +y sees a box whose 4 m length lies across its view: near face 1 m before the
    # box centre, and up to 2 m to either side
    pts = cast(spec, one_box(0.0, 20.0 + spec.mount_x), np.zeros(2), np.pi / 2)
    on_box = pts[pts[:, 2] > 0.05]
    assert len(on_box) and np.isclose(on_box[:, 0].min(), 20.0 - 1.0 + spec.mount_x, atol=0.05)
    assert 1.5 < np.abs(on_box[:, 1]).max() <= 2.0 + 1e-6


def test_bev_counts_clip_and_split():
    spec = BevSpec()
    pts = np.array([[1.0, 0.0, 0.0]] * 7 + [[1.0, 0.0, 1.0]] * 2 + [[40.0, 0.0, 0.0], [5.0, -20.0, 0.0]])
    bev = histogram(spec, pts, target_point=np.array([10.0, 3.0]))
    assert bev.shape == (3, 256, 256)
    r, c = cell_of(spec, np.array([[1.0, 0.0]]))
    assert bev[0, r[0], c[0]] == 1.0            # 7 ground points clip at 5 -> 1.0
    assert bev[1, r[0], c[0]] == 2 / 5           # 2 points above 0.2 m
    assert bev[0].sum() == 1.0 and bev[1].sum() == 0.4  # out-of-grid points dropped
    tr, tc = cell_of(spec, np.array([[10.0, 3.0]]))
    assert bev[2, tr[0], tc[0]] == 1.0 and 0 < bev[2].sum() < 300
    assert r[0] == 255 - 8 and c[0] == 128       # 1 m ahead of the ego, centred


def test_buildings_return_points_above_everything_else_in_town():
    from drivebench.sensors.scene import scene_boxes
    from tests.conftest import ego_on_road
    world, _ = ego_on_road("Town03", s=20.0)
    pts = cast(LidarSpec(), scene_boxes(world), world.ego.position, world.ego.heading)
    tall = pts[pts[:, 2] > 6.5]          # higher than any pole, sign or vehicle
    assert len(tall) > 100
    assert np.hypot(tall[:, 0], tall[:, 1]).min() > 5.0    # beyond the sidewalk
