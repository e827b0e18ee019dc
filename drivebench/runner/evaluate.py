"""Run a suite: one process per (route, repetition), a watchdog, retries, resume, shards.

Results (leaderboard JSON, per-route CSV) are rewritten atomically after every
route; per-job records and traces are the ground truth a resumed or merged run
is rebuilt from.
"""
from __future__ import annotations

import json
import multiprocessing as mp
import time
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from agents.registry import resolve
from drivebench import __version__
from drivebench.routing.suites import load_suite, select_routes, suite_path
from drivebench.runner.jobs import Job, file_digest, make_jobs, parse_shard, shard_jobs
from drivebench.runner.worker import WorkerConfig, record_path, worker_main
from drivebench.scoring.penalties import penalties
from drivebench.scoring.records import (STATUS_AGENT_CRASHED, STATUS_SIM_CRASHED, RouteRecord, checkpoint,
                                        write_json_atomic)
from drivebench.scoring.statistics import route_frame
from drivebench.sensors.rig import sensor_options

RUN_FILE, RESULTS_FILE, CSV_FILE = "run.json", "results.json", "routes.csv"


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
    preset: str = "longest6"
    step_timeout: float = 120.0   # [s] wall without progress before a worker counts as hung
    retries: int = 2              # re-runs of a route whose worker process died


class RunError(ValueError):
    """A run that cannot start; nothing was overwritten."""


def describe_run(cfg: RunConfig, jobs: list[Job], agent_cls, all_jobs: int) -> dict:
    path = suite_path(cfg.suite)
    agent = agent_cls()
    try:  # fail before any route runs if the agent's sensor options are bad
        sensor_options((s.id, s.options) for s in agent.sensors())
    except ValueError as err:
        raise RunError(f"agent {cfg.agent!r}: {err}") from err
    return {"agent": cfg.agent, "privileged": bool(agent_cls.privileged),
            "sensors": [s.type for s in agent.sensors()], "suite": cfg.suite, "suite_file": str(path),
            "suite_digest": file_digest(path), "routes": cfg.routes, "repetitions": cfg.repetitions,
            "seed": cfg.seed, "preset": cfg.preset, "checkpoint": cfg.checkpoint, "shard": cfg.shard,
            "jobs": [{"index": j.index, "route": j.route.id, "repetition": j.repetition, "seed": j.seed}
                     for j in jobs], "all_jobs": all_jobs, "drivebench_version": __version__}


SAME_RUN_KEYS = ("agent", "suite_digest", "routes", "repetitions", "seed", "preset", "checkpoint", "shard")


def prepare_out(cfg: RunConfig, run: dict) -> Path:
    out = Path(cfg.out)
    existing = out / RUN_FILE
    if existing.exists():
        old = json.loads(existing.read_text())
        if not cfg.resume:
            raise RunError(f"{out} already holds a run ({old.get('agent')} on {old.get('suite')}); "
                           "pass --resume to continue it or choose another --out")
        diff = [k for k in SAME_RUN_KEYS if old.get(k) != run.get(k)]
        if diff:
            raise RunError(f"{out}: --resume with different settings ({', '.join(diff)}) than the run there; "
                           "use the same options or another --out")
    out.mkdir(parents=True, exist_ok=True)
    write_json_atomic(existing, run)
    return out


def load_records(out: Path, jobs: list[Job]) -> dict[int, RouteRecord]:
    done = {}
    for job in jobs:
        path = record_path(out, job)
        if path.exists():
            done[job.index] = RouteRecord.from_json(json.loads(path.read_text()))
    return done


def write_results(out: Path, records: list[RouteRecord], total: int, run: dict) -> dict:
    data = checkpoint(records, total, run["sensors"] + (["drivebench.privileged_world_state"] if run["privileged"]
                                                        else []), run["privileged"])
    write_json_atomic(out / RESULTS_FILE, data)
    frame = route_frame(records)
    tmp = out / f".{CSV_FILE}.tmp"
    frame.to_csv(tmp, index=False)
    tmp.replace(out / CSV_FILE)
    return data


def failed_record(job: Job, status: str, message: str, sim_time: float, rc: float) -> RouteRecord:
    r = job.route
    return RouteRecord(r.id, job.index, job.repetition, job.seed, r.town, r.weather.weather, r.weather.daylight,
                       status, r.length, rc, 1.0, sim_time, 0.0, [], 0.0, 0, message)


def evaluate(cfg: RunConfig, progress: bool = True) -> dict:
    """Run (or resume) a suite; returns the leaderboard checkpoint dict."""
    penalties(cfg.preset)  # validate early
    agent_cls = resolve(cfg.agent)
    if cfg.checkpoint and not Path(cfg.checkpoint).exists():
        raise RunError(f"--checkpoint {cfg.checkpoint}: no such file; train one or pass an existing path")
    routes = select_routes(load_suite(cfg.suite), cfg.routes, source=cfg.suite)
    all_jobs = make_jobs(routes, cfg.repetitions, cfg.seed)
    jobs = shard_jobs(all_jobs, parse_shard(cfg.shard))
    run = describe_run(cfg, jobs, agent_cls, len(all_jobs))
    out = prepare_out(cfg, run)
    done = load_records(out, jobs)
    wcfg = WorkerConfig(cfg.agent, {"checkpoint": cfg.checkpoint} if cfg.checkpoint else {}, cfg.preset,
                        str(out), cfg.video)
    todo = [j for j in jobs if j.index not in done]
    results = write_results(out, list(done.values()), len(jobs), run)
    ctx = mp.get_context("spawn")
    bar = tqdm(total=len(jobs), initial=len(done), disable=not progress, unit="route", dynamic_ncols=True)
    attempts: dict[int, int] = {}
    jobs_by_index = {j.index: j for j in jobs}
    active: dict[int, tuple] = {}  # job index -> (process, conn, job, last beat wall, sim time, rc)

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
                parent, child = ctx.Pipe(duplex=False)
                proc = ctx.Process(target=worker_main, args=(job, wcfg, child), daemon=True)
                proc.start()
                child.close()
                active[job.index] = [proc, parent, job, time.monotonic(), 0.0, 0.0]
            for index in list(active):
                proc, conn, job, last, sim_time, rc = active[index]
                finished = None
                try:
                    while conn.poll():
                        msg = conn.recv()
                        if msg[0] == "beat":
                            last, sim_time, rc = time.monotonic(), msg[1], msg[2]
                            active[index][3:6] = [last, sim_time, rc]
                        elif msg[0] == "done":
                            finished = RouteRecord.from_json(msg[1])
                except (EOFError, OSError):
                    pass
                if finished is not None:
                    proc.join(timeout=10)
                    del active[index]
                    finish(finished)
                    continue
                if not proc.is_alive():
                    del active[index]
                    attempts[index] = attempts.get(index, 0) + 1
                    if attempts[index] <= cfg.retries:
                        todo.insert(0, job)  # the worker died: try the route again
                    else:
                        finish(failed_record(job, STATUS_SIM_CRASHED, f"worker exited with code {proc.exitcode} "
                                             f"{attempts[index]} times", sim_time, rc))
                    continue
                if time.monotonic() - last > cfg.step_timeout:
                    proc.kill()
                    proc.join()
                    del active[index]
                    finish(failed_record(job, STATUS_AGENT_CRASHED, f"watchdog: no progress for "
                                         f"{cfg.step_timeout:.0f} s (agent hung?)", sim_time, rc))
            ds = [r.score_composed for r in done.values()]
            bar.set_postfix_str(f"DS {sum(ds) / max(len(ds), 1):.1f} | " +
                                " ".join(f"{a[2].route.id}:{a[5]:.0f}%" for a in active.values()))
            time.sleep(0.05)
    finally:
        for proc, *_ in active.values():
            proc.kill()
        bar.close()
    return results

