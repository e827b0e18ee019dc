"""The per-route manifest tells which routes of a re-collection drove the same frames."""
import json
from pathlib import Path

import numpy as np

from tests.benchmark_scripts import load_benchmark

data_manifest = load_benchmark("data_manifest")


def write_route(data: Path, route: str, speeds: list[float]) -> None:
    folder = data / "routes"
    folder.mkdir(parents=True, exist_ok=True)
    n = len(speeds)
    (folder / f"route_{route}.json").write_text(json.dumps(
        {"route": route, "frames": n, "steps": 5 * n, "driven_s": 0.5 * n, "route_completion": 100.0}))
    measurements = np.zeros((n, 11), np.float32)
    measurements[:, 0] = speeds
    np.savez(folder / f"route_{route}.npz", measurements=measurements, waypoints=np.zeros((n, 4, 2), np.float32))


def test_a_route_that_drove_otherwise_is_named(tmp_path):
    for name, second in (("old", [1.0, 2.0, 3.0]), ("new", [1.0, 2.0, 3.5])):
        write_route(tmp_path / name, "10", [0.0, 1.0])
        write_route(tmp_path / name, "2", second)
    old, new = data_manifest.manifest(tmp_path / "old"), data_manifest.manifest(tmp_path / "new")
    assert list(old.route) == ["2", "10"]                       # numeric order
    report = data_manifest.compare(new, old)
    assert report.startswith("1 of 2 routes drove the same frames")
    assert report.splitlines()[-1].split()[:3] == ["2", "3", "3"]   # route, frames before and after
    assert data_manifest.compare(old, old).startswith("2 of 2 routes")
