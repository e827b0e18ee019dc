"""Fusion blocks. TransFuser: GPT on anchor-pooled tokens; LightFuser: attention on native tokens."""
from __future__ import annotations

from functools import lru_cache

import torch
import torch.nn.functional as F
from torch import nn

from agents.models.transformer import Transformer, gpt_init


@lru_cache(maxsize=64)
def pool_matrix(n_in: int, n_out: int) -> torch.Tensor:
    """(n_out, n_in) averaging weights over adaptive pooling's bins, [floor(i n/m), ceil((i+1) n/m))."""
    m = torch.zeros(n_out, n_in)
    for i in range(n_out):
        start, end = (i * n_in) // n_out, -(-((i + 1) * n_in) // n_out)
        m[i, start:end] = 1.0 / (end - start)
    return m


def anchor_pool(x: torch.Tensor, size: tuple[int, int]) -> torch.Tensor:
    """F.adaptive_avg_pool2d(x, size) as two matrix products: the same bins and values, in a form
    that ONNX export and tracing accept when the map's size is not a multiple of the anchors'."""
    ph = pool_matrix(int(x.shape[-2]), size[0]).to(x)
    pw = pool_matrix(int(x.shape[-1]), size[1]).to(x)
    return ph @ x @ pw.T


class AnchorFusion(nn.Module):
    """TransFuser's fusion after one stage: average-pool both maps to fixed anchors (image 5x22,
    LiDAR 8x8), add a learned positional embedding (and a velocity embedding when configured), run a
    GPT stack, split, upsample bilinearly to each map's size and add to the backbone features."""

    def __init__(self, channels: int, image_anchors: tuple[int, int], lidar_anchors: tuple[int, int],
                 layers: int, heads: int, expansion: int, dropout: float, velocity_embedding: bool = False) -> None:
        super().__init__()
        self.image_anchors, self.lidar_anchors = tuple(image_anchors), tuple(lidar_anchors)
        n = image_anchors[0] * image_anchors[1] + lidar_anchors[0] * lidar_anchors[1]
        self.pos = nn.Parameter(torch.zeros(1, n, channels))
        self.velocity = nn.Linear(1, channels) if velocity_embedding else None
        self.drop = nn.Dropout(dropout)
        self.gpt = Transformer(channels, layers, heads, expansion, dropout, "exact")
        self.apply(gpt_init)

    def forward(self, image: torch.Tensor, lidar: torch.Tensor, speed: torch.Tensor):
        b, c = image.shape[:2]
        ti = anchor_pool(image, self.image_anchors).flatten(2)
        tl = anchor_pool(lidar, self.lidar_anchors).flatten(2)
        tokens = torch.cat([ti, tl], 2).transpose(1, 2)
        tokens = tokens + self.pos
        if self.velocity is not None:
            tokens = tokens + self.velocity(speed).unsqueeze(1)
        tokens = self.drop(tokens)
        out = self.gpt(tokens).transpose(1, 2)
        ni = ti.shape[2]
        oi = out[:, :, :ni].reshape(b, c, *self.image_anchors)
        ol = out[:, :, ni:].reshape(b, c, *self.lidar_anchors)
        image = image + F.interpolate(oi, size=image.shape[2:], mode="bilinear", align_corners=False)
        lidar = lidar + F.interpolate(ol, size=lidar.shape[2:], mode="bilinear", align_corners=False)
        return image, lidar


class HybridFusion(nn.Module):
    """LightFuser's fusion module: project both streams to a shared width, flatten and concatenate
    their native-resolution tokens, attend (FAVOR+ or exact), reshape, project back and add to both
    streams as a residual."""

    def __init__(self, channels: int, width: int, image_hw: tuple[int, int], lidar_hw: tuple[int, int],
                 layers: int, heads: int, expansion: int, dropout: float, attention: str,
                 favor_features: int | None = None, velocity_embedding: bool = False) -> None:
        super().__init__()
        self.image_hw, self.lidar_hw = tuple(image_hw), tuple(lidar_hw)
        n = image_hw[0] * image_hw[1] + lidar_hw[0] * lidar_hw[1]
        self.tokens = n
        self.in_image, self.in_lidar = nn.Conv2d(channels, width, 1), nn.Conv2d(channels, width, 1)
        self.out_image, self.out_lidar = nn.Conv2d(width, channels, 1), nn.Conv2d(width, channels, 1)
        self.pos = nn.Parameter(torch.zeros(1, n, width))
        self.velocity = nn.Linear(1, width) if velocity_embedding else None
        kw = {"features": favor_features} if attention == "favor" else {}
        self.attn = Transformer(width, layers, heads, expansion, dropout, attention, **kw)
        self.apply(gpt_init)

    def forward(self, image: torch.Tensor, lidar: torch.Tensor, speed: torch.Tensor):
        b = image.shape[0]
        if tuple(image.shape[2:]) != self.image_hw or tuple(lidar.shape[2:]) != self.lidar_hw:
            raise ValueError(f"HybridFusion built for {self.image_hw} + {self.lidar_hw} tokens, got "
                             f"{tuple(image.shape[2:])} + {tuple(lidar.shape[2:])}: build the model for this input size")
        ti = self.in_image(image).flatten(2)
        tl = self.in_lidar(lidar).flatten(2)
        ni = ti.shape[2]
        tokens = torch.cat([ti, tl], 2).transpose(1, 2) + self.pos
        if self.velocity is not None:
            tokens = tokens + self.velocity(speed).unsqueeze(1)
        out = self.attn(tokens).transpose(1, 2)
        oi = out[:, :, :ni].reshape(b, -1, *self.image_hw)
        ol = out[:, :, ni:].reshape(b, -1, *self.lidar_hw)
        return image + self.out_image(oi), lidar + self.out_lidar(ol)
