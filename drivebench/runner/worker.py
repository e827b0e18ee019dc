"""One (route, repetition) in its own process: env + agent + criteria -> RouteRecord.

The worker reports heartbeats to the parent through a pipe so a hung agent can be
caught by the parent's watchdog, and writes its record and trace atomically.
"""
from __future__ import annotations

import time
import traceback
from dataclasses import dataclass
from pathlib import Path

from agents.base import RoutePlan
from agents.registry import resolve
from drivebench.env import DriveEnv, EnvOptions
from drivebench.runner.jobs import Job
from drivebench.runner.trace import TraceWriter
from drivebench.scoring.criteria import RouteCriteria, Tick
from drivebench.scoring.penalties import penalties
from drivebench.scoring.records import (STATUS_AGENT_CRASHED, RouteRecord, infraction_score, route_status,
                                        write_json_atomic)
from drivebench.sensors.rig import sensor_options

HEARTBEAT_PERIOD = 0.5  # [s] wall between heartbeats


@dataclass(frozen=True)
class WorkerConfig:
    agent: str
    agent_config: dict
    preset: str
    out_dir: str
    video: bool = False


class AgentError(Exception):
    """The agent raised or returned an unusable control."""


def record_path(out_dir: str | Path, job: Job) -> Path:
    return Path(out_dir) / "records" / f"{job.key}.json"


def trace_path(out_dir: str | Path, job: Job) -> Path:
    return Path(out_dir) / "traces" / f"{job.key}.npz"


def run_job(job: Job, cfg: WorkerConfig, beat=lambda *a: None) -> RouteRecord:
    """Drive one route to its end and score it."""
    wall0 = time.perf_counter()
    route = job.route
    agent_cls = resolve(cfg.agent)
    try:  # the agent declares what it reads: the env computes nothing else
        agent, construction_error = agent_cls(), None
        rig = sensor_options((s.id, s.options) for s in agent.sensors())
    except Exception as err:  # noqa: BLE001 - any agent failure is the agent's
        agent, rig, construction_error = None, {}, f"agent construction failed: {err!r}"
    env = DriveEnv(route, job.seed, EnvOptions(privileged=agent_cls.privileged, **rig))
    criteria = RouteCriteria(env.dense, route.length)
    trace = TraceWriter()
    recorder = None
    if cfg.video:
        from drivebench.render.video import RouteVideo
        recorder = RouteVideo(env.town, env.dense, weather=route.weather)
    status_override, message, clipped = None, "", 0
    obs, _ = env.reset(seed=job.seed)
    tick = Tick(0.0, env.world.ego.position, env.world.ego.heading, 0.0, None)
    try:
        try:
            if construction_error:
                raise RuntimeError(construction_error)
            agent.setup(cfg.agent_config)
            agent.reset(RoutePlan(route.id, route.town, route.waypoints, env.dense))
        except Exception as err:  # noqa: BLE001 - any agent failure is the agent's
            raise AgentError(f"agent setup/reset failed: {err!r}") from err
        last_beat = 0.0
        while not criteria.done:
            try:
                control = agent.act(obs)
            except Exception as err:  # noqa: BLE001
                raise AgentError(f"agent.act raised {err!r}") from err
            if not control.is_finite():
                raise AgentError(f"agent returned a non-finite control {control}")
            obs, _, _, _, info = env.step(control)
            ego = env.world.ego
            tick = Tick(info["events"].time, ego.position, ego.heading, ego.speed, info["events"])
            criteria.update(tick)
            clipped += int(info["clipped"])
            c = info["control"]
            trace.add((tick.time, ego.x, ego.y, ego.heading, ego.speed, ego.accel, c.steer, c.throttle, c.brake,
                       float(info["clipped"]), criteria.completion.percentage), info["events"])
            if recorder is not None:
                recorder.add(env, agent, criteria.infractions)
            now = time.perf_counter()
            if now - last_beat > HEARTBEAT_PERIOD:
                beat(tick.time, criteria.completion.percentage)
                last_beat = now
    except AgentError as err:
        status_override, message = STATUS_AGENT_CRASHED, str(err)
        traceback.print_exc()
    if tick.events is not None:
        criteria.finish(tick)
    p = penalties(cfg.preset)
    record = RouteRecord(
        route_id=route.id, index=job.index, repetition=job.repetition, seed=job.seed, town=route.town,
        weather=route.weather.weather, daylight=route.weather.daylight,
        status=status_override or route_status(criteria.completion.completed, criteria.failure),
        route_length=route.length, score_route=criteria.completion.percentage,
        score_penalty=infraction_score(criteria.infractions, criteria.outside.percentage, p),
        duration_game=float(tick.time), duration_system=time.perf_counter() - wall0,
        infractions=[{"key": i.key, "message": i.message, "position": [float(i.position[0]), float(i.position[1])],
                      "time": float(i.time)} for i in criteria.infractions],
        outside_percentage=criteria.outside.percentage, clipped_controls=clipped, message=message)
    out = Path(cfg.out_dir)
    trace_path(out, job).parent.mkdir(parents=True, exist_ok=True)
    trace.save(trace_path(out, job))
    if recorder is not None:
        (out / "videos").mkdir(exist_ok=True)
        recorder.save(out / "videos" / f"{job.key}.mp4")
    record_path(out, job).parent.mkdir(parents=True, exist_ok=True)
    write_json_atomic(record_path(out, job), record.to_json())
    return record


def worker_main(job: Job, cfg: WorkerConfig, conn) -> None:
    """Entry point of a worker process: run the job, report through `conn`."""
    def beat(sim_time: float, rc: float) -> None:
        conn.send(("beat", sim_time, rc))
    record = run_job(job, cfg, beat)
    conn.send(("done", record.to_json()))
    conn.close()
