"""Component-level profile of a network (the seed paper's Table 6): latency per component
(image backbone, LiDAR backbone, fusion, decoder, head) as median and IQR over N runs after
warm-up (synchronised on CUDA), total and FPS; parameters and MACs per component; peak memory.

What is timed: each component by forward hooks around its modules within the pass (summed when a
component has several modules), and the total as the wall time of the whole forward, timed on
its own: the total is not the sum of the components; it also holds the glue between modules
(pooling, concatenation, the heads' small ops), a few percent.

By default the inference pipeline is profiled (heads="driving": what the agent reads at test time,
as the paper and TransFuser's agent do); heads="all" adds the auxiliary training-only decoders.
Latency, MACs and memory follow the heads profiled; parameters are always the whole model's."""
from __future__ import annotations

import json
import time
from dataclasses import dataclass, field, fields
from pathlib import Path

import numpy as np
import torch
from torch import nn
from torch.utils.flop_counter import FlopCounterMode, sdpa_flop_count

from agents.live_memory import LiveTensorBytes

COMPONENTS = ("image_backbone", "lidar_backbone", "fusion", "decoder", "head")
PREFIXES = {"image_backbone": "image_backbone", "lidar_backbone": "lidar_backbone", "fusion": "fusion",
            "image_proj": "decoder", "lidar_proj": "decoder", "late": "fusion", "semantics_decoder": "decoder",
            "depth_decoder": "decoder", "bev_decoder": "decoder", "waypoints": "head", "bev_heads": "head"}


def component_of(name: str) -> str:
    return PREFIXES[name.split(".")[0]]


def timed_modules(model: nn.Module) -> list[tuple[str, nn.Module]]:
    """Disjoint modules whose calls together make up the whole forward pass."""
    out = []
    for name, child in model.named_children():
        if name in ("image_backbone", "lidar_backbone"):
            out += [(f"{name}.stem", child.stem)] + [(f"{name}.stages.{k}", s) for k, s in enumerate(child.stages)]
        elif name == "fusion":
            out += [(f"fusion.{k}", m) for k, m in child.items()]
        elif child is not None:
            out.append((name, child))
    return out


@dataclass
class Profile:
    model: str
    preset: str
    device: str
    runs: int
    heads: str = "driving"  # "driving": the inference pipeline; "all": with the auxiliary decoders
    latency_ms: dict[str, tuple[float, float]] = field(default_factory=dict)  # component -> (median, IQR)
    params: dict[str, int] = field(default_factory=dict)
    macs: dict[str, float] = field(default_factory=dict)
    peak_memory_mb: float = 0.0

    @property
    def total_ms(self) -> float:
        return self.latency_ms["total"][0]

    @property
    def fps(self) -> float:
        return 1000.0 / self.total_ms


def example_inputs(cfg, batch: int = 1, device: str = "cpu"):
    g = torch.Generator().manual_seed(0)
    rgb = torch.rand(batch, 3, *cfg.image_size, generator=g) * 255  # camera pixels, as the agent feeds them
    bev = torch.rand(batch, cfg.bev_channels, cfg.bev_size, cfg.bev_size, generator=g)
    tp = torch.tensor([[10.0, 0.0, -20.0, 0.0][: 2 * cfg.target_points]]).repeat(batch, 1)
    speed = torch.full((batch, 1), 5.0)
    return tuple(t.to(device) for t in (rgb, bev, tp, speed))


def count_params(model: nn.Module) -> dict[str, int]:
    out = {c: 0 for c in COMPONENTS}
    for name, p in model.named_parameters():
        out[component_of(name)] += p.numel()
    out["total"] = sum(out[c] for c in COMPONENTS)
    return out


def _cpu_attention_flops(query_shape, key_shape, value_shape, *args, out_shape=None, **kwargs) -> int:
    """torch's counter has no formula for the CPU attention kernel: the same as its CUDA kernels'."""
    return sdpa_flop_count(query_shape, key_shape, value_shape)


# kernels the flop counter would otherwise count as 0 FLOPs
EXTRA_FLOP_FORMULAS = {torch.ops.aten._scaled_dot_product_flash_attention_for_cpu: _cpu_attention_flops}


def count_macs(model: nn.Module, inputs, heads: str = "driving") -> dict[str, float]:
    """Multiply-accumulates per component (torch's flop counter counts 2 FLOPs per MAC), exact
    attention included on every device."""
    counter = FlopCounterMode(display=False, custom_mapping=EXTRA_FLOP_FORMULAS)
    with torch.no_grad(), counter:
        model(*inputs, heads=heads)
    flops = counter.get_flop_counts()
    root = type(model).__name__
    out = {c: 0.0 for c in COMPONENTS}
    for name, _ in timed_modules(model):  # disjoint modules: no double counting
        key = f"{root}.{name}"
        if key in flops:
            out[component_of(name)] += sum(flops[key].values()) / 2
    out["total"] = sum(flops["Global"].values()) / 2
    return out


def peak_memory(model: nn.Module, inputs, device: str, heads: str = "driving") -> float:
    """[MB] of activations at their peak during one forward, above what was allocated before it.
    CUDA: the allocator's peak; CPU: the peak of live tensor bytes (`live_memory.LiveTensorBytes`)."""
    with torch.no_grad():
        if device.startswith("cuda"):
            torch.cuda.synchronize()
            torch.cuda.reset_peak_memory_stats()
            base = torch.cuda.memory_allocated()
            model(*inputs, heads=heads)
            torch.cuda.synchronize()
            return (torch.cuda.max_memory_allocated() - base) / 2 ** 20
        with LiveTensorBytes() as meter:
            model(*inputs, heads=heads)
    return meter.peak / 2 ** 20


class _Timer:
    """Forward hooks that sum each component's wall time within one forward pass."""

    def __init__(self, model: nn.Module, sync) -> None:
        self.times: dict[str, float] = {}
        self.starts: dict[int, float] = {}
        self.handles = []
        for k, (mname, mod) in enumerate(timed_modules(model)):
            comp = component_of(mname)
            self.handles.append(mod.register_forward_pre_hook(lambda m, a, key=k: self._pre(key, sync)))
            self.handles.append(mod.register_forward_hook(lambda m, a, o, key=k, c=comp: self._post(key, c, sync)))

    def _pre(self, key, sync) -> None:
        sync()
        self.starts[key] = time.perf_counter()

    def _post(self, key, comp, sync) -> None:
        sync()
        self.times[comp] = self.times.get(comp, 0.0) + time.perf_counter() - self.starts[key]

    def remove(self) -> None:
        for h in self.handles:
            h.remove()


def profile_models(models: list[tuple[str, nn.Module]], preset: str, device: str = "cpu", runs: int = 20,
                   warmup: int = 3, heads: str = "driving") -> list[Profile]:
    """Profile several models side by side: each iteration runs every model once, in turn, so that
    machine noise falls on all of them alike (ratios between them are what to trust)."""
    sync = torch.cuda.synchronize if device.startswith("cuda") else (lambda: None)
    entries = []
    for name, model in models:
        model = model.to(device).eval()
        entries.append((name, model, example_inputs(model.cfg, device=device), _Timer(model, sync),
                        {c: [] for c in COMPONENTS + ("total",)}))
    with torch.no_grad():
        for i in range(warmup + runs):
            for name, model, inputs, timer, samples in entries:
                timer.times.clear()
                sync()
                t0 = time.perf_counter()
                model(*inputs, heads=heads)
                sync()
                total = time.perf_counter() - t0
                if i >= warmup:
                    for c in COMPONENTS:
                        samples[c].append(timer.times.get(c, 0.0) * 1000)
                    samples["total"].append(total * 1000)
    out = []
    for name, model, inputs, timer, samples in entries:
        timer.remove()
        prof = Profile(name, preset, device, runs, heads)
        for c, xs in samples.items():
            q1, med, q3 = np.percentile(xs, [25, 50, 75])
            prof.latency_ms[c] = (float(med), float(q3 - q1))
        prof.params = count_params(model)
        prof.macs = count_macs(model, inputs, heads)
        prof.peak_memory_mb = peak_memory(model, inputs, device, heads)
        out.append(prof)
    return out


def read_profiles(path: str | Path) -> list[Profile]:
    """The profiles a `drivebench profile --json` run wrote (its extra fields, e.g. onnx_ms, dropped)."""
    names = {f.name for f in fields(Profile)}
    data = json.loads(Path(path).read_text())
    if "profiles" not in data:
        raise ValueError(f"{path}: not a `drivebench profile --json` file (no 'profiles' list)")
    return [Profile(**{k: v for k, v in entry.items() if k in names}) for entry in data["profiles"]]


def read_onnx_ms(path: str | Path) -> dict[str, tuple[float, float]]:
    """(median, IQR) [ms] in onnxruntime per model of a `drivebench profile --onnx --json` file."""
    data = json.loads(Path(path).read_text())
    return {e["model"]: tuple(e["onnx_ms"]) for e in data.get("profiles", []) if e.get("onnx_ms")}


def format_onnx(onnx_ms: dict[str, tuple[float, float]]) -> str:
    """One line per model in onnxruntime, and the student/teacher ratio when both were timed."""
    lines = [f"{name}: onnxruntime (CPU) median {med:.2f} ms (IQR {iqr:.2f})" for name, (med, iqr) in onnx_ms.items()]
    if {"transfuser", "lightfuser"} <= set(onnx_ms):
        lines.append(f"onnxruntime lightfuser / transfuser: {onnx_ms['lightfuser'][0] / onnx_ms['transfuser'][0]:.3f}x")
    return "\n".join(lines)


def format_table(profiles: list[Profile]) -> str:
    rows = [("component", *[f"{p.model} ms (IQR)" for p in profiles])]
    for c in COMPONENTS + ("total",):
        rows.append((c, *[f"{p.latency_ms[c][0]:.2f} ({p.latency_ms[c][1]:.2f})" for p in profiles]))
    rows.append(("FPS", *[f"{p.fps:.2f}" for p in profiles]))
    for c in COMPONENTS + ("total",):
        rows.append((f"params {c} [M]", *[f"{p.params[c] / 1e6:.2f}" for p in profiles]))
    for c in COMPONENTS + ("total",):
        rows.append((f"MACs {c} [G]", *[f"{p.macs[c] / 1e9:.2f}" for p in profiles]))
    rows.append(("peak memory [MB]", *[f"{p.peak_memory_mb:.0f}" for p in profiles]))
    if len(profiles) == 2:  # teacher vs student: the reduction column
        a, b = profiles
        def red(x, y):
            return f"{(1 - y / x) * 100:.1f}% ({y / x:.3f}x)" if x else "-"
        extra = [red(a.latency_ms[c][0], b.latency_ms[c][0]) for c in COMPONENTS + ("total",)]
        extra += [red(1 / a.fps, 1 / b.fps)]
        extra += [red(a.params[c], b.params[c]) for c in COMPONENTS + ("total",)]
        extra += [red(a.macs[c], b.macs[c]) for c in COMPONENTS + ("total",)]
        extra += [red(a.peak_memory_mb, b.peak_memory_mb)]
        rows = [rows[0] + ("reduction (student/teacher)",)] + [r + (e,) for r, e in zip(rows[1:], extra)]
    widths = [max(len(str(r[k])) for r in rows) for k in range(len(rows[0]))]
    lines = ["| " + " | ".join(str(v).ljust(w) for v, w in zip(r, widths)) + " |" for r in rows]
    lines.insert(1, "| " + " | ".join("-" * w for w in widths) + " |")
    return "\n".join(lines)
