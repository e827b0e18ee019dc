"""Sensor cost per frame in a dense Town03 scene.

    python benchmarks/sensors.py [--frames 30]

Prints ms per frame for scene gathering, the camera (RGB + depth + semantics, 160 x 704, with the
route's weather, and again under the costliest weather, HardRain at Night: rain streaks, lamps,
headlights), LiDAR ray casting (64 channels x 1024 columns, 85 m) and the 256 x 256 BEV histogram,
then agent steps/s of the env with every sensor on. The compiled kernels are warmed up (and cached
on disk by numba) before timing. Targets (issue 3): camera <= 4 ms, LiDAR + BEV <= 4 ms per core,
full env >= 60 agent steps/s.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

import drivebench
from drivebench.env import SENSORS
from drivebench.routing.weather import Weather
from drivebench.sensors.bev import BevSpec, histogram
from drivebench.sensors.camera import CameraSpec, render
from drivebench.sensors.lidar import LidarSpec, cast
from drivebench.sensors.scene import scene_boxes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=30)
    args = parser.parse_args()
    env = drivebench.make_env("longest6-like", 12, seed=0)
    env.reset()
    for _ in range(50):  # let traffic and walkers fill in
        env.step(np.array([0.0, 0.0, 1.0]))
    world, spec, bev_spec, cam = env.world, LidarSpec(), BevSpec(), CameraSpec()
    t0 = time.perf_counter()
    render(cam, scene_boxes(world), world.town.name, world.ego.position, world.ego.heading)  # paint raster, kernels
    cast(spec, scene_boxes(world), world.ego.position, world.ego.heading)
    print(f"first frame (town paint raster, kernels loaded or compiled): {time.perf_counter() - t0:.2f} s")
    storm = Weather("HardRain", "Night")
    t_scene = t_lidar = t_bev = t_cam = t_storm = 0.0
    for _ in range(args.frames):
        t0 = time.perf_counter()
        boxes = scene_boxes(world)
        tc = time.perf_counter()
        render(cam, boxes, world.town.name, world.ego.position, world.ego.heading, env.route.weather)
        t_cam += time.perf_counter() - tc
        ts = time.perf_counter()
        render(cam, boxes, world.town.name, world.ego.position, world.ego.heading, storm)
        t_storm += time.perf_counter() - ts
        t1 = time.perf_counter()
        points = cast(spec, boxes, world.ego.position, world.ego.heading)
        t2 = time.perf_counter()
        histogram(bev_spec, points, env.target_point())
        t3 = time.perf_counter()
        t_scene, t_lidar, t_bev = t_scene + (tc - t0), t_lidar + t2 - t1, t_bev + t3 - t2
        env.step(np.array([0.0, 0.3, 0.0]))
    n = args.frames / 1000
    print(f"Town03 route 12, {len(boxes)} boxes (vehicles, walkers, layout), {len(points)} points per sweep")
    full = drivebench.make_env("longest6-like", 12, seed=0, sensors=SENSORS)
    full.reset()
    for _ in range(50):
        full.step(np.array([0.0, 0.0, 1.0]))
    t0 = time.perf_counter()
    for _ in range(args.frames):
        full.step(np.array([0.0, 0.3, 0.0]))
    full_sps = args.frames / (time.perf_counter() - t0)
    print(f"full env with all sensors {SENSORS}: {full_sps:.1f} agent steps/s (target >= 60)")
    print(f"scene {t_scene / n:.2f} ms, camera {t_cam / n:.2f} ms ({env.route.weather.id}; "
          f"{t_storm / n:.2f} ms {storm.id}; target <= 4), lidar {t_lidar / n:.2f} ms, "
          f"bev {t_bev / n:.2f} ms, lidar + bev (with scene) {(t_scene + t_lidar + t_bev) / n:.2f} ms "
          "per frame (target <= 4)")


if __name__ == "__main__":
    main()
