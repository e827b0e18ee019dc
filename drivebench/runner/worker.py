"""One (route, repetition) in its own process: env + agent + criteria -> RouteRecord.

The worker reports a heartbeat every step to the parent through a pipe (who runs now, agent or
simulator, and how far the route is), so a hung agent can be
caught by the parent's watchdog, and writes its record and trace atomically.
"""
from __future__ import annotations

import signal
import sys
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

from drivebench.agent import Control, RoutePlan, resolve
from drivebench.env import DriveEnv, EnvOptions
from drivebench.runner.jobs import Job
from drivebench.runner.trace import TraceWriter, trace_file
from drivebench.scoring.penalties import penalties
from drivebench.scoring.records import (STATUS_AGENT_CRASHED, RouteRecord, infraction_json, infraction_score,
                                        route_status, scenario_outcomes,
                                        write_json_atomic)
from drivebench.sensors.rig import sensor_options
from drivebench.world.contact_models import DEFAULT_CONTACT_MODEL
from drivebench.world.ego import DEFAULT_EGO_MODEL
from drivebench.world.world import WorldConfig



@dataclass(frozen=True)
class WorkerConfig:
    agent: str
    agent_config: dict
    penalties: str                   # penalty preset name (scoring.penalties.PRESETS)
    out_dir: str
    video: bool = False
    scenarios: tuple = ()            # the scenario file's triggers (env.scenario_triggers)
    traffic: str = "carla"           # NPC behaviour (world/traffic_modes.py)
    contact_model: str = DEFAULT_CONTACT_MODEL  # the ego against what it touches (world/contact_models.py)
    ego_model: str = DEFAULT_EGO_MODEL  # how far a steer command turns the ego (world/ego.py)


class AgentError(Exception):
    """The agent raised or returned an unusable control."""


def record_path(out_dir: str | Path, job: Job) -> Path:
    return Path(out_dir) / "records" / f"{job.key}.json"


def trace_path(out_dir: str | Path, job: Job) -> Path:
    return trace_file(out_dir, job.route.id, job.repetition)


TRACE_FLUSH_STEPS = 200  # agent steps between saves of the partial trace


def log_path(out_dir: str | Path, job: Job) -> Path:
    return Path(out_dir) / "logs" / f"{job.key}.log"


def run_job(job: Job, cfg: WorkerConfig, beat=lambda *a: None) -> RouteRecord:
    """Drive one route to its end and score it. `beat(phase, sim_time, rc)` tells the parent, every
    step, whether the agent ("act") or the simulator ("sim") runs now and how far the route is."""
    wall0 = time.perf_counter()
    route = job.route
    agent_cls = resolve(cfg.agent)
    try:  # set up (weights) first, as CARLA's AutonomousAgent; then it declares what it reads
        agent, construction_error = agent_cls(), None
        agent.setup(cfg.agent_config)
        rig = sensor_options((s.id, s.options) for s in agent.sensors())
    except Exception as err:  # noqa: BLE001 - any agent failure is the agent's
        agent, rig, construction_error = None, {}, f"agent construction failed: {err!r}"
    env = DriveEnv(route, job.seed, EnvOptions(privileged=agent_cls.privileged, scenarios=cfg.scenarios,
                                               world=WorldConfig.named(cfg.traffic, cfg.contact_model, cfg.ego_model),
                                               **rig))
    trace = TraceWriter()
    partial_trace = trace_path(cfg.out_dir, job)
    partial_trace.parent.mkdir(parents=True, exist_ok=True)
    recorder = None
    if cfg.video:
        from drivebench.render.video import RouteVideo
        recorder = RouteVideo(env.town, env.dense, weather=route.weather)
    status_override, message, clipped = None, "", 0
    obs, _ = env.reset(seed=job.seed)
    criteria = env.criteria
    try:
        try:
            if construction_error:
                raise RuntimeError(construction_error)
            agent.reset(RoutePlan(route.id, route.town, route.waypoints, env.dense, env.options.world.ego))
        except Exception as err:  # noqa: BLE001 - any agent failure is the agent's
            raise AgentError(f"agent reset failed: {err!r}") from err
        ended, sim_time, rc = False, 0.0, 0.0
        while not ended:
            beat("act", sim_time, rc)
            try:
                control = agent.act(obs)
            except Exception as err:  # noqa: BLE001
                raise AgentError(f"agent.act raised {err!r}") from err
            if not isinstance(control, Control):
                raise AgentError(f"agent.act returned {type(control).__name__} {control!r}; it must return a "
                                 "drivebench.agent.Control")
            if not control.is_finite():
                raise AgentError(f"agent returned a non-finite control {control}")
            beat("sim", sim_time, rc)
            obs, _, terminated, truncated, info = env.step(control)
            if info["infractions"]:  # the parent keeps them should this process die or hang later
                beat("infractions", sim_time, rc, [infraction_json(i) for i in info["infractions"]])
            ended = terminated or truncated
            ev, c = info["events"], info["control"]
            ego = ev.ego
            clipped += int(info["clipped"])
            trace.add((ev.time, ego.x, ego.y, ego.heading, ego.speed, ego.accel, c.steer, c.throttle, c.brake,
                       float(info["clipped"]), info["route_completion"]), ev, getattr(agent, "predicted", None),
                      agent.plan_reading())
            if recorder is not None:
                recorder.add(env, agent, criteria.infractions)
            sim_time, rc = ev.time, info["route_completion"]
            if env.steps % TRACE_FLUSH_STEPS == 0:  # the trace up to a fault survives a killed worker
                trace.save(partial_trace)
    except AgentError as err:
        status_override, message = STATUS_AGENT_CRASHED, str(err)
        log = log_path(cfg.out_dir, job)
        log.parent.mkdir(parents=True, exist_ok=True)
        log.write_text(traceback.format_exc())
        print(f"route {route.id} (rep {job.repetition}): {message} (traceback in {log})", file=sys.stderr)
    env.end_route()
    game_time = env.last_events.time if env.last_events is not None else 0.0
    p = penalties(cfg.penalties)
    record = RouteRecord(
        route_id=route.id, index=job.index, repetition=job.repetition, seed=job.seed, town=route.town,
        weather=route.weather.weather, daylight=route.weather.daylight,
        status=status_override or route_status(criteria.completion.completed, criteria.failure),
        route_length=route.length, score_route=criteria.completion.percentage,
        score_penalty=infraction_score(criteria.infractions, criteria.outside.percentage, p),
        duration_game=float(game_time), duration_system=time.perf_counter() - wall0,
        infractions=[infraction_json(i) for i in criteria.infractions],
        outside_percentage=criteria.outside.percentage, clipped_controls=clipped, message=message,
        scenarios=scenario_outcomes(env.world.scenarios.summary(), [infraction_json(i) for i in criteria.infractions]))
    out = Path(cfg.out_dir)
    trace_path(out, job).parent.mkdir(parents=True, exist_ok=True)
    trace.save(trace_path(out, job))
    if recorder is not None:
        (out / "videos").mkdir(exist_ok=True)
        recorder.save(out / "videos" / f"{job.key}.mp4")
    record_path(out, job).parent.mkdir(parents=True, exist_ok=True)
    write_json_atomic(record_path(out, job), record.to_json())
    return record


def run_logged(job: Job, cfg: WorkerConfig, beat=lambda *a: None) -> RouteRecord:
    """run_job, with a simulator fault written to the job's log (and one line to stderr) before it
    propagates, so that a failed worker or Ray task leaves its traceback beside the run."""
    try:
        return run_job(job, cfg, beat)
    except Exception as err:  # noqa: BLE001 - a simulator fault: one line here, the traceback in the log
        log = log_path(cfg.out_dir, job)
        log.parent.mkdir(parents=True, exist_ok=True)
        log.write_text(traceback.format_exc())
        print(f"route {job.route.id} (rep {job.repetition}): worker failed: {err!r} (traceback in {log})",
              file=sys.stderr)
        raise


def parent_beat(conn):
    """The heartbeat a worker sends its parent through `conn`. A parent that is gone (killed, as a
    session's end kills an evaluation) closes the pipe: the worker then stops at once, without writing
    a simulator fault to the route's log (SystemExit passes run_logged by); `--resume` drives the route again."""
    def beat(phase: str, sim_time: float, rc: float, infractions: list | None = None) -> None:
        try:
            conn.send((phase, sim_time, rc, infractions or []))
        except (BrokenPipeError, EOFError, ConnectionResetError):
            sys.exit(1)
    return beat


def worker_main(job: Job, cfg: WorkerConfig, conn) -> None:
    """Entry point of a worker process: run the job, report through `conn`. Ctrl-C is the parent's
    to handle (it stops the workers and says how to resume), so a worker ignores it."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    beat = parent_beat(conn)
    try:
        record = run_logged(job, cfg, beat)
    except Exception:  # noqa: BLE001 - logged by run_logged; the parent retries or records the failure
        sys.exit(1)
    conn.send(("done", record.to_json()))
    conn.close()
