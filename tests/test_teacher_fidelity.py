"""The teacher as TransFuser builds it: decoders, BEV path, input normalisation, init, defaults;
builders with overrides and a weights file."""
import pytest
import torch
from torch import nn
from torchvision.models import regnet

from agents.models.builders import build_model, register
from agents.models.decoders import BevTopDown, DenseImageDecoder
from agents.profiling import example_inputs


@pytest.fixture(scope="module")
def tiny_teacher():
    torch.manual_seed(0)
    return build_model("transfuser", "tiny").eval()


def test_two_dense_image_decoders_at_full_resolution(tiny_teacher):
    m = tiny_teacher
    assert isinstance(m.semantics_decoder, DenseImageDecoder) and isinstance(m.depth_decoder, DenseImageDecoder)
    assert m.semantics_decoder is not m.depth_decoder
    convs = [c for c in m.semantics_decoder.modules() if isinstance(c, nn.Conv2d)]
    assert len(convs) == 6 and all(c.kernel_size == (3, 3) for c in convs)
    assert convs[0].in_channels == m.cfg.feature_dim                 # from the stage-4 grid
    paper = DenseImageDecoder(512, 7, 64)
    assert [c.out_channels for c in paper.modules() if isinstance(c, nn.Conv2d)] == [128, 64, 32, 32, 32, 7]
    with torch.no_grad():
        out = m(*example_inputs(m.cfg), heads="all")
    h, w = m.cfg.image_size
    assert out["semantics"].shape == (1, 7, h, w) and out["depth"].shape == (1, 1, h, w)


def test_bev_path_is_top_down_without_laterals():
    path = BevTopDown(512, 64)
    assert [c.kernel_size for c in path.modules() if isinstance(c, nn.Conv2d)] == [(1, 1)] * 4
    assert path(torch.randn(1, 512, 8, 8)).shape == (1, 64, 64, 64)  # 8x8 -> 64x64, as TransFuser


def test_rgb_is_normalised_inside_the_network(tiny_teacher):
    seen = {}
    handle = tiny_teacher.image_backbone.stem.register_forward_pre_hook(lambda mod, args: seen.update(x=args[0]))
    rgb, bev, tp, speed = example_inputs(tiny_teacher.cfg)
    mean = torch.tensor([0.485, 0.456, 0.406]).view(1, 3, 1, 1) * 255
    with torch.no_grad():
        tiny_teacher(mean.expand_as(rgb).clone(), bev, tp, speed)
    handle.remove()
    assert seen["x"].abs().max() < 1e-5                               # the ImageNet mean maps to 0


def test_fusion_transformers_have_gpt_init_and_no_velocity_embedding_by_default():
    torch.manual_seed(0)
    model = build_model("transfuser", "compact")
    fusion = model.fusion["3"]
    linears = [m for m in fusion.modules() if isinstance(m, nn.Linear)]
    weights = torch.cat([m.weight.detach().flatten() for m in linears])
    assert abs(float(weights.std()) - 0.02) < 0.002 and all(float(m.bias.detach().abs().max()) == 0 for m in linears)
    assert fusion.velocity is None
    with_speed = build_model("transfuser", "tiny", fusion={"velocity_embedding": True})
    assert isinstance(with_speed.fusion["0"].velocity, nn.Linear)


def test_overrides_are_validated_and_the_third_lidar_channel_is_a_config_away():
    model = build_model("lightfuser", "tiny", bev_channels=3).eval()
    rgb, bev, tp, speed = example_inputs(model.cfg)
    assert bev.shape[1] == 3
    with torch.no_grad():
        assert model(rgb, bev, tp, speed)["waypoints"].shape == (1, 4, 2)
    with pytest.raises(ValueError, match=r"unknown key\(s\) \['bev_chanels'\]"):
        build_model("lightfuser", "tiny", bev_chanels=3)
    with pytest.raises(ValueError, match=r"fusion: unknown key\(s\) \['favor_feature'\]"):
        build_model("lightfuser", "tiny", fusion={"favor_feature": 8})
    with pytest.raises(ValueError, match="bev_channels 4"):
        build_model("lightfuser", "tiny", bev_channels=4)


def test_a_second_builder_for_a_name_is_refused():
    with pytest.raises(ValueError, match="'transfuser' is already registered"):
        register("transfuser")(lambda cfg: None)


def test_backbone_weights_from_a_file_and_a_clear_error_when_they_do_not_fit(tmp_path):
    torch.manual_seed(1)
    reference = regnet.regnet_y_1_6gf(weights=None)   # what a torchvision ImageNet file holds
    good = tmp_path / "regnet_y_1_6gf.pth"
    torch.save(reference.state_dict(), good)
    model = build_model("lightfuser", "paper", backbone_weights=str(good))
    assert torch.equal(model.image_backbone.stem[0].weight, reference.stem[0].weight)
    assert torch.equal(model.image_backbone.stages[3][0].proj[0].weight, reference.trunk_output.block4[0].proj[0].weight)
    wrong = tmp_path / "regnet_y_3_2gf.pth"
    torch.save(regnet.regnet_y_3_2gf(weights=None).state_dict(), wrong)
    with pytest.raises(ValueError, match=f"backbone weights {wrong} do not fit this backbone: .*of another shape"):
        build_model("lightfuser", "paper", backbone_weights=str(wrong))
