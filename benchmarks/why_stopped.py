"""Why a learned agent stood: re-drive routes of a finished run with the same agent, weights and runtime
(an evaluation is deterministic per route seed), and at every step ask the privileged expert what it
would do in the same place: go, or stop, and for what (red light, a vehicle ahead, a walker, a yield).
A standing step in which the ego touches something solid (the trace's contacts), or else stands on
a sidewalk (off the road), is counted as that first: the expert's plan follows the route and does not
see buildings and poles, so its "go" there says nothing about why a car that left the road stands.

    python benchmarks/why_stopped.py docs/results/transfuser_compact_mini_seed0 --routes 0,1 [--min-stand 5]

The replay is checked against the run's trace (the ego's position at every step; a deviation is
reported, since the rest would then describe another drive). Prints every stand of at least
`--min-stand` seconds with the expert's verdict at its start and after 2 s, the nearest road user
within 15 m in any direction after 2 s (where it is, its speed, which way it faces), and per route the share
of standing time in which the expert would have driven on.
"""
from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agents.expert import ExpertAgent  # noqa: E402
from drivebench.agent import RoutePlan, resolve  # noqa: E402
from drivebench.env import make_env  # noqa: E402
from drivebench.reports.route_end import on_sidewalk, solid_contacts  # noqa: E402
from drivebench.runner.evaluate import read_run  # noqa: E402
from drivebench.runner.trace import load_trace, trace_file  # noqa: E402
from drivebench.sensors.rig import sensor_options  # noqa: E402
from drivebench.world.actor_tables import VehicleColumn, WalkerColumn  # noqa: E402
from drivebench.world.geometry import to_local  # noqa: E402
from drivebench.world.signals import LightCode  # noqa: E402
from drivebench.world.traffic import idm_accel  # noqa: E402
from drivebench.world.world import WorldConfig  # noqa: E402

STANDING = 0.5        # [m/s] below this the ego stands (the leaderboard's blocked test uses 0.1)
WOULD_GO = 0.3        # [m/s^2] the expert's planned acceleration above which it would drive on
CLOSE_AHEAD = 8.0     # [m] a road user this close ahead: the expert's "go" only closes the gap
GATE_REACH = 50.0     # [m] how far ahead a junction entry is looked for
AROUND = 15.0         # [m] how far around the ego the nearest road user is named, in any direction
SNAPSHOT_AT = 10      # [steps] into a stand at which the network's view is kept


@dataclass(frozen=True)
class Verdict:
    accel: float            # the expert's planned acceleration [m/s^2]
    binding: str | None     # None: it would go; else the reason of the obstacle that limits it most
    distance: float         # [m] to that obstacle
    nearest: float          # [m] the nearest vehicle or walker ahead in the expert's corridor (inf: none)

    def __str__(self) -> str:
        return "go" if self.binding is None else f"{self.binding} at {self.distance:.1f} m"


@dataclass(frozen=True)
class Gate:
    kind: str               # signal | stop | yield
    light: str | None       # a signal's state now (green, yellow, red)
    distance: float         # [m] along the route to its stop line

    def __str__(self) -> str:
        return f"{self.kind}{' ' + self.light if self.light else ''} at {self.distance:.0f} m"


def expert_verdict(expert: ExpertAgent, obs: dict) -> Verdict:
    """What the expert plans here: its acceleration, the obstacle that limits it most, and how far
    ahead the nearest road user in its path is (a "go" with a car 3 m ahead is creeping up to it)."""
    speed = float(obs["speed"][0])
    accel = expert.decide(obs)
    v0 = expert.speed_limit(speed)
    worst, why, dist, nearest = np.inf, "speed limit", np.inf, np.inf
    for ob in expert.obstacles(obs, speed):
        if ob.reason in ("vehicle", "walker"):
            nearest = min(nearest, ob.distance)
        gap = ob.distance if ob.reason == "vehicle" else ob.distance + expert.idm.distance_wanted
        a = float(idm_accel(speed, v0, max(gap, 0.05), speed - ob.speed, expert.idm))
        if a < worst:
            worst, why, dist = a, ob.reason, ob.distance
    return Verdict(accel, None if accel > WOULD_GO else why, dist, nearest)


def category(verdict: Verdict, gate: Gate | None, touching: tuple[str, ...] = (), off_road: bool = False) -> str:
    """Why this standing step: the ego touches something solid ("type:kind", what the trace's contacts
    say) or stands on a sidewalk; else the expert stands too (its reason), creeps up to a road user
    close ahead, or drives on (at a junction's signal, or elsewhere)."""
    if touching:
        return "touching " + ", ".join(sorted(touching))
    if off_road:
        return "on a sidewalk (off the road)"
    if verdict.binding is not None:
        return "expert stands too: " + verdict.binding
    if verdict.nearest < CLOSE_AHEAD:
        return f"expert creeps (road user < {CLOSE_AHEAD:.0f} m ahead)"
    if gate is None:
        return f"expert drives on: no junction within {GATE_REACH:.0f} m"
    if gate.kind == "signal":
        return f"expert drives on: signal {gate.light} {'<=' if gate.distance <= 10 else '>'} 10 m"
    return f"expert drives on: {gate.kind} ahead"


def next_gate(expert: ExpertAgent, obs: dict) -> Gate | None:
    """The first junction entry ahead on the route within GATE_REACH, with a signal's state now."""
    lights = obs["privileged"]["lights"]
    for dist, gid in expert.route.gates:
        d = dist - expert.progress
        if -1.0 <= d <= GATE_REACH:
            gate = expert.town.gates[gid]
            light = LightCode(int(lights[gate.light])).name.lower() if gate.kind == "signal" else None
            return Gate(gate.kind, light, d)
    return None


def nearest_road_user(obs: dict, reach: float = AROUND) -> str:
    """The nearest vehicle or walker within `reach` of the ego in any direction, where it is in the
    ego frame (ahead / behind, left / right, in metres), its speed and which way it faces relative to
    the ego: the expert's corridor sees only what is on the route ahead, and a car that stands
    mid-turn facing a bus in the other lane, which has stopped for it, is a stand neither would leave."""
    ego, heading = np.asarray(obs["position"], float), float(obs["heading"][0])
    priv = obs["privileged"]
    vehicles = priv["vehicles"][: int(np.ravel(priv["vehicle_count"])[0])]
    walkers = priv["walkers"][: int(np.ravel(priv["walker_count"])[0])]
    kinds = ["vehicle"] * len(vehicles) + ["walker"] * len(walkers)
    xy = np.concatenate([vehicles[:, [VehicleColumn.X, VehicleColumn.Y]], walkers[:, [WalkerColumn.X, WalkerColumn.Y]]])
    yaw = np.concatenate([vehicles[:, VehicleColumn.HEADING], walkers[:, WalkerColumn.HEADING]])
    speed = np.concatenate([vehicles[:, VehicleColumn.SPEED], walkers[:, WalkerColumn.SPEED]])
    local = to_local(xy.astype(float), ego, heading)
    dist = np.hypot(local[:, 0], local[:, 1])
    if not len(dist) or dist.min() >= reach:
        return "no road user"
    i = int(dist.argmin())
    fwd, left = np.round(local[i], 1) + 0.0          # + 0.0: no "-0.0"
    facing = np.degrees((float(yaw[i]) - heading + np.pi) % (2 * np.pi) - np.pi)
    return (f"{kinds[i]} {fwd:+.1f} m ahead, {left:+.1f} m left, {float(speed[i]):.1f} m/s, facing {facing:+.0f} deg "
            f"(nearest within {reach:.0f} m)")


def snapshot(obs: dict, path: Path, scale: int = 4) -> None:
    """What the network saw: the camera panorama above the LiDAR BEV histogram, enlarged."""
    import cv2
    rgb = np.repeat(np.repeat(np.asarray(obs["rgb"], np.uint8), scale, 0), scale, 1)
    bev = np.asarray(obs["bev"], np.float32)
    grid = (np.clip(np.stack([bev[0], bev[1], bev[2] if len(bev) > 2 else bev[0] * 0], -1), 0, 1) * 255).astype(np.uint8)
    grid = cv2.resize(grid, (rgb.shape[0], rgb.shape[0]), interpolation=cv2.INTER_NEAREST)
    canvas = np.zeros((rgb.shape[0] * 2, rgb.shape[1], 3), np.uint8)
    canvas[: rgb.shape[0]] = rgb
    canvas[rgb.shape[0]:, : grid.shape[1]] = grid
    path.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(path), canvas[:, :, ::-1])


def replay(folder: Path, route: str, images: Path | None = None, min_steps: int = 50
           ) -> tuple[list[dict], float]:
    """Per step: time, speed, the expert's verdict; and the largest distance between the replayed
    ego and the run's trace. With `images`, the network's view 1 s into every stand of at least
    `min_steps` (written when the stand is that long)."""
    run = read_run(folder / "run.json")
    record = json.loads((folder / "records" / f"route_{route}_rep0.json").read_text())
    trace = load_trace(trace_file(folder, route, 0))
    agent_cls = resolve(run["agent"])
    agent = agent_cls()
    config = dict(run.get("agent_options", {}))
    if "controller" in run["agent_provenance"]:    # the controller version that drove it (read_run: 1 before named)
        config.setdefault("controller", run["agent_provenance"]["controller"])
    if run.get("checkpoint"):
        config["checkpoint"] = run["checkpoint"]
    agent.setup(config)
    rig = sensor_options((s.id, s.options) for s in agent.sensors())
    env = make_env(run["suite"], route, record["seed"], scenarios=run["scenarios"], privileged=True,
                   world=WorldConfig(traffic_mode=run["traffic"]), **rig)
    obs, _ = env.reset(seed=record["seed"])
    plan = RoutePlan(env.route.id, env.route.town, env.route.waypoints, env.dense)
    agent.reset(plan)
    expert = ExpertAgent()
    expert.reset(plan)
    contacts = solid_contacts(trace["events"], len(trace["x"]))
    sidewalk = on_sidewalk(trace["events"], len(trace["x"]))
    steps, deviation, done, standing_for = [], 0.0, False, 0
    while not done and len(steps) < len(trace["x"]):
        standing_for = standing_for + 1 if float(obs["speed"][0]) < STANDING else 0
        if images is not None and standing_for == min(SNAPSHOT_AT, min_steps):
            held = obs                     # 1 s into a stand: written if the stand lasts min_steps
        if images is not None and standing_for == min_steps:
            snapshot(held, images / f"route_{route}_t{env.world.time - min_steps / 10:06.1f}.png")
        verdict, speed = expert_verdict(expert, obs), float(obs["speed"][0])
        steps.append({"time": env.world.time, "speed": speed, "verdict": verdict, "gate": next_gate(expert, obs),
                      "around": nearest_road_user(obs) if speed < STANDING else None,   # read in stands only
                      "rc": None, "touching": tuple(contacts[len(steps)]), "off_road": sidewalk[len(steps)]})
        obs, _, term, trunc, info = env.step(agent.act(obs))
        done = term or trunc
        k = len(steps) - 1
        ego = env.world.ego.position
        deviation = max(deviation, float(np.hypot(ego[0] - trace["x"][k], ego[1] - trace["y"][k])))
        steps[-1]["rc"] = info["route_completion"]
    return steps, deviation


def stands(steps: list[dict], min_steps: int) -> list[tuple[int, int]]:
    """(first step, length) of every run of standing steps at least `min_steps` long."""
    out, k = [], 0
    while k < len(steps):
        if steps[k]["speed"] < STANDING:
            j = k
            while j < len(steps) and steps[j]["speed"] < STANDING:
                j += 1
            if j - k >= min_steps:
                out.append((k, j - k))
            k = j
        else:
            k += 1
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", help="a finished results folder of a learned agent, with traces")
    ap.add_argument("--routes", required=True, help="route ids, e.g. 0,1,4")
    ap.add_argument("--min-stand", type=float, default=5.0, help="[s] shortest stand listed")
    ap.add_argument("--images", type=Path, default=None, help="write the network's view 1 s into each stand here")
    args = ap.parse_args()
    folder = Path(args.results)
    for route in args.routes.split(","):
        steps, deviation = replay(folder, route, args.images, int(args.min_stand * 10))
        standing = [s for s in steps if s["speed"] < STANDING]
        names = [category(s["verdict"], s["gate"], s["touching"], s["off_road"]) for s in standing]
        would_go = sum(name.startswith("expert drives on") for name in names)
        off = sum(name.startswith(("touching", "on a sidewalk")) for name in names)
        print(f"route {route}: {len(steps)} steps replayed (largest distance to the run's trace {deviation:.3f} m); "
              f"standing {len(standing) / max(len(steps), 1):.0%} of the time, touching something solid or on a "
              f"sidewalk in {off / max(len(standing), 1):.0%} of it, and on the road the expert would have driven on "
              f"(no road user within {CLOSE_AHEAD:.0f} m) in {would_go / max(len(standing), 1):.0%} of it")
        totals: dict[str, int] = {}
        for name in names:
            totals[name] = totals.get(name, 0) + 1
        for name, n in sorted(totals.items(), key=lambda kv: -kv[1]):
            print(f"  {n / 10:6.1f} s ({n / max(len(standing), 1):4.0%} of standing): {name}")
        for first, length in stands(steps, int(args.min_stand * 10)):
            s0, s2 = steps[first], steps[min(first + 20, first + length - 1)]
            print(f"  t {s0['time']:6.1f} s, {length / 10:5.1f} s standing, RC {s0['rc']:5.1f}: expert at start: "
                  f"{s0['verdict']}; after 2 s: {s2['verdict']} ({s0['gate'] or 'no junction'}; "
                  f"after 2 s: {s2['gate'] or 'no junction'}); touching after 2 s: "
                  f"{', '.join(s2['touching']) or ('a sidewalk' if s2['off_road'] else 'nothing')}; "
                  f"around after 2 s: {s2['around']}"
                  + green_share(steps[first:first + length]))


def green_share(stand: list[dict], near: float = 10.0) -> str:
    """How much of a stand the signal within `near` metres ahead on the route was green ("" when
    there was none): a car that stands on through a green light did not read it."""
    at_signal = [s for s in stand if s["gate"] is not None and s["gate"].kind == "signal" and s["gate"].distance <= near]
    if not at_signal:
        return ""
    green = sum(s["gate"].light == "green" for s in at_signal)
    return f"; a signal within {near:.0f} m for {len(at_signal) / 10:.1f} s of it, green for {green / 10:.1f} s"


if __name__ == "__main__":
    main()
