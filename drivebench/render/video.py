"""Per-route MP4 (`evaluate --video`): the camera panorama (front camera in the middle) above a
top-down BEV around the ego with the route, the target point, the agent's predicted waypoints
(when it exposes `predicted`), actors and infraction markers."""
from __future__ import annotations

import os
from pathlib import Path

import cv2
import numpy as np

from drivebench.render.town_map import LIGHT_BGR, draw_town
from drivebench.sensors.camera import CameraSpec, render
from drivebench.sensors.scene import scene_boxes
from drivebench.world.geometry import box_corners, to_world

SIZE = 320        # [px] square BEV panel
SCALE = 4.0       # [px/m]: the BEV panel covers 80 m
CAMERA = CameraSpec()
WIDTH, HEIGHT = CAMERA.crop, CAMERA.height + SIZE  # frame: camera above, BEV below


class RouteVideo:
    def __init__(self, town, route, fps: int = 10, weather=None) -> None:
        self.town, self.route, self.fps, self.weather = town, route, fps, weather
        self.base, self.view = draw_town(town, scale=SCALE, max_side=10 ** 6)
        self.frames: list[np.ndarray] = []

    def add(self, env, agent, infractions) -> None:
        world = env.world
        img = self.base.copy()
        v = self.view
        states = world.light_states()
        for light in self.town.lights:
            cv2.circle(img, tuple(v.pts(np.array(light.position))), 5, LIGHT_BGR[states[light.id]], -1)
        cv2.polylines(img, [v.pts(self.route.points)], False, (255, 120, 0), 2, cv2.LINE_AA)
        xy, hd = world.traffic.poses()
        for npc, p, h in zip(world.traffic.npcs, xy, hd):
            cv2.fillPoly(img, [v.pts(box_corners(p, h, npc.length, npc.width)[0])], (200, 200, 200))
        for p in world.walkers.positions:
            cv2.circle(img, tuple(v.pts(p)), 3, (0, 200, 255), -1)
        e, params = world.ego, world.config.ego
        cv2.fillPoly(img, [v.pts(box_corners(e.position, e.heading, params.length, params.width)[0])], (0, 0, 255))
        world_tp = to_world(env.target_point(), e.position, e.heading)      # the agent's target and the
        previous = to_world(env.previous_target_point(), e.position, e.heading)   # plan point before it
        cv2.line(img, tuple(v.pts(previous)), tuple(v.pts(world_tp)), (255, 0, 255), 1, cv2.LINE_AA)
        cv2.circle(img, tuple(v.pts(world_tp)), 5, (255, 0, 255), 2)
        predicted = getattr(agent, "predicted", None)
        if predicted is not None and len(predicted):
            for p in np.asarray(predicted).reshape(-1, 2):
                cv2.circle(img, tuple(v.pts(p)), 3, (0, 255, 0), -1)
        for inf in infractions:
            cv2.drawMarker(img, tuple(v.pts(np.array(inf.position))), (0, 0, 255), cv2.MARKER_TILTED_CROSS, 16, 3)
        c = v.pts(e.position)
        half = SIZE // 2
        pad = cv2.copyMakeBorder(img, half, half, half, half, cv2.BORDER_CONSTANT, value=(0, 0, 0))
        bev = pad[c[1]:c[1] + SIZE, c[0]:c[0] + SIZE]
        camera = render(CAMERA, scene_boxes(world), self.town.name, e.position, e.heading, self.weather,
                        seed=len(self.frames)).rgb[:, :, ::-1]
        frame = np.zeros((HEIGHT, WIDTH, 3), np.uint8)
        frame[:CAMERA.height] = camera
        x0 = (WIDTH - SIZE) // 2
        frame[CAMERA.height:, x0:x0 + SIZE] = bev
        cv2.putText(frame, f"t {world.time:6.1f}s  v {e.speed * 3.6:5.1f} km/h", (8, CAMERA.height + 20),
                    cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1, cv2.LINE_AA)
        cv2.putText(frame, f"infractions {len(infractions)}", (8, CAMERA.height + 42), cv2.FONT_HERSHEY_SIMPLEX,
                    0.5, (0, 0, 255) if infractions else (255, 255, 255), 1, cv2.LINE_AA)
        self.frames.append(frame)

    def save(self, path: str | Path) -> None:
        path = Path(path)
        tmp = path.with_name(f".{path.stem}.tmp.mp4")
        writer = cv2.VideoWriter(str(tmp), cv2.VideoWriter_fourcc(*"mp4v"), self.fps, (WIDTH, HEIGHT))
        if not writer.isOpened():
            raise OSError(f"cannot open a video writer for {path}")
        for f in self.frames:
            writer.write(f)
        writer.release()
        os.replace(tmp, path)
