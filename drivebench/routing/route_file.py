"""CARLA leaderboard route XML: read and write, with errors that name file, route and field.

<routes><route id=".." town=".."><weather id=".." .../><waypoint x y z yaw pitch roll/>...</route></routes>
Coordinates are drivebench's (x east, y north, yaw [deg] counter-clockwise).
"""
from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from drivebench.routing.weather import Weather


class RouteFileError(ValueError):
    """A route file that cannot be used; the message names the file, the route and the fix."""


@dataclass(frozen=True)
class RouteSpec:
    id: str
    town: str
    waypoints: np.ndarray   # (N, 3): x [m], y [m], yaw [deg]
    weather: Weather

    @property
    def length(self) -> float:
        """Leaderboard 1.0 route length: straight-line distances between sparse waypoints [m]."""
        return float(np.linalg.norm(np.diff(self.waypoints[:, :2], axis=0), axis=1).sum())


def read_routes(path: str | Path) -> list[RouteSpec]:
    path = Path(path)
    if not path.exists():
        raise RouteFileError(f"{path}: no such route file; pass a suite name (mini, longest6-like, training) "
                             "or the path of a CARLA route XML")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as err:
        raise RouteFileError(f"{path}: not well-formed XML ({err}); fix the file or regenerate it with "
                             "`python routes/make_suites.py`") from err
    if root.tag != "routes":
        raise RouteFileError(f"{path}: root element is <{root.tag}>, expected <routes>")
    routes, seen = [], set()
    for k, el in enumerate(root.findall("route")):
        where = f"{path}: route #{k} (id={el.get('id')!r})"
        rid, town = el.get("id"), el.get("town")
        if rid is None or town is None:
            raise RouteFileError(f"{where}: missing attribute 'id' or 'town' on <route>")
        if rid in seen:
            raise RouteFileError(f"{where}: duplicate route id {rid!r}; route ids must be unique")
        seen.add(rid)
        pts = []
        for j, wp in enumerate(el.findall("waypoint")):
            try:
                pts.append([float(wp.get("x")), float(wp.get("y")), float(wp.get("yaw", "0"))])
            except (TypeError, ValueError) as err:
                raise RouteFileError(f"{where}: waypoint #{j} needs numeric x, y, yaw ({err})") from err
        if len(pts) < 2:
            raise RouteFileError(f"{where}: {len(pts)} waypoint(s); a route needs at least 2")
        w = el.find("weather")
        if w is None or w.get("id") is None:
            raise RouteFileError(f"{where}: missing <weather id=...> (e.g. id=\"CloudyNoon\")")
        try:
            weather = Weather.from_id(w.get("id"), float(w.get("sun_azimuth_angle", "90")))
        except ValueError as err:
            raise RouteFileError(f"{where}: {err}") from err
        routes.append(RouteSpec(rid, town, np.array(pts), weather))
    if not routes:
        raise RouteFileError(f"{path}: no <route> elements")
    return routes


def write_routes(path: str | Path, routes: list[RouteSpec]) -> None:
    """Write a route file atomically (temporary file, then rename)."""
    root = ET.Element("routes")
    for r in routes:
        el = ET.SubElement(root, "route", id=str(r.id), town=r.town)
        for x, y, yaw in r.waypoints:
            ET.SubElement(el, "waypoint", pitch="0.0", roll="0.0", x=f"{x:.3f}", y=f"{y:.3f}",
                          yaw=f"{yaw:.3f}", z="0.0")
        ET.SubElement(el, "weather", r.weather.attributes())
    ET.indent(root, space="   ")
    tmp = Path(f"{path}.tmp")
    ET.ElementTree(root).write(tmp, encoding="UTF-8", xml_declaration=True)
    os.replace(tmp, path)
