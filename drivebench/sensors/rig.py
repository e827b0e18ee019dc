"""An agent's declared sensors (its `sensors()` list, as a CARLA agent's) -> the env's sensor options.

Each entry is (id, options). Camera ids (rgb, depth, semantics) share one camera rig; their options
are CameraSpec fields (width, height, fov, crop, mount_x, mount_z, ...). `lidar` takes LidarSpec
fields (channels, columns, range, ...) and `bev` BevSpec fields. `measurements` and `privileged` are
always in the observation (the latter for privileged agents); `measurements` takes
`target_min_distance` [m] (plan points closer than this are skipped for the target point) and
`target_plan` (leaderboard | route: which points; routing/global_plan.py); a learned agent declares
what its training data used. `privileged` takes no options. An unknown id,
an unknown option or conflicting camera options are errors that name the sensor, the option and
what is allowed, raised before any route runs.
"""
from __future__ import annotations

from dataclasses import fields, replace
from typing import Iterable

from drivebench.routing.global_plan import PLANS
from drivebench.sensors.bev import BevSpec
from drivebench.sensors.camera import CameraSpec
from drivebench.sensors.lidar import LidarSpec

CAMERA_IDS = ("rgb", "depth", "semantics")
SENSORS = CAMERA_IDS + ("lidar", "bev", "bev_semantics", "objects")  # what the env can compute
ALWAYS_OBSERVED = ("measurements", "privileged")  # in every observation, nothing to compute
MEASUREMENT_OPTIONS = ("target_min_distance", "target_plan")
SENSOR_IDS = SENSORS + ALWAYS_OBSERVED


def _apply(spec, sensor_id: str, options: dict):
    known = {f.name for f in fields(spec)}
    unknown = set(options) - known
    if unknown:
        raise ValueError(f"sensor {sensor_id!r}: unknown option(s) {sorted(unknown)}; "
                         f"{type(spec).__name__} has {sorted(known)}")
    values = {k: tuple(v) if isinstance(v, list) else v for k, v in options.items()}
    return replace(spec, **values)


def sensor_options(declared: Iterable[tuple[str, dict]]) -> dict:
    """EnvOptions fields (sensors, camera, lidar, bev; target_min_distance and target_plan when declared) for the
    sensors an agent declares."""
    ids: list[str] = []
    camera, lidar, bev = CameraSpec(), LidarSpec(), BevSpec()
    camera_from: tuple[str, dict] | None = None
    measured: dict = {}
    for sensor_id, options in declared:
        if sensor_id not in SENSOR_IDS:
            raise ValueError(f"unknown sensor id {sensor_id!r}; known ids: {', '.join(SENSOR_IDS)}")
        options = dict(options or {})
        if sensor_id == "measurements" and options:
            unknown = set(options) - set(MEASUREMENT_OPTIONS)
            if unknown:
                raise ValueError(f"sensor 'measurements': unknown option(s) {sorted(unknown)}; it takes "
                                 f"{list(MEASUREMENT_OPTIONS)}")
            measured = {k: str(v) if k == "target_plan" else float(v) for k, v in options.items()}
            if measured.get("target_plan", PLANS[0]) not in PLANS:
                raise ValueError(f"sensor 'measurements': target_plan {measured['target_plan']!r}; expected one of "
                                 f"{', '.join(PLANS)}")
            continue
        if sensor_id in ALWAYS_OBSERVED:
            if options:
                raise ValueError(f"sensor {sensor_id!r} takes no options, got {sorted(options)}")
            continue
        ids.append(sensor_id)
        if sensor_id in CAMERA_IDS and options:
            if camera_from is not None and camera_from[1] != options:
                raise ValueError(f"sensor {sensor_id!r}: camera options {options} differ from those of "
                                 f"{camera_from[0]!r} {camera_from[1]}; rgb, depth and semantics share one rig")
            camera, camera_from = _apply(CameraSpec(), sensor_id, options), (sensor_id, options)
        elif sensor_id == "lidar":
            lidar = _apply(LidarSpec(), sensor_id, options)
        elif sensor_id in ("bev", "bev_semantics") and options:
            bev = _apply(BevSpec(), sensor_id, options)
    return {"sensors": tuple(dict.fromkeys(ids)), "camera": camera, "lidar": lidar, "bev": bev, **measured}
