"""Who ran into whom, from traces and records made by hand on a real route: the other's side, who
closed the gap, and whether the agent's plan asked to stop a second before."""
import numpy as np
import pytest

from drivebench.reports import collision as report
from drivebench.reports.collision import Collision, closing_speeds, collision_counts, collisions, legacy_plan_speed, plan_at
from drivebench.routing.planner import plan_route
from drivebench.routing.suites import load_suite
from drivebench.scoring.records import RouteRecord
from drivebench.world.towns import load_town

DT, HIT = 0.1, 40


@pytest.fixture(scope="module")
def route():
    spec = load_suite("mini")[0]
    town = load_town(spec.town)
    return town, plan_route(town, spec.waypoints)


def drive(dense, speed: float, plan_step: float) -> tuple[dict, np.ndarray, float]:
    """A trace along the route from its 60th metre at `speed` (points every 0.1 s), its plan four
    points `plan_step` metres apart along the ego's heading; also the ego's position and heading
    at step HIT."""
    n = 60
    along = 60.0 + np.arange(n) * speed * DT
    grid = np.arange(len(dense.points))
    xy = np.stack([np.interp(along, grid, dense.points[:, k]) for k in (0, 1)], -1)
    head = np.interp(along, grid, np.unwrap(dense.headings))
    fwd = np.stack([np.cos(head), np.sin(head)], -1)
    plan = xy[:, None] + fwd[:, None] * plan_step * np.arange(1, 5)[None, :, None]
    trace = {"x": xy[:, 0], "y": xy[:, 1], "heading": head, "speed": np.full(n, speed), "time": np.arange(n) * DT,
             "route_completion": along / (len(dense.points) - 1) * 100, "predicted": plan.astype(np.float32),
             "events": []}
    return trace, xy[HIT], float(head[HIT])


def record(key: str, other_id: int, kind: str) -> RouteRecord:
    msg = f"Agent collided against object with type={kind} and id={other_id} at (x=0.000, y=0.000, z=0.000)"
    return RouteRecord(route_id="0", index=0, repetition=0, seed=0, town="Town01", weather="ClearNoon",
                       daylight="Day", status="Failed", route_length=100.0, score_route=50.0, score_penalty=0.6,
                       duration_game=10.0, duration_system=1.0, infractions=[{"key": key, "message": msg, "position": [0.0, 0.0], "time": HIT * DT}])


def contact(trace: dict, other_id: int, other_type: str, position, heading, speed) -> None:
    trace["events"].append({"step": HIT, "contacts": [{
        "other_type": other_type, "other_id": other_id, "other_kind": "car", "position": [0.0, 0.0],
        "map_geometry": False, "other_position": list(map(float, position)), "other_heading": heading,
        "other_speed": speed}], "crossings": [], "stop_zones": []})


def test_closing_speeds_are_each_side_s_velocity_toward_the_other():
    ego, other = closing_speeds(np.zeros(2), 0.0, 5.0, np.array([3.0, 0.0]), np.pi, 2.0)
    assert ego == pytest.approx(5.0) and other == pytest.approx(2.0)          # head on
    ego, other = closing_speeds(np.zeros(2), 0.0, 0.0, np.array([-4.0, 0.0]), 0.0, 6.0)
    assert ego == pytest.approx(0.0) and other == pytest.approx(6.0)          # rear-ended
    ego, other = closing_speeds(np.zeros(2), 0.0, 5.0, np.array([0.0, 2.0]), None, 0.0)
    assert ego == pytest.approx(0.0, abs=1e-9) and other == 0.0               # beside, parallel


def test_a_legacy_trace_s_plan_speed_is_what_transfuser_s_controller_reads_from_the_first_two_points():
    plan = np.array([[[1.0, 0.0], [2.0, 0.0]], [[np.nan, np.nan], [np.nan, np.nan]]], np.float32)
    assert legacy_plan_speed(plan, 0) == pytest.approx(2.0)
    assert legacy_plan_speed(plan, 1) is None and legacy_plan_speed(plan, 5) is None
    assert plan_at({"predicted": plan}, 0) == (pytest.approx(2.0), False)


def test_the_legacy_rule_is_the_learned_agents_controller_s_defaults():
    """Traces before the agents' own plan reading are read with the rule their controller had."""
    from agents.driving.controller import ControllerConfig, desired_speed
    assert report.LEGACY_PLAN_STOP_SPEED == ControllerConfig().brake_speed
    assert desired_speed(np.array([[1.0, 0.0], [2.0, 0.0]])) == pytest.approx(1.0 / report.LEGACY_PLAN_DT)


def test_a_trace_s_own_plan_reading_wins_over_its_points():
    """An agent's controller decides what a stop is: a plan read as a stop at 1 m/s is a stop."""
    plan = np.array([[[1.0, 0.0], [2.0, 0.0]], [[1.0, 0.0], [2.0, 0.0]]], np.float32)
    trace = {"predicted": plan, "plan_speed": np.array([1.0, np.nan]), "plan_stop": np.array([1.0, np.nan])}
    assert plan_at(trace, 0) == (1.0, True) and plan_at(trace, 1) is None


def test_driving_into_a_standing_car_ahead_is_the_ego_s_with_a_plan_that_went_on(route):
    town, dense = route
    trace, xy, h = drive(dense, 5.0, 2.5)
    contact(trace, 1001, "vehicle", xy + 3.0 * np.array([np.cos(h), np.sin(h)]), h, 0.0)
    (c,) = collisions(record("collisions_vehicle", 1001, "vehicle.car"), trace, town, dense)
    assert isinstance(c, Collision) and c.other == "vehicle" and c.other_kind == "car"
    assert c.where == "front" and c.by == "ego" and c.plan == "go"
    assert c.ego_speed == pytest.approx(5.0) and c.plan_speed_before == pytest.approx(5.0)
    assert abs(c.route_offset) < 0.05                                          # on its route


def test_a_car_from_behind_into_a_crawling_ego_whose_plan_stopped_is_the_other_s(route):
    town, dense = route
    trace, xy, h = drive(dense, 0.05, 0.05)
    contact(trace, 1002, "vehicle", xy - 4.0 * np.array([np.cos(h), np.sin(h)]), h, 6.0)
    (c,) = collisions(record("collisions_vehicle", 1002, "vehicle.car"), trace, town, dense)
    assert c.where == "rear" and c.by == "other" and c.plan == "stop" and c.other_speed == 6.0


def test_a_trace_without_the_other_s_state_gives_the_ego_s_side_only(route):
    town, dense = route
    trace, _, _ = drive(dense, 5.0, 2.5)
    (c,) = collisions(record("collisions_pedestrian", 5001, "walker.pedestrian"), trace, town, dense)
    assert c.other == "pedestrian" and c.other_kind == "pedestrian" and c.where == "unknown" and c.by == "unknown"
    assert c.plan == "go" and c.ego_speed == pytest.approx(5.0)


def test_a_walker_hit_with_the_ego_on_a_sidewalk_says_so_and_one_on_the_road_does_not(route):
    town, dense = route
    trace, xy, h = drive(dense, 2.0, 1.0)
    contact(trace, 5002, "pedestrian", xy + 2.0 * np.array([np.cos(h), np.sin(h)]), h, 1.2)
    hit = record("collisions_pedestrian", 5002, "walker.pedestrian")
    (on_road,) = collisions(hit, trace, town, dense)
    trace["events"][-1]["contacts"].append({"other_type": "layout", "other_id": 7, "other_kind": "sidewalk",
                                            "position": [0.0, 0.0], "map_geometry": True})
    (on_kerb,) = collisions(hit, trace, town, dense)
    assert not on_road.on_sidewalk and on_kerb.on_sidewalk and on_kerb.other == "pedestrian"


def test_infractions_that_are_not_collisions_are_not_rows(route):
    town, dense = route
    trace, _, _ = drive(dense, 5.0, 2.5)
    r = record("collisions_vehicle", 1, "vehicle.car")
    r.infractions[0]["key"] = "red_light"
    assert collisions(r, trace, town, dense) == []


def test_counts_group_by_other_side_and_who(route):
    town, dense = route
    rows = []
    for speed, offset, other_speed in ((5.0, 3.0, 0.0), (5.0, 3.0, 0.0), (0.05, -4.0, 6.0)):
        trace, xy, h = drive(dense, speed, 2.5)
        contact(trace, 7, "vehicle", xy + offset * np.array([np.cos(h), np.sin(h)]), h, other_speed)
        (c,) = collisions(record("collisions_vehicle", 7, "vehicle.car"), trace, town, dense)
        rows.append({"route": "0", "other": c.other, "where": c.where, "by": c.by, "plan": c.plan,
                     "ego_speed": c.ego_speed, "other_speed": c.other_speed})
    import pandas as pd
    counts = collision_counts([pd.DataFrame(rows)]).set_index(["where", "by"])
    assert counts.loc[("front", "ego"), "collisions"] == 2 and counts.loc[("rear", "other"), "collisions"] == 1
    assert counts.loc[("rear", "other"), "ego standing"] == 1
    assert "ego on a sidewalk" not in counts                       # a table from before session 35
    kerb = pd.DataFrame([r | {"on_sidewalk": k} for r, k in zip(rows, (True, False, False))])
    counts = collision_counts([kerb]).set_index(["where", "by"])
    assert counts.loc[("front", "ego"), "ego on a sidewalk"] == 1 and counts.loc[("rear", "other"), "ego on a sidewalk"] == 0
    assert "ego on a sidewalk" not in collision_counts([kerb, pd.DataFrame(rows)])   # one frame does not say


@pytest.mark.parametrize("no_reading", [False, True])
def test_a_world_contact_written_to_a_trace_is_read_back_with_the_others_state(route, tmp_path, no_reading):
    """The world's Contact, through TraceWriter's JSON events, into the run's collisions frame; an
    agent without a plan reading has no plan there, whatever points it drew."""
    from types import SimpleNamespace
    from drivebench.reports.collision import collision_frame
    from drivebench.runner.trace import COLUMNS, TraceWriter
    from drivebench.world.world import Contact
    town, dense = route
    made, xy, h = drive(dense, 5.0, 2.5)
    ahead = xy + 3.0 * np.array([np.cos(h), np.sin(h)])
    hit = Contact("vehicle", 1001, "car", tuple(xy), other_position=tuple(ahead), other_heading=h, other_speed=0.5)
    writer = TraceWriter()
    for k in range(len(made["x"])):
        row = {c: 0.0 for c in COLUMNS} | {c: float(made[c][k]) for c in made if c in COLUMNS}
        writer.add(tuple(row[c] for c in COLUMNS),
                   SimpleNamespace(contacts=[hit] if k == HIT else [], crossings=[], stop_zones=[]),
                   made["predicted"][k], None if no_reading else (5.0, False))
    (tmp_path / "traces").mkdir()
    writer.save(tmp_path / "traces" / "route_0_rep0.npz")
    frame = collision_frame(tmp_path, {"suite": "mini"}, [record("collisions_vehicle", 1001, "vehicle.car")])
    assert frame[["route", "other", "other_kind", "where", "by", "plan"]].values.tolist() == [
        ["0", "vehicle", "car", "front", "ego", "none" if no_reading else "go"]]
    assert frame["other_speed"].tolist() == [0.5] and frame["ego_closing"].iloc[0] == pytest.approx(5.0, abs=0.01)


def test_compare_counts_collisions_side_by_side_and_marks_a_run_without_them(tmp_path):
    import shutil
    from pathlib import Path
    from drivebench.reports.collision import COLLISIONS, Collision
    from drivebench.reports.compare import compare
    mini = Path(__file__).resolve().parents[1] / "docs" / "results" / "lightfuser_compact_mini_seed0_session13"
    header = ",".join(["route", "rep", *Collision.__dataclass_fields__, "where", "by", "plan"]) + "\n"
    row = "3,0,12.0,120,vehicle,car,2.0,2.0,1.5,road,0.1,0.0,{},2.0,0.0,False,False,{},{},go\n"
    folders = []
    for name, rows in (("a", [(5.0, "front", "ego"), (3.0, "front", "ego")]), ("b", [(170.0, "rear", "other")]),
                       ("c", None)):
        folder = tmp_path / name
        shutil.copytree(mini, folder, ignore=shutil.ignore_patterns("traces", COLLISIONS))
        if rows is not None:
            (folder / COLLISIONS).write_text(header + "".join(row.format(*r) for r in rows))
        folders.append(str(folder))
    lines = compare(folders).split("who ran into whom")[1].splitlines()
    table = {" ".join(line.split()[:-3]): line.split()[-3:] for line in lines[2:]}
    assert table == {"vehicle front ego": ["2", "0", "-"], "vehicle rear other": ["0", "1", "-"]}


def test_lane_time_counts_moving_seconds_off_the_route_and_the_text_sets_collisions_against_it(route, tmp_path):
    import pandas as pd
    from types import SimpleNamespace
    from drivebench.reports.collision import lane_time_frame, off_route_text
    from drivebench.runner.trace import COLUMNS, TraceWriter
    from drivebench.world.world import Contact
    town, dense = route
    made, _, h = drive(dense, 5.0, 2.5)
    left = np.array([-np.sin(made["heading"]), np.cos(made["heading"])]).T
    made["x"], made["y"] = (np.stack([made["x"], made["y"]], 1) + left * (np.arange(60) >= 30)[:, None] * 3.0).T
    writer = TraceWriter()
    kerb = Contact(other_type="layout", other_id=7, other_kind="sidewalk", position=(0.0, 0.0), map_geometry=True)
    for k in range(60):
        row = {c: 0.0 for c in COLUMNS} | {c: float(made[c][k]) for c in made if c in COLUMNS}
        contacts = [kerb] if k >= 45 else []        # on the kerb for the last quarter
        writer.add(tuple(row[c] for c in COLUMNS), SimpleNamespace(contacts=contacts, crossings=[], stop_zones=[]))
    (tmp_path / "traces").mkdir()
    writer.save(tmp_path / "traces" / "route_0_rep0.npz")
    lane = lane_time_frame(tmp_path, {"suite": "mini"}, [record("collisions_vehicle", 1, "vehicle.car")])
    assert lane[["moving_s", "off_route_s", "sidewalk_s"]].values.tolist() == [[6.0, 3.0, 1.5]]  # 3 m left for half
    hits = pd.DataFrame({"other": ["vehicle", "vehicle", "pedestrian"], "route_offset": [3.0, 0.2, -2.0],
                         "on_sidewalk": [False, False, True]})
    text = off_route_text(hits, lane)
    assert "for 50.0% of its moving time, on a sidewalk for 25.0%" in text
    assert "vehicle: 1 of 2 collisions off its route, 0 on a sidewalk" in text
    assert "pedestrian: 1 of 1 collisions off its route, 1 on a sidewalk" in text
    old = off_route_text(hits.drop(columns="on_sidewalk"), lane.drop(columns="sidewalk_s"))   # a pre-session-35 table
    assert "sidewalk" not in old and "vehicle: 1 of 2 collisions off its route" in old


def test_compare_sets_where_collisions_happened_beside_the_time_spent_there(tmp_path):
    """A run with the session-35 tables, one from before (no sidewalk columns: "-", not 0) and one with
    neither table ("-" throughout)."""
    import shutil
    from pathlib import Path
    from drivebench.reports.collision import COLLISIONS, LANE_TIME, Collision
    from drivebench.reports.compare import compare
    mini = Path(__file__).resolve().parents[1] / "docs" / "results" / "lightfuser_compact_mini_seed0_session13"
    header = ",".join(["route", "rep", *Collision.__dataclass_fields__, "where", "by", "plan"]) + "\n"
    hit = "3,0,12.0,120,pedestrian,pedestrian,2.0,2.0,1.5,road,{},1.2,5.0,2.0,0.0,False,{},front,ego,go\n"
    folders = []
    for name, offsets, lane in (("a", [(-3.0, True), (0.2, False)], "3,0,100.0,20.0,10.0\n"),
                                ("b", [(-3.0, None)], "3,0,50.0,5.0\n"), ("c", None, None)):
        folder = tmp_path / name
        shutil.copytree(mini, folder, ignore=shutil.ignore_patterns("traces", COLLISIONS, LANE_TIME))
        if offsets is not None:
            rows = [hit.format(o, k) for o, k in offsets]
            if offsets[0][1] is None:                                  # a table from before session 35
                header_b = header.replace(",on_sidewalk", "")
                rows = [r.replace(",None,", ",") for r in rows]
                (folder / COLLISIONS).write_text(header_b + "".join(rows))
                (folder / LANE_TIME).write_text("route,rep,moving_s,off_route_s\n" + lane)
            else:
                (folder / COLLISIONS).write_text(header + "".join(rows))
                (folder / LANE_TIME).write_text("route,rep,moving_s,off_route_s,sidewalk_s\n" + lane)
        folders.append(str(folder))
    lines = compare(folders).split("where the collisions happened")[1].splitlines()[2:]
    table = {line.rsplit(None, 3)[0].strip(): line.split()[-3:] for line in lines}
    assert table["moving (s)"] == ["100", "50", "-"] and table["on a sidewalk (s)"] == ["10", "-", "-"]
    assert table["pedestrian: collisions"] == ["2", "1", "-"] and table["pedestrian: off its route"] == ["1", "1", "-"]
    assert table["pedestrian: on a sidewalk"] == ["1", "-", "-"]
