"""The junction scenarios' adversary: a car from another approach that crosses the ego's path
without giving way (Scenario7, 8, 9, 10).

Signals here use split phasing (one green approach at a time, `signals.py`), so no two
conflicting movements ever have green together: the adversary of every signalised type therefore
enters on its red, from the side the type names as the ego sees it (CARLA's):
- Scenario7: from the left or the right, through the junction while the ego goes straight;
- Scenario8: from the front (oncoming) while the ego turns left;
- Scenario9: from the left, into the exit the ego turns right into;
- Scenario10 (stop signs): from the left or the right, without stopping, whatever the ego does.
Of the connectors of that approach's lanes it takes the one whose centre line meets the ego's connector (a
straight one when there is a choice). It is paced as CARLA's SyncArrival does: its speed is set so that it reaches the conflict point when the ego would at the
ego's current speed (but no faster than each lane's limit) (within half to 1.3 times its cruise speed) until it is 6 m from it, so a driver that watches can
wait and one that does not is hit. It brakes for a car standing in its way, not for a moving one.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivebench.world.ego import EgoState
from drivebench.world.lane_paths import arc_between, first_connector, locate, meeting_point
from drivebench.world.town_model import Town
from drivebench.world.traffic import NPC, Traffic

ADVERSARY_SIDES = {"Scenario7": ("left", "right"), "Scenario8": ("front",), "Scenario9": ("left",),
                   "Scenario10": ("left", "right")}
CONFLICT_DISTANCE = 2.5   # [m] between centre lines: the paths meet
SYNC_UNTIL = 6.0          # [m] before the conflict point the adversary stops adapting its speed
PACE_ACCEL = 4.0          # [m/s^2] the most its speed changes while it is paced
ARRIVE_AHEAD = 0.3        # [s] it aims to be at the conflict point this much before the ego: in its way


@dataclass(frozen=True)
class CrossingPlan:
    """Where the adversary comes from and where its path meets the ego's."""
    side: str
    approach: int             # its road lane into the junction
    connector: int            # its path through the junction
    s_conflict: float         # [m] on its connector, where it meets the ego's
    ego_approach: int         # the ego's road lane into the junction
    ego_connector: int
    ego_s_conflict: float     # [m] on the ego's connector


def plan_crossing(town: Town, kind: str, path: tuple[int, ...],
                  other_actors: tuple[tuple[str, float, float, float], ...],
                  rng: np.random.Generator) -> CrossingPlan | None:
    """The adversary's approach and connector for a scenario met on the ego's lane `path`, or None
    when no approach on the type's sides has a connector that meets the ego's."""
    lanes, table = town.lanes, town.table
    k = first_connector(lanes, path)
    if not k:
        return None
    ego_approach, ego_connector = path[k - 1], path[k]
    sides = list(ADVERSARY_SIDES[kind])
    sides = [sides[i] for i in rng.permutation(len(sides))]
    for side in sides:
        for name, x, y, heading in other_actors:
            if name != side:
                continue
            found = [f for f in table.project(np.array([x, y]), heading, radius=3.0, max_angle=np.radians(30))
                     if lanes[f[0]].kind == "road"]
            if not found:
                continue
            options = []
            for approach in same_way_lanes(town, found[0][0]):
                for c in lanes[approach].successors:
                    meet = meeting_point(table, c, ego_connector, CONFLICT_DISTANCE)
                    if lanes[c].junction == lanes[ego_connector].junction and meet is not None:
                        (s_c, s_e) = meet
                        options.append((lanes[c].turn != "straight", s_c,
                                        CrossingPlan(side, approach, c, s_c, ego_approach, ego_connector, s_e)))
            if options:
                return min(options, key=lambda o: o[:2])[2]
    return None


def same_way_lanes(town: Town, uid: int) -> list[int]:
    """A lane and its neighbours in the same direction (a scenario pose names the kerb-side one)."""
    out, lane = [uid], town.lanes[uid]
    while lane.left is not None:
        out.append(lane.left)
        lane = town.lanes[lane.left]
    return out


class CrossingVehicle:
    """One junction scenario's adversary, from its trigger until it has entered the junction."""

    def __init__(self, town: Town, plan: CrossingPlan, path: tuple[int, ...], cruise: float) -> None:
        self.town, self.plan, self.path, self.cruise = town, plan, path, cruise
        self.npc: NPC | None = None

    def ego_distance(self, ego: EgoState) -> float:
        """[m] along the ego's lanes to the conflict point (inf when the ego is off them)."""
        at = locate(self.town.table, self.path, ego.position, reach=3.0)
        if at is None:
            return np.inf
        end = (self.path.index(self.plan.ego_connector), self.plan.ego_s_conflict)
        return arc_between(self.town.table, self.path, at, end)

    def ego_past_junction(self, ego: EgoState) -> bool:
        """The ego is on a lane after its connector, or off its lanes."""
        at = locate(self.town.table, self.path, ego.position, reach=3.0)
        return at is None or at[0] > self.path.index(self.plan.ego_connector)

    def own_distance(self, npc: NPC) -> float:
        """[m] from the adversary to the conflict point along its approach and connector."""
        p = self.plan
        if npc.lane == p.approach:
            return float(self.town.table.length[p.approach]) - npc.s + p.s_conflict
        return p.s_conflict - npc.s if npc.lane == p.connector else -np.inf

    def eta(self, ego: EgoState) -> float:
        """[s] until the ego reaches the conflict point, keeping its speed but no faster than each
        lane's limit (it slows for a turn)."""
        table, lanes = self.town.table, self.town.lanes
        at = locate(table, self.path, ego.position, reach=3.0)
        if at is None:
            return np.inf
        end_k = self.path.index(self.plan.ego_connector)
        if at[0] > end_k:
            return 0.0
        time, (k, s) = 0.0, at
        while k <= end_k:
            stop = self.plan.ego_s_conflict if k == end_k else float(table.length[self.path[k]])
            time += max(stop - s, 0.0) / max(min(ego.speed, lanes[self.path[k]].speed_limit), 1.0)
            k, s = k + 1, 0.0
        return time

    def start(self, traffic: Traffic, ego: EgoState) -> NPC | None:
        """Spawn the adversary where it will meet the ego; clears the approach's queue for it."""
        p, lanes = self.plan, self.town.lanes
        length = float(self.town.table.length[p.approach])
        s = float(np.clip(length + p.s_conflict - self.cruise * (self.eta(ego) - ARRIVE_AHEAD), 5.0, length - 2.0))
        traffic.clear({p.approach, *lanes[p.approach].successors})
        self.npc = traffic.add_scripted(p.approach, s, self.cruise, [p.connector])
        return self.npc

    def pace(self, ego: EgoState, dt: float) -> None:
        """SyncArrival: until it is SYNC_UNTIL from the conflict point, its speed is steered (at most
        PACE_ACCEL per second) so that it gets there when the ego does at the ego's current speed."""
        npc = self.npc
        if npc is None or not npc.scripted or self.own_distance(npc) < SYNC_UNTIL:
            return
        want = float(np.clip(self.own_distance(npc) / max(self.eta(ego) - ARRIVE_AHEAD, 0.1), 0.5 * self.cruise, 1.3 * self.cruise))
        npc.speed += float(np.clip(want - npc.speed, -PACE_ACCEL * dt, PACE_ACCEL * dt))
        npc.target_speed = npc.speed
