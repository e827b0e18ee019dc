"""Open-loop waypoint errors of trained checkpoints on the validation routes, split the ways that
explain closed-loop failures: along the path (speed: stopping or going too early) against across it
(steering: cutting a turn into the kerb), per route command, target point (ahead, or beside: the
turn entry point was skipped and the target is the turn's exit), expert state and speed.

    python benchmarks/open_loop_errors.py checkpoints/teacher_s0/best.safetensors \
        checkpoints/student_curriculum_s0/best.safetensors --data data/train_s0 --samples 1500

Prints, per checkpoint, mean absolute errors [m] of the last waypoint (2 s ahead) split into
longitudinal (along the expert's path) and lateral, and the error of the speed the controller would
derive from the first two waypoints, for each group; the same frames for every checkpoint.
`left` is the mean signed lateral error (ego frame y, left +): a plan biased to one side shows there,
where the absolute `across` mixes both sides.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import torch
from torch.utils.data import DataLoader

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agents.models.builders import build_from_checkpoint  # noqa: E402
from agents.models.config import network_reads  # noqa: E402
from agents.training.checkpoints import load_weights, read_meta  # noqa: E402
from agents.training.dataset import DrivingDataset  # noqa: E402
from agents.training.frames import COMMANDS, WAYPOINT_DT  # noqa: E402
from agents.training.train import evenly_spaced  # noqa: E402

COMMAND_NAMES = {v: k for k, v in COMMANDS.items()}
TARGET_BESIDE = 4.0   # [m] a target point this far to the side: a turn (or lane change) is coming


def along_and_across(pred: np.ndarray, truth: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Errors of the last waypoint along the expert's direction of travel and across it [m] (signed);
    the direction is the expert's last segment, or straight ahead when the expert stands."""
    seg = truth[:, -1] - truth[:, -2]
    norm = np.linalg.norm(seg, axis=1, keepdims=True)
    tangent = np.where(norm > 0.05, seg / np.maximum(norm, 1e-9), np.array([[1.0, 0.0]]))
    err = pred[:, -1] - truth[:, -1]
    along = (err * tangent).sum(1)
    across = err[:, 0] * -tangent[:, 1] + err[:, 1] * tangent[:, 0]
    return along, across


def controller_speed(wps: np.ndarray) -> np.ndarray:
    """The speed TransFuser's controller aims for: the distance between the first two waypoints per dt."""
    return np.linalg.norm(wps[:, 1] - wps[:, 0], axis=1) / WAYPOINT_DT


def predict(path: str, loader: DataLoader) -> np.ndarray:
    meta = read_meta(path)
    model = build_from_checkpoint(meta, path)
    load_weights(path, model)
    model.eval()
    out = []
    with torch.no_grad():
        for batch in loader:
            out.append(model(batch["rgb"], batch["bev"], batch["target_point"], batch["speed"],
                             heads="driving")["waypoints"].numpy())
    return np.concatenate(out)


def frame_table(loader: DataLoader) -> tuple[pd.DataFrame, np.ndarray]:
    rows, truth = [], []
    for batch in loader:
        truth.append(batch["waypoints"].numpy())
        target_y = batch["target_point"].numpy()[:, 1]
        rows.append(pd.DataFrame({"command": [COMMAND_NAMES[int(c)] for c in batch["command"]],
                                  "target": np.where(np.abs(target_y) > TARGET_BESIDE, "beside (turn ahead)", "ahead"),
                                  "speed": batch["speed"].numpy().reshape(-1),
                                  "brake_flag": batch["brake_flag"].numpy() > 0.5}))
    frames = pd.concat(rows, ignore_index=True)
    truth = np.concatenate(truth)
    expert_speed = controller_speed(truth)
    frames["speed_bin"] = pd.cut(frames.speed, [-1, 0.5, 5, 10, 15, 100],
                                 labels=["0-0.5", "0.5-5", "5-10", "10-15", ">15 m/s"]).astype(str)
    frames["expert"] = np.select([frames.brake_flag, expert_speed < 0.5, frames.speed < 0.5],
                                 ["braking for a hazard", "standing", "starting"], "driving")
    return frames, truth


def error_table(frames: pd.DataFrame, truth: np.ndarray, pred: np.ndarray) -> pd.DataFrame:
    along, across = along_and_across(pred, truth)
    f = frames.assign(along=np.abs(along), across=np.abs(across), left=across,
                      overshoot=along > 1.0, speed_err=np.abs(controller_speed(pred) - controller_speed(truth)),
                      l1=np.abs(pred - truth).mean((1, 2)))
    groups = []
    for key in ("command", "target", "expert", "speed_bin"):
        g = f.groupby(key).agg(frames=("l1", "size"), l1=("l1", "mean"), along=("along", "mean"),
                               across=("across", "mean"), left=("left", "mean"), speed_err=("speed_err", "mean"),
                               too_far=("overshoot", "mean"))
        g.index = [f"{key}={k}" for k in g.index]
        groups.append(g)
    total = f[["l1", "along", "across", "left", "speed_err", "overshoot"]].mean().rename({"overshoot": "too_far"})
    groups.append(pd.DataFrame([{"frames": len(f), **total}], index=["all"]))
    return pd.concat(groups).round(3)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("checkpoints", nargs="+")
    ap.add_argument("--data", required=True, help="a collected folder (its validation routes are used)")
    ap.add_argument("--samples", type=int, default=1500, help="validation frames, evenly spaced")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    meta = read_meta(args.checkpoints[0])
    data = DrivingDataset(args.data, "val", augment=None, **network_reads(meta.get("model_config", {})))
    loader = DataLoader(evenly_spaced(data, args.samples), batch_size=32, shuffle=False)
    frames, truth = frame_table(loader)
    print(f"{len(frames)} validation frames of {args.data}; errors [m] of the waypoint 2 s ahead "
          "(along / across the expert's path), speed_err [m/s] of the controller's target speed, "
          "too_far: share of frames whose last waypoint is > 1 m beyond the expert's\n")
    for path in args.checkpoints:
        print(f"== {path}")
        print(error_table(frames, truth, predict(path, loader)).to_string(), "\n")


if __name__ == "__main__":
    main()
