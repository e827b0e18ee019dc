"""Route progress, exactly as the leaderboard's route-completion test walks the route.

A dense point counts as passed when (ego - point) has a positive dot product with
the point's forward direction; only a window of WINDOW points after the last
passed point is searched, so progress cannot jump across a loop of the route.
"""
from __future__ import annotations

import numpy as np

WINDOW = 2  # points searched ahead of the last passed one


def advance_progress(points: np.ndarray, headings: np.ndarray, progress: int, ego_xy: np.ndarray) -> int:
    """The index of the last passed route point after the ego moved to `ego_xy`."""
    n = len(points)
    while progress + 1 < n:
        hi = min(progress + 1 + WINDOW, n)
        rel = ego_xy - points[progress + 1:hi]
        passed = np.flatnonzero(rel[:, 0] * np.cos(headings[progress + 1:hi]) +
                                rel[:, 1] * np.sin(headings[progress + 1:hi]) > 0)
        if len(passed) == 0:
            break
        progress = progress + 1 + int(passed[-1])
    return progress
