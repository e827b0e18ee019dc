"""The `drivebench routes` table: what a suite holds."""
from __future__ import annotations

import pandas as pd

from drivebench.routing.planner import plan_route
from drivebench.routing.route_file import RouteSpec
from drivebench.routing.scenario_file import ScenarioTrigger
from drivebench.routing.scenario_match import match_scenarios
from drivebench.world.towns import load_town


def route_table(routes: list[RouteSpec], triggers: list[ScenarioTrigger] | None = None, seed: int = 0) -> pd.DataFrame:
    """One row per route; with a scenario file's triggers, the scenarios each route meets at `seed`."""
    rows = []
    for r in routes:
        town = load_town(r.town)
        dense = plan_route(town, r.waypoints, name=f"route {r.id}")
        row = {"id": r.id, "town": r.town, "weather": r.weather.weather, "daylight": r.weather.daylight,
               "length_m": round(r.length, 1), "dense_m": round(dense.length, 1),
               "junctions": dense.junctions, "waypoints": len(r.waypoints)}
        if triggers is not None:
            met = match_scenarios(dense, town, triggers, r.id, seed)
            types = sorted({m.type for m in met}, key=lambda t: int(t[len("Scenario"):]))
            row["scenarios"] = len(met)
            row["types"] = " ".join(f"{t[len('Scenario'):]}:{sum(m.type == t for m in met)}" for t in types) or "-"
        rows.append(row)
    return pd.DataFrame(rows)
