"""Scenario files in the leaderboard-1.0 format and the route parser's trigger matching."""
import json
import sys
from pathlib import Path

import numpy as np
import pytest

from drivebench.routing.planner import DenseRoute, plan_route
from drivebench.routing.route_file import RouteFileError
from drivebench.routing.scenario_file import Pose, ScenarioTrigger, read_scenarios, write_scenarios
from drivebench.routing.scenario_match import match_point, match_scenarios
from drivebench.routing.suites import SCENARIO_FILE, load_suite
from drivebench.world.towns import load_town

ROOT = Path(__file__).resolve().parents[1]


def straight_route(n: int = 100) -> DenseRoute:
    pts = np.stack([np.arange(n + 1, dtype=float), np.zeros(n + 1)], 1)
    return DenseRoute("Town01", (0,), pts, np.zeros(n + 1), np.zeros(n + 1, dtype=int), (), 0)


def trigger(x, y, yaw, kind="Scenario1", actors=None):
    return ScenarioTrigger("Town01", kind, Pose(x, y, yaw), actors or {})


def test_round_trip_in_the_leaderboard_layout(tmp_path):
    path = tmp_path / "s.json"
    t = [trigger(1.0, 2.0, 90.0, "Scenario3"),
         trigger(5.0, 6.0, 0.0, "Scenario7", {"left": (Pose(7.0, 8.0, -90.0),)})]
    write_scenarios(path, t)
    data = json.loads(path.read_text())
    conf = data["available_scenarios"][0]["Town01"][1]["available_event_configurations"][0]
    assert conf["transform"]["x"] == "5.000" and conf["other_actors"]["left"][0]["yaw"] == "-90.000"
    back = read_scenarios(path)
    assert back == t and back[1].other_actors == t[1].other_actors


@pytest.mark.parametrize("conf, message", [
    ({"scenario_type": "Scenario2", "available_event_configurations": []}, r"Town01 scenario #0: scenario_type 'Scenario2'"),
    ({"scenario_type": "Scenario3", "available_event_configurations": [{"transform": {"y": "1"}}]},
     r"Town01 scenario #0 \(Scenario3\) configuration #0 transform: missing field 'x'"),
    ({"scenario_type": "Scenario7", "available_event_configurations": [
        {"transform": {"x": "1", "y": "2"}, "other_actors": {"back": []}}]}, "other_actors side 'back'"),
])
def test_bad_scenario_files_name_file_town_and_field(tmp_path, conf, message):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"available_scenarios": [{"Town01": [conf]}]}))
    with pytest.raises(RouteFileError, match=message):
        read_scenarios(path)


def test_matching_radius_and_heading_as_the_route_parser():
    route = straight_route()
    assert match_point(route, trigger(10.0, 1.0, 5.0)) == 9            # the first point within 2 m: (9, 0)
    assert match_point(route, trigger(10.0, 1.9, 5.0)) == 10           # (9, 0) is 2.15 m away
    assert match_point(route, trigger(10.0, 2.1, 0.0)) is None         # too far
    assert match_point(route, trigger(10.0, 0.0, 12.0)) is None        # heading off by more than 10 deg
    assert match_point(route, trigger(10.0, 0.0, 365.0)) is not None   # yaw mod 360
    assert match_point(route, trigger(10.0, 0.0, 180.0)) is None       # the other way


def test_one_scenario_per_position_drawn_per_seed():
    route, town = straight_route(), load_town("Town01")
    both = [trigger(40.0, 0.0, 0.0, "Scenario1"), trigger(40.5, 0.5, 3.0, "Scenario3"), trigger(80.0, 0.0, 0.0)]
    picks = [match_scenarios(route, town, both, "r", seed) for seed in range(20)]
    assert all(len(p) == 2 and p[1].index == 79 for p in picks)         # two positions, in route order
    assert {p[0].type for p in picks} == {"Scenario1", "Scenario3"}      # either type, by the draw
    assert picks[3] == match_scenarios(route, town, both, "r", 3)        # same seed, same choice


def test_junction_types_follow_the_routes_manoeuvre():
    triggers = read_scenarios(SCENARIO_FILE)
    needed = {"Scenario7": {"straight"}, "Scenario8": {"left"}, "Scenario9": {"right"}, "Scenario4": {"left", "right"}}
    met = []
    for r in load_suite("longest6-like")[:12]:
        town = load_town(r.town)
        met += match_scenarios(plan_route(town, r.waypoints), town, triggers, r.id, 0)
    kinds = {m.type for m in met}
    assert {"Scenario1", "Scenario3", "Scenario4", "Scenario7", "Scenario8"} <= kinds
    assert all(m.manoeuvre in needed[m.type] for m in met if m.type in needed)


def test_the_shipped_scenario_file_is_what_the_script_makes(tmp_path, monkeypatch):
    sys.path.insert(0, str(ROOT / "routes"))
    import make_scenarios
    monkeypatch.setattr(make_scenarios, "ROUTES_DIR", tmp_path)
    make_scenarios.main()
    assert (tmp_path / "scenarios.json").read_text() == SCENARIO_FILE.read_text()


def test_scenario_table_counts_types_and_infractions_in_their_windows():
    from drivebench.reports.scenario_table import compare_scenarios, scenario_table
    from drivebench.scoring.records import RouteRecord, scenario_outcomes
    infractions = [{"key": "collisions_pedestrian", "message": "", "position": [0, 0], "time": 30.0},
                   {"key": "red_light", "message": "", "position": [0, 0], "time": 80.0}]
    met = [{"id": 0, "type": "Scenario3", "x": 0, "y": 0, "triggered_at": 25.0, "adversary": True},
           {"id": 1, "type": "Scenario3", "x": 0, "y": 0, "triggered_at": 50.0, "adversary": True},
           {"id": 2, "type": "Scenario1", "x": 0, "y": 0, "triggered_at": None, "adversary": True}]
    outcomes = scenario_outcomes(met, infractions)
    assert [o["infractions"] for o in outcomes] == [["collisions_pedestrian"], [], []]   # 80 s is past 50 + 15
    rec = RouteRecord("0", 0, 0, 0, "Town01", "Cloudy", "Noon", "Completed", 100.0, 100.0, 0.5, 90.0, 1.0,
                      infractions, scenarios=outcomes)
    table = scenario_table([rec])
    assert list(table.index) == ["Scenario1", "Scenario3"]
    assert table.loc["Scenario3", "met"] == 2 and table.loc["Scenario3", "ped"] == 1
    assert table.loc["Scenario1", "triggered"] == 0
    assert "A.met" in compare_scenarios({"A": [rec], "B": [rec]})


def test_two_runs_scenario_tables_share_their_columns_and_their_order():
    """A kind that one run never had still gets its column (0) there, and both runs list the kinds
    in one order: session 17's page put A's `lay` under B's `ped` heading."""
    from drivebench.reports.scenario_table import side_by_side, scenario_table
    from drivebench.scoring.records import RouteRecord, scenario_outcomes

    def record(keys: list[str], kind: str) -> RouteRecord:
        infractions = [{"key": k, "message": "", "position": [0, 0], "time": 30.0} for k in keys]
        met = [{"id": 0, "type": kind, "x": 0, "y": 0, "triggered_at": 25.0, "adversary": True}]
        return RouteRecord("0", 0, 0, 0, "Town01", "Cloudy", "Noon", "Completed", 100.0, 100.0, 0.5, 90.0,
                           1.0, infractions, scenarios=scenario_outcomes(met, infractions))

    a = scenario_table([record(["collisions_layout", "route_timeout"], "Scenario10")])
    b = scenario_table([record(["red_light", "collisions_pedestrian"], "Scenario3")])
    assert list(b.columns) == ["met", "triggered", "with_infraction", "ped", "red"]
    both = side_by_side({"A": a, "B": b})
    a_cols = [c[2:] for c in both.columns if c.startswith("A.")]
    assert a_cols == [c[2:] for c in both.columns if c.startswith("B.")]
    assert a_cols == ["met", "triggered", "with_infraction", "ped", "lay", "red", "tout"]
    assert list(both.index) == ["Scenario3", "Scenario10"]
    assert both.loc["Scenario10", "B.met"] == 0 and both.loc["Scenario3", "A.ped"] == 0


def test_the_heat_map_shades_an_infraction_by_its_share_of_the_triggered_scenarios():
    """1 infraction in 2 triggers of 10 met is half the triggers: full red (by met it would be pale)."""
    import pandas as pd

    from drivebench.reports.plots import scenario_heatmap
    table = pd.DataFrame({"met": [10], "triggered": [2], "with_infraction": [1], "ped": [1]},
                         index=pd.Index(["Scenario3"], name="type"))
    (w, h), left, top = (74, 34), 110, 70
    img = scenario_heatmap(table, cell=(w, h))
    pixel = lambda column: tuple(int(v) for v in img[top + 3, left + column * w + 3])   # noqa: E731
    assert pixel(2) == (0, 0, 255) and pixel(3) == (0, 0, 255)      # w/ infr. and ped: 1 of 2
    assert pixel(0) == pixel(1) == (235, 235, 235)                   # the counts are not shaded
    assert pixel(4) == (255, 255, 255)                               # veh: none
