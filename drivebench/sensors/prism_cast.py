"""First hits of many rays against vertical boxes (prisms), shared by the LiDAR and the cameras.

Rays start at a sensor at height 0 of the sensor frame. A ray is given by its horizontal azimuth
(per column) and its rise per horizontal metre, slope[c, r] = rise[r] / scale[c] (a LiDAR has
scale 1; a pinhole camera's row term and column factor separate this way). All rows of a column
share one horizontal ray, so a box's footprint is entered and left at the same horizontal
distances for the whole column; a row hits the box where that interval overlaps the distances at
which the row's ray is inside [bottom, top]. Each box visits only the columns its azimuth span
covers and the rows its height band can reach, and keeps the nearest hit per ray (a depth buffer),
so occlusion is exact per ray. The inner loops are compiled with numba.
"""
from __future__ import annotations

import numpy as np
from numba import njit


def first_hits(center: np.ndarray, yaw: np.ndarray, half_length: np.ndarray, half_width: np.ndarray,
               bottom: np.ndarray, top: np.ndarray, az: np.ndarray, rise: np.ndarray,
               scale: np.ndarray | None = None, full_circle: bool = True,
               octagon: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(C, R) horizontal hit distance (inf: no hit) and (C, R) box index (-1: none).

    center (B, 2), yaw (B,): boxes in the sensor frame; bottom/top (B,) relative to the sensor's
    height; az (C,) increasing; rise (R,) decreasing; scale (C,) >= 1 or None. `octagon` (B,) marks
    thin plates (stop signs) whose face is an octagon: rays through the cut corners pass by."""
    C, R = len(az), len(rise)
    dist = np.full((C, R), np.inf)
    index = np.full((C, R), -1, dtype=np.int64)
    if len(center) == 0:
        return dist, index
    center = np.asarray(center, dtype=np.float64)
    yaw = np.broadcast_to(np.asarray(yaw, dtype=np.float64), (len(center),))
    first, count, local = _column_spans(center, yaw, half_length, half_width, az, full_circle)
    _zbuffer(first, count, local, np.ascontiguousarray(yaw), np.asarray(half_length, np.float64),
             np.asarray(half_width, np.float64), np.asarray(bottom, np.float64), np.asarray(top, np.float64),
             np.asarray(az, np.float64), np.ascontiguousarray(rise, np.float64),
             np.ones(C) if scale is None else np.asarray(scale, np.float64),
             np.zeros(len(center), np.bool_) if octagon is None else np.asarray(octagon, np.bool_), dist, index)
    return dist, index


def _column_spans(center, yaw, hl, hw, az, full_circle):
    """Per box: the first column and the number of columns its footprint's azimuth span covers
    (all of them if the sensor stands inside it), and its centre in its own frame."""
    C = len(az)
    cy, sy = np.cos(yaw), np.sin(yaw)
    corners = np.stack([center + np.stack([a * hl * cy - b * hw * sy, a * hl * sy + b * hw * cy], 1)
                        for a, b in ((1, 1), (-1, 1), (-1, -1), (1, -1))], 1)
    mid = np.arctan2(center[:, 1], center[:, 0])
    da = np.angle(np.exp(1j * (np.arctan2(corners[..., 1], corners[..., 0]) - mid[:, None])))
    lo, hi = mid + da.min(1), mid + da.max(1)
    local = np.stack([center[:, 0] * cy + center[:, 1] * sy, -center[:, 0] * sy + center[:, 1] * cy], 1)
    inside = (np.abs(local[:, 0]) <= hl) & (np.abs(local[:, 1]) <= hw)
    if full_circle:  # a full circle of columns wraps around
        step = 2 * np.pi / C
        first = np.floor((lo - az[0]) / step).astype(np.int64)
        count = np.where(inside, C, np.floor((hi - az[0]) / step).astype(np.int64) - first + 2)
        count = np.clip(count, 0, C)
        first = np.where(inside, 0, first) % C
    else:
        first = np.where(inside, 0, np.searchsorted(az, lo) - 1)
        count = np.where(inside, C, np.searchsorted(az, hi) + 1 - first)
        first = np.clip(first, 0, C)
        count = np.clip(np.minimum(count, C - first), 0, C)
    return first.astype(np.int64), count.astype(np.int64), np.ascontiguousarray(local)


@njit(cache=True, inline="always")
def _first_row(rise, value):
    """The first row whose rise is <= value (rise decreases with the row)."""
    lo, hi = 0, len(rise)
    while lo < hi:
        m = (lo + hi) // 2
        if rise[m] > value:
            lo = m + 1
        else:
            hi = m
    return lo


@njit(cache=True)
def _zbuffer(first, count, local, yaw, hl, hw, bottom, top, az, rise, scale, octagon, dist, index):
    C, R = dist.shape
    for b in range(len(first)):
        ox, oy = -local[b, 0], -local[b, 1]          # the sensor in the box frame
        z0, z1 = bottom[b], top[b]
        for k in range(count[b]):
            col = (first[b] + k) % C
            dx, dy = np.cos(az[col] - yaw[b]), np.sin(az[col] - yaw[b])
            # horizontal slab test against the footprint
            t_in, t_out = 0.0, np.inf
            if dx != 0.0:
                t1, t2 = (-hl[b] - ox) / dx, (hl[b] - ox) / dx
                t_in, t_out = max(t_in, min(t1, t2)), min(t_out, max(t1, t2))
            elif abs(ox) > hl[b]:
                continue
            if dy != 0.0:
                t1, t2 = (-hw[b] - oy) / dy, (hw[b] - oy) / dy
                t_in, t_out = max(t_in, min(t1, t2)), min(t_out, max(t1, t2))
            elif abs(oy) > hw[b]:
                continue
            if t_in > t_out:
                continue
            s = scale[col]
            near, far = max(t_in, 1e-6), max(t_out, 1e-6)
            # rows whose slope can meet the band: slope in [z0 / t, z1 / t] over t in [t_in, t_out]
            r0 = _first_row(rise, max(z1 / near, z1 / far) * s + 1e-12)
            r1 = _first_row(rise, min(z0 / near, z0 / far) * s - 1e-12)
            for r in range(r0, min(r1 + 1, R)):
                sl = rise[r] / s
                if sl > 0.0:
                    lo_t, hi_t = z0 / sl, z1 / sl
                elif sl < 0.0:
                    lo_t, hi_t = z1 / sl, z0 / sl
                elif z0 <= 0.0 <= z1:
                    lo_t, hi_t = -np.inf, np.inf
                else:
                    continue
                t = max(t_in, lo_t)
                if t > min(t_out, hi_t) or t >= dist[col, r]:
                    continue
                if octagon[b]:  # the face of a thin plate: cut the square's corners
                    u = abs(oy + dy * t) / hw[b]
                    w = abs(sl * t - 0.5 * (z0 + z1)) / (0.5 * (z1 - z0))
                    if u + w > 1.414:
                        continue
                dist[col, r] = t
                index[col, r] = b
