"""benchmarks/side_of_route.py: a lateral offset falls on the side of the route it lies on (out of
lane beyond half a lane), and a side's collision rate is its collisions over its moving minutes."""
import pandas as pd
import pytest

from tests.benchmark_scripts import load_benchmark


def test_offsets_fall_on_their_side_out_of_lane_beyond_half_a_lane():
    sr = load_benchmark("side_of_route")
    sides = [sr.SIDES[s] for s in sr.side([-2.0, -1.0, 0.0, 0.49, 1.0, 1.76, 3.5])]
    assert sides == ["right, out of lane", "right", "on the line", "on the line", "left", "left, out of lane",
                     "left, out of lane"]


def test_a_sides_rate_is_its_collisions_per_moving_minute_and_shares_sum_to_one():
    sr = load_benchmark("side_of_route")
    # 0.5 s per moving sample: 240 samples on the line (2 min), 24 left out of lane (12 s)
    time = pd.DataFrame({"place": ["road"] * 264, "side": ["on the line"] * 240 + ["left, out of lane"] * 24})
    hits = pd.DataFrame({"place": ["road"] * 3, "side": ["on the line", "left, out of lane", "left, out of lane"]})
    table = sr.side_table(time, hits, ["side"])
    assert table.loc["on the line", "moving s"] == pytest.approx(120.0)
    assert table.loc["on the line", "per minute"] == pytest.approx(0.5)
    assert table.loc["left, out of lane", "per minute"] == pytest.approx(10.0)
    assert table.loc["all", "collisions"] == 3
    assert table.drop("all")["share of time"].sum() == pytest.approx(1.0)
    assert table.loc["left, out of lane", "share of collisions"] == pytest.approx(2 / 3, abs=1e-3)
    by_place = sr.side_table(time, hits, ["place", "side"])
    assert by_place.loc[("all", "all"), "moving s"] == pytest.approx(132.0)
