"""The profiler's table and the ONNX export's parity (tiny preset: seconds)."""
import os


os.environ.setdefault("KINETO_LOG_LEVEL", "5")

from agents.export import export_onnx, profile_onnx  # noqa: E402
from agents.models.builders import build_model  # noqa: E402
from agents.profiling import COMPONENTS, format_table, profile_models  # noqa: E402


def test_profile_compare_table_has_every_component_and_the_reduction_column():
    profiles = profile_models([(n, build_model(n, "tiny")) for n in ("transfuser", "lightfuser")], "tiny", runs=3)
    for p in profiles:
        assert set(p.latency_ms) == set(COMPONENTS) | {"total"}
        assert p.params["total"] == sum(x.numel() for x in build_model(p.model, "tiny").parameters())
        assert p.macs["total"] > 0 and p.macs["image_backbone"] > 0 and p.macs["fusion"] > 0
    table = format_table(profiles)
    assert "reduction (student/teacher)" in table and "MACs fusion [G]" in table


def test_component_times_partition_each_forward_pass():
    """The hooks time disjoint components inside one pass, so in every pass their sum is at most the
    pass's wall time (checked per pass: medians of separate quantities need not add up on a busy machine)."""
    import time
    import torch
    from agents.profiling import _Timer, example_inputs
    model = build_model("lightfuser", "tiny").eval()
    timer, inputs = _Timer(model, lambda: None), example_inputs(model.cfg)
    with torch.no_grad():
        for _ in range(3):
            timer.times.clear()
            t0 = time.perf_counter()
            model(*inputs, heads="driving")
            total = time.perf_counter() - t0
            assert set(timer.times) == set(COMPONENTS) and 0 < sum(timer.times.values()) <= total
    timer.remove()


def test_student_exports_to_onnx_and_matches_pytorch_and_both_time_in_onnxruntime(tmp_path):
    report = export_onnx("lightfuser", "tiny", tmp_path / "lf.onnx")
    assert "PASS" in report and (tmp_path / "lf.onnx").stat().st_size > 0
    timed = profile_onnx(["transfuser", "lightfuser"], "tiny", runs=3, threads=1)
    assert set(timed) == {"transfuser", "lightfuser"} and all(med > 0 for med, _ in timed.values())
    from agents.profiling import format_onnx
    ratio = timed["lightfuser"][0] / timed["transfuser"][0]
    assert format_onnx(timed).splitlines()[-1] == f"onnxruntime lightfuser / transfuser: {ratio:.3f}x"


def test_latefusion_exports_too_with_every_head(tmp_path):
    report = export_onnx("latefusion", "tiny", tmp_path / "late.onnx", heads="all")
    assert "PASS" in report and "bev_semantics" in report


def test_driving_heads_skip_only_the_auxiliary_decoders_and_change_nothing_they_keep():
    import torch
    from agents.profiling import example_inputs
    model = build_model("lightfuser", "tiny").eval()
    inputs = example_inputs(model.cfg)
    with torch.no_grad():
        full, driving = model(*inputs), model(*inputs, heads="driving")
    assert {"semantics", "depth", "bev_semantics"} <= set(full) - set(driving)
    for key in ("waypoints", "heatmap", "box_size", "yaw_class", "velocity", "brake"):
        assert torch.equal(full[key], driving[key])
    profiles = {h: profile_models([("lightfuser", model)], "tiny", runs=2, heads=h)[0] for h in ("all", "driving")}
    assert profiles["driving"].macs["decoder"] < profiles["all"].macs["decoder"]
    assert profiles["driving"].macs["image_backbone"] == profiles["all"].macs["image_backbone"]
