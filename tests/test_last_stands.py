"""benchmarks/last_stands.py and route_end's stand_start: where a blocked route's last stand began and
what the plan asked for through it, from hand-made traces and rows."""
import json

import numpy as np
import pandas as pd
import pytest

from drivebench.reports.route_end import stand_start
from tests.benchmark_scripts import load_benchmark


def test_the_stand_starts_at_the_first_of_the_trailing_steps_below_the_blocked_speed():
    assert stand_start(np.array([3.0, 0.0, 2.0, 0.05, 0.0])) == 3
    assert stand_start(np.array([3.0, 2.0])) == 2          # the route ended moving
    assert stand_start(np.zeros(4)) == 0


def test_the_plan_through_a_stand_is_read_from_its_first_step_on():
    ls = load_benchmark("last_stands")
    trace = {"speed": np.zeros(6), "plan_speed": np.array([5.0, 5.0, 0.2, 0.1, np.nan, 0.3]),
             "plan_stop": np.array([False, False, True, True, False, False])}
    speed, stop = ls.plan_through(trace, 2)
    assert speed == pytest.approx(0.2)                      # median of 0.2, 0.1, 0.3 (the NaN step has no plan)
    assert stop == pytest.approx(2 / 3)
    assert all(np.isnan(ls.plan_through({"speed": np.zeros(2), "plan_speed": np.full(2, np.nan),
                                         "plan_stop": np.zeros(2, bool)}, 0)))


def test_the_summary_counts_stands_out_of_lane_and_in_turns_per_cause():
    ls = load_benchmark("last_stands")
    rows = pd.DataFrame({"route": [1, 2, 3], "rep": 0, "cause": ["braking", "braking", "pushing against layout:pole"],
                         "place": ["right turn", "road", "left bend"], "offset_m": [0.6, -3.0, 4.0],
                         "completion": [10.0, 20.0, 30.0], "plan_speed": [0.2, 0.1, 2.0], "plan_stop": [1.0, 0.5, 0.0]})
    s = ls.summary(rows)
    assert s.loc["braking", "routes"] == 2 and s.loc["braking", "out of lane"] == 1 and s.loc["braking", "in a turn"] == 1
    assert s.loc["braking", "median |offset| m"] == pytest.approx(1.8) and s.loc["braking", "plan stop"] == 0.75
    assert s.loc["pushing against layout:pole", "in a turn"] == 0      # a bend is not a junction's turn


def test_a_folder_without_traces_is_refused_with_what_to_pass(tmp_path):
    ls = load_benchmark("last_stands")
    (tmp_path / "records").mkdir()
    (tmp_path / "results.json").write_text(json.dumps({}))
    with pytest.raises(SystemExit, match="no traces"):
        ls.stand_rows(tmp_path)
