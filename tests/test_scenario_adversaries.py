"""Scenario adversaries: each implemented type triggers, does what it says, the expert avoids the
infraction and a driver that ignores hazards commits it; occlusion is real in the sensors."""
import numpy as np
import pytest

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


# -- junction types: hand-made routes through one junction, triggers from the shipped script ---------
JUNCTION_CASES = [("Town03", "Scenario7", "straight", 2), ("Town01", "Scenario7", "straight", 0),  # 4-way, T
                  ("Town03", "Scenario8", "left", 0), ("Town05", "Scenario9", "right", 1),
                  ("Town03", "Scenario10", "straight", 0), ("Town01", "Scenario10", "left", 0),
                  ("Town03", "Scenario4", "right", 0), ("Town05", "Scenario4", "left", 1)]


def junction_case(town_name: str, kind: str, turn: str, pick: int):
    """The pick-th trigger of `kind` in the town whose lane has a `turn` connector, and a route from
    45 m before its junction through that connector to 30 m into the exit."""
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "routes"))
    from make_scenarios import town_triggers
    town = load_town(town_name)
    cases = []
    for t in (t for t in town_triggers(town) if t.type == kind):
        uid = town.table.project(np.array([t.pose.x, t.pose.y]), np.radians(t.pose.yaw), radius=2.0,
                                 max_angle=0.5)[0][0]
        lane = town.lanes[uid]
        turns = [c for c in lane.successors if town.lanes[c].turn == turn]
        exit_lane = town.lanes[town.lanes[turns[0]].successors[0]] if turns else None
        if exit_lane is None or exit_lane.length < 40:
            continue
        s0 = max(lane.length - 45, 0)
        wps = [[*lane.geom.position(s0, 0), np.degrees(lane.geom.heading_at(s0))],
               [*exit_lane.geom.position(30, 0), np.degrees(exit_lane.geom.heading_at(30))]]
        cases.append((RouteSpec("j", town_name, np.array(wps), Weather("Cloudy", "Noon")), t))
    return cases[pick]


def drive_junction(agent, route, trig, steps: int = 600):
    env = DriveEnv(route, 3, EnvOptions(world=EMPTY, scenarios=(trig,)))
    obs, _ = env.reset(seed=3)
    agent.reset(RoutePlan("j", route.town, env.route.waypoints, env.dense))
    keys = []
    for _ in range(steps):
        obs, _, done, truncated, info = env.step(agent.act(obs))
        keys += [i.key for i in info["infractions"]]
        if done or truncated:
            break
    return env, keys



@pytest.mark.parametrize("town_name,kind,turn,pick", JUNCTION_CASES)
def test_junction_scenarios_the_expert_waits_and_a_blind_driver_collides(town_name, kind, turn, pick):
    route, trig = junction_case(town_name, kind, turn, pick)
    env, keys = drive_junction(ExpertAgent(), route, trig)
    run = env.world.scenarios.running[0]
    assert run.triggered_at is not None and run.has_adversary
    assert not [k for k in keys if k.startswith("collisions")] and env.criteria.completion.completed, keys
    assert "red_light" not in keys and "stop_infraction" not in keys
    _, blind = drive_junction(HazardBlind(), route, trig)
    wanted = "collisions_pedestrian" if kind == "Scenario4" else "collisions_vehicle"
    assert wanted in blind


def test_the_red_light_runner_comes_against_its_red_while_the_ego_has_green():
    route, trig = junction_case("Town03", "Scenario7", "straight", 2)
    env = DriveEnv(route, 3, EnvOptions(world=EMPTY, scenarios=(trig,)))
    obs, _ = env.reset(seed=3)
    agent = HazardBlind()
    agent.reset(RoutePlan("j", route.town, env.route.waypoints, env.dense))
    run, town, seen = env.world.scenarios.running[0], env.town, []
    for _ in range(120):
        obs, *_ = env.step(agent.act(obs))
        npc = next((n for n in env.world.traffic.npcs if n.id == run.adversary_id), None)
        if npc is not None and npc.lane == run.vehicle.plan.approach:
            states = env.world.light_states()
            ego_light = town.gates[town.lanes[run.vehicle.plan.ego_approach].gate].light
            its_light = town.gates[town.lanes[npc.lane].gate].light
            seen.append((states[ego_light], states[its_light], npc.scripted))
    assert seen and all(s == ("green", "red", True) for s in seen)


def test_the_adversary_brakes_for_a_car_standing_in_its_way():
    from drivebench.world.scenario_vehicles import plan_crossing
    route, trig = junction_case("Town03", "Scenario7", "straight", 2)
    env = DriveEnv(route, 3, EnvOptions(world=EMPTY, scenarios=(trig,)))
    env.reset(seed=3)
    w, run = env.world, env.world.scenarios.running[0]
    plan = run.vehicle.plan
    connector = w.town.lanes[plan.connector]
    p = connector.geom.position(plan.s_conflict + 3.0, 0.0)    # the ego parked across its path
    w.ego = type(w.ego)(float(p[0]), float(p[1]), float(connector.geom.heading_at(0)) + 1.5, 0.0)
    npc = w.traffic.add_scripted(plan.approach, w.town.table.length[plan.approach] - 30.0, 9.0, [plan.connector])
    from drivebench.agent import Control
    for _ in range(150):
        w.step(Control(brake=1.0))
    assert npc.speed < 0.1 and not [c for c in w._contacts() if c.other_type == "vehicle"]
    assert plan_crossing(w.town, "Scenario8", ((plan.approach,)), (), np.random.default_rng(0)) is None


def test_same_seed_same_junction_scenario_run():
    route, trig = junction_case("Town03", "Scenario7", "straight", 2)

    def trace():
        env = DriveEnv(route, 3, EnvOptions(scenarios=(trig,)))   # full traffic, CARLA-like
        obs, _ = env.reset(seed=5)
        agent = ExpertAgent()
        agent.reset(RoutePlan("j", route.town, env.route.waypoints, env.dense))
        out = []
        for _ in range(200):
            obs, _, done, truncated, info = env.step(agent.act(obs))
            xy, _ = env.world.traffic.poses()
            out.append((env.world.ego.x, env.world.ego.y, float(xy.sum())))
            if done or truncated:
                break
        return out

    assert trace() == trace()


def test_a_crossing_car_that_pulls_away_is_predicted_to_arrive_sooner():
    """The expert's crossing watch: a red-light runner creeping at 1.2 m/s and accelerating reaches a
    conflict 11 m away within the expert's window (route 17 seed 1 collided with one that it had
    predicted at 1.2 m/s, 9 s away)."""
    from agents.expert.crossing_traffic import arrival_time
    assert arrival_time(11.0, 1.2, 0.0, 12.0) == pytest.approx(11.0 / 1.2)
    assert arrival_time(11.0, 1.2, 3.0, 12.0) < 3.0
    assert arrival_time(11.0, 1.2, 0.1, 12.0) == pytest.approx(11.0 / 1.2)    # noise is not acceleration
    assert arrival_time(-2.0, 5.0, 3.0, 12.0) == pytest.approx(-0.4)          # already past that point
