"""Checkpoints: weights in safetensors (never unpickled) with the model's full config and the data
they were trained on in its metadata; optimizer state beside it, loaded with `weights_only=True`."""
from __future__ import annotations

import json
import os
from dataclasses import asdict
from pathlib import Path

import torch
from safetensors import safe_open
from safetensors.torch import save_file
from torch import nn


class CheckpointError(ValueError):
    """A checkpoint that cannot be read or does not fit the model: names the file and what is wrong."""


def save_weights(path: Path, model: nn.Module, meta: dict) -> None:
    """Weights + metadata (JSON strings), written to a temporary name and renamed."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tensors = {k: v.detach().cpu().contiguous() for k, v in model.state_dict().items()}
    tmp = path.with_name(path.name + ".tmp")
    save_file(tensors, str(tmp), metadata={k: json.dumps(v) for k, v in meta.items()})
    os.replace(tmp, path)


def read_meta(path: str | Path) -> dict:
    """A checkpoint's metadata (model name, preset, config, data, epoch, ...)."""
    path = Path(path)
    if not path.exists():
        raise CheckpointError(f"{path}: no such checkpoint")
    try:
        with safe_open(str(path), framework="pt") as f:
            return {k: json.loads(v) for k, v in (f.metadata() or {}).items()}
    except Exception as err:  # noqa: BLE001 - any parse failure is a bad file
        raise CheckpointError(f"{path}: not a safetensors checkpoint ({err})") from err


def load_weights(path: str | Path, model: nn.Module) -> dict:
    """Load weights into `model`, strictly: a missing, unexpected or differently shaped tensor is an
    error that names the file and the tensors. Returns the metadata."""
    path = Path(path)
    meta = read_meta(path)
    with safe_open(str(path), framework="pt") as f:
        stored = {k: f.get_tensor(k) for k in f.keys()}
    own = model.state_dict()
    missing = sorted(set(own) - set(stored))
    unexpected = sorted(set(stored) - set(own))
    shapes = sorted(f"{k} {tuple(stored[k].shape)} vs model {tuple(own[k].shape)}"
                    for k in set(own) & set(stored) if stored[k].shape != own[k].shape)
    if missing or unexpected or shapes:
        parts = [f"missing {missing[:5]}{' ...' if len(missing) > 5 else ''}" if missing else "",
                 f"unexpected {unexpected[:5]}{' ...' if len(unexpected) > 5 else ''}" if unexpected else "",
                 f"shape mismatch {shapes[:5]}" if shapes else ""]
        raise CheckpointError(f"{path} does not fit {type(model).__name__} "
                              f"({meta.get('model', '?')}, preset {meta.get('preset', '?')}): " +
                              "; ".join(p for p in parts if p))
    model.load_state_dict(stored)
    return meta


def save_state(path: Path, state: dict) -> None:
    """Optimizer, scheduler and scaler state (tensors and numbers only), atomically."""
    tmp = path.with_name(path.name + ".tmp")
    torch.save(state, tmp)
    os.replace(tmp, path)


def load_state(path: Path) -> dict:
    return torch.load(path, map_location="cpu", weights_only=True)


def config_dict(cfg) -> dict:
    """A (nested, frozen) dataclass as plain JSON-able data."""
    return json.loads(json.dumps(asdict(cfg), default=list))
