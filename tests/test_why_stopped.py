"""benchmarks/why_stopped.py's reading of a standing step: a car touching a wall stands for the wall,
whatever the expert's plan (blind to buildings and poles) would do there."""
from tests.benchmark_scripts import load_benchmark


def test_touching_something_solid_comes_before_the_experts_verdict():
    ws = load_benchmark("why_stopped")
    go = ws.Verdict(accel=1.0, binding=None, distance=float("inf"), nearest=float("inf"))
    red = ws.Verdict(accel=-3.0, binding="red light", distance=4.0, nearest=float("inf"))
    assert ws.category(go, None, ("layout:building",)) == "touching layout:building"
    assert ws.category(red, None, ("layout:pole", "layout:building")) == "touching layout:building, layout:pole"
    assert ws.category(go, None, ("layout:building",), off_road=True) == "touching layout:building"
    assert ws.category(go, None, off_road=True) == "on a sidewalk (off the road)"
    assert ws.category(go, None) == "expert drives on: no junction within 50 m"
    assert ws.category(red, None) == "expert stands too: red light"
    gate = ws.Gate("signal", "green", 5.0)
    assert ws.category(go, gate) == "expert drives on: signal green <= 10 m"


def test_a_sidewalk_under_the_wheels_is_off_the_road_and_a_building_is_not_a_sidewalk():
    from drivebench.reports.route_end import on_sidewalk
    walk = {"other_type": "layout", "other_kind": "sidewalk"}
    wall = {"other_type": "layout", "other_kind": "building"}
    events = [{"step": 1, "contacts": [walk]}, {"step": 2, "contacts": [wall]}, {"step": 9, "contacts": [walk]}]
    assert on_sidewalk(events, 4) == [False, True, False, False]


def test_a_stand_through_a_green_light_is_counted_and_one_far_from_any_signal_is_not():
    ws = load_benchmark("why_stopped")
    step = lambda light, d: {"gate": ws.Gate("signal", light, d)}
    stand = [step("red", 4.0)] * 30 + [step("green", 4.0)] * 100 + [step("yellow", 4.0)] * 30
    assert ws.green_share(stand) == "; a signal within 10 m for 16.0 s of it, green for 10.0 s"
    assert ws.green_share([step("green", 30.0)] * 50 + [{"gate": None}] * 5) == ""
    assert ws.green_share([{"gate": ws.Gate("stop", None, 3.0)}] * 50) == ""


def test_the_nearest_road_user_is_named_in_the_ego_frame_in_any_direction():
    import numpy as np
    ws = load_benchmark("why_stopped")
    vehicles = np.zeros((4, 10), np.float32)
    vehicles[0, 1:5] = [10.0, 6.0, np.pi, 0.0]      # 6 m ahead of the ego (it faces +y), crossing to its left
    vehicles[1, 1:5] = [10.0, -20.0, 0.0, 5.0]      # 20 m behind: beyond reach
    walkers = np.zeros((2, 6), np.float32)
    walkers[0, 1:5] = [3.0, 12.0, 0.0, 1.2]         # 12 m ahead, 7 m left: farther than the car
    obs = {"position": np.array([10.0, 0.0]), "heading": np.array([np.pi / 2]),
           "privileged": {"vehicles": vehicles, "vehicle_count": np.array([2]), "walkers": walkers,
                          "walker_count": np.array([1])}}
    named = ws.nearest_road_user(obs)
    assert named.startswith("vehicle +6.0 m ahead, +0.0 m left, 0.0 m/s, facing +90 deg"), named
    obs["privileged"]["vehicle_count"] = np.array([0])
    assert ws.nearest_road_user(obs).startswith("walker +12.0 m ahead, +7.0 m left, 1.2 m/s")
    obs["privileged"]["walker_count"] = np.array([0])
    assert ws.nearest_road_user(obs) == "no road user"
