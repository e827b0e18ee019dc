"""The flags `drivebench train` and `distill` share, and their inverse: the command line that makes a
run with recorded settings again (a shipped weights card's provenance, benchmarks/ship_weights.py).

Both directions read the same `add_argument` calls, so a flag added here is written back into every
card from then on; a card whose command left out a setting (`--target-points 2` before session 46)
would train another network than the one it describes.
"""
from __future__ import annotations

import argparse

# written even at their defaults, so that a card shows the run's budget and data at a glance
ALWAYS = ("teacher", "regime", "model", "preset", "data", "out", "epochs", "batch_size", "lr", "seed",
          "samples_per_epoch", "val_samples", "precision")
# how a run was executed, not what it learned: left out of the rebuilt command
EXECUTION = ("workers", "device", "resume", "max_steps_per_epoch", "help")


def add_training_flags(p: argparse.ArgumentParser, model: str) -> list[argparse.Action]:
    """The flags `train` and `distill` share (their actions, for `command_line`)."""
    return [
        p.add_argument("--model", default=model, help="transfuser | lightfuser | latefusion | geometricfusion"),
        p.add_argument("--preset", default="compact"),
        p.add_argument("--data", required=True, help="a folder made by `drivebench collect`"),
        p.add_argument("--out", required=True, help="checkpoint folder, e.g. checkpoints/NAME"),
        p.add_argument("--epochs", type=int, default=30),
        p.add_argument("--batch-size", type=int, default=16),
        p.add_argument("--lr", type=float, default=1e-4),
        p.add_argument("--workers", type=int, default=0, help="DataLoader worker processes"),
        p.add_argument("--seed", type=int, default=0),
        p.add_argument("--device", default="auto", help="auto | cpu | cuda"),
        p.add_argument("--precision", default="auto", help="auto (fp16 AMP on CUDA, fp32 on CPU) | fp32 | bf16"),
        p.add_argument("--samples-per-epoch", type=int, default=None,
                       help="an epoch is this many frames drawn anew from the whole training set (default: all)"),
        p.add_argument("--val-samples", type=int, default=None,
                       help="validate on this many frames spread evenly over the validation routes (default: all)"),
        p.add_argument("--max-steps-per-epoch", type=int, default=None, help="cap (smoke runs)"),
        # extend: `--extra-data A --extra-data B` reads both (the cards of sessions 25-45 wrote it so)
        p.add_argument("--extra-data", nargs="+", action="extend", default=[], metavar="FOLDER",
                       help="collected folders whose training routes join --data's (e.g. DAgger data from collect "
                            "--driver); validation stays on --data's routes"),
        p.add_argument("--turn-share", type=float, default=None,
                       help="draw this share of each epoch from frames where the expert turns (default: as driven, "
                            "about 0.11 here; see `drivebench open-loop`)"),
        p.add_argument("--move-off-share", type=float, default=None,
                       help="draw this share of each epoch from frames where the expert leaves a standstill (a "
                            "green light, a queue that starts; default: as driven, about 0.01 here; see "
                            "benchmarks/red_lamps.py)"),
        p.add_argument("--view-shift", type=float, default=0.0, metavar="P",
                       help="draw a training frame's shifted view (collect --view-shift) with probability P: "
                            "recovery labels from poses beside the driven line (default 0: the frames as driven)"),
        p.add_argument("--plan", default="waypoints", choices=("waypoints", "path"),
                       help="waypoints: TransFuser's four timed waypoints (the paper's); path: an arm that predicts "
                            "the path and a target speed instead (TransFuser++'s split; agents/models/path_plan.py)"),
        p.add_argument("--memory-format", default="nchw", choices=("nchw", "channels_last"),
                       help="layout of the image tensors; channels_last is oneDNN's for CPU convolutions (faster "
                            "steps here, the same losses to float rounding; docs/performance.md)"),
        p.add_argument("--bev-channels", type=int, default=None, choices=(2, 3),
                       help="LiDAR BEV channels the network reads (default: the preset's, 2); 3 adds TransFuser's "
                            "target-point disc (collected in every folder)"),
        p.add_argument("--target-points", type=int, default=None, choices=(1, 2),
                       help="target points the waypoint GRU reads (default: the preset's, 1); 2 adds the plan point "
                            "before the target point, so the line of route the ego should be on (rebuilt from the "
                            "collection's suite for any collected folder; the world hands it to the agent)"),
        p.add_argument("--resume", action="store_true", help="continue the run in --out from its last epoch"),
        p.add_argument("--freeze-norm", action="store_true",
                       help="BatchNorm on running statistics (exact multi-process CPU training; see docs/training.md)"),
    ]


def add_distill_flags(p: argparse.ArgumentParser) -> list[argparse.Action]:
    """`distill`'s own flags, then the shared ones with the student as the model."""
    return [p.add_argument("--teacher", required=True,
                           help="the teacher's checkpoint (.safetensors from `drivebench train`)"),
            p.add_argument("--regime", default="curriculum",
                           help="curriculum | full | none; ablation arms: step | ramp | task | feature"),
            *add_training_flags(p, "lightfuser")]


def training_settings(args: argparse.Namespace) -> dict:
    """The TrainConfig fields that `train` and `distill` share, from their shared flags."""
    actions = add_training_flags(argparse.ArgumentParser(add_help=False), "")
    settings = {a.dest: getattr(args, a.dest) for a in actions}
    return {**settings, "extra_data": tuple(settings["extra_data"])}


def command_line(config: dict) -> str:
    """The `drivebench train` (or `distill`, where the config names a teacher) command that the recorded
    settings come from: every flag whose value is not its default, and the budget's flags always."""
    distill = bool(config.get("teacher"))
    parser = argparse.ArgumentParser(add_help=False)
    actions = add_distill_flags(parser) if distill else add_training_flags(parser, "transfuser")
    words = ["drivebench", "distill" if distill else "train"]
    for action in actions:
        flag, value = action.option_strings[0], config.get(action.dest, action.default)
        if action.dest in EXECUTION or value is None:
            continue
        if isinstance(value, (list, tuple)):
            words += [flag, *map(str, value)] if value else []
        elif action.nargs == 0:                       # store_true
            words += [flag] if value else []
        elif action.dest in ALWAYS or value != action.default:
            words += [flag, str(value)]
    return " ".join(words)
