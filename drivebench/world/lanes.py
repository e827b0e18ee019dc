"""Lanes: highway-env lane geometry plus a sampled table for fast vectorised queries.

highway-env's `get_closest_lane_index` scans every lane for every vehicle every
tick; here every lane is sampled once into one array and indexed by a uniform
grid, so nearest-lane queries and NPC positions are a few numpy gathers.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from highway_env.road.lane import AbstractLane, LineType

from drivebench.world.geometry import polyline_lengths, resample_polyline, wrap_angle

SAMPLE_SPACING = 1.0  # [m] between lane samples in the table
GRID_CELL = 8.0       # [m] spatial hash cell size


class PolylineLane(AbstractLane):
    """A lane along a dense polyline (junction connectors, ramps); a highway-env lane."""

    def __init__(self, points: np.ndarray, width: float, speed_limit: float,
                 line_types: tuple = (LineType.NONE, LineType.NONE)) -> None:
        self.points = resample_polyline(np.asarray(points, dtype=float), 0.5)
        self.s = polyline_lengths(self.points)
        self.length = float(self.s[-1])
        d = np.diff(self.points, axis=0)
        h = np.arctan2(d[:, 1], d[:, 0])
        self.headings = np.concatenate([h, h[-1:]])
        self.width = width
        self.speed_limit = speed_limit
        self.line_types = list(line_types)
        self.forbidden = False
        self.priority = 0

    def _index(self, longitudinal: float) -> int:
        return int(np.clip(np.searchsorted(self.s, longitudinal) - 1, 0, len(self.s) - 2))

    def position(self, longitudinal: float, lateral: float) -> np.ndarray:
        i = self._index(longitudinal)
        h = self.headings[i]
        base = self.points[i] + (longitudinal - self.s[i]) * np.array([np.cos(h), np.sin(h)])
        return base + lateral * np.array([-np.sin(h), np.cos(h)])

    def heading_at(self, longitudinal: float) -> float:
        return float(self.headings[self._index(longitudinal)])

    def width_at(self, longitudinal: float) -> float:
        return self.width

    def local_coordinates(self, position: np.ndarray) -> tuple[float, float]:
        d = np.linalg.norm(self.points - position, axis=1)
        i = int(min(np.argmin(d), len(self.s) - 2))
        h = self.headings[i]
        rel = np.asarray(position) - self.points[i]
        return (float(self.s[i] + rel[0] * np.cos(h) + rel[1] * np.sin(h)),
                float(-rel[0] * np.sin(h) + rel[1] * np.cos(h)))

    @classmethod
    def from_config(cls, config: dict) -> "PolylineLane":
        return cls(np.array(config["points"]), config["width"], config["speed_limit"])

    def to_config(self) -> dict:
        return {"class_path": "drivebench.world.lanes.PolylineLane",
                "config": {"points": self.points.tolist(), "width": self.width,
                           "speed_limit": self.speed_limit}}


@dataclass
class Lane:
    """One drivable lane of a town with its topology (uid = position in `Town.lanes`)."""

    uid: int
    index: tuple[str, str, int]          # highway-env LaneIndex (from, to, id)
    geom: AbstractLane
    kind: str                            # "road" | "connector" | "ring"
    speed_limit: float                   # [m/s]
    road: tuple[str, str] | None = None  # junction names (a, b) for road lanes
    slot: int = 0                        # 0 = next to the centre line, rising to the kerb
    junction: str | None = None          # for connectors and ring lanes
    turn: str = "straight"               # for connectors: straight | left | right
    successors: list[int] = field(default_factory=list)
    predecessors: list[int] = field(default_factory=list)
    left: int | None = None              # neighbour lanes, same direction
    right: int | None = None
    yield_to: list[int] = field(default_factory=list)  # lanes with priority at this lane's end
    gate: int | None = None              # Gate at this lane's end (stop line), if any
    level: int = 0                       # flyover deck (1, 2): no contact with actors on other levels

    @property
    def length(self) -> float:
        return float(self.geom.length)

    @property
    def width(self) -> float:
        return float(self.geom.width_at(0.0))


class LaneTable:
    """Every lane sampled every ~1 m into flat arrays, with a grid index over samples."""

    def __init__(self, lanes: list[Lane]) -> None:
        xy, hd, ss, owner, offsets, spacing = [], [], [], [], [], []
        start = 0
        for lane in lanes:
            n = max(int(np.ceil(lane.length / SAMPLE_SPACING)), 1) + 1
            s = np.linspace(0.0, lane.length, n)
            pts = np.array([lane.geom.position(si, 0.0) for si in s])
            h = np.array([lane.geom.heading_at(si) for si in s])
            xy.append(pts); hd.append(h); ss.append(s); owner.append(np.full(n, lane.uid))
            offsets.append(start); spacing.append(lane.length / (n - 1))
            start += n
        self.xy = np.concatenate(xy)
        self.heading = np.concatenate(hd)
        self.s = np.concatenate(ss)
        self.owner = np.concatenate(owner)
        self.offset = np.array(offsets)
        self.count = np.array([len(a) for a in ss])
        self.spacing = np.array(spacing)
        self.length = np.array([lane.length for lane in lanes])
        self.width = np.array([lane.width for lane in lanes])
        self.origin = self.xy.min(0) - GRID_CELL
        cells = np.floor((self.xy - self.origin) / GRID_CELL).astype(int)
        self.grid: dict[tuple[int, int], np.ndarray] = {}
        order = np.lexsort((cells[:, 1], cells[:, 0]))
        keys, first = np.unique(cells[order], axis=0, return_index=True)
        bounds = list(first) + [len(order)]
        for k, key in enumerate(keys):
            self.grid[(int(key[0]), int(key[1]))] = order[bounds[k]:bounds[k + 1]]

    def pose(self, uid: np.ndarray, s: np.ndarray, r: np.ndarray | float = 0.0
             ) -> tuple[np.ndarray, np.ndarray]:
        """Positions (N, 2) and headings (N,) at arc length s, lateral offset r (left +)."""
        uid = np.asarray(uid, dtype=int)
        f = np.clip(np.asarray(s, dtype=float), 0.0, self.length[uid]) / self.spacing[uid]
        i0 = np.minimum(np.floor(f).astype(int), self.count[uid] - 2).clip(0)
        t = (f - i0)[:, None]
        a = self.offset[uid] + i0
        b = np.minimum(a + 1, self.offset[uid] + self.count[uid] - 1)
        p = self.xy[a] * (1 - t) + self.xy[b] * t
        h = self.heading[a] + wrap_angle(self.heading[b] - self.heading[a]) * t[:, 0]
        r = np.broadcast_to(np.asarray(r, dtype=float), h.shape)
        p = p + r[:, None] * np.stack([-np.sin(h), np.cos(h)], 1)
        return p, h

    def samples_near(self, point: np.ndarray, radius: float) -> np.ndarray:
        """Indices of samples in the grid cells within `radius` of a point."""
        lo = np.floor((point - radius - self.origin) / GRID_CELL).astype(int)
        hi = np.floor((point + radius - self.origin) / GRID_CELL).astype(int)
        found = [self.grid[(i, j)] for i in range(lo[0], hi[0] + 1) for j in range(lo[1], hi[1] + 1)
                 if (i, j) in self.grid]
        return np.concatenate(found) if found else np.zeros(0, dtype=int)

    def project(self, point: np.ndarray, heading: float | None = None, radius: float = 6.0,
                max_angle: float = np.pi, candidates: np.ndarray | None = None
                ) -> list[tuple[int, float, float, float]]:
        """Lanes near a point as (uid, s, lateral r, |angle|) sorted by distance, one per lane.

        `max_angle` drops lanes whose direction differs from `heading` by more.
        """
        idx = self.samples_near(point, radius)
        if candidates is not None and len(idx):
            idx = idx[np.isin(self.owner[idx], candidates)]
        if len(idx) == 0:
            return []
        d = np.linalg.norm(self.xy[idx] - point, axis=1)
        keep = d <= radius + SAMPLE_SPACING
        if heading is not None:
            ang = np.abs(wrap_angle(self.heading[idx] - heading))
            keep &= ang <= max_angle
        idx, d = idx[keep], d[keep]
        if len(idx) == 0:
            return []
        order = np.lexsort((d, self.owner[idx]))
        idx, d = idx[order], d[order]
        first = np.concatenate([[True], self.owner[idx][1:] != self.owner[idx][:-1]])
        out = []
        for k in np.flatnonzero(first):
            i = idx[k]
            h = self.heading[i]
            rel = point - self.xy[i]
            along = rel[0] * np.cos(h) + rel[1] * np.sin(h)
            lat = -rel[0] * np.sin(h) + rel[1] * np.cos(h)
            uid = int(self.owner[i])
            s = float(np.clip(self.s[i] + along, 0.0, self.length[uid]))
            ang = float(abs(wrap_angle(h - heading))) if heading is not None else 0.0
            out.append((uid, s, float(lat), ang))
        out.sort(key=lambda t: abs(t[2]))
        return out
