"""How a failed route ended, read from its trace: the stand that ran out its time, whether the agent
asked to move during it, and what held the ego.

The leaderboard's status says *that* an agent got blocked (180 s below 0.1 m/s) or timed out, not
why. A learned driver that brakes before a green light and one that drives on into a wall and
pushes against it for three minutes both read "Agent got blocked". The trace tells them apart: its
controls say what the agent asked for, its events say what the ego was touching.
"""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from drivebench.reports.trace_tables import saved_table, table_of
from drivebench.runner.trace import load_trace, trace_file
from drivebench.scoring.criteria import AgentBlocked
from drivebench.scoring.records import RouteRecord
from drivebench.world.contact_models import NOT_SOLID

ASKS_TO_MOVE = 0.05   # throttle above which (with the brake off) the agent asks to move
BLOCKED = "Failed - Agent got blocked"   # the record status of a route the leaderboard ends as blocked
FAILED_BY_TIME = (BLOCKED, "Failed - Agent timed out")
END_COLUMNS = ["route", "rep", "status", "stood", "stood_pushing", "last_stand_s", "asked", "touching", "cause"]
ROUTE_ENDS = "route_ends.csv"   # the frame's name in a committed results folder (its traces are not committed)


@dataclass(frozen=True)
class LastStand:
    seconds: float        # how long the ego stood at the end of the route (below AgentBlocked.MIN_SPEED)
    stood: float          # share of the whole route's steps below that speed
    stood_pushing: float  # share of those steps in which the agent asked to move and touched something solid
    asked: float          # share of its steps with throttle above ASKS_TO_MOVE and no brake
    held: float           # share of its steps touching something solid
    held_by: str          # what it touched most ("layout:building", "vehicle:van"), "" for nothing

    @property
    def cause(self) -> str:
        return stand_cause(self.seconds, self.asked, self.held, self.held_by)


def stand_cause(seconds: float, asked: float, held: float, held_by: str) -> str:
    """moving: the route ended with the ego moving (a timeout); braking: the agent stood by its own
    choice, touching nothing solid; braking against something solid: by its own choice, touching
    something solid most of the stand (a road exit that ended at a wall or pole, not a stop on open
    road); pushing against X: it asked to move and X held it; asking to move: it asked, and touched
    nothing solid. A pure function of a `route_ends.csv` row's columns (but X, which only the pushing
    cause names)."""
    if seconds == 0.0:
        return "moving"
    if asked <= 0.5:
        return "braking against something solid" if held > 0.5 else "braking"
    return f"pushing against {held_by}" if held > 0.5 else "asking to move"


def _per_step(events: list[dict], steps: int, read, empty):
    """`read(contacts)` for every step with contact events, `empty()` for the others."""
    out = [empty() for _ in range(steps)]
    for event in events:
        if event["step"] < steps:
            out[event["step"]] = read(event["contacts"])
    return out


def _driven_over(contact: dict) -> bool:
    return contact["other_type"] == "layout" and contact.get("other_kind") in NOT_SOLID


def solid_contacts(events: list[dict], steps: int) -> list[list[str]]:
    """Per step, the solid things the ego touched, as "type:kind" (sidewalks are driven over)."""
    return _per_step(events, steps, lambda contacts: sorted({f"{c['other_type']}:{c.get('other_kind', '')}"
                                                              for c in contacts if not _driven_over(c)}), list)


def on_sidewalk(events: list[dict], steps: int) -> list[bool]:
    """Per step, whether the ego touched a layout part it drives over (a sidewalk: off the road)."""
    return _per_step(events, steps, lambda contacts: any(_driven_over(c) for c in contacts), bool)


def stand_start(speed: np.ndarray) -> int:
    """The first step of the trailing run of steps below the blocked test's speed (len(speed) when the
    route ended moving)."""
    first = len(speed)
    while first > 0 and speed[first - 1] < AgentBlocked.MIN_SPEED:
        first -= 1
    return first


def last_stand(trace: dict) -> LastStand:
    """The trailing run of steps below the blocked test's speed (0 s when the route ended moving)."""
    speed = np.asarray(trace["speed"], float)
    first = stand_start(speed)
    n = len(speed) - first
    standing = speed < AgentBlocked.MIN_SPEED
    asked = (np.asarray(trace["throttle"]) > ASKS_TO_MOVE) & (np.asarray(trace["brake"]) < 0.5)
    contacts = solid_contacts(trace["events"], len(speed))
    touching = np.array([bool(c) for c in contacts], bool)
    stood = float(standing.mean()) if len(speed) else 0.0
    pushing = float((asked & touching)[standing].mean()) if standing.any() else 0.0
    if n == 0:
        return LastStand(0.0, stood, pushing, 0.0, 0.0, "")
    time = np.asarray(trace["time"], float)
    seconds = float(time[-1] - time[first]) + (float(time[1] - time[0]) if len(time) > 1 else 0.0)
    kinds = Counter(kind for step in contacts[first:] for kind in step)
    return LastStand(round(seconds, 1), stood, pushing, float(asked[first:].mean()), float(touching[first:].mean()),
                     kinds.most_common(1)[0][0] if kinds else "")


def route_end_frame(folder: str | Path, records: list[RouteRecord]) -> pd.DataFrame:
    """One row per blocked or timed-out route whose trace is in `folder`/traces (shares as fractions)."""
    rows = []
    for r in records:
        path = trace_file(folder, r.route_id, r.repetition)
        if r.status not in FAILED_BY_TIME or not path.exists():
            continue
        stand = last_stand(load_trace(path))
        rows.append({"route": r.route_id, "rep": r.repetition, "status": r.status.removeprefix("Failed - Agent "),
                     "stood": round(stand.stood, 3), "stood_pushing": round(stand.stood_pushing, 3),
                     "last_stand_s": stand.seconds, "asked": round(stand.asked, 3),
                     "touching": round(stand.held, 3), "cause": stand.cause})
    return pd.DataFrame(rows, columns=END_COLUMNS)   # with its header when no route failed by time


def saved_route_ends(folder: str | Path) -> pd.DataFrame | None:
    """A results folder's committed `route_ends.csv`, or None."""
    return saved_table(folder, ROUTE_ENDS)


def route_ends_of(folder: str | Path, records: list[RouteRecord]) -> pd.DataFrame | None:
    """From the run's traces where it has them, else from its committed `route_ends.csv`, else None."""
    return table_of(folder, ROUTE_ENDS, lambda: route_end_frame(folder, records))


def cause_counts(frames: list[pd.DataFrame]) -> pd.DataFrame:
    """Routes per (status, cause), summed over runs (seeds)."""
    return pd.concat(frames).groupby(["status", "cause"]).size().rename("routes").reset_index()


def route_end_text(frame: pd.DataFrame) -> str:
    """The table, shares in per cent, and a count per cause."""
    shown = frame.rename(columns={"stood_pushing": "of it pushing", "last_stand_s": "last stand s",
                                  "asked": "asked to move"})
    for column in ("stood", "of it pushing", "asked to move", "touching"):
        shown[column] = shown[column].map(lambda x: f"{x:.0%}")
    return ("How the blocked and timed-out routes ended (the last stand below 0.1 m/s, from the traces; "
            "`stood`: share of the route's time below it, `of it pushing`: share of that time asking to move "
            "while touching something solid):\n"
            + shown.to_string(index=False) + "\n\n" + cause_counts([frame]).to_string(index=False))
