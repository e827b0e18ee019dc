"""`--executor ray`: every (route, repetition) as a Ray task, on this machine or a cluster.

The evaluation loop (`evaluate.drive_jobs`) watches a Ray task exactly as it watches a local
worker process: `RayWorker` answers `is_alive`, `exitcode`, `kill` and `join`, and its `conn`
yields the task's heartbeats and finally its record, so the watchdog, retries, crash records and
resume are the same code for both executors, and a route gives the same record on either.
Heartbeats travel through one inbox actor per run, sent without waiting (a Ray caller's calls
to one actor arrive in order), so the driver learns what a local worker's pipe would tell it.

The task writes its record and trace under the run folder like a local worker, and the driver
writes the record it returns where that file is missing (a node without the driver's filesystem):
traces need `--out` on a filesystem every node sees. Ray is an optional extra
(`pip install -e .[ray]`).
"""
from __future__ import annotations

from collections import deque
from typing import Callable, Iterable, Iterator



class RayUnavailable(ValueError):
    """Ray was asked for and is not installed (a setup error, reported as one line)."""


def require_ray():
    try:
        import ray
    except ImportError as err:
        raise RayUnavailable("--executor ray needs Ray: pip install -e '.[ray]' (or pip install 'ray>=2.9')") \
            from err
    return ray


def init_ray(address: str | None, workers: int) -> None:
    """Connect to the cluster at `address`, or start a local Ray with `workers` CPUs whose tasks run
    at normal priority like local workers (Ray nices its workers to 15 by default, which starves
    them behind any other job on the machine)."""
    ray = require_ray()
    if ray.is_initialized():
        return
    if address:
        ray.init(address=address, log_to_driver=True, configure_logging=False)
    else:
        ray.init(**LOCAL_RAY, num_cpus=workers)


LOCAL_RAY = dict(include_dashboard=False, log_to_driver=True, configure_logging=False,
                 _system_config={"worker_niceness": 0})


def _drive(job, wcfg, inbox) -> dict:
    """The Ray task: one job, every heartbeat sent to the run's inbox; returns the record's JSON."""
    from drivebench.runner.worker import run_logged

    def beat(phase: str, sim_time: float, rc: float, infractions: list | None = None) -> None:
        inbox.put.remote(job.index, (phase, sim_time, rc, infractions or []))  # no wait: calls keep their order
    return run_logged(job, wcfg, beat).to_json()


class _Inbox:
    """A Ray actor holding the heartbeats the tasks sent since the driver last took them."""

    def __init__(self) -> None:
        self.items: list = []

    def put(self, index: int, message: tuple) -> None:
        self.items.append((index, message))

    def take(self) -> list:
        items, self.items = self.items, []
        return items


class _Mailbox:
    """The driver's side of the run's inbox, sorted into one queue per job on every read."""

    def __init__(self) -> None:
        ray = require_ray()
        self.actor = ray.remote(num_cpus=0)(_Inbox).remote()
        self.inbox: dict[int, deque] = {}
        self._ray = ray

    def drain(self) -> None:
        for index, message in self._ray.get(self.actor.take.remote()):
            self.inbox.setdefault(index, deque()).append(message)


class _RayConnection:
    """What the evaluation loop reads from a local worker's pipe: heartbeats, then ("done", record)."""

    def __init__(self, worker: "RayWorker") -> None:
        self.worker = worker

    def poll(self) -> bool:
        w = self.worker
        w.mailbox.drain()
        w.settle()
        return bool(w.mailbox.inbox.get(w.index)) or w.result is not None and not w.delivered

    def recv(self):
        w = self.worker
        inbox = w.mailbox.inbox.get(w.index)
        if inbox:
            return inbox.popleft()
        w.delivered = True
        return ("done", w.result)


class RayWorker:
    """A job running as a Ray task, seen through a local worker process's interface."""

    def __init__(self, job, wcfg, mailbox: _Mailbox) -> None:
        ray = require_ray()
        self.index, self.mailbox = job.index, mailbox
        self.ref = ray.remote(num_cpus=1, max_retries=0)(_drive).remote(job, wcfg, mailbox.actor)
        self.result: dict | None = None
        self.delivered, self.exitcode, self.error = False, None, ""
        self.conn = _RayConnection(self)

    def settle(self) -> None:
        """Take the task's outcome once it is ready: its record, or a failure like a dead process's."""
        if self.result is not None or self.exitcode is not None:
            return
        ray = require_ray()
        ready, _ = ray.wait([self.ref], timeout=0)
        if not ready:
            return
        try:
            self.result, self.exitcode = ray.get(self.ref), 0
        except Exception as err:  # noqa: BLE001 - a simulator fault or a lost node: the task died
            self.exitcode, self.error = 1, repr(err)

    def is_alive(self) -> bool:
        self.settle()
        return self.exitcode is None or (self.result is not None and not self.delivered)

    def kill(self) -> None:
        require_ray().cancel(self.ref, force=True)

    def join(self, timeout: float | None = None) -> None:
        pass


def ray_worker_factory(address: str | None, workers: int) -> Callable:
    """`start(job, wcfg)` for the evaluation loop: RayWorkers sharing one heartbeat inbox."""
    init_ray(address, workers)
    mailbox = _Mailbox()
    return lambda job, wcfg: RayWorker(job, wcfg, mailbox)


def ray_map(fn: Callable, calls: Iterable[tuple], address: str | None, workers: int,
            retries: int = 2) -> Iterator:
    """fn(*args) for every args in `calls` as Ray tasks (re-run up to `retries` times if a worker
    dies), yielding the results as they finish (collection's executor)."""
    init_ray(address, workers)
    ray = require_ray()
    remote = ray.remote(num_cpus=1, max_retries=retries)(fn)
    pending = [remote.remote(*args) for args in calls]
    while pending:
        ready, pending = ray.wait(pending, num_returns=1)
        yield ray.get(ready[0])
