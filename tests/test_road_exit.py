"""Where the ego left the road, from traces made by hand on a real route: on which kind of place, to
which side, and whether the agent's plan had left the road first."""
import numpy as np
import pytest

from drivebench.reports.road_exit import (RoadExit, off_road_spans, place_of, plan_lead, road_exits, side_of)
from drivebench.routing.global_plan import road_options
from drivebench.routing.planner import plan_route
from drivebench.routing.suites import load_suite
from drivebench.sensors.ground_paint import on_asphalt, town_paint
from drivebench.world.towns import load_town

DT = 0.1


@pytest.fixture(scope="module")
def route():
    spec = load_suite("mini")[0]
    town = load_town(spec.town)
    return town, plan_route(town, spec.waypoints)


def test_the_road_is_what_the_ground_paint_shows_as_asphalt(route):
    town, dense = route
    paint = town_paint(town.name)
    on_lane, beside, off_map = dense.points[50], dense.points[50] + [0.0, 40.0], np.array([1e6, 1e6])
    assert on_asphalt(paint, np.array([on_lane, beside, off_map])).tolist() == [True, False, False]


def test_spans_shorter_than_the_limit_are_not_exits():
    off = np.array([0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1, 1], bool)
    assert off_road_spans(off, 3) == [(4, 8), (9, 12)]


def test_the_side_of_a_turn_is_named_by_where_the_ego_went():
    assert side_of("left turn", +2.0) == "inside" and side_of("left turn", -2.0) == "outside"
    assert side_of("right bend", +2.0) == "outside" and side_of("right turn", -2.0) == "inside"
    assert side_of("road", -2.0) == "right"


def test_the_plan_leads_by_the_seconds_its_far_point_was_off_the_road():
    steps = 100
    predicted = np.zeros((steps, 4, 2), np.float32)
    on_road = np.ones(steps, bool)
    on_road[70:] = False                          # off the road from step 70: 2.0 s before step 90
    assert plan_lead(predicted, on_road, 90) == 2.0
    assert plan_lead(predicted, np.ones(steps, bool), 90) == 0.0
    assert plan_lead(np.full((steps, 4, 2), np.nan, np.float32), on_road, 90) is None


def route_xy(dense, s: np.ndarray) -> np.ndarray:
    """Points `s` metres along the route (sampled every metre)."""
    grid = np.arange(len(dense.points))
    return np.stack([np.interp(s, grid, dense.points[:, k]) for k in (0, 1)], -1)


def drive(dense, start: int, stay: int, away: float, plan_away: bool) -> dict:
    """A trace along the route from `start` at 5 m/s for `stay` steps, then 3 s drifting `away`
    metres per step to the side (left +). Its plan (4 points 0.5 s apart) is where the ego went, or
    with `plan_away` False the route ahead of where the ego left it."""
    along = start + np.arange(stay) * 0.5
    xy = route_xy(dense, along)
    head = np.interp(along, np.arange(len(dense.points)), np.unwrap(dense.headings))
    h = head[-1]
    forward, left = np.array([np.cos(h), np.sin(h)]), np.array([-np.sin(h), np.cos(h)])
    xy = np.r_[xy, xy[-1] + np.arange(1, 31)[:, None] * (0.5 * forward + away * left)]
    head = np.r_[head, np.full(30, h)]
    along = np.r_[along, along[-1] + 0.5 * np.arange(1, 31)]
    n = len(xy)
    if plan_away:
        plan = xy[np.minimum(np.arange(n)[:, None] + 5 * np.arange(1, 5)[None, :], n - 1)]
    else:
        plan = route_xy(dense, along[:, None] + 2.5 * np.arange(1, 5)[None, :])
    return {"x": xy[:, 0], "y": xy[:, 1], "heading": head, "speed": np.full(n, 5.0), "time": np.arange(n) * DT,
            "route_completion": along / (len(dense.points) - 1) * 100, "predicted": plan.astype(np.float32)}


def first_index(dense, town, place: str) -> int:
    options = road_options(dense, town)
    return next(i for i in range(40, len(dense.points) - 40) if place_of(town, dense, options, i) == place)


def test_drifting_off_a_straight_road_is_one_final_exit_led_by_the_plan(route):
    town, dense = route
    start = first_index(dense, town, "road")
    exits = road_exits(drive(dense, start, 40, -0.4, plan_away=True), town, dense)
    assert len(exits) == 1
    e = exits[0]
    assert isinstance(e, RoadExit) and e.place == "road" and e.side == "right" and e.final
    assert e.route_offset < -1.5 and e.by == "plan" and e.plan_lead > 0.0


def test_a_plan_that_stays_on_the_road_puts_the_exit_on_tracking(route):
    town, dense = route
    start = first_index(dense, town, "road")
    e = road_exits(drive(dense, start, 40, +0.4, plan_away=False), town, dense)[0]
    assert e.side == "left" and e.by == "tracking" and e.tracking > 1.0


def test_leaving_a_left_turn_to_the_right_is_its_outside(route):
    town, dense = route
    turn = first_index(dense, town, "left turn")
    e = road_exits(drive(dense, turn - 5, 10, -0.4, plan_away=True), town, dense)[0]
    assert e.place == "left turn" and e.side == "outside"


def test_a_trace_that_stays_on_the_road_has_no_exit(route):
    town, dense = route
    assert road_exits(drive(dense, first_index(dense, town, "road"), 40, 0.0, plan_away=True), town, dense) == []


def test_the_frame_reads_a_written_trace_against_its_suite_s_route(route, tmp_path):
    from types import SimpleNamespace
    from drivebench.reports.road_exit import road_exit_frame
    from drivebench.runner.trace import COLUMNS, TraceWriter
    from drivebench.scoring.records import RouteRecord
    town, dense = route
    made = drive(dense, first_index(dense, town, "road"), 40, -0.4, plan_away=True)
    writer = TraceWriter()
    for k in range(len(made["x"])):
        row = {c: 0.0 for c in COLUMNS} | {c: float(made[c][k]) for c in made if c in COLUMNS}
        writer.add(tuple(row[c] for c in COLUMNS), SimpleNamespace(contacts=[], crossings=[], stop_zones=[]),
                   made["predicted"][k])
    (tmp_path / "traces").mkdir()
    writer.save(tmp_path / "traces" / "route_0_rep0.npz")
    records = [RouteRecord(rid, int(rid), 0, 0, "Town01", "Clear", "Noon", "Failed - Agent got blocked",
                           100.0, 50.0, 1.0, 60.0, 1.0) for rid in ("0", "1")]   # 1: no trace
    frame = road_exit_frame(tmp_path, {"suite": "mini"}, records)
    assert frame[["route", "status", "place", "side", "by"]].values.tolist() == [["0", "got blocked", "road", "right", "plan"]]
    none = road_exit_frame(tmp_path, {"suite": "mini"}, records[1:])
    assert none.empty and list(none.columns) == list(frame.columns)
    from drivebench.reports.road_exit import missing_traces
    assert missing_traces(tmp_path, records) is None                      # one of the two has its trace
    assert "no traces" in missing_traces(tmp_path, records[1:])           # a folder without its routes' traces


def test_compare_counts_road_exits_side_by_side_and_marks_a_run_without_them(tmp_path):
    import shutil
    from pathlib import Path
    from drivebench.reports.compare import compare
    mini = Path(__file__).resolve().parents[1] / "docs" / "results" / "lightfuser_compact_mini_seed0_session13"
    header = "route,rep,status,step,time,speed,place,side,route_offset,heading_error,plan_lead,tracking,final,by\n"
    exit_row = "3,0,got blocked,10,1.0,3.0,{},-1.9,-20.0,1.5,0.4,True,plan\n"
    folders = []
    for name, rows in (("a", ["left turn,outside", "left turn,outside"]), ("b", ["road,right"]), ("c", None)):
        folder = tmp_path / name
        shutil.copytree(mini, folder, ignore=shutil.ignore_patterns("traces"))
        if rows is not None:
            (folder / "road_exits.csv").write_text(header + "".join(exit_row.format(r) for r in rows))
        folders.append(str(folder))
    lines = compare(folders).split("where the ego left the road")[1].splitlines()
    table = {" ".join(line.split()[:-3]): line.split()[-3:] for line in lines[2:]}
    assert table == {"left turn outside": ["2", "0", "-"], "road right": ["0", "1", "-"]}


def test_turn_tracking_bins_the_share_of_the_plan_s_curve_the_ego_drove_by_speed():
    import pandas as pd
    from tests.benchmark_scripts import load_benchmark
    tracking = load_benchmark("turn_tracking")
    samples = pd.DataFrame({"speed": [1.5, 1.6, 3.5, 3.6], "route": 0.05, "plan": [0.2, 0.2, 0.1, 0.1],
                            "ego": [0.04, 0.04, 0.05, 0.05]})
    table = tracking.by_speed(samples)
    assert table["samples"].tolist() == [2, 2] and table["ego_over_plan"].tolist() == [0.2, 0.5]


def test_turn_tracking_by_place_reports_the_offset_toward_the_inside():
    import pandas as pd
    from tests.benchmark_scripts import load_benchmark
    tracking = load_benchmark("turn_tracking")
    samples = pd.DataFrame({"place": ["right turn"] * 3 + ["left bend"], "speed": 2.0,
                            "inside": [1.5, 1.2, -0.2, -0.8], "route": 0.05, "plan": [0.1, 0.15, 0.2, 0.05]})
    table = tracking.by_place(samples)
    assert table.loc["right turn", "inside"] == 1.2 and table.loc["left bend", "inside"] == -0.8
    assert table.loc["right turn", "beyond_1m_inside"] == round(2 / 3, 3)
    assert table.loc["right turn", "plan_over_route"] == 3.0


def test_the_signed_lateral_table_tells_a_driver_right_of_its_route_from_one_left_of_it():
    import pandas as pd
    from tests.benchmark_scripts import load_benchmark
    tracking = load_benchmark("turn_tracking")
    samples = pd.DataFrame({"place": ["road"] * 4 + ["left turn"] * 2,
                            "ego_left": [-0.6, -0.7, -0.2, 0.1, 0.8, 0.2], "plan_left": [-0.5, -0.5, -0.1, 0.0, 1.0, 0.6]})
    table = tracking.by_place_signed(samples)
    assert table.loc["road", "samples"] == 4 and table.loc["road", "ego_left"] == -0.4
    assert table.loc["road", "beyond_right"] == 0.5 and table.loc["road", "beyond_left"] == 0.0
    assert table.loc["left turn", "beyond_left"] == 0.5 and table.loc["left turn", "plan_left"] == 0.8
