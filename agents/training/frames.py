"""What one saved frame holds, and one route's frames as a compressed archive (written atomically).

A route's archive `routes/route_<id>.npz` stacks its frames (N) per key:
- rgb (N, H, W, 3) uint8, depth (N, H, W) float16 [m], semantics (N, H, W) uint8 (7 classes);
- lidar_bev (N, C, Hb, Wb) float16: the preset's LiDAR BEV histogram (the LiDAR points are not
  kept: the networks read the histogram), bev_semantics (N, Hb, Wb) uint8 (3 classes);
- boxes (N, MAX_BOXES, 9) float32 in the frame's ego frame (`sensors.labels.OBJECT_COLUMNS`), with
  box_count (N,);
- measurements (N, len(MEASUREMENTS)) float32 (speed, pose, target point, route command, the
  expert's control and brake flag);
- waypoints (N, WAYPOINTS, 2) float32: where the ego actually was 0.5, 1.0, 1.5 and 2.0 s later,
  in the frame's ego frame (x forward, y left) - TransFuser's labels.
- with `--view-shift` (view_shift.py), each frame's shifted view: shifted_rgb, shifted_depth,
  shifted_semantics, shifted_lidar_bev, shifted_bev_semantics, shifted_boxes, shifted_box_count as
  above, shifted_target (N, 2) and shifted_waypoints (N, WAYPOINTS, 2) in the shifted pose's frame,
  and view_shift (N, 2): the shift (lateral [m], yaw [rad]).
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from agents.training.view_shift import PREFIX, SHIFT_KEY
from drivebench.world.geometry import to_local

MEASUREMENTS = ("speed", "x", "y", "heading", "target_x", "target_y", "command", "steer", "throttle", "brake",
                "brake_flag")
TARGET_COLUMNS = [MEASUREMENTS.index("target_x"), MEASUREMENTS.index("target_y")]  # the target point, ego frame
COMMANDS = {"left": 1, "right": 2, "straight": 3, "follow": 4}  # CARLA RoadOption values
WAYPOINTS, WAYPOINT_DT = 4, 0.5   # [s] between label waypoints
MAX_BOXES = 64
TURN_LATERAL = 1.0      # [m] the expert's last waypoint this far to a side: a turning frame
STRAIGHT_LATERAL = 0.3  # [m] within this: a straight frame
MOVING_FORWARD = 3.0    # [m] a last waypoint nearer than this: a standing (or stopping) frame
STANDSTILL = 0.5        # [m/s] below this, a frame whose last waypoint is not near is a move-off
FRAME_KINDS = ("left", "right", "straight", "standing")


def steps_between_frames(hz: float) -> int:
    """Agent steps (10 Hz) between two kept frames at `hz`."""
    return max(int(round(10.0 / hz)), 1)


@dataclass
class Frame:
    """One kept frame before its waypoint labels are known (they need the next 2 s)."""
    step: int                       # agent step of the frame
    sensors: dict                   # rgb, depth, semantics, bev, bev_semantics, objects, objects_count
    measurements: np.ndarray        # MEASUREMENTS
    view: dict | None = None        # the shifted view's sensors and its "target" point (--view-shift)
    shift: np.ndarray | None = None  # that view's (lateral [m], yaw [rad])


def frame_kind(last: np.ndarray) -> np.ndarray:
    """Per frame, the kind of the expert's 2 s from its last label waypoint (N, 2): left | right |
    straight | standing | "" (a gentle curve, between straight and turning)."""
    x, y = last[:, 0], last[:, 1]
    kind = np.full(len(last), "", dtype=object)
    moving = x > MOVING_FORWARD
    kind[moving & (y > TURN_LATERAL)] = "left"
    kind[moving & (y < -TURN_LATERAL)] = "right"
    kind[moving & (np.abs(y) < STRAIGHT_LATERAL)] = "straight"
    kind[~moving] = "standing"
    return kind


def move_off_frames(labels: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """Per frame, whether the expert leaves a standstill over the label's 2 s: below STANDSTILL now,
    its last waypoint (labels (N, WAYPOINTS, 2)) at least MOVING_FORWARD away (a green light, a queue
    that starts). About 1 % of the frames as driven, where standing ones are about half."""
    return (np.asarray(speed, float) < STANDSTILL) & (np.linalg.norm(np.asarray(labels, float)[:, -1], axis=1)
                                                       >= MOVING_FORWARD)


def future_positions(poses: np.ndarray, step: int, steps_per_label: int) -> np.ndarray | None:
    """(WAYPOINTS, 2) world positions of `poses` (x, y, heading per agent step) at the label times
    after `step`, or None when the route ended before the last of them."""
    last = step + WAYPOINTS * steps_per_label
    if last >= len(poses):
        return None
    return poses[step + steps_per_label:last + 1:steps_per_label, :2]


def future_waypoints(poses: np.ndarray, step: int, steps_per_label: int) -> np.ndarray | None:
    """future_positions in the ego frame of `step` (TransFuser's waypoint labels)."""
    ahead = future_positions(poses, step, steps_per_label)
    if ahead is None:
        return None
    x, y, h = poses[step]
    return to_local(ahead, np.array([x, y]), float(h)).astype(np.float32)


def sensor_arrays(sensors: list[dict]) -> dict[str, np.ndarray]:
    """The archive arrays of frames' sensors (rgb ... box_count)."""
    def col(key):
        return np.stack([f[key] for f in sensors])
    boxes = np.zeros((len(sensors), MAX_BOXES, 9), np.float32)
    counts = np.zeros(len(sensors), np.int16)
    for i, f in enumerate(sensors):
        n = min(int(f["objects_count"][0]), MAX_BOXES)
        boxes[i, :n], counts[i] = f["objects"][:n], n
    return {"rgb": col("rgb"), "depth": col("depth").astype(np.float16), "semantics": col("semantics"),
            "lidar_bev": col("bev").astype(np.float16), "bev_semantics": col("bev_semantics"),
            "boxes": boxes, "box_count": counts}


def stack_frames(frames: list[Frame], waypoints: list[np.ndarray],
                 view_waypoints: list[np.ndarray] | None = None) -> dict[str, np.ndarray]:
    """The archive arrays of a route's kept frames (and of their shifted views, when they have them)."""
    out = {**sensor_arrays([f.sensors for f in frames]),
           "measurements": np.stack([f.measurements for f in frames]).astype(np.float32),
           "waypoints": np.stack(waypoints).astype(np.float32),
           "step": np.array([f.step for f in frames], np.int32)}
    if view_waypoints is not None:
        views = [f.view for f in frames]
        out.update({PREFIX + k: v for k, v in sensor_arrays(views).items()})
        out[PREFIX + "target"] = np.stack([v["target"] for v in views]).astype(np.float32)
        out[PREFIX + "waypoints"] = np.stack(view_waypoints).astype(np.float32)
        out[SHIFT_KEY] = np.stack([f.shift for f in frames]).astype(np.float32)
    return out


def write_archive(path: Path, arrays: dict[str, np.ndarray], meta: dict) -> None:
    """Compressed .npz and its .json side file, each written to a temporary name and renamed, the
    .json last: a route counts as collected only once its .json exists."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.stem + ".tmp.npz")
    np.savez_compressed(tmp, **arrays)
    os.replace(tmp, path)
    side = path.with_suffix(".json")
    tmp_json = side.with_name(side.stem + ".tmp.json")
    tmp_json.write_text(json.dumps(meta, indent=1))
    os.replace(tmp_json, side)


def read_archive(path: Path) -> dict[str, np.ndarray]:
    """A route archive's arrays (never unpickled: object arrays are refused)."""
    with np.load(path, allow_pickle=False) as data:
        return {k: data[k] for k in data.files}
