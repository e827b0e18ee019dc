"""Supervised multi-task losses of Section 5.2, per task so that each can be logged and weighted:
Smooth L1 for waypoints and depth, weighted cross-entropy for image semantics (pedestrian 2.5,
vehicle 2.0, background 0.5), cross-entropy for BEV semantics, and the CenterNet composite for BEV
detection (focal heatmap loss; L1 box size, offset, yaw residual, velocity; cross-entropy yaw bin
and brake, at object centres). Weights: TransFuser's (models.md), in `LossWeights`.

A network with the path-and-speed plan (`plan: path`, agents/models/path_plan.py) learns its path
(Smooth L1 over the known points) and its target speed (cross-entropy on two-hot targets) instead of
the waypoints: their loss, on the waypoints it derives, is still logged (and picks the best
checkpoint) but weighs nothing (`plan_weights`).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, replace

import torch
import torch.nn.functional as F

from drivebench.sensors.scene import PEDESTRIAN, UNLABELED, VEHICLE

SEMANTIC_WEIGHTS = {PEDESTRIAN: 2.5, VEHICLE: 2.0, UNLABELED: 0.5}   # others 1.0
TASKS = ("waypoints", "depth", "semantics", "bev_semantics", "heatmap", "box_size", "box_offset", "yaw_class",
         "yaw_res", "velocity", "brake", "path", "target_speed")


@dataclass(frozen=True)
class LossWeights:
    waypoints: float = 1.0
    depth: float = 1.0
    semantics: float = 1.0
    bev_semantics: float = 1.0
    heatmap: float = 0.2
    box_size: float = 0.2
    box_offset: float = 0.2
    yaw_class: float = 0.2
    yaw_res: float = 0.2
    velocity: float = 0.0
    brake: float = 0.0
    path: float = 1.0             # plan path only
    target_speed: float = 1.0     # plan path only


def plan_weights(weights: LossWeights, plan: str) -> LossWeights:
    """The weights a network with `plan` trains on: a path plan's waypoints are derived, not learned."""
    return replace(weights, waypoints=0.0) if plan == "path" else weights


def semantic_class_weights(classes: int, device: torch.device) -> torch.Tensor:
    w = torch.ones(classes, device=device)
    for k, v in SEMANTIC_WEIGHTS.items():
        w[k] = v
    return w


def focal_heatmap_loss(pred: torch.Tensor, target: torch.Tensor, alpha: float = 2.0, beta: float = 4.0) -> torch.Tensor:
    """CenterNet's penalty-reduced focal loss, normalised by the number of object centres."""
    pred = pred.clamp(1e-4, 1 - 1e-4)
    pos = target.eq(1).float()
    pos_loss = -torch.log(pred) * (1 - pred) ** alpha * pos
    neg_loss = -torch.log(1 - pred) * pred ** alpha * (1 - target) ** beta * (1 - pos)
    return (pos_loss.sum() + neg_loss.sum()) / pos.sum().clamp(min=1.0)


def masked_smooth_l1(pred: torch.Tensor, target: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Smooth L1 over the points (B, P, 2) whose mask (B, P) is set, per coordinate."""
    m = mask.to(pred.dtype).unsqueeze(-1)
    return (F.smooth_l1_loss(pred, target, reduction="none") * m).sum() / (2 * m.sum()).clamp(min=1.0)


def _masked_l1(pred: torch.Tensor, target: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    m = mask.unsqueeze(1)
    return (F.l1_loss(pred, target, reduction="none") * m).sum() / (m.sum() * pred.shape[1]).clamp(min=1.0)


def _masked_ce(logits: torch.Tensor, target: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    return (F.cross_entropy(logits, target, reduction="none") * mask).sum() / mask.sum().clamp(min=1.0)


def task_losses(out: dict[str, torch.Tensor], batch: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """Every supervised task's loss (unweighted) for a batch; tasks whose head did not run are absent."""
    losses = {"waypoints": F.smooth_l1_loss(out["waypoints"], batch["waypoints"])}
    if "path" in out:
        losses["path"] = masked_smooth_l1(out["path"], batch["path"], batch["path_mask"])
        soft = batch["target_speed"]          # two-hot over the network's speed bins (the dataset's PathLabels)
        losses["target_speed"] = -(soft * F.log_softmax(out["target_speed"], dim=-1)).sum(-1).mean()
    if "depth" in out:
        losses["depth"] = F.smooth_l1_loss(out["depth"], batch["depth"])
    if "semantics" in out:
        weights = semantic_class_weights(out["semantics"].shape[1], out["semantics"].device)
        losses["semantics"] = F.cross_entropy(out["semantics"], batch["semantics"], weight=weights)
    if "bev_semantics" in out:
        losses["bev_semantics"] = F.cross_entropy(out["bev_semantics"], batch["bev_semantics"])
    mask = batch["box_mask"]
    losses["heatmap"] = focal_heatmap_loss(out["heatmap"].float(), batch["heatmap"])
    for key in ("box_size", "box_offset", "yaw_res", "velocity"):
        losses[key] = _masked_l1(out[key].float(), batch[key], mask)
    losses["yaw_class"] = _masked_ce(out["yaw_class"].float(), batch["yaw_class"], mask)
    losses["brake"] = _masked_ce(out["brake"].float(), batch["brake"], mask)
    return losses


def weighted_total(losses: dict[str, torch.Tensor], weights: LossWeights) -> torch.Tensor:
    w = asdict(weights)
    return sum(w[k] * v for k, v in losses.items() if w.get(k, 0.0))
