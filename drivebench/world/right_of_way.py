"""When a driver at a yield gate (roundabout entry, ramp merge, flyover) must wait.

One rule for NPC traffic and for the expert, so that both agree on who has the way;
the expert applies it with a named safety margin (`YieldRule.with_margin`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class YieldRule:
    merge_clear: float = 10.0   # [m] the lane merged into must be free of any actor's rear this far from its start
    min_distance: float = 15.0  # [m] priority traffic this close to the merge point always has the way
    gap_time: float = 4.0       # [s] ... and so has priority traffic that reaches it sooner than this

    def with_margin(self, margin: float) -> "YieldRule":
        """The same rule, `margin` metres more cautious in both distances."""
        return YieldRule(self.merge_clear + margin, self.min_distance + margin, self.gap_time)

    def must_yield(self, merge_rears: np.ndarray, priority_distances: np.ndarray,
                   priority_speeds: np.ndarray) -> bool:
        """merge_rears: [m] arc length of each actor's rear on the lane merged into, from its start;
        priority_distances, priority_speeds: [m], [m/s] of each actor approaching the merge point."""
        rears = np.asarray(merge_rears, dtype=float)
        d, v = np.asarray(priority_distances, dtype=float), np.asarray(priority_speeds, dtype=float)
        return bool((rears < self.merge_clear).any() or
                    ((d < self.min_distance) | (d < v * self.gap_time)).any())
