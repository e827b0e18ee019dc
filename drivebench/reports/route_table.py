"""The `drivebench routes` table: what a suite holds."""
from __future__ import annotations

import pandas as pd

from drivebench.routing.planner import plan_route
from drivebench.routing.route_file import RouteSpec
from drivebench.world.towns import load_town


def route_table(routes: list[RouteSpec]) -> pd.DataFrame:
    rows = []
    for r in routes:
        dense = plan_route(load_town(r.town), r.waypoints, name=f"route {r.id}")
        rows.append({"id": r.id, "town": r.town, "weather": r.weather.weather, "daylight": r.weather.daylight,
                     "length_m": round(r.length, 1), "dense_m": round(dense.length, 1),
                     "junctions": dense.junctions, "waypoints": len(r.waypoints)})
    return pd.DataFrame(rows)
