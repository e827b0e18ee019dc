"""`drivebench distill`: curriculum knowledge distillation of a student from a frozen teacher
(Section 4, Eq. 1-3), with the paper's three regimes and the component-wise ablation arms of its
Section 8, every hyperparameter in `DistillConfig`.

On every batch the frozen teacher (eval mode, no gradients) runs on the same inputs:
- Eq. 1, feature KD: sum over the selected scales of the mean squared difference between
  phi_s(student feature) and the teacher's feature, phi_s a trainable 1x1 conv (bilinear
  interpolation to the teacher's grid where the sizes differ);
- task KD: Smooth L1 to the teacher's waypoints and depth; KL(teacher || student) of the image
  segmentation and of the BEV semantics (BEV occupancy) at temperature `temperature`; between two
  path-and-speed networks (`--plan path`, an arm) the waypoint term is Smooth L1 to the teacher's path
  plus KL of its target-speed classes, on the waypoints' schedule;
- Eq. 2: total = supervised (on from epoch 0, weights as in training) + sum_t gamma_t(e) KD_t +
  gamma_feat(e) L_feat;
- Eq. 3: gamma_t(e) = gamma_bar_t * min(1, max(0, (e - e0_t) / T_r)) with e0 = 0 / 10 / 20 / 20
  (waypoints / depth / segmentation / BEV) and T_r = 10 for 30 epochs, scaled in proportion to the
  epoch budget; gamma_feat follows the waypoints' schedule (e0 = 0).
Regimes: `none` (supervised only), `full` (every KD term at full weight from the first epoch),
`curriculum`; ablation arms: `step` (ordering without ramp: full weight from e0_t), `ramp` (ramp
without ordering: every task ramps from epoch 0), `task` (curriculum task KD, no feature KD),
`feature` (feature KD on its schedule, no task KD).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import torch
import torch.nn.functional as F
from torch import nn

from agents.models.builders import build_from_checkpoint
from agents.models.config import network_reads
from agents.training.checkpoints import load_weights, read_meta
from agents.training.losses import task_losses, weighted_total
from agents.training.train import Trainer, TrainConfig, TrainError, in_layout
from drivebench.runner.jobs import file_digest

REGIMES = ("none", "full", "curriculum", "step", "ramp", "task", "feature")
KD_TASKS = ("waypoints", "depth", "semantics", "bev")
PAPER_EPOCHS = 30


@dataclass(frozen=True)
class KDConfig:
    gamma: dict = field(default_factory=lambda: {"waypoints": 1.0, "depth": 1.0, "semantics": 1.0, "bev": 1.0})
    gamma_feat: float = 1.0
    start: dict = field(default_factory=lambda: {"waypoints": 0, "depth": 10, "semantics": 20, "bev": 20})
    ramp: float = 10.0                 # T_r [epochs] at the paper's 30-epoch budget
    temperature: float = 1.0
    feature_scales: tuple[str, ...] = ("image_s2", "image_s3", "image_s4", "lidar_s2", "lidar_s3", "lidar_s4",
                                       "fused")


@dataclass(frozen=True)
class DistillConfig(TrainConfig):
    model: str = "lightfuser"
    teacher: str = ""                  # the teacher's checkpoint (drivebench train)
    regime: str = "curriculum"
    kd: KDConfig = field(default_factory=KDConfig)


def kd_weights(regime: str, epoch: int, epochs: int, kd: KDConfig) -> dict[str, float]:
    """gamma_t(e) for every KD task and "feature" at (0-based) epoch e of an `epochs` budget."""
    if regime not in REGIMES:
        raise TrainError(f"--regime {regime!r}: choose one of {', '.join(REGIMES)}")
    scale = epochs / PAPER_EPOCHS
    ramp = max(kd.ramp * scale, 1e-9)

    def curve(start: float, gamma: float, step: bool = False) -> float:
        if step:
            return gamma if epoch >= start * scale else 0.0
        return gamma * min(1.0, max(0.0, (epoch - start * scale) / ramp))

    tasks = {t: 0.0 for t in KD_TASKS}
    feature = 0.0
    if regime == "full":
        tasks, feature = dict(kd.gamma), kd.gamma_feat
    elif regime in ("curriculum", "task"):
        tasks = {t: curve(kd.start[t], kd.gamma[t]) for t in KD_TASKS}
    elif regime == "step":
        tasks = {t: curve(kd.start[t], kd.gamma[t], step=True) for t in KD_TASKS}
    elif regime == "ramp":
        tasks = {t: curve(0, kd.gamma[t]) for t in KD_TASKS}
    if regime in ("curriculum", "feature"):
        feature = curve(kd.start["waypoints"], kd.gamma_feat)
    elif regime in ("step",):
        feature = curve(kd.start["waypoints"], kd.gamma_feat, step=True)
    elif regime == "ramp":
        feature = curve(0, kd.gamma_feat)
    return {**tasks, "feature": feature}


def kl(student_logits: torch.Tensor, teacher_logits: torch.Tensor, temperature: float) -> torch.Tensor:
    """KL(teacher || student) per pixel, averaged, times T^2 (Hinton's scaling)."""
    t = temperature
    return F.kl_div(F.log_softmax(student_logits / t, 1), F.softmax(teacher_logits / t, 1),
                    reduction="none").sum(1).mean() * t * t


class Distiller(Trainer):
    """Trainer whose objective adds task and feature distillation from a frozen teacher."""

    cfg: DistillConfig

    def setup(self) -> None:
        cfg = self.cfg
        if not cfg.teacher:
            raise TrainError("distill needs --teacher CHECKPOINT (a `drivebench train` checkpoint)")
        meta = read_meta(cfg.teacher)
        teacher_plan = meta.get("model_config", {}).get("plan", "waypoints")
        if teacher_plan != cfg.plan:
            raise TrainError(f"{cfg.teacher}: the teacher plans {teacher_plan!r}, the student would plan {cfg.plan!r}; "
                             f"distil within one plan (--plan {teacher_plan})")
        if meta.get("preset") != cfg.preset:
            raise TrainError(f"{cfg.teacher}: the teacher was trained in preset {meta.get('preset')!r}, "
                             f"the student is {cfg.preset!r}; distil within one preset")
        for name, theirs in network_reads(meta.get("model_config", {})).items():   # one batch feeds both networks
            if theirs != getattr(self.model_cfg, name):
                raise TrainError(f"{cfg.teacher}: the teacher reads {name} {theirs}, the student would read "
                                 f"{getattr(self.model_cfg, name)}; distil with --{name.replace('_', '-')} {theirs}")
        self.teacher = in_layout(build_from_checkpoint(meta, cfg.teacher).to(self.device), cfg.memory_format)
        load_weights(cfg.teacher, self.teacher)
        self.teacher.eval()
        for p in self.teacher.parameters():
            p.requires_grad_(False)
        self.teacher_meta = {"checkpoint": cfg.teacher, "model": meta["model"], "epoch": meta.get("epoch"),
                             "sha256": file_digest(Path(cfg.teacher))}
        with torch.no_grad():  # one probe to size the 1x1 projections
            probe = self._probe()
            s_feat = self._run(self.model, probe)["features"]
            t_feat = self._run(self.teacher, probe)["features"]
        self.projections = nn.ModuleDict({
            k: (nn.Linear(s_feat[k].shape[1], t_feat[k].shape[1]) if s_feat[k].dim() == 2 else
                nn.Conv2d(s_feat[k].shape[1], t_feat[k].shape[1], 1))
            for k in cfg.kd.feature_scales}).to(self.device)
        self.projections = in_layout(self.projections, cfg.memory_format)

    def input_digests(self) -> dict[str, str]:
        return {"teacher": self.teacher_meta["sha256"]}

    def _probe(self) -> dict:
        h, w = self.model_cfg.image_size
        b = self.model_cfg.bev_size
        return {"rgb": torch.zeros(1, 3, h, w, device=self.device),
                "bev": torch.zeros(1, self.model_cfg.bev_channels, b, b, device=self.device),
                "target_point": torch.zeros(1, 2 * self.model_cfg.target_points, device=self.device),
                "speed": torch.zeros(1, 1, device=self.device)}

    def parameters(self):
        return [*self.model.parameters(), *self.projections.parameters()]

    def extra_state(self) -> dict:
        return {"projections": self.projections.state_dict()}

    def load_extra_state(self, state: dict) -> None:
        if "projections" in state:
            self.projections.load_state_dict(state["projections"])

    def feature_loss(self, student: dict, teacher: dict) -> torch.Tensor:
        """Eq. 1 over the configured scales."""
        total = torch.zeros((), device=self.device)
        for k, proj in self.projections.items():
            s, t = proj(student[k]), teacher[k].float()
            if s.dim() == 4 and s.shape[2:] != t.shape[2:]:
                s = F.interpolate(s, size=t.shape[2:], mode="bilinear", align_corners=False)
            total = total + F.mse_loss(s, t)
        return total

    def objective(self, batch: dict, net: nn.Module | None = None) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        out = self._run(net or self.model, batch)
        sup = task_losses(out, batch)
        total = weighted_total(sup, self.weights)
        gammas = kd_weights(self.cfg.regime, self.epoch, self.cfg.epochs, self.cfg.kd)
        logs = {f"sup_{k}": v for k, v in sup.items()}
        logs["waypoints"] = sup["waypoints"]       # the driving loss the best checkpoint is chosen by
        if any(gammas.values()):
            with torch.no_grad():
                teacher = self._run(self.teacher, batch)
            temp = self.cfg.kd.temperature
            driving = (F.smooth_l1_loss(out["path"], teacher["path"]) + kl(out["target_speed"], teacher["target_speed"], temp)
                       if "path" in out else F.smooth_l1_loss(out["waypoints"], teacher["waypoints"]))
            kd = {"waypoints": driving,
                  "depth": F.smooth_l1_loss(out["depth"], teacher["depth"]),
                  "semantics": kl(out["semantics"], teacher["semantics"], temp),
                  "bev": kl(out["bev_semantics"], teacher["bev_semantics"], temp)}
            feat = self.feature_loss(out["features"], teacher["features"]) if gammas["feature"] else None
            for t in KD_TASKS:
                if gammas[t]:
                    total = total + gammas[t] * kd[t]
                logs[f"kd_{t}"] = kd[t]
            if feat is not None:
                total = total + gammas["feature"] * feat
                logs["kd_feature"] = feat
        for k, g in gammas.items():
            logs[f"gamma_{k}"] = torch.tensor(g)
        return total, logs


def distill(cfg: DistillConfig, progress=lambda text: None) -> dict:
    kd_weights(cfg.regime, 0, cfg.epochs, cfg.kd)          # validate the regime first
    trainer = Distiller(cfg)
    trainer.meta["teacher"] = trainer.teacher_meta
    trainer.meta["regime"] = cfg.regime
    return trainer.run(progress)
