"""The project's training and evaluation grid (issues 13 and 14), run in priority order, resumable.

    nohup python benchmarks/run_grid.py [--root DIR] [--only NAME,...] [--list] > runs/grid.log 2>&1 &

Every job is a drivebench command with `--resume`, so a grid killed at any point (a session's
end) continues where it stopped when started again; a finished job is skipped. Outputs go under
`--root` (default: the repository): `data/`, `checkpoints/`, `runs/`, each job's log in
`runs/grid_logs/NAME.log`. The order is what the results need first: the data, the teacher, the
curriculum student, their evaluations, then the regimes, the second training seed, the ablation
arms and the other fusion baselines. On this 2-core machine the whole grid is about 30 hours.
Jobs run with the code of the checkout this script is in; the first jobs (done) made the shipped
networks on the world before directional lamps, the `*_lamps_*` jobs re-make them on today's.
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from drivebench.env import TARGET_MIN_DISTANCE, recorded_target_rule  # noqa: E402
BUDGET = ["--epochs", "30", "--samples-per-epoch", "6500", "--val-samples", "1500"]
EVAL_SEEDS = (0, 1, 2)
ARMS = ("none", "full", "step", "ramp", "task", "feature")
LAMPS_DATA = "train_lamps_s0"   # collected on the world with directional lamps and far signal heads


@dataclass(frozen=True)
class Job:
    name: str
    argv: list[str]
    output: str          # the folder the job fills
    kind: str            # collect | train | evaluate

    def done(self, root: Path) -> bool:
        out = root / self.output
        if self.kind == "train":
            last = out / "last.json"
            return last.exists() and json.loads(last.read_text())["epoch"] >= int(BUDGET[1])
        if self.kind == "evaluate":
            res = out / "results.json"
            if not res.exists():
                return False
            done, total = json.loads(res.read_text())["_checkpoint"]["progress"]
            return done >= total
        return (out / "index.parquet").exists() and (out / "collect.json").exists()


def jobs(root: Path) -> list[Job]:
    data, ck, runs = root / "data", root / "checkpoints", root / "runs"

    def collect(name: str, recovery: str, target: float | None = None) -> Job:
        target = target_rule() if target is None else target
        return Job(name, ["collect", "--suite", "training", "--out", str(data / name), "--workers", "2",
                          "--seed", "0", "--recovery", recovery, "--target-min-distance", str(target),
                          "--resume", "--quiet"], f"data/{name}", "collect")

    def target_rule() -> float:
        """The recovery ablation's data differs from train_s0 only in recovery: the same target rule
        (train_s0 of an earlier commit used 7.5 m; note that its world and expert are that commit's)."""
        made = data / "train_s0" / "collect.json"
        if made.exists():
            return recorded_target_rule(json.loads(made.read_text()))
        return TARGET_MIN_DISTANCE

    def train(name: str, model: str, seed: int, dataset: str = "train_s0") -> Job:
        return Job(name, ["train", "--model", model, "--preset", "compact", "--data", str(data / dataset),
                          "--out", str(ck / name), *BUDGET, "--seed", str(seed), "--resume"],
                   f"checkpoints/{name}", "train")

    def distill(name: str, regime: str, teacher: str, seed: int, dataset: str = LAMPS_DATA) -> Job:
        return Job(name, ["distill", "--teacher", str(ck / teacher / "best.safetensors"), "--preset", "compact",
                          "--data", str(data / dataset), "--out", str(ck / name), "--regime", regime, *BUDGET,
                          "--seed", str(seed), "--resume"], f"checkpoints/{name}", "train")

    def evaluate(name: str, agent: str, checkpoint: str | None, seed: int, suite: str = "longest6-like",
                 extra: tuple[str, ...] = ()) -> Job:
        weights = ["--checkpoint", str(ck / checkpoint / "best.safetensors")] if checkpoint else []
        return Job(name, ["evaluate", "--agent", agent, *weights, "--suite", suite, "--seed", str(seed), *extra,
                          "--workers", "2", "--out", str(runs / name), "--resume", "--quiet"], f"runs/{name}",
                   "evaluate")

    grid = [collect("train_s0", "perturb"),
            train("teacher_s0", "transfuser", 0)]
    grid += [evaluate(f"expert_l6_s{s}", "expert", None, s) for s in EVAL_SEEDS]   # the world the others meet
    grid += [distill("student_curriculum_s0", "curriculum", "teacher_s0", 0, "train_s0")]
    grid += [evaluate(f"expert_l6_v3_s{s}", "expert", None, s) for s in EVAL_SEEDS[:2]]  # session 6's crossing fix
    grid += [evaluate("expert_l6_v4_s0", "expert", None, 0)]                          # session 7's merge + NPC fix
    grid += [evaluate(f"expert_l6_v5_s{s}", "expert", None, s) for s in EVAL_SEEDS]   # ... + the ramp-merge watch
    grid += [evaluate("expert_l6_v6_s0", "expert", None, 0)]                          # ... + cars at a flyover's foot
    grid += [evaluate(f"expert_l6_v7_s{s}", "expert", None, s) for s in EVAL_SEEDS]   # ... + merging before a standing car
    grid += [evaluate(f"expert_l6_v8_s{s}", "expert", None, s) for s in EVAL_SEEDS]   # world: NPCs brake for an ego across their path
    pair = (("transfuser", "teacher_s0"), ("lightfuser", "student_curriculum_s0"))
    grid += [evaluate(f"expert_orderly_v8_s{s}", "expert", None, s, extra=("--traffic", "orderly", "--scenarios",
                                                                          "none")) for s in EVAL_SEEDS]   # reference
    # the target point rule (docs/sensors.md): the shipped networks' data skipped route points closer
    # than 7.5 m, TransFuser's agent 4 m; the same recipe on data collected with 4 m. First, since its
    # answer decides which weights the 36-route evaluations (2 h each here) are spent on
    grid += [collect("train4_s0", "perturb", TARGET_MIN_DISTANCE),
             # how far below the expert a driver that ignores every hazard falls on this world (issue 12)
             evaluate("hazard_blind_l6_v8_s0", "tests.fake_agents:HazardBlindAgent", None, 0),
             train("teacher4_s0", "transfuser", 0, "train4_s0"),
             evaluate("transfuser4_mini_s0", "transfuser", "teacher4_s0", 0, "mini")]
    # directional lamps and far signal heads (docs/world.md): the world the ego's camera sees changed,
    # so the data, the teacher and everything distilled from it are made again on it (4 m target rule)
    grid += [collect(LAMPS_DATA, "perturb", TARGET_MIN_DISTANCE),
             train("teacher_lamps_s0", "transfuser", 0, LAMPS_DATA),
             evaluate("transfuser_lamps_mini_s0", "transfuser", "teacher_lamps_s0", 0, "mini"),
             distill("student_lamps_curriculum_s0", "curriculum", "teacher_lamps_s0", 0),
             evaluate("lightfuser_lamps_mini_s0", "lightfuser", "student_lamps_curriculum_s0", 0, "mini")]
    pair = (("transfuser", "teacher_lamps_s0"), ("lightfuser", "student_lamps_curriculum_s0"))
    grid += [evaluate(f"{agent}_lamps_l6_s{s}", agent, ckpt, s) for s in EVAL_SEEDS for agent, ckpt in pair]
    for regime in ARMS[:2]:                                  # Table 5: the paper's other two regimes
        grid += [distill(f"student_lamps_{regime}_s0", regime, "teacher_lamps_s0", 0),
                 evaluate(f"lightfuser_lamps_{regime}_l6_s0", "lightfuser", f"student_lamps_{regime}_s0", 0)]
    grid += [train("teacher_lamps_s1", "transfuser", 1, LAMPS_DATA),   # the second training seed
             distill("student_lamps_curriculum_s1", "curriculum", "teacher_lamps_s1", 1),
             evaluate("transfuser_lamps_t1_l6_s0", "transfuser", "teacher_lamps_s1", 0),
             evaluate("lightfuser_lamps_t1_l6_s0", "lightfuser", "student_lamps_curriculum_s1", 0)]
    for regime in ARMS[2:]:                                  # Section 8's component ablation
        grid += [distill(f"student_lamps_{regime}_s0", regime, "teacher_lamps_s0", 0),
                 evaluate(f"lightfuser_lamps_{regime}_l6_s0", "lightfuser", f"student_lamps_{regime}_s0", 0)]
    for model in ("latefusion", "geometricfusion"):          # Table 4's other fusion baselines
        grid += [train(f"{model}_lamps_s0", model, 0, LAMPS_DATA)]
        grid += [evaluate(f"{model}_lamps_l6_s{s}", model, f"{model}_lamps_s0", s) for s in EVAL_SEEDS]
    grid += [collect(f"{LAMPS_DATA}_norecovery", "none", TARGET_MIN_DISTANCE),   # recovery data on/off
             train("teacher_lamps_norecovery_s0", "transfuser", 0, f"{LAMPS_DATA}_norecovery"),
             evaluate("transfuser_lamps_norecovery_l6_s0", "transfuser", "teacher_lamps_norecovery_s0", 0)]
    return grid


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--root", type=Path, default=REPO, help="where data/, checkpoints/ and runs/ live")
    p.add_argument("--only", default=None, help="comma-separated job names")
    p.add_argument("--list", action="store_true", help="print the jobs and whether each is done")
    args = p.parse_args()
    root = args.root.resolve()
    todo = jobs(root)
    if args.only:
        names = set(args.only.split(","))
        todo = [j for j in todo if j.name in names]
    if args.list:
        for j in todo:
            print(f"{'done' if j.done(root) else 'todo':4}  {j.name:32} drivebench {' '.join(j.argv)}")
        return
    logs = root / "runs" / "grid_logs"
    logs.mkdir(parents=True, exist_ok=True)
    for j in todo:
        if j.done(root):
            continue
        start = time.time()
        print(f"{time.strftime('%H:%M:%S')} start {j.name}", flush=True)
        with (logs / f"{j.name}.log").open("a") as log:
            rc = subprocess.call([sys.executable, "-m", "drivebench.cli", *j.argv], cwd=REPO, stdout=log,
                                 stderr=subprocess.STDOUT)
        print(f"{time.strftime('%H:%M:%S')} {j.name}: exit {rc} after {(time.time() - start) / 60:.1f} min",
              flush=True)
        if rc != 0:
            sys.exit(f"{j.name} failed (exit {rc}); its log: {logs / f'{j.name}.log'}")


if __name__ == "__main__":
    main()
