"""Regenerate routes/scenarios.json, the leaderboard-1.0 scenario file of every town (deterministic).

    python routes/make_scenarios.py

Trigger points where each Longest6 type makes sense, from each town's geometry:
- Scenario1 (control loss): every road lane of 45 m or more, 25 % along it;
- Scenario3 (a walker from behind a parked car): the kerb-side lane of every urban road of 45 m or
  more, 45 % along it;
- junction approaches, 20 m before the stop line of every road lane of 30 m or more into a
  signalised junction (Scenario4 on urban roads, 7, 8, 9) or a stop-controlled one (Scenario4 on
  urban roads, 10), with the other approaches' start poses as `other_actors` (left, right, front:
  as the ego sees them), 25 m before their own stop lines. A junction type is placed only where
  the approach its adversary comes from exists (Scenario8: front; Scenario9: left; 7 and 10:
  left or right; drivebench/world/scenario_vehicles.py).
A route meets a trigger by the leaderboard's rule (drivebench/routing/scenario_match.py).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from drivebench.routing.scenario_file import Pose, ScenarioTrigger, write_scenarios  # noqa: E402
from drivebench.routing.suites import ROUTES_DIR  # noqa: E402
from drivebench.world.geometry import wrap_angle  # noqa: E402
from drivebench.world.scenario_vehicles import ADVERSARY_SIDES  # noqa: E402
from drivebench.world.towns import TOWN_NAMES, load_town  # noqa: E402

CONTROL_LOSS_MIN, CONTROL_LOSS_AT = 45.0, 0.25      # [m], fraction of the lane
CROSSING_MIN, CROSSING_AT = 45.0, 0.45
APPROACH_MIN, APPROACH_BEFORE = 30.0, 20.0          # [m]
OTHER_ACTOR_BEFORE = 25.0                           # [m] before their stop line
JUNCTION_TYPES = {"signal": ("Scenario7", "Scenario8", "Scenario9"), "stop": ("Scenario10",)}


def pose_on(lane, s: float) -> Pose:
    p = lane.geom.position(s, 0.0)
    return Pose(float(p[0]), float(p[1]), float(np.degrees(lane.geom.heading_at(s))))


def road_kind(town, lane) -> str:
    a, b = lane.road
    return next(r.kind for r in town.spec.roads if {r.a, r.b} == {a, b})


def other_actors(town, junction, lane) -> dict[str, tuple[Pose, ...]]:
    """The other approaches' start poses, by where they come from as the ego sees them."""
    ego_arm = next(a for a in junction.arms if lane.uid in a.lanes_in)
    sides: dict[str, list[Pose]] = {"left": [], "right": [], "front": []}
    for arm in junction.arms:
        if arm is ego_arm or not arm.lanes_in:
            continue
        delta = float(wrap_angle(arm.angle - ego_arm.angle))
        side = "front" if abs(delta) > np.radians(135) else ("right" if delta > 0 else "left")
        other = town.lanes[arm.lanes_in[-1]]  # the kerb-side lane
        sides[side].append(pose_on(other, max(other.length - OTHER_ACTOR_BEFORE, 0.0)))
    return {k: tuple(v) for k, v in sides.items() if v}


def town_triggers(town) -> list[ScenarioTrigger]:
    out = []
    for lane in town.lanes:
        if lane.kind != "road":
            continue
        kind, length = road_kind(town, lane), lane.length
        if length >= CONTROL_LOSS_MIN:
            out.append(ScenarioTrigger(town.name, "Scenario1", pose_on(lane, CONTROL_LOSS_AT * length)))
        if kind == "urban" and lane.right is None and length >= CROSSING_MIN:
            out.append(ScenarioTrigger(town.name, "Scenario3", pose_on(lane, CROSSING_AT * length)))
        junction = town.junctions[lane.road[1]]
        if junction.control not in JUNCTION_TYPES or length < APPROACH_MIN:
            continue
        at = pose_on(lane, length - APPROACH_BEFORE)
        if kind == "urban":
            out.append(ScenarioTrigger(town.name, "Scenario4", at))
        actors = other_actors(town, junction, lane)
        out += [ScenarioTrigger(town.name, t, at, actors) for t in JUNCTION_TYPES[junction.control]
                if any(side in actors for side in ADVERSARY_SIDES[t])]
    return out


def main() -> None:
    triggers = []
    for name in TOWN_NAMES:
        found = town_triggers(load_town(name))
        counts = {t: sum(1 for x in found if x.type == t) for t in sorted({x.type for x in found})}
        print(f"{name}: {len(found)} triggers " + ", ".join(f"{t} {n}" for t, n in counts.items()))
        triggers += found
    write_scenarios(ROUTES_DIR / "scenarios.json", triggers)
    print(f"wrote {ROUTES_DIR / 'scenarios.json'}")


if __name__ == "__main__":
    main()
