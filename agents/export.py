"""ONNX export of a network and a parity check against PyTorch in onnxruntime.

The seed paper names uneven Performer support in embedded runtimes as a deployment risk:
FAVOR+ here is plain matmuls, exps and reductions, so it exports with standard ONNX ops.
"""
from __future__ import annotations

import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
import torch
from torch import nn

from agents.models.builders import build_model
from agents.profiling import example_inputs

DRIVING_OUTPUTS = ("waypoints", "heatmap", "box_size", "box_offset", "yaw_class", "yaw_res", "velocity", "brake")
OUTPUTS = {"driving": DRIVING_OUTPUTS, "all": DRIVING_OUTPUTS + ("semantics", "depth", "bev_semantics")}
INPUTS = ("rgb", "bev", "target_point", "speed")
PLAN_OUTPUTS = {"waypoints": (), "path": ("path", "target_speed")}   # what a plan adds (models/path_plan.py)


def outputs(model: nn.Module, heads: str = "driving") -> tuple[str, ...]:
    """The named outputs of a network's graph: the heads', then its plan's."""
    return OUTPUTS[heads] + PLAN_OUTPUTS[getattr(model.cfg, "plan", "waypoints")]


class ExportWrapper(nn.Module):
    """The network with its head outputs as a flat tuple (ONNX has no dict outputs)."""

    def __init__(self, model: nn.Module, heads: str = "driving") -> None:
        super().__init__()
        self.model, self.heads = model, heads

    def forward(self, rgb, bev, target_point, speed):
        out = self.model(rgb, bev, target_point, speed, heads=self.heads)
        return tuple(out[k] for k in outputs(self.model, self.heads))


def export(model: nn.Module, path: str | Path, heads: str = "driving") -> Path:
    """The deployed pipeline (heads="driving") or every head ("all") as one ONNX graph."""
    path = Path(path)
    wrapper = ExportWrapper(model.eval(), heads)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # the tracer's notes on shapes taken as constants: the graph is per preset
        torch.onnx.export(wrapper, example_inputs(model.cfg), str(path), input_names=list(INPUTS),
                          output_names=list(outputs(model, heads)), opset_version=17, dynamo=False)
    return path


def session(path: str | Path, threads: int | None = None):
    """An onnxruntime CPU session; `threads` caps its intra- and inter-op threads (None: its default)."""
    import onnxruntime as ort
    opts = ort.SessionOptions()
    opts.log_severity_level = 3
    if threads is not None:
        opts.intra_op_num_threads = opts.inter_op_num_threads = threads
    return ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])


def feed(sess, inputs) -> dict:
    """The inputs the exported graph kept (ONNX drops unused ones, e.g. speed in Late Fusion)."""
    wanted = {i.name for i in sess.get_inputs()}
    return {k: v.numpy() for k, v in zip(INPUTS, inputs) if k in wanted}


def parity(model: nn.Module, sess, heads: str = "driving") -> dict[str, float]:
    """Max absolute difference per output between PyTorch and an onnxruntime session of its export
    on the same inputs."""
    inputs = example_inputs(model.cfg)
    with torch.no_grad():
        ref = ExportWrapper(model.eval(), heads)(*inputs)
    names = outputs(model, heads)
    got = sess.run(list(names), feed(sess, inputs))
    return {k: float(np.abs(r.numpy() - g).max()) for k, r, g in zip(names, ref, got)}


def export_onnx(name: str, preset: str, path: str | Path, tolerance: float = 1e-3, heads: str = "driving") -> str:
    torch.manual_seed(0)
    model = build_model(name, preset).eval()
    export(model, path, heads)
    diffs = parity(model, session(path), heads)
    worst = max(diffs.values())
    status = "PASS" if worst <= tolerance else "FAIL"
    lines = [f"exported {name} ({preset}, heads {heads}) to {path}", "max |PyTorch - onnxruntime| per output:"]
    lines += [f"  {k}: {v:.2e}" for k, v in diffs.items()]
    lines.append(f"{status}: worst {worst:.2e} (tolerance {tolerance:.0e})")
    if status == "FAIL":
        raise ValueError("\n".join(lines))
    return "\n".join(lines)


def profile_onnx(names: list[str], preset: str, runs: int = 20, warmup: int = 3, heads: str = "driving",
                 threads: int | None = None) -> dict[str, tuple[float, float]]:
    """(median, IQR) [ms] per model of its export in onnxruntime on the CPU, the models run in turn
    within each iteration (as `profile_models` does), so that their ratio is measured side by side."""
    entries = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            torch.manual_seed(0)
            model = build_model(name, preset).eval()
            sess = session(export(model, Path(tmp) / f"{name}.onnx", heads), threads)
            entries.append((name, sess, feed(sess, example_inputs(model.cfg)), []))
    for i in range(warmup + runs):
        for _, sess, data, times in entries:
            t0 = time.perf_counter()
            sess.run(None, data)
            if i >= warmup:
                times.append((time.perf_counter() - t0) * 1000)
    out = {}
    for name, _, _, times in entries:
        q1, med, q3 = np.percentile(times, [25, 50, 75])
        out[name] = (float(med), float(q3 - q1))
    return out
