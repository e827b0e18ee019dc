"""Does loading ever starve training? Samples/s of the training DataLoader (augmentation and target
building included) against samples/s of a training step, side by side in one run.

    python benchmarks/loader_throughput.py --data data/NAME [--preset compact] [--batch 16] [--batches 20]
                                           [--view-shift P]

Prints loader samples/s with 0, 1 and 2 worker processes and the teacher's and the student's training
samples/s (forward with every head, the multi-task loss, backward, Adam), and their ratio. With
`--view-shift P` (a folder collected with views) the loader in the training process is also timed
reading views with probability P, alternating with the frames as driven, and their ratio printed.
"""
from __future__ import annotations

import argparse
import time

import torch
from torch.utils.data import DataLoader

from agents.models.builders import build_model
from agents.training.dataset import DrivingDataset
from agents.training.losses import LossWeights, task_losses, weighted_total


def loader_rate(ds, batch: int, workers: int, batches: int) -> float:
    loader = DataLoader(ds, batch_size=batch, shuffle=True, num_workers=workers, drop_last=True,
                        generator=torch.Generator().manual_seed(0))
    it = iter(loader)
    next(it)                                   # worker start-up and the route cache are not timed
    t0 = time.perf_counter()
    n = 0
    for _ in range(batches):
        try:
            next(it)
        except StopIteration:
            break
        n += batch
    return n / (time.perf_counter() - t0)


def train_rate(name: str, preset: str, ds, batch: int, steps: int) -> float:
    model = build_model(name, preset)
    opt = torch.optim.Adam(model.parameters(), 1e-4)
    loader = DataLoader(ds, batch_size=batch, shuffle=True, drop_last=True, generator=torch.Generator().manual_seed(0))
    batches = [b for _, b in zip(range(steps + 1), loader)]
    def step(b):
        out = model(b["rgb"], b["bev"], b["target_point"], b["speed"], heads="all")
        loss = weighted_total(task_losses(out, b), LossWeights())
        opt.zero_grad()
        loss.backward()
        opt.step()
    step(batches[0])
    t0 = time.perf_counter()
    for b in batches[1:]:
        step(b)
    return (len(batches) - 1) * batch / (time.perf_counter() - t0)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--data", required=True)
    p.add_argument("--preset", default="compact")
    p.add_argument("--batch", type=int, default=16)
    p.add_argument("--batches", type=int, default=20)
    p.add_argument("--steps", type=int, default=5, help="timed training steps per model")
    p.add_argument("--view-shift", type=float, default=None, metavar="P",
                   help="also time the loader reading views with probability P (0 workers, side by side)")
    args = p.parse_args()
    torch.set_num_threads(2)
    ds = DrivingDataset(args.data, "train")
    if args.view_shift is not None:
        views = DrivingDataset(args.data, "train", view_shift=args.view_shift)
        pairs = [(loader_rate(ds, args.batch, 0, args.batches), loader_rate(views, args.batch, 0, args.batches))
                 for _ in range(3)]
        for plain, shifted in pairs:
            print(f"loader, 0 workers: as driven {plain:8.1f} samples/s, views with p {args.view_shift} "
                  f"{shifted:8.1f} samples/s, ratio {shifted / plain:.2f}")
    rates = {w: loader_rate(ds, args.batch, w, args.batches) for w in (0, 1, 2)}
    for w, r in rates.items():
        print(f"loader, {w} workers: {r:8.1f} samples/s")
    for name in ("transfuser", "lightfuser"):
        t = train_rate(name, args.preset, ds, args.batch, args.steps)
        print(f"training {name:10s} ({args.preset}): {t:8.1f} samples/s; loader (0 workers) / training = "
              f"{rates[0] / t:.1f}x")


if __name__ == "__main__":
    main()
