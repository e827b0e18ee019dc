"""Pedestrians: walk along sidewalks, cross at crosswalks (on their signal), a few mid-block.

Each walker follows straight legs; positions advance as one numpy update per
tick and only a walker that finishes a leg runs Python to pick the next one.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivebench.world.geometry import point_segment_distance
from drivebench.world.town_model import SIDEWALK_WIDTH, Town

WALKER_SIZE = 0.6    # [m] footprint side
WALKER_HEIGHT = 1.8  # [m]
SIDEWALK, WAITING, CROSSING, HIDDEN = 0, 1, 2, 3  # HIDDEN: a scenario's walker, standing until it is sent


@dataclass(frozen=True)
class WalkerConfig:
    count: int = 40              # walkers kept near the ego
    spawn_radius: float = 70.0   # [m]
    retire_radius: float = 95.0  # [m]
    cross_probability: float = 0.6     # at a sidewalk end with a crosswalk
    midblock_probability: float = 0.08  # a new sidewalk leg ends in a mid-block crossing
    speed_range: tuple[float, float] = (1.0, 1.6)  # [m/s]


class Walkers:
    """All pedestrians of one world, as arrays (one row per walker)."""

    def __init__(self, town: Town, rng: np.random.Generator, config: WalkerConfig, first_id: int = 5000) -> None:
        self.town, self.rng, self.config = town, rng, config
        self.next_id = first_id
        self.ids = np.zeros(0, dtype=int)
        self.p0 = np.zeros((0, 2)); self.p1 = np.zeros((0, 2))
        self.t = np.zeros(0); self.length = np.zeros(0); self.speed = np.zeros(0)
        self.mode = np.zeros(0, dtype=int)
        self.sidewalk = np.zeros(0, dtype=int)   # sidewalk of the leg (or the one it goes to)
        self.toward_end = np.zeros(0, dtype=bool)
        self.crosswalk = np.full(0, -1)
        self.hit = np.zeros(0, dtype=bool)       # struck by the ego: stands still
        self.scripted = np.zeros(0, dtype=bool)  # a scenario's walker on its crossing: no pausing, no retiring
        self.paused_for = np.zeros(0)            # [s] a vehicle has stood in its way
        sw = town.sidewalks
        self.sw_start = np.array([s.start for s in sw]).reshape(-1, 2)
        self.sw_end = np.array([s.end for s in sw]).reshape(-1, 2)

    @property
    def positions(self) -> np.ndarray:
        f = np.clip(self.t / np.maximum(self.length, 1e-6), 0, 1)[:, None]
        return self.p0 + (self.p1 - self.p0) * f

    @property
    def headings(self) -> np.ndarray:
        d = self.p1 - self.p0
        return np.arctan2(d[:, 1], d[:, 0])

    @property
    def walking(self) -> np.ndarray:
        """Who moved on its leg the last step: not waiting, hidden, struck or giving way to a vehicle."""
        return (self.mode != WAITING) & (self.mode != HIDDEN) & ~self.hit & (self.paused_for == 0.0)

    @property
    def on_road(self) -> np.ndarray:
        return self.mode == CROSSING

    def _append(self, p0, p1, mode, sidewalk, toward_end, crosswalk=-1, speed: float | None = None,
                scripted: bool = False) -> None:
        self.ids = np.append(self.ids, self.next_id); self.next_id += 1
        self.p0 = np.vstack([self.p0, p0]); self.p1 = np.vstack([self.p1, p1])
        self.t = np.append(self.t, 0.0); self.length = np.append(self.length, np.linalg.norm(np.subtract(p1, p0)))
        self.speed = np.append(self.speed, self.rng.uniform(*self.config.speed_range) if speed is None else speed)
        self.scripted = np.append(self.scripted, scripted)
        self.mode = np.append(self.mode, mode); self.sidewalk = np.append(self.sidewalk, sidewalk)
        self.toward_end = np.append(self.toward_end, toward_end); self.crosswalk = np.append(self.crosswalk, crosswalk)
        self.hit = np.append(self.hit, False)
        self.paused_for = np.append(self.paused_for, 0.0)

    def _keep(self, mask: np.ndarray) -> None:
        for name in ("ids", "p0", "p1", "t", "length", "speed", "mode", "sidewalk", "toward_end", "crosswalk", "hit",
                     "paused_for", "scripted"):
            setattr(self, name, getattr(self, name)[mask])

    def populate(self, ego_xy: np.ndarray) -> None:
        cfg = self.config
        if len(self.ids):  # far walkers leave; so do walkers struck by the ego
            near = np.linalg.norm(self.positions - ego_xy, axis=1) <= cfg.retire_radius
            self._keep((near | self.scripted) & ~self.hit)
        if len(self.sw_start) == 0:
            return
        mid = (self.sw_start + self.sw_end) / 2
        half = np.linalg.norm(self.sw_end - self.sw_start, axis=1) / 2
        near = np.flatnonzero(np.linalg.norm(mid - ego_xy, axis=1) - half < cfg.spawn_radius)
        tries = 0
        while len(self.ids) < cfg.count and len(near) and tries < 4 * cfg.count:
            tries += 1
            k = int(near[self.rng.integers(len(near))])
            f = self.rng.uniform(0.05, 0.95)
            p = self.sw_start[k] + (self.sw_end[k] - self.sw_start[k]) * f
            if np.linalg.norm(p - ego_xy) > cfg.spawn_radius:
                continue
            p = p + self._lateral_jitter(k)
            toward_end = bool(self.rng.random() < 0.5)
            self._append(p, self._sidewalk_target(k, toward_end, p), SIDEWALK, k, toward_end)

    def _lateral_jitter(self, k: int) -> np.ndarray:
        d = self.sw_end[k] - self.sw_start[k]
        n = np.array([-d[1], d[0]]) / max(np.linalg.norm(d), 1e-6)
        return n * self.rng.uniform(-0.3, 0.3) * SIDEWALK_WIDTH

    def _sidewalk_target(self, k: int, toward_end: bool, p: np.ndarray) -> np.ndarray:
        end = self.sw_end[k] if toward_end else self.sw_start[k]
        if self.rng.random() < self.config.midblock_probability and self.town.sidewalks[k].opposite is not None:
            f = self.rng.uniform(0.3, 0.7)  # stop part-way: a mid-block crossing follows
            return p + (end - p) * f
        return end + self._lateral_jitter(k) * 0.5

    def step(self, dt: float, crossing_allowed, road_clear, paused: np.ndarray | None = None) -> None:
        """Advance walkers by dt [s].

        crossing_allowed(crosswalk_id): their signal lets walkers cross; road_clear(point): no
        vehicle near a mid-block crossing point; paused: walkers a vehicle stands in front of."""
        if len(self.ids) == 0:
            return
        moving = (self.mode != WAITING) & (self.mode != HIDDEN) & ~self.hit
        if paused is not None:
            paused = paused & ~self.scripted  # a scenario's walker does not give way: that is the hazard
            moving &= ~paused
            self.paused_for = np.where(paused, self.paused_for + dt, 0.0)
            for i in np.flatnonzero(self.paused_for > 2.0):  # give way: walk back to where it came from
                here = self.positions[i].copy()
                self.p1[i], self.p0[i] = self.p0[i].copy(), here
                self.t[i], self.length[i] = 0.0, float(np.linalg.norm(self.p1[i] - here))
                self.paused_for[i] = 0.0
                self.sidewalk[i] = self.nearest_sidewalk(self.p1[i])
        self.t = np.where(moving, self.t + self.speed * dt, self.t)
        for i in np.flatnonzero(((self.t >= self.length) & (self.mode != HIDDEN)) | (self.mode == WAITING)):
            self.scripted[i] = False  # a scenario's walker that has crossed walks on like the others
            self._next_leg(int(i), crossing_allowed, road_clear)

    def add_hidden(self, at: np.ndarray, to: np.ndarray, far_sidewalk: int, speed: float) -> int:
        """A scenario's walker standing at `at` until `send` makes it cross to `to` (then on along
        `far_sidewalk`); returns its id."""
        self._append(np.asarray(at, float), np.asarray(to, float), HIDDEN, far_sidewalk, False, speed=speed,
                     scripted=True)
        return int(self.ids[-1])

    def send(self, walker_id: int) -> None:
        """Start a hidden walker's crossing."""
        i = np.flatnonzero(self.ids == walker_id)
        if len(i) and self.mode[i[0]] == HIDDEN:
            self.mode[i[0]] = CROSSING

    def nearest_sidewalk(self, point: np.ndarray) -> int:
        return int(np.argmin(point_segment_distance(point[None], self.sw_start, self.sw_end)[0]))

    def blocked_by(self, centres: np.ndarray, headings: np.ndarray, half_lengths: np.ndarray,
                   half_widths: np.ndarray, probe: float = 0.8, margin: float = 0.4) -> np.ndarray:
        """Crossing walkers whose next `probe` metres would enter a vehicle's footprint."""
        out = np.zeros(len(self.ids), dtype=bool)
        crossing = np.flatnonzero(self.mode == CROSSING)
        if len(centres) == 0 or len(crossing) == 0:
            return out
        d = self.p1[crossing] - self.p0[crossing]
        u = d / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-6)
        tip = self.positions[crossing] + probe * u                    # (C, 2)
        rel = tip[:, None, :] - centres[None]                          # (C, V, 2)
        c, s = np.cos(headings)[None], np.sin(headings)[None]
        along = rel[..., 0] * c + rel[..., 1] * s
        lat = -rel[..., 0] * s + rel[..., 1] * c
        inside = (np.abs(along) < half_lengths[None] + margin) & (np.abs(lat) < half_widths[None] + margin)
        out[crossing] = inside.any(1)
        return out

    def _next_leg(self, i: int, crossing_allowed, road_clear) -> None:
        town = self.town
        here = self.positions[i]
        k = int(self.sidewalk[i])
        sw = town.sidewalks[k]
        if self.mode[i] == CROSSING:  # arrived on the other side: walk on along that sidewalk
            toward_end = bool(self.rng.random() < 0.5)
            self._set_leg(i, here, self._sidewalk_target(k, toward_end, here), SIDEWALK, k, toward_end)
            return
        at_end = np.linalg.norm(here - (self.sw_end[k] if self.toward_end[i] else self.sw_start[k])) < 1.5
        if self.mode[i] == WAITING:
            if self.crosswalk[i] < 0:  # waiting to cross mid-block
                self.mode[i] = SIDEWALK
                self.t[i] = self.length[i]
                self._next_leg(i, crossing_allowed, road_clear)
            elif crossing_allowed(int(self.crosswalk[i])):
                self._start_crossing(i, here, int(self.crosswalk[i]))
            return
        cw = sw.crosswalk_end if self.toward_end[i] else sw.crosswalk_start
        if at_end and cw is not None and self.rng.random() < self.config.cross_probability:
            self.mode[i], self.crosswalk[i] = WAITING, cw
            return
        if not at_end and sw.opposite is not None:  # a mid-block crossing, once the road is clear
            if not road_clear(here):
                self.mode[i] = WAITING
                self.crosswalk[i] = -1
                return
            o = sw.opposite
            d = self.sw_end[o] - self.sw_start[o]
            f = np.clip(np.dot(here - self.sw_start[o], d) / max(np.dot(d, d), 1e-6), 0, 1)
            self._set_leg(i, here, self.sw_start[o] + d * f, CROSSING, o, bool(self.rng.random() < 0.5))
            return
        toward_end = not bool(self.toward_end[i])  # turn back along the same sidewalk
        self._set_leg(i, here, self._sidewalk_target(k, toward_end, here), SIDEWALK, k, toward_end)

    def _start_crossing(self, i: int, here: np.ndarray, cw: int) -> None:
        a, b = (np.array(p) for p in self.town.crosswalks[cw].walk)
        far = b if np.linalg.norm(here - a) < np.linalg.norm(here - b) else a
        k = self.nearest_sidewalk(far)  # the sidewalk on the far side
        self._set_leg(i, here, far, CROSSING, k, bool(self.rng.random() < 0.5), cw)

    def _set_leg(self, i, p0, p1, mode, sidewalk, toward_end, crosswalk=-1) -> None:
        self.p0[i], self.p1[i] = p0, p1
        self.t[i], self.length[i] = 0.0, float(np.linalg.norm(np.subtract(p1, p0)))
        self.mode[i], self.sidewalk[i], self.toward_end[i], self.crosswalk[i] = mode, sidewalk, toward_end, crosswalk
