"""Geometry along lane paths: where a point lies on a path, arc lengths between places, and where
two lanes start to meet (a junction's conflict point). Used by NPCs, scenario adversaries and the expert.
"""
from __future__ import annotations

import numpy as np

from drivebench.world.lanes import LaneTable


def first_connector(lanes, path) -> int | None:
    """Index in `path` of its first junction connector, or None."""
    return next((i for i, u in enumerate(path) if lanes[u].kind == "connector" and lanes[u].junction), None)


def lane_samples(table: LaneTable, uid: int) -> tuple[np.ndarray, np.ndarray]:
    """The lane's centre-line samples (about 1 m apart) and their arc lengths."""
    a, n = int(table.offset[uid]), int(table.count[uid])
    return table.xy[a:a + n], table.s[a:a + n]


def locate(table: LaneTable, path: list[int] | tuple[int, ...], point: np.ndarray,
           reach: float = 2.5) -> tuple[int, float] | None:
    """(index in `path`, arc length) of the lane of the path whose centre passes within `reach` of
    `point` (where two consecutive lanes do, the one it lies inside of, not past the end of), or None."""
    found = {uid: (s, abs(lat)) for uid, s, lat, _ in table.project(np.asarray(point, float), radius=reach + 1.0,
                                                                    candidates=np.asarray(path))}
    hits = [(k, found[uid][0]) for k, uid in enumerate(path) if uid in found and found[uid][1] < reach]
    inside = [(k, s) for k, s in hits if 0.0 < s < float(table.length[path[k]])]
    return (inside or hits or [None])[0]


def arc_between(table: LaneTable, path: list[int] | tuple[int, ...], start: tuple[int, float],
                end: tuple[int, float]) -> float:
    """Arc length [m] along the path from (index, s) `start` to `end` (negative when end is behind)."""
    (k0, s0), (k1, s1) = start, end
    lengths = [float(table.length[u]) for u in path]
    return sum(lengths[min(k0, k1):max(k0, k1)]) * (1 if k1 >= k0 else -1) - s0 + s1


def meeting_point(table: LaneTable, a: int, b: int, within: float) -> tuple[float, float] | None:
    """(s on a, s on b) where lane a's centre line first comes within `within` of lane b's (the
    nearest sample of b there), or None if it never does: for two connectors of one junction, where
    their paths start to conflict (a crossing, or the start of a merge)."""
    xa, sa = lane_samples(table, a)
    xb, sb = lane_samples(table, b)
    d = np.linalg.norm(xa[:, None, :] - xb[None, :, :], axis=2)
    close = np.flatnonzero(d.min(1) < within)
    if not len(close):
        return None
    i = int(close[0])
    return float(sa[i]), float(sb[int(np.argmin(d[i]))])
