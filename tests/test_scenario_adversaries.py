"""Scenario adversaries: each implemented type triggers, does what it says, the expert avoids the
infraction and a driver that ignores hazards commits it; occlusion is real in the sensors."""
import numpy as np

from agents.expert import ExpertAgent
from drivebench.agent import Control, RoutePlan
from drivebench.env import DriveEnv, EnvOptions
from drivebench.routing.route_file import RouteSpec
from drivebench.routing.scenario_file import Pose, ScenarioTrigger
from drivebench.routing.weather import Weather
from drivebench.sensors.scene import PEDESTRIAN
from drivebench.world.towns import load_town
from tests.conftest import EMPTY
from tests.fake_agents import HazardBlindAgent as HazardBlind

TOWN, LANE, TRIGGER_S = "Town06", 72, 171.7   # a 381 m kerb-side urban lane




def lane_route(start: float, end: float) -> RouteSpec:
    lane = load_town(TOWN).lanes[LANE]
    wps = [[*lane.geom.position(s, 0.0), np.degrees(lane.geom.heading_at(s))] for s in (start, end)]
    return RouteSpec("s3", TOWN, np.array(wps), Weather("Cloudy", "Noon"))


def trigger(kind: str, s: float = TRIGGER_S) -> ScenarioTrigger:
    lane = load_town(TOWN).lanes[LANE]
    p = lane.geom.position(s, 0.0)
    return ScenarioTrigger(TOWN, kind, Pose(float(p[0]), float(p[1]), float(np.degrees(lane.geom.heading_at(s)))))


def drive(agent, kind: str, sensors=(), steps: int = 400, watch=None):
    env = DriveEnv(lane_route(TRIGGER_S - 40, TRIGGER_S + 90), 3,
                   EnvOptions(world=EMPTY, scenarios=(trigger(kind),), sensors=sensors))
    obs, _ = env.reset(seed=3)
    agent.reset(RoutePlan("s3", TOWN, env.route.waypoints, env.dense))
    keys = []
    for _ in range(steps):
        obs, _, done, truncated, info = env.step(agent.act(obs))
        keys += [i.key for i in info["infractions"]]
        if watch is not None:
            watch(env, obs)
        if done or truncated:
            break
    return env, keys


def test_scenario3_walker_crosses_the_expert_stops_and_a_blind_driver_hits_it():
    env, keys = drive(ExpertAgent(), "Scenario3")
    run = env.world.scenarios.running[0]
    assert run.triggered_at is not None and run.sent_at is not None
    assert "collisions_pedestrian" not in keys and env.criteria.completion.completed
    _, blind = drive(HazardBlind(), "Scenario3")
    assert "collisions_pedestrian" in blind


def test_scenario3_walker_is_hidden_from_camera_and_lidar_until_it_steps_out():
    seen = []

    def watch(env, obs):
        run = env.world.scenarios.running[0]
        w = env.world.walkers
        i = np.flatnonzero(w.ids == run.walker)
        if not len(i):
            return
        e = env.world.ego
        rel = w.positions[i[0]] - e.position
        local = np.array([rel[0] * np.cos(e.heading) + rel[1] * np.sin(e.heading),
                          -rel[0] * np.sin(e.heading) + rel[1] * np.cos(e.heading)])
        pts = obs["lidar"][: int(obs["lidar_count"][0])]
        near = int((np.hypot(pts[:, 0] - local[0], pts[:, 1] - local[1]) < 0.6).sum())
        seen.append((run.sent_at is not None, env.world.time - (run.sent_at or 0.0), local[0],
                     int((obs["semantics"] == PEDESTRIAN).sum()), near))

    drive(ExpertAgent(), "Scenario3", sensors=("semantics", "lidar"), steps=120, watch=watch)
    hidden = [s for s in seen if not s[0] and 5.0 < s[2] < 40.0]           # standing behind the van, ahead
    out = [s for s in seen if s[0] and s[1] > 1.5 and s[2] > 3.0]           # 1.5 s into its crossing
    assert hidden and all(px == 0 and n == 0 for *_, px, n in hidden)
    assert out and any(px > 0 for *_, px, _ in out) and any(n > 0 for *_, n in out)


def test_scenario1_perturbs_the_executed_control_for_a_while_deterministically():
    from drivebench.world.scenario_director import ScenarioEvent
    from drivebench.world.world import World
    lane = load_town(TOWN).lanes[LANE]

    def wheel_trace(events, seed=0):
        w = World(load_town(TOWN), seed, EMPTY, events)
        p = lane.geom.position(TRIGGER_S - 10, 0.0)
        w.reset(float(p[0]), float(p[1]), float(lane.geom.heading_at(TRIGGER_S - 10)), 10.0)
        return np.array([w.step(Control(throttle=0.3)).ego.wheel for _ in range(60)])

    p = lane.geom.position(TRIGGER_S, 0.0)
    event = (ScenarioEvent(0, "Scenario1", (float(p[0]), float(p[1])), 0.0, LANE, TRIGGER_S),)
    calm, lost, again = wheel_trace(()), wheel_trace(event), wheel_trace(event)
    assert np.abs(calm).max() < 1e-9 and np.abs(lost).max() > 0.01
    assert np.array_equal(lost, again) and not np.array_equal(lost, wheel_trace(event, seed=1))
    assert abs(lost[-1]) < 1e-9              # 2.5 s of noise, then the wheel is back where the agent steers it


def test_scenario1_the_expert_recovers():
    _, keys = drive(ExpertAgent(), "Scenario1")
    assert not [k for k in keys if k.startswith("collisions") or k == "route_dev"]


def test_a_route_record_lists_its_scenarios_and_their_infractions(tmp_path):
    from drivebench.routing.route_file import write_routes
    from drivebench.routing.scenario_file import write_scenarios
    from drivebench.runner.evaluate import RunConfig, evaluate
    suite, scen = tmp_path / "s.xml", tmp_path / "scenarios.json"
    write_routes(suite, [lane_route(TRIGGER_S - 40, TRIGGER_S + 90)])
    write_scenarios(scen, [trigger("Scenario3")])
    for agent, expected in (("expert", []), ("tests.fake_agents:HazardBlindAgent", ["collisions_pedestrian"])):
        out = tmp_path / agent.split(":")[-1]
        evaluate(RunConfig(agent=agent, suite=str(suite), out=str(out), scenarios=str(scen)), progress=False)
        import json
        record = json.loads((out / "records" / "route_s3_rep0.json").read_text())
        (sc,) = record["scenarios"]
        assert sc["type"] == "Scenario3" and sc["adversary"] and sc["triggered_at"] is not None
        assert [k for k in sc["infractions"] if k.startswith("collisions")] == expected


def test_same_route_and_seed_same_scenarios():
    import drivebench
    env = drivebench.make_env("longest6-like", 0, scenarios="suite")
    picks = []
    for seed in (0, 0, 1, 2, 3):
        env.reset(seed=seed)
        picks.append([(m.type, m.index) for m in env.met])
    assert picks[0] == picks[1] and len(picks[0]) > 5
    assert any(p != picks[0] for p in picks[2:])          # another seed draws other types at shared positions
