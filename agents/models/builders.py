"""One builder interface for every network: name + ModelConfig -> DrivingNetwork."""
from __future__ import annotations

from typing import Callable

from torch import nn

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


@register("transfuser")
def transfuser(cfg: ModelConfig) -> DrivingNetwork:
    """Teacher: GPT fusion on 5x22 + 8x8 anchors after each of the four stages."""
    f = cfg.fusion
    return DrivingNetwork(cfg, lambda widths: {
        k: AnchorFusion(widths[k], f.image_anchors, f.lidar_anchors, f.layers[i], f.heads, f.expansion, f.dropout)
        for i, k in enumerate(f.stages)})


@register("lightfuser")
def lightfuser(cfg: ModelConfig) -> DrivingNetwork:
    """Student: hybrid fusion on native tokens after stages 2-4: FAVOR+ first, exact attention later."""
    f = cfg.fusion
    img, lid = _stage_sizes(cfg)
    return DrivingNetwork(cfg, lambda widths: {
        k: HybridFusion(widths[k], f.width[i] if f.width else widths[k], img[k], lid[k], f.layers[i], f.heads,
                        f.expansion, f.dropout, f.attention[i], f.favor_features)
        for i, k in enumerate(f.stages)})


@register("latefusion")
def latefusion(cfg: ModelConfig) -> DrivingNetwork:
    """Baseline: the same backbones and heads, no attention fusion; pooled features concatenated."""
    return DrivingNetwork(cfg, lambda widths: {})


def build_model(name: str, preset: str = "paper") -> nn.Module:
    if name not in BUILDERS:
        raise ValueError(f"unknown model {name!r}; expected one of {', '.join(sorted(BUILDERS))}")
    return BUILDERS[name](load_preset(preset, name))
