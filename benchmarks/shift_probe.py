"""Where a network still knows how far its view is shifted: a linear probe on its features.

    python benchmarks/shift_probe.py CKPT... --data data/train_lamps_s0 [--views 3000] [--threads 1]

`drivebench open-loop --views --by-input` measures that the plan's way back comes from the target point,
not from the sensors. This asks whether the sensors' features hold the shift at all, stage by stage: on
shifted views of validation frames (a folder collected with `--view-shift`), ridge regressions from each
named feature (flattened, target point not among the inputs) to the view's lateral shift and yaw,
fitted on a third of the routes, the ridge chosen on another third, R^2 reported on the last. A
feature that keeps where things are (a stage's map, the BEV decoder's map) can hold the shift; the
`fused` vector, the global average pools of both streams that TransFuser's waypoint GRU reads, may not.
The view's target point (x, y) is probed too: what the GRU's other input tells. Reference rows (no
network): the view's own BEV road label and its LiDAR histogram's two channels, each averaged to 16 x 16,
and the camera's road mask averaged to 12 x 48: what a linear probe finds where the road's place is given;
and the view's target point, alone and with the plan point before it (`--target-points 2`), each with the
products of its coordinates (a quadratic probe): what one and two target points can tell of the shift.
"""
from __future__ import annotations

import argparse
import zlib

import cv2
import numpy as np
import pandas as pd
import torch

from agents.models.builders import build_from_checkpoint
from agents.training.checkpoints import load_weights, read_meta
from agents.training.dataset import DrivingDataset
from agents.training.frames import frame_kind
from agents.training.open_loop import FramesFor
from agents.training.view_shift import PREFIX, SHIFT_KEY
from drivebench.sensors.labels import ROAD as BEV_ROAD
from drivebench.sensors.scene import ROAD

RIDGES = (1e-2, 1e-1, 1.0, 10.0, 100.0, 1e3, 1e4)
FEATURES = ("image_s4", "lidar_s4", "bev_map", "fused")


def route_thirds(routes: pd.Series) -> np.ndarray:
    """0, 1 or 2 per frame by its route (fit / choose the ridge / report), the same for every network."""
    return routes.map(lambda r: zlib.crc32(f"probe{r}".encode()) % 3).to_numpy()


def ridge_r2(x: np.ndarray, y: np.ndarray, part: np.ndarray) -> float:
    """R^2 on part 2 of a ridge fitted on part 0 with the ridge that scores best on part 1."""
    mean, std = x[part == 0].mean(0), x[part == 0].std(0) + 1e-6
    z = (x - mean) / std
    a, b = z[part == 0], y[part == 0] - y[part == 0].mean()

    def fit(lam: float) -> np.ndarray:   # in the dual when there are more features than frames
        if a.shape[1] > a.shape[0]:
            return a.T @ np.linalg.solve(a @ a.T + lam * np.eye(len(a)), b)
        return np.linalg.solve(a.T @ a + lam * np.eye(a.shape[1]), a.T @ b)

    def r2(w: np.ndarray, k: int) -> float:
        pred = z[part == k] @ w + y[part == 0].mean()
        return 1.0 - float(((y[part == k] - pred) ** 2).sum() / ((y[part == k] - y[part == k].mean()) ** 2).sum())

    best = max(RIDGES, key=lambda lam: r2(fit(lam), 1))
    return r2(fit(best), 2)


def features_of(checkpoint: str, dataset: DrivingDataset, indices: np.ndarray, batch: int = 64) -> dict[str, np.ndarray]:
    meta = read_meta(checkpoint)
    net = build_from_checkpoint(meta, checkpoint)
    load_weights(checkpoint, net)
    net.eval()
    out: dict[str, list[np.ndarray]] = {k: [] for k in (*FEATURES, "target_point")}
    with torch.no_grad():
        for b in range(0, len(indices), batch):
            items = [dataset[int(i)] for i in indices[b:b + batch]]
            x = {k: torch.stack([it[k] for it in items]) for k in ("rgb", "bev", "target_point", "speed")}
            feats = net(x["rgb"], x["bev"], x["target_point"], x["speed"], heads="driving")["features"]
            for k in FEATURES:
                out[k].append(feats[k].flatten(1).float().numpy())
            out["target_point"].append(x["target_point"].numpy())   # the input the GRU reads beside `fused`
    return {k: np.concatenate(v) for k, v in out.items()}


def quadratic(x: np.ndarray) -> np.ndarray:
    """x's columns and every product of two of them (with themselves)."""
    k = x.shape[1]
    return np.concatenate([x] + [x[:, i:i + 1] * x[:, j:j + 1] for i in range(k) for j in range(i, k)], 1)


def reference_inputs(dataset: DrivingDataset, indices: np.ndarray, pairs: DrivingDataset) -> dict[str, np.ndarray]:
    """Flattened maps that hold the road's place by construction (labels) or as sensed (inputs), and
    the target inputs of one and of two points (`pairs`: the same views read with two target points)."""
    two = pairs.target_inputs(indices, views=True).astype(np.float64)
    def pooled(key: str, size: tuple[int, int], pick) -> np.ndarray:
        return np.stack([cv2.resize(pick(m).astype(np.float32), size, interpolation=cv2.INTER_AREA).ravel()
                         for m in dataset.per_frame(PREFIX + key, indices)])
    return {"label: BEV road": pooled("bev_semantics", (16, 16), lambda m: m == BEV_ROAD),
            "input: LiDAR below": pooled("lidar_bev", (16, 16), lambda m: m[0]),
            "input: LiDAR above": pooled("lidar_bev", (16, 16), lambda m: m[1]),
            "label: camera road": pooled("semantics", (48, 12), lambda m: m == ROAD),
            "input: target point, quadratic": quadratic(two[:, :2]),
            "input: two target points, quadratic": quadratic(two)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoints", nargs="+")
    ap.add_argument("--data", required=True, help="a folder collected with --view-shift")
    ap.add_argument("--views", type=int, default=3000, help="validation views drawn (evenly, seed 0)")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--straight", action="store_true", help="only views of frames where the expert drove straight")
    ap.add_argument("--csv", default=None)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    frames = FramesFor(args.data, "val", view_shift=1.0)
    dataset = frames.any
    rng = np.random.default_rng(0)
    pool = np.flatnonzero(frame_kind(dataset.waypoint_labels()[:, -1]) == "straight") if args.straight \
        else np.arange(len(dataset))
    indices = np.sort(rng.choice(pool, min(args.views, len(pool)), replace=False))
    shifts = dataset.per_frame(SHIFT_KEY, indices)
    part = route_thirds(dataset.index.route.iloc[indices])
    rows = []
    for checkpoint in args.checkpoints:
        feats = features_of(checkpoint, frames.of(read_meta(checkpoint)), indices)
        for name, x in feats.items():
            rows.append({"checkpoint": checkpoint.rsplit("/", 1)[-1], "feature": name, "dims": x.shape[1],
                         "r2_shift": round(ridge_r2(x, shifts[:, 0], part), 3),
                         "r2_yaw": round(ridge_r2(x, shifts[:, 1], part), 3)})
    for name, x in reference_inputs(dataset, indices, frames.of({"model_config": {"target_points": 2}})).items():
        rows.append({"checkpoint": "(no network)", "feature": name, "dims": x.shape[1],
                     "r2_shift": round(ridge_r2(x, shifts[:, 0], part), 3), "r2_yaw": round(ridge_r2(x, shifts[:, 1], part), 3)})
    table = pd.DataFrame(rows)
    print(f"{len(indices)} validation views{' of straight driving' if args.straight else ''} (fit / ridge / report routes: {np.bincount(part, minlength=3).tolist()} views)")
    print(table.to_string(index=False))
    if args.csv:
        table.to_csv(args.csv, index=False)


if __name__ == "__main__":
    main()
