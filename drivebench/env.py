"""DriveEnv: one route of a suite as a gymnasium environment.

Observations: measurements (speed, position, heading), the next route target
in the ego frame and the plan point before it (`previous_target_point`) and, for privileged agents, a world view (nearby vehicles and
walkers, every light's state). Sensors plug into the same dict. `info["events"]`
carries the step's raw world events; the env scores them with the route's
`RouteCriteria` (`env.criteria`), which own progress, completion and timeout:
`terminated` when the route is completed or failed, `truncated` on its timeout.
"""
from __future__ import annotations

from dataclasses import dataclass

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from drivebench.routing.global_plan import PLANS, plan_indices, previous_target_point
from drivebench.routing.planner import DenseRoute, plan_route
from drivebench.routing.route_file import RouteSpec
from drivebench.routing.suites import load_suite, scenario_file, select_routes
from drivebench.routing.scenario_file import ScenarioTrigger, read_scenarios
from drivebench.routing.scenario_match import match_scenarios
from drivebench.scoring.criteria import RouteCriteria
from drivebench.sensors.bev import BevSpec, histogram
from drivebench.sensors.camera import SKY_DEPTH, CameraSpec, render
from drivebench.sensors.labels import OBJECT_COLUMNS, Pose, bev_semantics, ego_pose, object_list
from drivebench.sensors.lidar import LidarSpec, cast
from drivebench.sensors.rig import SENSORS
from drivebench.sensors.scene import scene_boxes
from drivebench.world.ego import Control
from drivebench.world.geometry import to_local
from drivebench.world.towns import load_town
from drivebench.world.actor_tables import VEHICLE_COLUMNS, WALKER_COLUMNS
from drivebench.world.signals import LIGHT_CODES
from drivebench.world.scenario_director import ScenarioEvent
from drivebench.world.world import World, WorldConfig

MAX_VEHICLES = 64      # rows of the privileged vehicle table
MAX_WALKERS = 64
MAX_LIGHTS = 128
VIEW_RADIUS = 80.0     # [m] of the privileged view
TARGET_MIN_DISTANCE = 4.0  # [m] a target closer than this is skipped (TransFuser's RoutePlanner(4.0, 50.0))
LEGACY_TARGET_MIN_DISTANCE = 7.5  # [m] what datasets collected before the option existed used
TARGET_PLAN = "leaderboard"   # the points the target is taken from (routing/global_plan.py)
LEGACY_TARGET_PLAN = "route"  # the route file's waypoints: data and networks made before the option


def recorded_target_rule(meta: dict) -> float:
    """The target_min_distance a dataset's collect.json, a checkpoint's data or a run.json records;
    one from before the option existed used 7.5 m."""
    return float(meta.get("target_min_distance", LEGACY_TARGET_MIN_DISTANCE))


def recorded_target_plan(meta: dict) -> str:
    """The target_plan a dataset's collect.json, a checkpoint's data or a run.json records; one from
    before the option existed took its targets from the route file's waypoints."""
    return str(meta.get("target_plan", LEGACY_TARGET_PLAN))




@dataclass(frozen=True)
class EnvOptions:
    privileged: bool = True          # include the privileged world view in observations
    world: WorldConfig = WorldConfig()
    sensors: tuple[str, ...] = ()    # any of SENSORS; an agent's sensors() decides (cheap agents pay nothing)
    camera: CameraSpec = CameraSpec()  # image size, field of view, mounting
    lidar: LidarSpec = LidarSpec()     # channels, columns, range, mounting
    bev: BevSpec = BevSpec()           # the histogram's grid (and the BEV labels')
    scenarios: tuple[ScenarioTrigger, ...] = ()  # a scenario file's triggers; the route's are matched per seed
    target_min_distance: float = TARGET_MIN_DISTANCE  # [m] the `measurements` option: route points closer are skipped
    target_plan: str = TARGET_PLAN   # the `measurements` option: leaderboard | route (routing/global_plan.py)

    def __post_init__(self) -> None:
        unknown = set(self.sensors) - set(SENSORS)
        if unknown:
            raise ValueError(f"unknown sensor(s) {sorted(unknown)}; expected some of {SENSORS}")
        if self.target_plan not in PLANS:
            raise ValueError(f"target_plan {self.target_plan!r}: expected one of {', '.join(PLANS)}")


def _box(shape, low=-1e6, high=1e6) -> spaces.Box:
    return spaces.Box(low=low, high=high, shape=shape, dtype=np.float32)


class DriveEnv(gym.Env):
    """Closed-loop driving of one route; action = (steer, throttle, brake), CARLA ranges."""

    metadata = {"render_modes": []}

    def __init__(self, route: RouteSpec, seed: int = 0, options: EnvOptions = EnvOptions()) -> None:
        self.route, self.options, self.base_seed = route, options, seed
        self.town = load_town(route.town)
        self.dense: DenseRoute = plan_route(self.town, route.waypoints, name=f"route {route.id}")
        self.plan_index = plan_indices(self.dense, self.town, options.target_plan, np.asarray(route.waypoints))
        self.plan_points = self.dense.points[self.plan_index]   # the agent's global plan (world points)
        self.action_space = spaces.Box(np.array([-1, 0, 0], np.float32), np.array([1, 1, 1], np.float32))
        obs = {"speed": _box((1,), 0.0, 100.0), "position": _box((2,)),
               "heading": _box((1,), -np.pi, np.pi), "target_point": _box((2,)),
               "previous_target_point": _box((2,))}
        if options.privileged:
            obs["privileged"] = spaces.Dict({
                "vehicles": _box((MAX_VEHICLES, len(VEHICLE_COLUMNS))),
                "vehicle_count": spaces.Box(0, MAX_VEHICLES, (1,), np.int32),
                "walkers": _box((MAX_WALKERS, len(WALKER_COLUMNS))),
                "walker_count": spaces.Box(0, MAX_WALKERS, (1,), np.int32),
                "lights": spaces.Box(0, 3, (MAX_LIGHTS,), np.int8)})
        cam, bev = options.camera, options.bev
        h, w = cam.height, cam.crop
        self.max_lidar_points = options.lidar.channels * options.lidar.columns  # one hit per ray at most
        sensor_spaces = {
            "rgb": spaces.Box(0, 255, (h, w, 3), np.uint8),
            "depth": spaces.Box(0.0, SKY_DEPTH, (h, w), np.float32),
            "semantics": spaces.Box(0, 6, (h, w), np.uint8),
            "lidar": _box((self.max_lidar_points, 3)),
            "bev": spaces.Box(0.0, 1.0, (3, *bev.size), np.float32),
            "bev_semantics": spaces.Box(0, 2, bev.size, np.uint8),
            "objects": _box((MAX_VEHICLES + MAX_WALKERS, len(OBJECT_COLUMNS))),
        }
        for name in options.sensors:
            obs[name] = sensor_spaces[name]
            if name in ("lidar", "objects"):
                obs[f"{name}_count"] = spaces.Box(0, sensor_spaces[name].shape[0], (1,), np.int32)
        self.observation_space = spaces.Dict(obs)
        self.world: World | None = None
        self.criteria: RouteCriteria | None = None  # the route's scoring, made anew by reset()
        self.last_events = None  # the last step's StepEvents
        self.ended = False       # terminated or truncated: step() needs a reset() first
        self.steps = 0

    # -- gymnasium API ---------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if options:
            raise ValueError(f"reset(options=...) takes no options, got {sorted(options)}; the route is chosen "
                             "by make_env(suite, route=...) and the world by its seed")
        world_seed = self.base_seed if seed is None else seed
        self.met = match_scenarios(self.dense, self.town, list(self.options.scenarios), self.route.id, world_seed)
        self.world = World(self.town, world_seed, self.options.world, self._scenario_events())
        p, h = self.dense.points[0], self.dense.headings[0]
        self.world.reset(float(p[0]), float(p[1]), float(h))
        self.criteria = RouteCriteria(self.dense, self.route.length, self.options.world.substeps)
        self.last_events = None
        self.steps = 0
        self.ended = False
        return self._observe(), {"route_id": self.route.id, "town": self.route.town, "seed": world_seed}

    def step(self, action):
        if self.world is None:
            raise RuntimeError("call reset() before step()")
        if self.ended:
            raise RuntimeError("the episode has ended (terminated or truncated); call reset() before step()")
        control = as_control(action)
        if not control.is_finite():
            raise ValueError(f"non-finite control {control}: the agent produced NaN or inf")
        clipped, out_of_range = control.clipped()
        before = self.criteria.completion.distance
        events = self.world.step(clipped)
        self.steps += 1
        self.last_events = events
        infractions = self.criteria.update(events)
        truncated = self.criteria.timed_out
        terminated = self.criteria.done and not truncated
        if terminated or truncated:
            infractions += self.end_route()
            self.ended = True
        info = {"events": events, "control": clipped, "clipped": out_of_range, "infractions": infractions,
                "route_completion": self.criteria.completion.percentage}
        reward = self.criteria.completion.distance - before  # [m] of route completed in this step
        return self._observe(), float(reward), bool(terminated), bool(truncated), info

    def _scenario_events(self) -> tuple[ScenarioEvent, ...]:
        """The route's matched scenarios as the world sees them: a pose on a lane, the lanes the route
        takes from there (to two lanes past the next junction) and the other approaches' poses."""
        events = []
        for k, m in enumerate(self.met):
            p = m.trigger.pose
            found = self.town.table.project(np.array([p.x, p.y]), np.radians(p.yaw), radius=3.0,
                                            max_angle=np.radians(30))
            lane, s = (found[0][0], found[0][1]) if found else (int(self.dense.lane_of_point[m.index]), 0.0)
            others = tuple((side, q.x, q.y, float(np.radians(q.yaw)))
                           for side, poses in m.trigger.other_actors.items() for q in poses)
            events.append(ScenarioEvent(k, m.type, (p.x, p.y), float(np.radians(p.yaw)), int(lane), float(s),
                                        self._lanes_from(m.index), others))
        return tuple(events)

    def _lanes_from(self, index: int, count: int = 5) -> tuple[int, ...]:
        """The route's next `count` distinct lanes from dense point `index` on."""
        out: list[int] = []
        for uid in self.dense.lane_of_point[index:]:
            if not out or out[-1] != int(uid):
                out.append(int(uid))
                if len(out) == count:
                    break
        return tuple(out)

    def end_route(self) -> list:
        """Close the route's scoring (end-of-route infractions); the runner calls it when an agent fails."""
        return self.criteria.finish(self.last_events) if self.last_events is not None else []

    @property
    def progress(self) -> int:
        """Index of the last dense route point passed (the leaderboard's route-completion walk)."""
        return self.criteria.completion.progress

    # -- helpers ---------------------------------------------------------------------------
    def sensor_frame(self, names: tuple[str, ...], pose: Pose | None = None) -> dict:
        """Sensors (any of SENSORS, at this env's camera, LiDAR and BEV options) for the current state,
        whatever the env observes each step: a data collector renders only the frames it keeps. With
        `pose` ((x, y), heading in the world), every sensor, label and the target point are taken as if
        the ego stood there (a view shift: the world unchanged, the ego's own box not in it)."""
        unknown = set(names) - set(SENSORS)
        if unknown:
            raise ValueError(f"unknown sensor(s) {sorted(unknown)}; expected some of {SENSORS}")
        return self._sensors(self.target_point(pose).astype(np.float32), set(names), pose)

    def _sensors(self, target_point: np.ndarray, want: set[str] | None = None, pose: Pose | None = None) -> dict:
        """Only the sensors asked for are computed; the scene is gathered once for all of them."""
        want = set(self.options.sensors) if want is None else want
        world, out = self.world, {}
        position, heading = ego_pose(world, pose)
        scene = scene_boxes(world) if want & {"rgb", "depth", "semantics", "lidar", "bev"} else None
        if want & {"rgb", "depth", "semantics"}:
            frame = render(self.options.camera, scene, self.town.name, position, heading, self.route.weather,
                           seed=self.base_seed * 100_003 + self.steps)
            out.update({k: getattr(frame, k) for k in ("rgb", "depth", "semantics") if k in want})
        if want & {"lidar", "bev"}:
            points = cast(self.options.lidar, scene, position, heading)
            if "lidar" in want:
                out["lidar"], out["lidar_count"] = _padded(points, self.max_lidar_points)
            if "bev" in want:
                out["bev"] = histogram(self.options.bev, points, target_point)
        if "bev_semantics" in want:
            out["bev_semantics"] = bev_semantics(world, self.options.bev, pose)
        if "objects" in want:
            out["objects"], out["objects_count"] = _padded(object_list(world, pose=pose), MAX_VEHICLES + MAX_WALKERS)
        return out

    def target_point(self, pose: Pose | None = None) -> np.ndarray:
        """The next point of the agent's global plan ahead (ego frame, or `pose`'s; metres), skipping
        those closer than the target rule's distance."""
        position, heading = ego_pose(self.world, pose)
        return target_point_at(self.dense.points, self.plan_index, self.progress, position, heading,
                               self.options.target_min_distance)

    def previous_target_point(self, pose: Pose | None = None, target: np.ndarray | None = None) -> np.ndarray:
        """The plan point before the target point (ego frame, or `pose`'s; the ego itself when none):
        with the target, the line of route the ego should be on (routing/global_plan.py). `target`: that
        pose's target point, when the caller has it (each observation computes it once)."""
        position, heading = ego_pose(self.world, pose)
        target = self.target_point(pose) if target is None else target
        return previous_target_point(self.plan_points, target, position, heading)

    def _observe(self) -> dict:
        ego = self.world.ego
        target = self.target_point()
        obs = {"speed": np.array([ego.speed], np.float32), "position": ego.position.astype(np.float32),
               "heading": np.array([ego.heading], np.float32), "target_point": target.astype(np.float32),
               "previous_target_point": self.previous_target_point(target=target).astype(np.float32)}
        if self.options.sensors:
            obs.update(self._sensors(obs["target_point"]))
        if self.options.privileged:
            near = self.world.actors_near(VIEW_RADIUS)
            veh, nv = _padded(near["vehicles"], MAX_VEHICLES)
            wal, nw = _padded(near["walkers"], MAX_WALKERS)
            lights = np.zeros(MAX_LIGHTS, np.int8)
            for ident, state in self.world.light_states().items():
                lights[ident] = LIGHT_CODES[state]
            obs["privileged"] = {"vehicles": veh, "vehicle_count": nv, "walkers": wal, "walker_count": nw,
                                 "lights": lights}
        return obs


def target_point_at(points: np.ndarray, plan_index: np.ndarray, progress: int, position: np.ndarray,
                    heading: float, min_distance: float = TARGET_MIN_DISTANCE) -> np.ndarray:
    """The agents' target point (ego frame): the first plan point past `progress` at least
    `min_distance` away, the last one otherwise (the route planner of TransFuser's agent). A turn's
    entry point is dropped once the car is within `min_distance` of it, and the target jumps to the
    turn's exit: the larger the distance, the earlier that happens."""
    ahead = [i for i in plan_index if i > progress]
    for i in ahead:
        if np.linalg.norm(points[i] - position) >= min_distance or i == ahead[-1]:
            return to_local(points[i], position, heading)
    return to_local(points[-1], position, heading)


def as_control(action) -> Control:
    """A `Control`, or the action space's array (steer, throttle, brake); anything else is refused."""
    if isinstance(action, Control):
        return action
    if isinstance(action, (dict, str, bytes)) or np.isscalar(action):
        raise ValueError(f"action {action!r}: expected a Control or an array of shape (3,) "
                         "(steer, throttle, brake)")
    try:
        values = np.asarray(action, dtype=float)
    except (TypeError, ValueError) as err:
        raise ValueError(f"action {action!r}: expected numbers (steer, throttle, brake)") from err
    if values.shape != (3,):
        raise ValueError(f"action of shape {values.shape}: expected a Control or an array of shape (3,) "
                         "(steer, throttle, brake)")
    return Control(float(values[0]), float(values[1]), float(values[2]))


def _padded(rows: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray]:
    out = np.zeros((size, rows.shape[1]), np.float32)
    n = min(len(rows), size)
    out[:n] = rows[:n]
    return out, np.array([n], np.int32)


def scenario_triggers(choice: str, suite: str) -> tuple[ScenarioTrigger, ...]:
    """`none`, `suite` (the suite's own scenario file, if it has one) or a scenario file path."""
    path = scenario_file(choice, suite)
    return tuple(read_scenarios(path)) if path else ()


def make_env(suite: str = "mini", route: int | str = 0, seed: int = 0, scenarios: str = "suite",
             **options) -> DriveEnv:
    """The env for one route of a suite (name or XML path). scenarios: suite (default) | none | PATH.json;
    the traffic mode is `world=WorldConfig(traffic_mode=...)` (default carla).
    Options: fields of EnvOptions."""
    if "scenarios" not in options:
        options["scenarios"] = scenario_triggers(scenarios, suite)
    unknown = set(options) - set(EnvOptions.__dataclass_fields__)
    if unknown:
        raise TypeError(f"make_env: unknown option(s) {sorted(unknown)}; "
                        f"known: {sorted(EnvOptions.__dataclass_fields__)}")
    picked = select_routes(load_suite(suite), str(route), source=suite)
    if len(picked) != 1:
        raise ValueError(f"make_env(route={route!r}) picks {len(picked)} routes; an env drives one route id")
    spec = picked[0]
    return DriveEnv(spec, seed, EnvOptions(**options))
