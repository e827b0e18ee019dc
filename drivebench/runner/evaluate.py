"""Run a suite: one process (or Ray task) per (route, repetition), a watchdog, retries, resume, shards.

Results (leaderboard JSON, per-route CSV) are rewritten atomically after every
route; per-job records and traces are the ground truth a resumed or merged run
is rebuilt from.
"""
from __future__ import annotations

import multiprocessing as mp
import time
from dataclasses import dataclass, field
from multiprocessing.connection import Connection
from multiprocessing.process import BaseProcess
from pathlib import Path

from drivebench import __version__
from drivebench.code_version import code_commit
from drivebench.environment import environment
from drivebench.agent import resolve
from drivebench.env import TARGET_MIN_DISTANCE, TARGET_PLAN, scenario_triggers
from drivebench.routing.planner import RoutePlanningError, plan_route
from drivebench.routing.route_file import RouteSpec
from drivebench.routing.suites import load_suite, scenario_file, select_routes, suite_path
from drivebench.runner.jobs import Job, file_digest, make_jobs, parse_shard, shard_jobs
from drivebench.runner.lock import RunLock
from drivebench.runner.progress import RunProgress
from drivebench.runner.worker import WorkerConfig, record_path, worker_main
from drivebench.scoring.penalties import penalties
from drivebench.scoring.criteria import SCORING_RULES
from drivebench.scoring.records import (STATUS_AGENT_CRASHED, STATUS_SIM_CRASHED, RouteRecord, checkpoint,
                                        infraction_score, infractions_from_json, read_json, write_csv_atomic,
                                        write_json_atomic)
from drivebench.scoring.statistics import route_frame
from drivebench.sensors.rig import sensor_options
from drivebench.world.towns import load_town
from drivebench.world.traffic_modes import TRAFFIC_MODES
from drivebench.world.contact_models import BEFORE_CONTACT_MODELS, CONTACT_MODELS, DEFAULT_CONTACT_MODEL
from drivebench.world.ego import BEFORE_EGO_MODELS, DEFAULT_EGO_MODEL, EGO_MODELS
from drivebench.world.world import WorldConfig

RUN_FILE, RESULTS_FILE, CSV_FILE = "run.json", "results.json", "routes.csv"
EXECUTORS = ("local", "ray")


class RunError(ValueError):
    """A run that cannot start; nothing was overwritten."""


@dataclass(frozen=True)
class RunConfig:
    agent: str
    suite: str = "longest6-like"
    routes: str | None = None
    repetitions: int = 1
    seed: int = 0
    workers: int = 1
    shard: str | None = None
    out: str = "runs/latest"
    resume: bool = False
    video: bool = False
    checkpoint: str | None = None
    agent_options: tuple[tuple[str, str], ...] = ()   # --agent-option KEY=VALUE, passed to Agent.setup
    penalties: str = "longest6"   # penalty preset (scoring.penalties.PRESETS)
    scenarios: str = "suite"      # suite (the suite's scenario file) | none | PATH.json
    traffic: str = "carla"        # NPC behaviour (world/traffic_modes.py)
    contact_model: str = DEFAULT_CONTACT_MODEL  # the ego against what it touches (world/contact_models.py)
    ego_model: str = DEFAULT_EGO_MODEL  # how far a steer command turns the ego (world/ego.py)
    step_timeout: float = 120.0   # [s] wall without progress before a worker counts as hung
    startup_timeout: float = 600.0  # [s] before a worker's first message (imports, weights; a loaded machine)
    retries: int = 2              # re-runs of a route whose worker process died
    executor: str = "local"       # local (one process per job) | ray (one Ray task per job)
    address: str | None = None    # the Ray cluster to join (--executor ray); None: a local Ray

    def __post_init__(self) -> None:
        for name, value, low in (("workers", self.workers, 1), ("repetitions", self.repetitions, 1),
                                 ("retries", self.retries, 0)):
            if not isinstance(value, int) or value < low:
                raise RunError(f"--{name} {value!r}: expected an integer >= {low}")
        if self.executor not in EXECUTORS:
            raise RunError(f"--executor {self.executor!r}: choose one of {', '.join(EXECUTORS)}")
        if self.traffic not in TRAFFIC_MODES:
            raise RunError(f"--traffic {self.traffic!r}: choose one of {', '.join(TRAFFIC_MODES)}")
        if self.contact_model not in CONTACT_MODELS:
            raise RunError(f"--contact-model {self.contact_model!r}: choose one of {', '.join(CONTACT_MODELS)}")
        if self.ego_model not in EGO_MODELS:
            raise RunError(f"--ego-model {self.ego_model!r}: choose one of {', '.join(EGO_MODELS)}")
        for flag, value in (("--step-timeout", self.step_timeout), ("--startup-timeout", self.startup_timeout)):
            if not value > 0:
                raise RunError(f"{flag} {value!r}: expected a number of seconds > 0")


def agent_config(cfg: RunConfig) -> dict:
    """What Agent.setup receives: the --agent-option pairs and, when given, the checkpoint."""
    config = dict(cfg.agent_options)
    if cfg.checkpoint:
        config["checkpoint"] = cfg.checkpoint
    return config


def _scenario_digest(cfg: RunConfig) -> str | None:
    path = scenario_file(cfg.scenarios, cfg.suite)
    return file_digest(path) if path else None


def check_routes(routes: list[RouteSpec], source: str) -> None:
    """Plan every selected route before any worker starts: a route-file problem is the user's to fix,
    not a simulator crash to retry."""
    for r in routes:
        try:
            plan_route(load_town(r.town), r.waypoints, name=f"route {r.id}")
        except KeyError as err:  # unknown town
            raise RunError(f"{source}: route {r.id}: {err.args[0]}") from err
        except RoutePlanningError as err:
            raise RunError(f"{source}: route {r.id}: {err}") from err


def describe_run(cfg: RunConfig, jobs: list[Job], agent_cls, all_jobs: int) -> dict:
    path = suite_path(cfg.suite)
    try:  # the leaderboard's "agent could not be set up": the agent's own error, before any route runs
        agent = agent_cls()
        agent.setup(agent_config(cfg))
        declared = agent.sensors()
        provenance = agent.provenance()
    except Exception as err:  # noqa: BLE001 - whatever the agent raises is the agent's
        raise RunError(f"agent {cfg.agent!r} could not be set up: {type(err).__name__}: {err}") from err
    try:  # fail before any route runs if the agent's sensor ids or options are bad
        rig = sensor_options((s.id, s.options) for s in declared)
    except ValueError as err:
        raise RunError(f"agent {cfg.agent!r}: {err}") from err
    return {"agent": cfg.agent, "privileged": bool(agent_cls.privileged),
            "sensors": [s.type for s in declared],
            "target_min_distance": rig.get("target_min_distance", TARGET_MIN_DISTANCE),  # the agent's target rule
            "target_plan": rig.get("target_plan", TARGET_PLAN),
            "suite": cfg.suite, "suite_file": str(path),
            "suite_digest": file_digest(path), "routes": cfg.routes, "repetitions": cfg.repetitions,
            "seed": cfg.seed, "penalties": cfg.penalties, "scoring_rules": SCORING_RULES,
            "scenarios": cfg.scenarios, "traffic": cfg.traffic, "contact_model": cfg.contact_model,
            "ego_model": cfg.ego_model, "scenario_digest": _scenario_digest(cfg),
            "checkpoint": cfg.checkpoint, "agent_options": dict(cfg.agent_options),
            "agent_provenance": provenance, "shard": cfg.shard,
            "jobs": [{"index": j.index, "route": j.route.id, "repetition": j.repetition, "seed": j.seed}
                     for j in jobs], "all_jobs": all_jobs, "drivebench_version": __version__,
            "code": code_commit(), "environment": environment()}


SAME_RUN_KEYS = ("agent", "suite_digest", "routes", "repetitions", "seed", "penalties", "scoring_rules",
                 "scenarios", "scenario_digest", "traffic", "contact_model", "ego_model", "checkpoint", "agent_options",
                 "agent_provenance", "shard")


def run_differences(old: dict, new: dict, keys: tuple[str, ...] = SAME_RUN_KEYS) -> list[str]:
    """The settings in `keys` two runs differ in. Weights are compared by their digest, not their
    path: the same file in another checkout (a parked run resumed on the next machine, a shard driven
    on another host) is the same run."""
    def comparable(run: dict, key: str):
        provenance = run.get("agent_provenance") or {}
        if key == "checkpoint" and run.get(key) and "weights_sha256" in provenance:
            return provenance["weights_sha256"]
        if key == "agent_provenance":
            return {k: v for k, v in provenance.items() if k != "weights"}
        return run.get(key)
    return [k for k in keys if comparable(old, k) != comparable(new, k)]


def run_world(run: dict) -> WorldConfig:
    """The world a run (its read run.json) drove in: traffic, contact model and ego model."""
    return WorldConfig.named(run["traffic"], run["contact_model"], run["ego_model"])


def read_run(path: str | Path) -> dict:
    """A run.json; one written before the penalty preset was renamed (`preset`), before the scoring
    rules' version, before scenarios or before traffic modes reads the same."""
    run = read_json(path)
    if "penalties" not in run and "preset" in run:
        run["penalties"] = run.pop("preset")
    run.setdefault("scoring_rules", 1)          # runs from before the rules' version: sidewalks were collisions
    run.setdefault("scenarios", "none")         # runs from before scenarios existed drove without them
    run.setdefault("scenario_digest", None)
    run.setdefault("traffic", "orderly")        # ... and before the traffic modes, in today's `orderly` traffic
    run.setdefault("contact_model", BEFORE_CONTACT_MODELS)  # ... and before the contact models
    run.setdefault("ego_model", BEFORE_EGO_MODELS)          # ... and before the ego models
    run.setdefault("agent_provenance", {})      # ... and before agents named their weights
    run.setdefault("agent_options", {})         # ... or took --agent-option
    if "weights" in run["agent_provenance"]:    # learned agents ran PyTorch eager before they chose a runtime
        run["agent_provenance"].setdefault("runtime", "torch")
        run["agent_provenance"].setdefault("controller", 1)   # ... and controller 1 before it was named
    return run


def prepare_out(cfg: RunConfig, run: dict) -> Path:
    """The results folder, checked: a finished run is never overwritten, a resumed one has the same settings."""
    out = Path(cfg.out)
    existing = out / RUN_FILE
    if existing.exists():
        old = read_run(existing)
        if not cfg.resume:
            raise RunError(f"{out} already holds a run ({old.get('agent')} on {old.get('suite')}); "
                           "pass --resume to continue it or choose another --out")
        diff = run_differences(old, run)
        if diff:
            raise RunError(f"{out}: --resume with different settings ({', '.join(diff)}) than the run there; "
                           "use the same options or another --out")
    out.mkdir(parents=True, exist_ok=True)
    return out


def load_records(out: Path, jobs: list[Job]) -> dict[int, RouteRecord]:
    done = {}
    for job in jobs:
        path = record_path(out, job)
        if path.exists():
            done[job.index] = RouteRecord.from_json(read_json(path))
    return done


def write_results(out: Path, records: list[RouteRecord], total: int, run: dict) -> dict:
    data = checkpoint(records, total, run["sensors"] + (["drivebench.privileged_world_state"] if run["privileged"]
                                                        else []), run["privileged"])
    write_json_atomic(out / RESULTS_FILE, data)
    write_csv_atomic(out / CSV_FILE, route_frame(records))
    return data


@dataclass
class RunningJob:
    """A job whose worker process is alive, with what its last heartbeat said."""
    job: Job
    process: "LocalWorker"  # or a ray_executor.RayWorker: the same interface, its messages in `.conn`
    last_beat: float      # [s] monotonic wall time of the last message
    sim_time: float = 0.0  # [s] simulated time reached
    rc: float = 0.0       # route completion reached [%]
    in_agent: bool = False  # the agent, not the simulator, was running at the last heartbeat
    heard: bool = False     # any message yet (before it, the worker is starting: startup_timeout applies)
    infractions: list[dict] = field(default_factory=list)  # reported so far, as records store them


def failed_record(running: RunningJob, status: str, message: str, penalty_preset: str) -> RouteRecord:
    """The record the parent writes for a job whose worker hung or died: what its heartbeats said
    (RC, game time, infractions so far); its trace up to the last flush stays in traces/."""
    job, r = running.job, running.job.route
    found = infractions_from_json(running.infractions)
    return RouteRecord(route_id=r.id, index=job.index, repetition=job.repetition, seed=job.seed, town=r.town,
                       weather=r.weather.weather, daylight=r.weather.daylight, status=status, route_length=r.length,
                       score_route=running.rc, score_penalty=infraction_score(found, 0.0, penalties(penalty_preset)),
                       duration_game=running.sim_time, duration_system=0.0, infractions=list(running.infractions),
                       outside_percentage=0.0, clipped_controls=0, message=message)


def evaluate(cfg: RunConfig, progress: bool = True) -> dict:
    """Run (or resume) a suite; returns the leaderboard checkpoint dict."""
    penalties(cfg.penalties)  # validate early
    agent_cls = resolve(cfg.agent)
    if cfg.executor == "ray":
        from drivebench.runner.ray_executor import require_ray
        require_ray()
    if cfg.checkpoint and not Path(cfg.checkpoint).exists():
        raise RunError(f"--checkpoint {cfg.checkpoint}: no such file; train one or pass an existing path")
    routes = select_routes(load_suite(cfg.suite), cfg.routes, source=cfg.suite)
    check_routes(routes, cfg.suite)
    all_jobs = make_jobs(routes, cfg.repetitions, cfg.seed)
    jobs = shard_jobs(all_jobs, parse_shard(cfg.shard))
    run = describe_run(cfg, jobs, agent_cls, len(all_jobs))
    out = prepare_out(cfg, run)
    with RunLock(out):
        run = continued_run(out / RUN_FILE, run, jobs)
        write_json_atomic(out / RUN_FILE, run)
        return drive_jobs(cfg, out, run, jobs, progress)


def continued_run(path: Path, run: dict, jobs: list[Job]) -> dict:
    """The run.json to write: `run` for a new run. A resumed run keeps the commit and host it was begun
    with (its first routes' own), and this writer's, where it has routes left to drive and is not one of
    the writers already named, is added to `resumed_by`; a finished run's file stays as it is."""
    if not path.exists():
        return run
    old = read_json(path)
    if all(record_path(path.parent, job).exists() for job in jobs):
        return old
    writer = {"code": run["code"], "environment": run["environment"]}
    earlier = [{"code": old.get("code"), "environment": old.get("environment")}, *old.get("resumed_by", [])]
    return {**run, "code": old.get("code"), "environment": old.get("environment"),
            "resumed_by": old.get("resumed_by", []) + ([writer] if writer not in earlier else [])}


@dataclass
class LocalWorker:
    """A job in its own spawned process, reporting through a pipe (`conn`)."""
    process: BaseProcess
    conn: Connection

    def is_alive(self) -> bool:
        return self.process.is_alive()

    @property
    def exitcode(self) -> int | None:
        return self.process.exitcode

    def kill(self) -> None:
        self.process.kill()

    def join(self, timeout: float | None = None) -> None:
        self.process.join(timeout)


def start_local(job: Job, wcfg: WorkerConfig) -> LocalWorker:
    ctx = mp.get_context("spawn")
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=worker_main, args=(job, wcfg, child), daemon=True)
    proc.start()
    child.close()
    return LocalWorker(proc, parent)


def worker_starter(cfg: RunConfig):
    """`start(job, wcfg)` of the chosen executor; both give an object with a process's interface."""
    if cfg.executor == "ray":
        from drivebench.runner.ray_executor import ray_worker_factory
        return ray_worker_factory(cfg.address, cfg.workers)
    return start_local


def drive_jobs(cfg: RunConfig, out: Path, run: dict, jobs: list[Job], progress: bool = True) -> dict:
    """Run the jobs without a record in `out`, `cfg.workers` processes at a time; returns the results."""
    done = load_records(out, jobs)
    wcfg = WorkerConfig(cfg.agent, agent_config(cfg), cfg.penalties,
                        str(out), cfg.video, scenario_triggers(cfg.scenarios, cfg.suite), cfg.traffic,
                        cfg.contact_model, cfg.ego_model)
    todo = [j for j in jobs if j.index not in done]
    results = write_results(out, list(done.values()), len(jobs), run)
    start = worker_starter(cfg)
    bar = RunProgress(len(jobs), len(done), enabled=progress)
    attempts: dict[int, int] = {}
    jobs_by_index = {j.index: j for j in jobs}
    active: dict[int, RunningJob] = {}

    def finish(record: RouteRecord) -> None:
        nonlocal results
        done[record.index] = record
        path = record_path(out, jobs_by_index[record.index])
        if not path.exists():  # a record the parent made (worker died or hung): keep it like the rest
            path.parent.mkdir(parents=True, exist_ok=True)
            write_json_atomic(path, record.to_json())
        results = write_results(out, list(done.values()), len(jobs), run)
        bar.update(1)

    try:
        while todo or active:
            while todo and len(active) < max(cfg.workers, 1):
                job = todo.pop(0)
                proc = start(job, wcfg)
                active[job.index] = RunningJob(job, proc, time.monotonic())
            for index in list(active):
                running = active[index]
                job, proc = running.job, running.process
                finished = None
                try:
                    while proc.conn.poll():
                        msg = proc.conn.recv()
                        running.heard = True
                        if msg[0] in ("act", "sim"):
                            running.last_beat, running.sim_time, running.rc = time.monotonic(), msg[1], msg[2]
                            running.in_agent = msg[0] == "act"
                        elif msg[0] == "infractions":
                            running.infractions += msg[3]
                        elif msg[0] == "done":
                            finished = RouteRecord.from_json(msg[1])
                except (EOFError, OSError):
                    pass
                if finished is not None:
                    proc.join(timeout=10)
                    del active[index]
                    finish(finished)
                    continue
                if not proc.is_alive() and running.in_agent:  # the agent took its process down: no retry
                    del active[index]
                    finish(failed_record(running, STATUS_AGENT_CRASHED, f"the worker exited with code "
                                         f"{proc.exitcode} while the agent was running", cfg.penalties))
                    continue
                if not proc.is_alive():
                    del active[index]
                    attempts[index] = attempts.get(index, 0) + 1
                    if attempts[index] <= cfg.retries:
                        todo.insert(0, job)  # the worker died: try the route again
                    else:
                        finish(failed_record(running, STATUS_SIM_CRASHED, f"worker exited with code "
                                             f"{proc.exitcode} {attempts[index]} times", cfg.penalties))
                    continue
                limit = cfg.step_timeout if running.heard else cfg.startup_timeout
                if time.monotonic() - running.last_beat > limit:
                    proc.kill()
                    proc.join()
                    del active[index]
                    what = "progress" if running.heard else "message from the starting worker"
                    finish(failed_record(running, STATUS_AGENT_CRASHED, f"watchdog: no {what} for "
                                         f"{limit:.0f} s (agent hung?)", cfg.penalties))
            ds = [r.score_composed for r in done.values()]
            bar.status(f"DS {sum(ds) / max(len(ds), 1):.1f} | " +
                       " ".join(f"{a.job.route.id}:{a.rc:.0f}%" for a in active.values()))
            time.sleep(0.05)
    finally:
        for running in active.values():
            running.process.kill()
        bar.close()
    return results

