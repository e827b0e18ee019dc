"""FAVOR+'s approximation error against exact softmax attention as the number of features m grows.

    python benchmarks/favor_error.py [--tokens 2784] [--head-dim 30] [--scale 0.3] [--draws 5]

At the paper student's stage-2 fusion (2784 tokens: 20x88 image + 32x32 LiDAR; width 120 over 4
heads, so 30 per head) on random queries and keys of std `scale`: the relative error
|FAVOR(q,k,v) - softmax(q,k,v)| / |softmax(q,k,v)| over `draws` feature draws, and error x sqrt(m),
which stays about constant when the error falls like 1/sqrt(m) (the Monte-Carlo rate).
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from agents.models.attention import FavorAttention, MultiHeadAttention  # noqa: E402


def relative_error(tokens: int, head_dim: int, features: int, scale: float, seed: int) -> float:
    g = torch.Generator().manual_seed(seed)
    q, k = (torch.randn(1, 1, tokens, head_dim, generator=g) * scale for _ in range(2))
    v = torch.randn(1, 1, tokens, head_dim, generator=g)
    exact = MultiHeadAttention(head_dim, 1).eval()
    favor = FavorAttention(head_dim, 1, features=features, seed=seed).eval()
    with torch.no_grad():
        e, f = exact.attend(q, k, v), favor.attend(q, k, v)
    return float((f - e).norm() / e.norm())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tokens", type=int, default=2784)
    parser.add_argument("--head-dim", type=int, default=30)
    parser.add_argument("--scale", type=float, default=0.3, help="std of q and k entries (small logits)")
    parser.add_argument("--draws", type=int, default=5)
    args = parser.parse_args()
    torch.set_num_threads(1)
    print(f"tokens {args.tokens}, head dim {args.head_dim}, q/k std {args.scale}, {args.draws} draws, "
          f"torch {torch.__version__}")
    print("| features m | relative error (mean) | min | max | error x sqrt(m) |")
    print("| --- | --- | --- | --- | --- |")
    for m in (16, 32, 64, 128, 256, 512, 1024, 2048):
        errs = [relative_error(args.tokens, args.head_dim, m, args.scale, s) for s in range(args.draws)]
        mean = sum(errs) / len(errs)
        print(f"| {m} | {mean:.4f} | {min(errs):.4f} | {max(errs):.4f} | {mean * math.sqrt(m):.3f} |")


if __name__ == "__main__":
    main()
