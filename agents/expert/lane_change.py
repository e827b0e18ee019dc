"""Lane changes along the route, and how the expert merges: it matches its speed to a gap in the
target lane and changes into it, instead of stopping at the route's change point for a gap.

The route planner changes lanes 15 m into a road; on a CARLA-like highway the target lane's stream
leaves no gap at that point, and a car that stops there to wait for one waits for ever (or is
rear-ended). The lane the route leaves runs beside the route to the end of the road, and a
same-direction neighbour lane is not "outside the route lanes" (scoring), so the expert keeps to it,
slows to let the car beside or behind it in the target lane pass, and changes behind it. Only at the
end of the road does it stop and wait.

Geometry: the lanes of one road run side by side, so a lane beside the route is the route shifted
sideways by the lane's offset from it, and a car is in that lane when its offset from the route is
that shift.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from drivebench.routing.planner import DenseRoute
from drivebench.world.town_model import Town

MERGE_FRONT_GAP = 2.0       # [m] bumper to bumper to the car ahead in the target lane, plus 0.2 s of our speed
MERGE_REAR_GAP = 5.0        # [m] to the car behind in the target lane, at least ...
STANDING_REAR_GAP = 2.0     # [m] ... or this to one standing still (a queue: route 28 seed 0 waited for ever) ...
STANDING = 0.5              # [m/s] ... below this speed
MERGE_REAR_HEADWAY = 0.5    # [s] ... and this headway (it then brakes to its own 0.8 s: CARLA-like traffic), and ...
MERGE_CLOSING_TIME = 3.5    # [s] ... it must not close that gap within this
PASS_MARGIN = 2.0           # [m/s] below the speed of a car we let pass (or drop behind)
MERGE_DEC = 3.0             # [m/s^2] at most while merging: below the 4 m/s^2 at which CARLA-like traffic rear-ends us
MERGE_TIME = 2.5            # [s] of our speed (at least MERGE_LENGTH) to move into the target lane after waiting
MERGE_LENGTH = 15.0         # [m]
LATE_MARGIN = 10.0          # [m] before the road's end we stop and wait for a gap ...
LATER_CHANGE_ROOM = 30.0    # [m] ... and this much earlier per further change on the road (its gap and merge):
                            # a late first change of two left no room for the second (route 28 seed 1)
COMMITTED = 1.0             # [m] sideways towards the target lane: the change has begun, no turning back
LANE_MATCH = 1.3            # [m] a car is in a lane when its centre is this close to the lane's centre line
MAX_ANGLE = np.radians(30)  # ... and it drives that lane's way
CUT_IN_SPEED = 0.5          # [m/s] sideways: a car this fast towards the target lane that will be in it within
                            # MERGE_TIME counts as in it (route 28 seed 1: a car from the lane beyond moved in with us)


@dataclass(frozen=True)
class LaneChange:
    """Where the route moves to a neighbour lane."""

    index: int        # first route point on the target lane
    from_lane: int
    target: int
    last: int         # last route point on the same road: the lanes run side by side up to here
    later: int = 0    # further changes the route makes on this road after this one (each needs room)


@dataclass(frozen=True)
class LaneCar:
    along: float      # [m] route index of its centre
    speed: float      # [m/s]
    length: float     # [m]


@dataclass(frozen=True)
class Merge:
    """What to do about a lane change this step."""

    go: bool                    # the gap beside us is free: follow the route into the target lane
    target_speed: float | None  # [m/s] while we wait: let the car beside or behind pass, or drop behind one
    stop_at: float              # [m] along the route from us: where we stop if no gap has come by then


def find_lane_change(route: DenseRoute, town: Town, start: int, horizon: int) -> LaneChange | None:
    """The route's first change to a neighbour lane in [start, start + horizon) (route indices)."""
    lanes = route.lane_of_point
    for k in range(max(start, 1), min(start + horizon, len(lanes))):
        before, uid = town.lanes[int(lanes[k - 1])], int(lanes[k])
        if uid in (before.left, before.right):
            last = k
            while last + 1 < len(lanes) and town.lanes[int(lanes[last + 1])].road == before.road:
                last += 1
            later = int(np.count_nonzero(lanes[k + 1:last + 1] != lanes[k:last]))
            return LaneChange(k, before.uid, uid, last, later)
    return None


def lane_offsets(route: DenseRoute, town: Town, change: LaneChange, lane: int) -> np.ndarray:
    """(M,) sideways offset [m, left +] from each route point to the centre of `lane`, a lane of the
    change's road, measured on that road (the route's blend from one lane into the other included);
    before the road, the offset where it begins (the feeders beside ours are taken to run as the
    road's lanes do); after the road, 0 (not used: we stop before its end)."""
    start = change.index
    while start > 0 and int(route.lane_of_point[start - 1]) == change.from_lane:
        start -= 1
    geom = town.lanes[lane].geom
    out = np.zeros(len(route.points))
    for k in range(start, change.last + 1):
        out[k] = -float(geom.local_coordinates(route.points[k])[1])
    out[:start] = out[start]
    return out


def shifted_route(route: DenseRoute, offsets: np.ndarray) -> DenseRoute:
    """The route with its points moved sideways by `offsets` (left +): the path along a neighbour lane."""
    normal = np.stack([-np.sin(route.headings), np.cos(route.headings)], 1)
    return replace(route, points=route.points + offsets[:, None] * normal)


def merge_offsets(route: DenseRoute, change: LaneChange, stay: np.ndarray, into: np.ndarray, start: int,
                  end: int) -> np.ndarray:
    """Offsets (left +) of the path that leaves our lane at route index `start` and blends into the
    target lane by `end`, then keeps to the target lane (where the route changes lanes again further
    on, the path stays in the target lane)."""
    k = np.arange(len(route.points))
    ramp = np.clip((k - start) / max(end - start, 1), 0.0, 1.0)
    ramp = ramp * ramp * (3.0 - 2.0 * ramp)   # smoothstep: no kink where it begins and ends
    on_target = np.where((k >= change.index) & (route.lane_of_point != change.target), into, 0.0)
    return (1.0 - ramp) * stay + ramp * on_target


def cars_in_lane(route: DenseRoute, offsets: np.ndarray, lo: int, hi: int, xy: np.ndarray, heading: np.ndarray,
                 speed: np.ndarray, length: np.ndarray) -> list[LaneCar]:
    """Vehicles whose centre lies `offsets` beside the route (within LANE_MATCH) between route points
    lo and hi, driving its way, or that are changing into that lane and will be in it within
    MERGE_TIME; placed along the route."""
    lo, hi = max(lo, 0), min(hi, len(route.points))
    if len(xy) == 0 or hi - lo < 2:
        return []
    pts, hds, off = route.points[lo:hi], route.headings[lo:hi], offsets[lo:hi]
    d = np.linalg.norm(xy[:, None, :] - pts[None], axis=2)
    k = d.argmin(1)
    rel = xy - pts[k]
    tangent = np.stack([np.cos(hds[k]), np.sin(hds[k])], 1)
    normal = np.stack([-tangent[:, 1], tangent[:, 0]], 1)
    lateral, ahead = (rel * normal).sum(1), (rel * tangent).sum(1)
    aligned = np.cos(heading - hds[k]) > np.cos(MAX_ANGLE)
    sideways = speed * np.sin(heading - hds[k])          # [m/s], left +: a lane change under way
    moving_in = (np.abs(sideways) > CUT_IN_SPEED) & (np.abs(lateral + sideways * MERGE_TIME - off[k]) < LANE_MATCH)
    inside = aligned & ((np.abs(lateral - off[k]) < LANE_MATCH) | moving_in) & (np.abs(ahead) < 2.0)
    return [LaneCar(float(lo + k[i] + ahead[i]), float(speed[i]), float(length[i])) for i in np.flatnonzero(inside)]


def rear_gap_ok(gap: float, rear_speed: float, speed: float) -> bool:
    """Whether a car `gap` metres behind us in the target lane lets us in: far enough for its headway,
    and not closing it within MERGE_CLOSING_TIME."""
    closing = rear_speed - speed
    least = MERGE_REAR_GAP if rear_speed > STANDING else STANDING_REAR_GAP   # in front of a standing car
    return gap >= max(least, MERGE_REAR_HEADWAY * rear_speed) and not (
        closing > 0 and gap < MERGE_CLOSING_TIME * closing)


def merge(change: LaneChange, cars: list[LaneCar], progress: int, speed: float, cruise: float,
          ego_length: float, speed_soon: float | None = None) -> Merge:
    """Go when the target lane is free beside us (room to the car ahead, the car behind far enough);
    otherwise keep our lane, let the car beside or behind pass, drop behind one ahead (or pass it if it is
    much slower than our `cruise` speed, the lane's), and stop before the road's end. The car behind
    is judged against `speed_soon` (our speed after the NPCs' reaction time, if we are braking)."""
    front_edge, rear_edge = progress + ego_length / 2, progress - ego_length / 2
    ahead = [c for c in cars if c.along > progress]
    behind = [c for c in cars if c.along <= progress]
    front = min(ahead, key=lambda c: c.along) if ahead else None
    rear = max(behind, key=lambda c: c.along) if behind else None
    front_ok = front is None or front.along - front.length / 2 - front_edge >= MERGE_FRONT_GAP + 0.2 * speed
    rear_ok = rear is None or rear_gap_ok(rear_edge - rear.along - rear.length / 2, rear.speed,
                                          speed if speed_soon is None else min(speed, speed_soon))
    # LATE_MARGIN before the road's end (and room for the later changes); when that point is already
    # too close to stop at comfortably (a second change right after a late first one), as far as the
    # road allows: a full brake at highway speed gets us rear-ended (route 28 seed 1)
    comfortable = min(speed ** 2 / (2 * MERGE_DEC), change.last - progress - ego_length / 2)
    stop_at = float(max(change.last - LATE_MARGIN - change.later * LATER_CHANGE_ROOM - progress, comfortable))
    if front_ok and rear_ok:
        return Merge(True, None, stop_at)
    targets = []   # a gap that opens by PASS_MARGIN a second already opens by itself
    if not rear_ok and rear.speed > speed - PASS_MARGIN:    # behind or beside, not falling back: let it pass
        targets.append(rear.speed - PASS_MARGIN)
    if not front_ok and cruise - PASS_MARGIN <= front.speed <= speed + PASS_MARGIN:
        targets.append(front.speed - PASS_MARGIN)   # ahead or beside, neither pulling away nor much slower
        #                                             than we would drive (that one we pass): drop behind it
    target = max(min(targets), 0.0) if targets else None
    return Merge(False, target, stop_at)


def merge_accel(target_speed: float, speed: float) -> float:
    """[m/s^2] the cap while we wait for a gap: slow towards the target speed, never harder than
    MERGE_DEC, and never speed up (a car we let pass is faster than that target already)."""
    return float(np.clip(target_speed - speed, -MERGE_DEC, 0.0))


def sideways_towards(route: DenseRoute, from_offsets: np.ndarray, target_offsets: np.ndarray, progress: int,
                     position: np.ndarray) -> float:
    """[m] how far the ego has moved from the from lane's centre towards the target lane's."""
    k = min(progress, len(route.points) - 1)
    h = route.headings[k]
    lateral = float((position - route.points[k]) @ np.array([-np.sin(h), np.cos(h)]))
    return float((lateral - from_offsets[k]) * np.sign(target_offsets[k] - from_offsets[k]))
