"""TransFuser's LiDAR BEV histogram: 256x256 at 8 px/m, 32 m ahead x +-16 m, ego at the bottom centre.

Channel 0 counts points at most 0.2 m above the ground, channel 1 those above it; counts are
clipped at 5 and divided by 5. An optional third channel draws the target point as a disc.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class BevSpec:
    pixels_per_meter: float = 8.0
    ahead: float = 32.0          # [m]
    half_width: float = 16.0     # [m]
    split_height: float = 0.2    # [m] above the ground
    max_count: float = 5.0
    target_radius: float = 1.0   # [m] of the target-point disc

    @property
    def size(self) -> tuple[int, int]:
        return int(self.ahead * self.pixels_per_meter), int(2 * self.half_width * self.pixels_per_meter)


def cell_of(spec: BevSpec, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(row, col) of ego-frame points: row 0 is the far edge, the ego sits under the last row."""
    h, w = spec.size
    row = (h - 1 - np.floor(xy[:, 0] * spec.pixels_per_meter)).astype(int)
    col = np.floor((spec.half_width - xy[:, 1]) * spec.pixels_per_meter).astype(int)  # left (y > 0) is col 0
    return row, col


def histogram(spec: BevSpec, points: np.ndarray, target_point: np.ndarray | None = None) -> np.ndarray:
    """(2 or 3, H, W) float32 BEV of ego-frame points (x forward, y left, z above ground)."""
    h, w = spec.size
    row, col = cell_of(spec, points[:, :2])
    inside = (row >= 0) & (row < h) & (col >= 0) & (col < w)
    above = points[:, 2] > spec.split_height
    chans = []
    for mask in (~above, above):
        m = inside & mask
        counts = np.bincount(row[m] * w + col[m], minlength=h * w).reshape(h, w)
        chans.append(np.minimum(counts, spec.max_count) / spec.max_count)
    if target_point is not None:  # a disc, drawn only inside its bounding window
        disc = np.zeros((h, w))
        tr, tc = (int(v[0]) for v in cell_of(spec, np.asarray(target_point, float).reshape(1, 2)))
        r = int(np.ceil(spec.target_radius * spec.pixels_per_meter))
        r0, r1, c0, c1 = max(tr - r, 0), min(tr + r + 1, h), max(tc - r, 0), min(tc + r + 1, w)
        if r0 < r1 and c0 < c1:
            rr, cc = np.mgrid[r0:r1, c0:c1]
            disc[r0:r1, c0:c1] = (rr - tr) ** 2 + (cc - tc) ** 2 <= (spec.target_radius * spec.pixels_per_meter) ** 2
        chans.append(disc)
    return np.stack(chans).astype(np.float32)
