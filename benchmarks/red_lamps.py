"""What the camera shows of red lights at the preset's size, and whether the networks stop for them,
open loop on collected frames.

    python benchmarks/red_lamps.py agents/weights/candidates/teacher_lamps_s0.safetensors ... \
        --data data/train_lamps_s0 --split val [--frames 400] [--csv out.csv]

A signal head's lit red or yellow lamp is semantic class 3 (drivebench/sensors/scene.py), so each
frame's semantic label says how many pixels of it the camera gives the network. Then, on the frames of
six groups (standing with a red lamp in view or none; moving off from a standstill, with a red lamp in
view or none; moving above 2 m/s where the expert slows hard, with a red lamp in view or none), what
the expert's plan and the network's plan do:
- standing (the expert's plan stays within 3 m) and moving off (below 0.5 m/s, the expert's plan
  leaves: a green light, a queue that starts): the share of frames on which TransFuser's controller
  brakes (desired speed below 0.4 m/s) for the expert's plan and for the network's, the network's by
  the lamp's pixel count. A network that brakes where the expert moves off waits for the stuck creep
  in closed loop (`benchmarks/light_crossings.py`);
- slowing: the plan's reach, its last waypoint's distance over speed x 2 s (1: it keeps its speed;
  the frames are those where the expert's is below 0.5), its median and the share below 0.5.
With a lamp in view, each pixel-count bin gives the network's share and the expert's, and its frames.
A network that does not see the lamp goes on at a red light, or slows for it later than the expert.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
import torch

from agents.driving.controller import ControllerConfig, desired_speed
from agents.training.checkpoints import read_meta
from agents.training.dataset import DrivingDataset, cached_route
from agents.training.frames import MEASUREMENTS, MOVING_FORWARD, WAYPOINT_DT, WAYPOINTS, move_off_frames
from agents.training.open_loop import FramesFor, predict_waypoints
from drivebench.scoring.records import write_csv_atomic
from drivebench.sensors.scene import RED_LIGHT

MOVING = 2.0            # [m/s] a moving frame
SLOWING_REACH = 0.5     # the expert's plan reaches less than this share of speed x its horizon: it slows hard
PIXEL_BINS = ((1, 2), (3, 4), (5, 8), (9, 10**6))
HORIZON = WAYPOINTS * WAYPOINT_DT   # [s] the last waypoint's time


def red_pixels(dataset: DrivingDataset) -> np.ndarray:
    """Per frame, the number of pixels of class RED_LIGHT (a lit red or yellow lamp) in its semantics
    (each route's cached semantics opened once)."""
    counts = np.zeros(len(dataset.index), int)
    for file, rows in dataset.index.groupby("file").indices.items():
        semantics = cached_route(dataset.root, file, ("semantics",))["semantics"]
        frames = dataset.index.frame.to_numpy()[rows].astype(int)
        counts[rows] = (np.asarray(semantics[frames]) == RED_LIGHT).sum(axis=(1, 2))
    return counts


def reach(waypoints: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """The last waypoint's distance over speed x the plan's horizon (1: the plan keeps the speed)."""
    return np.linalg.norm(np.asarray(waypoints, float)[:, -1], axis=1) / (HORIZON * np.maximum(speed, 1e-3))


def frame_groups(labels: np.ndarray, speed: np.ndarray, red: np.ndarray) -> dict[str, np.ndarray]:
    """Boolean masks of the six groups over the frames."""
    standing = np.linalg.norm(labels[:, -1], axis=1) < MOVING_FORWARD
    moving_off = move_off_frames(labels, speed)
    slowing = (speed > MOVING) & (reach(labels, speed) < SLOWING_REACH)
    return {"standing, red lamp in view": standing & (red > 0), "standing, no red lamp": standing & (red == 0),
            "moving off, red lamp in view": moving_off & (red > 0), "moving off, no red lamp": moving_off & (red == 0),
            "slowing, red lamp in view": slowing & (red > 0), "slowing, no red lamp": slowing & (red == 0)}


def group_row(group: str, expert: np.ndarray, network: np.ndarray, network_speed: np.ndarray, speed: np.ndarray,
              red: np.ndarray) -> dict:
    """One group's row: frames, then braking (standing groups) or reach (slowing groups) of the expert's
    plans and the network's on them, and for groups with a lamp in view the network's by pixel count."""
    row: dict = {"frames": group, "n": len(expert)}
    if group.startswith(("standing", "moving off")):
        brake = ControllerConfig().brake_speed
        network_stops, expert_stops = network_speed < brake, desired_speed(expert) < brake
        row |= {"expert_brakes": round(float(expert_stops.mean()), 3),
                "network_brakes": round(float(network_stops.mean()), 3)}
    else:
        network_reach = reach(network, speed)
        network_stops, expert_stops = network_reach < SLOWING_REACH, reach(expert, speed) < SLOWING_REACH
        row |= {"expert_reach": round(float(np.median(reach(expert, speed))), 2),
                "network_reach": round(float(np.median(network_reach)), 2),
                "network_slows": round(float(network_stops.mean()), 3)}
    if "red lamp in view" in group:   # the network's share / the expert's (frames), by the lamp's pixels
        for lo, hi in PIXEL_BINS:
            m = (red >= lo) & (red <= hi)
            row[f"{lo}-{hi if hi < 10**6 else 'more'} px"] = \
                f"{network_stops[m].mean():.2f} / {expert_stops[m].mean():.2f} ({int(m.sum())})" if m.any() else ""
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("checkpoints", nargs="+")
    parser.add_argument("--data", required=True)
    parser.add_argument("--split", default="val", choices=("train", "val", "all"))
    parser.add_argument("--frames", type=int, default=400, help="at most this many frames a group")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--csv", help="write the table here too")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    frames = FramesFor(args.data, args.split)
    dataset = frames.any
    red = red_pixels(dataset)
    labels = dataset.waypoint_labels()
    speed = dataset.per_frame("measurements")[:, MEASUREMENTS.index("speed")]
    seen = red[red > 0]
    print(f"{args.data} ({args.split}): {len(red)} frames, {len(seen)} with a red or yellow lamp in view; its pixels: "
          f"median {np.median(seen):.0f}, 10 % at most {np.percentile(seen, 10):.0f}, 90 % at most "
          f"{np.percentile(seen, 90):.0f} (images {tuple(dataset.image_size)})")
    rng = np.random.default_rng(args.seed)
    picked = {g: np.sort(rng.choice(np.flatnonzero(m), min(args.frames, int(m.sum())), replace=False))
              for g, m in frame_groups(labels, speed, red).items()}
    every = np.unique(np.concatenate(list(picked.values())))
    rows = []
    for checkpoint in args.checkpoints:
        meta = read_meta(checkpoint)
        waypoints, speeds = predict_waypoints(checkpoint, meta, frames.of(meta), every, 32)
        at = {int(i): j for j, i in enumerate(every)}
        for group, idx in picked.items():
            j = np.array([at[int(i)] for i in idx], int)
            rows.append({"checkpoint": Path(checkpoint).stem,
                         **group_row(group, labels[idx], waypoints[j], speeds[j], speed[idx], red[idx])})
    table = pd.DataFrame(rows)
    print(table.to_string(index=False))
    if args.csv:
        write_csv_atomic(args.csv, table)


if __name__ == "__main__":
    main()
