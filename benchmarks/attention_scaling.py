"""FAVOR+ vs exact attention: time and peak activation memory as the token count grows.

    python benchmarks/attention_scaling.py [--dim 120] [--heads 4] [--features 128]

Doubling the tokens should double FAVOR+'s time and memory (linear) and quadruple exact
attention's (quadratic, once the N x N scores dominate). Prints ms and MB per token count and
the growth factor per doubling.
"""
from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("KINETO_LOG_LEVEL", "5")

import numpy as np  # noqa: E402
import torch  # noqa: E402

from agents.live_memory import LiveTensorBytes  # noqa: E402
from agents.models.attention import FavorAttention, MultiHeadAttention  # noqa: E402


def measure(module: torch.nn.Module, tokens: int, dim: int, runs: int) -> tuple[float, float]:
    x = torch.randn(1, tokens, dim)
    with torch.no_grad():
        module(x)
        times = []
        for _ in range(runs):
            t0 = time.perf_counter()
            module(x)
            times.append(time.perf_counter() - t0)
        with LiveTensorBytes() as meter:   # the true peak of live tensor bytes (agents/live_memory.py)
            module(x)
    return float(np.median(times)) * 1000, meter.peak / 2 ** 20


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--dim", type=int, default=120)
    parser.add_argument("--heads", type=int, default=4)
    parser.add_argument("--features", type=int, default=128)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--tokens", default="1392,2784,5568,11136,22272")
    args = parser.parse_args()
    torch.manual_seed(0)
    exact = MultiHeadAttention(args.dim, args.heads).eval()
    favor = FavorAttention(args.dim, args.heads, features=args.features).eval()
    counts = [int(t) for t in args.tokens.split(",")]
    print(f"dim {args.dim}, heads {args.heads}, FAVOR+ features {args.features}, {torch.get_num_threads()} threads")
    print(f"{'tokens':>7s} {'exact ms':>9s} {'exact MB':>9s} {'favor ms':>9s} {'favor MB':>9s}")
    rows = []
    for n in counts:
        e, f = measure(exact, n, args.dim, args.runs), measure(favor, n, args.dim, args.runs)
        rows.append((n, *e, *f))
        print(f"{n:7d} {e[0]:9.2f} {e[1]:9.1f} {f[0]:9.2f} {f[1]:9.1f}")
    print("growth per doubling of tokens (linear = 2, quadratic = 4):")
    for a, b in zip(rows[:-1], rows[1:]):
        print(f"  {a[0]:>6d} -> {b[0]:<6d} exact time x{b[1] / a[1]:.2f} mem x{b[2] / max(a[2], 1e-9):.2f}   "
              f"favor time x{b[3] / a[3]:.2f} mem x{b[4] / max(a[4], 1e-9):.2f}")


if __name__ == "__main__":
    main()
