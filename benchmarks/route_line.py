"""What two target points would tell a network that one does not: the ego's place beside its route.

    python benchmarks/route_line.py --data data/train_lamps_s0 [--every 7]

`drivebench open-loop --views --by-input` finds that a network's way back from beside its line is its
target point's alone, and one point cannot tell a shift from a turn (it moves by the shift plus its
distance times the yaw). A leaderboard agent also knows the plan point before its target (the global
plan is handed to it; TransFuser's successors feed previous and next target points). On the shifted
views of validation frames where the expert drove straight, this rebuilds each route's target plan
(`plan_indices`, as the world does), finds the view's target among its points, and measures the view's
signed offset and heading from the line through that point and the one before, against the view's
known shift and yaw: how well a pair of target points would give the place a single one leaves open.
"""
from __future__ import annotations

import argparse

import numpy as np

from agents.training.dataset import DrivingDataset
from agents.training.frames import MEASUREMENTS, frame_kind
from agents.training.view_shift import PREFIX, SHIFT_KEY
from drivebench.env import TARGET_PLAN, load_town, plan_route
from drivebench.routing.global_plan import plan_indices, previous_plan_point
from drivebench.routing.suites import load_suite

def to_world(pose: tuple[float, float, float], local: np.ndarray) -> np.ndarray:
    """An ego-frame point (x forward, y left) in the world frame of `pose` (x, y, heading [rad])."""
    x, y, h = pose
    c, s = np.cos(h), np.sin(h)
    return np.array([x + c * local[0] - s * local[1], y + s * local[0] + c * local[1]])


def view_pose(pose: tuple[float, float, float], shift: np.ndarray) -> tuple[float, float, float]:
    """The pose of a view: `shift` = (metres to the left, yaw [rad]) from the driven pose."""
    x, y, h = pose
    return x - np.sin(h) * shift[0], y + np.cos(h) * shift[0], h + shift[1]


def place_from_line(pose: tuple[float, float, float], previous: np.ndarray, target: np.ndarray) -> tuple[float, float]:
    """Signed offset (left +) and heading error [rad] of `pose` from the line previous -> target."""
    d = (target - previous) / np.linalg.norm(target - previous)
    offset = d[0] * (pose[1] - previous[1]) - d[1] * (pose[0] - previous[0])
    return float(offset), float((pose[2] - np.arctan2(d[1], d[0]) + np.pi) % (2 * np.pi) - np.pi)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", required=True, help="a folder collected with --view-shift")
    ap.add_argument("--every", type=int, default=7, help="every n-th validation frame")
    args = ap.parse_args()
    specs = {str(r.id): r for r in load_suite("training")}
    dataset = DrivingDataset(args.data, split="val", augment=None, view_shift=1.0)
    straight = frame_kind(dataset.waypoint_labels()[:, -1]) == "straight"
    picked = np.flatnonzero(straight & (np.arange(len(dataset)) % args.every == 0))
    measurements = dataset.per_frame("measurements", picked).astype(float)
    shifts = dataset.per_frame(SHIFT_KEY, picked).astype(float)
    view_targets = dataset.per_frame(PREFIX + "target", picked).astype(float)
    ix = MEASUREMENTS.index("x")        # x, y, heading follow it
    plans: dict[str, np.ndarray] = {}
    rows = []
    for n, route in enumerate(dataset.index.route.iloc[picked].astype(str)):
        if route not in plans:
            spec = specs[route]
            town = load_town(spec.town)
            dense = plan_route(town, spec.waypoints, name=f"route {route}")
            plans[route] = dense.points[plan_indices(dense, town, TARGET_PLAN, np.asarray(spec.waypoints))]
        pose = view_pose(tuple(measurements[n, ix:ix + 3]), shifts[n])
        target = to_world(pose, view_targets[n])
        previous = previous_plan_point(plans[route], target)
        if previous is None:
            continue      # a target beside the plan, or its first point (no plan point before it)
        offset, heading = place_from_line(pose, previous, target)
        rows.append((*shifts[n], offset, heading, np.linalg.norm(target - previous)))
    r = np.array(rows)
    miss, turn = np.abs(r[:, 2] - r[:, 0]), np.abs(r[:, 3] - r[:, 1])
    print(f"{len(r)} views of straight driving (every {args.every}th validation frame)")
    print("offset from the line - the view's shift [m], 10/50/90 %:", np.percentile(r[:, 2] - r[:, 0], [10, 50, 90]).round(2))
    print("heading from the line - the view's yaw [rad], 10/50/90 %:", np.percentile(r[:, 3] - r[:, 1], [10, 50, 90]).round(3))
    print(f"within 0.1 / 0.25 m: {(miss < 0.1).mean():.3f} / {(miss < 0.25).mean():.3f}; within 1 degree: "
          f"{(turn < np.radians(1)).mean():.3f}; segment length 10/50/90 %: {np.percentile(r[:, 4], [10, 50, 90]).round(1)} m")


if __name__ == "__main__":
    main()
