"""The path-and-speed plan (`plan: path`): an arm against TransFuser's temporal waypoints, not the
paper's recipe.

TransFuser predicts four positions 0.5 s apart, so where the expert may stop or go, an L1 loss learns
a plan between the two: a slow plan, whose points lie near the car, and TransFuser's controller steers
by the angle to them (docs/results.md, sessions 20-22: the learned drivers' turns are slow and wide).
Jaeger, Chitta and Geiger ("Hidden Biases of End-to-End Driving Models", ICCV 2023; TransFuser++)
separate the two: the path as points along it, which do not move with the speed, and a target speed,
classified and then averaged by confidence. This module does that on the same fused feature:

- the path: PATH_POINTS points 1 m apart along it (TransFuser's auto-regressive GRU, one point per
  step, conditioned on the target point);
- the target speed: a classifier over `speed_bins`, trained on two-hot targets (the label split
  between its two neighbouring bins), so that the expectation returns a speed between bins exactly;
- waypoints, for everything that reads a temporal plan (the trace, the reports, the validation
  waypoint loss that picks the best checkpoint): the path's points at the expected speed x 0.5, 1.0,
  1.5 and 2.0 s, extrapolated along its last segment beyond its end.
"""
from __future__ import annotations

import numpy as np
import torch
from torch import nn

from agents.models.heads import WaypointGRU

PATH_POINTS, PATH_SPACING = 12, 1.0   # [m]: the expert's pursuit looks 2 m + 0.35 s x speed ahead, 12 m at most
SPEED_BINS = (0.0, 1.0, 2.5, 4.5, 7.0, 10.0, 13.0, 17.0, 23.0)   # [m/s]: fine near standing; 22.5 on highways
PLANS = ("waypoints", "path")


class TargetSpeedHead(nn.Module):
    """MLP on the fused feature -> logits over the speed bins."""

    def __init__(self, feature_dim: int, bins: int, hidden: int = 128) -> None:
        super().__init__()
        self.mlp = nn.Sequential(nn.Linear(feature_dim, hidden), nn.ReLU(inplace=True), nn.Linear(hidden, bins))

    def forward(self, fused: torch.Tensor) -> torch.Tensor:
        return self.mlp(fused)


def expected_speed(logits: torch.Tensor, bins: torch.Tensor) -> torch.Tensor:
    """(B,) the confidence-weighted mean of the bins [m/s]."""
    return (torch.softmax(logits, dim=-1) * bins).sum(-1)


def target_speed(logits: np.ndarray, bins: tuple[float, ...], brake_probability: float = 1.0) -> float:
    """The speed one plan asks for [m/s], from its logits over `bins`: the expectation, except where the
    lowest bin (standing) is more probable than `brake_probability`, which asks for that bin's speed.
    TransFuser++'s agent brakes so above 0.5: an expectation over stop and go is a crawl, which
    TransFuser's controller does not brake for; 1.0 (the default) is the expectation alone."""
    z = np.asarray(logits, float)
    p = np.exp(z - z.max())
    p = p / p.sum()
    return float(bins[0]) if p[0] > brake_probability else float(p @ np.asarray(bins, float))


def two_hot(speed: torch.Tensor, bins: torch.Tensor) -> torch.Tensor:
    """(B, K) soft targets: a speed between two bins split between them by its distance to each
    (clipped to the bins' range), so that their expectation is the speed."""
    s = speed.clamp(float(bins[0]), float(bins[-1]))
    hi = torch.searchsorted(bins, s.contiguous()).clamp(1, len(bins) - 1)
    lo = hi - 1
    w_hi = (s - bins[lo]) / (bins[hi] - bins[lo])
    target = torch.zeros(len(s), len(bins), dtype=speed.dtype, device=speed.device)
    target.scatter_(1, lo[:, None], (1 - w_hi)[:, None])
    target.scatter_add_(1, hi[:, None], w_hi[:, None])
    return target


def waypoints_along(path: torch.Tensor, distances: torch.Tensor, spacing: float) -> torch.Tensor:
    """(B, T, 2) points of paths (B, P, 2; point k at (k + 1) x spacing metres of arc) at `distances`
    (B, T) metres from the ego, read by index (the points are trained that far apart), extrapolated
    along the last segment beyond the end. Gathers and arithmetic only, so it exports to ONNX."""
    b, p, _ = path.shape
    points = torch.cat([torch.zeros_like(path[:, :1]), path], 1)          # (B, P + 1, 2): the ego first
    f = (distances / spacing).clamp(min=0.0)
    lo = f.floor().clamp(max=p - 1)
    frac = (f - lo)[..., None]                                             # > 1 past the end: extrapolate
    lo = lo.long()
    a = torch.gather(points, 1, lo[..., None].expand(b, -1, 2))
    c = torch.gather(points, 1, (lo + 1)[..., None].expand(b, -1, 2))
    return a + frac * (c - a)


class PathSpeedPlan(nn.Module):
    """fused (B, D), target input (B, 2 x target_points) -> {"path", "target_speed" (logits), "waypoints"}."""

    def __init__(self, feature_dim: int, points: int, spacing: float, bins: tuple[float, ...],
                 waypoints: int = 4, waypoint_dt: float = 0.5, target_points: int = 1) -> None:
        super().__init__()
        self.spacing = spacing
        self.path = WaypointGRU(feature_dim, 64, points, target_points)
        self.speed = TargetSpeedHead(feature_dim, len(bins))
        self.register_buffer("bins", torch.tensor(bins, dtype=torch.float32), persistent=False)
        self.register_buffer("times", waypoint_dt * torch.arange(1, waypoints + 1, dtype=torch.float32),
                             persistent=False)

    def forward(self, fused: torch.Tensor, target_point: torch.Tensor) -> dict[str, torch.Tensor]:
        path, logits = self.path(fused, target_point), self.speed(fused)
        speed = expected_speed(logits, self.bins)
        return {"path": path, "target_speed": logits,
                "waypoints": waypoints_along(path, speed[:, None] * self.times, self.spacing)}
