"""The driving network: two RegNetY streams, fusion modules after selected stages, the fused
512-d vector, and the heads. TransFuser, LightFuser and Late Fusion differ only in the fusion
modules their builders pass in (see builders.py)."""
from __future__ import annotations

from typing import Callable

import torch
import torch.nn.functional as F
from torch import nn

from agents.models.attention import seed_favor_features
from agents.models.backbone import RegNetBackbone
from agents.models.config import ModelConfig
from agents.models.decoders import BevTopDown, DenseImageDecoder
from agents.models.heads import BevHeads, WaypointGRU
from agents.models.path_plan import PathSpeedPlan


HEADS = ("all", "driving")  # every head (training), or what the driving agent reads (inference)
IMAGENET_MEAN, IMAGENET_STD = (0.485, 0.456, 0.406), (0.229, 0.224, 0.225)


class DrivingNetwork(nn.Module):
    """forward(rgb, bev, target_point, speed) -> dict of head outputs, plus named "features"
    (image_s*, lidar_s*, fused) that distillation aligns. `target_point` (B, 2 x cfg.target_points): the
    target point, then with two target points the plan point before it. `rgb` is the camera image as it comes,
    0..255 (B, 3, H, W); the network normalises it (ImageNet mean and std after /255), as TransFuser.

    heads="driving" runs the deployed pipeline, as TransFuser's agent does at test time: waypoints
    and the BEV detector only; the auxiliary dense decoders (image semantics and depth, BEV
    semantics), which exist to shape the features in training, are skipped."""

    def __init__(self, cfg: ModelConfig, make_fusion: Callable[[list[int]], dict[int, nn.Module]]) -> None:
        """`make_fusion(stage_widths)` returns the fusion module after each fused stage (none: Late Fusion)."""
        super().__init__()
        self.cfg = cfg
        self.register_buffer("rgb_mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1) * 255, persistent=False)
        self.register_buffer("rgb_std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1) * 255, persistent=False)
        self.image_backbone = RegNetBackbone(cfg.image_backbone, 3)
        self.lidar_backbone = RegNetBackbone(cfg.lidar_backbone, cfg.bev_channels)
        fusion = make_fusion(self.image_backbone.widths)
        self.fusion = nn.ModuleDict({str(k): m for k, m in fusion.items()})
        seed_favor_features(self.fusion, cfg.fusion.favor_seed if cfg.fusion else 0)
        wi, wl = self.image_backbone.widths, self.lidar_backbone.widths
        d = cfg.feature_dim
        self.image_proj, self.lidar_proj = nn.Conv2d(wi[3], d, 1), nn.Conv2d(wl[3], d, 1)
        self.late = nn.Linear(2 * d, d) if not fusion else None  # Late Fusion: concatenated pooled features
        if cfg.plan == "path":   # an arm: the path and a target speed instead of timed waypoints (path_plan.py)
            self.plan = PathSpeedPlan(d, cfg.path_points, cfg.path_spacing, cfg.speed_bins, cfg.waypoints,
                                      target_points=cfg.target_points)
        else:
            self.waypoints = WaypointGRU(d, 64, cfg.waypoints, cfg.target_points)
        self.semantics_decoder = DenseImageDecoder(d, cfg.semantic_classes, cfg.decoder_width)
        self.depth_decoder = DenseImageDecoder(d, 1, cfg.decoder_width)
        self.bev_decoder = BevTopDown(d, cfg.bev_fpn_channels)
        self.bev_heads = BevHeads(cfg.bev_fpn_channels, cfg.bev_classes, cfg.detection_classes, cfg.yaw_bins)

    @staticmethod
    def _stem_stage(backbone: RegNetBackbone, x: torch.Tensor, k: int) -> torch.Tensor:
        return backbone.stages[k](backbone.stem(x) if k == 0 else x)

    def forward(self, rgb: torch.Tensor, bev: torch.Tensor, target_point: torch.Tensor,
                speed: torch.Tensor | None = None, heads: str = "all") -> dict[str, torch.Tensor]:
        if heads not in HEADS:
            raise ValueError(f"heads={heads!r}; expected one of {HEADS}")
        if speed is None:
            speed = torch.zeros(rgb.shape[0], 1, dtype=rgb.dtype, device=rgb.device)
        img, lid = (rgb - self.rgb_mean) / self.rgb_std, bev
        image_stages, lidar_stages = [], []
        for k in range(4):
            img = self._stem_stage(self.image_backbone, img, k)
            lid = self._stem_stage(self.lidar_backbone, lid, k)
            if str(k) in self.fusion:
                img, lid = self.fusion[str(k)](img, lid, speed)
            image_stages.append(img)
            lidar_stages.append(lid)
        pi, pl = self.image_proj(img), self.lidar_proj(lid)
        gi, gl = F.adaptive_avg_pool2d(pi, 1).flatten(1), F.adaptive_avg_pool2d(pl, 1).flatten(1)
        fused = self.late(torch.cat([gi, gl], 1)) if self.late is not None else gi + gl
        out = self.plan(fused, target_point) if self.cfg.plan == "path" else {"waypoints": self.waypoints(fused, target_point)}
        if heads == "all":
            size = tuple(rgb.shape[2:])
            out["semantics"] = self.semantics_decoder(pi, size)
            out["depth"] = torch.sigmoid(self.depth_decoder(pi, size))  # depth / 50 m
        bev_map = self.bev_decoder(pl)
        out.update(self.bev_heads(bev_map, semantics=heads == "all"))
        out["features"] = {**{f"image_s{k + 1}": f for k, f in enumerate(image_stages)},
                           **{f"lidar_s{k + 1}": f for k, f in enumerate(lidar_stages)},
                           "bev_map": bev_map, "fused": fused}
        return out
