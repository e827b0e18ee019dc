"""`drivebench plot-training RUN... --out fig.png`: the paper's Figure 5 drawn from archived logs.

A RUN is a training folder (`epochs.csv`, `last.json`) or committed weights (`NAME.safetensors` or
its card `NAME.json`, with the run's `NAME.epochs.csv` beside it, as `benchmarks/ship_weights.py`
writes them), so the figure of the shipped runs is drawn from git alone.

Left: each run's total training objective per epoch, normalised by its first epoch (so regimes
with different KD terms compare by shape), with the curriculum's activation epochs (e0 of depth
and of segmentation / BEV, scaled to the budget) marked. Right: the driving terms of each run
(supervised and validation waypoint loss, every `kd_*` term), on a log scale, in the run's colour
of the left panel and one line style per term; `epochs.csv` has all.
"""
from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from agents.training.distill import PAPER_EPOCHS, KDConfig
from agents.training.train import EPOCH_LOG, LAST


def committed(run: str | Path) -> Path | None:
    """The card of committed weights named by `run` (the weights or the card), else None."""
    path = Path(run)
    return path.with_suffix(".json") if path.suffix in (".safetensors", ".json") else None


def epoch_log(run: str | Path) -> Path:
    card = committed(run)
    return card.with_suffix(".epochs.csv") if card else Path(run) / EPOCH_LOG


def read_epochs(run: str | Path) -> pd.DataFrame:
    path = epoch_log(run)
    if not path.exists():
        raise FileNotFoundError(f"{path}: no epoch log; is {run} a `drivebench train` or `distill` folder, or "
                                "committed weights with their NAME.epochs.csv?")
    return pd.read_csv(path)


def train_config(run: str | Path) -> dict:
    card = committed(run)
    source = card if card else Path(run) / LAST
    return json.loads(source.read_text())["train_config"] if source.exists() else {}


def run_name(run: str | Path) -> str:
    """The training run's own name (a committed card names the folder it was trained in)."""
    card = committed(run)
    return Path(json.loads(card.read_text())["run"]).name if card and card.exists() else Path(run).name


def run_label(run: str | Path) -> str:
    return f"{run_name(run)} ({train_config(run).get('regime', 'supervised')})"


def activation_epochs(runs: list[str]) -> dict[float, list[str]]:
    """(1-based) epoch -> the KD tasks that switch on there, from each ordered-regime run's own
    config and budget (Eq. 3's e0 scaled to its epochs); supervised and unordered runs mark none."""
    marks: dict[float, set[str]] = {}
    for run in runs:
        cfg = train_config(run)
        if cfg.get("regime") not in ("curriculum", "step"):
            continue
        start = cfg.get("kd", {}).get("start", KDConfig().start)
        scale = cfg.get("epochs", PAPER_EPOCHS) / PAPER_EPOCHS
        for task, e0 in start.items():
            if e0:
                marks.setdefault(e0 * scale + 1, set()).add(task)
    return {e: sorted(tasks) for e, tasks in sorted(marks.items())}


# the right panel's terms and each one's line style (a run's colour is its left-panel colour);
# `train_waypoints` is the supervised waypoint loss of every run (a student's `train_sup_waypoints`)
TERM_STYLES = {"train_waypoints": ("-", ""), "val_waypoints": ("--", ""), "train_kd_waypoints": (":", "o"),
               "train_kd_feature": (":", "x"), "train_kd_depth": (":", "v"), "train_kd_semantics": (":", "s"),
               "train_kd_bev": (":", "^")}


def plot_training(runs: list[str], out: str) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 4.8))
    drawn = []
    for run in runs:
        log = read_epochs(run)
        (line,) = left.plot(log.epoch, log.train_total / log.train_total.iloc[0], marker="o", ms=3,
                            label=run_label(run))
        for term, (style, marker) in TERM_STYLES.items():
            if term in log.columns:
                right.plot(log.epoch, log[term].clip(lower=1e-6), lw=1, color=line.get_color(), ls=style,
                           marker=marker, ms=3)
                drawn.append(term)
    for epoch, tasks in activation_epochs(runs).items():
        left.axvline(epoch, color="grey", ls="--", lw=0.8)
        left.text(epoch, left.get_ylim()[1], f" {' / '.join(tasks)} KD on", fontsize=7, va="top", rotation=90)
    left.set(xlabel="epoch", ylabel="total objective / first epoch", title="Figure 5: training objective")
    left.legend(fontsize=7)
    right.set(xlabel="epoch", ylabel="loss", yscale="log", title="terms")
    terms = [plt.Line2D([], [], color="black", lw=1, ls=TERM_STYLES[t][0], marker=TERM_STYLES[t][1], ms=3,
                        label=t.removeprefix("train_")) for t in TERM_STYLES if t in drawn]
    right.legend(handles=terms, fontsize=7, title="term (colour: run)", title_fontsize=7, loc="upper left",
                 bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    path = Path(out)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path
