"""A collected dataset's per-route manifest, to tell whether a re-collection drove the same frames.

    python benchmarks/data_manifest.py data/train_lamps_s0 --out docs/data/train_lamps_s0.csv
    python benchmarks/data_manifest.py data/train_lamps_s0 --check docs/data/train_lamps_s0.csv

The data is git-ignored and each session's machine is new, so every training session collects it
again (same seed): the manifest, committed, says which routes came out the same. One row per route:
frames, simulation steps, seconds driven, route completion, a digest of the trajectory the labels
come from (measurements and future waypoints of every frame; the images follow from it), and the
path the frames' poses trace (its length and its end) to a millimetre.

The digest tells bit-for-bit equality, which another CPU breaks by a float rounding in the first
frame; the path tells whether the car drove the same way: a route with other bits but the same
frames, length and end (within `PATH_TOLERANCE_M`) drove the same, one that differs there drove
elsewhere (a recovery burst or an NPC a rounding moved).
"""
from __future__ import annotations

import argparse
import hashlib
import json
from pathlib import Path

import numpy as np
import pandas as pd

from agents.training.frames import MEASUREMENTS
from drivebench.scoring.records import write_csv_atomic

COLUMNS = ["route", "frames", "steps", "driven_s", "route_completion", "trajectory_sha256", "path_m", "end_x",
           "end_y"]
PATH_TOLERANCE_M = 0.05   # two collections whose paths' lengths and ends agree this well drove the same way
X, Y = MEASUREMENTS.index("x"), MEASUREMENTS.index("y")


def path_columns(measurements: np.ndarray) -> dict[str, float]:
    """The driven path through the frames' poses: its length and where it ends [m], to a millimetre."""
    xy = measurements[:, [X, Y]].astype(np.float64)
    length = float(np.linalg.norm(np.diff(xy, axis=0), axis=1).sum()) if len(xy) > 1 else 0.0
    return {"path_m": round(length, 3), "end_x": round(float(xy[-1, 0]), 3), "end_y": round(float(xy[-1, 1]), 3)}


def manifest(data: Path) -> pd.DataFrame:
    rows = []
    for meta_path in sorted((data / "routes").glob("route_*.json"), key=lambda p: int(p.stem.split("_")[1])):
        meta = json.loads(meta_path.read_text())
        with np.load(meta_path.with_suffix(".npz")) as arrays:
            measurements = arrays["measurements"]
            digest = hashlib.sha256(measurements.tobytes() + arrays["waypoints"].tobytes()).hexdigest()
        rows.append({"route": meta["route"], "frames": meta["frames"], "steps": meta["steps"],
                     "driven_s": meta["driven_s"], "route_completion": meta["route_completion"],
                     "trajectory_sha256": digest[:16], **path_columns(measurements)})
    if not rows:
        raise SystemExit(f"{data}/routes: no collected route; pass a `drivebench collect --out` folder")
    return pd.DataFrame(rows, columns=COLUMNS)


def same_path(both: pd.DataFrame) -> pd.Series:
    """Rows (of an old-new merge) whose routes drove the same way: the same frames, and path length
    and end within PATH_TOLERANCE_M; NA where the old manifest has no path (made before it had one)."""
    if "path_m_old" not in both or "path_m_new" not in both:
        return pd.Series(pd.NA, index=both.index, dtype="boolean")
    close = ((both["path_m_old"] - both["path_m_new"]).abs() <= PATH_TOLERANCE_M) & \
            (np.hypot(both["end_x_old"] - both["end_x_new"], both["end_y_old"] - both["end_y_new"]) <= PATH_TOLERANCE_M)
    known = both["path_m_old"].notna() & both["path_m_new"].notna()
    return (close & (both["frames_old"] == both["frames_new"])).astype("boolean").where(known, pd.NA)


def compare(new: pd.DataFrame, old: pd.DataFrame) -> str:
    both = old.merge(new, on="route", how="outer", suffixes=("_old", "_new"))
    same = (both["trajectory_sha256_old"] == both["trajectory_sha256_new"])
    path = same_path(both)
    differ = both[~same].assign(same_path=path[~same])
    lines = [f"{int(same.sum())} of {len(both)} routes drove the same frames; "
             f"frames {int(old.frames.sum())} -> {int(new.frames.sum())}"]
    if path.notna().any():
        rounding = int(path[~same].sum())          # a nullable boolean: NA rows count as not the same
        lines.append(f"of the {len(differ)} that differ, {rounding} drove the same path (frames, length and end "
                     f"within {PATH_TOLERANCE_M} m: other float rounding) and {len(differ) - rounding} another")
    else:
        lines.append("(the committed manifest has no path columns: whether a differing route drove another path "
                     "is not known; write a new manifest with --out to have them)")
    if len(differ):
        lines.append(differ[["route", "frames_old", "frames_new", "driven_s_old", "driven_s_new",
                             "route_completion_old", "route_completion_new", "same_path"]].to_string(index=False))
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
        write_csv_atomic(args.out, table)
        print(f"wrote {args.out}: {len(table)} routes, {int(table.frames.sum())} frames")
    if args.check:
        print(compare(table, pd.read_csv(args.check, dtype={"route": str})))


if __name__ == "__main__":
    main()
