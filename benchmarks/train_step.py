"""Training-step throughput of a model preset on this machine, and the arithmetic for a full schedule.

    python benchmarks/train_step.py --preset compact [--batch 32] [--steps 10]
    python benchmarks/train_step.py --preset compact --batch 16 --memory-format-ab   # NCHW against channels_last

One step = forward, a multi-task loss over every head, backward, Adam. For the student the frozen
teacher's forward (as in distillation) is timed too. Prints samples/s and the minutes that
30 epochs of 10k frames would take. `--memory-format-ab` times the same model with NCHW and with
channels_last tensors (oneDNN's preferred layout for convolutions on the CPU), the two steps
alternating in one process so that the machine's noise falls on both alike, and prints their ratio.
"""
from __future__ import annotations

import argparse
import time

import torch

from agents.models.builders import build_model
from agents.training.train import in_layout


def batch(cfg, n: int):
    g = torch.Generator().manual_seed(0)
    return (torch.randn(n, 3, *cfg.image_size, generator=g), torch.rand(n, cfg.bev_channels, cfg.bev_size,
            cfg.bev_size, generator=g), torch.randn(n, 2, generator=g), torch.rand(n, 1, generator=g))


def proxy_loss(out: dict) -> torch.Tensor:
    """Touches every head like the real losses do (regression, CE-like log-softmax, heatmap)."""
    loss = out["waypoints"].abs().mean() + out["depth"].mean() + out["heatmap"].mean()
    loss = loss + torch.log_softmax(out["semantics"], 1).mean() + torch.log_softmax(out["bev_semantics"], 1).mean()
    return loss + sum(out[k].abs().mean() for k in ("box_size", "box_offset", "yaw_class", "yaw_res", "velocity",
                                                     "brake"))


def step_runner(name: str, preset: str, n: int, teacher: torch.nn.Module | None,
                channels_last: bool = False):
    """One training step of a fresh model (seed 0) as a closure, optionally in channels_last layout."""
    torch.manual_seed(0)
    model = build_model(name, preset).train()
    data = batch(model.cfg, n)
    if channels_last:
        model = in_layout(model, "channels_last")
        data = tuple(in_layout(x, "channels_last") for x in data)
    opt = torch.optim.Adam(model.parameters(), lr=1e-4)

    def step() -> None:
        if teacher is not None:
            with torch.no_grad():
                teacher(*data)
        loss = proxy_loss(model(*data))
        opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 5.0)
        opt.step()
    return step


def median_times(steps: dict, rounds: int, warmup: int = 2) -> dict[str, float]:
    """Median seconds per step of each runner, the runners taking turns step by step."""
    times: dict[str, list[float]] = {k: [] for k in steps}
    for i in range(rounds + warmup):
        for key, step in steps.items():
            t0 = time.perf_counter()
            step()
            if i >= warmup:
                times[key].append(time.perf_counter() - t0)
    return {k: sorted(v)[len(v) // 2] for k, v in times.items()}


def step_time(name: str, preset: str, n: int, steps: int, teacher: torch.nn.Module | None) -> float:
    return median_times({name: step_runner(name, preset, n, teacher)}, steps)[name]


def memory_format_ab(preset: str, n: int, steps: int) -> None:
    for name in ("transfuser", "lightfuser"):
        t = median_times({"nchw": step_runner(name, preset, n, None),
                          "channels_last": step_runner(name, preset, n, None, channels_last=True)}, steps)
        print(f"{name:12s} NCHW {t['nchw'] * 1000:8.1f} ms/step  channels_last {t['channels_last'] * 1000:8.1f} "
              f"ms/step  channels_last / NCHW {t['channels_last'] / t['nchw']:.3f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--preset", default="compact")
    parser.add_argument("--batch", type=int, default=32)
    parser.add_argument("--steps", type=int, default=10)
    parser.add_argument("--frames", type=int, default=10_000)
    parser.add_argument("--epochs", type=int, default=30)
    parser.add_argument("--memory-format-ab", action="store_true",
                        help="time NCHW against channels_last, alternating, and print the ratio")
    args = parser.parse_args()
    print(f"preset {args.preset}, batch {args.batch}, {torch.get_num_threads()} threads, torch {torch.__version__}")
    if args.memory_format_ab:
        memory_format_ab(args.preset, args.batch, args.steps)
        return
    teacher = build_model("transfuser", args.preset).eval()
    for name, t in (("transfuser", None), ("lightfuser", teacher), ("lightfuser (no teacher)", None)):
        s = step_time(name.split()[0], args.preset, args.batch, args.steps, t)
        rate = args.batch / s
        minutes = args.frames * args.epochs / rate / 60
        print(f"{name:24s} {s * 1000:8.1f} ms/step  {rate:7.1f} samples/s  "
              f"{args.epochs} epochs x {args.frames} frames: {minutes:6.1f} min")


if __name__ == "__main__":
    main()
