"""RegNetY backbones from torchvision (no weight downloads): a stem and four stages."""
from __future__ import annotations

from dataclasses import dataclass
from functools import partial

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
