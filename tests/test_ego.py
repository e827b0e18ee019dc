"""CARLA-style control on the bicycle model: signs and plausible limits."""

import numpy as np
import pytest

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


def drive_circle(params: VehicleParams, steer: float, speed: float = 5.0, seconds: float = 20.0) -> float:
    """The curvature [1/m] the ego settles on at a held steer (heading change over distance, left +)."""
    s = EgoState(0.0, 0.0, 0.0, speed)
    for _ in range(int(seconds / 0.1)):
        s = step_ego(s, Control(steer, 0.0, 0.0), 0.1, params)
        s = EgoState(s.x, s.y, s.heading, speed, s.wheel)   # hold the speed
    after = step_ego(s, Control(steer, 0.0, 0.0), 0.1, params)
    return float(np.angle(np.exp(1j * (after.heading - s.heading)))) / float(np.hypot(after.x - s.x, after.y - s.y))


def first_bicycle(state: EgoState, control: Control, dt: float, p: VehicleParams) -> tuple:
    """The world's first step (before ego models), written out: slip atan(tan(wheel) / 2), yaw arm L / 2."""
    wheel = state.wheel + np.clip(-control.steer * p.max_steer - state.wheel, -p.steer_rate * dt, p.steer_rate * dt)
    accel = control.throttle * p.max_accel * (1.0 - state.speed / p.top_speed) \
        - control.brake * p.max_brake - p.drag * state.speed * (1.0 - control.throttle)
    speed = max(0.0, state.speed + accel * dt)
    v = 0.5 * (state.speed + speed)
    beta = np.arctan(0.5 * np.tan(wheel))
    heading = state.heading + v / (p.wheelbase / 2) * np.sin(beta) * dt
    return (float(state.x + v * np.cos(state.heading + beta) * dt), float(state.y + v * np.sin(state.heading + beta) * dt),
            float((heading + np.pi) % (2 * np.pi) - np.pi), float(speed), float(wheel))


def test_the_default_ego_drives_the_bicycle_it_always_has():
    """`bicycle` is the world's first model, bit for bit, so runs and data before the choice stand."""
    from drivebench.world.ego import DEFAULT_EGO_MODEL, EGO_MODELS
    p = EGO_MODELS["bicycle"]
    assert DEFAULT_EGO_MODEL == "bicycle" and p == VehicleParams()
    rng = np.random.default_rng(0)
    for _ in range(50):
        s = EgoState(*rng.normal(size=3), float(rng.uniform(0, 15)), wheel=float(rng.uniform(-0.5, 0.5)))
        c = Control(*rng.uniform([-1, 0, 0], [1, 1, 0.3]))
        out = step_ego(s, c, 0.1, p)
        assert (out.x, out.y, out.heading, out.speed, out.wheel) == first_bicycle(s, c, 0.1, p)


def test_carla_fit_turns_about_a_third_further_per_unit_steer_and_its_curvature_is_what_it_drives():
    from drivebench.world.ego import EGO_MODELS
    bicycle, fit = EGO_MODELS["bicycle"], EGO_MODELS["carla-fit"]
    small = {name: -drive_circle(p, 0.1) / 0.1 for name, p in EGO_MODELS.items()}   # steer right: curvature < 0
    assert np.isclose(small["carla-fit"], 0.2776, atol=0.002) and np.isclose(small["bicycle"], 0.2108, atol=0.002)
    for p in (bicycle, fit):
        assert np.isclose(drive_circle(p, -0.5), p.curvature(0.5 * p.max_steer), rtol=1e-3)


def test_the_expert_s_pursuit_asks_each_ego_model_for_the_curve_it_wants():
    from agents.expert.controller import pure_pursuit_steer
    from drivebench.world.ego import EGO_MODELS
    point = np.array([10.0, 1.0])                   # a circle of curvature 2 y / d^2 = 0.0198
    for p in EGO_MODELS.values():
        steer = pure_pursuit_steer(point, p)
        assert np.isclose(p.curvature(-steer * p.max_steer), 2 * 1.0 / 101.0, rtol=0.01)


def test_wheel_for_inverts_curvature_up_to_the_lock_for_both_ego_models():
    from drivebench.world.ego import EGO_MODELS
    for params in EGO_MODELS.values():
        for wheel in (-0.3, -0.05, 0.0, 0.1, 0.3):
            assert params.wheel_for(params.curvature(wheel)) == pytest.approx(wheel, abs=1e-9)
        assert params.wheel_for(10.0) == pytest.approx(params.max_steer)
