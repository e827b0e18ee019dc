"""Merge shard folders (`evaluate --shard i/n`) into one suite result, as one run would write it."""
from __future__ import annotations

import shutil
from pathlib import Path

from drivebench.runner.evaluate import RUN_FILE, SAME_RUN_KEYS, RunError, read_run, run_differences, write_results
from drivebench.scoring.records import RouteRecord, read_json, write_json_atomic


def merge(out: str | Path, folders: list[str | Path]) -> dict:
    out = Path(out)
    resolved = [Path(f).resolve() for f in folders]
    if out.resolve() in resolved:
        raise RunError(f"--out {out} is one of the shards to merge; write the merged run to a new folder")
    twice = sorted({str(f) for f, r in zip(folders, resolved) if resolved.count(r) > 1})
    if twice:
        raise RunError(f"shard folder(s) {', '.join(twice)} given twice; pass each shard once")
    runs = []
    for folder in folders:
        path = Path(folder) / RUN_FILE
        if not path.exists():
            raise RunError(f"{folder}: no {RUN_FILE}; pass folders written by `drivebench evaluate --shard`")
        runs.append(read_run(path))
    base = runs[0]
    for folder, run in zip(folders[1:], runs[1:]):
        diff = run_differences(base, run, tuple(k for k in SAME_RUN_KEYS if k != "shard"))
        if diff:
            raise RunError(f"{folder}: not a shard of the same run as {folders[0]} (differs in {', '.join(diff)})")
    shards = [run.get("shard") for run in runs]
    repeated = sorted({s for s in shards if s is not None and shards.count(s) > 1})
    if repeated:
        raise RunError(f"shard {', '.join(repeated)} appears in more than one folder; pass each shard once")
    records: dict[int, RouteRecord] = {}
    jobs: dict[int, dict] = {}
    out.mkdir(parents=True, exist_ok=True)
    for folder, run in zip(folders, runs):
        for job in run["jobs"]:
            jobs[job["index"]] = job
        for sub in ("records", "traces", "videos"):
            src = Path(folder) / sub
            if src.is_dir() and src.resolve() != (out / sub).resolve():
                (out / sub).mkdir(exist_ok=True)
                for f in src.iterdir():
                    shutil.copy2(f, out / sub / f.name)
        for f in (Path(folder) / "records").glob("*.json"):
            r = RouteRecord.from_json(read_json(f))
            records[r.index] = r
    merged = dict(base, shard=None, jobs=[jobs[k] for k in sorted(jobs)])
    write_json_atomic(out / RUN_FILE, merged)
    return write_results(out, list(records.values()), base["all_jobs"], merged)
