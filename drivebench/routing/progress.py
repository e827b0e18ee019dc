"""Route progress, exactly as the leaderboard's route-completion test walks the route.

Each physics tick (20 Hz) looks at the last passed point and the WINDOW points
after it; the furthest of them whose forward direction the ego has crossed
(positive dot product of ego - point with the point's heading) becomes the last
passed point. So progress advances at most WINDOW metres a tick and never jumps
across a loop of the route.
"""
from __future__ import annotations

import numpy as np

WINDOW = 2  # points searched ahead of the last passed one, per tick


def advance_progress(points: np.ndarray, headings: np.ndarray, progress: int, ego_xy: np.ndarray,
                     ticks: int = 1) -> int:
    """The index of the last passed route point after `ticks` window scans at `ego_xy`."""
    n = len(points)
    for _ in range(ticks):
        hi = min(progress + WINDOW + 1, n)
        rel = ego_xy - points[progress:hi]
        passed = np.flatnonzero(rel[:, 0] * np.cos(headings[progress:hi]) +
                                rel[:, 1] * np.sin(headings[progress:hi]) > 0)
        if len(passed) == 0:
            break
        progress += int(passed[-1])
    return progress
