"""Pre-LayerNorm transformer block (GPT style) with a pluggable attention module."""
from __future__ import annotations

from torch import nn

from agents.models.attention import make_attention


def gpt_init(module: nn.Module) -> None:
    """GPT's initialisation, as TransFuser applies it to its fusion transformers: linear weights
    N(0, 0.02) and zero biases; LayerNorm weight 1, bias 0. Use as `fusion.apply(gpt_init)`."""
    if isinstance(module, nn.Linear):
        nn.init.normal_(module.weight, mean=0.0, std=0.02)
        if module.bias is not None:
            nn.init.zeros_(module.bias)
    elif isinstance(module, nn.LayerNorm):
        nn.init.ones_(module.weight)
        nn.init.zeros_(module.bias)


class Block(nn.Module):
    def __init__(self, dim: int, heads: int, expansion: int = 4, dropout: float = 0.1, attention: str = "exact",
                 **attention_kw) -> None:
        super().__init__()
        self.norm1, self.norm2 = nn.LayerNorm(dim), nn.LayerNorm(dim)
        self.attn = make_attention(attention, dim, heads, dropout, **attention_kw)
        self.mlp = nn.Sequential(nn.Linear(dim, expansion * dim), nn.ReLU(inplace=True),
                                 nn.Linear(expansion * dim, dim), nn.Dropout(dropout))
        self.drop = nn.Dropout(dropout)

    def forward(self, x):
        x = x + self.drop(self.attn(self.norm1(x)))
        return x + self.mlp(self.norm2(x))


class Transformer(nn.Module):
    def __init__(self, dim: int, layers: int, heads: int, expansion: int = 4, dropout: float = 0.1,
                 attention: str = "exact", **attention_kw) -> None:
        super().__init__()
        self.blocks = nn.Sequential(*[Block(dim, heads, expansion, dropout, attention, **attention_kw)
                                      for _ in range(layers)])
        self.norm = nn.LayerNorm(dim)

    def forward(self, x):
        return self.norm(self.blocks(x))
