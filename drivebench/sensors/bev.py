"""TransFuser's LiDAR BEV histogram: 256x256 at 8 px/m, 32 m ahead x +-16 m, ego at the bottom centre.

Channel 0 counts points at most 0.2 m above the ground, channel 1 those above it; counts are
clipped at 5 and divided by 5. An optional third channel draws the target point as a disc.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit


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
    out = np.zeros((2 if target_point is None else 3, h, w), np.float32)
    counts = out[:2]
    _count(np.ascontiguousarray(points, np.float64), spec.pixels_per_meter, spec.half_width, spec.split_height,
           counts)
    np.minimum(counts, spec.max_count, out=counts)
    counts /= spec.max_count
    if target_point is not None:  # a disc, drawn only inside its bounding window
        tr, tc = (int(v[0]) for v in cell_of(spec, np.asarray(target_point, float).reshape(1, 2)))
        r = int(np.ceil(spec.target_radius * spec.pixels_per_meter))
        r0, r1, c0, c1 = max(tr - r, 0), min(tr + r + 1, h), max(tc - r, 0), min(tc + r + 1, w)
        if r0 < r1 and c0 < c1:
            rr, cc = np.mgrid[r0:r1, c0:c1]
            out[2, r0:r1, c0:c1] = (rr - tr) ** 2 + (cc - tc) ** 2 <= (spec.target_radius * spec.pixels_per_meter) ** 2
    return out


@njit(cache=True)
def _count(points, ppm, half_width, split, counts):
    """Points per cell and height channel (0: at most `split` above the ground, 1: above); the
    cells are those of `cell_of`."""
    _, h, w = counts.shape
    for i in range(points.shape[0]):
        row = h - 1 - int(np.floor(points[i, 0] * ppm))
        col = int(np.floor((half_width - points[i, 1]) * ppm))
        if 0 <= row < h and 0 <= col < w:
            counts[1 if points[i, 2] > split else 0, row, col] += 1.0
