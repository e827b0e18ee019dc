"""CARLA leaderboard 1.0 scenario files: read and write, with errors that name file, town and field.

{"available_scenarios": [{"Town01": [{"scenario_type": "Scenario3",
  "available_event_configurations": [{"transform": {"x": "..", "y": "..", "z": "..", "yaw": "..",
  "pitch": ".."}, "other_actors": {"left": [transform, ...], "right": [...], "front": [...]}}]}]}]}

Values are strings, as in the real files. Coordinates are drivebench's (x east, y north, yaw [deg]
counter-clockwise), as in the route files.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path

from drivebench.routing.route_file import RouteFileError

# the types the real Longest6 uses (../shared/reference/scenarios.md)
SCENARIO_TYPES = ("Scenario1", "Scenario3", "Scenario4", "Scenario7", "Scenario8", "Scenario9", "Scenario10")
ACTOR_SIDES = ("left", "right", "front")


@dataclass(frozen=True)
class Pose:
    x: float
    y: float
    yaw: float          # [deg]
    z: float = 0.0


@dataclass(frozen=True)
class ScenarioTrigger:
    """One available event configuration of one scenario type in one town."""
    town: str
    type: str                                           # one of SCENARIO_TYPES
    pose: Pose                                          # where the route must pass, and which way
    other_actors: dict[str, tuple[Pose, ...]] = field(default_factory=dict, compare=False)


def _pose(data: object, where: str) -> Pose:
    if not isinstance(data, dict):
        raise RouteFileError(f"{where}: expected a transform object with x, y, yaw")
    try:
        return Pose(float(data["x"]), float(data["y"]), float(data.get("yaw", 0.0)), float(data.get("z", 0.0)))
    except KeyError as err:
        raise RouteFileError(f"{where}: missing field {err.args[0]!r}") from err
    except (TypeError, ValueError) as err:
        raise RouteFileError(f"{where}: x, y, z and yaw must be numbers ({err})") from err


def read_scenarios(path: str | Path) -> list[ScenarioTrigger]:
    """Every trigger of every town in a scenario file."""
    path = Path(path)
    if not path.exists():
        raise RouteFileError(f"{path}: no such scenario file; regenerate it with `python routes/make_scenarios.py`")
    try:
        data = json.loads(path.read_text())
    except json.JSONDecodeError as err:
        raise RouteFileError(f"{path}: not valid JSON ({err.msg} at line {err.lineno})") from err
    if not isinstance(data, dict) or not isinstance(data.get("available_scenarios"), list):
        raise RouteFileError(f"{path}: expected an object with a list 'available_scenarios'")
    out = []
    for entry in data["available_scenarios"]:
        if not isinstance(entry, dict):
            raise RouteFileError(f"{path}: each 'available_scenarios' entry maps town names to scenario lists")
        for town, scenarios in entry.items():
            for k, sc in enumerate(scenarios):
                where = f"{path}: {town} scenario #{k}"
                kind = sc.get("scenario_type") if isinstance(sc, dict) else None
                if kind not in SCENARIO_TYPES:
                    raise RouteFileError(f"{where}: scenario_type {kind!r}; expected one of {', '.join(SCENARIO_TYPES)}")
                for j, conf in enumerate(sc.get("available_event_configurations", [])):
                    at = f"{where} ({kind}) configuration #{j}"
                    actors = {}
                    for side, poses in (conf.get("other_actors") or {}).items():
                        if side not in ACTOR_SIDES:
                            raise RouteFileError(f"{at}: other_actors side {side!r}; expected {', '.join(ACTOR_SIDES)}")
                        actors[side] = tuple(_pose(p, f"{at} other_actors.{side}[{i}]") for i, p in enumerate(poses))
                    out.append(ScenarioTrigger(town, kind, _pose(conf.get("transform"), f"{at} transform"), actors))
    return out


def _pose_json(p: Pose) -> dict:
    return {"x": f"{p.x:.3f}", "y": f"{p.y:.3f}", "z": f"{p.z:.3f}", "yaw": f"{p.yaw:.3f}", "pitch": "0.000"}


def write_scenarios(path: str | Path, triggers: list[ScenarioTrigger]) -> None:
    """Write triggers grouped by town and type, in the leaderboard's layout (atomic)."""
    towns: dict[str, dict[str, list]] = {}
    for t in triggers:
        conf = {"transform": _pose_json(t.pose)}
        if t.other_actors:
            conf["other_actors"] = {side: [_pose_json(p) for p in poses] for side, poses in t.other_actors.items()}
        towns.setdefault(t.town, {}).setdefault(t.type, []).append(conf)
    data = {"available_scenarios": [{town: [{"scenario_type": kind, "available_event_configurations": confs}
                                            for kind, confs in types.items()]} for town, types in towns.items()]}
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(data, indent=2) + "\n")
    os.replace(tmp, path)
