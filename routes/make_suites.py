"""Regenerate routes/longest6-like.xml, training.xml and mini.xml (deterministic).

    python routes/make_suites.py

longest6-like: per town, 6 routes spread over that town's Longest6 length range,
each the longest of a pool of candidate walks in its length bin; the 36 routes
take the 36 weather x daylight pairs once each. training: 24 routes per town,
none equal to an evaluation route, >= 3x the evaluation kilometres, random
weathers. mini: one 300-500 m route per town, for CI.
"""
from __future__ import annotations

import itertools
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from drivebench.routing.generate import make_routes, route_key  # noqa: E402
from drivebench.routing.route_file import write_routes  # noqa: E402
from drivebench.routing.suites import LONGEST6_LENGTHS, MINI_LENGTHS, ROUTES_DIR  # noqa: E402
from drivebench.routing.weather import DAYLIGHTS, WEATHERS, Weather  # noqa: E402
from drivebench.world.towns import TOWN_NAMES, load_town  # noqa: E402

SEED = 20221


def main() -> None:
    rng = np.random.default_rng(SEED)
    pairs = list(itertools.product(WEATHERS, DAYLIGHTS))
    order = rng.permutation(len(pairs))
    conditions = [Weather(*pairs[i], sun_azimuth_angle=float(rng.choice([0, 45, 90, 135, 180, 225, 270, 315])))
                  for i in order]
    evaluation, training, mini = [], [], []
    for t, town_name in enumerate(TOWN_NAMES):
        town = load_town(town_name)
        routes = make_routes(town, 6, LONGEST6_LENGTHS[town_name], rng, conditions[6 * t:6 * t + 6], 6 * t)
        evaluation += routes
        print(f"{town_name}: " + ", ".join(f"{r.length:.0f}" for r in routes) + " m", flush=True)
    taken = {route_key(r.waypoints) for r in evaluation}
    for t, town_name in enumerate(TOWN_NAMES):
        town = load_town(town_name)
        lo, hi = LONGEST6_LENGTHS[town_name]
        weathers = [Weather(*pairs[int(i)]) for i in rng.integers(len(pairs), size=24)]
        training += make_routes(town, 24, (lo * 0.6, hi), rng, weathers, 1000 + 24 * t, pool=2, exclude=taken, bins=4)
        mini += make_routes(town, 1, MINI_LENGTHS, rng, [conditions[(7 * t) % 36]], t, pool=4)
    ev_km = sum(r.length for r in evaluation) / 1000
    tr_km = sum(r.length for r in training) / 1000
    print(f"evaluation {ev_km:.1f} km, training {tr_km:.1f} km ({tr_km / ev_km:.1f}x)")
    write_routes(ROUTES_DIR / "longest6-like.xml", evaluation)
    write_routes(ROUTES_DIR / "training.xml", training)
    write_routes(ROUTES_DIR / "mini.xml", mini)


if __name__ == "__main__":
    main()
