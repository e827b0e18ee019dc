"""Label-corrected view shifts: every sensor and label taken from a pose beside the ego, the frames of
a collection without views unchanged, and training reading a frame's view with its probability."""
import json

import numpy as np
import pytest

import drivebench
from agents.training.collect import SENSORS, CollectConfig, CollectError, collect
from agents.training.dataset import DrivingDataset
from agents.training.frames import read_archive
from agents.training.view_shift import PREFIX, SHIFT_KEY, ViewShift, shift_rng, shifted_pose, waypoints_seen_from
from drivebench.sensors.bev import BevSpec
from drivebench.sensors.labels import bev_semantics, object_list
from drivebench.world.geometry import to_local, to_world
from tests.conftest import ego_on_road

SHORT = dict(suite="mini", routes="0-1", max_steps=140)


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    root = tmp_path_factory.mktemp("views")
    plain, views = root / "plain", root / "views"
    collect(CollectConfig(out=str(plain), **SHORT), progress=False)
    collect(CollectConfig(out=str(views), view_shift=True, **SHORT), progress=False)
    return plain, views


def test_a_pose_beside_the_ego_is_moved_left_then_turned():
    (x, y), h = shifted_pose(10.0, 5.0, np.pi / 2, np.array([1.0, 0.2]))    # heading north: left is west
    assert np.allclose([x, y], [9.0, 5.0]) and h == pytest.approx(np.pi / 2 + 0.2)
    rng_a, rng_b = shift_rng(7), shift_rng(7)
    draws = np.stack([ViewShift().draw(rng_a) for _ in range(200)])
    assert np.array_equal(draws, np.stack([ViewShift().draw(rng_b) for _ in range(200)]))
    assert np.abs(draws[:, 0]).max() <= 1.5 and np.abs(np.degrees(draws[:, 1])).max() <= 10.0
    assert draws[:, 0].min() < -1.0 and draws[:, 0].max() > 1.0              # both sides


def test_the_ego_pose_renders_the_ego_view_and_a_shifted_pose_another():
    env = drivebench.make_env("mini", 0, seed=0, privileged=True)
    env.reset(seed=0)
    e = env.world.ego
    own, same = env.sensor_frame(SENSORS), env.sensor_frame(SENSORS, (e.position, e.heading))
    assert all(np.array_equal(own[k], same[k]) for k in own)
    aside = env.sensor_frame(SENSORS, shifted_pose(e.x, e.y, e.heading, np.array([1.5, 0.1])))
    assert not np.array_equal(own["rgb"], aside["rgb"]) and not np.array_equal(own["bev"], aside["bev"])
    # the target point is the same world point, seen from the other pose
    pose = shifted_pose(e.x, e.y, e.heading, np.array([-1.0, -0.15]))
    world_target = to_world(env.target_point()[None], e.position, e.heading)
    assert np.allclose(env.target_point(pose), to_local(world_target, pose[0], pose[1])[0], atol=1e-6)


def test_bev_labels_and_objects_move_with_the_pose():
    world, lane = ego_on_road()
    npc = world.traffic.new_npc(lane.uid, 30.0, 4.0)
    world.traffic.npcs.append(npc)
    e = world.ego
    pose = shifted_pose(e.x, e.y, e.heading, np.array([1.0, 0.0]))           # 1 m left, not turned
    own, aside = bev_semantics(world), bev_semantics(world, pose=pose)
    k = int(BevSpec().pixels_per_meter)       # what was in column c is in column c + k seen from 1 m to its left
    assert (own[:, k:-2 * k] == aside[:, 2 * k:-k]).mean() > 0.99 and (own != aside).any()
    (_, x0, y0, *_), (_, x1, y1, *_) = object_list(world)[0], object_list(world, pose=pose)[0]
    assert x1 == pytest.approx(x0, abs=1e-4) and y1 == pytest.approx(y0 - 1.0, abs=1e-4)


def test_views_leave_the_frames_as_collected_without_them(folders):
    plain, views = folders
    a, b = read_archive(plain / "routes" / "route_0.npz"), read_archive(views / "routes" / "route_0.npz")
    assert all(np.array_equal(a[k], b[k]) for k in a)
    assert set(b) - set(a) == {PREFIX + k for k in ("rgb", "depth", "semantics", "lidar_bev", "bev_semantics",
                                                    "boxes", "box_count", "target", "waypoints")} | {SHIFT_KEY}
    assert b[PREFIX + "rgb"].shape == a["rgb"].shape and not np.array_equal(b[PREFIX + "rgb"], a["rgb"])
    assert json.loads((views / "collect.json").read_text())["views"] == {"max_lateral": 1.5, "max_yaw": 10.0}


def test_a_views_waypoints_are_the_driven_ones_seen_from_the_shifted_pose(folders):
    _, views = folders
    a = read_archive(views / "routes" / "route_0.npz")
    m = a["measurements"]
    for i in range(len(m)):
        pose = shifted_pose(float(m[i, 1]), float(m[i, 2]), float(m[i, 3]), a[SHIFT_KEY][i])
        driven = to_world(a["waypoints"][i], m[i, 1:3], float(m[i, 3]))
        np.testing.assert_allclose(a[PREFIX + "waypoints"][i], waypoints_seen_from(driven, pose), atol=2e-3)
    lateral = a[SHIFT_KEY][:, 0]
    moving = a["waypoints"][:, 0, 0] > 1.0      # shifted left, the driven line lies to the right: y < 0
    assert (np.sign(a[PREFIX + "waypoints"][moving & (np.abs(lateral) > 0.5), 0, 1])
            == -np.sign(lateral[moving & (np.abs(lateral) > 0.5)])).all()


def test_training_reads_a_frames_view_with_its_probability(folders):
    plain, views = folders
    train = DrivingDataset(views, "train", augment=None, view_shift=1.0)
    a = read_archive(views / "routes" / train.index.file[0])
    s = train[3]
    assert np.allclose(s["waypoints"].numpy(), a[PREFIX + "waypoints"][3])
    assert np.allclose(s["target_point"].numpy(), a[PREFIX + "target"][3])
    never = DrivingDataset(views, "train", augment=None)[3]
    assert np.allclose(never["waypoints"].numpy(), a["waypoints"][3])
    half = DrivingDataset(views, "train", augment=None, view_shift=0.5)
    assert set(half.index.file) == {train.index.file[0]}
    drawn = [not np.allclose(half[i]["waypoints"].numpy(), a["waypoints"][i]) for i in range(len(half))]
    assert 0.2 < np.mean(drawn) < 0.8
    with pytest.raises(ValueError, match="collect --view-shift"):
        DrivingDataset(plain, "train", view_shift=0.5)


def test_a_training_run_reads_views_and_records_it(folders, tmp_path):
    from agents.training.train import TrainConfig, TrainError, train
    plain, views = folders
    run = tmp_path / "run"
    train(TrainConfig(data=str(views), out=str(run), epochs=1, max_steps_per_epoch=1, batch_size=2, val_samples=2,
                      view_shift=0.5))
    last = json.loads((run / "last.json").read_text())
    assert last["train_config"]["view_shift"] == 0.5
    with pytest.raises(ValueError, match="collect --view-shift"):
        train(TrainConfig(data=str(plain), out=str(tmp_path / "other"), epochs=1, view_shift=0.5))
    with pytest.raises(TrainError, match="view_shift 0.5 -> 0.0"):     # a resume keeps its draw
        train(TrainConfig(data=str(views), out=str(run), epochs=2, max_steps_per_epoch=1, batch_size=2, val_samples=2,
                          resume=True))


def test_views_are_refused_with_a_learned_driver(tmp_path):
    ckpt = tmp_path / "driver.safetensors"
    ckpt.write_bytes(b"")
    with pytest.raises(CollectError, match="--view-shift with --driver"):
        CollectConfig(driver=str(ckpt), recovery="none", view_shift=True)


def test_the_recovery_table_gives_a_network_that_ignores_the_offset_gain_zero_and_the_label_one():
    from agents.training.open_loop import recovery_table
    labels = np.zeros((4, 4, 2), np.float32)
    labels[:, :, 0] = [3.0, 6.0, 9.0, 12.0]
    labels[:2, :, 1] = [0.8, 1.0, 1.0, 1.0]              # shifted right of the line: it lies left
    labels[2:, :, 1] = [-0.5, -0.6, -0.6, -0.6]          # and the other way
    shifts = np.array([[-1.0, 0.0], [-1.2, 0.0], [0.6, 0.0], [0.7, 0.0]])
    straight = labels.copy()
    straight[:, :, 1] = 0.0
    half = labels.copy()
    half[:, :, 1] *= 0.5
    assert recovery_table(labels, straight, shifts).gain.tolist() == [0.0, 0.0]
    assert recovery_table(labels, labels, shifts).gain.tolist() == [1.0, 1.0]
    table = recovery_table(labels, half, shifts)
    assert table.gain.tolist() == [0.5, 0.5] and table.line_on.tolist() == ["left", "right"]
    assert table.shift_m.tolist() == ["0.75-1.50", "0.00-0.75"] and table.views.tolist() == [2, 2]
    parts = recovery_table(labels, half, shifts, {"sensors": straight, "target": labels})
    assert parts.gain_sensors.tolist() == [0.0, 0.0] and parts.gain_target.tolist() == [1.0, 1.0]


def test_open_loop_on_views_reads_the_views_of_straight_frames(folders, tmp_path):
    import torch
    from agents.models.builders import build_model
    from agents.training.checkpoints import save_weights
    from agents.training.open_loop import OpenLoopConfig, open_loop
    _, views = folders
    torch.manual_seed(0)
    ckpt = tmp_path / "net.safetensors"
    save_weights(ckpt, build_model("transfuser", "compact"), {"model": "transfuser", "preset": "compact"})
    table = open_loop([str(ckpt)], OpenLoopConfig(str(views), split="all", frames=20, views=True))
    assert set(table.line_on) <= {"left", "right"} and table.views.sum() > 0
    assert (table.label_lateral > 0.3).all()
    by_input = open_loop([str(ckpt)], OpenLoopConfig(str(views), split="all", frames=20, views=True, by_input=True))
    assert by_input.gain.tolist() == table.gain.tolist()       # the same views, driven as before
    assert {"gain_sensors", "gain_target"} <= set(by_input.columns)
    assert (by_input.gain_sensors != by_input.gain).any() or (by_input.gain_target != by_input.gain).any()
    with pytest.raises(ValueError, match="--by-input"):
        open_loop([str(ckpt)], OpenLoopConfig(str(views), split="all", frames=20, by_input=True))
