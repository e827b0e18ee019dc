"""benchmarks/shift_probe.py: the ridge probe finds a shift that a feature holds linearly and reports
none where the feature is noise, on held-out routes."""
import numpy as np
import pandas as pd

from tests.benchmark_scripts import load_benchmark


def test_the_probe_finds_a_linear_shift_and_nothing_in_noise():
    probe = load_benchmark("shift_probe")
    rng = np.random.default_rng(0)
    part = probe.route_thirds(pd.Series([f"r{i // 20}" for i in range(900)]))
    assert set(np.unique(part)) == {0, 1, 2}
    shift = rng.uniform(-1.5, 1.5, 900)
    noise = rng.normal(size=(900, 40))
    holds = noise.copy()
    holds[:, 3] = 2.0 * shift + 0.1 * noise[:, 3]    # one feature carries the shift, nearly clean
    assert probe.ridge_r2(holds, shift, part) > 0.9
    holds[:, 3] = 2.0 * shift + noise[:, 3]          # as much signal as noise in it: R^2 var(2s) / var = 0.75
    assert 0.6 < probe.ridge_r2(holds, shift, part) < 0.8
    assert probe.ridge_r2(noise, shift, part) < 0.1
    wide = rng.normal(size=(900, 2000))              # more features than frames: the dual solve
    wide[:, :200] += shift[:, None]                  # spread over many features, as over a map's cells
    assert probe.ridge_r2(wide, shift, part) > 0.5
    wide = rng.normal(size=(900, 2000))
    wide[:, 7] += shift                              # in one feature of 2000, 300 frames to fit: not found
    assert probe.ridge_r2(wide, shift, part) < 0.2   # (the probe's limit: a negative reading is weak)


def test_route_thirds_are_the_same_for_every_network_and_keep_a_route_together():
    probe = load_benchmark("shift_probe")
    routes = pd.Series(["1003", "1003", "1017", "1050", "1017"])
    a, b = probe.route_thirds(routes), probe.route_thirds(routes)
    assert (a == b).all() and a[0] == a[1] and a[2] == a[4]


def test_a_quadratic_probe_holds_each_column_and_each_product_once():
    probe = load_benchmark("shift_probe")
    x = np.array([[1.0, 2.0], [3.0, -1.0]])
    assert probe.quadratic(x).tolist() == [[1, 2, 1, 2, 4], [3, -1, 9, -3, 1]]
    rng = np.random.default_rng(0)
    many = rng.normal(size=(900, 2))
    part = probe.route_thirds(pd.Series([f"r{i // 20}" for i in range(900)]))
    y = many[:, 0] * many[:, 1]           # a product the quadratic probe reads and a linear one does not
    assert probe.ridge_r2(probe.quadratic(many), y, part) > 0.99 > 0.1 > probe.ridge_r2(many, y, part)
