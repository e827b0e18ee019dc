"""benchmarks/light_crossings.py: a stop line the stuck creep carried the ego over is told from one it
drove over on its own plan, and a blocked route that ends in the junction a creep entered is found,
on hand-made traces."""
import numpy as np
import pytest

from tests.benchmark_scripts import load_benchmark


def trace_of(phases: list[tuple[int, float, float, bool]], crossings: dict[int, str]) -> dict:
    """Steps from (count, speed, throttle, plan_stop) phases; the brake is on where the throttle is 0
    and the plan says stop; `crossings` maps a step to the light's state there. The ego moves along x."""
    speed = np.concatenate([np.full(n, v) for n, v, _, _ in phases])
    throttle = np.concatenate([np.full(n, t) for n, _, t, _ in phases])
    stop = np.concatenate([np.full(n, s) for n, _, _, s in phases])
    brake = ((throttle == 0) & stop).astype(float)
    x = np.cumsum(speed * 0.1)
    events = [{"step": k, "contacts": [], "crossings": [{"kind": "light", "id": 3, "state": state}]}
              for k, state in crossings.items()]
    return {"speed": speed, "throttle": throttle, "brake": brake, "plan_stop": stop.astype(float),
            "plan_speed": np.where(stop, 0.1, 5.0), "x": x, "y": np.zeros_like(x), "events": events}


def test_a_line_crossed_after_a_creep_with_no_stand_between_is_the_creeps():
    lc = load_benchmark("light_crossings")
    # stood 55 s on a stop plan, crept 1.5 s (stop plan, throttle on), then rolled on its own plan over the line
    t = trace_of([(550, 0.0, 0.0, True), (15, 2.0, 0.75, True), (20, 3.0, 0.5, False)], {575: "red"})
    assert lc.creep_steps(t)[550:565].all() and not lc.creep_steps(t)[:550].any()
    assert lc.crossings(t) == [{"step": 575, "light": 3, "state": "red", "entry": "creep"}]


def test_a_line_crossed_after_standing_again_or_without_a_creep_is_driven():
    lc = load_benchmark("light_crossings")
    # a creep, a stand, then it drove off on its own plan and over the line
    t = trace_of([(15, 2.0, 0.75, True), (30, 0.0, 0.0, True), (30, 4.0, 0.5, False)], {70: "green"})
    assert lc.crossings(t)[0]["entry"] == "driven"
    t = trace_of([(100, 8.0, 0.5, False)], {50: "red"})        # ran it at speed
    assert lc.crossings(t)[0]["entry"] == "driven"
    # a creep longer ago than CREEP_REACH does not count, even with no stand since
    t = trace_of([(15, 2.0, 0.75, True), (200, 3.0, 0.5, False)], {200: "red"})
    assert lc.crossings(t)[0]["entry"] == "driven"


def test_a_blocked_route_ends_in_a_creeps_junction_only_when_it_stands_there():
    lc = load_benchmark("light_crossings")
    # creep over a red line at step 575, roll 1 s (3 m) past it, stand to the end: in that junction
    t = trace_of([(550, 0.0, 0.0, True), (15, 2.0, 0.75, True), (20, 3.0, 0.5, False), (1800, 0.0, 0.0, True)],
                 {575: "red"})
    rows = lc.crossings(t)
    assert lc.driven_between(t, 570, 580) == pytest.approx(3.0)         # 10 steps at 3 m/s
    assert lc.ends_in_creep_junction(t, rows)
    # the same creep, then 100 m of road before the last stand: not that junction
    t = trace_of([(550, 0.0, 0.0, True), (15, 2.0, 0.75, True), (200, 5.0, 0.5, False), (1800, 0.0, 0.0, True)],
                 {575: "red"})
    assert not lc.ends_in_creep_junction(t, lc.crossings(t))
    assert not lc.ends_in_creep_junction(t, [])


def test_a_trace_without_a_plan_reading_is_refused_with_the_reason():
    lc = load_benchmark("light_crossings")
    with pytest.raises(ValueError, match="plan_stop"):
        lc.creep_steps({"speed": np.zeros(3), "throttle": np.zeros(3), "brake": np.zeros(3)})
