"""`drivebench render`: what the models see at one step of a route, as PNGs."""
from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from drivebench.agent import RoutePlan
from agents.expert import ExpertAgent
from drivebench.env import make_env
from drivebench.render.town_map import save_png

# BGR palette of the 7 semantic classes: unlabeled, vehicle, road, red light, pedestrian, road line, sidewalk
PALETTE = np.array([[0, 0, 0], [142, 0, 0], [128, 64, 128], [0, 0, 255], [60, 20, 220], [50, 234, 157],
                    [232, 35, 244]], np.uint8)
BEV_LABEL_BGR = np.array([[0, 0, 0], [128, 64, 128], [255, 255, 255]], np.uint8)


def render_route(suite: str, route: str, step: int, out: str | Path, seed: int = 0) -> list[Path]:
    """Drive `step` agent steps with the expert, then write RGB, depth, semantics and BEV images."""
    env = make_env(suite, route, seed=seed, sensors=("rgb", "depth", "semantics", "bev", "bev_semantics"))
    obs, _ = env.reset(seed=seed)
    agent = ExpertAgent()
    agent.reset(RoutePlan(env.route.id, env.route.town, env.route.waypoints, env.dense))
    for _ in range(step):
        obs, _, done, truncated, _ = env.step(agent.act(obs))
        if done or truncated:
            break
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    tag = f"route{env.route.id}_{env.route.weather.id}_step{step}"
    depth = np.clip(obs["depth"], 0, 50) / 50
    bev = obs["bev"]
    bev_img = np.stack([bev[2] * 255, bev[1] * 255, bev[0] * 255], -1).astype(np.uint8)
    images = {
        "rgb": obs["rgb"][:, :, ::-1],
        "depth": cv2.applyColorMap((255 * (1 - depth)).astype(np.uint8), cv2.COLORMAP_TURBO),
        "semantics": PALETTE[obs["semantics"]],
        "bev": bev_img,
        "bev_semantics": BEV_LABEL_BGR[obs["bev_semantics"]],
    }
    paths = []
    for name, img in images.items():
        path = out / f"{tag}_{name}.png"
        save_png(str(path), np.ascontiguousarray(img))
        paths.append(path)
    return paths
