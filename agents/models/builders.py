"""One builder interface for every network: name + ModelConfig -> DrivingNetwork."""
from __future__ import annotations

from typing import Callable

from torch import nn

from agents.models.backbone import RegNetBackbone
from agents.models.config import ModelConfig, load_preset
from agents.models.fusion import AnchorFusion, HybridFusion
from agents.models.network import DrivingNetwork

BUILDERS: dict[str, Callable[[ModelConfig], DrivingNetwork]] = {}


def register(name: str):
    def wrap(fn):
        BUILDERS[name] = fn
        return fn
    return wrap


def _stage_sizes(cfg: ModelConfig) -> tuple[list[tuple[int, int]], list[tuple[int, int]]]:
    """Spatial size of every backbone stage: strides 4, 8, 16, 32."""
    h, w = cfg.image_size
    s = cfg.bev_size
    img = [(-(-h // 2 ** (k + 2)), -(-w // 2 ** (k + 2))) for k in range(4)]
    lid = [(-(-s // 2 ** (k + 2)), -(-s // 2 ** (k + 2))) for k in range(4)]
    return img, lid


def _widths(cfg: ModelConfig) -> list[int]:
    return RegNetBackbone(cfg.image_backbone).widths


@register("transfuser")
def transfuser(cfg: ModelConfig) -> DrivingNetwork:
    """Teacher: GPT fusion on 5x22 + 8x8 anchors after each of the four stages."""
    f, widths = cfg.fusion, _widths(cfg)
    fusion = {k: AnchorFusion(widths[k], f.image_anchors, f.lidar_anchors, f.layers[i], f.heads, f.expansion,
                              f.dropout) for i, k in enumerate(f.stages)}
    return DrivingNetwork(cfg, fusion)


@register("lightfuser")
def lightfuser(cfg: ModelConfig) -> DrivingNetwork:
    """Student: hybrid fusion on native tokens after stages 2-4: FAVOR+ first, exact attention later."""
    f, widths = cfg.fusion, _widths(cfg)
    img, lid = _stage_sizes(cfg)
    fusion = {}
    for i, k in enumerate(f.stages):
        width = f.width[i] if f.width else widths[k]
        fusion[k] = HybridFusion(widths[k], width, img[k], lid[k], f.layers[i], f.heads, f.expansion, f.dropout,
                                 f.attention[i], f.favor_features, f.favor_redraw)
    return DrivingNetwork(cfg, fusion)


@register("latefusion")
def latefusion(cfg: ModelConfig) -> DrivingNetwork:
    """Baseline: the same backbones and heads, no attention fusion; pooled features concatenated."""
    return DrivingNetwork(cfg, {})


def build_model(name: str, preset: str = "paper") -> nn.Module:
    if name not in BUILDERS:
        raise ValueError(f"unknown model {name!r}; expected one of {', '.join(sorted(BUILDERS))}")
    return BUILDERS[name](load_preset(preset, name))
