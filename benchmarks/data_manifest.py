"""A collected dataset's per-route manifest, to tell whether a re-collection drove the same frames.

    python benchmarks/data_manifest.py data/train_lamps_s0 --out docs/data/train_lamps_s0.csv
    python benchmarks/data_manifest.py data/train_lamps_s0 --check docs/data/train_lamps_s0.csv

The data is git-ignored and each session's machine is new, so every training session collects it
again (same seed): the manifest, committed, says which routes came out the same. One row per route:
frames, simulation steps, seconds driven, route completion, and a digest of the trajectory the labels
come from (measurements and future waypoints of every frame; the images follow from it).
"""
from __future__ import annotations

import argparse
import hashlib
import json
from pathlib import Path

import numpy as np
import pandas as pd

COLUMNS = ["route", "frames", "steps", "driven_s", "route_completion", "trajectory_sha256"]


def manifest(data: Path) -> pd.DataFrame:
    rows = []
    for meta_path in sorted((data / "routes").glob("route_*.json"), key=lambda p: int(p.stem.split("_")[1])):
        meta = json.loads(meta_path.read_text())
        with np.load(meta_path.with_suffix(".npz")) as arrays:
            digest = hashlib.sha256(arrays["measurements"].tobytes() + arrays["waypoints"].tobytes()).hexdigest()
        rows.append({"route": meta["route"], "frames": meta["frames"], "steps": meta["steps"],
                     "driven_s": meta["driven_s"], "route_completion": meta["route_completion"],
                     "trajectory_sha256": digest[:16]})
    if not rows:
        raise SystemExit(f"{data}/routes: no collected route; pass a `drivebench collect --out` folder")
    return pd.DataFrame(rows, columns=COLUMNS)


def compare(new: pd.DataFrame, old: pd.DataFrame) -> str:
    both = old.merge(new, on="route", how="outer", suffixes=("_old", "_new"))
    same = (both["trajectory_sha256_old"] == both["trajectory_sha256_new"])
    differ = both[~same]
    lines = [f"{int(same.sum())} of {len(both)} routes drove the same frames; "
             f"frames {int(old.frames.sum())} -> {int(new.frames.sum())}"]
    if len(differ):
        lines.append(differ[["route", "frames_old", "frames_new", "driven_s_old", "driven_s_new",
                             "route_completion_old", "route_completion_new"]].to_string(index=False))
    return "\n".join(lines)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("data", type=Path, help="a `drivebench collect --out` folder")
    p.add_argument("--out", type=Path, help="write the manifest here (CSV)")
    p.add_argument("--check", type=Path, help="compare with this committed manifest")
    args = p.parse_args()
    table = manifest(args.data)
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        tmp = args.out.with_suffix(".tmp")
        table.to_csv(tmp, index=False)
        tmp.replace(args.out)
        print(f"wrote {args.out}: {len(table)} routes, {int(table.frames.sum())} frames")
    if args.check:
        print(compare(table, pd.read_csv(args.check, dtype={"route": str})))


if __name__ == "__main__":
    main()
