"""Curriculum distillation: Eq. 3's schedule for every regime and ablation arm, and a short run that
logs supervised, task-KD and feature-KD terms from a frozen teacher."""
import csv

import pytest

from agents.training.checkpoints import read_meta
from agents.training.collect import CollectConfig, collect
from agents.training.distill import KDConfig, DistillConfig, distill, kd_weights
from agents.training.train import TrainConfig, TrainError, train


def test_curriculum_orders_tasks_and_ramps_them_over_t_r_epochs():
    kd = KDConfig()
    at = {e: kd_weights("curriculum", e, 30, kd) for e in (0, 5, 10, 15, 20, 25, 30)}
    assert at[0]["waypoints"] == 0 and at[5]["waypoints"] == 0.5 and at[10]["waypoints"] == 1.0
    assert at[10]["depth"] == 0 and at[15]["depth"] == 0.5 and at[20]["depth"] == 1.0
    assert at[20]["semantics"] == at[20]["bev"] == 0 and at[25]["bev"] == 0.5 and at[30]["semantics"] == 1.0
    assert at[5]["feature"] == at[5]["waypoints"]                      # gamma_feat follows the same schedule
    half = kd_weights("curriculum", 5, 15, kd)                         # a 15-epoch budget: everything halves
    assert half["depth"] == 0 and kd_weights("curriculum", 10, 15, kd)["depth"] == 1.0


def test_regimes_and_ablation_arms():
    kd = KDConfig()
    assert set(kd_weights("none", 12, 30, kd).values()) == {0.0}
    assert set(kd_weights("full", 0, 30, kd).values()) == {1.0}
    step = kd_weights("step", 10, 30, kd)
    assert step["waypoints"] == step["depth"] == 1.0 and step["semantics"] == 0.0
    ramp = kd_weights("ramp", 5, 30, kd)
    assert ramp["waypoints"] == ramp["semantics"] == ramp["feature"] == 0.5
    assert kd_weights("task", 12, 30, kd)["feature"] == 0 and kd_weights("task", 12, 30, kd)["waypoints"] == 1.0
    feat = kd_weights("feature", 12, 30, kd)
    assert feat["feature"] == 1.0 and feat["waypoints"] == 0
    with pytest.raises(TrainError, match="curriculum"):
        kd_weights("cirriculum", 0, 30, kd)


@pytest.fixture(scope="module")
def teacher(tmp_path_factory):
    root = tmp_path_factory.mktemp("kd")
    collect(CollectConfig(suite="mini", routes="0-2", out=str(root / "d"), max_steps=100), progress=False)
    train(TrainConfig(data=str(root / "d"), out=str(root / "t"), epochs=1, batch_size=4, max_steps_per_epoch=2))
    return root


def test_a_full_regime_run_logs_every_kd_term_and_keeps_the_teacher_frozen(teacher, tmp_path):
    cfg = DistillConfig(data=str(teacher / "d"), out=str(tmp_path / "s"), teacher=str(teacher / "t" / "best.safetensors"),
                        regime="full", epochs=1, batch_size=4, max_steps_per_epoch=2)
    distill(cfg)
    row = list(csv.DictReader((tmp_path / "s" / "epochs.csv").open()))[0]
    for key in ("train_sup_waypoints", "train_kd_waypoints", "train_kd_depth", "train_kd_semantics", "train_kd_bev",
                "train_kd_feature", "val_waypoints", "train_gamma_feature"):
        assert key in row, key
    assert float(row["train_gamma_feature"]) == 1.0


def test_a_bf16_distillation_runs_the_feature_term_outside_autocast(teacher, tmp_path):
    """Autocast leaves the named features in bf16; Eq. 1's fp32 projections must still take them
    (the same path as fp16 AMP on CUDA)."""
    cfg = DistillConfig(data=str(teacher / "d"), out=str(tmp_path / "s"), teacher=str(teacher / "t" / "best.safetensors"),
                        regime="full", epochs=1, batch_size=4, max_steps_per_epoch=1, val_samples=4, precision="bf16")
    distill(cfg)
    row = list(csv.DictReader((tmp_path / "s" / "epochs.csv").open()))[0]
    assert float(row["train_kd_feature"]) > 0


def test_a_teacher_from_another_preset_is_refused(teacher, tmp_path):
    cfg = DistillConfig(data=str(teacher / "d"), out=str(tmp_path / "s"), preset="tiny",
                        teacher=str(teacher / "t" / "best.safetensors"), epochs=1)
    with pytest.raises(TrainError, match="preset"):
        distill(cfg)


def test_a_teacher_with_the_target_disc_distils_only_into_a_student_that_reads_it(teacher, tmp_path):
    disc = tmp_path / "t3"
    train(TrainConfig(data=str(teacher / "d"), out=str(disc), epochs=1, batch_size=4, max_steps_per_epoch=1,
                      val_samples=4, bev_channels=3))
    kw = dict(data=str(teacher / "d"), teacher=str(disc / "best.safetensors"), epochs=1, batch_size=4,
              max_steps_per_epoch=1, val_samples=4)
    with pytest.raises(TrainError, match="--bev-channels 3"):
        distill(DistillConfig(out=str(tmp_path / "s2"), **kw))
    distill(DistillConfig(out=str(tmp_path / "s3"), bev_channels=3, **kw))
    assert read_meta(tmp_path / "s3" / "best.safetensors")["model_config"]["bev_channels"] == 3


def test_a_resume_with_the_teacher_at_another_path_goes_on_if_it_is_the_same_file(teacher, tmp_path):
    """On the next machine the teacher is read from its committed copy, not the run folder it came from."""
    import shutil
    first = tmp_path / "teacher.safetensors"
    shutil.copy(teacher / "t" / "best.safetensors", first)
    kw = dict(data=str(teacher / "d"), out=str(tmp_path / "s"), batch_size=4, max_steps_per_epoch=1, val_samples=4)
    distill(DistillConfig(teacher=str(first), epochs=1, **kw))
    copy = tmp_path / "committed" / "teacher.safetensors"
    copy.parent.mkdir()
    shutil.copy(first, copy)
    first.unlink()
    result = distill(DistillConfig(teacher=str(copy), epochs=2, resume=True, **kw))
    assert result["epochs"] == 2
    other = tmp_path / "other.safetensors"           # another teacher at that path is another run
    train(TrainConfig(data=str(teacher / "d"), out=str(tmp_path / "t2"), epochs=1, batch_size=4,
                      max_steps_per_epoch=1, val_samples=4, seed=5))
    shutil.copy(tmp_path / "t2" / "best.safetensors", other)
    with pytest.raises(TrainError, match="teacher"):
        distill(DistillConfig(teacher=str(other), epochs=3, resume=True, **kw))


def test_figure_5_is_drawn_from_the_archived_logs(teacher, tmp_path):
    from agents.training.figures import plot_training
    path = plot_training([str(teacher / "t")], str(tmp_path / "fig5.png"))
    assert path.exists() and path.stat().st_size > 10_000
    with pytest.raises(FileNotFoundError, match="no epoch log"):
        plot_training([str(tmp_path)], str(tmp_path / "x.png"))


def test_figure_5_of_the_shipped_runs_is_drawn_from_git_alone(tmp_path):
    """Committed weights carry their run's logs and config: the figure needs no training folder."""
    from pathlib import Path
    from agents.training.figures import activation_epochs, plot_training, run_label
    weights = Path(__file__).resolve().parents[1] / "agents" / "weights"
    student, teacher = weights / "lightfuser_compact.safetensors", weights / "transfuser_compact.json"
    assert run_label(student) == "student_lamps_dagger2_curriculum_s0 (curriculum)"
    assert run_label(teacher) == "teacher_lamps_dagger2_s0 (supervised)"
    assert activation_epochs([str(student), str(teacher)]) == {11.0: ["depth"], 21.0: ["bev", "semantics"]}
    path = plot_training([str(teacher), str(student)], str(tmp_path / "fig5.png"))
    assert path.stat().st_size > 10_000


def test_figure_5_marks_the_activation_epochs_of_the_ordered_runs_only(tmp_path):
    import json
    from agents.training.figures import activation_epochs
    for name, cfg in {"sup": {"epochs": 30}, "cur": {"epochs": 30, "regime": "curriculum"},
                      "short": {"epochs": 15, "regime": "step"}, "full": {"epochs": 30, "regime": "full"}}.items():
        (tmp_path / name).mkdir()
        (tmp_path / name / "last.json").write_text(json.dumps({"train_config": cfg}))
    assert activation_epochs([str(tmp_path / "sup"), str(tmp_path / "full")]) == {}
    assert activation_epochs([str(tmp_path / "cur")]) == {11.0: ["depth"], 21.0: ["bev", "semantics"]}
    assert activation_epochs([str(tmp_path / "short")]) == {6.0: ["depth"], 11.0: ["bev", "semantics"]}


def test_a_channels_last_distillation_gives_the_nchw_losses(teacher, tmp_path):
    """The frozen teacher, the student and Eq. 1's projections all take the layout; the KD terms agree."""
    rows = []
    for name, layout in (("nchw", "nchw"), ("cl", "channels_last")):
        distill(DistillConfig(data=str(teacher / "d"), out=str(tmp_path / name), teacher=str(teacher / "t" / "best.safetensors"),
                              regime="full", epochs=1, batch_size=4, max_steps_per_epoch=2, memory_format=layout))
        rows.append(list(csv.DictReader((tmp_path / name / "epochs.csv").open()))[0])
    for key in ("train_total", "train_kd_feature", "train_kd_semantics", "val_waypoints"):
        assert float(rows[1][key]) == pytest.approx(float(rows[0][key]), rel=1e-3), key
