"""The training Dataset: route-wise split, head-ready tensors, and one geometric transform that keeps
every modality and label registered."""
import numpy as np
import pytest
import torch

from agents.training.collect import CollectConfig, collect
from agents.training.dataset import (Augment, DrivingDataset, detection_targets, rotate_bev, rotate_points,
                                     route_split)


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    out = tmp_path_factory.mktemp("ds") / "d"
    collect(CollectConfig(suite="mini", routes="0-2", out=str(out), max_steps=120), progress=False)
    return out


def test_route_split_is_stable_and_never_shares_a_route():
    routes = [str(i) for i in range(40)]
    a, b = route_split(routes, 0.15), route_split(list(reversed(routes)), 0.15)
    assert a == b and 0 < sum(v == "val" for v in a.values()) < 40
    assert set(route_split(["7", "8"], 0.0).values()) == {"train", "val"}      # never an empty side


def test_train_and_val_frames_come_from_disjoint_routes_and_carry_every_target(folder):
    train, val = DrivingDataset(folder, "train"), DrivingDataset(folder, "val")
    assert len(train) and len(val) and not set(train.index.route) & set(val.index.route)
    s = train[0]
    assert s["rgb"].shape == (3, 48, 192) and s["bev"].shape == (2, 64, 64)
    assert s["semantics"].shape == (48, 192) and s["depth"].max() <= 1.0
    assert s["heatmap"].shape == (2, 16, 16) and s["bev_semantics"].shape == (16, 16)
    assert val.augment is None                                                  # no jitter in validation
    assert torch.equal(val[0]["rgb"], val[0]["rgb"])


def test_the_yaw_transform_moves_bev_pixels_and_labels_alike():
    bev = np.zeros((1, 64, 64), np.float32)
    ppm, x, y = 2.0, 12.0, 3.0                      # a point 12 m ahead, 3 m left
    bev[0, int((32 - x) * ppm), int((16 - y) * ppm)] = 1.0
    yaw = np.radians(5.0)
    moved = rotate_bev(bev, yaw, nearest=True)
    r, c = np.unravel_index(int(np.argmax(moved[0])), (64, 64))
    px, py = rotate_points(np.array([[x, y]], np.float32), yaw)[0]
    assert abs(r - (32 - px) * ppm) <= 1.0 and abs(c - (16 - py) * ppm) <= 1.0


def test_a_box_lands_on_the_heatmap_where_it_is():
    box = np.array([[1, 20.0, -4.0, 4.5, 1.9, 1.5, 0.3, 5.0, 1.0]], np.float32)
    t = detection_targets(box, 16, 2.0, 16.0, 32.0)
    r, c = np.unravel_index(int(np.argmax(t["heatmap"][0])), (16, 16))
    assert (r, c) == (int((32 - 20) / 2), int((16 + 4) / 2)) and t["box_mask"].sum() == 1
    assert t["brake"][r, c] == 1 and np.isclose(t["velocity"][0, r, c], 5.0)


def test_augmentations_are_reproducible_per_epoch_and_differ_across_epochs(folder):
    ds = DrivingDataset(folder, "train", augment=Augment())
    a = ds[0]["rgb"]
    assert torch.equal(a, ds[0]["rgb"])
    ds.set_epoch(1)
    assert not torch.equal(a, ds[0]["rgb"])


def test_a_folder_without_an_index_is_a_clear_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="drivebench collect"):
        DrivingDataset(tmp_path)


def test_open_loop_splits_the_frames_by_what_the_expert_did_and_runs_a_network_on_them(folder, tmp_path):
    from agents.models.builders import build_model
    from agents.training.checkpoints import save_weights
    from agents.training.frames import frame_kind
    from agents.training.open_loop import OpenLoopConfig, open_loop
    path = tmp_path / "random.safetensors"
    save_weights(path, build_model("lightfuser", "compact"), {"model": "lightfuser", "preset": "compact"})
    table = open_loop([str(path)], OpenLoopConfig(str(folder), split="all", frames=8))
    kinds = frame_kind(DrivingDataset(folder, "all").waypoint_labels()[:, -1])
    expected = {k: min(8, int((kinds == k).sum())) for k in set(kinds) - {""}}
    assert dict(zip(table.kind, table.frames)) == expected
    assert (table.checkpoint == "random.safetensors").all() and table.l1.notna().all()
