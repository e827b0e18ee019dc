"""`drivebench train`: a few steps of supervised training write loss logs and safetensors checkpoints
that carry their config and data, resume where they stopped, and refuse weights that do not fit."""
import csv
import json

import numpy as np
import pytest
import torch

from agents.models.builders import build_model
from agents.training.checkpoints import CheckpointError, load_weights, read_meta
from agents.training.collect import CollectConfig, collect
from agents.training.train import TrainConfig, TrainError, in_layout, train
from drivebench.environment import environment


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    out = tmp_path_factory.mktemp("train") / "d"
    collect(CollectConfig(suite="mini", routes="0-2", out=str(out), max_steps=100), progress=False)
    return out


def small(data, out, **kw):
    return TrainConfig(data=str(data), out=str(out), epochs=1, batch_size=4, max_steps_per_epoch=2, **kw)


def test_training_logs_every_task_and_keeps_checkpoints_with_their_config(data, tmp_path):
    train(small(data, tmp_path / "run"))
    rows = list(csv.DictReader((tmp_path / "run" / "epochs.csv").open()))
    assert len(rows) == 1 and {"train_waypoints", "val_waypoints", "train_semantics", "val_heatmap"} <= set(rows[0])
    meta = read_meta(tmp_path / "run" / "best.safetensors")
    assert meta["model"] == "transfuser" and meta["preset"] == "compact"
    assert meta["data"]["folder"] == str(data) and meta["model_config"]["image_size"] == [48, 192]
    assert meta["environment"] == environment()             # the host that wrote it
    model = build_model("transfuser", "compact")
    load_weights(tmp_path / "run" / "best.safetensors", model)


def test_bev_channels_3_trains_a_network_that_reads_the_target_disc(data, tmp_path):
    from agents.models.builders import build_from_checkpoint
    train(small(data, tmp_path / "disc", bev_channels=3, val_samples=4))
    best = tmp_path / "disc" / "best.safetensors"
    meta = read_meta(best)
    assert meta["model_config"]["bev_channels"] == 3 and meta["train_config"]["bev_channels"] == 3
    net = build_from_checkpoint(meta, str(best))
    load_weights(best, net)                       # the agent's way: the checkpoint's own config
    assert net.lidar_backbone.stem[0].in_channels == 3
    rows = list(csv.DictReader((tmp_path / "disc" / "epochs.csv").open()))
    assert np.isfinite(float(rows[0]["val_waypoints"]))


def test_same_seed_same_losses_and_resume_continues_from_the_last_epoch(data, tmp_path):
    train(small(data, tmp_path / "a"))
    train(small(data, tmp_path / "b"))
    first = [list(csv.DictReader((tmp_path / r / "epochs.csv").open()))[0] for r in ("a", "b")]
    assert first[0]["train_total"] == first[1]["train_total"]
    train(TrainConfig(**{**small(data, tmp_path / "a").__dict__, "epochs": 2, "resume": True}))
    assert json.loads((tmp_path / "a" / "last.json").read_text())["epoch"] == 2
    with pytest.raises(TrainError, match="pass --resume"):
        train(small(data, tmp_path / "a"))


def test_a_run_resumed_on_a_re_collection_that_differs_says_so_and_logs_each_epochs_data(data, tmp_path):
    """Across machines a run resumes on data collected again (benchmarks/run_grid.py --park): when
    that collection differs, the resume says so and every epoch row names the data it trained on."""
    import shutil
    folder = tmp_path / "d"
    shutil.copytree(data, folder)
    train(small(folder, tmp_path / "run"))
    shutil.rmtree(folder)
    collect(CollectConfig(suite="mini", routes="0-3", out=str(folder), max_steps=100), progress=False)
    said = []
    train(TrainConfig(**{**small(folder, tmp_path / "run").__dict__, "epochs": 2, "resume": True}), said.append)
    rows = list(csv.DictReader((tmp_path / "run" / "epochs.csv").open()))
    assert [r["epoch"] for r in rows] == ["1", "2"] and rows[0]["data_digest"] != rows[1]["data_digest"]
    assert int(rows[0]["train_frames"]) > 0 and int(rows[1]["train_frames"]) > 0
    assert any(f"the epochs before were trained on {rows[0]['data_digest']}" in line for line in said)


def test_weights_that_do_not_fit_name_the_file_and_the_tensors(data, tmp_path):
    train(small(data, tmp_path / "run"))
    student = build_model("lightfuser", "compact")
    with pytest.raises(CheckpointError, match=r"best\.safetensors does not fit .*(missing|unexpected|shape)"):
        load_weights(tmp_path / "run" / "best.safetensors", student)
    bad = tmp_path / "bad.safetensors"
    bad.write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match="not a safetensors checkpoint"):
        load_weights(bad, student)
    assert torch.isfinite(next(student.parameters())).all()


def test_an_epoch_draw_takes_distinct_frames_anew_each_epoch_and_covers_the_set():
    from agents.training.train import epoch_draw, evenly_spaced
    frames = list(range(100))
    draws = [epoch_draw(frames, 30, seed=0, epoch=e).indices for e in range(10)]
    assert all(len(set(d)) == 30 for d in draws)
    assert draws[0] != draws[1] and draws[0] == epoch_draw(frames, 30, seed=0, epoch=0).indices
    assert draws[0] != epoch_draw(frames, 30, seed=1, epoch=0).indices
    assert len(set().union(*draws)) > 90              # ten draws of 30 see nearly all of 100
    assert epoch_draw(frames, None, 0, 0) is frames and epoch_draw(frames, 500, 0, 0) is frames
    assert evenly_spaced(frames, 5).indices == [0, 25, 50, 74, 99]


def test_a_turn_share_draws_that_share_of_the_epoch_from_turning_frames():
    from agents.training.train import epoch_draw
    frames = list(range(200))
    turning = np.zeros(200, bool)
    turning[:20] = True                                # a tenth of the frames turn
    draw = epoch_draw(frames, 40, 0, 0, turning, 0.5).indices
    assert len(set(draw)) == 40 and sum(turning[draw]) == 20
    assert draw == epoch_draw(frames, 40, 0, 0, turning, 0.5).indices != epoch_draw(frames, 40, 0, 1, turning, 0.5).indices
    assert sum(turning[epoch_draw(frames, 40, 0, 0, turning, 0.9).indices]) == 20   # no more than there are
    assert epoch_draw(frames, 40, 0, 0).indices == epoch_draw(frames, 40, 0, 0, turning, None).indices


def test_a_turn_share_outside_0_1_is_refused_before_training(data, tmp_path):
    with pytest.raises(TrainError, match="--turn-share 1.5"):
        train(TrainConfig(data=str(data), out=str(tmp_path / "run"), epochs=1, turn_share=1.5))


def test_a_move_off_is_a_standstill_the_experts_plan_leaves():
    from agents.training.frames import move_off_frames
    ahead = lambda d: np.stack([np.linspace(d / 4, d, 4), np.zeros(4)], axis=1)
    labels = np.stack([ahead(4.0), ahead(4.0), ahead(1.0), ahead(12.0)])
    speed = np.array([0.0, 0.49, 0.0, 6.0])
    assert move_off_frames(labels, speed).tolist() == [True, True, False, False]   # standing; driving


def test_a_move_off_share_favours_those_frames_and_one_share_at_most_is_taken(data, tmp_path):
    from agents.training.dataset import DrivingDataset
    from agents.training.frames import MEASUREMENTS, move_off_frames
    from agents.training.train import favoured_frames
    dataset = DrivingDataset(data)
    cfg = TrainConfig(data=str(data), move_off_share=0.2)
    favoured, share = favoured_frames(cfg, dataset)
    speed = dataset.per_frame("measurements")[:, MEASUREMENTS.index("speed")]
    assert share == 0.2 and favoured.tolist() == move_off_frames(dataset.waypoint_labels(), speed).tolist()
    assert favoured_frames(TrainConfig(data=str(data)), dataset) == (None, None)
    from agents.training.dataset import TrainingFrames
    both = TrainingFrames([dataset, dataset])                   # --extra-data's frames: the same per-frame rows
    assert favoured_frames(cfg, both)[0].tolist() == favoured.tolist() * 2
    with pytest.raises(TrainError, match="give one of them"):
        favoured_frames(TrainConfig(turn_share=0.3, move_off_share=0.1), dataset)
    with pytest.raises(TrainError, match="--move-off-share 0.0"):
        train(TrainConfig(data=str(data), out=str(tmp_path / "run"), epochs=1, move_off_share=0.0))


@pytest.mark.parametrize("turn_share", [None, 0.5])
def test_an_epoch_of_drawn_samples_runs_that_many_steps(data, tmp_path, turn_share):
    cfg = TrainConfig(data=str(data), out=str(tmp_path / "run"), epochs=1, batch_size=4, samples_per_epoch=8,
                      val_samples=4, turn_share=turn_share)
    train(cfg)
    last = json.loads((tmp_path / "run" / "last.json").read_text())
    assert int(last["step"]) == 2 and last["train_config"]["turn_share"] == turn_share


def test_a_log_row_with_new_columns_keeps_the_csv_rectangular(tmp_path):
    """Distillation terms start in a later epoch: the log's header grows (rewritten atomically) and
    every row still parses by name (the first distillation logs were ragged before this)."""
    import pandas as pd
    from agents.training.train import append_csv_row
    path = tmp_path / "epochs.csv"
    append_csv_row(path, {"epoch": 1, "waypoints": 1.5})
    append_csv_row(path, {"epoch": 2, "waypoints": 1.2, "kd_waypoints": 0.8})
    append_csv_row(path, {"epoch": 3, "kd_waypoints": 0.6, "waypoints": 1.1})
    log = pd.read_csv(path)
    assert list(log.columns) == ["epoch", "waypoints", "kd_waypoints"]
    assert log.waypoints.tolist() == [1.5, 1.2, 1.1] and log.kd_waypoints.isna().tolist() == [True, False, False]
    assert not path.with_name("epochs.csv.tmp").exists()


def test_extra_data_joins_training_with_its_training_routes_only_and_is_recorded(data, tmp_path):
    """`--extra-data` (DAgger data beside the expert's): its frames join the epoch on every route but
    --data's validation routes (the fixture's route 0), whatever its own split would say (a folder of
    training routes alone has one flipped to validation), and the checkpoint names both folders."""
    from agents.training.dataset import DrivingDataset
    from agents.training.train import Trainer
    assert set(DrivingDataset(data, "val").index.route.astype(str)) == {"0"}
    extra = tmp_path / "dagger"                                   # the driver on training routes only
    collect(CollectConfig(suite="mini", routes="1-2", out=str(extra), max_steps=60, recovery="none"), progress=False)
    trainer = Trainer(small(data, tmp_path / "run", extra_data=(str(extra),)))
    own, more = DrivingDataset(data, "train"), DrivingDataset(extra, "all")
    assert len(DrivingDataset(extra, "train")) < len(more)          # its own split would drop a route
    assert len(trainer.train_set) == len(own) + len(more) and len(more) > 0
    assert len(DrivingDataset(data, "train", held_out=frozenset({"0"}))) == len(own)   # held out: --data's val
    assert len(trainer.val_set) == len(DrivingDataset(data, "val"))
    assert trainer.train_set.waypoint_labels().shape == (len(own) + len(more), 4, 2)
    assert [d["folder"] for d in trainer.meta["extra_data"]] == [str(extra)]
    assert trainer.meta["extra_data"][0]["routes"] == "1-2"          # its card can collect it again
    assert trainer.run()["epochs"] == 1                              # an epoch over both folders trains


def test_channels_last_trains_to_the_same_losses_and_saves_weights_an_nchw_model_loads(data, tmp_path):
    """`--memory-format channels_last` reorders the convolutions' memory, not their arithmetic: the
    losses agree with NCHW's to float rounding and the checkpoint is the same model's."""
    train(small(data, tmp_path / "nchw"))
    train(small(data, tmp_path / "cl", memory_format="channels_last"))
    rows = [list(csv.DictReader((tmp_path / r / "epochs.csv").open()))[0] for r in ("nchw", "cl")]
    for key in ("train_total", "val_waypoints", "val_semantics"):
        assert float(rows[1][key]) == pytest.approx(float(rows[0][key]), rel=1e-3), key
    assert read_meta(tmp_path / "cl" / "best.safetensors")["train_config"]["memory_format"] == "channels_last"
    model = build_model("transfuser", "compact")
    load_weights(tmp_path / "cl" / "best.safetensors", model)
    conv = in_layout(torch.nn.Conv2d(3, 4, 3), "channels_last")
    assert conv.weight.is_contiguous(memory_format=torch.channels_last)
    assert in_layout(torch.zeros(2, 3, 8, 8), "channels_last").is_contiguous(memory_format=torch.channels_last)
    assert in_layout(torch.zeros(2, 3), "channels_last").shape == (2, 3)
    with pytest.raises(TrainError, match="--memory-format"):
        train(small(data, tmp_path / "bad", memory_format="nhwc"))
