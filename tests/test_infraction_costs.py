"""benchmarks/infraction_costs.py: a type forgiven counts at coefficient 1 (off the lanes: no time
off them), the DS is the leaderboard's on the records, and forgiving every type leaves the mean RC."""
from pathlib import Path

import pytest

from drivebench.reports.tables import load_run
from drivebench.scoring.penalties import penalties
from drivebench.scoring.records import RouteRecord
from tests.benchmark_scripts import load_benchmark

RESULTS = Path(__file__).resolve().parents[1] / "docs" / "results"


def record(rc: float, keys: list[str], outside: float = 0.0) -> RouteRecord:
    infractions = [{"key": k, "message": k, "position": [0.0, 0.0], "time": float(t)} for t, k in enumerate(keys)]
    return RouteRecord("0", 0, 0, 0, "Town01", "ClearNoon", "day", "Failed", 1000.0, rc, 0.0, 10.0, 1.0,
                       infractions, outside)


def test_a_forgiven_type_counts_at_coefficient_one_and_the_rest_as_before():
    ic = load_benchmark("infraction_costs")
    p = penalties("longest6")
    r = record(50.0, ["collisions_vehicle", "red_light", "red_light"], outside=10.0)
    assert ic.forgiven_is(r, p) == pytest.approx(0.6 * 0.7 * 0.7 * 0.9)
    assert ic.forgiven_is(r, p, "collisions_vehicle") == pytest.approx(0.7 * 0.7 * 0.9)
    assert ic.forgiven_is(r, p, "outside_route_lanes") == pytest.approx(0.6 * 0.7 * 0.7)
    assert ic.forgiven_is(r, p, fewer_red=1) == pytest.approx(0.6 * 0.7 * 0.9)
    assert ic.forgiven_is(r, p, fewer_red=5) == pytest.approx(0.6 * 0.9)
    # a route that never ran counts 0 in the mean, as on the leaderboard
    assert ic.driving_score([r, record(100.0, [])], 3, [0.5, 1.0]) == pytest.approx((25.0 + 100.0) / 3)


def test_a_committed_run_scores_its_leaderboard_ds_and_forgiving_all_leaves_its_rc():
    ic = load_benchmark("infraction_costs")
    folder = RESULTS / "transfuser_lamps_dagger2_l6_s0"
    results, _, _ = load_run(folder)
    row = ic.run_costs(folder)
    scores = results["_checkpoint"]["global_record"]["scores"]
    assert row["DS"] == pytest.approx(scores["score_composed"], abs=0.005)
    assert row["RC only"] == pytest.approx(scores["score_route"], abs=0.005)
    assert row["IS only"] == pytest.approx(100 * scores["score_penalty"], abs=0.005)
    gains = [row[f"+{short}"] for short in ic.SHORT.values()]
    assert all(g >= 0 for g in gains) and max(gains) > 0
    # each gain is at most what forgiving every type gives (the product's other factors stay)
    assert sum(gains) <= row["RC only"] - row["DS"] + 1e-6


def test_the_creeps_red_lights_need_the_runs_traces_and_say_so():
    ic = load_benchmark("infraction_costs")
    with pytest.raises(SystemExit, match="no traces"):
        ic.run_costs(RESULTS / "transfuser_lamps_dagger2_l6_s0", creep=True)
