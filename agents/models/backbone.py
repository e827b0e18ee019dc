"""RegNetY backbones from torchvision (no weight downloads): a stem and four stages."""
from __future__ import annotations

from dataclasses import dataclass
from functools import partial
from pathlib import Path

import torch
from torch import nn
from torchvision.models import regnet


@dataclass(frozen=True)
class BackboneConfig:
    """Either a torchvision architecture name or RegNet init parameters (Radosavovic et al.)."""
    arch: str = "regnet_y_1_6gf"  # regnet_y_* name, or "custom"
    depth: int = 0                # custom: total blocks
    w_0: int = 0                  # custom: initial width
    w_a: float = 0.0              # custom: width slope
    w_m: float = 0.0              # custom: width multiplier
    group_width: int = 8          # custom
    stem_width: int = 32


def build_regnet(cfg: BackboneConfig) -> regnet.RegNet:
    if cfg.arch != "custom":
        builder = getattr(regnet, cfg.arch, None)
        if builder is None or not cfg.arch.startswith("regnet_y"):
            raise ValueError(f"unknown backbone {cfg.arch!r}; use a torchvision regnet_y_* name or 'custom'")
        return builder(weights=None)
    params = regnet.BlockParams.from_init_params(cfg.depth, cfg.w_0, cfg.w_a, cfg.w_m, cfg.group_width,
                                                 se_ratio=0.25)
    return regnet.RegNet(params, stem_width=cfg.stem_width, norm_layer=partial(nn.BatchNorm2d, eps=1e-5, momentum=0.1))


class RegNetBackbone(nn.Module):
    """stem + four stages, run stage by stage by the network (fusion sits between them), so it has
    no forward of its own. `in_channels` sets the stem (3 for RGB, 2 or 3 for the LiDAR BEV histogram)."""

    def __init__(self, cfg: BackboneConfig, in_channels: int = 3) -> None:
        super().__init__()
        net = build_regnet(cfg)
        self.stem = net.stem
        if in_channels != 3:
            old = self.stem[0]
            self.stem[0] = nn.Conv2d(in_channels, old.out_channels, old.kernel_size, old.stride, old.padding,
                                     bias=False)
        self.stages = nn.ModuleList(list(net.trunk_output.children()))
        self.widths = [_out_width(stage) for stage in self.stages]

def _out_width(stage: nn.Module) -> int:
    """Channels a stage outputs: those of its last convolution."""
    convs = [m for m in stage.modules() if isinstance(m, nn.Conv2d)]
    return convs[-1].out_channels


def torchvision_to_backbone_keys(state: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """A torchvision RegNet state dict in RegNetBackbone's names: trunk_output.blockK -> stages.(K-1);
    the classifier (fc) is dropped."""
    out = {}
    for key, value in state.items():
        if key.startswith("fc."):
            continue
        if key.startswith("trunk_output.block"):
            block, rest = key[len("trunk_output.block"):].split(".", 1)
            key = f"stages.{int(block) - 1}.{rest}"
        out[key] = value
    return out


def load_backbone_weights(backbone: RegNetBackbone, path: str | Path) -> None:
    """Load a torchvision RegNetY state dict (e.g. ImageNet weights a user has as a file) into a backbone.
    Nothing is downloaded; a file that does not fit is an error naming the file and the tensors."""
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"backbone weights {path}: no such file")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # noqa: BLE001 - pickles that need code, truncated files, not a torch file
        raise ValueError(f"backbone weights {path}: not a tensor state dict torch can load safely ({err})") from err
    if isinstance(state, dict) and "state_dict" in state and isinstance(state["state_dict"], dict):
        state = state["state_dict"]
    state = torchvision_to_backbone_keys(state)
    own = backbone.state_dict()
    missing = sorted(set(own) - set(state))
    unexpected = sorted(set(state) - set(own))
    shapes = sorted(f"{k} {tuple(state[k].shape)} vs {tuple(own[k].shape)}" for k in set(own) & set(state)
                    if state[k].shape != own[k].shape)
    if missing or unexpected or shapes:
        parts = [f"{len(missing)} missing (e.g. {', '.join(missing[:3])})" if missing else "",
                 f"{len(unexpected)} unexpected (e.g. {', '.join(unexpected[:3])})" if unexpected else "",
                 f"{len(shapes)} of another shape (e.g. {'; '.join(shapes[:3])})" if shapes else ""]
        raise ValueError(f"backbone weights {path} do not fit this backbone: " + ", ".join(p for p in parts if p)
                         + "; use the torchvision state dict of the preset's architecture")
    backbone.load_state_dict(state)
