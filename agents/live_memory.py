"""Peak of live tensor bytes during a computation, on any device: an exact count at the tensor level.

Summing the profiler's per-operator memory counts nested operators several times (a chain of 8
Linear layers with 4 MB activations read as 40 MB), so the peak is measured here instead: every
tensor an operator creates is seen through a dispatch mode, its storage is counted once (views
and in-place results share it) and uncounted when the last tensor on it is garbage, and the
maximum of the running total is the peak. Storages that exist before (inputs, parameters) are
not counted; scratch memory inside a kernel is not visible.
"""
from __future__ import annotations

import weakref

import torch
from torch.utils._python_dispatch import TorchDispatchMode
from torch.utils._pytree import tree_flatten


def _storage_key(t: torch.Tensor) -> int:
    return t.untyped_storage().data_ptr()


class LiveTensorBytes(TorchDispatchMode):
    """`with LiveTensorBytes() as meter: f(...)`; then `meter.peak` [bytes], `meter.live` [bytes]."""

    def __init__(self) -> None:
        super().__init__()
        self.live = 0
        self.peak = 0
        self._storages: dict[int, list[int]] = {}  # storage key -> [tensors alive on it, bytes]

    def _release(self, key: int) -> None:
        entry = self._storages.get(key)
        if entry is None:
            return
        entry[0] -= 1
        if entry[0] == 0:
            self.live -= entry[1]
            del self._storages[key]

    def _track(self, t: torch.Tensor, key: int) -> None:
        if key not in self._storages:
            nbytes = t.untyped_storage().nbytes()
            self._storages[key] = [0, nbytes]
            self.live += nbytes
            self.peak = max(self.peak, self.live)
        self._storages[key][0] += 1
        weakref.finalize(t, self._release, key)

    def __torch_dispatch__(self, func, types, args=(), kwargs=None):
        out = func(*args, **(kwargs or {}))
        existing = {_storage_key(t) for t in tree_flatten((args, kwargs))[0] if isinstance(t, torch.Tensor)}
        for t in tree_flatten(out)[0]:
            if isinstance(t, torch.Tensor):
                key = _storage_key(t)
                if key != 0 and (key in self._storages or key not in existing):  # new, or a view of a new one
                    self._track(t, key)
        return out
