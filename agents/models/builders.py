"""One builder interface for every network: name + ModelConfig -> DrivingNetwork."""
from __future__ import annotations

from typing import Callable

from agents.models.backbone import load_backbone_weights
from agents.models.config import ModelConfig, config_from_dict, load_preset
from agents.models.fusion import AnchorFusion, HybridFusion
from agents.models.geometric_fusion import GeometricFusion, bev_for_grid, camera_for_image
from agents.models.network import DrivingNetwork

BUILDERS: dict[str, Callable[[ModelConfig], DrivingNetwork]] = {}


def register(name: str):
    """Register a builder under a name; a second builder for the same name is an error."""
    def wrap(fn):
        if name in BUILDERS and BUILDERS[name] is not fn:
            raise ValueError(f"model {name!r} is already registered by {BUILDERS[name].__module__}."
                             f"{BUILDERS[name].__name__}; choose another name")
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
        k: AnchorFusion(widths[k], f.image_anchors, f.lidar_anchors, f.layers[i], f.heads, f.expansion, f.dropout,
                        f.velocity_embedding)
        for i, k in enumerate(f.stages)})


@register("lightfuser")
def lightfuser(cfg: ModelConfig) -> DrivingNetwork:
    """Student: hybrid fusion on native tokens after stages 2-4: FAVOR+ first, exact attention later."""
    f = cfg.fusion
    img, lid = _stage_sizes(cfg)
    return DrivingNetwork(cfg, lambda widths: {
        k: HybridFusion(widths[k], f.width[i] if f.width else widths[k], img[k], lid[k], f.layers[i], f.heads,
                        f.expansion, f.dropout, f.attention[i], f.favor_features,
                        f.velocity_embedding)
        for i, k in enumerate(f.stages)})


@register("geometricfusion")
def geometricfusion(cfg: ModelConfig) -> DrivingNetwork:
    """Baseline (Table 4): after each stage, BEV cells gather image features at their pixels and image
    pixels the BEV features of their ground cell (the rig's geometry), through a small MLP, added."""
    f = cfg.fusion
    img, lid = _stage_sizes(cfg)
    cam, bev = camera_for_image(*cfg.image_size), bev_for_grid(cfg.bev_size)
    return DrivingNetwork(cfg, lambda widths: {
        k: GeometricFusion(widths[k], f.width[i] if f.width else widths[k], img[k], lid[k], cam, bev)
        for i, k in enumerate(f.stages)})


@register("latefusion")
def latefusion(cfg: ModelConfig) -> DrivingNetwork:
    """Baseline: the same backbones and heads, no attention fusion; pooled features concatenated."""
    return DrivingNetwork(cfg, lambda widths: {})


def build_model(name: str, preset: str = "paper", backbone_weights: str | None = None,
                **overrides) -> DrivingNetwork:
    """The network `name` in `preset`, with keyword overrides of any config field (validated as the
    preset's YAML is), e.g. build_model("lightfuser", "compact", bev_channels=3,
    fusion={"favor_features": 64}). `backbone_weights`: a torchvision RegNetY state dict file for the
    image backbone (ImageNet weights, where a user has them; nothing is downloaded)."""
    if name not in BUILDERS:
        raise ValueError(f"unknown model {name!r}; expected one of {', '.join(sorted(BUILDERS))}")
    model = BUILDERS[name](load_preset(preset, name, overrides))
    if backbone_weights is not None:
        load_backbone_weights(model.image_backbone, backbone_weights)
    return model


def build_from_checkpoint(meta: dict, where: str) -> DrivingNetwork:
    """The network a checkpoint was trained as: from the full config its metadata carries, so that
    it stays loadable when its preset is re-sized later; checkpoints without one (none shipped) take
    their preset's current entry. `where` names the file in errors."""
    if "model_config" not in meta:
        return build_model(meta["model"], meta["preset"])
    cfg = config_from_dict(meta["model_config"], f"{where}: model_config")
    if cfg.name not in BUILDERS:
        raise ValueError(f"{where}: model {cfg.name!r} unknown; expected one of {', '.join(sorted(BUILDERS))}")
    return BUILDERS[cfg.name](cfg)
