"""`report --png`: a town map per town with infraction locations, and an infraction bar chart."""
from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from drivebench.render.town_map import draw_town, save_png
from drivebench.scoring.criteria import INFRACTION_KEYS
from drivebench.scoring.records import RouteRecord
from drivebench.world.towns import load_town

MARKER_BGR = {"collisions_pedestrian": (0, 0, 255), "collisions_vehicle": (0, 140, 255),
              "collisions_layout": (255, 0, 255), "red_light": (0, 0, 160), "stop_infraction": (255, 255, 0),
              "outside_route_lanes": (255, 255, 255), "route_dev": (200, 200, 0), "route_timeout": (128, 128, 128),
              "vehicle_blocked": (255, 128, 0)}


def infraction_map(town_name: str, records: list[RouteRecord]) -> np.ndarray:
    img, view = draw_town(load_town(town_name), max_side=1600)
    r = max(4, int(view.scale * 3))
    for rec in records:
        for inf in rec.infractions:
            p = tuple(view.pts(np.array(inf["position"])))
            cv2.circle(img, p, r, MARKER_BGR[inf["key"]], 2, cv2.LINE_AA)
    y = 24
    for key, color in MARKER_BGR.items():  # legend
        cv2.circle(img, (16, y - 5), 6, color, 2, cv2.LINE_AA)
        cv2.putText(img, key, (28, y), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1, cv2.LINE_AA)
        y += 20
    return img


def bar_chart(records: list[RouteRecord], width: int = 900, height: int = 420) -> np.ndarray:
    counts = [sum(r.count(k) for r in records) for k in INFRACTION_KEYS]
    img = np.full((height, width, 3), 255, np.uint8)
    top = max(max(counts), 1)
    bar = (width - 80) // len(counts)
    for k, (key, c) in enumerate(zip(INFRACTION_KEYS, counts)):
        x0, h = 60 + k * bar, int((height - 140) * c / top)
        cv2.rectangle(img, (x0 + 6, height - 100 - h), (x0 + bar - 6, height - 100), MARKER_BGR[key], -1)
        cv2.putText(img, str(c), (x0 + bar // 3, height - 106 - h), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 1)
        label = key.replace("collisions_", "coll. ").replace("_", " ")
        for j, word in enumerate(label.split(" ")):
            cv2.putText(img, word, (x0 + 4, height - 80 + 16 * j), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (0, 0, 0), 1)
    cv2.putText(img, f"infractions over {len(records)} routes", (60, 24), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (0, 0, 0), 1)
    return img


def write_plots(records: list[RouteRecord], folder: str | Path) -> list[Path]:
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for town in sorted({r.town for r in records}):
        path = folder / f"infractions_{town}.png"
        save_png(str(path), infraction_map(town, [r for r in records if r.town == town]))
        paths.append(path)
    path = folder / "infraction_counts.png"
    save_png(str(path), bar_chart(records))
    return paths + [path]


def scenario_heatmap(table, title: str = "scenario type x infraction", cell: tuple[int, int] = (74, 34)) -> np.ndarray:
    """The scenario table (reports.scenario_table) as a heat map: each infraction count shaded by
    its share of the type's triggered scenarios (only a triggered one has a window to count in), with
    the count written in the cell."""
    from drivebench.reports.scenario_table import column_order
    cols = column_order(table.columns, every_kind=True)
    counts = ("met", "triggered")
    w, h = cell
    left, top = 110, 70
    img = np.full((top + h * len(table) + 20, left + w * len(cols) + 20, 3), 255, np.uint8)
    cv2.putText(img, title, (10, 22), cv2.FONT_HERSHEY_SIMPLEX, 0.55, (0, 0, 0), 1, cv2.LINE_AA)
    for j, col in enumerate(cols):
        label = {"with_infraction": "w/ infr.", "triggered": "trig."}.get(col, col)
        cv2.putText(img, label, (left + j * w + 4, top - 10), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (0, 0, 0), 1,
                    cv2.LINE_AA)
    for i, (kind, row) in enumerate(table.iterrows()):
        y = top + i * h
        cv2.putText(img, kind, (8, y + h - 12), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
        for j, col in enumerate(cols):
            value = int(row[col]) if col in row.index else 0
            share = 0.0 if col in counts else value / max(int(row["triggered"]), 1)
            shade = int(255 * (1 - min(share * 2, 1.0)))          # half the triggers or more: full red
            x = left + j * w
            cv2.rectangle(img, (x, y), (x + w - 2, y + h - 2), (235, 235, 235) if col in counts else (shade, shade, 255), -1)
            cv2.putText(img, str(value), (x + 6, y + h - 12), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1,
                        cv2.LINE_AA)
    return img


def write_scenario_plot(records: list[RouteRecord], folder: str | Path, name: str = "scenarios.png") -> Path | None:
    """`report --png`: the run's scenario heat map (None when it met no scenarios)."""
    from drivebench.reports.scenario_table import scenario_table
    table = scenario_table(records)
    if table.empty:
        return None
    path = Path(folder) / name
    path.parent.mkdir(parents=True, exist_ok=True)
    save_png(str(path), scenario_heatmap(table, f"scenario type x infraction ({len(records)} routes)"))
    return path


def write_scenario_comparison(runs: dict[str, list[RouteRecord]], folder: str | Path) -> list[Path]:
    """`compare --png`: one scenario heat map per run, stacked, same columns."""
    from drivebench.reports.scenario_table import scenario_table
    tables = {name: scenario_table(recs) for name, recs in runs.items()}
    tables = {k: t for k, t in tables.items() if not t.empty}
    if not tables:
        return []
    images = [scenario_heatmap(t, f"{name}: scenario type x infraction")
              for name, t in tables.items()]
    width = max(i.shape[1] for i in images)
    stacked = np.vstack([np.pad(i, ((0, 0), (0, width - i.shape[1]), (0, 0)), constant_values=255) for i in images])
    path = Path(folder) / "scenarios_compare.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    save_png(str(path), stacked)
    return [path]
