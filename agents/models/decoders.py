"""Decoders as TransFuser builds them: the image branch's dense decoders (semantics, depth) and the
LiDAR branch's top-down BEV path that the BEV heads read."""
from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn


def conv3x3(cin: int, cout: int, relu: bool = True) -> list[nn.Module]:
    return [nn.Conv2d(cin, cout, 3, padding=1)] + ([nn.ReLU(inplace=True)] if relu else [])


class DenseImageDecoder(nn.Module):
    """One dense decoder from the stage-4 image grid (feature_dim channels) to full image size:
    [3x3 -> 2w, 3x3 -> w], up to 1/4 of the image (x8 at the paper's size), [3x3 -> w/2, 3x3 -> w/2],
    up to the image size (x4), [3x3 -> w/2, 3x3 -> out]; w = 64 gives TransFuser's 128, 64, 32.
    TransFuser has two of them, one for semantics and one for depth."""

    def __init__(self, in_channels: int, out_channels: int, width: int = 64) -> None:
        super().__init__()
        half = max(width // 2, 1)
        self.block1 = nn.Sequential(*conv3x3(in_channels, 2 * width), *conv3x3(2 * width, width))
        self.block2 = nn.Sequential(*conv3x3(width, half), *conv3x3(half, half))
        self.block3 = nn.Sequential(*conv3x3(half, half), *conv3x3(half, out_channels, relu=False))

    def forward(self, grid: torch.Tensor, size: tuple[int, int]) -> torch.Tensor:
        h, w = size
        x = F.interpolate(self.block1(grid), size=(-(-h // 4), -(-w // 4)), mode="bilinear", align_corners=False)
        x = F.interpolate(self.block2(x), size=(h, w), mode="bilinear", align_corners=False)
        return self.block3(x)


class BevTopDown(nn.Module):
    """TransFuser's top-down BEV path, without lateral connections: 1x1 conv feature_dim -> C + ReLU on
    the LiDAR stage-4 map, then three times x2 bilinear upsampling, 1x1 conv C -> C, ReLU (8x8 -> 64x64
    at the paper's size: 1/4 of the 256x256 BEV grid)."""

    def __init__(self, top_channels: int, channels: int = 64, upsamplings: int = 3) -> None:
        super().__init__()
        self.top = nn.Sequential(nn.Conv2d(top_channels, channels, 1), nn.ReLU(inplace=True))
        self.up = nn.ModuleList(nn.Sequential(nn.Conv2d(channels, channels, 1), nn.ReLU(inplace=True))
                                for _ in range(upsamplings))

    def forward(self, top: torch.Tensor) -> torch.Tensor:
        x = self.top(top)
        for conv in self.up:
            x = conv(F.interpolate(x, scale_factor=2.0, mode="bilinear", align_corners=False))
        return x
