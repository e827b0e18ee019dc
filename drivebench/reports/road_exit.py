"""Where and how a driver left the road, read from its trace and its route's map.

`route_end.py` found that the learned drivers' blocked routes end pressed against a building or a
pole off the road. This says how they got there: at which kind of place the ego's centre left the
asphalt (in a junction's left or right turn, on a bend, on a straight road), to which side (the
inside or the outside of the turn), and whether the agent's own plan had left the road first (its
predicted waypoints, kept in the trace) or the ego left a plan that stayed on it (the controller).

The road is what the camera and the BEV labels show as road (`ground_paint.on_asphalt`).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from drivebench.reports.trace_tables import saved_table, table_of
from drivebench.routing.global_plan import JUNCTION_KINDS, road_options
from drivebench.routing.planner import DenseRoute, plan_route
from drivebench.routing.route_file import RouteSpec
from drivebench.routing.suites import load_suite
from drivebench.runner.trace import load_trace, trace_file
from drivebench.scoring.records import RouteRecord
from drivebench.sensors.ground_paint import on_asphalt, town_paint
from drivebench.world.geometry import to_local, wrap_angle
from drivebench.world.town_model import Town
from drivebench.world.towns import load_town

DT = 0.1                  # [s] between trace steps
OFF_FOR = 1.0             # [s] the ego's centre stays off the road at least this long for an exit to count
PLAN_POINT = 1            # index of the plan's point 1.0 s ahead (waypoints 0.5 s apart) for tracking
TRACK_WINDOW = 2.0        # [s] before the exit over which tracking is measured
LEAD_LIMIT = 10.0         # [s] how far back the plan's lead over the ego is searched
TURN_REACH = (15, 5)      # [m] of route behind and ahead of the ego's route point in which a turn counts
PROGRESS_REACH = 60       # [m] of route around the ego's progress searched for its route point
ROAD_EXITS = "road_exits.csv"   # the frame's name in a committed results folder
PLACES = ("left turn", "right turn", "left bend", "right bend", "roundabout", "straight on at a junction",
          "lane change", "road")   # in the order a place is named when several lie within TURN_REACH


@dataclass(frozen=True)
class RoadExit:
    step: int              # the first step of the off-road span
    time: float            # [s] of the route's simulation time
    speed: float           # [m/s] at the exit
    place: str             # one of PLACES
    side: str              # inside | outside (of a turn), else left | right (of the route)
    route_offset: float    # [m] the ego's lateral offset from the route at the exit, left +
    heading_error: float   # [deg] the ego's heading minus the route's at the exit, left +
    plan_lead: float | None   # [s] since the plan's farthest point has been off the road without a break (0: not)
    tracking: float | None    # [m] median distance of the ego from the plan's 1-s point, a second later
    final: bool            # the ego was still off the road when the route ended

    @property
    def by(self) -> str:
        """plan: the agent's plan was off the road before the ego; tracking: the plan stayed on it;
        unknown: the trace holds no plan (an agent that predicts no waypoints)."""
        if self.plan_lead is None:
            return "unknown"
        return "plan" if self.plan_lead > 0.0 else "tracking"


def off_road_spans(off: np.ndarray, min_steps: int) -> list[tuple[int, int]]:
    """(first, last + 1) of each run of True at least `min_steps` long."""
    edges = np.flatnonzero(np.diff(np.r_[0, off.astype(int), 0]))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2]) if b - a >= min_steps]


def route_point(route: DenseRoute, xy: np.ndarray, completion: float) -> int:
    """The dense-route index nearest the ego among those near its progress (a route that passes one
    place twice is matched where the ego is along it)."""
    done = int(round(completion / 100.0 * (len(route.points) - 1)))
    lo, hi = max(done - PROGRESS_REACH, 0), min(done + PROGRESS_REACH, len(route.points) - 1)
    return lo + int(np.argmin(np.linalg.norm(route.points[lo:hi + 1] - xy, axis=1)))


def place_of(town: Town, route: DenseRoute, options: list[str], index: int) -> str:
    """The kind of place around a route index (TURN_REACH of route behind and ahead): a junction's
    left or right turn, a bend (a corner of the road with no junction), a roundabout, straight on
    through a junction, a lane change, else road. A turn wins over a bend over the rest."""
    lo, hi = max(index - TURN_REACH[0], 0), index + TURN_REACH[1] + 1
    found = set()
    for uid in map(int, route.lane_of_point[lo:hi]):
        lane = town.lanes[uid]
        if lane.kind == "ring":
            found.add("roundabout")
        elif lane.kind == "connector" and lane.junction is not None:
            control = town.junctions[lane.junction].control
            if control in JUNCTION_KINDS:
                found.add(f"{lane.turn} turn" if lane.turn != "straight" else "straight on at a junction")
            elif lane.turn != "straight":
                found.add(f"{lane.turn} bend")
    if any(o.startswith("changelane") for o in options[lo:hi]):
        found.add("lane change")
    return next((p for p in PLACES if p in found), "road")


def side_of(place: str, offset: float) -> str:
    """Which side of the route the ego left by: inside/outside of a turn, else left/right."""
    left = offset > 0.0
    if place in ("left turn", "left bend"):
        return "inside" if left else "outside"
    if place in ("right turn", "right bend"):
        return "outside" if left else "inside"
    return "left" if left else "right"


def plan_lead(predicted: np.ndarray, plan_on_road: np.ndarray, first: int) -> float | None:
    """Seconds from the step the plan's farthest point left the road (and stayed off) to step
    `first`, the ego's exit: 0 when the plan was on the road then; None when the trace holds no plan."""
    steps = np.arange(max(first - int(LEAD_LIMIT / DT), 0), first + 1)
    has = ~np.isnan(predicted[steps, 0, 0])
    if not has.any():
        return None
    off = ~plan_on_road[steps] & has
    k = len(steps) - 1
    while k >= 0 and off[k]:
        k -= 1
    return round(max(len(steps) - 2 - k, 0) * DT, 1)


def farthest_points(predicted: np.ndarray) -> np.ndarray:
    """(steps, 2) the last non-NaN planned point of each step (NaN where there is none)."""
    valid = ~np.isnan(predicted[:, :, 0])
    last = np.maximum(valid.sum(1) - 1, 0)
    out = predicted[np.arange(len(predicted)), last].copy()
    out[~valid.any(1)] = np.nan
    return out


def tracking_error(xy: np.ndarray, predicted: np.ndarray, first: int) -> float | None:
    """Median over the TRACK_WINDOW before `first` of how far the ego was, 1 s later, from the point
    its plan put 1 s ahead (metres; None without a plan)."""
    ahead = int(round(0.5 * (PLAN_POINT + 1) / DT))
    errors = [float(np.linalg.norm(xy[k + ahead] - predicted[k, PLAN_POINT]))
              for k in range(max(first - int(TRACK_WINDOW / DT), 0), first)
              if k + ahead < len(xy) and not np.isnan(predicted[k, PLAN_POINT, 0])]
    return round(float(np.median(errors)), 2) if errors else None


def road_exits(trace: dict, town: Town, route: DenseRoute) -> list[RoadExit]:
    """Each time the ego's centre left the road for at least OFF_FOR seconds."""
    xy = np.stack([trace["x"], trace["y"]], 1).astype(float)
    heading = np.asarray(trace["heading"], float)
    paint = town_paint(town.name)
    off = ~on_asphalt(paint, xy)
    spans = off_road_spans(off, int(round(OFF_FOR / DT)))
    if not spans:
        return []
    predicted = trace.get("predicted", np.full((len(xy), 1, 2), np.nan))
    far = farthest_points(predicted)
    plan_on_road = np.ones(len(xy), bool)
    has = ~np.isnan(far[:, 0])
    plan_on_road[has] = on_asphalt(paint, far[has])
    options = road_options(route, town)
    out = []
    for first, last in spans:
        i = route_point(route, xy[first], float(trace["route_completion"][first]))
        rel = to_local(xy[first][None], route.points[i], float(route.headings[i]))[0]
        place = place_of(town, route, options, i)
        out.append(RoadExit(first, round(float(trace["time"][first]), 1), round(float(trace["speed"][first]), 2),
                            place, side_of(place, float(rel[1])), round(float(rel[1]), 2),
                            round(float(np.degrees(wrap_angle(heading[first] - route.headings[i]))), 1),
                            plan_lead(predicted, plan_on_road, first), tracking_error(xy, predicted, first),
                            last == len(xy)))
    return out


def suite_routes(run: dict) -> dict[str, RouteSpec]:
    """The run's routes by id, from its suite (run.json `suite`)."""
    return {r.id: r for r in load_suite(run.get("suite", "longest6-like"))}


def route_traces(folder: str | Path, run: dict, records: list[RouteRecord]):
    """(record, town, planned route, trace) of every route whose trace is in `folder`/traces."""
    routes, towns = None, {}
    for r in records:
        path = trace_file(folder, r.route_id, r.repetition)
        if not path.exists():
            continue
        routes = routes or suite_routes(run)
        spec = routes[r.route_id]
        town = towns.setdefault(spec.town, load_town(spec.town))
        yield r, town, plan_route(town, spec.waypoints, name=f"route {spec.id}"), load_trace(path)


def missing_traces(folder: str | Path, records: list[RouteRecord]) -> str | None:
    """What to tell a reader of traces given a folder that holds none of its routes' (committed results
    folders keep none), else None."""
    if any(trace_file(folder, r.route_id, r.repetition).exists() for r in records):
        return None
    return (f"{folder}: no traces (traces/route_*_rep*.npz); pass the `drivebench evaluate --out` folder of a "
            "run on this machine: committed results folders keep no traces")


def road_exit_frame(folder: str | Path, run: dict, records: list[RouteRecord]) -> pd.DataFrame:
    """One row per road exit of every route whose trace is in `folder`/traces (none: an empty frame
    with the columns, so that a written CSV says "no exit" rather than nothing)."""
    rows = []
    for r, town, route, trace in route_traces(folder, run, records):
        for e in road_exits(trace, town, route):
            rows.append({"route": r.route_id, "rep": r.repetition, "status": r.status.removeprefix("Failed - Agent "),
                         **asdict(e), "by": e.by})
    columns = ["route", "rep", "status", *RoadExit.__dataclass_fields__, "by"]
    return pd.DataFrame(rows, columns=columns)   # with its header when no route left the road


def saved_road_exits(folder: str | Path) -> pd.DataFrame | None:
    """A results folder's committed `road_exits.csv`, or None."""
    return saved_table(folder, ROAD_EXITS)


def road_exits_of(folder: str | Path, run: dict, records: list[RouteRecord]) -> pd.DataFrame | None:
    """From the run's traces where it has them, else from its committed `road_exits.csv`, else None."""
    return table_of(folder, ROAD_EXITS, lambda: road_exit_frame(folder, run, records))


def exit_counts(frames: list[pd.DataFrame]) -> pd.DataFrame:
    """Exits per (place, side) summed over runs (seeds), and how many of them the route ended off the road."""
    frame = pd.concat(frames)
    if frame.empty:
        return pd.DataFrame(columns=["place", "side", "exits", "route ended off the road"])
    frame = frame.assign(final=frame["final"].astype(str).str.lower() == "true")
    return (frame.groupby(["place", "side"]).agg(exits=("route", "size"), ended=("final", "sum"))
            .rename(columns={"ended": "route ended off the road"}).reset_index())


def road_exit_text(frame: pd.DataFrame) -> str:
    """The table, then exits counted by place and side, and by whether the plan led."""
    counts = exit_counts([frame])
    by = frame.groupby("by").size().rename("exits").reset_index()
    return ("Where the ego's centre left the road for 1 s or more (from the traces; `plan_lead`: seconds the plan's "
            "farthest point had been off the road before the ego, `tracking`: median metres between the ego and "
            "its plan's 1-s point in the 2 s before, `final`: still off the road when the route ended):\n"
            + frame.drop(columns=["step"]).to_string(index=False) + "\n\n" + counts.to_string(index=False)
            + "\n\n" + by.to_string(index=False))
