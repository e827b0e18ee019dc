"""Who ran into whom: each scored collision of a run, read from its record and its trace.

The learned drivers' Infraction Score is 0.12-0.21 (Table 4): collisions with vehicles (3-6 per km),
pedestrians (1-2 per km) and the layout multiply their driving score down as much as their short
route completion does. A count says nothing of the cause. This says, for each collision the
leaderboard rules counted (the record's infractions), where the other was (ahead of the ego, behind,
to a side), which of the two closed the gap, how fast each moved, and whether the agent's own plan
asked to stop a second before (a plan that brakes and a car that does not stop in time, against a
plan that never saw the hazard), as the agent's own controller read it (`Agent.plan_reading`, kept in
the trace).

The other's state (centre, heading, speed) is in the trace's contact events from session 22 on
(`world.Contact.other_position`...); an older trace gives the ego's side of each collision only.

Whether the ego was on a sidewalk when it hit (its contacts at that step) tells a walker who did not
give way on the road from one the ego met where walkers walk: in session 35, 71-88 % of the learned
drivers' pedestrian collisions were on a sidewalk, after a road exit.
"""
from __future__ import annotations

import re
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from drivebench.reports.road_exit import place_of, route_point, route_traces
from drivebench.reports.route_end import on_sidewalk
from drivebench.reports.trace_tables import saved_table, table_of
from drivebench.routing.global_plan import road_options
from drivebench.routing.planner import DenseRoute
from drivebench.scoring.records import RouteRecord
from drivebench.world.geometry import to_local
from drivebench.world.town_model import Town

DT = 0.1                     # [s] between trace steps
BEFORE = 1.0                 # [s] before the collision at which the ego's speed and its plan are read
# Traces written before session 24 keep the plan's points but not the agent's own reading of them
# (`Agent.plan_reading`). Every learned agent then read a stop as TransFuser's controller does: its
# first two waypoints, 0.5 s apart, slower than 0.4 m/s. Those traces are read with that rule, and only
# they (tests/test_collision_report.py checks it against the controller's defaults).
LEGACY_PLAN_DT = 0.5         # [s] between a learned agent's planned points then
LEGACY_PLAN_STOP_SPEED = 0.4  # [m/s] the controller's brake_speed then
STILL = 0.1                  # [m/s] below this an actor is standing
FRONT, REAR = 45.0, 135.0    # [deg] |bearing| of the other's centre within FRONT: ahead; beyond REAR: behind
OFF_ROUTE = 1.75             # [m] half a 3.5 m lane: farther from its route the ego is out of its lane
MOVING = 0.5                 # [m/s] the ego's time above this speed is the exposure off and on its route
SAMPLE_EVERY = 5             # trace steps between exposure samples (0.5 s)
COLLISIONS = "collisions.csv"   # the frame's name in a committed results folder
LANE_TIME = "lane_time.csv"     # per route: moving seconds, how many of them off its route, on a sidewalk
KEYS = {"collisions_vehicle": "vehicle", "collisions_pedestrian": "pedestrian", "collisions_layout": "layout"}
ID = re.compile(r"id=(\d+)")


@dataclass(frozen=True)
class Collision:
    time: float                   # [s] of the route's simulation time
    step: int                     # trace step
    other: str                    # vehicle | pedestrian | layout
    other_kind: str               # car, van, ..., pedestrian, pole, building, ...
    ego_speed: float              # [m/s] the step before the collision (the impact slows the ego)
    ego_speed_before: float       # [m/s] BEFORE seconds earlier
    plan_speed_before: float | None   # [m/s] the speed the agent's plan asked for BEFORE seconds earlier
    place: str                    # drivebench.reports.road_exit.PLACES
    route_offset: float           # [m] the ego's lateral offset from its route (left +): in its lane or not
    other_speed: float | None     # [m/s]; None: the trace predates the other's state
    bearing: float | None         # [deg] of the other's centre in the ego frame (left +)
    ego_closing: float | None     # [m/s] the ego's velocity toward the other's centre
    other_closing: float | None   # [m/s] the other's velocity toward the ego's centre
    plan_stop_before: bool | None = None   # whether the agent read that plan as a stop; None: no plan
    on_sidewalk: bool = False     # the ego touched a sidewalk at that step (off the road, where walkers walk)

    @property
    def where(self) -> str:
        """front | rear | left | right: where the other's centre was around the ego; unknown."""
        if self.bearing is None:
            return "unknown"
        b = abs(self.bearing)
        return "front" if b <= FRONT else "rear" if b >= REAR else ("left" if self.bearing > 0 else "right")

    @property
    def by(self) -> str:
        """ego: the ego closed the gap faster than the other; other: the other did; neither: both
        still or moving apart (a slide along it); unknown: no state of the other."""
        if self.ego_closing is None or self.other_closing is None:
            return "unknown"
        if max(self.ego_closing, 0.0) + max(self.other_closing, 0.0) < STILL:
            return "neither"
        return "ego" if self.ego_closing >= self.other_closing else "other"

    @property
    def plan(self) -> str:
        """stop: the plan asked to stop BEFORE seconds earlier; go: it did not; none: no plan."""
        if self.plan_stop_before is None:
            return "none"
        return "stop" if self.plan_stop_before else "go"


def plan_at(trace: dict, step: int) -> tuple[float, bool] | None:
    """(the speed the agent's plan asked for at `step`, whether the agent read it as a stop), from the
    trace's `plan_speed` and `plan_stop` (the agent's own `plan_reading`); for a trace that predates
    them, from its planned points by the legacy rule; None where the trace holds no plan."""
    if "plan_speed" in trace:
        speed, stop = trace["plan_speed"], trace["plan_stop"]
        if not 0 <= step < len(speed) or np.isnan(speed[step]):
            return None
        return float(speed[step]), bool(stop[step])
    speed = legacy_plan_speed(trace.get("predicted", np.empty((0, 2, 2))), step)
    return None if speed is None else (speed, speed < LEGACY_PLAN_STOP_SPEED)


def legacy_plan_speed(predicted: np.ndarray, step: int) -> float | None:
    """The speed at `step` of a plan kept only as points: the first two waypoints' distance over their
    0.5 s, as TransFuser's controller reads it (None where the trace holds no plan)."""
    if not 0 <= step < len(predicted) or np.isnan(predicted[step, :2, 0]).any():
        return None
    return float(np.linalg.norm(predicted[step, 1] - predicted[step, 0]) / LEGACY_PLAN_DT)


def closing_speeds(ego_xy: np.ndarray, ego_heading: float, ego_speed: float, other_xy: np.ndarray,
                   other_heading: float | None, other_speed: float) -> tuple[float, float]:
    """(the ego's velocity toward the other's centre, the other's toward the ego's centre) [m/s]."""
    d = np.asarray(other_xy, float) - ego_xy
    d = d / max(float(np.linalg.norm(d)), 1e-6)
    ego_v = ego_speed * np.array([np.cos(ego_heading), np.sin(ego_heading)])
    other_v = (np.zeros(2) if other_heading is None
               else other_speed * np.array([np.cos(other_heading), np.sin(other_heading)]))
    return float(ego_v @ d), float(-other_v @ d)


def contact_of(events: dict[int, dict], step: int, other_id: int) -> dict | None:
    """The contact with `other_id` among the trace's events by step (`{step: event}`) at `step`, or a
    step beside it, None when there is none."""
    for k in (step, step + 1, step - 1):
        for c in events.get(k, {}).get("contacts", []):
            if int(c["other_id"]) == other_id:
                return c
    return None


def collisions(record: RouteRecord, trace: dict, town: Town, route: DenseRoute) -> list[Collision]:
    """Every collision the record counts, with both sides' state from the trace."""
    times = np.asarray(trace["time"], float)
    xy = np.stack([trace["x"], trace["y"]], 1).astype(float)
    heading, speed = np.asarray(trace["heading"], float), np.asarray(trace["speed"], float)
    events = {e["step"]: e for e in trace["events"] if e["contacts"]}
    sidewalk = on_sidewalk(trace["events"], len(times))
    options = None
    out = []
    for inf in record.infractions:
        other = KEYS.get(inf["key"])
        found = ID.search(inf["message"])
        if other is None or found is None or not len(times):
            continue
        step = int(np.argmin(np.abs(times - float(inf["time"]))))
        pre = max(step - 1, 0)          # the trace's step is after the impact, which takes 80 % of the speed
        before = max(step - int(round(BEFORE / DT)), 0)
        options = options if options is not None else road_options(route, town)
        i = route_point(route, xy[step], float(trace["route_completion"][step]))
        offset = route.lateral_offset(xy[step], i)
        c = contact_of(events, step, int(found.group(1)))
        kind = c["other_kind"] if c else inf["message"].split("type=")[-1].split(" ")[0].split(".")[-1]
        plan = plan_at(trace, before)
        out.append(Collision(round(float(times[step]), 1), step, other, kind, round(float(speed[pre]), 2),
                             round(float(speed[before]), 2), None if plan is None else round(plan[0], 2),
                             place_of(town, route, options, i), round(float(offset), 2),
                             *other_state(c, xy[step], float(heading[step]), float(speed[pre])),
                             None if plan is None else plan[1], sidewalk[step]))
    return out


def other_state(contact: dict | None, ego_xy: np.ndarray, ego_heading: float, ego_speed: float) -> tuple:
    """(other's speed, its bearing from the ego [deg], ego's and other's closing speeds), rounded;
    Nones when the contact does not carry the other's state (a trace from before session 22)."""
    if not contact or contact.get("other_position") is None:
        return None, None, None, None
    other_speed = float(contact.get("other_speed") or 0.0)
    rel = to_local(np.asarray([contact["other_position"]], float), ego_xy, ego_heading)[0]
    ego_closing, other_closing = closing_speeds(ego_xy, ego_heading, ego_speed, contact["other_position"],
                                                contact.get("other_heading"), other_speed)
    return (round(other_speed, 2), round(float(np.degrees(np.arctan2(rel[1], rel[0]))), 1), round(ego_closing, 2),
            round(other_closing, 2))


def collision_frame(folder: str | Path, run: dict, records: list[RouteRecord]) -> pd.DataFrame:
    """One row per collision of every route whose trace is in `folder`/traces (with the header when
    there is none, so that a written CSV says "no collision" rather than nothing)."""
    rows = []
    for r, town, route, trace in route_traces(folder, run, records):
        for c in collisions(r, trace, town, route):
            rows.append({"route": r.route_id, "rep": r.repetition, **asdict(c), "where": c.where, "by": c.by,
                         "plan": c.plan})
    columns = ["route", "rep", *Collision.__dataclass_fields__, "where", "by", "plan"]
    return pd.DataFrame(rows, columns=columns)


def moving_samples(trace: dict) -> np.ndarray:
    """The trace steps the exposure figures sample: every SAMPLE_EVERY-th step above MOVING m/s."""
    return np.flatnonzero(np.asarray(trace["speed"], float) > MOVING)[::SAMPLE_EVERY]


def lane_time_frame(folder: str | Path, run: dict, records: list[RouteRecord]) -> pd.DataFrame:
    """Per route with a trace: the seconds the ego moved (above MOVING m/s), how many of them it was
    more than OFF_ROUTE metres off its route and how many on a sidewalk (sampled every SAMPLE_EVERY
    steps): the exposure that says whether collisions there are more than the time spent there."""
    rows = []
    for r, _, route, trace in route_traces(folder, run, records):
        xy = np.stack([trace["x"], trace["y"]], 1).astype(float)
        moving = moving_samples(trace)
        completion = trace["route_completion"]
        off = sum(abs(route.lateral_offset(xy[k], route_point(route, xy[k], float(completion[k])))) > OFF_ROUTE
                  for k in moving)
        sidewalk = on_sidewalk(trace["events"], len(trace["speed"]))
        rows.append({"route": r.route_id, "rep": r.repetition, "moving_s": round(len(moving) * SAMPLE_EVERY * DT, 1),
                     "off_route_s": round(int(off) * SAMPLE_EVERY * DT, 1),
                     "sidewalk_s": round(sum(sidewalk[k] for k in moving) * SAMPLE_EVERY * DT, 1)})
    return pd.DataFrame(rows, columns=["route", "rep", "moving_s", "off_route_s", "sidewalk_s"])


def off_route_text(hits: pd.DataFrame, lane_time: pd.DataFrame) -> str:
    """Per kind of collision: the share with the ego off its route (and on a sidewalk), against the
    share of its moving time it spent there (`exposure`'s figures in words)."""
    e = exposure(hits, lane_time)
    moving = e["moving (s)"]
    def share(row: str) -> str:
        return f"{e[row] / moving:.1%}" if moving else "nan"
    sidewalk = "on a sidewalk (s)" in e
    lines = [f"the ego was more than {OFF_ROUTE} m off its route for {share('off its route (s)')} of its moving time"
             + (f", on a sidewalk for {share('on a sidewalk (s)')}" if sidewalk else "")]
    for other in sorted(hits["other"].unique()):
        on = f", {int(e[f'{other}: on a sidewalk'])} on a sidewalk" if sidewalk else ""
        lines.append(f"  {other}: {int(e[f'{other}: off its route'])} of {int(e[f'{other}: collisions'])} "
                     f"collisions off its route{on}")
    return "\n".join(lines)


def exposure(hits: pd.DataFrame, lane_time: pd.DataFrame) -> pd.Series:
    """One run's collisions by kind, off its route and on a sidewalk, beside the moving seconds it spent
    there, as one column (no sidewalk rows for tables written before session 35, which lack them)."""
    sidewalk = "sidewalk_s" in lane_time and "on_sidewalk" in hits
    out = {"moving (s)": lane_time["moving_s"].sum(), "off its route (s)": lane_time["off_route_s"].sum()}
    if sidewalk:
        out["on a sidewalk (s)"] = lane_time["sidewalk_s"].sum()
    for other, g in hits.groupby("other"):
        out[f"{other}: collisions"] = len(g)
        out[f"{other}: off its route"] = int((g["route_offset"].abs() > OFF_ROUTE).sum())
        if sidewalk:
            out[f"{other}: on a sidewalk"] = int(g["on_sidewalk"].astype(bool).sum())
    return pd.Series(out, dtype=float)


def lane_time_of(folder: str | Path, run: dict, records: list[RouteRecord]) -> pd.DataFrame | None:
    """From the run's traces where it has them, else from its committed `lane_time.csv`, else None."""
    return table_of(folder, LANE_TIME, lambda: lane_time_frame(folder, run, records))


def saved_collisions(folder: str | Path) -> pd.DataFrame | None:
    """A results folder's committed `collisions.csv`, or None."""
    return saved_table(folder, COLLISIONS)


def collisions_of(folder: str | Path, run: dict, records: list[RouteRecord]) -> pd.DataFrame | None:
    """From the run's traces where it has them, else from its committed `collisions.csv`, else None."""
    return table_of(folder, COLLISIONS, lambda: collision_frame(folder, run, records))


def collision_counts(frames: list[pd.DataFrame]) -> pd.DataFrame:
    """Collisions per (other, where, by) summed over runs (seeds): how many, how many with the ego
    standing, with its plan asking to stop a second before, on a sidewalk (when every frame says: tables
    written before session 35 do not), and the median speeds."""
    frame = pd.concat(frames)
    sidewalk = all("on_sidewalk" in f.columns for f in frames)
    columns = ["other", "where", "by", "collisions", "ego standing", "plan stop 1 s before",
               *(["ego on a sidewalk"] if sidewalk else []), "ego speed (median)", "other speed (median)"]
    if frame.empty:
        return pd.DataFrame(columns=columns)
    frame = frame.assign(standing=frame["ego_speed"] < STILL, stop=frame["plan"] == "stop",
                         kerb=frame["on_sidewalk"].astype(bool) if sidewalk else False)
    out = (frame.groupby(["other", "where", "by"])
           .agg(collisions=("route", "size"), standing=("standing", "sum"), stop=("stop", "sum"),
                **({"kerb": ("kerb", "sum")} if sidewalk else {}),
                ego=("ego_speed", "median"), speed=("other_speed", "median")).reset_index())
    out.columns = columns
    out = out.sort_values(["other", "collisions"], ascending=[True, False]).round(2)
    speed = out["other speed (median)"]
    out["other speed (median)"] = speed.astype(object).where(speed.notna(), "")   # unknown: blank, not nan
    return out


def collision_text(frame: pd.DataFrame) -> str:
    """The counts by other, side and who closed the gap, then every collision."""
    return ("Collisions the leaderboard counted, with both sides' state (from the traces; `by`: who closed the gap, "
            "`plan`: whether the agent's plan asked to stop 1 s before):\n"
            + collision_counts([frame]).to_string(index=False) + "\n\n"
            + frame.drop(columns=["step"]).to_string(index=False))
