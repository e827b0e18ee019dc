"""Geometric Fusion, the second simple baseline of the paper's Table 4 (from the TransFuser benchmark):
after each backbone stage, every BEV cell gathers the image features at the pixels it projects to,
and every image pixel gathers the BEV features of the ground cell its ray meets; each gathered map
passes a small MLP (1x1 convolutions) and is added to the other stream.

The correspondences come from the sensor rig's known geometry, once, as index maps: the camera
panorama of `drivebench.sensors.camera` (three 60-degree cameras at yaw +60, 0, -60, 1.3 m ahead at
2.3 m; the same rays the renderer casts) and the LiDAR BEV grid of `drivebench.sensors.bev` (32 m
ahead x 32 m wide, ego at the bottom centre). A BEV cell is projected at a few heights above the
ground (the ground, and a car's height) and its gathered features are averaged over the heights
that land in the image; an image pixel above the horizon, or whose ground point lies outside the
grid, gathers nothing.
"""
from __future__ import annotations

import numpy as np
import torch
from torch import nn

from drivebench.sensors.bev import BevSpec
from drivebench.sensors.camera import CameraSpec, pixel_rays

HEIGHTS = (0.0, 1.5)  # [m] above the ground at which a BEV cell is projected into the image


def camera_for_image(height: int, width: int) -> CameraSpec:
    """The rig a network input of this size comes from: TransFuser's cameras (each twice as wide as
    high, 60 degrees) with the panorama centre-cropped to `width` (704 of 960 at 160 x 704)."""
    return CameraSpec(width=2 * height, height=height, crop=width)


def bev_for_grid(size: int) -> BevSpec:
    """The BEV grid a network input of `size` x `size` covers: 32 m ahead x 32 m wide."""
    return BevSpec(pixels_per_meter=size / 32.0)


def _cell_centres(n: int, full: int) -> np.ndarray:
    """Full-resolution coordinates of the centres of `n` cells that tile `full` pixels."""
    return (np.arange(n) + 0.5) * full / n


def image_to_bev_index(cam: CameraSpec, bev: BevSpec, image_hw: tuple[int, int],
                       bev_hw: tuple[int, int]) -> torch.Tensor:
    """For each image cell of a (h, w) stage grid: the flat index of the BEV stage cell its ray's ground
    point falls in, or -1."""
    rays = pixel_rays(cam)
    h, w = image_hw
    H, W = cam.height, cam.crop
    rows = np.clip(_cell_centres(h, H).astype(int), 0, H - 1)
    cols = np.clip(_cell_centres(w, W).astype(int), 0, W - 1)
    rise = rays["rise"][rows][:, None]                             # per unit forward in the camera
    scale, az = rays["scale"][cols][None, :], rays["az"][cols][None, :]
    below = rise < 0                                               # rows that see the ground
    reach = np.where(below, cam.mount_z / np.where(below, -rise, 1.0), 1e6) * scale  # [m] horizontal
    x = cam.mount_x + reach * np.cos(az)
    y = reach * np.sin(az)
    bh, bw = bev.size
    row = np.floor((bh - bev.pixels_per_meter * x) * bev_hw[0] / bh)     # row 0: the far edge
    col = np.floor((bev.half_width - y) * bev.pixels_per_meter * bev_hw[1] / bw)
    ok = below & (row >= 0) & (row < bev_hw[0]) & (col >= 0) & (col < bev_hw[1])
    index = np.where(ok, row * bev_hw[1] + col, -1)
    return torch.from_numpy(index.astype(np.int64).reshape(-1))


def bev_to_image_index(cam: CameraSpec, bev: BevSpec, image_hw: tuple[int, int], bev_hw: tuple[int, int],
                       heights: tuple[float, ...] = HEIGHTS) -> torch.Tensor:
    """(len(heights), cells): for each BEV cell of a stage grid, the flat index of the image stage cell
    that its centre at each height projects to, or -1 (behind the cameras, outside the panorama)."""
    rays = pixel_rays(cam)
    bh, bw = bev.size
    x = (bh - _cell_centres(bev_hw[0], bh)) / bev.pixels_per_meter           # [m] ahead of the ego centre
    y = bev.half_width - _cell_centres(bev_hw[1], bw) / bev.pixels_per_meter
    dx, dy = np.meshgrid(x - cam.mount_x, y, indexing="ij")
    az, reach = np.arctan2(dy, dx), np.hypot(dx, dy)
    col_az = rays["az"]                                                       # decreasing left to right
    col = np.interp(-az, -col_az, np.arange(len(col_az)))
    inside = (az <= col_az[0]) & (az >= col_az[-1]) & (reach > 0.1)
    colf = np.clip(np.round(col).astype(int), 0, len(col_az) - 1)
    forward = reach / rays["scale"][colf]                                    # along the camera's axis
    f = float(rays["f"])
    out = []
    for z in heights:
        row = cam.height / 2 - (z - cam.mount_z) / forward * f
        ok = inside & (row >= 0) & (row < cam.height)
        r = np.floor(row * image_hw[0] / cam.height)
        c = np.floor((colf + 0.5) * image_hw[1] / cam.crop)
        out.append(np.where(ok, r * image_hw[1] + c, -1).reshape(-1))
    return torch.from_numpy(np.stack(out).astype(np.int64))


def _mlp(channels: int, hidden: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(channels, hidden, 1), nn.ReLU(inplace=True), nn.Conv2d(hidden, channels, 1))


class GeometricFusion(nn.Module):
    """One stage of Geometric Fusion between an image map (B, C, h, w) and a BEV map (B, C, s, s)."""

    def __init__(self, channels: int, hidden: int, image_hw: tuple[int, int], bev_hw: tuple[int, int],
                 cam: CameraSpec, bev: BevSpec) -> None:
        super().__init__()
        self.image_hw, self.bev_hw = tuple(image_hw), tuple(bev_hw)
        self.register_buffer("image_source", bev_to_image_index(cam, bev, image_hw, bev_hw), persistent=False)
        self.register_buffer("bev_source", image_to_bev_index(cam, bev, image_hw, bev_hw), persistent=False)
        self.to_bev, self.to_image = _mlp(channels, hidden), _mlp(channels, hidden)

    @staticmethod
    def _gather(features: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
        """features (B, C, N) at index (K, M) -> (B, C, M), averaged over the K valid entries, 0 where none."""
        valid = (index >= 0).to(features.dtype)                              # (K, M)
        picked = features[:, :, index.clamp(min=0)] * valid                  # (B, C, K, M)
        return picked.sum(2) / valid.sum(0).clamp(min=1.0)

    def forward(self, image: torch.Tensor, lidar: torch.Tensor, speed: torch.Tensor):
        if tuple(image.shape[2:]) != self.image_hw or tuple(lidar.shape[2:]) != self.bev_hw:
            raise ValueError(f"GeometricFusion built for {self.image_hw} + {self.bev_hw}, got "
                             f"{tuple(image.shape[2:])} + {tuple(lidar.shape[2:])}: build the model for this input size")
        b, c = image.shape[:2]
        from_image = self._gather(image.flatten(2), self.image_source).view(b, c, *self.bev_hw)
        from_bev = self._gather(lidar.flatten(2), self.bev_source[None]).view(b, c, *self.image_hw)
        return image + self.to_image(from_bev), lidar + self.to_bev(from_image)
