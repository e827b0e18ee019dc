"""How a failed route ended, from hand-made traces: the agent braking, pushing against what it hit
(a sidewalk under its wheels does not count), or still moving when the time ran out."""
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from drivebench.reports.route_end import last_stand, route_end_frame
from drivebench.runner.trace import COLUMNS, TraceWriter
from drivebench.scoring.records import RouteRecord
from drivebench.world.world import Contact

DRIVE, STAND = 100, 300   # steps of 0.1 s


def contact(kind: str, other_type: str = "layout") -> dict:
    return {"other_type": other_type, "other_id": 1, "other_kind": kind, "position": [0.0, 0.0]}


def trace(throttle: float, brake: float, touched: list[dict], stand: int = STAND) -> dict:
    """Drives at 5 m/s, then stands `stand` steps with the given controls, touching `touched`."""
    n = DRIVE + stand
    speed = np.r_[np.full(DRIVE, 5.0), np.zeros(stand)]
    events = [{"step": k, "contacts": touched, "crossings": [], "stop_zones": []} for k in range(DRIVE, n)
              if touched]
    return {"time": np.arange(n) * 0.1, "speed": speed, "throttle": np.r_[np.full(DRIVE, 0.5), np.full(stand, throttle)],
            "brake": np.r_[np.zeros(DRIVE), np.full(stand, brake)], "events": events}


def test_an_agent_that_asks_to_move_against_a_wall_is_pushing_against_it():
    end = last_stand(trace(0.75, 0.0, [contact("sidewalk"), contact("building")]))
    assert end.seconds == 30.0 and end.stood == STAND / (DRIVE + STAND)
    assert end.asked == 1.0 and end.held == 1.0 and end.stood_pushing == 1.0
    assert end.cause == "pushing against layout:building"


def test_a_sidewalk_alone_holds_nothing_and_a_braking_agent_stands_by_its_choice():
    assert last_stand(trace(0.75, 0.0, [contact("sidewalk")])).cause == "asking to move"
    end = last_stand(trace(0.0, 1.0, []))
    assert end.cause == "braking" and end.held == 0.0 and end.stood_pushing == 0.0


def test_an_agent_that_brakes_facing_what_it_hit_is_told_from_one_braking_on_open_road():
    end = last_stand(trace(0.0, 1.0, [contact("sidewalk"), contact("building")]))
    assert end.cause == "braking against something solid" and end.held == 1.0 and end.stood_pushing == 0.0
    assert last_stand(trace(0.0, 1.0, [contact("sidewalk")])).cause == "braking"     # driven over, not hit


def test_a_route_that_ended_moving_has_no_last_stand():
    end = last_stand(trace(0.5, 0.0, [], stand=0))
    assert end.seconds == 0.0 and end.cause == "moving"


def record(route: str, status: str) -> RouteRecord:
    return RouteRecord(route, int(route), 0, 0, "Town01", "Clear", "Noon", status, 100.0, 50.0, 1.0, 60.0, 1.0)


def test_the_frame_reads_the_traces_of_blocked_and_timed_out_routes_only(tmp_path):
    made = trace(0.75, 0.0, [])
    for route in ("0", "1", "2"):
        writer = TraceWriter()
        for k in range(len(made["time"])):
            touched = [Contact("layout", 7, "pole", (0.0, 0.0), map_geometry=True)] if k >= DRIVE else []
            row = {c: 0.0 for c in COLUMNS} | {c: float(made[c][k]) for c in ("time", "speed", "throttle", "brake")}
            writer.add(tuple(row[c] for c in COLUMNS), SimpleNamespace(contacts=touched, crossings=[], stop_zones=[]))
        (tmp_path / "traces").mkdir(exist_ok=True)
        writer.save(tmp_path / "traces" / f"route_{route}_rep0.npz")
    records = [record("0", "Failed - Agent got blocked"), record("1", "Completed"),
               record("2", "Failed - Agent timed out"), record("3", "Failed - Agent got blocked")]  # 3: no trace
    frame = route_end_frame(tmp_path, records)
    assert frame["route"].tolist() == ["0", "2"]
    assert frame["status"].tolist() == ["got blocked", "timed out"]
    assert set(frame["cause"]) == {"pushing against layout:pole"}


def test_compare_counts_the_causes_side_by_side_and_marks_a_run_without_them(tmp_path):
    import shutil
    from drivebench.reports.compare import compare
    mini = Path(__file__).resolve().parents[1] / "docs" / "results" / "lightfuser_compact_mini_seed0_session13"
    header = "route,rep,status,stood,stood_pushing,last_stand_s,asked,touching,cause\n"
    folders = []
    for name, rows in (("a", ["3,0,got blocked,0.8,0.5,180.1,1.0,1.0,braking"]),
                       ("b", ["3,0,got blocked,0.8,0.5,180.1,1.0,1.0,pushing against layout:pole",
                              "4,0,timed out,0.5,0.1,3.0,0.0,0.0,braking"]), ("c", None)):
        folder = tmp_path / name
        shutil.copytree(mini, folder, ignore=shutil.ignore_patterns("traces"))
        if rows:
            (folder / "route_ends.csv").write_text(header + "\n".join(rows) + "\n")
        folders.append(str(folder))
    lines = compare(folders).split("how the blocked and timed-out routes ended")[1].splitlines()
    table = {tuple(line.split()[:3]): line.split()[-3:] for line in lines[2:]}
    assert table[("got", "blocked", "braking")] == ["1", "0", "-"]
    assert table[("got", "blocked", "pushing")] == ["0", "1", "-"]
    assert table[("timed", "out", "braking")] == ["0", "1", "-"]
