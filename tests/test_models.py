"""Blocks and networks: shapes, FAVOR+ against exact attention, gradients, determinism, sizes."""
import math

import pytest
import torch
from torch import nn

from agents.models.attention import FavorAttention, MultiHeadAttention, orthogonal_gaussian, redraw_favor_features
from agents.models.builders import build_model
from agents.models.config import load_preset

MODELS = ("transfuser", "lightfuser", "latefusion")


def inputs(cfg, batch=2, seed=0):
    g = torch.Generator().manual_seed(seed)
    return (torch.randn(batch, 3, *cfg.image_size, generator=g),
            torch.rand(batch, cfg.bev_channels, cfg.bev_size, cfg.bev_size, generator=g),
            torch.randn(batch, 2, generator=g), torch.rand(batch, 1, generator=g))


@pytest.mark.parametrize("name", MODELS)
def test_output_shapes_tiny(name):
    model = build_model(name, "tiny").eval()
    cfg = model.cfg
    out = model(*inputs(cfg))
    assert out["waypoints"].shape == (2, cfg.waypoints, 2)
    assert out["semantics"].shape == (2, 7, *cfg.image_size) and out["depth"].shape == (2, 1, *cfg.image_size)
    bev = cfg.bev_size // 4
    assert out["bev_semantics"].shape == (2, 3, bev, bev) and out["heatmap"].shape == (2, 2, bev, bev)
    assert out["yaw_class"].shape == (2, 12, bev, bev)
    assert out["features"]["fused"].shape == (2, cfg.feature_dim)
    assert {"image_s2", "lidar_s2", "image_s4", "lidar_s4", "bev_map"} <= set(out["features"])


@pytest.mark.parametrize("name", MODELS)
def test_gradients_reach_every_parameter(name):
    torch.manual_seed(0)
    model = build_model(name, "tiny").train()
    out = model(*inputs(model.cfg))
    loss = sum(v.float().mean() for k, v in out.items() if k != "features")
    loss = loss + out["features"]["fused"].mean()
    loss.backward()
    params = [(n, p) for n, p in model.named_parameters() if p.requires_grad]
    missing = [n for n, p in params if p.grad is None]
    assert not missing, missing[:5]
    # a zero gradient is allowed only behind a dead ReLU in a tiny squeeze-excitation bottleneck
    zero = [n for n, p in params if not p.grad.abs().sum() and ".se." not in n]
    assert not zero, zero[:5]


@pytest.mark.parametrize("name", MODELS)
def test_eval_outputs_are_deterministic(name):
    torch.manual_seed(0)
    a = build_model(name, "tiny").eval()
    torch.manual_seed(0)
    b = build_model(name, "tiny").eval()
    x = inputs(a.cfg)
    with torch.no_grad():
        oa, ob, oa2 = a(*x), b(*x), a(*x)
    for k in ("waypoints", "semantics", "heatmap"):
        assert torch.equal(oa[k], ob[k]) and torch.equal(oa[k], oa2[k])


def test_paper_teacher_parameter_count():
    model = build_model("transfuser", "paper")
    n = sum(p.numel() for p in model.parameters())
    assert abs(n - 168e6) / 168e6 < 0.03, n


def test_paper_student_fuses_2784_tokens_with_favor_at_stage_2():
    model = build_model("lightfuser", "paper")
    fusion = model.fusion["1"]
    assert fusion.tokens == 20 * 88 + 32 * 32 == 2784
    assert isinstance(fusion.attn.blocks[0].attn, FavorAttention)
    assert type(model.fusion["2"].attn.blocks[0].attn) is MultiHeadAttention
    assert load_preset("paper", "lightfuser").image_backbone.arch == "regnet_y_1_6gf"


def _attention_pair(features, seed=0, dim=32, heads=1):
    torch.manual_seed(seed)
    exact = MultiHeadAttention(dim, heads)
    favor = FavorAttention(dim, heads, features=features, seed=seed)
    favor.load_state_dict(exact.state_dict(), strict=False)
    return exact.eval(), favor.eval()


def test_favor_error_shrinks_with_more_features():
    x = torch.randn(2, 64, 32) * 0.5
    errors = []
    for m in (8, 64, 512):
        errs = []
        for seed in range(4):
            exact, favor = _attention_pair(m, seed)
            with torch.no_grad():
                errs.append((favor(x) - exact(x)).abs().mean() / exact(x).abs().mean())
        errors.append(float(torch.stack(errs).mean()))
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.15


def test_favor_kernel_is_unbiased_over_draws():
    """E[phi(q) . phi(k)] = exp(q . k / sqrt(d)) for positive random features (no stabiliser)."""
    d, m, draws = 16, 64, 400
    g = torch.Generator().manual_seed(1)
    q, k = torch.randn(d, generator=g) * 0.3, torch.randn(d, generator=g) * 0.3
    qh, kh = q * d ** -0.25, k * d ** -0.25
    est = []
    for _ in range(draws):
        w = orthogonal_gaussian(m, d, g)
        pq = torch.exp(w @ qh - qh.dot(qh) / 2) / math.sqrt(m)
        pk = torch.exp(w @ kh - kh.dot(kh) / 2) / math.sqrt(m)
        est.append(pq.dot(pk))
    true = torch.exp(q.dot(k) / math.sqrt(d))
    assert abs(float(torch.stack(est).mean() / true) - 1.0) < 0.02


def test_favor_features_change_only_when_redrawn():
    attn = FavorAttention(16, 2, features=8)
    x = torch.randn(1, 10, 16, requires_grad=True)
    before = attn.projection.clone()
    attn.train()
    for _ in range(5):
        out = attn(x)
    assert torch.equal(before, attn.projection)       # no forward pass redraws, in train mode neither
    assert redraw_favor_features(nn.Sequential(attn)) == 1
    assert not torch.equal(before, attn.projection)
    out.sum().backward()                               # a graph built before the redraw stays valid
    assert x.grad is not None


def test_every_favor_layer_has_its_own_features_and_the_same_seed_repeats_them():
    two = {"fusion": {"layers": [2, 1, 1]}}                    # two FAVOR+ layers at the first fused stage
    a, b = build_model("lightfuser", "compact", **two), build_model("lightfuser", "compact", **two)
    layers = [m for m in a.modules() if isinstance(m, FavorAttention)]
    assert len(layers) >= 2
    assert not torch.equal(layers[0].projection, layers[1].projection)
    for la, lb in zip(layers, (m for m in b.modules() if isinstance(m, FavorAttention))):
        assert torch.equal(la.projection, lb.projection)


@pytest.mark.parametrize("scale, max_error", [(1, 0.02), (2, 0.15)])
def test_favor_follows_exact_softmax_at_moderate_logits(scale, max_error):
    errors = []
    for seed in range(3):
        exact, favor = _attention_pair(4096, seed, dim=16)
        g = torch.Generator().manual_seed(seed)
        q, k, v = (torch.randn(1, 1, 64, 16, generator=g) * s for s in (0.3 * scale, 0.3 * scale, 1.0))
        e, f = exact.attend(q, k, v), favor.attend(q, k, v)
        errors.append(float((f - e).norm() / e.norm()))
    assert sum(errors) / 3 < max_error


def test_favor_does_not_collapse_to_the_mean_at_large_logits():
    """At 5x the logits the features used to fall to the floor and every output became mean(v)."""
    exact, favor = _attention_pair(4096, 0, dim=16)
    g = torch.Generator().manual_seed(0)
    q, k, v = (torch.randn(1, 1, 64, 16, generator=g) * s for s in (1.5, 1.5, 1.0))
    mean = v.mean(2, keepdim=True)
    e, f = exact.attend(q, k, v) - mean, favor.attend(q, k, v) - mean
    assert f.norm() > 0.3 * e.norm()
    assert float((f.flatten() @ e.flatten()) / (f.norm() * e.norm())) > 0.2   # it still points the right way


def test_unknown_preset_and_keys_are_named(tmp_path):
    with pytest.raises(ValueError, match="unknown preset"):
        load_preset("huge", "transfuser")
    bad = tmp_path / "bad.yaml"
    bad.write_text("inputs: {image_size: [32, 128]}\nmodels:\n  transfuser: {fusin: null}\n")
    with pytest.raises(ValueError, match="fusin"):
        load_preset(str(bad), "transfuser")


def test_favor_error_falls_like_one_over_sqrt_features():
    from tests.benchmark_scripts import load_benchmark
    relative_error = load_benchmark("favor_error").relative_error
    err = {m: sum(relative_error(512, 16, m, 0.3, s) for s in range(4)) / 4 for m in (16, 256)}
    rate = (err[16] * 16 ** 0.5) / (err[256] * 256 ** 0.5)     # 1 for an exact 1/sqrt(m) law
    assert 0.7 < rate < 1.4 and err[256] < err[16] / 3


def test_exact_and_favor_attention_each_drop_once_inside_attention():
    """Exact: on the attention weights (TransFuser's attn_drop); FAVOR+: on its output (it forms no
    weights); the block's residual dropout after the projection is the same for both."""
    from torch.utils._python_dispatch import TorchDispatchMode

    class Masks(TorchDispatchMode):  # dropout draws a keep-mask with bernoulli_(keep probability)
        def __init__(self):
            super().__init__()
            self.masks = []

        def __torch_dispatch__(self, func, types, args=(), kwargs=None):
            if func.overloadpacket.__name__ in ("bernoulli_", "bernoulli", "native_dropout"):
                self.masks.append((tuple(args[0].shape), float(args[1])))
            return func(*args, **(kwargs or {}))

    x = torch.randn(1, 12, 16)
    for attn, mask_shape in ((MultiHeadAttention(16, 2, dropout=0.25), (1, 2, 12, 12)),
                             (FavorAttention(16, 2, dropout=0.25, features=8), (1, 2, 12, 8))):
        with Masks() as seen:
            attn.train()(x)
        assert seen.masks == [(mask_shape, 0.75)], type(attn).__name__
        with Masks() as seen:
            attn.eval()(x)
        assert seen.masks == []


def test_anchor_pooling_is_adaptive_average_pooling_at_sizes_that_do_not_divide():
    """TransFuser's anchor pooling is written as two matrix products so that it exports to ONNX; its
    bins are adaptive_avg_pool2d's, also when the map is smaller than the anchors (upsampling)."""
    import torch.nn.functional as F
    from agents.models.fusion import anchor_pool
    g = torch.Generator().manual_seed(0)
    for shape, size in (((2, 8, 3, 12), (2, 6)), ((1, 4, 64, 64), (8, 8)), ((1, 3, 7, 13), (5, 22))):
        x = torch.randn(*shape, generator=g)
        assert torch.allclose(anchor_pool(x, size), F.adaptive_avg_pool2d(x, size), atol=1e-6)
