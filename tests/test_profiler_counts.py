"""The profiler's counts on hand-computed cases: attention MACs on the CPU, true peak memory."""
import torch
from torch import nn

from agents.live_memory import LiveTensorBytes
from agents.models.attention import MultiHeadAttention
from agents.profiling import EXTRA_FLOP_FORMULAS
from torch.utils.flop_counter import FlopCounterMode

MB = 2 ** 20


def test_exact_attention_macs_are_counted_on_the_cpu():
    b, n, c, h = 1, 100, 64, 4
    attn = MultiHeadAttention(c, h).eval()
    counter = FlopCounterMode(display=False, custom_mapping=EXTRA_FLOP_FORMULAS)
    with torch.no_grad(), counter:
        attn(torch.randn(b, n, c))
    linear = b * n * c * 3 * c + b * n * c * c          # qkv and output projections
    scores_and_mix = 2 * b * n * n * c                  # q k^T and attn v, over all heads
    assert counter.get_total_flops() / 2 == linear + scores_and_mix
    plain = FlopCounterMode(display=False)
    with torch.no_grad(), plain:
        attn(torch.randn(b, n, c))
    assert plain.get_total_flops() / 2 == linear         # what was missing before


def test_peak_memory_of_a_chain_is_two_activations_not_their_sum():
    chain = nn.Sequential(*[nn.Linear(1024, 1024) for _ in range(8)])   # 4 MB activations
    x = torch.randn(1024, 1024)                                           # made before: not counted
    with torch.no_grad(), LiveTensorBytes() as meter:
        chain(x)
    assert meter.peak == 8 * MB and meter.live == 0


class Residual(nn.Module):
    def __init__(self) -> None:
        super().__init__()
        self.a, self.b = nn.Linear(1024, 1024), nn.Linear(1024, 1024)

    def forward(self, x):
        return x + self.b(torch.relu(self.a(x)))


def test_peak_memory_counts_a_residual_input_kept_alive():
    net = nn.Sequential(nn.Linear(1024, 1024), Residual())   # the block's input lives through it
    x = torch.randn(1024, 1024)
    with torch.no_grad(), LiveTensorBytes() as meter:
        net(x)
    assert meter.peak == 12 * MB
    with torch.no_grad(), LiveTensorBytes() as meter:       # views and in-place ops allocate nothing
        x = torch.randn(1024, 1024)
        x.t().relu_().t().view(-1)
    assert meter.peak == 4 * MB
