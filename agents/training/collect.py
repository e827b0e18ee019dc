"""`drivebench collect`: the expert drives a suite with every sensor on at a model preset's input
size and keeps a frame every 1/hz seconds (2 Hz, as TransFuser collects), with its labels.

Each route is one job, run in its own process, written atomically (frames.py); `--resume` skips
routes already written, so a killed collection continues where it stopped, and the same seed
gives the same frames (world seeds derive from (seed, route) as in `drivebench evaluate`).

Recovery data (`--recovery perturb`, the default): an expert that never leaves the lane centre
teaches a cloned policy nothing about coming back. So every 6-12 s of a route the executed
control gets a 0.5-1.0 s burst of steering noise (a held offset, std 0.25 of full lock; the expert
is not told), and the frames after it show the expert steering back. A frame is kept only if
neither it nor its 2 s label window lies in a burst, so every label is the expert's own driving.

View shifts (`--view-shift`, view_shift.py): beside each kept frame, every sensor and label again
from a pose up to 1.5 m to a side and 10 degrees turned, its waypoints the driven ones seen from
there; the frames themselves are those of a collection without views.

DAgger data (`--driver CKPT`, agents/training/dagger.py): a learned agent drives instead, the expert
rides along and labels every kept frame with its plan on that state, and takes over where the
driver leaves its lane or stands stuck.
"""
from __future__ import annotations

import json
import multiprocessing as mp
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Iterator

import numpy as np
import pandas as pd

from agents.driving.oracle import expert_plan
from agents.expert import ExpertAgent
from agents.models.config import load_preset
from agents.driving.inputs import sensor_specs
from agents.training.dagger import Takeover, check_driver_sensors, driver_agent
from agents.training.frames import (COMMANDS, MEASUREMENTS, WAYPOINT_DT, WAYPOINTS, Frame, future_positions,
                                    future_waypoints, stack_frames, steps_between_frames, write_archive)
from agents.training.view_shift import ViewShift, shift_rng, shifted_pose, waypoints_seen_from
from drivebench.agent import RoutePlan
from drivebench.code_version import code_commit
from drivebench.environment import environment
from drivebench.env import (TARGET_MIN_DISTANCE, TARGET_PLAN, DriveEnv, EnvOptions, recorded_target_plan,
                            recorded_target_rule, scenario_triggers)
from drivebench.routing.global_plan import PLANS
from drivebench.routing.route_file import RouteSpec
from drivebench.routing.scenario_match import next_manoeuvre
from drivebench.routing.suites import load_suite, select_routes, suite_path
from drivebench.runner.jobs import Job, file_digest, make_jobs
from drivebench.runner.progress import RunProgress
from drivebench.world.ego import Control
from drivebench.world.contact_models import BEFORE_CONTACT_MODELS, CONTACT_MODELS, DEFAULT_CONTACT_MODEL
from drivebench.world.ego import BEFORE_EGO_MODELS, DEFAULT_EGO_MODEL, EGO_MODELS
from drivebench.world.geometry import to_local
from drivebench.world.world import WorldConfig

SENSORS = ("rgb", "depth", "semantics", "bev", "bev_semantics", "objects")
DRIVER_SENSORS = ("rgb", "bev", "lidar")   # what a learned driver observes every step (agents/driving/agent.py)
CONFIG_FILE, INDEX_FILE = "collect.json", "index.parquet"
SAME_DATASET_KEYS = ("suite_digest", "preset", "hz", "seed", "recovery", "scenarios", "traffic", "contact_model",
                     "ego_model", "target_min_distance", "target_plan", "driver_sha256", "takeover", "view_shift")
COMMAND_LOOKAHEAD = 30      # [m] a junction this close ahead sets the route command


class CollectError(ValueError):
    """A problem with the collection's settings or folder, for the user to fix."""


@dataclass(frozen=True)
class CollectConfig:
    suite: str = "training"
    out: str = "data/training"
    preset: str = "compact"           # model preset whose input sizes the sensors use
    workers: int = 1
    hz: float = 2.0                   # kept frames per second
    resume: bool = False
    routes: str | None = None
    seed: int = 0
    recovery: str = "perturb"         # perturb | none
    scenarios: str = "suite"
    traffic: str = "carla"
    contact_model: str = DEFAULT_CONTACT_MODEL  # the ego against what it touches (world/contact_models.py)
    ego_model: str = DEFAULT_EGO_MODEL  # how far a steer command turns the ego (world/ego.py)
    max_steps: int | None = None      # cap on agent steps per route (tests, smoke runs)
    target_min_distance: float = TARGET_MIN_DISTANCE  # [m] the target point rule of the frames (7.5: older data)
    target_plan: str = TARGET_PLAN    # leaderboard | route (older data): the points targets are taken from
    executor: str = "local"           # local (a process pool) | ray (a Ray task per route)
    address: str | None = None        # the Ray cluster to join; None: a local Ray with `workers` CPUs
    driver: str | None = None         # a learned agent's checkpoint that drives (DAgger); the expert labels
    takeover: float = 2.5             # [m] from its route beyond which the expert takes over from the driver
    view_shift: bool = False          # also keep each frame's view from a shifted pose (view_shift.py)

    def __post_init__(self) -> None:
        if self.recovery not in ("perturb", "none"):
            raise CollectError(f"--recovery {self.recovery!r}: choose perturb or none")
        if not 0 < self.hz <= 10:
            raise CollectError(f"--hz {self.hz!r}: expected a rate in (0, 10] (the agent runs at 10 Hz)")
        if not isinstance(self.workers, int) or self.workers < 1:
            raise CollectError(f"--workers {self.workers!r}: expected an integer >= 1")
        if not self.target_min_distance > 0:
            raise CollectError(f"--target-min-distance {self.target_min_distance!r}: expected metres > 0")
        if self.target_plan not in PLANS:
            raise CollectError(f"--target-plan {self.target_plan!r}: choose one of {', '.join(PLANS)}")
        if self.executor not in ("local", "ray"):
            raise CollectError(f"--executor {self.executor!r}: choose local or ray")
        if self.contact_model not in CONTACT_MODELS:
            raise CollectError(f"--contact-model {self.contact_model!r}: choose one of {', '.join(CONTACT_MODELS)}")
        if self.ego_model not in EGO_MODELS:
            raise CollectError(f"--ego-model {self.ego_model!r}: choose one of {', '.join(EGO_MODELS)}")
        if self.driver is not None and self.recovery != "none":
            raise CollectError("--driver: the driver makes its own errors; pass --recovery none (no bursts)")
        if self.driver is not None and not Path(self.driver).exists():
            raise CollectError(f"--driver {self.driver}: no such checkpoint (a .safetensors from drivebench train)")
        if self.view_shift and self.driver is not None:
            raise CollectError("--view-shift with --driver: a driver's labels are the expert's plan on the driver's "
                               "state, which a shifted view does not have; collect views with the expert driving")
        if not self.takeover > 0:
            raise CollectError(f"--takeover {self.takeover!r}: expected metres > 0")


def preset_sensors(preset: str) -> dict:
    """EnvOptions camera and BEV fields at the preset's input sizes (the teacher's)."""
    camera, bev = sensor_specs(load_preset(preset, "transfuser"))
    return {"camera": camera, "bev": bev}


@dataclass
class BurstSchedule:
    """Steering-noise bursts of the recovery episodes, drawn per route from its seed."""
    rng: np.random.Generator
    next_start: float = 0.0
    until: float = -1.0
    offset: float = 0.0

    def __post_init__(self) -> None:
        self.next_start = float(self.rng.uniform(6.0, 12.0))

    def steer(self, t: float) -> float:
        """The steering offset at time t (0 outside bursts)."""
        if t >= self.next_start:
            self.until = t + float(self.rng.uniform(0.5, 1.0))
            self.offset = float(np.clip(self.rng.normal(0.0, 0.25), -0.5, 0.5))
            self.next_start = self.until + float(self.rng.uniform(6.0, 12.0))
        return self.offset if t < self.until else 0.0


def route_command(env: DriveEnv) -> int:
    """CARLA's route command: the turn at a junction within COMMAND_LOOKAHEAD metres, else lane follow."""
    k = env.progress
    turn = next_manoeuvre(env.dense, env.town, k)
    lanes = env.dense.lane_of_point[k:k + COMMAND_LOOKAHEAD]
    near = any(env.town.lanes[int(u)].kind == "connector" for u in lanes)
    return COMMANDS[turn] if near and turn in COMMANDS else COMMANDS["follow"]


def collect_route(job: Job, cfg: CollectConfig, out: Path) -> dict:
    """Drive one route with the expert and write its archive; returns its metadata."""
    wall0 = time.perf_counter()
    sensors = preset_sensors(cfg.preset)
    driver = driver_agent(cfg.driver) if cfg.driver else None   # checked once, by collect()
    env = DriveEnv(job.route, job.seed, EnvOptions(privileged=True, scenarios=scenario_triggers(cfg.scenarios, cfg.suite),
                                                   world=WorldConfig.named(cfg.traffic, cfg.contact_model, cfg.ego_model),
                                                   target_min_distance=cfg.target_min_distance,
                                                   target_plan=cfg.target_plan,
                                                   sensors=DRIVER_SENSORS if driver is not None else (), **sensors))
    agent = ExpertAgent()
    obs, _ = env.reset(seed=job.seed)
    plan = RoutePlan(job.route.id, job.route.town, env.route.waypoints, env.dense, env.options.world.ego)
    agent.reset(plan)
    if driver is not None:
        driver.reset(plan)
    takeover = Takeover(cfg.takeover)
    every = steps_between_frames(cfg.hz)
    per_label = int(round(WAYPOINT_DT / env.options.world.agent_dt))
    bursts = BurstSchedule(np.random.default_rng([job.seed, 0xB0257])) if cfg.recovery == "perturb" else None
    views = (ViewShift(), shift_rng(job.seed)) if cfg.view_shift else None
    poses, perturbed, expert_drove, frames, plans = [], [], [], [], []
    step, done, truncated, infractions = 0, False, False, []
    while not (done or truncated) and (cfg.max_steps is None or step < cfg.max_steps):
        e = env.world.ego
        poses.append((e.x, e.y, e.heading))
        control = agent.act(obs)
        offset = bursts.steer(env.world.time) if bursts is not None else 0.0
        perturbed.append(offset != 0.0)
        if step % every == 0 and offset == 0.0:
            m = [e.speed, e.x, e.y, e.heading, *obs["target_point"], route_command(env), control.steer,
                 control.throttle, control.brake, float(control.brake > 0.1)]
            frames.append(Frame(step, env.sensor_frame(SENSORS), np.array(m, np.float32)))
            if views is not None:
                shift = views[0].draw(views[1])
                pose = shifted_pose(e.x, e.y, e.heading, shift)
                frames[-1].view = {**env.sensor_frame(SENSORS, pose), "target": env.target_point(pose)}
                frames[-1].shift = shift
            if driver is not None:          # the label of a driver's state: the expert's plan on it
                plans.append(to_local(expert_plan(agent, e.speed), np.array([e.x, e.y]), e.heading))
        executed = Control(float(np.clip(control.steer + offset, -1, 1)), control.throttle, control.brake)
        if driver is not None:
            own = driver.act(obs)
            goes = control.brake == 0.0 and control.throttle > 0.0
            offset_m = env.dense.lateral_offset(np.array([e.x, e.y]), env.progress)
            expert_drove.append(takeover.expert_drives(env.world.time, offset_m, e.speed, goes,
                                                       env.options.world.agent_dt))
            executed = executed if expert_drove[-1] else own
        obs, _, done, truncated, info = env.step(executed)
        infractions += [i.key for i in info["infractions"]]
        step += 1
    e = env.world.ego
    poses.append((e.x, e.y, e.heading))
    poses_arr, burst = np.array(poses), np.array(perturbed + [False])
    if driver is not None:              # every frame is the driver's state, labelled by the expert's plan
        kept, labels = frames, [planned.astype(np.float32) for planned in plans]
    else:
        kept, labels, view_labels = [], [], []
        for f in frames:
            wps = future_waypoints(poses_arr, f.step, per_label)
            if wps is not None and not burst[f.step:f.step + WAYPOINTS * per_label + 1].any():
                kept.append(f)
                labels.append(wps)
                if f.view is not None:      # the same driven positions, seen from the shifted pose
                    x, y, h = poses_arr[f.step]
                    view_labels.append(waypoints_seen_from(future_positions(poses_arr, f.step, per_label),
                                                           shifted_pose(x, y, h, f.shift)))
    meta = {"route": job.route.id, "town": job.route.town, "weather": job.route.weather.weather, "daylight": job.route.weather.daylight,
            "seed": job.seed,
            "frames": len(kept), "steps": step, "driven_s": round(env.world.time, 2),
            "route_completion": round(env.criteria.completion.percentage, 3), "infractions": infractions,
            "bursts": burst_intervals(burst), "wall_s": round(time.perf_counter() - wall0, 2)}
    if driver is not None:
        meta["takeovers"] = burst_intervals(np.array(expert_drove, bool))
    if kept:
        write_archive(out / "routes" / f"route_{job.route.id}.npz",
                      stack_frames(kept, labels, view_labels if cfg.view_shift else None), meta)
    else:
        write_archive(out / "routes" / f"route_{job.route.id}.npz", {"step": np.zeros(0, np.int32)}, meta)
    return meta


def burst_intervals(perturbed: np.ndarray) -> list[list[int]]:
    """[first, last] agent steps of each run of perturbed steps."""
    edges = np.diff(np.concatenate([[0], perturbed.astype(int), [0]]))
    return [[int(a), int(b) - 1] for a, b in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1))]


def describe(cfg: CollectConfig) -> dict:
    path = suite_path(cfg.suite)
    model = load_preset(cfg.preset, "transfuser")
    return {**asdict(cfg), "suite_file": str(path), "suite_digest": file_digest(path),
            "driver_sha256": file_digest(Path(cfg.driver)) if cfg.driver else None,
            "image_size": list(model.image_size), "bev_size": model.bev_size, "sensors": list(SENSORS),
            "measurements": list(MEASUREMENTS), "waypoints": WAYPOINTS, "waypoint_dt": WAYPOINT_DT,
            "lidar": "BEV histogram at the preset's bev_size (points not kept)",
            "views": asdict(ViewShift()) if cfg.view_shift else None,
            "code": [code_commit()],   # every commit that wrote to the folder (a resume may add one)
            "environment": [environment()]}   # ... and every host (CPU, library versions)


def prepare(cfg: CollectConfig, run: dict) -> Path:
    """The dataset folder, checked: a finished collection is never overwritten, a resumed one has
    the same settings."""
    out = Path(cfg.out)
    existing = out / CONFIG_FILE
    if existing.exists():
        old = json.loads(existing.read_text())
        old["target_min_distance"] = recorded_target_rule(old)
        old["target_plan"] = recorded_target_plan(old)
        old.setdefault("contact_model", BEFORE_CONTACT_MODELS)   # folders from before the contact models
        old.setdefault("ego_model", BEFORE_EGO_MODELS)           # ... and before the ego models
        old.setdefault("driver_sha256", None)                    # ... and before DAgger drivers
        old.setdefault("takeover", CollectConfig.takeover)
        old.setdefault("view_shift", False)                      # ... and before view shifts
        if not cfg.resume:
            raise CollectError(f"{out} already holds a collection ({old.get('suite')}, preset {old.get('preset')}); "
                               "pass --resume to continue it or choose another --out")
        diff = [k for k in SAME_DATASET_KEYS if old.get(k) != run.get(k)]
        if diff:
            raise CollectError(f"{out}: --resume with other settings than the collection there: " +
                               ", ".join(f"{k} {old.get(k)!r} -> {run.get(k)!r}" for k in diff))
        run = {**run, **{key: old.get(key, []) + [c for c in run[key] if c not in old.get(key, [])]
                         for key in ("code", "environment")}}
    out.mkdir(parents=True, exist_ok=True)
    tmp = existing.with_name(CONFIG_FILE + ".tmp")
    tmp.write_text(json.dumps(run, indent=1))
    tmp.replace(existing)
    return out


def write_index(out: Path) -> pd.DataFrame:
    """index.parquet: one row per kept frame of every collected route (route, frame, step, town,
    weather, speed, command, brake flag, box count), rebuilt from the archives' side files and arrays."""
    from agents.training.frames import read_archive
    rows = []
    for side in sorted((out / "routes").glob("route_*.json")):
        if side.name.endswith(".tmp.json"):
            continue
        meta = json.loads(side.read_text())
        if not meta["frames"]:
            continue
        arrays = read_archive(side.with_suffix(".npz"))
        m = arrays["measurements"]
        for i in range(meta["frames"]):
            rows.append({"route": meta["route"], "frame": i, "step": int(arrays["step"][i]), "town": meta["town"],
                         "weather": meta["weather"], "speed": float(m[i, 0]),
                         "command": int(m[i, MEASUREMENTS.index("command")]),
                         "brake_flag": bool(m[i, MEASUREMENTS.index("brake_flag")]),
                         "boxes": int(arrays["box_count"][i]), "file": side.with_suffix(".npz").name})
    frame = pd.DataFrame(rows)
    tmp = out / (INDEX_FILE + ".tmp")
    frame.to_parquet(tmp, index=False)
    tmp.replace(out / INDEX_FILE)
    return frame


def collected_routes(todo: list[Job], cfg: CollectConfig, out: Path) -> Iterator[dict]:
    """collect_route for every job, in this process, a process pool or Ray tasks (`cfg.executor`);
    the route metadata as each finishes. Every route writes its own files, so the order is free."""
    if cfg.executor == "ray":
        from drivebench.runner.ray_executor import ray_map
        yield from ray_map(collect_route, [(j, cfg, out) for j in todo], cfg.address, cfg.workers)
    elif cfg.workers == 1:
        yield from (collect_route(j, cfg, out) for j in todo)
    else:
        # spawn, not fork: the parent may hold threads (torch, a Ray driver) that a forked child deadlocks on
        with ProcessPoolExecutor(cfg.workers, mp_context=mp.get_context("spawn")) as pool:
            for fut in as_completed([pool.submit(collect_route, j, cfg, out) for j in todo]):
                yield fut.result()


def collect(cfg: CollectConfig, progress: bool = True) -> dict:
    """Collect every selected route not yet written; returns the totals."""
    routes: list[RouteSpec] = select_routes(load_suite(cfg.suite), cfg.routes, source=cfg.suite)
    if cfg.driver:          # a driver that cannot drive this collection fails before any route starts
        sensors = preset_sensors(cfg.preset)
        check_driver_sensors(driver_agent(cfg.driver), sensors["camera"], sensors["bev"], cfg)
    out = prepare(cfg, describe(cfg))
    jobs = make_jobs(routes, 1, cfg.seed)
    done = {p.stem for p in (out / "routes").glob("route_*.json") if not p.name.endswith(".tmp.json")}
    todo = [j for j in jobs if f"route_{j.route.id}" not in done]
    bar = RunProgress(len(jobs), len(jobs) - len(todo), enabled=progress)
    frames = 0
    for meta in collected_routes(todo, cfg, out):
        frames += meta["frames"]
        bar.update()
        bar.status(f"{frames} frames")
    bar.close()
    index = write_index(out)
    metas = [json.loads(p.read_text()) for p in sorted((out / "routes").glob("route_*.json"))
             if not p.name.endswith(".tmp.json")]
    size = sum(p.stat().st_size for p in (out / "routes").glob("*.npz"))
    return {"routes": len(metas), "frames": len(index), "hours": sum(m["driven_s"] for m in metas) / 3600,
            "gigabytes": size / 1e9, "out": str(out)}
