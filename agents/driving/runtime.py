"""How a learned agent runs its network every step: onnxruntime (the default) or PyTorch's eager mode.

At batch 1 and the compact preset's input sizes, eager PyTorch spends most of a forward pass in
Python dispatch (about 500 module calls for a few tens of MMACs); the same graph exported to ONNX
runs 3-5x faster in onnxruntime on one core (docs/performance.md), and a learned agent's evaluation
is bounded by it. The graph is exported when the agent is set up, from the weights it loaded, and
checked against PyTorch on the profiler's example inputs before it drives: both runtimes compute the
same network (to about 1e-7), yet a closed loop amplifies that difference into other routes, so runs
of one runtime are compared with runs of the same runtime (docs/results.md, "Analysis: session 9").
"""
from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import torch
from torch import nn

from agents.export import INPUTS, export, feed, outputs, parity, session

RUNTIMES = ("onnxruntime", "torch")
PLAN_KEYS = ("waypoints", "path", "target_speed")   # what the controller reads
PARITY_TOLERANCE = 1e-4       # max |PyTorch - onnxruntime| over the driving outputs on the example inputs


class TorchNetwork:
    """The network in PyTorch's eager mode, the driving heads only."""

    name = "torch"

    def __init__(self, model: nn.Module) -> None:
        self.model = model.eval()

    @torch.no_grad()
    def plan(self, inputs: dict[str, torch.Tensor]) -> dict[str, np.ndarray]:
        """The plan's outputs of one observation: waypoints (4, 2), and a path plan's path and target-speed logits."""
        out = self.model(*(inputs[k][None] for k in INPUTS), heads="driving")
        return {k: out[k][0].numpy().astype(float) for k in PLAN_KEYS if k in out}


class OnnxNetwork:
    """The network's driving heads exported to ONNX and run in onnxruntime on one thread (one core per
    evaluation worker, as the PyTorch runtime). `source` names the weights in error messages."""

    name = "onnxruntime"

    def __init__(self, model: nn.Module, source: str, threads: int = 1) -> None:
        with tempfile.TemporaryDirectory() as tmp:
            self.session = session(export(model.eval(), Path(tmp) / "network.onnx"), threads)  # in memory from here on
        diffs = parity(model, self.session)
        worst = max(diffs.values())
        if not worst <= PARITY_TOLERANCE:
            raise RuntimeError(f"{source}: onnxruntime differs from PyTorch by {worst:.2e} (> {PARITY_TOLERANCE:.0e}) "
                               f"on the example inputs ({diffs}); drive with --agent-option runtime=torch and report it")
        self.names = [k for k in outputs(model) if k in PLAN_KEYS]

    def plan(self, inputs: dict[str, torch.Tensor]) -> dict[str, np.ndarray]:
        """As TorchNetwork.plan."""
        batch = tuple(inputs[k][None] for k in INPUTS)
        out = self.session.run(self.names, feed(self.session, batch))
        return {k: v[0].astype(float) for k, v in zip(self.names, out)}


def network_runtime(name: str, model: nn.Module, source: str):
    """The runtime called `name` (RUNTIMES) around a loaded model."""
    if name == "torch":
        return TorchNetwork(model)
    if name == "onnxruntime":
        return OnnxNetwork(model, source)
    raise ValueError(f"{source}: runtime {name!r} is not one of {', '.join(RUNTIMES)} "
                     "(--agent-option runtime=onnxruntime|torch)")
