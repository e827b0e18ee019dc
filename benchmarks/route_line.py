"""What two target points would tell a network that one does not: the ego's place beside its route.

    python benchmarks/route_line.py --data data/train_lamps_s0 [--every 7]

`drivebench open-loop --views --by-input` finds that a network's way back from beside its line is its
target point's alone, and one point cannot tell a shift from a turn (it moves by the shift plus its
distance times the yaw). A leaderboard agent also knows the plan point before its target (the global
plan is handed to it; TransFuser's successors feed previous and next target points). On the shifted
views of validation frames where the expert drove straight, this rebuilds each route's target plan
(`target_plan_points`, as the world does), finds the view's target among its points, and measures the view's
signed offset and heading from the line through that point and the one before, against the view's
known shift and yaw: how well a pair of target points would give the place a single one leaves open.
`--driven`: the same on the driven frames themselves (shift 0), i.e. how far from that line the
frames a network trains on without views lie: what a two-target-point network sees of an offset there.
"""
from __future__ import annotations

import argparse

import numpy as np

from agents.training.dataset import DrivingDataset
from agents.training.frames import MEASUREMENTS, frame_kind
from agents.training.view_shift import PREFIX, SHIFT_KEY, shifted_pose
from drivebench.routing.global_plan import previous_plan_point
from drivebench.world.geometry import to_world

def place_from_line(pose: tuple[float, float, float], previous: np.ndarray, target: np.ndarray) -> tuple[float, float]:
    """Signed offset (left +) and heading error [rad] of `pose` from the line previous -> target."""
    d = (target - previous) / np.linalg.norm(target - previous)
    offset = d[0] * (pose[1] - previous[1]) - d[1] * (pose[0] - previous[0])
    return float(offset), float((pose[2] - np.arctan2(d[1], d[0]) + np.pi) % (2 * np.pi) - np.pi)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", required=True, help="a folder collected with --view-shift")
    ap.add_argument("--every", type=int, default=7, help="every n-th validation frame")
    ap.add_argument("--driven", action="store_true", help="the driven frames (every kind), not their views")
    args = ap.parse_args()
    dataset = DrivingDataset(args.data, split="val", augment=None, view_shift=1.0)
    if args.driven:
        driven_offsets(dataset, args.every)
        return
    straight = frame_kind(dataset.waypoint_labels()[:, -1]) == "straight"
    picked = np.flatnonzero(straight & (np.arange(len(dataset)) % args.every == 0))
    measurements = dataset.per_frame("measurements", picked).astype(float)
    shifts = dataset.per_frame(SHIFT_KEY, picked).astype(float)
    view_targets = dataset.per_frame(PREFIX + "target", picked).astype(float)
    ix = MEASUREMENTS.index("x")        # x, y, heading follow it
    rows = []
    for n, route in enumerate(dataset.index.route.iloc[picked].astype(str)):
        position, heading = shifted_pose(*measurements[n, ix:ix + 3], shifts[n])
        target = to_world(view_targets[n], position, heading)
        previous = previous_plan_point(dataset.route_plans.points(route), target)
        if previous is None:
            continue      # a target beside the plan, or its first point (no plan point before it)
        offset, turn = place_from_line((*position, heading), previous, target)
        rows.append((*shifts[n], offset, turn, np.linalg.norm(target - previous)))
    r = np.array(rows)
    miss, turn = np.abs(r[:, 2] - r[:, 0]), np.abs(r[:, 3] - r[:, 1])
    print(f"{len(r)} views of straight driving (every {args.every}th validation frame)")
    print("offset from the line - the view's shift [m], 10/50/90 %:", np.percentile(r[:, 2] - r[:, 0], [10, 50, 90]).round(2))
    print("heading from the line - the view's yaw [rad], 10/50/90 %:", np.percentile(r[:, 3] - r[:, 1], [10, 50, 90]).round(3))
    print(f"within 0.1 / 0.25 m: {(miss < 0.1).mean():.3f} / {(miss < 0.25).mean():.3f}; within 1 degree: "
          f"{(turn < np.radians(1)).mean():.3f}; segment length 10/50/90 %: {np.percentile(r[:, 4], [10, 50, 90]).round(1)} m")


def driven_offsets(dataset: DrivingDataset, every: int) -> None:
    """The driven frames' offsets and heading errors from the line through their target point and the
    plan point before it."""
    picked = np.arange(0, len(dataset), every)
    kinds = frame_kind(dataset.waypoint_labels()[picked, -1])
    m = dataset.per_frame("measurements", picked).astype(float)
    ix = MEASUREMENTS.index("x")
    rows = []
    for n, route in enumerate(dataset.index.route.iloc[picked].astype(str)):
        position, heading = m[n, ix:ix + 2], float(m[n, ix + 2])
        target = to_world(m[n, MEASUREMENTS.index("target_x"):MEASUREMENTS.index("target_y") + 1], position, heading)
        previous = previous_plan_point(dataset.route_plans.points(route), target)
        if previous is not None:
            rows.append((kinds[n] == "straight", *place_from_line((*position, heading), previous, target)))
    every_row = np.array(rows)
    print(f"{len(every_row)} driven frames (every {every}th validation frame with a plan point before its target)")
    for name, r in (("all", every_row), ("straight", every_row[every_row[:, 0] > 0])):
        off, turn = np.abs(r[:, 1]), np.degrees(np.abs(r[:, 2]))
        print(f"{name} ({len(r)}): |offset| from the line 50/90/99 % {np.percentile(off, [50, 90, 99]).round(2)} m, "
              f"beyond 0.3 / 1.0 m {(off > 0.3).mean():.3f} / {(off > 1.0).mean():.3f}; "
              f"|heading| 50/90/99 % {np.percentile(turn, [50, 90, 99]).round(1)} deg")


if __name__ == "__main__":
    main()
