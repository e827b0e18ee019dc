"""Where a real training and distillation step's time goes, on collected frames with the real losses.

    python benchmarks/distill_step.py [--data data/train_lamps_s0] [--teacher CKPT] [--steps 12] [--batch 16]
                                      [--precision fp32,bf16] [--memory-format nchw,channels_last]

`benchmarks/train_step.py` times forward + a proxy loss + backward + Adam on random tensors; the runs
here took 1.7x (teacher) to 3x (student) longer per sample than it says (docs/training.md). This
script runs the trainers themselves (`agents/training/train.py`, `distill.py`) on frames from a
collected folder (without `--data`: three `mini` routes collected into a temporary folder first) and
times each part of a step: drawing the batch from the DataLoader, the teacher's frozen forward, the
student's forward with its supervised losses, the whole distillation objective, and the backward
pass with the optimizer step. The distiller is put at epoch 25 of 30, where every KD term is on.
Prints the median of each part and what an epoch of `--samples` frames costs at that rate. With
several `--precision` values (the trainers' `precision` setting: fp32, or bf16 autocast on the CPU)
each trainer runs under each in turn in the same process, and the step ratio to the first is printed,
so that the comparison shares one machine's state; `--memory-format` likewise (the trainers'
`memory_format`: NCHW, or channels_last tensors and weights), every precision with every layout.
"""
from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import torch

from agents.training.collect import CollectConfig, collect
from agents.training.distill import DistillConfig, Distiller
from agents.training.train import Trainer, TrainConfig, to_device

SHIPPED_TEACHER = Path(__file__).resolve().parents[1] / "agents" / "weights" / "transfuser_compact.safetensors"


def median_ms(fn, runs: int) -> float:
    times = []
    for _ in range(runs + 2):                    # two warm-up runs
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times[2:]) * 1000


def step_parts(trainer: Trainer, steps: int) -> dict[str, float]:
    """Median ms of each part of one training step of `trainer` on its own batches."""
    batches = []

    def draw() -> None:                          # batches from the trainer's own loader, round and round
        nonlocal loader
        try:
            batches.append(next(loader))
        except StopIteration:
            loader = iter(trainer._loader(trainer.train_set, shuffle=True))
            batches.append(next(loader))
    loader = iter(())
    parts = {"load a batch": median_ms(draw, steps)}
    batch = to_device(batches[-1], trainer.device, trainer.cfg.memory_format)
    trainer.model.train()
    with torch.no_grad():
        if isinstance(trainer, Distiller):
            parts["teacher forward (frozen)"] = median_ms(lambda: trainer._run(trainer.teacher, batch), steps)
        parts["student forward + supervised losses"] = median_ms(lambda: Trainer.objective(trainer, batch), steps)
        if isinstance(trainer, Distiller):
            parts["distillation objective (all of the above but loading)"] = median_ms(
                lambda: trainer.objective(batch), steps)

    parts["objective + backward + clip + Adam"] = median_ms(lambda: trainer.optimizer_step(batch), steps)
    return parts


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--data", default=None, help="a collected folder (default: collect three mini routes first)")
    p.add_argument("--teacher", default=str(SHIPPED_TEACHER))
    p.add_argument("--steps", type=int, default=12)
    p.add_argument("--batch", type=int, default=16)
    p.add_argument("--samples", type=int, default=6500, help="training frames per epoch, for the epoch estimate")
    p.add_argument("--precision", default="fp32", help="comma-separated trainer precisions to compare (fp32, bf16)")
    p.add_argument("--memory-format", default="nchw",
                   help="comma-separated trainer layouts to compare (nchw, channels_last)")
    args = p.parse_args()
    variants = [(precision, layout) for precision in args.precision.split(",")
                for layout in args.memory_format.split(",")]
    with tempfile.TemporaryDirectory() as tmp:
        data = args.data
        if data is None:
            data = str(Path(tmp) / "data")
            t0 = time.perf_counter()
            collect(CollectConfig(suite="mini", routes="0-2", out=data, max_steps=600), progress=False)
            print(f"collected three mini routes in {time.perf_counter() - t0:.0f} s")
        print(f"batch {args.batch}, {torch.get_num_threads()} threads, torch {torch.__version__}, data {data}")
        for name, build in (("TransFuser, supervised (drivebench train)", teacher_trainer),
                            ("LightFuser, curriculum distillation (drivebench distill)", student_trainer)):
            first = None
            for precision, layout in variants:
                common = dict(data=data, batch_size=args.batch, epochs=30, precision=precision, memory_format=layout)
                parts = step_parts(build(common, Path(tmp), args.teacher), args.steps)
                per_step = parts["load a batch"] + parts["objective + backward + clip + Adam"]
                first = first or per_step
                print(f"\n{name}, {precision}, {layout}")
                for part, ms in parts.items():
                    print(f"  {part:58s} {ms:8.1f} ms")
                print(f"  {'a step (load + objective + backward + Adam)':58s} {per_step:8.1f} ms = "
                      f"{args.batch / per_step * 1000:.1f} samples/s; an epoch of {args.samples}: "
                      f"{args.samples / args.batch * per_step / 1000:.0f} s; {per_step / first:.2f}x the "
                      f"{' '.join(variants[0])} step")


def teacher_trainer(common: dict, tmp: Path, teacher: str) -> Trainer:
    return Trainer(TrainConfig(model="transfuser", out=str(tmp / "t"), **common))


def student_trainer(common: dict, tmp: Path, teacher: str) -> Distiller:
    """A curriculum distiller at epoch 25 of 30, where every KD term is on."""
    student = Distiller(DistillConfig(out=str(tmp / "s"), teacher=teacher, regime="curriculum", **common))
    student.epoch = 25
    return student


if __name__ == "__main__":
    main()
