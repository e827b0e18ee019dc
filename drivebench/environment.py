"""The machine and libraries a run was made on, recorded beside its code commit. A learned agent's
routes follow float rounding, which another CPU's kernels or another onnxruntime change (session 40:
the same code, weights and seed ended the shipped LightFuser's `mini` route 1 blocked at RC 14.6 on
one AMD EPYC where the committed baseline finished it), so a result that differs from a committed one
can say whether its host did. Recorded only: two runs on different hosts are still the same run (a
parked run resumes on the next machine)."""
from __future__ import annotations

import os
import platform
from functools import lru_cache
from importlib import metadata
from pathlib import Path

# the distributions whose numerics a run's outcome depends on
LIBRARIES = ("numpy", "torch", "onnxruntime", "highway-env", "gymnasium", "opencv-python-headless")
# the CPU features that pick other float kernels (vector width, bf16 and int8 paths)
CPU_FLAGS = ("avx2", "fma", "avx512f", "avx512_vnni", "avx512_bf16", "amx_tile", "amx_bf16", "neon", "asimd")
CPUINFO = Path("/proc/cpuinfo")


def cpu_info(text: str) -> tuple[str, list[str]]:
    """(model name with its family, model and stepping, the CPU_FLAGS it has) from a /proc/cpuinfo
    text: its first processor's entry (a virtual machine's model name may say only "AMD EPYC")."""
    fields = {}
    for line in text.splitlines():
        if not line.strip():
            if fields:
                break
            continue
        key, _, value = line.partition(":")
        fields[key.strip()] = value.strip()
    flags = set((fields.get("flags") or fields.get("Features") or "").split())
    ident = ", ".join(f"{key} {fields[key]}" for key in ("cpu family", "model", "stepping") if key in fields)
    name = fields.get("model name", "") + (f" ({ident})" if ident else "")
    return name, [flag for flag in CPU_FLAGS if flag in flags]


def library_version(name: str) -> str | None:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return None


@lru_cache(maxsize=1)
def environment() -> dict:
    """Python, CPU (model, the float-relevant flags, cores) and LIBRARIES' versions (None: not installed)."""
    model, flags = cpu_info(CPUINFO.read_text()) if CPUINFO.exists() else ("", [])
    return {"python": platform.python_version(), "platform": platform.platform(terse=True),
            "cpu": model or platform.processor(), "cpu_flags": flags, "cpu_count": os.cpu_count(),
            "libraries": {name: library_version(name) for name in LIBRARIES}}


def environment_differences(old: dict | None, new: dict | None) -> list[str]:
    """'what: old -> new' for each recorded field two environments differ in (none if either is missing)."""
    if not old or not new:
        return []
    flat = [(k, old.get(k), new.get(k)) for k in ("python", "cpu", "cpu_flags", "cpu_count")]
    libraries = (old.get("libraries") or {}), (new.get("libraries") or {})
    flat += [(name, libraries[0].get(name), libraries[1].get(name)) for name in sorted({*libraries[0], *libraries[1]})]
    return [f"{what}: {a} -> {b}" for what, a, b in flat if a != b]
