"""Sensor cost per frame in a dense Town03 scene.

    python benchmarks/sensors.py [--frames 30]

Prints ms per frame for scene gathering, LiDAR ray casting (64 channels x 1024 columns, 85 m)
and the 256x256 BEV histogram. Targets (issue 3): LiDAR + BEV <= 4 ms per core; camera <= 4 ms;
the camera is not built yet, so no camera figure is printed.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

import drivebench
from drivebench.sensors.bev import BevSpec, histogram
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
    world, spec, bev_spec = env.world, LidarSpec(), BevSpec()
    t_scene = t_lidar = t_bev = 0.0
    for _ in range(args.frames):
        t0 = time.perf_counter()
        boxes = scene_boxes(world)
        t1 = time.perf_counter()
        points = cast(spec, boxes, world.ego.position, world.ego.heading)
        t2 = time.perf_counter()
        histogram(bev_spec, points, env.target_point())
        t3 = time.perf_counter()
        t_scene, t_lidar, t_bev = t_scene + t1 - t0, t_lidar + t2 - t1, t_bev + t3 - t2
        env.step(np.array([0.0, 0.3, 0.0]))
    n = args.frames / 1000
    print(f"Town03 route 12, {len(boxes)} boxes (vehicles, walkers, layout), {len(points)} points per sweep")
    print(f"scene {t_scene / n:.2f} ms, lidar {t_lidar / n:.2f} ms, bev {t_bev / n:.2f} ms, "
          f"lidar + bev (with scene) {(t_scene + t_lidar + t_bev) / n:.2f} ms per frame (target <= 4)")


if __name__ == "__main__":
    main()
