"""`drivebench train`: supervised multi-task training of a driving network on a collected folder
(Section 5.2): Adam 1e-4 with cosine annealing over the epochs, gradient-norm clip 5, fp16 mixed
precision with dynamic loss scaling on CUDA, fp32 (or bf16) on the CPU; validation every epoch,
the best checkpoint kept by the validation driving (waypoint) loss, a checkpoint every epoch so that
a killed run resumes (`--resume`), per-epoch and per-step loss logs (CSV) in the output folder.
"""
from __future__ import annotations

import csv
import json
import math
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
import torch.distributed as dist
from torch import nn
from torch.nn.parallel import DistributedDataParallel
from torch.utils.data import DataLoader, DistributedSampler, Subset

from agents.models.attention import redraw_favor_features
from agents.models.builders import build_model
from agents.training.checkpoints import (config_dict, load_state, load_weights, save_state, save_weights)
from agents.training.dataset import DrivingDataset, TrainingFrames, path_labels_for
from agents.training.frames import MEASUREMENTS, frame_kind, move_off_frames
from agents.training.losses import LossWeights, plan_weights, task_losses, weighted_total
from drivebench.code_version import code_commit
from drivebench.environment import environment
from drivebench.env import recorded_target_plan, recorded_target_rule
from drivebench.runner.jobs import file_digest

EPOCH_LOG, STEP_LOG, LAST, BEST = "epochs.csv", "steps.csv", "last.json", "best.safetensors"
STEP_LOG_EVERY = 10


class TrainError(ValueError):
    """A problem with the training settings or folder, for the user to fix."""


@dataclass(frozen=True)
class TrainConfig:
    model: str = "transfuser"
    preset: str = "compact"
    data: str = "data/training"
    extra_data: tuple[str, ...] = ()  # folders whose training routes join --data's (DAgger data); validation stays --data's
    out: str = "checkpoints/transfuser"
    epochs: int = 30
    batch_size: int = 16
    lr: float = 1e-4
    grad_clip: float = 5.0
    workers: int = 0                  # DataLoader processes
    seed: int = 0
    val_fraction: float = 0.15
    device: str = "auto"              # auto | cpu | cuda
    precision: str = "auto"           # auto (fp16 AMP on CUDA, fp32 on CPU) | fp32 | bf16
    weights: LossWeights = field(default_factory=LossWeights)
    samples_per_epoch: int | None = None     # an epoch is this many training frames drawn anew each epoch
    val_samples: int | None = None           # validate on this many frames, evenly spaced (the same every epoch)
    max_steps_per_epoch: int | None = None   # smoke runs and tests
    turn_share: float | None = None   # share of each epoch's frames drawn from turning ones (None: as they come)
    move_off_share: float | None = None  # share drawn from move-offs (frames.move_off_frames; None: as they come)
    view_shift: float = 0.0           # probability of a training frame's shifted view (--data collected with views)
    plan: str = "waypoints"           # waypoints: TransFuser's; path: the path-and-speed arm (models/path_plan.py)
    bev_channels: int | None = None   # None: the preset's; 3 adds TransFuser's target-point disc to the LiDAR BEV
    target_points: int | None = None  # None: the preset's (1); 2 adds the plan point before the target point
    resume: bool = False
    freeze_norm: bool = False         # BatchNorm on running statistics while training (see distributed())
    memory_format: str = "nchw"       # nchw | channels_last: the layout of the weights and image tensors (in_layout())


def distributed() -> tuple[int, int]:
    """(rank, world size) of this process: under `torchrun` (WORLD_SIZE > 1) the trainer runs
    DistributedDataParallel (nccl on CUDA, gloo on the CPU) with a DistributedSampler; the global
    batch (`batch_size`) is split evenly across processes and rank 0 validates, logs and saves.
    BatchNorm statistics are per process (SyncBatchNorm is CUDA-only, used there); on the CPU,
    `freeze_norm` makes the step exactly that of one process with the same global batch."""
    return int(os.environ.get("RANK", "0")), int(os.environ.get("WORLD_SIZE", "1"))


def pick_device(name: str) -> torch.device:
    if name == "auto" and torch.cuda.is_available() and distributed()[1] > 1:
        return torch.device("cuda", int(os.environ.get("LOCAL_RANK", "0")))
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if name == "cuda" and not torch.cuda.is_available():
        raise TrainError("--device cuda: no CUDA device here; use --device cpu")
    return torch.device(name)


def as_float(value):
    """A model's outputs in fp32, nested dicts (the named features) included: the losses and the
    distiller's feature projections run outside autocast, where a bf16 or fp16 input meets fp32
    weights."""
    if torch.is_tensor(value):
        return value.float()
    return {k: as_float(v) for k, v in value.items()} if isinstance(value, dict) else value


def autocast_dtype(precision: str, device: torch.device) -> torch.dtype | None:
    if precision == "auto":
        return torch.float16 if device.type == "cuda" else None
    return {"fp32": None, "bf16": torch.bfloat16, "fp16": torch.float16}[precision]


MEMORY_FORMATS = {"nchw": torch.contiguous_format, "channels_last": torch.channels_last}


def in_layout(value, memory_format: str):
    """A module, or a 4-D tensor, in the layout `memory_format` names (other tensors as they are).
    channels_last is oneDNN's preferred layout for convolutions on the CPU: the same arithmetic in
    another order, so the losses agree to float rounding (benchmarks/train_step.py --memory-format-ab)."""
    if memory_format not in MEMORY_FORMATS:
        raise TrainError(f"--memory-format {memory_format!r}: expected one of {', '.join(MEMORY_FORMATS)}")
    if isinstance(value, nn.Module):
        return value.to(memory_format=MEMORY_FORMATS[memory_format])
    return value.contiguous(memory_format=MEMORY_FORMATS[memory_format]) if value.dim() == 4 else value


def to_device(batch: dict, device: torch.device, memory_format: str = "nchw") -> dict:
    """A batch on the device, its image tensors in the trainer's layout: converted once here, not at
    every forward (the distiller runs the teacher and the student on the same batch)."""
    return {k: in_layout(v.to(device, non_blocking=True), memory_format) for k, v in batch.items()}


# what else of a collection its command needs to be given again (a DAgger folder's driver among them)
COLLECTION_KEYS = ("routes", "contact_model", "driver", "driver_sha256", "takeover")


def collection_settings(collect: dict) -> dict:
    """The COLLECTION_KEYS a collect.json sets."""
    return {key: collect[key] for key in COLLECTION_KEYS if collect.get(key) is not None}


def has_views(root: Path) -> bool:
    """Whether a collected folder holds shifted views (`--view-shift` reads them where they exist:
    --data must have them, an --extra-data folder without them, DAgger's, is read as driven)."""
    return bool(json.loads((root / "collect.json").read_text()).get("views"))


def data_meta(root: Path) -> dict:
    """What the checkpoint records of its data: the folder, its index digest, its collection settings."""
    collect = json.loads((root / "collect.json").read_text())
    return {"folder": str(root), "index_digest": file_digest(root / "index.parquet"),
            "suite": collect.get("suite"), "seed": collect.get("seed"), "recovery": collect.get("recovery"),
            "preset": collect.get("preset"), "code": collect.get("code"),
            "target_min_distance": recorded_target_rule(collect), "target_plan": recorded_target_plan(collect),
            "views": collect.get("views"), **collection_settings(collect)}


class Trainer:
    """One training run; `run()` trains the remaining epochs."""

    def __init__(self, cfg: TrainConfig) -> None:
        self.cfg, self.out = cfg, Path(cfg.out)
        self.rank, self.world = distributed()
        if cfg.batch_size % self.world:
            raise TrainError(f"--batch-size {cfg.batch_size} does not split evenly over {self.world} processes")
        self.device = pick_device(cfg.device)
        if self.world > 1 and not dist.is_initialized():
            dist.init_process_group("nccl" if self.device.type == "cuda" else "gloo")
        self.dtype = autocast_dtype(cfg.precision, self.device)
        torch.manual_seed(cfg.seed)
        overrides = {"plan": cfg.plan, **{k: v for k, v in (("bev_channels", cfg.bev_channels),
                                                            ("target_points", cfg.target_points)) if v is not None}}
        self.model = in_layout(build_model(cfg.model, cfg.preset, **overrides).to(self.device), cfg.memory_format)
        self.model_cfg = self.model.cfg
        self.weights = plan_weights(cfg.weights, self.model_cfg.plan)
        root, path = Path(cfg.data), path_labels_for(self.model_cfg)
        inputs = {"bev_channels": self.model_cfg.bev_channels, "target_points": self.model_cfg.target_points, "path": path}
        self.val_set = DrivingDataset(root, "val", cfg.val_fraction, augment=None, **inputs)
        held_out = frozenset(str(route) for route in self.val_set.index.route.unique())   # --data's validation
        parts = [DrivingDataset(root, "train", cfg.val_fraction, seed=cfg.seed, view_shift=cfg.view_shift, **inputs),
                 *(DrivingDataset(folder, "train", cfg.val_fraction, seed=cfg.seed, held_out=held_out,
                                  view_shift=cfg.view_shift if has_views(folder) else 0.0, **inputs)
                   for folder in map(Path, cfg.extra_data))]
        self.train_set = parts[0] if len(parts) == 1 else TrainingFrames(parts)
        if not len(self.train_set) or not len(self.val_set):
            raise TrainError(f"{root}: the route-wise split (validation {cfg.val_fraction:.0%}) leaves "
                             f"{len(self.train_set)} training and {len(self.val_set)} validation frames; "
                             "collect more routes (two at least)")
        for part in parts:
            if tuple(part.image_size) != tuple(self.model_cfg.image_size) or part.bev_size != self.model_cfg.bev_size:
                raise TrainError(f"{part.root}: frames are {part.image_size} / BEV {part.bev_size}, "
                                 f"the {cfg.preset} {cfg.model} reads {self.model_cfg.image_size} / BEV "
                                 f"{self.model_cfg.bev_size}; collect with --preset {cfg.preset}")
        self.favoured, self.favoured_share = favoured_frames(cfg, self.train_set)
        self.setup()
        self.net: nn.Module = self.model
        if self.world > 1:
            if self.device.type == "cuda":
                self.model = nn.SyncBatchNorm.convert_sync_batchnorm(self.model)
            # heads whose loss weight is 0 (velocity, brake) get no gradient: find_unused_parameters
            self.net = DistributedDataParallel(self.model, device_ids=[self.device.index] if self.device.type == "cuda"
                                               else None, find_unused_parameters=True)
        self.optimizer = torch.optim.Adam(list(self.parameters()), lr=cfg.lr)
        self.scheduler = torch.optim.lr_scheduler.CosineAnnealingLR(self.optimizer, T_max=cfg.epochs)
        self.scaler = torch.amp.GradScaler("cuda", enabled=self.dtype == torch.float16)
        self.epoch, self.step, self.best = 0, 0, math.inf
        self.resumed_data: dict | None = None    # the data the checkpoint resumed from was trained on
        self.meta = {"model": cfg.model, "preset": cfg.preset, "model_config": config_dict(self.model_cfg),
                     "train_config": config_dict(cfg), "data": data_meta(root), "code": code_commit(),
                     "environment": environment()}   # the host that wrote the checkpoint (a resumed run: the last)
        if cfg.extra_data:
            self.meta["extra_data"] = [data_meta(Path(folder)) for folder in cfg.extra_data]
        self._prepare()

    def setup(self) -> None:
        """Extra modules before the optimizer is made (the distiller's teacher and projections)."""

    def _sync_extra_gradients(self) -> None:
        """Average (over processes) the gradients of trainable parameters outside the DDP model."""
        if self.world == 1:
            return
        own = {id(p) for p in self.model.parameters()}
        for p in self.parameters():
            if id(p) not in own and p.grad is not None:
                dist.all_reduce(p.grad)
                p.grad /= self.world

    def input_digests(self) -> dict[str, str]:
        """Digests of the files a setting names (the distiller's teacher), saved with each epoch so that a
        resume that names the same file at another path (a committed copy on the next machine) goes on."""
        return {}

    def same_input(self, key: str, state: dict) -> bool:
        """Whether setting `key`, changed since the run was saved, still names the same file by content."""
        digest = self.input_digests().get(key)
        return digest is not None and state.get("inputs", {}).get(key) == digest

    def extra_state(self) -> dict:
        """Trainable state beyond the model's weights, saved with the optimizer (the distiller's projections)."""
        return {}

    def load_extra_state(self, state: dict) -> None:
        pass

    def _prepare(self) -> None:
        last = self.out / LAST
        if last.exists():
            if not self.cfg.resume:
                raise TrainError(f"{self.out} already holds a training run; pass --resume or choose another --out")
            state = json.loads(last.read_text())
            old = with_defaults(state["train_config"], config_dict(type(self.cfg)()))   # a run from before a field existed
            same = {k: v for k, v in config_dict(self.cfg).items() if k not in ("resume", "epochs", "workers")}
            diff = [k for k, v in same.items() if old.get(k) != v and not self.same_input(k, state)]
            if diff:
                raise TrainError(f"{self.out}: --resume with other settings: " +
                                 ", ".join(f"{k} {old.get(k)!r} -> {same[k]!r}" for k in diff))
            self.resumed_data = load_weights(self.out / state["weights"], self.model).get("data", {})
            opt = load_state(self.out / state["optimizer"])
            self.optimizer.load_state_dict(opt["optimizer"])
            self.scheduler.load_state_dict(opt["scheduler"])
            self.scaler.load_state_dict(opt["scaler"])
            self.load_extra_state(opt.get("extra", {}))
            self.epoch, self.step, self.best = state["epoch"], state["step"], state["best"]
        self.out.mkdir(parents=True, exist_ok=True)

    def _loader(self, dataset, shuffle: bool) -> DataLoader:
        """Training: one permutation per (seed, epoch), split over the processes, so that N processes
        see the same global batches as one; validation: in order, on rank 0."""
        if shuffle:
            dataset = epoch_draw(dataset, self.cfg.samples_per_epoch, self.cfg.seed, self.epoch,
                                 self.favoured, self.favoured_share)
            sampler = DistributedSampler(dataset, self.world, self.rank, shuffle=True, seed=self.cfg.seed,
                                         drop_last=len(dataset) > self.cfg.batch_size)
            sampler.set_epoch(self.epoch)
            return DataLoader(dataset, batch_size=self.cfg.batch_size // self.world, sampler=sampler,
                              num_workers=self.cfg.workers, drop_last=len(dataset) > self.cfg.batch_size)
        return DataLoader(evenly_spaced(dataset, self.cfg.val_samples), batch_size=self.cfg.batch_size,
                          shuffle=False, num_workers=self.cfg.workers)

    def _run(self, model, batch: dict) -> dict:
        with torch.autocast(self.device.type, dtype=self.dtype or torch.float32, enabled=self.dtype is not None):
            out = model(batch["rgb"], batch["bev"], batch["target_point"], batch["speed"], heads="all")
        return as_float(out)

    def objective(self, batch: dict, net: nn.Module | None = None) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        """(total loss to minimise, every logged term); the distiller adds its terms here. `net`: the
        DDP-wrapped model when training, the plain one when validating."""
        losses = task_losses(self._run(net or self.model, batch), batch)
        return weighted_total(losses, self.weights), losses

    def parameters(self):
        return self.model.parameters()

    def optimizer_step(self, batch: dict) -> tuple[torch.Tensor, dict[str, torch.Tensor], float]:
        """One update on a batch already on the device: the objective, its (scaled) backward, the
        gradient clip and Adam. Returns (total, every term, the gradient norm before clipping)."""
        total, losses = self.objective(batch, self.net)
        self.optimizer.zero_grad(set_to_none=True)
        self.scaler.scale(total).backward()
        self._sync_extra_gradients()
        self.scaler.unscale_(self.optimizer)
        grad_norm = float(torch.nn.utils.clip_grad_norm_(list(self.parameters()), self.cfg.grad_clip))
        self.scaler.step(self.optimizer)
        self.scaler.update()
        return total, losses, grad_norm

    def train_epoch(self, progress) -> dict[str, float]:
        self.model.train()
        if self.cfg.freeze_norm:
            for m in self.model.modules():
                if isinstance(m, nn.modules.batchnorm._BatchNorm):
                    m.eval()
        self.train_set.set_epoch(self.epoch)
        sums, count = {}, 0
        redraw = self.model_cfg.fusion.favor_redraw if self.model_cfg.fusion else 0
        for i, batch in enumerate(self._loader(self.train_set, shuffle=True)):
            if self.cfg.max_steps_per_epoch is not None and i >= self.cfg.max_steps_per_epoch:
                break
            total, losses, grad_norm = self.optimizer_step(to_device(batch, self.device, self.cfg.memory_format))
            self.step += 1
            if redraw and self.step % redraw == 0:
                redraw_favor_features(self.model)
            for k, v in {**losses, "total": total, "grad_norm": torch.tensor(grad_norm)}.items():
                sums[k] = sums.get(k, 0.0) + float(v.detach())
            count += 1
            if self.step % STEP_LOG_EVERY == 0:
                self._log(STEP_LOG, {"epoch": self.epoch, "step": self.step, "lr": self.optimizer.param_groups[0]["lr"],
                                     "grad_norm": grad_norm, "total": float(total.detach()),
                                     **{k: float(v.detach()) for k, v in losses.items()}})
            progress(f"epoch {self.epoch + 1}/{self.cfg.epochs} step {i + 1}: loss {float(total.detach()):.3f} "
                     f"(wp {float(losses['waypoints'].detach()):.3f})")
        return {k: v / max(count, 1) for k, v in sums.items()}

    @torch.no_grad()
    def validate(self) -> dict[str, float]:
        self.model.eval()
        sums, count = {}, 0
        for i, batch in enumerate(self._loader(self.val_set, shuffle=False)):
            if self.cfg.max_steps_per_epoch is not None and i >= self.cfg.max_steps_per_epoch:
                break
            total, losses = self.objective(to_device(batch, self.device, self.cfg.memory_format))
            for k, v in {**losses, "total": total}.items():
                sums[k] = sums.get(k, 0.0) + float(v)
            count += 1
        return {k: v / max(count, 1) for k, v in sums.items()}

    def _log(self, name: str, row: dict) -> None:
        if self.rank:
            return
        append_csv_row(self.out / name, row)

    def _checkpoint(self, val: dict[str, float]) -> None:
        if self.rank:
            return
        name = f"epoch_{self.epoch:03d}.safetensors"
        meta = {**self.meta, "epoch": self.epoch, "step": self.step, "val": val}
        save_weights(self.out / name, self.model, meta)
        save_state(self.out / f"epoch_{self.epoch:03d}.state.pt",
                   {"optimizer": self.optimizer.state_dict(), "scheduler": self.scheduler.state_dict(),
                    "scaler": self.scaler.state_dict(), "extra": self.extra_state()})
        if val["waypoints"] < self.best:
            self.best = val["waypoints"]
            save_weights(self.out / BEST, self.model, meta)
        last = {"epoch": self.epoch, "step": self.step, "best": self.best, "weights": name,
                "optimizer": f"epoch_{self.epoch:03d}.state.pt", "train_config": self.meta["train_config"],
                "inputs": self.input_digests()}
        tmp = self.out / (LAST + ".tmp")
        tmp.write_text(json.dumps(last, indent=1))
        tmp.replace(self.out / LAST)
        for old in self.out.glob("epoch_*.state.pt"):      # keep only the newest optimizer state
            if old.name != last["optimizer"]:
                old.unlink()

    def run(self, progress=lambda text: None) -> dict:
        if self.rank:
            progress = lambda text: None  # noqa: E731 - rank 0 reports
        progress(f"{self.cfg.model} {self.cfg.preset}: {epoch_size(len(self.train_set), self.cfg.samples_per_epoch)}"
                 f" of {len(self.train_set)} training frames per epoch, validation on "
                 f"{epoch_size(len(self.val_set), self.cfg.val_samples)} of {len(self.val_set)}")
        old = (self.resumed_data or {}).get("index_digest")
        if old and old != self.meta["data"]["index_digest"]:
            progress(f"resuming at epoch {self.epoch} on {self.cfg.data} with index digest "
                     f"{self.meta['data']['index_digest']}; the epochs before were trained on {old} (a re-collection "
                     "that differs: epochs.csv records each epoch's data_digest)")
        while self.epoch < self.cfg.epochs:
            t0 = time.perf_counter()
            train = self.train_epoch(progress)
            val = self.validate() if self.rank == 0 else {"waypoints": math.inf, "total": math.inf}
            if self.world > 1:
                dist.barrier()
            self.scheduler.step()
            self.epoch += 1
            self._log(EPOCH_LOG, {"epoch": self.epoch, "lr": self.optimizer.param_groups[0]["lr"],
                                  "seconds": round(time.perf_counter() - t0, 1),
                                  "data_digest": self.meta["data"]["index_digest"], "train_frames": len(self.train_set),
                                  **{f"train_{k}": v for k, v in train.items()},
                                  **{f"val_{k}": v for k, v in val.items()}})
            self._checkpoint(val)
            progress(f"epoch {self.epoch}/{self.cfg.epochs}: train {train['total']:.3f}, val {val['total']:.3f} "
                     f"(val wp {val['waypoints']:.3f}, best {self.best:.3f})")
        return {"epochs": self.epoch, "best_val_waypoints": self.best, "out": str(self.out)}


def with_defaults(saved: dict, defaults: dict) -> dict:
    """A saved config with the fields it predates filled in at their defaults (nested dicts too), so
    that a run resumes under code that added a setting whose default is what the run did."""
    out = dict(defaults)
    for key, value in saved.items():
        out[key] = with_defaults(value, defaults[key]) if isinstance(value, dict) and isinstance(defaults.get(key), dict) \
            else value
    return out


def epoch_size(frames: int, samples: int | None) -> int:
    return frames if samples is None else min(frames, samples)


def turning_frames(dataset: DrivingDataset) -> np.ndarray:
    """Per frame of the set, whether the expert turned over its label's 2 s (`frames.frame_kind`)."""
    return np.isin(frame_kind(dataset.waypoint_labels()[:, -1]), ("left", "right"))


def favoured_frames(cfg: TrainConfig, dataset: DrivingDataset) -> tuple[np.ndarray | None, float | None]:
    """(per frame of the set, whether an epoch draws it from the favoured share; that share) for
    `--turn-share` or `--move-off-share` (one at most), (None, None) for frames as they come."""
    shares = {flag: share for flag, share in (("--turn-share", cfg.turn_share), ("--move-off-share", cfg.move_off_share))
              if share is not None}
    if len(shares) > 1:
        raise TrainError("--turn-share and --move-off-share: give one of them (each sets the share of an epoch "
                         "drawn from its frames)")
    for flag, share in shares.items():
        if not 0.0 < share < 1.0:
            raise TrainError(f"{flag} {share}: expected a share between 0 and 1 (exclusive)")
    if cfg.turn_share is not None:
        return turning_frames(dataset), cfg.turn_share
    if cfg.move_off_share is not None:
        speed = dataset.per_frame("measurements")[:, MEASUREMENTS.index("speed")]
        return move_off_frames(dataset.waypoint_labels(), speed), cfg.move_off_share
    return None, None


def epoch_draw(dataset, samples: int | None, seed: int, epoch: int, favoured: np.ndarray | None = None,
               share: float | None = None):
    """The frames of one epoch when the data is larger than an epoch's budget: `samples` distinct
    frames drawn from the whole set, a new draw for every (seed, epoch), so that over the epochs
    training sees all of it; the whole set when `samples` is None or not smaller.

    With `share`, that share of the epoch's frames is drawn from the `favoured` ones (per frame) and
    the rest from the others: turns (`--turn-share`) are about a tenth of the frames as driven, and the
    networks trained on them as they come make 0.5-0.7 of the expert's lateral offset in them
    (`drivebench open-loop`); move-offs (`--move-off-share`) about 1 %, and the networks brake on 0.20-0.31
    of them (`benchmarks/red_lamps.py`). Validation stays as driven."""
    generator = torch.Generator().manual_seed(seed * 100_003 + epoch)
    if share is not None:
        size = epoch_size(len(dataset), samples)
        chosen, others = np.flatnonzero(favoured), np.flatnonzero(~favoured)
        want = min(int(round(size * share)), len(chosen))
        pick = np.r_[chosen[torch.randperm(len(chosen), generator=generator)[:want].numpy()],
                     others[torch.randperm(len(others), generator=generator)[:size - want].numpy()]]
        return Subset(dataset, sorted(pick.tolist()))
    if samples is None or samples >= len(dataset):
        return dataset
    return Subset(dataset, torch.randperm(len(dataset), generator=generator)[:samples].tolist())


def append_csv_row(path: Path, row: dict) -> None:
    """Append a row to a CSV log whose header stays the union of every row's columns: a row with new
    ones (distillation terms that start in a later epoch) rewrites the file, atomically, with them
    added at the end and empty in the rows before."""
    header = []
    if path.exists():
        with path.open(newline="") as f:
            header = next(csv.reader(f), [])
    if header and all(k in header for k in row):
        with path.open("a", newline="") as f:
            csv.DictWriter(f, fieldnames=header).writerow(row)
        return
    columns = header + [k for k in row if k not in header]
    old = []
    if header:
        with path.open(newline="") as f:
            old = list(csv.DictReader(f))
    tmp = path.with_name(path.name + ".tmp")
    with tmp.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        w.writeheader()
        w.writerows(old + [row])
    tmp.replace(path)


def evenly_spaced(dataset, samples: int | None):
    """A fixed validation subset (`samples` frames spread evenly over the set, so every route
    counts), the same every epoch so that the curves compare; the whole set when None."""
    if samples is None or samples >= len(dataset):
        return dataset
    return Subset(dataset, np.linspace(0, len(dataset) - 1, samples).round().astype(int).tolist())


def train(cfg: TrainConfig, progress=lambda text: None) -> dict:
    np.random.seed(cfg.seed)
    return Trainer(cfg).run(progress)

