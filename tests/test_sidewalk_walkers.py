"""benchmarks/sidewalk_walkers.py: the distance to the walkers' line, its bands, and the hits a run
would have had at the pooled per-band rates (the part of a gap that where it drives explains)."""
import numpy as np
import pandas as pd

from tests.benchmark_scripts import load_benchmark


def test_a_point_on_a_sidewalk_centre_line_is_at_zero_and_one_beside_it_at_its_offset(town01):
    sw = load_benchmark("sidewalk_walkers")
    s = town01.sidewalks[0]
    start, end = np.array(s.start, float), np.array(s.end, float)
    mid = (start + end) / 2
    normal = np.array([-(end - start)[1], (end - start)[0]]) / np.linalg.norm(end - start)
    d = sw.walk_line_distance(town01, np.stack([mid, mid + 0.2 * normal]))
    assert d[0] < 1e-6
    assert d[1] <= 0.2 + 1e-6          # another sidewalk may be nearer, never farther
    assert sw.walk_line_distance(town01, np.zeros((0, 2))).shape == (0,)


def test_bands_split_at_their_edges_and_name_the_last_open():
    sw = load_benchmark("sidewalk_walkers")
    assert list(sw.band_of(np.array([0.0, 0.74, 0.75, 2.0, 9.0]))) == [0, 0, 1, 2, 3]
    assert sw.band_names()[-1] == ">2.5 m"


def test_a_run_that_drives_where_the_rate_is_high_is_expected_to_hit_more():
    sw = load_benchmark("sidewalk_walkers")
    names = sw.band_names()
    near = pd.DataFrame({"band": names, "km": [1.0, 0.0, 0.0, 1.0], "hits": [10, 0, 0, 0]})
    far = pd.DataFrame({"band": names, "km": [0.0, 0.0, 0.0, 2.0], "hits": [0, 0, 0, 2]})
    expected = sw.standardised({"near": near, "far": far})
    # pooled rates: 10 hits / 1 km on the line, 2 hits / 3 km beyond 2.5 m
    assert np.isclose(expected["near"], 10.0 + 2 / 3)
    assert np.isclose(expected["far"], 4 / 3)
