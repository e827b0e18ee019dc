"""The job list of a run: (route, repetition) pairs with their seeds; sharding."""
from __future__ import annotations

import hashlib
import zlib
from dataclasses import dataclass
from pathlib import Path

from drivebench.routing.route_file import RouteSpec


@dataclass(frozen=True)
class Job:
    index: int          # position in the full (unsharded) job list
    route: RouteSpec
    repetition: int
    seed: int

    @property
    def key(self) -> str:
        return f"route_{self.route.id}_rep{self.repetition}"


def job_seed(base_seed: int, route_id: str, repetition: int) -> int:
    """Distinct, stable seed per (route, repetition) (same in every process and machine)."""
    return zlib.crc32(f"{base_seed}:{route_id}:{repetition}".encode()) & 0x7FFFFFFF


def make_jobs(routes: list[RouteSpec], repetitions: int, base_seed: int) -> list[Job]:
    """Repetition-major order, as the leaderboard runs repetitions of the whole route list."""
    if repetitions < 1:
        raise ValueError(f"--repetitions must be >= 1, got {repetitions}")
    jobs, k = [], 0
    for rep in range(repetitions):
        for r in routes:
            jobs.append(Job(k, r, rep, job_seed(base_seed, r.id, rep)))
            k += 1
    return jobs


def parse_shard(text: str | None) -> tuple[int, int]:
    if not text:
        return 0, 1
    try:
        i, n = (int(x) for x in text.split("/"))
    except ValueError as err:
        raise ValueError(f"--shard {text!r}: expected i/n, e.g. 0/4") from err
    if not 0 <= i < n:
        raise ValueError(f"--shard {text!r}: need 0 <= i < n")
    return i, n


def shard_jobs(jobs: list[Job], shard: tuple[int, int]) -> list[Job]:
    i, n = shard
    return [j for j in jobs if j.index % n == i]


def file_digest(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]
