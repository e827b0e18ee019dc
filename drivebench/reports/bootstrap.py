"""Bootstrap confidence intervals on a driving-score difference between two agents.

Both agents drive the same routes with the same evaluation seeds, so the comparison is paired:
route r under seed s is the same world for both. A replicate draws the seeds with replacement and,
independently, the routes with replacement (routes are the population a suite samples; seeds are
repetitions of the world's randomness), and takes the mean DS of each agent over the drawn
(seed, route) cells. The percentile interval of the replicates' difference A - B and ratio B / A
is reported with the point estimates.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PairedBootstrap:
    mean_a: float
    mean_b: float
    difference: float              # mean_a - mean_b
    difference_interval: tuple[float, float]
    ratio: float                   # mean_b / mean_a
    ratio_interval: tuple[float, float]
    seeds: int
    routes: int
    resamples: int
    level: float


def paired_bootstrap(a: np.ndarray, b: np.ndarray, resamples: int = 10_000, level: float = 0.95,
                     seed: int = 0) -> PairedBootstrap:
    """a, b: (seeds, routes) DS of agents A and B, cell for cell the same route and seed."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.shape != b.shape or a.ndim != 2 or not a.size:
        raise ValueError(f"paired_bootstrap: expected two (seeds, routes) arrays of one shape, got {a.shape} "
                         f"and {b.shape}")
    n_seeds, n_routes = a.shape
    rng = np.random.default_rng(seed)
    s = rng.integers(0, n_seeds, size=(resamples, n_seeds))
    r = rng.integers(0, n_routes, size=(resamples, n_routes))
    # mean over the drawn cells = mean over drawn seeds of the mean over drawn routes
    ma = a[s[:, :, None], r[:, None, :]].mean(axis=(1, 2))
    mb = b[s[:, :, None], r[:, None, :]].mean(axis=(1, 2))
    tail = (1 - level) / 2 * 100
    with np.errstate(divide="ignore", invalid="ignore"):
        ratios = np.where(ma > 0, mb / ma, np.nan)
    mean_a, mean_b = float(a.mean()), float(b.mean())
    return PairedBootstrap(
        mean_a=mean_a, mean_b=mean_b, difference=mean_a - mean_b,
        difference_interval=tuple(float(x) for x in np.percentile(ma - mb, [tail, 100 - tail])),
        ratio=mean_b / mean_a if mean_a > 0 else float("nan"),
        ratio_interval=tuple(float(x) for x in np.nanpercentile(ratios, [tail, 100 - tail])),
        seeds=n_seeds, routes=n_routes, resamples=resamples, level=level)


def ds_matrix(route_frames: list) -> tuple[np.ndarray, list[str]]:
    """(seeds, routes) DS from one `statistics.route_frame` per seed, routes in a common order; a
    route missing from any seed's run is an error (the cells must pair)."""
    routes = sorted(set(route_frames[0]["route"]), key=lambda x: (len(str(x)), str(x)))
    rows = []
    for frame in route_frames:
        by_route = frame.groupby("route")["DS"].mean()
        missing = [x for x in routes if x not in by_route.index]
        if missing or len(by_route) != len(routes):
            raise ValueError(f"the runs to pair cover different routes (missing {missing[:5]}); evaluate the same "
                             "routes with the same seeds")
        rows.append([float(by_route[x]) for x in routes])
    return np.array(rows), [str(x) for x in routes]
