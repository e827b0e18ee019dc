"""Multi-head attention: exact softmax, and FAVOR+ (Performer) with positive orthogonal random features.

FAVOR+ (Choromanski et al.): softmax(q k^T / sqrt(d)) is approximated by phi(q) phi(k)^T with
    x_hat = x * d^(-1/4),  phi(x) = m^(-1/2) exp(W x_hat - |x_hat|^2 / 2 - c)
W (m x d) is built from blocks of orthogonal rows (QR of Gaussian matrices) rescaled to
chi-distributed norms; c is a detached stabiliser, the max of the whole exponent
W x_hat - |x_hat|^2 / 2 (per row for queries, over rows and features for keys), which cancels in
the normalisation; taking the max of the logits alone lets large |x_hat|^2 push every feature to
the floor. out = D^-1 phi(Q) (phi(K)^T V): linear in the token count.

Features are fixed until `redraw()`: the trainer redraws them every N optimizer steps
(`redraw_favor_features`), never a forward pass. Each layer draws from its own stream, seeded
from the model's seed and the layer's name (`seed_favor_features`).

Dropout: exact attention drops attention weights (TransFuser's attn_drop); FAVOR+ never forms
the weights, so it drops its attention output instead: one attention-level dropout on both paths,
plus the block's residual dropout after the projection (transformer.Block), also on both.
"""
from __future__ import annotations

import math
import zlib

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
    """FAVOR+ multi-head attention with m positive orthogonal random features per head."""

    def __init__(self, dim: int, heads: int, dropout: float = 0.0, features: int | None = None,
                 seed: int = 0) -> None:
        super().__init__(dim, heads, dropout)
        d = dim // heads
        self.features = features or max(int(d * math.log(d)), 16)
        self.generator = torch.Generator().manual_seed(seed)
        self.register_buffer("projection", orthogonal_gaussian(self.features, d, self.generator))

    def seed_features(self, seed: int) -> None:
        """Restart this layer's stream from `seed` and draw its features from it."""
        self.generator.manual_seed(seed)
        self.redraw()

    def redraw(self) -> None:
        """New features, as a new tensor: a graph built with the old ones stays valid."""
        d = self.projection.shape[1]
        self.projection = orthogonal_gaussian(self.features, d, self.generator).to(self.projection)

    def feature_map(self, x: torch.Tensor, is_query: bool) -> torch.Tensor:
        x = x * x.shape[-1] ** -0.25
        exponent = x @ self.projection.T - (x * x).sum(-1, keepdim=True) / 2     # (B, H, N, m)
        dims = (-1,) if is_query else (-1, -2)
        stab = exponent.detach().amax(dim=dims, keepdim=True)
        return torch.exp(exponent - stab) * self.features ** -0.5

    def attend(self, q, k, v) -> torch.Tensor:
        qp, kp = self.feature_map(q, True), self.feature_map(k, False)
        kv = kp.transpose(-2, -1) @ v                               # (B, H, m, Dh): linear in N
        norm = qp @ kp.sum(dim=-2, keepdim=True).transpose(-2, -1)  # (B, H, N, 1)
        out = (qp @ kv) / norm.clamp_min(torch.finfo(norm.dtype).tiny)
        return F.dropout(out, self.dropout, self.training)


def layer_seed(model_seed: int, layer_name: str) -> int:
    """A stable seed per (model seed, layer name): the same in every process and run."""
    return zlib.crc32(f"{model_seed}:{layer_name}".encode()) & 0x7FFFFFFF


def seed_favor_features(model: nn.Module, model_seed: int) -> None:
    """Give every FAVOR+ layer its own feature stream, derived from the model seed and its name."""
    for name, module in model.named_modules():
        if isinstance(module, FavorAttention):
            module.seed_features(layer_seed(model_seed, name))


def redraw_favor_features(model: nn.Module) -> int:
    """Redraw every FAVOR+ layer's features (call between optimizer steps); returns the layer count."""
    layers = [m for m in model.modules() if isinstance(m, FavorAttention)]
    for m in layers:
        m.redraw()
    return len(layers)


def make_attention(kind: str, dim: int, heads: int, dropout: float, **kw) -> MultiHeadAttention:
    if kind == "exact":
        return MultiHeadAttention(dim, heads, dropout)
    if kind == "favor":
        return FavorAttention(dim, heads, dropout, **kw)
    raise ValueError(f"unknown attention kind {kind!r}; expected exact or favor")
