"""Ship a trained run's best checkpoint as an agent's default weights, with its provenance.

    python benchmarks/ship_weights.py checkpoints/teacher_s0 [--out agents/weights]
    python benchmarks/ship_weights.py agents/weights/candidates/RUN.safetensors   # promote a candidate

writes, for the run's model M (transfuser, lightfuser, ...):
- `M_compact.safetensors`: the run's `best.safetensors` (at most 25 MB);
- `M_compact.json`: the model and training config, the data it was trained on, the epoch and
  validation losses of the checkpoint, and the commands that made it (collect, train or distill,
  rebuilt from the recorded settings);
- `M_compact.epochs.csv`, `M_compact.steps.csv`: the run's loss logs.

A candidate (a run shipped with `--out agents/weights/candidates --name RUN`, committed because the run's
folder does not outlive its machine) is promoted from its committed files: the same weights and logs,
its card with the candidate it came from; the weights it replaces become the candidate of their run.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from agents.training.checkpoints import read_meta
from agents.training.train import collection_settings
from drivebench.cli.training_flags import command_line
from drivebench.env import recorded_target_plan, recorded_target_rule
from drivebench.scoring.records import copy_file_atomic, write_text_atomic

MAX_MB = 25.0
def recorded_collection(data: dict) -> dict:
    """A checkpoint's record of its data, with what the folder's collect.json adds where the folder
    is still on this machine (runs trained before the record kept the collection's routes, contact
    model and driver)."""
    settings = Path(str(data.get("folder"))) / "collect.json"
    collect = json.loads(settings.read_text()) if settings.exists() else {}
    return {**collection_settings(collect), **data}


def collect_command(data: dict) -> str:
    data = recorded_collection(data)
    words = (f"drivebench collect --suite {data.get('suite')} --out {data.get('folder')} --preset {data.get('preset')} "
             f"--seed {data.get('seed')} --recovery {data.get('recovery')} --workers 2 "
             f"--target-min-distance {recorded_target_rule(data)} --target-plan {recorded_target_plan(data)}").split()
    for key in ("routes", "contact_model", "driver", "takeover"):
        if data.get(key) is not None and (key != "takeover" or data.get("driver")):   # takeover: a driver's
            words += ["--" + key.replace("_", "-"), str(data[key])]
    if data.get("views"):
        words.append("--view-shift")
    return " ".join(words)


LOGS = ("epochs", "steps")


def copy_files(weights: Path, logs: dict[str, Path], out: Path, name: str) -> None:
    """The weights and loss logs as OUT/NAME.safetensors and OUT/NAME.LOG.csv (the card is written apart),
    each copied to a temporary name and renamed, so that a killed copy leaves no half of a file."""
    copy_file_atomic(weights, out / f"{name}.safetensors")
    for log, path in logs.items():
        copy_file_atomic(path, out / f"{name}.{log}.csv")


def ship(run: Path, out: Path, name: str | None = None) -> Path:
    """Copy the run's best checkpoint to OUT/NAME.safetensors (NAME: the agent's default file name,
    MODEL_PRESET) with its card and logs."""
    best = run / "best.safetensors"
    meta = read_meta(best)
    size_mb = best.stat().st_size / 1e6
    if size_mb > MAX_MB:
        raise SystemExit(f"{best}: {size_mb:.1f} MB, over the {MAX_MB:.0f} MB limit for shipped weights")
    name = name or f"{meta['model']}_{meta['preset']}"
    out.mkdir(parents=True, exist_ok=True)
    copy_files(best, {log: run / f"{log}.csv" for log in LOGS}, out, name)
    card = {"model": meta["model"], "preset": meta["preset"], "epoch": meta.get("epoch"), "val": meta.get("val"),
            "size_mb": round(size_mb, 2), "run": str(run),
            "commands": [collect_command(data) for data in (meta["data"], *meta.get("extra_data", ()))]
            + [command_line(meta["train_config"])],
            "code": meta.get("code"), "environment": meta.get("environment"), "data": meta["data"],
            **({"extra_data": meta["extra_data"]} if "extra_data" in meta else {}), "train_config": meta["train_config"],
            "model_config": meta["model_config"]}
    write_text_atomic(out / f"{name}.json", json.dumps(card, indent=1) + "\n")
    return out / f"{name}.safetensors"


def demote(shipped: Path, candidates: Path) -> Path | None:
    """Keep the weights shipped as `shipped` (OUT/MODEL_PRESET.safetensors) as the candidate named by
    their run, with their card (less `promoted_from`) and logs, so that the results driven with them
    can be driven again once others ship. None where nothing is shipped there."""
    if not shipped.exists():
        return None
    card = json.loads(shipped.with_suffix(".json").read_text())
    name = Path(card["run"]).name
    candidates.mkdir(parents=True, exist_ok=True)
    copy_files(shipped, {log: shipped.with_suffix(f".{log}.csv") for log in LOGS}, candidates, name)
    card.pop("promoted_from", None)
    write_text_atomic(candidates / f"{name}.json", json.dumps(card, indent=1) + "\n")
    return candidates / f"{name}.safetensors"


def promote(candidate: Path, out: Path) -> Path:
    """Copy a committed candidate (RUN.safetensors with RUN.json and its logs) to OUT/MODEL_PRESET.*, the
    weights shipped there before kept as the candidate of their run (`demote`). The candidate's own files
    stay: the commands that drove it name them, and git stores the same bytes once."""
    card_path = candidate.with_suffix(".json")
    if not card_path.exists():
        raise SystemExit(f"{candidate}: no card {card_path.name} beside it; a candidate is written by "
                         f"`ship_weights.py checkpoints/RUN --out {candidate.parent} --name {candidate.stem}`")
    card = json.loads(card_path.read_text())
    name = f"{card['model']}_{card['preset']}"
    out.mkdir(parents=True, exist_ok=True)
    demote(out / f"{name}.safetensors", candidate.parent)
    copy_files(candidate, {log: candidate.with_suffix(f".{log}.csv") for log in LOGS}, out, name)
    card["promoted_from"] = candidate.name
    write_text_atomic(out / f"{name}.json", json.dumps(card, indent=1) + "\n")
    return out / f"{name}.safetensors"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", type=Path, help="a `drivebench train` or `distill` output folder, or a candidate's "
                                          ".safetensors file (promoted with its card and logs)")
    p.add_argument("--out", type=Path, default=Path(__file__).resolve().parents[1] / "agents" / "weights")
    p.add_argument("--name", default=None, help="file name without suffix (default MODEL_PRESET, what an agent "
                                                "loads; a candidate: the run's name)")
    args = p.parse_args()
    if args.run.suffix == ".safetensors":
        print(f"shipped {promote(args.run, args.out)}")
    else:
        print(f"shipped {ship(args.run, args.out, args.name)}")


if __name__ == "__main__":
    main()
