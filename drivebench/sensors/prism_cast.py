"""First hits of many rays against vertical boxes (prisms), shared by the LiDAR and the cameras.

Rays start at a sensor at height 0 of the sensor frame. A ray is given by its horizontal azimuth
(per column) and its rise per horizontal metre, slope[c, r] = rise[r] / scale[c] (a LiDAR has
scale 1; a pinhole camera's row term and column factor separate this way). A box is hit where
the ray's horizontal entry/exit of the footprint overlaps the distances at which the ray is inside
[bottom, top]. Only (column, box) pairs whose azimuth spans meet, and only the rows whose height
band can reach the box, are evaluated; the nearest hit per ray wins.
"""
from __future__ import annotations

import numpy as np


def first_hits(center: np.ndarray, yaw: np.ndarray, half_length: np.ndarray, half_width: np.ndarray,
               bottom: np.ndarray, top: np.ndarray, az: np.ndarray, rise: np.ndarray,
               scale: np.ndarray | None = None, full_circle: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """(C, R) horizontal hit distance (inf: no hit) and (C, R) box index (-1: none).

    center (B, 2), yaw (B,): boxes in the sensor frame; bottom/top (B,) relative to the sensor's
    height; az (C,) increasing; rise (R,) decreasing; scale (C,) >= 1 or None."""
    C, R = len(az), len(rise)
    dist = np.full(C * R, np.inf)
    index = np.full(C * R, -1)
    if len(center) == 0:
        return dist.reshape(C, R), index.reshape(C, R)
    scale = np.ones(C) if scale is None else scale
    cy, sy = np.cos(yaw), np.sin(yaw)
    hl, hw = half_length, half_width
    corners = np.stack([center + np.stack([a * hl * cy - b * hw * sy, a * hl * sy + b * hw * cy], 1)
                        for a, b in ((1, 1), (-1, 1), (-1, -1), (1, -1))], 1)
    mid = np.arctan2(center[:, 1], center[:, 0])
    da = np.angle(np.exp(1j * (np.arctan2(corners[..., 1], corners[..., 0]) - mid[:, None])))
    lo, hi = mid + da.min(1), mid + da.max(1)
    local = np.stack([center[:, 0] * cy + center[:, 1] * sy, -center[:, 0] * sy + center[:, 1] * cy], 1)
    inside = (np.abs(local[:, 0]) <= hl) & (np.abs(local[:, 1]) <= hw)
    # columns in each box's azimuth span (a full circle of columns wraps around)
    if full_circle:
        step = 2 * np.pi / C
        first = np.floor((lo - az[0]) / step).astype(int)
        count = np.where(inside, C, np.floor((hi - az[0]) / step).astype(int) - first + 2)
        count = np.clip(count, 0, C)
        first = np.where(inside, 0, first)
    else:
        first = np.where(inside, 0, np.searchsorted(az, lo) - 1)
        count = np.where(inside, C, np.searchsorted(az, hi) + 1 - first)
        first = np.clip(first, 0, C)
        count = np.clip(np.minimum(count, C - first), 0, C)
    box = np.repeat(np.arange(len(center)), count)
    col = np.repeat(first, count) + (np.arange(len(box)) - np.repeat(np.cumsum(count) - count, count))
    col = col % C
    dx, dy = np.cos(az[col] - yaw[box]), np.sin(az[col] - yaw[box])
    ox, oy = -local[box, 0], -local[box, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        tx1, tx2 = (-hl[box] - ox) / dx, (hl[box] - ox) / dx
        ty1, ty2 = (-hw[box] - oy) / dy, (hw[box] - oy) / dy
    t_in = np.maximum(np.maximum(np.minimum(tx1, tx2), np.minimum(ty1, ty2)), 0.0)
    t_out = np.minimum(np.maximum(tx1, tx2), np.maximum(ty1, ty2))
    ok = t_in <= t_out
    col, box, t_in, t_out = col[ok], box[ok], t_in[ok], t_out[ok]
    # rows whose band can meet the box: slope within [z0 / t, z1 / t] over t in [t_in, t_out]
    z0, z1 = bottom[box], top[box]
    near, far = np.maximum(t_in, 1e-6), np.maximum(t_out, 1e-6)
    s_hi = np.maximum(z1 / near, z1 / far) * scale[col]
    s_lo = np.minimum(z0 / near, z0 / far) * scale[col]
    desc = -rise
    r_first = np.searchsorted(desc, -s_hi, side="left")
    r_last = np.searchsorted(desc, -s_lo, side="right")
    n = np.maximum(r_last - r_first, 0)
    pair = np.repeat(np.arange(len(col)), n)
    row = np.repeat(r_first, n) + (np.arange(len(pair)) - np.repeat(np.cumsum(n) - n, n))
    sl = rise[row] / scale[col[pair]]
    za, zb = z0[pair], z1[pair]
    with np.errstate(divide="ignore", invalid="ignore"):
        lo_t = np.where(sl > 0, za / sl, np.where(sl < 0, zb / sl, np.where(za <= 0, -np.inf, np.inf)))
        hi_t = np.where(sl > 0, zb / sl, np.where(sl < 0, za / sl, np.where(zb >= 0, np.inf, -np.inf)))
    t_hit = np.maximum(t_in[pair], lo_t)
    good = t_hit <= np.minimum(t_out[pair], hi_t)
    flat = col[pair[good]] * R + row[good]
    vals, owners = t_hit[good], box[pair[good]]
    if len(flat):
        order = np.lexsort((vals, flat))          # by ray, nearest first
        flat, vals, owners = flat[order], vals[order], owners[order]
        keep = np.r_[True, flat[1:] != flat[:-1]]
        dist[flat[keep]], index[flat[keep]] = vals[keep], owners[keep]
    return dist.reshape(C, R), index.reshape(C, R)
