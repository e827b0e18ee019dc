"""Heads: the waypoint GRU, BEV semantics and the CenterNet-style detector (decoders: decoders.py)."""
from __future__ import annotations

import torch
from torch import nn


def conv_block(cin: int, cout: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, 3, padding=1), nn.ReLU(inplace=True))


class WaypointGRU(nn.Module):
    """MLP (512 -> 256 -> 128 -> 64) gives the GRU's initial state; each step is fed the current
    waypoint and the target point and adds a 2-d delta (TransFuser's auto-regressive decoder).
    `target_points` 2: the target input is (B, 4), the target point and the plan point before it, the
    line of route that one point alone does not give (ModelConfig.target_points)."""

    def __init__(self, feature_dim: int = 512, hidden: int = 64, steps: int = 4, target_points: int = 1) -> None:
        super().__init__()
        self.steps = steps
        self.mlp = nn.Sequential(nn.Linear(feature_dim, 256), nn.ReLU(inplace=True), nn.Linear(256, 128),
                                 nn.ReLU(inplace=True), nn.Linear(128, hidden), nn.ReLU(inplace=True))
        self.gru = nn.GRUCell(2 + 2 * target_points, hidden)
        self.delta = nn.Linear(hidden, 2)

    def forward(self, fused: torch.Tensor, target_point: torch.Tensor) -> torch.Tensor:
        h = self.mlp(fused)
        wp = torch.zeros_like(target_point[:, :2])
        out = []
        for _ in range(self.steps):
            h = self.gru(torch.cat([wp, target_point], 1), h)
            wp = wp + self.delta(h)
            out.append(wp)
        return torch.stack(out, 1)  # (B, steps, 2), ego frame, metres


class BevHeads(nn.Module):
    """BEV semantics (other, road, lane marking) and a CenterNet-style detector on the FPN map:
    per-class heatmap, box size, sub-cell offset, yaw as bins + residual, velocity, brake."""

    def __init__(self, channels: int = 64, bev_classes: int = 3, det_classes: int = 2, yaw_bins: int = 12) -> None:
        super().__init__()
        def head(out: int) -> nn.Sequential:
            return nn.Sequential(conv_block(channels, channels), nn.Conv2d(channels, out, 1))
        self.semantics = head(bev_classes)
        self.heatmap, self.size, self.offset = head(det_classes), head(2), head(2)
        self.yaw_class, self.yaw_res = head(yaw_bins), head(1)
        self.velocity, self.brake = head(1), head(2)
        self.heatmap[-1].bias.data.fill_(-2.19)  # CenterNet's focal-loss prior

    def forward(self, bev: torch.Tensor, semantics: bool = True) -> dict[str, torch.Tensor]:
        out = {"bev_semantics": self.semantics(bev)} if semantics else {}
        out.update({"heatmap": torch.sigmoid(self.heatmap(bev)), "box_size": self.size(bev),
                    "box_offset": self.offset(bev), "yaw_class": self.yaw_class(bev), "yaw_res": self.yaw_res(bev),
                    "velocity": self.velocity(bev), "brake": self.brake(bev)})
        return out
