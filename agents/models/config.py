"""Model configuration: one dataclass tree, loaded from one YAML preset file (presets/*.yaml)."""
from __future__ import annotations

from dataclasses import dataclass, field, fields
from pathlib import Path

import yaml

from agents.models.backbone import BackboneConfig
from agents.models.path_plan import PATH_POINTS, PATH_SPACING, PLANS, SPEED_BINS

PRESETS_DIR = Path(__file__).resolve().parent / "presets"


@dataclass(frozen=True)
class FusionConfig:
    stages: tuple[int, ...] = (0, 1, 2, 3)          # backbone stages (0-based) followed by fusion
    attention: tuple[str, ...] = ("exact",) * 4    # per fused stage: exact | favor
    width: tuple[int, ...] | None = None           # shared token width per fused stage (None: channels)
    layers: tuple[int, ...] = (4, 4, 4, 4)
    heads: int = 4
    expansion: int = 4
    dropout: float = 0.1
    image_anchors: tuple[int, int] = (5, 22)
    lidar_anchors: tuple[int, int] = (8, 8)
    favor_features: int | None = None              # random features (None: d ln d)
    favor_redraw: int = 1000                       # optimizer steps between redraws (the trainer's job)
    favor_seed: int = 0
    velocity_embedding: bool = False               # TransFuser's default: off                            # each FAVOR+ layer's features derive from it and its name


@dataclass(frozen=True)
class ModelConfig:
    name: str                                      # transfuser | lightfuser | latefusion
    image_size: tuple[int, int] = (160, 704)
    bev_size: int = 256
    bev_channels: int = 2
    target_points: int = 1                         # 2: the plan point before the target point too (the GRU reads both)
    image_backbone: BackboneConfig = field(default_factory=BackboneConfig)
    lidar_backbone: BackboneConfig = field(default_factory=BackboneConfig)
    fusion: FusionConfig | None = field(default_factory=FusionConfig)
    feature_dim: int = 512
    bev_fpn_channels: int = 64
    decoder_width: int = 64
    waypoints: int = 4
    plan: str = "waypoints"                        # waypoints: TransFuser's; path: path + target speed (path_plan.py)
    path_points: int = PATH_POINTS                 # plan path: points along the path, path_spacing metres apart
    path_spacing: float = PATH_SPACING
    speed_bins: tuple[float, ...] = SPEED_BINS     # plan path: the target-speed classes [m/s]
    semantic_classes: int = 7
    bev_classes: int = 3
    detection_classes: int = 2
    yaw_bins: int = 12


INPUT_FIELDS = ("bev_channels", "target_points")   # what a network reads besides the preset's input sizes


def network_reads(model_config: dict) -> dict[str, int]:
    """A checkpoint's `model_config` input fields (INPUT_FIELDS; ModelConfig's defaults where an older
    one lacks them): the DrivingDataset arguments that feed that network."""
    defaults = {f.name: f.default for f in fields(ModelConfig)}
    return {k: int(model_config.get(k, defaults[k])) for k in INPUT_FIELDS}


def _build(cls, data: dict, where: str):
    known = {f.name: f for f in fields(cls)}
    unknown = set(data) - set(known)
    if unknown:
        raise ValueError(f"{where}: unknown key(s) {sorted(unknown)}; known: {sorted(known)}")
    out = {}
    for k, v in data.items():
        sub = {"image_backbone": BackboneConfig, "lidar_backbone": BackboneConfig, "fusion": FusionConfig}.get(k)
        if sub is not None and isinstance(v, dict):
            out[k] = _build(sub, v, f"{where}.{k}")
        elif isinstance(v, list):
            out[k] = tuple(tuple(x) if isinstance(x, list) else x for x in v)
        else:
            out[k] = v
    return cls(**out)


NESTED = ("image_backbone", "lidar_backbone", "fusion")


def _merge(base: dict, overrides: dict) -> dict:
    """Overrides on top of a preset's entries; a dict for a nested config updates its fields."""
    out = dict(base)
    for key, value in overrides.items():
        if key in NESTED and isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = {**out[key], **value}
        else:
            out[key] = value
    return out


def config_from_dict(data: dict, where: str) -> ModelConfig:
    """A ModelConfig from its plain-data form (a checkpoint's `model_config`), validated as a preset is."""
    return _build(ModelConfig, data, where)


def load_preset(preset: str, model: str, overrides: dict | None = None) -> ModelConfig:
    """The config of `model` (transfuser | lightfuser | latefusion | geometricfusion) in a preset
    (paper | compact | tiny or a YAML path), with `overrides` of any field, validated as the YAML is
    (e.g. {"bev_channels": 3, "fusion": {"favor_features": 64}})."""
    path = Path(preset) if preset.endswith((".yaml", ".yml")) else PRESETS_DIR / f"{preset}.yaml"
    if not path.exists():
        names = sorted(p.stem for p in PRESETS_DIR.glob("*.yaml"))
        raise ValueError(f"unknown preset {preset!r}; expected one of {names} or a YAML file path")
    data = yaml.safe_load(path.read_text())
    if model not in data.get("models", {}):
        raise ValueError(f"{path}: no model {model!r} under 'models' (has {sorted(data.get('models', {}))})")
    merged = {**data.get("inputs", {}), **data["models"][model], "name": model}
    if overrides:
        merged = _merge(merged, overrides)
    config = _build(ModelConfig, merged, f"{path}:models.{model}" + (" with overrides" if overrides else ""))
    if config.bev_channels not in (2, 3):
        raise ValueError(f"{path}:models.{model}: bev_channels {config.bev_channels}; expected 2 (below and above "
                         "the ground threshold) or 3 (with the target-point disc)")
    if config.target_points not in (1, 2):
        raise ValueError(f"{path}:models.{model}: target_points {config.target_points}; expected 1 (TransFuser's "
                         "target point) or 2 (with the plan point before it)")
    if config.plan not in PLANS:
        raise ValueError(f"{path}:models.{model}: plan {config.plan!r}; expected one of {', '.join(PLANS)} "
                         "(drivebench train --plan)")
    return config
