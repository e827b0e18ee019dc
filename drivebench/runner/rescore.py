"""Score a finished run again by today's rules, without driving it again.

A rule that only counts (the collision rule, the penalty coefficients) does not change what the ego
did: the world's physics and the route's end (timeout, deviation, blocked) do not read the score.
So the run's traces (every step's time, pose and contacts) replay the collision rule exactly, and
the records' other infractions are kept. A route whose collisions cannot be replayed (no trace, or
one cut short by a crash) is refused, naming the file, rather than half re-scored.

    drivebench rescore runs/tf_mini --out runs/tf_mini_rules2 [--penalties longest6]
"""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from drivebench.runner.evaluate import RUN_FILE, RunError, read_run, write_results
from drivebench.runner.trace import load_trace, trace_file
from drivebench.scoring.criteria import SCORING_RULES, Collisions, Infraction
from drivebench.scoring.penalties import penalties
from drivebench.scoring.records import (RouteRecord, infraction_json, infraction_score, read_json,
                                        infractions_from_json, scenario_outcomes, write_json_atomic)
from drivebench.world.ego import EgoState
from drivebench.world.world import PROP_ID_BASE, Contact, LaneStatus, StepEvents

COLLISION_KEYS = ("collisions_layout", "collisions_pedestrian", "collisions_vehicle")
TIME_DECIMALS = 3        # simulated time is a multiple of the physics step (0.05 s); traces keep float32
TRACE_END_SLACK = 0.25   # [s] a complete trace ends within this of the record's simulated duration


def trace_contact(c: dict) -> Contact:
    """A contact as a trace stored it; traces from before `map_geometry` existed name town objects
    by their ids (below PROP_ID_BASE; scenario props are numbered from it)."""
    geometry = c.get("map_geometry", c["other_type"] == "layout" and c["other_id"] < PROP_ID_BASE)
    return Contact(c["other_type"], int(c["other_id"]), c["other_kind"], tuple(c["position"]), bool(geometry))


def replay_collisions(trace: dict) -> list[Infraction]:
    """The collision infractions today's rule counts on a trace, step by step as the run did: the
    ego's pose after each step (float32 in the trace: a spot's 3 m and 5 m radii move by micrometres)
    and the step's contacts; simulated time is a multiple of the physics step, restored exactly."""
    contacts = {e["step"]: tuple(trace_contact(c) for c in e["contacts"]) for e in trace["events"]}
    rule, found = Collisions(), []
    lane = LaneStatus(0, 0.0, 3.5, 0.0, False)   # the collision rule reads only time, pose and contacts
    for k, (t, x, y) in enumerate(zip(trace["time"], trace["x"], trace["y"])):
        ego = EgoState(float(x), float(y), float(trace["heading"][k]), float(trace["speed"][k]))
        found += rule.update(StepEvents(round(float(t), TIME_DECIMALS), ego, contacts.get(k, ()), (), (), lane, 0.0))
    return found


def rescore_record(rec: RouteRecord, trace: dict | None, penalty_preset: str, source: str) -> RouteRecord:
    """The record with its collisions replayed by today's rule and its IS from `penalty_preset`."""
    kept = [i for i in rec.infractions if i["key"] not in COLLISION_KEYS]
    if trace is None:
        if len(kept) != len(rec.infractions):
            raise RunError(f"{source}: route {rec.route_id} rep {rec.repetition} has collisions but no trace "
                           "to replay them; re-score a run folder that holds traces/ (or evaluate it again)")
        collisions = []
    else:
        end = float(trace["time"][-1]) if len(trace["time"]) else 0.0
        if rec.duration_game - end > TRACE_END_SLACK:
            raise RunError(f"{source}: the trace ends at {end:.1f} s, the route at {rec.duration_game:.1f} s "
                           "(cut short by a crash?); evaluate the route again")
        collisions = [infraction_json(i) for i in replay_collisions(trace)]
    infractions = sorted(kept + collisions, key=lambda i: i["time"])
    out = replace(rec, infractions=infractions, scenarios=scenario_outcomes(rec.scenarios, infractions))
    return replace(out, score_penalty=infraction_score(infractions_from_json(infractions), rec.outside_percentage,
                                                       penalties(penalty_preset)))


def rescore(folder: str | Path, out: str | Path, penalty_preset: str | None = None) -> dict:
    """Write `out` (records, run.json, results) as `folder` scored by today's rules; returns the
    leaderboard checkpoint. `folder` is left as it was."""
    folder, out = Path(folder), Path(out)
    if not (folder / RUN_FILE).exists():
        raise RunError(f"{folder}: no {RUN_FILE}; pass the --out folder of `drivebench evaluate`")
    if out.resolve() == folder.resolve():
        raise RunError(f"--out {out} is the run itself; write the re-scored run to a new folder")
    run = read_run(folder / RUN_FILE)
    preset = penalty_preset or run["penalties"]
    penalties(preset)  # a bad name fails before anything is written
    records: dict[str, RouteRecord] = {}
    for path in sorted((folder / "records").glob("*.json")):
        rec = RouteRecord.from_json(read_json(path))
        trace_path = trace_file(folder, rec.route_id, rec.repetition)
        trace = load_trace(trace_path) if trace_path.exists() else None
        records[path.name] = rescore_record(rec, trace, preset, str(trace_path if trace else path))
    if not records:
        raise RunError(f"{folder}: no finished route in records/; nothing to re-score")
    (out / "records").mkdir(parents=True, exist_ok=True)
    for name, rec in records.items():
        write_json_atomic(out / "records" / name, rec.to_json())
    rescored = dict(run, penalties=preset, scoring_rules=SCORING_RULES,
                    rescored_from={"folder": str(folder), "scoring_rules": run["scoring_rules"],
                                   "penalties": run["penalties"]})
    write_json_atomic(out / RUN_FILE, rescored)
    return write_results(out, list(records.values()), run["all_jobs"], rescored)
