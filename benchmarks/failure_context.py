"""What a learned agent was given just before each of its collisions: the target point it steered by
(ego frame), whether it lay beside the car (the turn's entry point skipped: the target is the turn's
exit), the next manoeuvre of the route and the distance to its junction, the speed, the object hit,
and for how long the ego had already been touching it: the leaderboard counts a contact that goes on
again every 3 m, so an ego pressed along a wall adds a collision per 3 m of one event. First, how
each failed route ended: touching what (other than a sidewalk), for how long, coming at what speed.

    python benchmarks/failure_context.py docs/results/transfuser_compact_mini_seed0 --traces runs/tf_mini

Reads the run's records and its traces (git-ignored `traces/`, so the folder of the run itself), and
rebuilds each route's plan (no simulation). A summary line counts the collisions whose target point
was beside the car a second before contact, and how many were re-counts of a contact that had not
ended (`touching_s` > 0).
"""
from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from drivebench.env import DriveEnv, EnvOptions, recorded_target_plan, recorded_target_rule, target_point_at  # noqa: E402
from drivebench.reports.tables import load_run  # noqa: E402
from drivebench.routing.scenario_match import next_manoeuvre  # noqa: E402
from drivebench.routing.suites import load_suite, select_routes  # noqa: E402
from drivebench.runner.trace import load_trace, trace_file  # noqa: E402

COLLISIONS = ("collisions_layout", "collisions_vehicle", "collisions_pedestrian")
BESIDE = 4.0   # [m] lateral offset of a target point that lies past a turn
STEP = 0.1     # [s] a trace's step
OBJECT = re.compile(r"type=(?P<type>[\w.]+) and id=(?P<id>-?\d+)")


def object_of(message: str) -> tuple[str, int | None]:
    """The other actor's type (its last dotted part: 'building', 'suv', 'pedestrian') and id, as the
    leaderboard's collision message names them."""
    m = OBJECT.search(message)
    return (m["type"].rsplit(".", 1)[-1], int(m["id"])) if m else ("?", None)


def touching_for(events: list[dict], other_id: int, step: int) -> int:
    """Steps the ego had been touching `other_id` without a break before `step` (0: a new impact)."""
    touching = {e["step"] for e in events if any(c["other_id"] == other_id for c in e["contacts"])}
    start = step
    while start - 1 in touching:
        start -= 1
    return step - start


def distance_to_junction(env: DriveEnv, progress: int) -> float:
    """[m] along the route to the next junction connector (0 inside one; inf if none)."""
    lanes = env.dense.lane_of_point[progress:]
    for k, uid in enumerate(lanes):
        lane = env.town.lanes[int(uid)]
        if lane.kind == "connector" and lane.junction is not None:
            return float(k)
    return float("inf")


def contexts(folder: str, traces: Path, before: float) -> pd.DataFrame:
    _, run, records = load_run(folder)
    rule = recorded_target_rule(run)   # what the agent was given
    routes = {r.id: r for r in select_routes(load_suite(run["suite"]), run.get("routes"), source=run["suite"])}
    rows = []
    for rec in records:
        path = trace_file(traces, rec.route_id, rec.repetition)
        hits = [i for i in rec.infractions if i["key"] in COLLISIONS]
        if not hits or not path.exists():
            continue
        trace = load_trace(path)
        env = DriveEnv(routes[rec.route_id], rec.seed, EnvOptions(target_plan=recorded_target_plan(run)))
        points = env.dense.points
        xy = np.stack([trace["x"], trace["y"]], 1)
        nearest = np.array([int(np.argmin(np.linalg.norm(points - p, axis=1))) for p in xy])
        progress = np.maximum.accumulate(nearest)
        for hit in hits:
            k = int(np.clip(np.searchsorted(trace["time"], hit["time"] - before), 0, len(xy) - 1))
            at = int(np.clip(np.searchsorted(trace["time"], hit["time"] - STEP / 2), 0, len(xy) - 1))
            kind, other = object_of(hit.get("message", ""))
            touching = touching_for(trace["events"], other, at) * STEP if other is not None else float("nan")
            tp = target_point_at(points, env.plan_index, int(progress[k]), xy[k], float(trace["heading"][k]),
                                 rule)
            rows.append({"route": rec.route_id, "time": round(float(hit["time"]), 1), "kind": hit["key"].replace("collisions_", ""),
                         "speed": round(float(trace["speed"][k]), 1), "target_x": round(float(tp[0]), 1),
                         "target_y": round(float(tp[1]), 1), "beside": bool(abs(tp[1]) > BESIDE),
                         "next_turn": next_manoeuvre(env.dense, env.town, int(progress[k])),
                         "to_junction_m": distance_to_junction(env, int(progress[k])),
                         "object": kind, "touching_s": round(touching, 1)})
    return pd.DataFrame(rows)


def final_contact(trace: dict) -> tuple[str, float, float]:
    """(object, seconds, speed before) of the contact the route ended in: the object (other than a
    sidewalk) the ego touched at every step up to its last, for how long, and how fast it came;
    ("", 0, nan) when the route did not end touching anything."""
    touching = {e["step"]: {c["other_kind"] for c in e["contacts"] if c["other_kind"] != "sidewalk"}
                for e in trace["events"]}
    last = len(trace["time"]) - 1
    kinds = touching.get(last, set())
    k = last
    while kinds and touching.get(k - 1, set()) & kinds:
        kinds = touching[k - 1] & kinds
        k -= 1
    if not kinds:
        return "", 0.0, float("nan")
    return ",".join(sorted(kinds)), round(float(trace["time"][last] - trace["time"][k]), 1), \
        round(float(trace["speed"][max(k - 1, 0)]), 1)


def route_ends(folder: str, traces: Path) -> pd.DataFrame:
    """How each route that failed early ended: touching what, for how long (an ego that stays in
    contact stands: 180 s of it is "Agent got blocked")."""
    _, _, records = load_run(folder)
    rows = []
    for rec in records:
        path = trace_file(traces, rec.route_id, rec.repetition)
        if rec.status.startswith("Failed - ") and path.exists():
            kind, seconds, speed = final_contact(load_trace(path))
            rows.append({"route": rec.route_id, "status": rec.status.removeprefix("Failed - "),
                         "touching_at_end": kind or "-", "for_s": seconds, "came_at": speed})
    return pd.DataFrame(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", help="a results folder (records)")
    ap.add_argument("--traces", default=None, help="the run's own folder with traces/ (default: results)")
    ap.add_argument("--before", type=float, default=1.0, help="[s] before contact to read the context")
    args = ap.parse_args()
    traces = Path(args.traces or args.results)
    ends = route_ends(args.results, traces)
    table = contexts(args.results, traces, args.before)
    if not ends.empty:
        print(ends.to_string(index=False))
        held = ends[ends.touching_at_end != "-"]
        print(f"{len(held)} of {len(ends)} failed routes ended touching something, "
              f"{int((held.for_s >= 179).sum())} of them for the blocked test's 180 s\n")
    if table.empty:
        print("no collisions with a trace")
        return
    print(table.to_string(index=False))
    for kind, group in table.groupby("kind"):
        print(f"{kind}: {len(group)} collisions, {int(group.beside.sum())} with the target point beside the car "
              f"(|y| > {BESIDE} m) {args.before} s before, {int((group.to_junction_m < 20).sum())} within 20 m "
              f"before or inside a junction, {int((group.touching_s > 0).sum())} re-counts of a contact that "
              "had not ended")


if __name__ == "__main__":
    main()
