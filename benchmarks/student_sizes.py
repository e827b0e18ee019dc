"""Student sizes against the teacher in onnxruntime (the agents' runtime), side by side: MACs and
latency of the compact teacher and of LightFuser variants given as config overrides, every model run
once per iteration so that their ratios share the machine's load. The compact preset's student was
sized with it (docs/performance.md, "Compact student re-sized").

    python benchmarks/student_sizes.py [--runs 100] [--variant 'NAME={"fusion": {"layers": [1, 2, 1]}}' ...]

Without --variant it measures the candidates of session 10 (the preset's own student first).
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agents.export import export, feed, session  # noqa: E402
from agents.models.builders import build_model  # noqa: E402
from agents.profiling import count_macs, example_inputs  # noqa: E402

CANDIDATES = {"fusion layers 2-2-2 (before)": {"fusion": {"layers": [2, 2, 2]}},
              "fusion widths 24-48-96": {"fusion": {"layers": [2, 2, 2], "width": [24, 48, 96]}},
              "fusion layers 1-2-1": {"fusion": {"layers": [1, 2, 1]}},
              "fusion layers 2-1-1": {"fusion": {"layers": [2, 1, 1]}}}


def parse_variant(text: str) -> tuple[str, dict]:
    name, _, overrides = text.partition("=")
    try:
        return name, json.loads(overrides)
    except json.JSONDecodeError as err:
        raise SystemExit(f"--variant {text!r}: expected NAME=JSON overrides ({err})") from err


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--runs", type=int, default=100)
    p.add_argument("--preset", default="compact")
    p.add_argument("--variant", action="append", default=[], help="NAME=JSON overrides of the student's config")
    args = p.parse_args()
    torch.set_num_threads(1)
    variants = dict(parse_variant(v) for v in args.variant) if args.variant else CANDIDATES
    models = [("teacher (transfuser)", "transfuser", {}), ("student (the preset's lightfuser)", "lightfuser", {})]
    models += [(name, "lightfuser", overrides) for name, overrides in variants.items()]
    entries = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (label, name, overrides) in enumerate(models):
            torch.manual_seed(0)
            model = build_model(name, args.preset, **overrides).eval()
            inputs = example_inputs(model.cfg)
            sess = session(export(model, Path(tmp) / f"m{k}.onnx", "driving"), 1)
            entries.append((label, count_macs(model, inputs)["total"], sess, feed(sess, inputs), []))
    for i in range(5 + args.runs):
        for _, _, sess, data, times in entries:
            t0 = time.perf_counter()
            sess.run(None, data)
            if i >= 5:
                times.append((time.perf_counter() - t0) * 1000)
    teacher_ms, teacher_macs = float(np.median(entries[0][4])), entries[0][1]
    print(f"preset {args.preset}, onnxruntime, 1 thread, {args.runs} runs, medians")
    print("| model | MACs (M) | MACs ratio | ms (IQR) | latency ratio |\n| --- | --- | --- | --- | --- |")
    for label, macs, _, _, times in entries:
        q1, med, q3 = np.percentile(times, [25, 50, 75])
        print(f"| {label} | {macs / 1e6:.2f} | {macs / teacher_macs:.3f} | {med:.2f} ({q3 - q1:.2f}) | "
              f"{med / teacher_ms:.3f} |")


if __name__ == "__main__":
    main()
