"""The per-route manifest tells which routes of a re-collection drove the same frames."""
import json
from pathlib import Path

import numpy as np

from tests.benchmark_scripts import load_benchmark

data_manifest = load_benchmark("data_manifest")


def write_route(data: Path, route: str, speeds: list[float], shift_m: float = 0.0) -> None:
    folder = data / "routes"
    folder.mkdir(parents=True, exist_ok=True)
    n = len(speeds)
    (folder / f"route_{route}.json").write_text(json.dumps(
        {"route": route, "frames": n, "steps": 5 * n, "driven_s": 0.5 * n, "route_completion": 100.0}))
    measurements = np.zeros((n, 11), np.float32)
    measurements[:, 0] = speeds
    measurements[:, 1] = np.arange(n) * 2.0 + shift_m * np.arange(n) / max(n - 1, 1)   # x along the path; the end moves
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


def test_other_bits_on_the_same_path_are_told_from_another_path(tmp_path):
    """Another CPU's float rounding changes the digest but not the path; a car that drove elsewhere
    changes the path too."""
    write_route(tmp_path / "old", "1", [1.0, 2.0, 3.0])
    write_route(tmp_path / "old", "2", [1.0, 2.0, 3.0])
    write_route(tmp_path / "new", "1", [1.0, 2.0, 3.0], shift_m=1e-4)      # a rounding: same path to 0.1 mm
    write_route(tmp_path / "new", "2", [1.0, 2.0, 3.0], shift_m=1.0)       # 1 m further: another path
    old, new = data_manifest.manifest(tmp_path / "old"), data_manifest.manifest(tmp_path / "new")
    assert old.loc[0, "path_m"] == 4.0 and old.loc[0, "end_x"] == 4.0
    report = data_manifest.compare(new, old)
    assert report.startswith("0 of 2 routes drove the same frames")
    assert "of the 2 that differ, 1 drove the same path" in report and "and 1 another" in report
    rows = {line.split()[0]: line.split()[-1] for line in report.splitlines()[3:]}
    assert rows == {"1": "True", "2": "False"}
    without_path = old.drop(columns=["path_m", "end_x", "end_y"])        # a manifest from before the columns
    assert "is not known" in data_manifest.compare(new, without_path)
