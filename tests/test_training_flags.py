"""A weights card's training command makes the run again: parsed by the CLI, it gives back every
setting the run recorded (the tp2 arm's card once left out `--target-points 2`, and the DAgger cards'
repeated `--extra-data` kept only the last folder)."""
import shlex

from drivebench.cli.main import build_parser
from drivebench.cli.training_flags import command_line, training_settings

EVERY_FLAG = {"model": "latefusion", "preset": "tiny", "data": "data/a", "out": "checkpoints/t", "epochs": 7,
              "batch_size": 8, "lr": 3e-4, "seed": 2, "precision": "bf16", "samples_per_epoch": 6500,
              "val_samples": 1500, "extra_data": ["data/dagger_t0", "data/dagger_t1"], "turn_share": 0.33,
              "move_off_share": 0.05, "view_shift": 0.5, "plan": "path", "memory_format": "channels_last",
              "bev_channels": 3, "target_points": 2, "freeze_norm": True}
EXECUTION = {"workers": 0, "device": "auto", "resume": False, "max_steps_per_epoch": None}


def parsed(command: str) -> dict:
    words = shlex.split(command)
    assert words[0] == "drivebench"
    return training_settings(build_parser().parse_args(words[1:]))


def test_the_training_command_gives_back_every_recorded_setting():
    from agents.training.train import TrainConfig
    settings = parsed(command_line(EVERY_FLAG))
    assert settings == {**EVERY_FLAG, **EXECUTION, "extra_data": tuple(EVERY_FLAG["extra_data"])}
    assert TrainConfig(**settings).target_points == 2


def test_the_distillation_command_names_its_teacher_and_regime():
    config = {**EVERY_FLAG, "model": "lightfuser", "teacher": "weights/t.safetensors", "regime": "curriculum"}
    command = command_line(config)
    assert command.startswith("drivebench distill --teacher weights/t.safetensors --regime curriculum ")
    args = build_parser().parse_args(shlex.split(command)[1:])
    assert (args.teacher, args.regime) == ("weights/t.safetensors", "curriculum")
    assert training_settings(args)["target_points"] == 2


def test_defaults_stay_out_of_the_command_and_the_budget_stays_in():
    words = command_line({"model": "transfuser", "preset": "compact", "data": "data/a", "out": "c/t", "epochs": 30,
                          "seed": 0, "view_shift": 0.0, "memory_format": "nchw", "extra_data": [], "plan": "waypoints",
                          "workers": 4, "resume": True, "freeze_norm": False}).split()
    for flag in ("--view-shift", "--memory-format", "--extra-data", "--plan", "--workers", "--resume", "--freeze-norm"):
        assert flag not in words
    assert words[words.index("--epochs") + 1] == "30" and words[words.index("--seed") + 1] == "0"


def test_repeated_extra_data_flags_add_up():
    """What the cards of sessions 25-45 wrote (`--extra-data A --extra-data B`) reads both folders."""
    command = "drivebench train --data d --out o --extra-data A --extra-data B C"
    assert parsed(command)["extra_data"] == ("A", "B", "C")


def test_every_committed_card_command_trains_what_its_card_records():
    """The training command in each committed weights card, as the CLI reads it, gives back the
    card's recorded settings (what the run learned from, not how it was executed)."""
    import json
    from pathlib import Path
    weights = Path(__file__).resolve().parents[1] / "agents" / "weights"
    cards = sorted(weights.glob("*.json")) + sorted((weights / "candidates").glob("*.json"))
    checked = 0
    for path in cards:
        card = json.loads(path.read_text())
        if "train_config" not in card:
            continue
        args = build_parser().parse_args(shlex.split(card["commands"][-1])[1:])
        settings = {**training_settings(args), "teacher": getattr(args, "teacher", ""),
                    "regime": getattr(args, "regime", "curriculum")}
        recorded = {k: tuple(v) if isinstance(v, list) else v for k, v in card["train_config"].items()}
        differ = {k: (settings[k], recorded[k]) for k in settings
                  if k in recorded and k not in EXECUTION and settings[k] != recorded[k]}
        assert not differ, f"{path.name}: its command gives {differ} (command, card)"
        checked += 1
    assert checked >= 2
