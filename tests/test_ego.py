"""CARLA-style control on the bicycle model: signs and plausible limits."""

from drivebench.world.ego import Control, EgoState, VehicleParams, step_ego


def _drive(control, steps, state=None):
    s = state or EgoState(0.0, 0.0, 0.0, 0.0)
    for _ in range(steps):
        s = step_ego(s, control, 0.05)
    return s


def test_throttle_reaches_but_never_passes_top_speed():
    s = _drive(Control(throttle=1.0), 2000)
    assert 0.9 * VehicleParams().top_speed < s.speed <= VehicleParams().top_speed
    s10 = _drive(Control(throttle=1.0), 200)  # 10 s: 0-100 km/h class acceleration
    assert 15.0 < s10.speed < 28.0


def test_braking_distance_and_no_reverse():
    start = EgoState(0.0, 0.0, 0.0, 20.0)
    s = _drive(Control(brake=1.0), 100, start)
    assert s.speed == 0.0 and 20.0 < s.x < 35.0  # v^2 / 2a with a ~ 8 m/s^2 -> 25 m


def test_positive_steer_turns_right():
    s = _drive(Control(steer=0.5, throttle=0.3), 60, EgoState(0.0, 0.0, 0.0, 5.0))
    assert s.heading < -0.2 and s.y < 0
    s = _drive(Control(steer=-0.5, throttle=0.3), 60, EgoState(0.0, 0.0, 0.0, 5.0))
    assert s.heading > 0.2 and s.y > 0


def test_control_clipping():
    c, changed = Control(steer=-3.0, throttle=2.0, brake=-1.0).clipped()
    assert changed and (c.steer, c.throttle, c.brake) == (-1.0, 1.0, 0.0)
    assert not Control(float("nan")).is_finite()
