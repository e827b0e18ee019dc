"""Where on a sidewalk a learned driver hits pedestrians: the ego's distance to the line the walkers walk
(a sidewalk's centre line), in bands, with the sidewalk kilometres driven in each band and the pedestrian
collisions there. Two drivers that cover the same sidewalk distance can meet very different numbers of
walkers if one clips the kerb and the other drives along the walkers' line; the last rows say how many
hits each run would have had at the pooled per-band rates, which is the part of the gap that where it
drives explains.

    python benchmarks/sidewalk_walkers.py runs/transfuser_lamps_dagger2_l6_s0 runs/transfuser_lamps_dagger_c2_l6_s0

Reads each folder's traces (an evaluation with traces on this machine) and its collisions (the same
table `drivebench report` writes); the sampling is the collision report's exposure sampling
(`moving_samples`), so the kilometres add up to its "on a sidewalk" time times the speed.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from drivebench.reports.collision import DT, SAMPLE_EVERY, collisions_of, moving_samples  # noqa: E402
from drivebench.reports.road_exit import missing_traces, route_traces  # noqa: E402
from drivebench.reports.route_end import on_sidewalk  # noqa: E402
from drivebench.reports.tables import load_run  # noqa: E402
from drivebench.world.geometry import point_segment_distance  # noqa: E402
from drivebench.world.town_model import Town  # noqa: E402

BANDS = (0.0, 0.75, 1.5, 2.5, np.inf)   # [m] ego centre to the walkers' line; a car's half width is about 1 m


def walk_line_distance(town: Town, xy: np.ndarray) -> np.ndarray:
    """Per point, the distance [m] to the nearest sidewalk centre line (where walkers walk)."""
    if not len(xy):
        return np.zeros(0)
    start = np.array([s.start for s in town.sidewalks], float)
    end = np.array([s.end for s in town.sidewalks], float)
    return point_segment_distance(np.asarray(xy, float), start, end).min(1)


def band_of(distance: np.ndarray) -> np.ndarray:
    """The BANDS index of each distance."""
    return np.searchsorted(BANDS, distance, side="right") - 1


def band_names() -> list[str]:
    return [f"{a:g}-{b:g} m" if np.isfinite(b) else f">{a:g} m" for a, b in zip(BANDS[:-1], BANDS[1:])]


def run_bands(folder: str | Path) -> pd.DataFrame:
    """Per band: sidewalk km driven (moving samples) and pedestrian collisions with the ego on a sidewalk."""
    _, run, records = load_run(folder)
    if message := missing_traces(folder, records):
        raise SystemExit(message)
    hits = collisions_of(folder, run, records)
    if hits is None or "on_sidewalk" not in hits:
        raise SystemExit(f"{folder}: no collisions table with an on_sidewalk column; run `drivebench report "
                         f"{folder}` on a run with traces (session 35 or later)")
    walkers = hits[(hits["other"] == "pedestrian") & hits["on_sidewalk"].astype(bool)]
    n = len(BANDS) - 1
    km, count = np.zeros(n), np.zeros(n, int)
    for r, town, _, trace in route_traces(folder, run, records):
        speed = np.asarray(trace["speed"], float)
        xy = np.stack([trace["x"], trace["y"]], 1).astype(float)
        sidewalk = np.asarray(on_sidewalk(trace["events"], len(speed)), bool)
        moving = moving_samples(trace)
        samples = moving[sidewalk[moving]]
        np.add.at(km, band_of(walk_line_distance(town, xy[samples])), speed[samples] * SAMPLE_EVERY * DT / 1000.0)
        mine = walkers[(walkers["route"].astype(str) == str(r.route_id)) & (walkers["rep"] == r.repetition)]
        steps = np.clip(mine["step"].to_numpy(int), 0, len(speed) - 1)
        np.add.at(count, band_of(walk_line_distance(town, xy[steps])), 1)
    return pd.DataFrame({"band": band_names(), "km": km.round(3), "hits": count})


def standardised(tables: dict[str, pd.DataFrame]) -> pd.Series:
    """Each run's hits expected at the pooled per-band rates (hits per km over all runs)."""
    km = sum(t["km"].to_numpy() for t in tables.values())
    rate = np.divide(sum(t["hits"].to_numpy() for t in tables.values()), km, out=np.zeros(len(km)), where=km > 0)
    return pd.Series({name: float((t["km"].to_numpy() * rate).sum()) for name, t in tables.items()})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folders", nargs="+", help="evaluation folders with traces")
    args = parser.parse_args()
    tables = {Path(f).name: run_bands(f) for f in args.folders}
    pd.set_option("display.width", 200)
    for what in ("km", "hits"):
        print(f"sidewalk {what} by the ego's distance to the walkers' line")
        print(pd.DataFrame({n: t.set_index("band")[what] for n, t in tables.items()}).to_string(), "\n")
    rates = pd.DataFrame({n: (t["hits"] / t["km"].where(t["km"] > 0)).round(1).to_numpy() for n, t in tables.items()},
                         index=band_names())
    print("pedestrian hits per sidewalk km\n" + rates.to_string(), "\n")
    expected = standardised(tables)
    summary = pd.DataFrame({"sidewalk km": {n: t["km"].sum() for n, t in tables.items()},
                            "hits": {n: t["hits"].sum() for n, t in tables.items()},
                            "expected at pooled band rates": expected.round(1)})
    print(summary.to_string())


if __name__ == "__main__":
    main()
