"""Pure planar geometry on numpy arrays: frames, boxes, polylines, curves.

Everything here is a function of its arguments only, so it can be tested with
hand-made inputs whose answers are known.
"""
from __future__ import annotations

import numpy as np


def wrap_angle(angle: np.ndarray | float) -> np.ndarray | float:
    """Wrap an angle [rad] to (-pi, pi]."""
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi


def to_local(points: np.ndarray, origin: np.ndarray, heading: float) -> np.ndarray:
    """World points (..., 2) into the frame at `origin` facing `heading` (x forward, y left)."""
    c, s = np.cos(heading), np.sin(heading)
    d = np.asarray(points, dtype=float) - origin
    return np.stack([d[..., 0] * c + d[..., 1] * s, -d[..., 0] * s + d[..., 1] * c], axis=-1)


def to_world(points: np.ndarray, origin: np.ndarray, heading: float) -> np.ndarray:
    """Inverse of `to_local`."""
    c, s = np.cos(heading), np.sin(heading)
    p = np.asarray(points, dtype=float)
    return np.stack([p[..., 0] * c - p[..., 1] * s, p[..., 0] * s + p[..., 1] * c], axis=-1) + origin


def box_corners(center: np.ndarray, heading: np.ndarray | float, length: np.ndarray | float,
                width: np.ndarray | float) -> np.ndarray:
    """Corners (N, 4, 2) of oriented boxes, counter-clockwise from front-left."""
    center = np.atleast_2d(np.asarray(center, dtype=float))
    n = center.shape[0]
    heading = np.broadcast_to(np.asarray(heading, dtype=float), (n,))
    hl = np.broadcast_to(np.asarray(length, dtype=float), (n,)) / 2
    hw = np.broadcast_to(np.asarray(width, dtype=float), (n,)) / 2
    c, s = np.cos(heading), np.sin(heading)
    fwd = np.stack([c, s], -1) * hl[:, None]
    left = np.stack([-s, c], -1) * hw[:, None]
    return np.stack([center + fwd + left, center - fwd + left, center - fwd - left, center + fwd - left], 1)


def _axes(box: np.ndarray, others: np.ndarray, unit: bool) -> np.ndarray:
    """The four edge normals (N, 4, 2) of one box (4, 2) paired with each of boxes (N, 4, 2); `unit`:
    of length 1 (distances), else edge-length ones (cheaper, enough for a yes/no test)."""
    def normals(b: np.ndarray) -> np.ndarray:  # (N, 2, 2): the two edge normals of each box
        e = np.stack([b[:, 1] - b[:, 0], b[:, 2] - b[:, 1]], 1)
        n = np.stack([-e[..., 1], e[..., 0]], -1)
        return n / np.linalg.norm(n, axis=-1, keepdims=True) if unit else n
    return np.concatenate([np.broadcast_to(normals(box[None])[0], (len(others), 2, 2)), normals(others)], 1)


def _projections(box: np.ndarray, others: np.ndarray, axes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Corners of one box and of boxes (N, 4, 2) projected on each pair's axes (N, 4 axes, 4 corners)."""
    return np.einsum("nkd,cd->nkc", axes, box), np.einsum("nkd,ncd->nkc", axes, others)


def boxes_overlap(box: np.ndarray, others: np.ndarray) -> np.ndarray:
    """Separating-axis test of one box (4, 2) against boxes (N, 4, 2) -> bool (N,)."""
    if len(others) == 0:
        return np.zeros(0, dtype=bool)
    pa, pb = _projections(box, others, _axes(box, others, unit=False))
    separated = (pa.max(-1) < pb.min(-1)) | (pb.max(-1) < pa.min(-1))
    return ~separated.any(1)


def penetrations(box: np.ndarray, others: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """How deep one box (4, 2) is in each of boxes (N, 4, 2) [m], and the unit direction (N, 2) that
    moving it by that depth takes it out (the separating-axis test's minimum translation); depth 0
    where apart. A rigid body's contact pushes along this normal only, so motion along it is lost
    and motion across it is kept."""
    if len(others) == 0:
        return np.zeros(0), np.zeros((0, 2))
    axes = _axes(box, others, unit=True)
    pa, pb = _projections(box, others, axes)
    overlap = np.minimum(pa.max(-1), pb.max(-1)) - np.maximum(pa.min(-1), pb.min(-1))
    k = overlap.argmin(1)
    rows = np.arange(len(others))
    axis = axes[rows, k]
    away = np.where((pa.mean(-1) < pb.mean(-1))[rows, k], -1.0, 1.0)   # from the other's centre to this one's
    return np.clip(overlap[rows, k], 0.0, None), axis * away[:, None]


def overlap_depths(box: np.ndarray, others: np.ndarray) -> np.ndarray:
    """How deep one box (4, 2) is in each of boxes (N, 4, 2) [m]: the smallest overlap of their
    projections over the four unit edge normals (the separating-axis test's depth); 0 where apart."""
    return penetrations(box, others)[0]


def polyline_lengths(points: np.ndarray) -> np.ndarray:
    """Cumulative arc length at each vertex of a polyline (N, 2)."""
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(seg)])


def resample_polyline(points: np.ndarray, spacing: float) -> np.ndarray:
    """Points every `spacing` metres along a polyline (keeps both ends)."""
    s = polyline_lengths(points)
    n = max(int(np.ceil(s[-1] / spacing)), 1)
    t = np.linspace(0.0, s[-1], n + 1)
    return np.stack([np.interp(t, s, points[:, 0]), np.interp(t, s, points[:, 1])], 1)


def cubic_bezier(p0: np.ndarray, p1: np.ndarray, p2: np.ndarray, p3: np.ndarray, n: int) -> np.ndarray:
    """n points on the cubic Bezier curve with control points p0..p3."""
    t = np.linspace(0.0, 1.0, n)[:, None]
    return ((1 - t) ** 3) * p0 + 3 * ((1 - t) ** 2) * t * p1 + 3 * (1 - t) * t ** 2 * p2 + t ** 3 * p3


def segment_crossed(p_prev: np.ndarray, p_now: np.ndarray, a: np.ndarray, b: np.ndarray) -> bool:
    """Whether the move p_prev -> p_now crosses segment a-b (proper or touching)."""
    def orient(p, q, r):
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    d1, d2 = orient(a, b, p_prev), orient(a, b, p_now)
    d3, d4 = orient(p_prev, p_now, a), orient(p_prev, p_now, b)
    return (d1 * d2 <= 0) and (d3 * d4 <= 0) and not (d1 == 0 and d2 == 0)


def point_segment_distance(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from points (N, 2) to segments a-b (M, 2) -> (N, M)."""
    ab = b - a
    ap = points[:, None, :] - a[None]
    t = np.clip((ap * ab[None]).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-12)[None], 0, 1)
    closest = a[None] + t[..., None] * ab[None]
    return np.linalg.norm(points[:, None, :] - closest, axis=-1)
