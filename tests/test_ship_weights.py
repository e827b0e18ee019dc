"""A shipped card's commands make its weights again: every folder it trained on, a DAgger folder's
driver and routes among them, and the training command with its extra data."""
import json

import pytest

from tests.benchmark_scripts import load_benchmark

ship_weights = load_benchmark("ship_weights")


def test_a_dagger_folder_is_collected_again_with_its_driver_routes_and_contact_model(tmp_path):
    folder = tmp_path / "dagger"
    folder.mkdir()
    (folder / "collect.json").write_text(json.dumps({"routes": "1000,1010", "contact_model": "slide",
                                                     "driver": "teacher.safetensors", "takeover": 2.5}))
    recorded = {"folder": str(folder), "suite": "training", "preset": "compact", "seed": 0, "recovery": "none",
                "target_min_distance": 4.0, "target_plan": "leaderboard"}   # a record from before the keys
    command = ship_weights.collect_command(recorded).split()
    for flag, value in (("--routes", "1000,1010"), ("--contact-model", "slide"), ("--driver", "teacher.safetensors"),
                        ("--takeover", "2.5"), ("--recovery", "none"), ("--target-min-distance", "4.0")):
        assert command[command.index(flag) + 1] == value
    gone = {**recorded, "folder": str(tmp_path / "elsewhere"), "contact_model": "pin", "takeover": 2.5}   # the record
    command = ship_weights.collect_command(gone).split()
    assert "--driver" not in command and "--takeover" not in command   # the expert's own data: no driver to take over
    assert command[command.index("--contact-model") + 1] == "pin"


def test_the_training_command_names_its_extra_data():
    config = {"model": "transfuser", "preset": "compact", "data": "data/a", "out": "checkpoints/t", "epochs": 30,
              "seed": 0, "extra_data": ["data/dagger"]}
    command = ship_weights.command_line(config).split()
    assert command[:2] == ["drivebench", "train"] and command[command.index("--extra-data") + 1] == "data/dagger"


def test_a_card_names_the_layout_and_the_views_its_run_and_data_had():
    config = {"model": "transfuser", "preset": "compact", "data": "data/a", "out": "checkpoints/t", "epochs": 30,
              "seed": 0, "memory_format": "channels_last", "view_shift": 0.5}
    command = ship_weights.command_line(config).split()
    assert command[command.index("--memory-format") + 1] == "channels_last"
    assert command[command.index("--view-shift") + 1] == "0.5"
    plain = ship_weights.command_line({**config, "memory_format": "nchw", "view_shift": 0.0}).split()
    assert "--memory-format" not in plain and "--view-shift" not in plain
    data = {"folder": "gone", "suite": "training", "preset": "compact", "seed": 0, "recovery": "perturb",
            "target_min_distance": 4.0, "target_plan": "leaderboard"}
    assert "--view-shift" in ship_weights.collect_command({**data, "views": {"max_lateral": 1.5}}).split()
    assert "--view-shift" not in ship_weights.collect_command(data).split()


def test_a_candidate_is_promoted_with_its_weights_logs_and_card(tmp_path):
    candidates = tmp_path / "candidates"
    candidates.mkdir()
    for suffix, text in ((".safetensors", "weights"), (".epochs.csv", "epoch\n1\n"), (".steps.csv", "step\n10\n")):
        (candidates / f"teacher_x_s0{suffix}").write_text(text)
    (candidates / "teacher_x_s0.json").write_text(json.dumps({"model": "transfuser", "preset": "compact", "run": "r"}))
    shipped = ship_weights.promote(candidates / "teacher_x_s0.safetensors", tmp_path)
    assert shipped == tmp_path / "transfuser_compact.safetensors" and shipped.read_text() == "weights"
    assert (tmp_path / "transfuser_compact.steps.csv").read_text() == "step\n10\n"
    card = json.loads((tmp_path / "transfuser_compact.json").read_text())
    assert card["promoted_from"] == "teacher_x_s0.safetensors" and card["run"] == "r"
    (candidates / "teacher_x_s0.json").unlink()
    with pytest.raises(SystemExit, match="no card teacher_x_s0.json"):
        ship_weights.promote(candidates / "teacher_x_s0.safetensors", tmp_path)


def test_promoting_keeps_the_weights_it_replaces_as_their_runs_candidate_and_the_candidate_itself(tmp_path):
    candidates = tmp_path / "candidates"
    candidates.mkdir()
    for suffix, text in ((".safetensors", "new"), (".epochs.csv", "epoch\n2\n"), (".steps.csv", "step\n20\n")):
        (candidates / f"teacher_new_s0{suffix}").write_text(text)
    (candidates / "teacher_new_s0.json").write_text(json.dumps({"model": "transfuser", "preset": "compact",
                                                                 "run": "checkpoints/teacher_new_s0"}))
    for suffix, text in ((".safetensors", "old"), (".epochs.csv", "epoch\n1\n"), (".steps.csv", "step\n10\n")):
        (tmp_path / f"transfuser_compact{suffix}").write_text(text)
    (tmp_path / "transfuser_compact.json").write_text(json.dumps({"model": "transfuser", "preset": "compact",
                                                                   "run": "/m/checkpoints/teacher_old_s0",
                                                                   "promoted_from": "teacher_old_s0.safetensors"}))
    shipped = ship_weights.promote(candidates / "teacher_new_s0.safetensors", tmp_path)
    assert shipped.read_text() == "new"
    assert (candidates / "teacher_old_s0.safetensors").read_text() == "old"
    assert (candidates / "teacher_old_s0.steps.csv").read_text() == "step\n10\n"
    kept = json.loads((candidates / "teacher_old_s0.json").read_text())
    assert kept["run"] == "/m/checkpoints/teacher_old_s0" and "promoted_from" not in kept
    assert (candidates / "teacher_new_s0.safetensors").read_text() == "new"     # the commands that drove it still work
    assert ship_weights.demote(tmp_path / "lightfuser_compact.safetensors", candidates) is None
    assert not list(tmp_path.rglob(".*.tmp"))       # every file written under a temporary name, then renamed
