"""Label-corrected view shifts (`drivebench collect --view-shift`): recovery data from states the
expert never drove.

A cloned policy that only ever saw the lane centre has no label for coming back to it, and the
steering bursts of `--recovery perturb` teach it little (docs/results.md, session 28: both teachers
barely steer back once out of their lane). This simulator can render every sensor from any pose,
so beside each kept frame the collector renders a second view from a pose shifted sideways by up
to MAX_LATERAL and turned by up to MAX_YAW, and re-expresses the frame's labels there: the future
waypoints are where the ego actually drove, seen from the shifted pose, so they lead back to the
driven line; the target point, the BEV semantics and the object boxes are taken from that pose too.

The frame itself is unchanged (an archive with views holds the frames of one without, bit for bit,
plus the views); training draws the shifted view of a frame with probability `--view-shift P`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivebench.world.geometry import to_local

PREFIX = "shifted_"     # archive keys of a frame's shifted view: shifted_rgb, ..., shifted_waypoints
SHIFT_KEY = "view_shift"  # (N, 2): the view's lateral offset [m, left positive] and yaw [rad, left positive]


@dataclass(frozen=True)
class ViewShift:
    """How far the views are shifted: uniform in +-max_lateral metres and +-max_yaw degrees."""
    max_lateral: float = 1.5
    max_yaw: float = 10.0

    def draw(self, rng: np.random.Generator) -> np.ndarray:
        """One view's (lateral [m], yaw [rad])."""
        return np.array([rng.uniform(-self.max_lateral, self.max_lateral),
                         np.radians(rng.uniform(-self.max_yaw, self.max_yaw))], np.float64)


def shift_rng(route_seed: int) -> np.random.Generator:
    """The route's own stream of shifts: drawn apart from the recovery bursts, so a collection with
    views drives and keeps exactly the frames of one without."""
    return np.random.default_rng([route_seed, 0x5417F])


def shifted_pose(x: float, y: float, heading: float, shift: np.ndarray) -> tuple[np.ndarray, float]:
    """The world pose ((x, y), heading) `shift` (lateral, yaw) away from the ego's: moved to its left
    by `lateral` metres (right when negative), then turned by `yaw`."""
    lateral, yaw = float(shift[0]), float(shift[1])
    left = np.array([-np.sin(heading), np.cos(heading)])
    return np.array([x, y]) + lateral * left, heading + yaw


def waypoints_seen_from(ahead: np.ndarray, pose: tuple[np.ndarray, float]) -> np.ndarray:
    """World points `ahead` (the ego's future positions) in the frame of `pose` (x forward, y left)."""
    return to_local(ahead, pose[0], pose[1]).astype(np.float32)
