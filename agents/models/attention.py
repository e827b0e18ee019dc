"""Multi-head attention: exact softmax, and FAVOR+ (Performer) with positive orthogonal random features.

FAVOR+ (Choromanski et al.): softmax(q k^T / sqrt(d)) is approximated by phi(q) phi(k)^T with
    x_hat = x * d^(-1/4),  phi(x) = m^(-1/2) exp(W x_hat - |x_hat|^2 / 2 - c)
W (m x d) is built from blocks of orthogonal rows (QR of Gaussian matrices) rescaled to
chi-distributed norms; c is a detached stabiliser (per row for queries, a global max for keys)
that cancels in the normalisation. out = D^-1 phi(Q) (phi(K)^T V): linear in the token count.
"""
from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn


def orthogonal_gaussian(m: int, d: int, generator: torch.Generator | None = None) -> torch.Tensor:
    """m x d random features: orthogonal blocks, rows rescaled to the norms of Gaussian vectors."""
    blocks = []
    for _ in range(math.ceil(m / d)):
        g = torch.randn(d, d, generator=generator)
        q, r = torch.linalg.qr(g)
        q = q * torch.sign(torch.diagonal(r)).unsqueeze(0)  # sign fix: Q is then Haar-distributed
        blocks.append(q.T)
    w = torch.cat(blocks, 0)[:m]
    norms = torch.randn(m, d, generator=generator).norm(dim=1, keepdim=True)
    return w * norms


class MultiHeadAttention(nn.Module):
    """Exact scaled dot-product attention over (B, N, C) tokens."""

    def __init__(self, dim: int, heads: int, dropout: float = 0.0) -> None:
        super().__init__()
        if dim % heads:
            raise ValueError(f"attention width {dim} is not divisible by {heads} heads")
        self.heads, self.dim = heads, dim
        self.qkv = nn.Linear(dim, 3 * dim)
        self.proj = nn.Linear(dim, dim)
        self.dropout = dropout

    def split(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        b, n, _ = x.shape
        qkv = self.qkv(x).view(b, n, 3, self.heads, self.dim // self.heads).permute(2, 0, 3, 1, 4)
        return qkv[0], qkv[1], qkv[2]  # (B, H, N, Dh)

    def attend(self, q, k, v) -> torch.Tensor:
        return F.scaled_dot_product_attention(q, k, v, dropout_p=self.dropout if self.training else 0.0)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, n, c = x.shape
        out = self.attend(*self.split(x))
        return self.proj(out.transpose(1, 2).reshape(b, n, c))


class FavorAttention(MultiHeadAttention):
    """FAVOR+ multi-head attention; features redrawn every `redraw_every` training steps, fixed in eval."""

    def __init__(self, dim: int, heads: int, dropout: float = 0.0, features: int | None = None,
                 redraw_every: int = 1000, seed: int = 0) -> None:
        super().__init__(dim, heads, dropout)
        d = dim // heads
        self.features = features or max(int(d * math.log(d)), 16)
        self.redraw_every = redraw_every
        self.generator = torch.Generator().manual_seed(seed)
        self.register_buffer("projection", orthogonal_gaussian(self.features, d, self.generator))
        self.register_buffer("steps", torch.zeros((), dtype=torch.long))

    def redraw(self) -> None:
        d = self.projection.shape[1]
        self.projection.copy_(orthogonal_gaussian(self.features, d, self.generator).to(self.projection))

    def feature_map(self, x: torch.Tensor, is_query: bool) -> torch.Tensor:
        d = x.shape[-1]
        x = x * d ** -0.25
        logits = x @ self.projection.T                              # (B, H, N, m)
        sq = (x * x).sum(-1, keepdim=True) / 2
        if is_query:
            stab = logits.amax(dim=-1, keepdim=True).detach()
        else:
            stab = logits.amax(dim=(-1, -2), keepdim=True).detach()
        return torch.exp(logits - sq - stab) * self.features ** -0.5 + 1e-6

    def attend(self, q, k, v) -> torch.Tensor:
        if self.training:
            if self.redraw_every and int(self.steps) % self.redraw_every == 0 and int(self.steps) > 0:
                self.redraw()
            self.steps += 1
        qp, kp = self.feature_map(q, True), self.feature_map(k, False)
        kv = kp.transpose(-2, -1) @ v                               # (B, H, m, Dh): linear in N
        norm = qp @ kp.sum(dim=-2, keepdim=True).transpose(-2, -1)  # (B, H, N, 1)
        out = (qp @ kv) / norm
        return F.dropout(out, self.dropout, self.training)


def make_attention(kind: str, dim: int, heads: int, dropout: float, **kw) -> MultiHeadAttention:
    if kind == "exact":
        return MultiHeadAttention(dim, heads, dropout)
    if kind == "favor":
        return FavorAttention(dim, heads, dropout, **kw)
    raise ValueError(f"unknown attention kind {kind!r}; expected exact or favor")
