"""A torch Dataset over a collected folder (`drivebench collect`): route-wise train/validation split,
the paper's reduced photometric jitter, and one geometric transform applied to every modality and label.

- Split: a route is in validation when crc32(route id) % 100 < 100 * val_fraction (stable, no route
  in both; at least one route on each side when there are two or more).
- Photometric (training only): brightness and contrast jitter of +-10 % (Section 3.1: brightness and
  contrast only, at a reduced magnitude). ImageNet normalisation is the network's first operation
  (DrivingNetwork), so training and the driving agent feed the same 0..255 images.
- Geometric (training only): a yaw of the ego frame by up to +-5 degrees. The panorama shifts by the
  matching number of columns (its columns are nearly uniform in azimuth), the BEV grids rotate about
  the ego, and waypoints, target point and boxes rotate with them, so every modality stays registered.
- View shifts (`view_shift` P > 0, a folder collected with `--view-shift`; training's parts only, and
  `drivebench open-loop --views`): with
  probability P a frame is read from its shifted view (view_shift.py): sensors, boxes, target point
  and waypoints as seen from a pose beside the ego, the speed and command the frame's own.
- Two target points (`target_points` 2, ModelConfig.target_points): the frame's target point and the
  plan point before it, from its route's target plan rebuilt as the world builds it (the collection's
  suite and recorded target plan; route_plans.py), in the frame's
  ego frame or its shifted view's, and rotated with the target by the augmentation.
- Path-and-speed labels (`path`, `path_mask`, `target_speed`) only for a network with that plan
  (`PathLabels`, from its config): computed once per route from the route's own poses and waypoints
  (path_labels.py), and rotated with the waypoints.
- Archives are compressed; on first use each route is unpacked once into `cache/` (.npy files,
  written atomically) and then memory-mapped, so random access costs no decompression.
"""
from __future__ import annotations

import os
import zlib
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import pandas as pd
import torch
from torch.utils.data import ConcatDataset, Dataset

from agents.driving.inputs import network_inputs
from agents.models.path_plan import two_hot
from agents.training.frames import MEASUREMENTS, TARGET_COLUMNS, read_archive, steps_between_frames
from agents.training.path_labels import route_paths, target_speeds
from agents.training.route_plans import RoutePlans
from agents.training.view_shift import PREFIX, SHIFT_KEY
from drivebench.env import recorded_target_plan

ARRAYS = ("rgb", "depth", "semantics", "lidar_bev", "bev_semantics", "boxes", "box_count", "measurements",
          "waypoints", "step")
DEPTH_SCALE = 50.0            # [m] depth targets are depth / 50, clipped to 1 (the decoder's sigmoid range)
HEAD_STRIDE = 4               # BEV heads run at 1/4 of the BEV grid
BOX_CLASSES = {1: 0, 4: 1}    # objects' class (vehicle, walker) -> detection channel
VIEW_ARRAYS = (*(PREFIX + k for k in ("rgb", "depth", "semantics", "lidar_bev", "bev_semantics", "boxes", "box_count",
                                      "target", "waypoints")), SHIFT_KEY)   # a frame's shifted view and its shift


@dataclass(frozen=True)
class Augment:
    brightness: float = 0.10      # +- fraction of 255 added
    contrast: float = 0.10        # +- fraction of scaling about the mean
    max_yaw: float = 5.0          # [deg] of the ego-frame rotation


@dataclass(frozen=True)
class PathLabels:
    """What a path-and-speed network (`plan: path`) learns: its path's points and spacing, its speed bins."""
    points: int
    spacing: float
    speed_bins: tuple[float, ...]


def path_labels_for(cfg) -> PathLabels | None:
    """The path labels a model config asks for (None: TransFuser's waypoints only)."""
    return PathLabels(cfg.path_points, cfg.path_spacing, tuple(cfg.speed_bins)) if cfg.plan == "path" else None


def route_split(routes: list[str], val_fraction: float) -> dict[str, str]:
    """route id -> "train" | "val", stable across machines."""
    split = {r: ("val" if zlib.crc32(str(r).encode()) % 100 < 100 * val_fraction else "train") for r in routes}
    if len(routes) >= 2 and len(set(split.values())) == 1:  # never an empty side
        flip = sorted(routes, key=lambda r: zlib.crc32(str(r).encode()))[0]
        split[flip] = "train" if split[flip] == "val" else "val"
    return split


def cached_route(root: Path, file: str, keys: tuple[str, ...] = ARRAYS) -> dict[str, np.ndarray]:
    """The route's arrays `keys`, memory-mapped from cache/ (unpacked from the archive on first use)."""
    folder = root / "cache" / Path(file).stem
    if not (folder / "done").exists() or not all((folder / f"{key}.npy").exists() for key in keys):
        folder.mkdir(parents=True, exist_ok=True)
        arrays = read_archive(root / "routes" / file)
        for key in keys:
            tmp = folder / f"{key}.tmp.npy"
            np.save(tmp, arrays[key])
            os.replace(tmp, folder / f"{key}.npy")
        (folder / "done").write_text("ok")
    return {key: np.load(folder / f"{key}.npy", mmap_mode="r") for key in keys}


def rotate_points(xy: np.ndarray, yaw: float) -> np.ndarray:
    """Points in the ego frame expressed in a frame rotated by `yaw` [rad] (counter-clockwise)."""
    c, s = np.cos(yaw), np.sin(yaw)
    return xy @ np.array([[c, -s], [s, c]], dtype=xy.dtype)


def rotate_bev(grid: np.ndarray, yaw: float, nearest: bool) -> np.ndarray:
    """(..., H, W) BEV grid (row 0 ahead, ego at the bottom centre) seen from a frame rotated by `yaw`."""
    h, w = grid.shape[-2:]
    m = cv2.getRotationMatrix2D((w / 2 - 0.5, h - 0.5), -np.degrees(yaw), 1.0)
    flags = cv2.INTER_NEAREST if nearest else cv2.INTER_LINEAR
    planes = grid.reshape(-1, h, w)
    out = [cv2.warpAffine(np.ascontiguousarray(p), m, (w, h), flags=flags, borderValue=0) for p in planes]
    return np.stack(out).reshape(grid.shape)


def shift_image(img: np.ndarray, columns: int) -> np.ndarray:
    """Shift an (H, W, ...) image right by `columns`, repeating the edge column."""
    if columns == 0:
        return img
    out = np.roll(img, columns, axis=1)
    if columns > 0:
        out[:, :columns] = img[:, :1]
    else:
        out[:, columns:] = img[:, -1:]
    return out


def detection_targets(boxes: np.ndarray, grid: int, pixels_per_meter: float, half_width: float, ahead: float,
                      classes: int = 2, yaw_bins: int = 12) -> dict[str, np.ndarray]:
    """CenterNet targets on the BEV head grid (grid x grid cells) from ego-frame boxes
    (class, x, y, length, width, height, yaw, speed, braking)."""
    heat = np.zeros((classes, grid, grid), np.float32)
    reg = {"box_size": np.zeros((2, grid, grid), np.float32), "box_offset": np.zeros((2, grid, grid), np.float32),
           "yaw_class": np.zeros((grid, grid), np.int64), "yaw_res": np.zeros((1, grid, grid), np.float32),
           "velocity": np.zeros((1, grid, grid), np.float32), "brake": np.zeros((grid, grid), np.int64),
           "box_mask": np.zeros((grid, grid), np.float32)}
    cell = HEAD_STRIDE / pixels_per_meter                       # [m] per head cell
    ys, xs = np.mgrid[0:grid, 0:grid]
    for cls, x, y, length, width, _, yaw, speed, braking in boxes:
        ch = BOX_CLASSES.get(int(cls))
        col, row = (half_width - y) / cell, (ahead - x) / cell
        if ch is None or not (0 <= col < grid and 0 <= row < grid):
            continue
        sigma = max(min(length, width) / cell / 3.0, 0.5)
        heat[ch] = np.maximum(heat[ch], np.exp(-((xs - col) ** 2 + (ys - row) ** 2) / (2 * sigma ** 2)))
        c, r = int(col), int(row)
        heat[ch, r, c] = 1.0
        reg["box_size"][:, r, c] = (length, width)
        reg["box_offset"][:, r, c] = (col - c, row - r)
        angle = (yaw + np.pi) % (2 * np.pi)
        k = int(angle / (2 * np.pi / yaw_bins)) % yaw_bins
        reg["yaw_class"][r, c] = k
        reg["yaw_res"][0, r, c] = angle - (k + 0.5) * 2 * np.pi / yaw_bins
        reg["velocity"][0, r, c] = speed
        reg["brake"][r, c] = int(braking > 0.5)
        reg["box_mask"][r, c] = 1.0
    return {"heatmap": heat, **reg}


class DrivingDataset(Dataset):
    """Frames of one split of a collected folder, as the training tensors of DrivingNetwork's heads."""

    def __init__(self, root: str | Path, split: str = "train", val_fraction: float = 0.15, bev_channels: int = 2,
                 augment: Augment | None = Augment(), seed: int = 0, path: PathLabels | None = None,
                 held_out: frozenset[str] | None = None, view_shift: float = 0.0, target_points: int = 1) -> None:
        """`held_out`: the validation routes, given instead of this folder's own split (`--extra-data`:
        another folder's frames join training on every route but --data's validation routes; a folder of
        training routes alone would otherwise have one route flipped to validation). `view_shift`: the
        probability of reading a training frame's shifted view. `target_points` 2: the network's target
        input is the target point and the plan point before it (4,)."""
        if split not in ("train", "val", "all"):
            raise ValueError(f"split {split!r}: expected train, val or all")
        self.root = Path(root)
        index_file = self.root / "index.parquet"
        if not index_file.exists():
            raise FileNotFoundError(f"{index_file}: no dataset index; collect one with `drivebench collect --out {root}`")
        index = pd.read_parquet(index_file)
        routes = sorted(index.route.unique())
        sides = route_split(routes, val_fraction) if held_out is None else \
            {r: "val" if str(r) in held_out else "train" for r in routes}
        self.index = index[index.route.map(sides) == split].reset_index(drop=True) if split != "all" else index
        self.split, self.bev_channels, self.seed = split, bev_channels, seed
        self.augment = augment if split == "train" else None
        meta = pd.read_json(self.root / "collect.json", typ="series")
        self.image_size, self.bev_size = tuple(meta["image_size"]), int(meta["bev_size"])
        self.pixels_per_meter = self.bev_size / 32.0
        self.every = steps_between_frames(float(meta.get("hz", 2.0)))
        if path is not None and meta.get("driver"):
            raise ValueError(f"{self.root}: collected with a learned driver (--driver {meta['driver']}); its driven "
                             "trajectory is the driver's, so it gives no path labels (train --plan path on "
                             "the expert's own data)")
        self.path = path
        if not 0.0 <= view_shift <= 1.0:
            raise ValueError(f"--view-shift {view_shift}: expected a probability in [0, 1]")
        if view_shift > 0 and not meta.get("views"):
            raise ValueError(f"{self.root}: no shifted views in this collection (collect.json has no 'views'); "
                             "collect it with `drivebench collect --view-shift`, or train with --view-shift 0")
        if view_shift > 0 and path is not None:
            raise ValueError(f"{self.root}: --view-shift with --plan path: the path labels are the driven poses' "
                             "own, not re-expressed in the shifted views; use --plan waypoints")
        self.view_shift = view_shift    # the trainer gives it to its training parts only
        self.keys = ARRAYS + VIEW_ARRAYS if self.view_shift > 0 else ARRAYS
        if target_points not in (1, 2):
            raise ValueError(f"target_points {target_points}: expected 1 or 2")
        self.target_points = target_points
        self.route_plans = RoutePlans(self.root / "collect.json", str(meta["suite"]), recorded_target_plan(meta))
        self.routes: dict[str, dict[str, np.ndarray]] = {}
        self.paths: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        self.epoch = 0

    def set_epoch(self, epoch: int) -> None:
        """Augmentations are drawn from (seed, epoch, item): reproducible, different every epoch."""
        self.epoch = epoch

    def __len__(self) -> int:
        return len(self.index)

    def waypoint_labels(self) -> np.ndarray:
        """The expert's waypoints (N, 4, 2) of every frame, unaugmented, without loading the rest."""
        return self.per_frame("waypoints")

    def per_frame(self, key: str, indices: np.ndarray | None = None) -> np.ndarray:
        """One cached array's row of every frame, or of the frames `indices` (e.g. a view's waypoints or
        its shift, view_shift > 0), as float32."""
        rows = self.index if indices is None else self.index.iloc[np.asarray(indices, int)]
        return np.stack([np.asarray(self._arrays(r.file)[key][int(r.frame)], np.float32) for r in rows.itertuples()])

    def _arrays(self, file: str) -> dict[str, np.ndarray]:
        if file not in self.routes:
            self.routes[file] = cached_route(self.root, file, self.keys)
        return self.routes[file]

    def target_inputs(self, indices: np.ndarray, views: bool = False) -> np.ndarray:
        """(N, 2 x target_points): the network's target input of frames `indices`, unaugmented: the
        driven frames', or (`views`) their shifted views' (a dataset read with view_shift > 0)."""
        if views and PREFIX + "target" not in self.keys:
            raise ValueError(f"{self.root}: target_inputs(views=True) reads the shifted views; build the dataset with "
                             "view_shift > 0 (a folder collected with --view-shift)")
        rows = self.index.iloc[np.asarray(indices, int)]
        out = [np.concatenate([p for p in self._target_pair(r.route, self._arrays(r.file), int(r.frame), views)
                               if p is not None]) for r in rows.itertuples()]
        return np.stack(out) if out else np.zeros((0, 2 * self.target_points), np.float32)

    def _target_pair(self, route: str, a: dict[str, np.ndarray], k: int, view: bool) -> tuple[np.ndarray, np.ndarray | None]:
        """Frame k's target point and (two target points) the plan point before it, in its ego frame or its view's."""
        m = np.asarray(a["measurements"][k])
        target = np.asarray(a[PREFIX + "target"][k] if view else m[TARGET_COLUMNS], np.float32)
        if self.target_points == 1:
            return target, None
        return target, self.route_plans.previous_target(route, m, target, np.asarray(a[SHIFT_KEY][k], float) if view else None)

    def _paths(self, file: str) -> tuple[np.ndarray, np.ndarray]:
        """The route's path labels and masks (computed on first use)."""
        if file not in self.paths:
            a = self._arrays(file)
            poses = np.asarray(a["measurements"][:, 1:4], float)      # x, y, heading
            self.paths[file] = route_paths(poses, np.asarray(a["waypoints"], float), np.asarray(a["step"]), self.every,
                                           self.path.points, self.path.spacing)
        return self.paths[file]

    def __getitem__(self, i: int) -> dict[str, torch.Tensor]:
        row = self.index.iloc[i]
        a, k = self._arrays(row.file), int(row.frame)
        # a shifted view's draw has its own stream, so the other augmentations are those of view_shift 0
        v = PREFIX if self.view_shift > 0 and np.random.default_rng([self.seed, self.epoch, i, 1]).uniform() \
            < self.view_shift else ""
        rgb = np.asarray(a[v + "rgb"][k], np.float32)
        depth, sem = np.asarray(a[v + "depth"][k], np.float32), np.asarray(a[v + "semantics"][k])
        bev = np.asarray(a[v + "lidar_bev"][k][: self.bev_channels], np.float32)
        bev_sem = np.asarray(a[v + "bev_semantics"][k])
        m = np.asarray(a["measurements"][k])
        target, previous = self._target_pair(row.route, a, k, bool(v))
        wps = np.array(a[v + "waypoints"][k], np.float32)
        boxes = np.asarray(a[v + "boxes"][k][: int(a[v + "box_count"][k])], np.float32)
        if self.path is not None:
            paths, masks = self._paths(row.file)
            path, path_mask = paths[k].copy(), masks[k]
        if self.augment is not None:
            rng = np.random.default_rng([self.seed, self.epoch, i])
            aug = self.augment
            rgb = (rgb - rgb.mean()) * (1 + rng.uniform(-aug.contrast, aug.contrast)) + rgb.mean() \
                + 255 * rng.uniform(-aug.brightness, aug.brightness)
            rgb = np.clip(rgb, 0, 255)
            yaw = np.radians(rng.uniform(-aug.max_yaw, aug.max_yaw))
            cols = int(round(np.degrees(yaw) * rgb.shape[0] * 2 / 60.0))  # 2H columns per 60 degree camera
            rgb, depth, sem = shift_image(rgb, cols), shift_image(depth, cols), shift_image(sem, cols)
            bev, bev_sem = rotate_bev(bev, yaw, nearest=False), rotate_bev(bev_sem, yaw, nearest=True)
            wps, target = rotate_points(wps, yaw), rotate_points(target[None], yaw)[0]
            if previous is not None:
                previous = rotate_points(previous[None], yaw)[0]
            if self.path is not None:
                path = rotate_points(path, yaw)
            if len(boxes):
                boxes = boxes.copy()
                boxes[:, 1:3] = rotate_points(boxes[:, 1:3], yaw)
                boxes[:, 6] = (boxes[:, 6] - yaw + np.pi) % (2 * np.pi) - np.pi
        grid = self.bev_size // HEAD_STRIDE
        det = detection_targets(boxes, grid, self.pixels_per_meter, 16.0, 32.0)
        small = cv2.resize(bev_sem, (grid, grid), interpolation=cv2.INTER_NEAREST)
        sample = {**network_inputs(rgb, bev, target, float(m[0]), self.bev_channels, previous),
                  "waypoints": torch.from_numpy(np.ascontiguousarray(wps)),
                  "depth": torch.from_numpy(np.clip(depth / DEPTH_SCALE, 0, 1)[None].astype(np.float32)),
                  "semantics": torch.from_numpy(sem.astype(np.int64)),
                  "bev_semantics": torch.from_numpy(small.astype(np.int64)),
                  "command": torch.tensor(int(m[MEASUREMENTS.index("command")])),
                  "brake_flag": torch.tensor(float(m[MEASUREMENTS.index("brake_flag")]))}
        sample.update({k: torch.from_numpy(v) for k, v in det.items()})
        if self.path is not None:
            speed = torch.from_numpy(target_speeds(wps[None]))
            sample.update({"path": torch.from_numpy(np.ascontiguousarray(path, np.float32)),
                           "path_mask": torch.from_numpy(path_mask.astype(np.float32)),
                           "target_speed": two_hot(speed, torch.tensor(self.path.speed_bins))[0]})
        return sample


class TrainingFrames(ConcatDataset):
    """The training routes of several collected folders as one set (`--extra-data`: DAgger data beside
    the expert's own); the first folder's sizes, which training checks every folder against."""

    def __init__(self, parts: list[DrivingDataset]) -> None:
        super().__init__(parts)
        self.parts = parts
        self.image_size, self.bev_size = parts[0].image_size, parts[0].bev_size

    def set_epoch(self, epoch: int) -> None:
        for part in self.parts:
            part.set_epoch(epoch)

    def waypoint_labels(self) -> np.ndarray:
        return np.concatenate([part.waypoint_labels() for part in self.parts])

    def per_frame(self, key: str) -> np.ndarray:
        return np.concatenate([part.per_frame(key) for part in self.parts])
