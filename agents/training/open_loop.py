"""Open loop, by kind of frame: how far a network's waypoints turn against the expert's on the same
frames (`drivebench open-loop`).

The validation waypoint loss averages over every frame, and about nine in ten frames here are
straight or standing. A network that turns too little in the tenth barely moves that average, yet in
closed loop it leaves the road on the outside of turns (`drivebench/reports/road_exit.py`). This
splits the frames by what the expert did over the label's 2 s (turning left or right, going straight,
standing) and reports, per kind, the network's lateral offset at its last waypoint against the
expert's (the lateral gain), the same for the path's curvature (which does not shrink with a
shorter, slower plan), the forward distance (its speed), and how often TransFuser's controller
would brake on the plan (its desired speed below `brake_speed`): a plan between standing and going
does not stop the car (Jaeger et al. 2023's averaging bias; docs/results.md, sessions 21-22). A path
plan's desired speed is its target speed as its agent reads it (`brake_probability`, as
`--agent-option brake_probability=P`; agents/models/path_plan.py, `target_speed`).

With `--views` (a folder collected with `--view-shift`) the frames are read from their shifted
views instead, and the table is one of recovery: on views of frames where the expert drove
straight, how far the network's plan leads back toward the driven line against the label's, by the
side the line lies on and the size of the shift (`recovery_table`). A network that ignores the
offset plans straight ahead (gain 0); one that has learned the correction matches the label (1).
With `--by-input` the same views are also driven with one input moved at a time: the view's sensors
with the driven frame's own target point (`gain_sensors`: what the images and LiDAR alone bring back)
and the driven frame's sensors with the view's target point (`gain_target`: what the target point
alone brings back). TransFuser reads the target point only in its waypoint GRU, after the pooled
features; the two columns tell which input the recovery that there is comes from. A network with two
target points (`--target-points 2`) has both moved together: the view's pair, or the driven frame's.
Every checkpoint is fed the inputs it reads (its BEV channels and target points; `FramesFor`).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import torch

from agents.driving.controller import ControllerConfig, desired_speed
from agents.models.builders import build_from_checkpoint
from agents.models.config import network_reads
from agents.models.path_plan import target_speed
from agents.training.checkpoints import load_weights, read_meta
from agents.training.dataset import DrivingDataset
from agents.training.frames import FRAME_KINDS as KINDS
from agents.training.frames import frame_kind
from agents.training.view_shift import PREFIX, SHIFT_KEY

RECOVERY_WAYPOINT = 1      # the label's second waypoint (1.0 s ahead) measures the correction
MIN_CORRECTION = 0.3       # [m] views whose label leads less than this to a side are not counted
SHIFT_BINS = (0.0, 0.75, 1.5)   # [m] of the view's lateral shift


@dataclass(frozen=True)
class OpenLoopConfig:
    data: str                 # a collected folder (`drivebench collect --out`)
    split: str = "val"        # val | train | all (route-wise, as training splits it)
    frames: int = 1000        # at most this many frames of each kind, drawn evenly with `seed`
    seed: int = 0
    batch_size: int = 64
    brake_probability: float = 1.0   # a path plan's stop rule, as its agent's option (1.0: the expectation)
    views: bool = False       # read the frames' shifted views: the recovery table (recovery_table)
    by_input: bool = False    # with views: also the gains from the view's sensors alone and its target alone


def curvature(last: np.ndarray) -> np.ndarray:
    """Signed curvature [1/m] of the circle from the ego (heading along x) through each point (left +)."""
    return 2.0 * last[:, 1] / np.maximum((last ** 2).sum(1), 1e-6)


def turn_table(expert: np.ndarray, network: np.ndarray, kinds: np.ndarray,
               network_speed: np.ndarray | None = None) -> pd.DataFrame:
    """One row per kind: frames, the expert's and the network's mean lateral offset [m] and median
    curvature [1/m] at the last waypoint (a plan that ends near the ego makes the mean of curvature
    meaningless), signed toward the turn, their ratios (gains), the mean forward distances [m], the
    share of frames on which TransFuser's controller brakes for the expert's and for the network's
    plan (at `network_speed` [m/s] per frame where given, else the waypoints' desired speed), and the
    mean L1 over every waypoint coordinate."""
    brake_speed = ControllerConfig().brake_speed
    network_speed = desired_speed(network) if network_speed is None else np.asarray(network_speed, float)
    rows = []
    for kind in KINDS:
        m = kinds == kind
        if not m.any():
            continue
        sign = -1.0 if kind == "right" else 1.0
        e, n = expert[m, -1], network[m, -1]
        lat_e, lat_n = sign * e[:, 1].mean(), sign * n[:, 1].mean()
        cur_e, cur_n = sign * np.median(curvature(e)), sign * np.median(curvature(n))
        turning = kind in ("left", "right")
        rows.append({"kind": kind, "frames": int(m.sum()), "expert_lateral": round(float(lat_e), 2),
                     "network_lateral": round(float(lat_n), 2),
                     "lateral_gain": round(float(lat_n / lat_e), 2) if turning else None,
                     "expert_curvature": round(float(cur_e), 4), "network_curvature": round(float(cur_n), 4),
                     "curvature_gain": round(float(cur_n / cur_e), 2) if turning else None,
                     "expert_forward": round(float(e[:, 0].mean()), 1), "network_forward": round(float(n[:, 0].mean()), 1),
                     "expert_brakes": round(float((desired_speed(expert[m]) < brake_speed).mean()), 3),
                     "network_brakes": round(float((network_speed[m] < brake_speed).mean()), 3),
                     "l1": round(float(np.abs(network[m] - expert[m]).mean()), 3)})
    return pd.DataFrame(rows)


def recovery_table(labels: np.ndarray, network: np.ndarray, shifts: np.ndarray,
                   parts: dict[str, np.ndarray] | None = None) -> pd.DataFrame:
    """One row per side the driven line lies on (left: the view was shifted right of it) and per bin of
    the shift's size: views, the mean shift [m], the label's and the network's lateral offset at
    RECOVERY_WAYPOINT and at the last waypoint, signed toward the line, their ratio (gain) at
    RECOVERY_WAYPOINT, and the mean L1 over every waypoint coordinate. `parts`: other predictions on
    the same views (name -> (N, 4, 2)), each giving a column `gain_NAME`."""
    toward = labels[:, RECOVERY_WAYPOINT, 1]
    rows = []
    for side, sign in (("left", 1.0), ("right", -1.0)):
        for low, high in zip(SHIFT_BINS[:-1], SHIFT_BINS[1:]):
            size = np.abs(shifts[:, 0])
            m = (sign * toward > MIN_CORRECTION) & (size >= low) & (size <= high)
            if not m.any():
                continue
            lab, net = sign * labels[m, :, 1], sign * network[m, :, 1]
            k = RECOVERY_WAYPOINT
            rows.append({"line_on": side, "shift_m": f"{low:.2f}-{high:.2f}", "views": int(m.sum()),
                         "mean_shift": round(float(size[m].mean()), 2),
                         "label_lateral": round(float(lab[:, k].mean()), 2),
                         "network_lateral": round(float(net[:, k].mean()), 2),
                         "gain": round(float(net[:, k].mean() / lab[:, k].mean()), 2),
                         **{f"gain_{name}": round(float(sign * part[m, k, 1].mean() / lab[:, k].mean()), 2)
                            for name, part in (parts or {}).items()},
                         "label_last": round(float(lab[:, -1].mean()), 2),
                         "network_last": round(float(net[:, -1].mean()), 2),
                         "l1": round(float(np.abs(network[m] - labels[m]).mean()), 3)})
    return pd.DataFrame(rows)


def pick_frames(kinds: np.ndarray, per_kind: int, seed: int) -> np.ndarray:
    """Indices: up to `per_kind` of each kind, drawn without replacement, sorted."""
    rng = np.random.default_rng(seed)
    chosen = [rng.choice(np.flatnonzero(kinds == k), min(per_kind, int((kinds == k).sum())), replace=False)
              for k in KINDS if (kinds == k).any()]
    return np.sort(np.concatenate(chosen)) if chosen else np.zeros(0, int)


class FramesFor:
    """One split of a collected folder read as each network reads it (its BEV channels and target points,
    `network_reads`): a dataset per kind of input, built once; `any` for the labels, which all share."""

    def __init__(self, root: str, split: str, view_shift: float = 0.0) -> None:
        self.root, self.split, self.view_shift = root, split, view_shift
        self.sets: dict[tuple, DrivingDataset] = {}
        self.any = self.of({})

    def of(self, meta: dict) -> DrivingDataset:
        reads = network_reads(meta.get("model_config", {}))
        key = tuple(sorted(reads.items()))
        if key not in self.sets:
            self.sets[key] = DrivingDataset(self.root, split=self.split, augment=None, view_shift=self.view_shift,
                                            **reads)
        return self.sets[key]


def predict_waypoints(checkpoint: str | Path, meta: dict, dataset: DrivingDataset, indices: np.ndarray,
                      batch_size: int, brake_probability: float = 1.0,
                      targets: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The checkpoint's waypoints (N, 4, 2) on the dataset's frames, in eval mode, on the CPU, and the
    speed its agent would ask for (N,): the waypoints' desired speed, or a path plan's target speed by
    `brake_probability`; `meta` is its metadata (`read_meta`). `targets` (N, 2): target points given
    instead of the frames' own, one per index (an input moved alone)."""
    net = build_from_checkpoint(meta, str(checkpoint))
    load_weights(checkpoint, net)
    net.eval()
    waypoints, speeds = [], []
    with torch.no_grad():
        for b in range(0, len(indices), batch_size):
            items = [dataset[int(i)] for i in indices[b:b + batch_size]]
            x = {k: torch.stack([it[k] for it in items]) for k in ("rgb", "bev", "target_point", "speed")}
            if targets is not None:
                x["target_point"] = torch.as_tensor(targets[b:b + batch_size], dtype=torch.float32)
            out = net(x["rgb"], x["bev"], x["target_point"], x["speed"], heads="driving")
            wps = out["waypoints"].numpy()
            waypoints.append(wps)
            speeds.append(desired_speed(wps) if "target_speed" not in out else np.array(
                [target_speed(z, net.cfg.speed_bins, brake_probability) for z in out["target_speed"].double().numpy()]))
    if not waypoints:
        return np.zeros((0, 4, 2), np.float32), np.zeros(0)
    return np.concatenate(waypoints), np.concatenate(speeds)


def open_loop(checkpoints: list[str], cfg: OpenLoopConfig) -> pd.DataFrame:
    """The turn table of each checkpoint on the same frames, one block of rows per checkpoint."""
    if cfg.by_input and not cfg.views:
        raise ValueError("--by-input moves a shifted view's inputs one at a time: give it with --views")
    metas = {checkpoint: read_meta(checkpoint) for checkpoint in checkpoints}   # a bad path fails first
    if cfg.views:
        return open_loop_views(checkpoints, metas, cfg)
    frames = FramesFor(cfg.data, cfg.split)
    labels = frames.any.waypoint_labels()
    kinds = frame_kind(labels[:, -1])
    indices = pick_frames(kinds, cfg.frames, cfg.seed)
    tables = []
    for checkpoint in checkpoints:
        predicted, speeds = predict_waypoints(checkpoint, metas[checkpoint], frames.of(metas[checkpoint]), indices,
                                              cfg.batch_size, cfg.brake_probability)
        table = turn_table(labels[indices], predicted, kinds[indices], speeds)
        table.insert(0, "checkpoint", Path(checkpoint).name)
        tables.append(table)
    return pd.concat(tables, ignore_index=True)


def open_loop_views(checkpoints: list[str], metas: dict, cfg: OpenLoopConfig) -> pd.DataFrame:
    """The recovery table of each checkpoint on the same views: of frames where the expert drove
    straight, up to `cfg.frames` a side the driven line lies on."""
    views, frames = FramesFor(cfg.data, cfg.split, view_shift=1.0), FramesFor(cfg.data, cfg.split)
    straight = frame_kind(views.any.waypoint_labels()[:, -1]) == "straight"
    labels = views.any.per_frame(PREFIX + "waypoints")
    shifts = views.any.per_frame(SHIFT_KEY)
    toward = labels[:, RECOVERY_WAYPOINT, 1]
    sides = np.where(~straight, "", np.where(toward > MIN_CORRECTION, "left",
                                             np.where(toward < -MIN_CORRECTION, "right", "")))
    indices = pick_frames(sides, cfg.frames, cfg.seed)     # "" (turns, small corrections) is no kind: not drawn
    tables = []
    for checkpoint in checkpoints:
        view, driven = views.of(metas[checkpoint]), frames.of(metas[checkpoint])

        def predict(dataset: DrivingDataset, targets: np.ndarray | None = None) -> np.ndarray:
            return predict_waypoints(checkpoint, metas[checkpoint], dataset, indices, cfg.batch_size,
                                     cfg.brake_probability, targets)[0]
        predicted = predict(view)
        parts = {} if not cfg.by_input else {
            "sensors": predict(view, driven.target_inputs(indices)),
            "target": predict(driven, view.target_inputs(indices, views=True))}
        table = recovery_table(labels[indices], predicted, shifts[indices], parts)
        table.insert(0, "checkpoint", Path(checkpoint).name)
        tables.append(table)
    return pd.concat(tables, ignore_index=True)
