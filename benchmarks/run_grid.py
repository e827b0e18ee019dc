"""The project's training and evaluation grid (issues 13 and 14), run in priority order, resumable.

    nohup python benchmarks/run_grid.py [--root DIR] [--only NAME,...] [--list] > runs/grid.log 2>&1 &
    python benchmarks/run_grid.py --park     # before a session ends: keep unfinished jobs in git

Every job is a drivebench command with `--resume`, so a grid killed at any point (a session's
end) continues where it stopped when started again; a finished job is skipped. Outputs go under
`--root` (default: the repository): `data/`, `checkpoints/`, `runs/`, each job's log in
`runs/grid_logs/NAME.log`. The order is what the results need first: the shipped pair on `longest6-like`
over three seeds (Table 4's learned rows for what users drive today), the data, the teacher, the
curriculum student, their evaluations, then the regimes, the second training seed, the ablation
arms and the other fusion baselines. On this 2-core machine the whole grid is about 30 hours.

Only git survives from one session's machine to the next, so a training run also counts as done
when its best checkpoint is committed: shipped in `agents/weights`, or kept for the next jobs in
`agents/weights/candidates` before it is evaluated (`benchmarks/ship_weights.py RUN [--out ...]`
records the run's name in the card), and the jobs that need it (a distillation's teacher, an
evaluation) read the committed file. The data is re-collected (deterministic: same seed, same
frames) when a training job needs it again; the evaluations waiting for no training run but only
behind that collection go before it (`next_job`).

A distillation here (about 2.5 h) plus the collection it reads (40-53 min) is longer than a session,
so an unfinished training run is parked in git before the session ends (`--park`: its newest epoch's
weights and optimizer state, best checkpoint and logs into `agents/weights/in_progress/RUN/`, about
20 MB for a student), and the next session's grid puts it back into `checkpoints/RUN/` before the job
resumes from that epoch (`--resume` checks that the settings are the same). An unfinished
evaluation is parked likewise: its finished routes' records and traces into
`docs/results/in_progress/JOB/` (about 0.3 MB a route), and the next machine drives the rest.

Jobs run with the code of the checkout this script is in. The grid of the world before the
directional lamps (sessions 4-10) made the figures quoted with `before_lamps` in docs/results.md;
its commands are in those result folders' run.json and in this file's history.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from agents.training.dataset import route_split  # noqa: E402
from agents.training.train import TrainConfig  # noqa: E402
from drivebench.env import TARGET_MIN_DISTANCE  # noqa: E402
from drivebench.routing.suites import load_suite  # noqa: E402
from drivebench.scoring.records import all_routes_done  # noqa: E402

BUDGET = ["--epochs", "30", "--samples-per-epoch", "6500", "--val-samples", "1500"]
# session 28: the trainers' steps in channels_last took 0.84x (teacher) and 0.83x (student) of NCHW's
# (benchmarks/distill_step.py, docs/performance.md); the same losses to float rounding. Runs trained before
# it were NCHW (their committed weights make them done, so their argv here is not run again)
LAYOUT = ["--memory-format", "channels_last"]
EVAL_SEEDS = (0, 1, 2)
# the corrected-world pair: each agent and the training run of its weights
LAMPS_PAIR = (("transfuser", "teacher_lamps_s0"), ("lightfuser", "student_lamps_curriculum_s0"))
# the pair shipped from session 10 to 31 (on the world before directional lamps; agents/weights/candidates)
FIRST_PAIR = (("lightfuser", "student_curriculum_s0"), ("transfuser", "teacher_s0"))
ARMS = ("none", "full", "step", "ramp", "task", "feature")
DAGGER_DATA = "train_lamps_dagger_t0"   # teacher_lamps_s0 driving, the expert labelling (agents/training/dagger.py)
DAGGER2_DATA = "train_lamps_dagger_t1"  # the second iteration: teacher_lamps_dagger_s0 driving other routes
DAGGER3_DATA = "train_lamps_dagger_t2"  # the third: teacher_lamps_dagger2_s0 driving every 6th route from the 1st
LAMPS_DATA = "train_lamps_s0"   # collected on the world with directional lamps and far signal heads


def dagger_routes(every: int = 6, offset: int = 0, val_fraction: float = TrainConfig.val_fraction) -> list[str]:
    """Every `every`-th training route that training keeps, from the `offset`-th: the route-wise split
    drops a validation route's frames from every folder (agents/training/dataset.py), so a driver sent
    there would drive for nothing (4 of every 6th route before session 25)."""
    routes = [str(route.id) for route in load_suite("training")]
    split = route_split(routes, val_fraction)
    return [route for route in routes if split[route] == "train"][offset::every]


DAGGER_ROUTES = ",".join(dagger_routes())   # 21 routes
SHIPPED = REPO / "agents" / "weights"
COMMITTED_RESULTS = REPO / "docs" / "results"   # an evaluation committed as docs/results/JOB is done
PARKED = SHIPPED / "in_progress"                # unfinished training runs kept in git across machines
PARKED_RUNS = COMMITTED_RESULTS / "in_progress"  # unfinished evaluations' finished routes, likewise


def committed_weights(run: str, shipped: Path = SHIPPED) -> Path | None:
    """The committed best checkpoint of training run `run`, if a card of the shipped weights or of
    the candidates beside them names that run."""
    for card in sorted([*shipped.glob("*.json"), *(shipped / "candidates").glob("*.json")]):
        if Path(json.loads(card.read_text()).get("run", "")).name == run:
            weights = card.with_suffix(".safetensors")
            return weights if weights.exists() else None
    return None


@dataclass(frozen=True)
class Job:
    name: str
    argv: list[str]
    output: str          # the folder the job fills
    kind: str            # collect | train | evaluate
    committed: bool = True   # whether what git holds of it (weights, a result folder) counts as done

    def done(self, root: Path) -> bool:
        out = root / self.output
        if self.kind == "train":
            last = out / "last.json"
            finished = last.exists() and json.loads(last.read_text())["epoch"] >= int(BUDGET[1])
            return finished or (self.committed and committed_weights(self.name) is not None)
        if self.kind == "evaluate":
            folders = (out, COMMITTED_RESULTS / self.name) if self.committed else (out,)
            return any(all_routes_done(folder / "results.json") for folder in folders)
        return (out / "index.parquet").exists() and (out / "collect.json").exists()


@dataclass(frozen=True)
class Recipes:
    """The project's commands as jobs writing under `root`: the grid's and the pipeline's one home.
    `committed`: a run's weights may be the committed copy (the grid, across machines); the pipeline
    from an empty folder reads only what it trained itself (`committed=False`)."""
    root: Path
    committed: bool = True

    def weights(self, run: str) -> Path:
        """A run's best checkpoint: the local one once it exists, else the committed copy, else
        where the run will write it (the job before makes it)."""
        local = self.root / "checkpoints" / run / "best.safetensors"
        if local.exists() or not self.committed:
            return local
        return committed_weights(run) or local

    def collect(self, name: str, recovery: str, target: float = TARGET_MIN_DISTANCE, views: bool = False) -> Job:
        # `pin`: the contact model train_lamps_s0 was collected in (session 11), so that a re-collection
        # gives its frames again (benchmarks/data_manifest.py) and the 7.5 m A/B differs in the rule only
        return Job(name, ["collect", "--suite", "training", "--out", str(self.root / "data" / name), "--workers", "2",
                          "--seed", "0", "--recovery", recovery, "--target-min-distance", str(target),
                          "--contact-model", "pin", *(["--view-shift"] if views else []), "--resume", "--quiet"],
                   f"data/{name}", "collect", self.committed)

    def collect_dagger(self, name: str, driver: str, routes: str) -> Job:
        # DAgger (agents/training/dagger.py): the driver in the evaluation's world (the default contact
        # model), the expert labelling; no recovery bursts; the 4 m target rule of the driver's data
        return Job(name, ["collect", "--suite", "training", "--out", str(self.root / "data" / name), "--workers", "2",
                          "--seed", "0", "--recovery", "none", "--driver", str(self.weights(driver)), "--routes", routes,
                          "--target-min-distance", str(TARGET_MIN_DISTANCE), "--resume", "--quiet"],
                   f"data/{name}", "collect", self.committed)

    def train(self, name: str, model: str, seed: int, dataset: str = LAMPS_DATA, extra: tuple[str, ...] = ()) -> Job:
        return Job(name, ["train", "--model", model, "--preset", "compact", "--data", str(self.root / "data" / dataset),
                          "--out", str(self.root / "checkpoints" / name), *BUDGET, *LAYOUT, "--seed", str(seed), *extra,
                          "--resume"], f"checkpoints/{name}", "train", self.committed)

    def distill(self, name: str, regime: str, teacher: str, seed: int, dataset: str = LAMPS_DATA,
                extra: tuple[str, ...] = ()) -> Job:
        return Job(name, ["distill", "--teacher", str(self.weights(teacher)), "--preset", "compact",
                          "--data", str(self.root / "data" / dataset), "--out", str(self.root / "checkpoints" / name),
                          "--regime", regime, *BUDGET, *LAYOUT, "--seed", str(seed), *extra, "--resume"],
                   f"checkpoints/{name}", "train", self.committed)

    def evaluate(self, name: str, agent: str, checkpoint: str | None, seed: int, suite: str = "longest6-like",
                 extra: tuple[str, ...] = ()) -> Job:
        ckpt = ["--checkpoint", str(self.weights(checkpoint))] if checkpoint else []
        return Job(name, ["evaluate", "--agent", agent, *ckpt, "--suite", suite, "--seed", str(seed), *extra,
                          "--workers", "2", "--out", str(self.root / "runs" / name), "--resume", "--quiet"],
                   f"runs/{name}", "evaluate", self.committed)


def pipeline(root: Path, seed: int) -> list[Job]:
    """Issue 13's pipeline from an empty folder (collect -> teacher -> curriculum student, <= 3 h), the
    corrected-world recipe with training seed `seed`: the data without the shifted views (only a run
    with --view-shift reads them), and each stage done only by what this root holds, so committed
    weights of the same run's name neither skip a stage nor become the student's teacher."""
    make = Recipes(root, committed=False)
    return [make.collect(LAMPS_DATA, "perturb"),
            make.train(f"teacher_lamps_s{seed}", "transfuser", seed),
            make.distill(f"student_lamps_curriculum_s{seed}", "curriculum", f"teacher_lamps_s{seed}", seed)]


def jobs(root: Path) -> list[Job]:
    make = Recipes(root)
    collect, collect_dagger, train, distill, evaluate = (make.collect, make.collect_dagger, make.train,
                                                         make.distill, make.evaluate)
    data = root / "data"

    # the first shipped pair (shipped in agents/weights until session 31, now the candidates of its runs'
    # names) on longest6-like over the evaluation seeds: Table 4's learned rows for what `drivebench
    # evaluate --agent lightfuser` drove then (about 40 min each here), in the default `slide` contact
    # model (the `pin` runs of session 12 are docs/results/*_shipped_pin_l6_s0)
    grid = [evaluate(f"{agent}_shipped_l6_s{s}", agent, run, s) for s in EVAL_SEEDS for agent, run in FIRST_PAIR]
    # directional lamps and far signal heads (docs/world.md): the world the ego's camera sees changed,
    # so the data, the teacher and everything distilled from it are made again on it (4 m target rule)
    # (with its shifted views since session 29: the same frames, bit for bit, and each frame's view beside
    # them, which only a run with --view-shift reads; one collection serves both)
    grid += [collect(LAMPS_DATA, "perturb", TARGET_MIN_DISTANCE, views=True),
             train("teacher_lamps_s0", "transfuser", 0, LAMPS_DATA),
             evaluate("transfuser_lamps_mini_s0", "transfuser", "teacher_lamps_s0", 0, "mini"),
             distill("student_lamps_curriculum_s0", "curriculum", "teacher_lamps_s0", 0),
             evaluate("lightfuser_lamps_mini_s0", "lightfuser", "student_lamps_curriculum_s0", 0, "mini"),
             # the corrected-world pair on the benchmark at seed 0, the student's run first (the
             # teacher's is committed); its other evaluation seeds follow recovery off
             *(evaluate(f"{agent}_lamps_l6_s0", agent, ckpt, 0) for agent, ckpt in LAMPS_PAIR[::-1])]
    # what the issues still ask for, on the data just collected first (a session that has the data need
    # not collect it again, 37-53 min, for them): Table 5's other two regimes, then Section 8's
    # component ablation, the second training seed, and Table 4's other fusion baselines
    for regime in ARMS:
        grid += [distill(f"student_lamps_{regime}_s0", regime, "teacher_lamps_s0", 0),
                 evaluate(f"lightfuser_lamps_{regime}_l6_s0", "lightfuser", f"student_lamps_{regime}_s0", 0)]
    # session 22: the teacher steered by pure pursuit on its own plan instead of TransFuser's angle PID
    # (agents/driving/controller.py), against transfuser_lamps_l6_s0: how much of the wide turns is a
    # slow plan through a steering that weakens with the plan's speed, rather than the plan's shape
    grid += [evaluate("transfuser_lamps_pursuit_l6_s0", "transfuser", "teacher_lamps_s0", 0,
                      extra=("--agent-option", "steering=pursuit"))]
    # its control: the expert's own plan through the same pure pursuit (session 20: through TransFuser's
    # PID it scores DS 93.61 with no road exit), so that what pursuit does to a right plan is known
    grid += [evaluate("expert_waypoints_pursuit_l6_s0", "expert-waypoints", None, 0,
                      extra=("--agent-option", "steering=pursuit"))]
    # the corrected-world pair's evaluation seed 1 (Table 4 asks for three), before the next training run
    # (session 22): they need no data, so on a new machine they fill the session that would otherwise
    # collect and start a 90-min training run that its end cuts off (one collection per training run)
    grid += [evaluate(f"{agent}_lamps_l6_s1", agent, ckpt, 1) for agent, ckpt in LAMPS_PAIR]
    # session 23: the path-and-speed arm (`--plan path`, agents/models/path_plan.py; TransFuser++'s split),
    # against teacher_lamps_s0 with the same data, seed and budget: a path that does not shorten with the
    # plan's speed, steered by pursuit at the expert's lookahead, and a classified target speed
    grid += [evaluate("expert_path_l6_s0", "expert-waypoints", None, 0, extra=("--agent-option", "plan=path")),  # its control
             train("teacher_lamps_path_s0", "transfuser", 0, LAMPS_DATA, ("--plan", "path")),
             evaluate("transfuser_lamps_path_l6_s0", "transfuser", "teacher_lamps_path_s0", 0)]
    # session 24: the same weights with TransFuser++'s stop rule (the standing bin above 0.5 stops the
    # plan): open loop the expectation braked on 56 % of the frames where the expert stood (expert 87 %)
    grid += [evaluate("transfuser_lamps_path_stop_l6_s0", "transfuser", "teacher_lamps_path_s0", 0,
                      extra=("--agent-option", "brake_probability=0.5"))]
    # session 24: off its line a learned plan does not steer back (benchmarks/on_policy_plans.py). One DAgger
    # iteration: teacher_lamps_s0 drives a sixth of the training routes (21; a driver step costs about 2.7
    # expert steps here) with the expert labelling its states, and the teacher's recipe is trained again on
    # the expert's data plus these (same budget, seed and validation), against teacher_lamps_s0
    dagger_extra = ("--extra-data", str(data / DAGGER_DATA))
    grid += [collect_dagger(DAGGER_DATA, "teacher_lamps_s0", DAGGER_ROUTES),
             train("teacher_lamps_dagger_s0", "transfuser", 0, LAMPS_DATA, dagger_extra),
             evaluate("transfuser_lamps_dagger_l6_s0", "transfuser", "teacher_lamps_dagger_s0", 0)]
    # (after DAgger since session 24, whose on-policy analysis names recovery over the turns' share)
    # session 20: open loop the networks make 0.5-0.7 of the expert's lateral offset in turns (on training
    # frames too), and in closed loop they leave the road on the outside of turns; the expert's own plan
    # through the same controller leaves it nowhere. The teacher's recipe with a third of every epoch drawn
    # from turning frames (about 0.11 as driven), against teacher_lamps_s0
    grid += [train("teacher_lamps_turns_s0", "transfuser", 0, LAMPS_DATA, ("--turn-share", "0.33")),
             evaluate("transfuser_lamps_turns_l6_s0", "transfuser", "teacher_lamps_turns_s0", 0)]
    # session 26: the DAgger teacher raised DS at seed 0 (13.81 against 7.63) without separating from
    # teacher_lamps_s0 (paired interval [-13.92, 0.19]); its other evaluation seeds would. The second
    # DAgger iteration pre-registered in session 26 (every 6th route from the 3rd, `dagger_routes(offset=3)`)
    # is not in the grid: its condition, fewer road exits than 70, failed (72)
    grid += [evaluate(f"transfuser_lamps_dagger_l6_s{s}", "transfuser", "teacher_lamps_dagger_s0", s) for s in (1, 2)]
    # the pair's seed 2, behind the turn-share teacher: listed after a training run, it waits for that
    # session's collection and run rather than taking their place (next_job)
    grid += [evaluate(f"{agent}_lamps_l6_s2", agent, ckpt, 2) for agent, ckpt in LAMPS_PAIR]
    # session 29: label-corrected view shifts (agents/training/view_shift.py), the recovery data session 28's
    # on-policy replay asks for: teacher_lamps_s0's recipe, data, seed and budget, each training frame read
    # from its view beside the driven line with probability 0.5, against teacher_lamps_s0;
    # before the DAgger student: it needs no data but train_lamps_s0, so it fits the session that collects that
    grid += [train("teacher_lamps_views_s0", "transfuser", 0, LAMPS_DATA, ("--view-shift", "0.5")),
             evaluate("transfuser_lamps_views_l6_s0", "transfuser", "teacher_lamps_views_s0", 0)]
    # session 28: over seeds 0-2 the DAgger teacher is separated from teacher_lamps_s0 (DS 12.86 against
    # 7.17, paired interval on the difference [-12.51, -0.73]); as pre-registered, a curriculum student
    # distilled from it (the curriculum student's recipe, the DAgger frames added as its teacher had them)
    # goes before the second training seed
    grid += [distill("student_lamps_dagger_curriculum_s0", "curriculum", "teacher_lamps_dagger_s0", 0, LAMPS_DATA,
                     dagger_extra),
             evaluate("lightfuser_lamps_dagger_l6_s0", "lightfuser", "student_lamps_dagger_curriculum_s0", 0)]
    # its evaluation seeds 1 and 2, as pre-registered in session 29 (the 0.9 target is judged over three)
    grid += [evaluate(f"lightfuser_lamps_dagger_l6_s{s}", "lightfuser", "student_lamps_dagger_curriculum_s0", s)
             for s in (1, 2)]
    grid += [train("teacher_lamps_s1", "transfuser", 1, LAMPS_DATA),   # the second training seed
             distill("student_lamps_curriculum_s1", "curriculum", "teacher_lamps_s1", 1),
             evaluate("transfuser_lamps_t1_l6_s0", "transfuser", "teacher_lamps_s1", 0),
             evaluate("lightfuser_lamps_t1_l6_s0", "lightfuser", "student_lamps_curriculum_s1", 0)]
    # session 31: over seeds 0-2 the shipped pair ends about half its routes pushing against a building, pole
    # or barrier after a road exit on the right it never comes back from, and once beside its line its plan
    # leads 0.06-0.19 of the expert's way back (benchmarks/on_policy_plans.py): one DAgger iteration left
    # that as it was. A second iteration, the shipped teacher driving 21 other training routes (every 6th
    # from the 3rd), both DAgger folders beside the expert's frames; teacher_lamps_dagger_s0's recipe, seed
    # and budget, read against it at evaluation seed 0 as pre-registered in docs/results.md ("Analysis: session 31")
    dagger2_extra = ("--extra-data", str(data / DAGGER_DATA), str(data / DAGGER2_DATA))
    grid += [collect_dagger(DAGGER2_DATA, "teacher_lamps_dagger_s0", ",".join(dagger_routes(offset=3))),
             train("teacher_lamps_dagger2_s0", "transfuser", 0, LAMPS_DATA, dagger2_extra),
             evaluate("transfuser_lamps_dagger2_l6_s0", "transfuser", "teacher_lamps_dagger2_s0", 0)]
    # session 34: controller version 2 (agents/driving/controller.py): the creep's LiDAR safety box, which
    # never fired before, reads the world's points. Every run above but DAgger-2's drove version 1. The
    # shipped teacher (DAgger-2's registered baseline) and teacher_lamps_s0 (the two-target and disc arms')
    # at evaluation seed 0 again, the same networks, seeds and world: what the fix changes, and the
    # baselines those arms, which drive version 2, are read against (docs/results.md, "Analysis: session 34")
    # (session 35: behind the two-target arm's training, which reads train_lamps_s0: trained while that data
    # is on the machine, a run needs no second collection; an evaluation needs no data on any machine)
    shipped_pair = (("transfuser", "teacher_lamps_dagger_s0"), ("lightfuser", "student_lamps_dagger_curriculum_s0"))
    baselines_c2 = [evaluate("transfuser_lamps_dagger_c2_l6_s0", "transfuser", "teacher_lamps_dagger_s0", 0),
                    evaluate("transfuser_lamps_c2_l6_s0", "transfuser", "teacher_lamps_s0", 0)]
    # session 33: moved alone, the target point gives every network its way back (open-loop --by-input), and one
    # point cannot tell a shift from a turn; the line through it and the plan point before it gives a view's
    # shift within 0.1 m in 83 % of straight views (benchmarks/route_line.py). teacher_lamps_s0's recipe, data,
    # seed and budget with --target-points 2; before the disc arm (measured, where the disc is not), read as
    # pre-registered in docs/results.md ("Analysis: session 33")
    # session 35: DAgger-2 passed its registered bars and the amendment's (docs/results.md, "Analysis: session
    # 35"), so its curriculum student follows, distilled as the shipped student was (the DAgger frames added
    # as its teacher had them) while the three data folders it reads are on the machine, before the
    # evaluations that need none; its evaluations, the teacher's seeds 1-2 and the shipped pair's
    # controller-2 seeds decide which pair ships (pre-registered there)
    grid += [train("teacher_lamps_tp2_s0", "transfuser", 0, LAMPS_DATA, ("--target-points", "2")),
             distill("student_lamps_dagger2_curriculum_s0", "curriculum", "teacher_lamps_dagger2_s0", 0, LAMPS_DATA,
                     dagger2_extra),
             *baselines_c2,
             evaluate("transfuser_lamps_tp2_l6_s0", "transfuser", "teacher_lamps_tp2_s0", 0),
             *(evaluate(f"transfuser_lamps_dagger2_l6_s{s}", "transfuser", "teacher_lamps_dagger2_s0", s) for s in (1, 2)),
             evaluate("lightfuser_lamps_dagger2_l6_s0", "lightfuser", "student_lamps_dagger2_curriculum_s0", 0)]
    # session 32: the target point is the next route point at least 4 m ahead (median 20 m while moving, 28 %
    # beyond the BEV's 32 m) and TransFuser reads it only in the waypoint GRU. TransFuser's own option draws
    # it into the LiDAR BEV as a disc (a third channel, in every collected folder): teacher_lamps_s0's recipe,
    # data, seed and budget with --bev-channels 3, read as pre-registered in docs/results.md ("Analysis: session 32")
    # session 34: Table 4's Late and Geometric Fusion rows (issue 14 names them; unmeasured since the grid
    # began) go before the disc arm, each trained and driven at evaluation seed 0 first, seeds 1-2 after it
    fusion = ("latefusion", "geometricfusion")
    for model in fusion:
        grid += [train(f"{model}_lamps_s0", model, 0, LAMPS_DATA),
                 evaluate(f"{model}_lamps_l6_s0", model, f"{model}_lamps_s0", 0)]
    # the shipped student with controller 2, what `drivebench evaluate --agent lightfuser` drives now, beside
    # the fusion baselines that drive it (seed 0 here, the pair's seeds 1-2 below)
    grid += [evaluate("lightfuser_lamps_dagger_c2_l6_s0", "lightfuser", "student_lamps_dagger_curriculum_s0", 0)]
    # which pair ships: the DAgger-2 student's seeds 1-2 and the shipped pair's with controller 2, before the disc arm
    grid += [evaluate(f"lightfuser_lamps_dagger2_l6_s{s}", "lightfuser", "student_lamps_dagger2_curriculum_s0", s)
             for s in (1, 2)]
    grid += [evaluate(f"{agent}_lamps_dagger_c2_l6_s{s}", agent, run, s)
             for s in EVAL_SEEDS if s != 0 for agent, run in shipped_pair]
    # recovery data on/off (issue 13: the same recipe on data collected without the bursts, read against
    # teacher_lamps_s0 with controller 2); session 37: before the disc arm, since it is the one item issue 13
    # still names unmeasured, and the evaluations that wait on no training run go ahead of its collection
    grid += [collect(f"{LAMPS_DATA}_norecovery", "none", TARGET_MIN_DISTANCE),
             train("teacher_lamps_norecovery_s0", "transfuser", 0, f"{LAMPS_DATA}_norecovery"),
             evaluate("transfuser_lamps_norecovery_l6_s0", "transfuser", "teacher_lamps_norecovery_s0", 0)]
    # Table 4's fusion baselines at evaluation seeds 1-2 (issue 14 asks for three); session 39: before the
    # move-off and disc arms, which no issue names, so that what the issues ask for is measured first
    # session 42: the fusion rows are read over seeds 0-2 against teacher_lamps_s0 with controller 2 (registered
    # in docs/results.md, "Analysis: session 37"), which had seed 0 only: its seeds 1-2 with controller 2.
    # Session 44: seed by seed, the reference beside the fusion rows, so that a session that ends between two
    # seeds leaves every row of the read on the same seeds (the order decides no read)
    for s in EVAL_SEEDS[1:]:
        grid += [evaluate(f"{model}_lamps_l6_s{s}", model, f"{model}_lamps_s0", s) for model in fusion]
        grid += [evaluate(f"transfuser_lamps_c2_l6_s{s}", "transfuser", "teacher_lamps_s0", s)]
    # session 42: the pipeline from an empty folder in one go on quiet cores (issue 13's 3 hours, the teacher's
    # and the student's 60 minutes: until now only a sum of stages run in different sessions), as a third
    # training seed of the corrected-world pair (the spread training seeds make: issue 14), each driven at
    # evaluation seed 0 with controller 2 beside teacher_lamps_s0's 8.95 and seed 1's pair
    grid += [train("teacher_lamps_s2", "transfuser", 2, LAMPS_DATA),
             distill("student_lamps_curriculum_s2", "curriculum", "teacher_lamps_s2", 2),
             evaluate("transfuser_lamps_t2_l6_s0", "transfuser", "teacher_lamps_s2", 0),
             evaluate("lightfuser_lamps_t2_l6_s0", "lightfuser", "student_lamps_curriculum_s2", 0)]
    # ... and the second training seed's pair with controller 2 (driven with controller 1 in session 33), so that
    # the three training seeds are read through the same controller at the same evaluation seed
    grid += [evaluate("transfuser_lamps_t1_c2_l6_s0", "transfuser", "teacher_lamps_s1", 0),
             evaluate("lightfuser_lamps_t1_c2_l6_s0", "lightfuser", "student_lamps_curriculum_s1", 0)]
    # session 45: the first training seed's student with controller 2 (driven with controller 1 in session 16;
    # its teacher's controller-2 run is transfuser_lamps_c2_l6_s0), so both networks' three training seeds are
    # read through one controller
    grid += [evaluate("lightfuser_lamps_c2_l6_s0", "lightfuser", "student_lamps_curriculum_s0", 0)]
    # session 39: vehicle collisions cost the learned drivers the most score (benchmarks/infraction_costs.py),
    # most of them out of the ego's lane, at 3.1-3.3 a moving minute left of its route against 0.07-0.13 on it
    # (benchmarks/side_of_route.py); on-policy labels are what took vehicle collisions down 3-4x before
    # (DAgger-1). A third DAgger iteration: DAgger-2's teacher driving 21 other training routes (every 6th from
    # the 1st), the three DAgger folders beside the expert's frames, the same recipe, seed and budget, read
    # against DAgger-2 at evaluation seed 0 as pre-registered in docs/results.md ("Analysis: session 39"),
    # after what the issues ask for and before the move-off and disc arms
    dagger3_extra = ("--extra-data", str(data / DAGGER_DATA), str(data / DAGGER2_DATA), str(data / DAGGER3_DATA))
    grid += [collect_dagger(DAGGER3_DATA, "teacher_lamps_dagger2_s0", ",".join(dagger_routes(offset=1))),
             train("teacher_lamps_dagger3_s0", "transfuser", 0, LAMPS_DATA, dagger3_extra),
             evaluate("transfuser_lamps_dagger3_l6_s0", "transfuser", "teacher_lamps_dagger3_s0", 0)]
    # session 38: the networks brake on 0.20-0.31 of the expert's move-offs (benchmarks/red_lamps.py; about 1 %
    # of the frames), stand through green lights, and the stuck creep then makes a third to over half of their
    # red-light infractions (benchmarks/light_crossings.py): teacher_lamps_s0's recipe, data, seed and budget
    # with --move-off-share 0.05, read as pre-registered in docs/results.md ("Analysis: session 38"); before
    # the disc arm, since it answers a cause measured in closed loop
    grid += [train("teacher_lamps_moveoff_s0", "transfuser", 0, LAMPS_DATA, ("--move-off-share", "0.05")),
             evaluate("transfuser_lamps_moveoff_l6_s0", "transfuser", "teacher_lamps_moveoff_s0", 0)]
    grid += [train("teacher_lamps_disc_s0", "transfuser", 0, LAMPS_DATA, ("--bev-channels", "3")),
             evaluate("transfuser_lamps_disc_l6_s0", "transfuser", "teacher_lamps_disc_s0", 0)]
    # the target rule on its own (session 12: both 4 m networks drove worse than the 7.5 m one, with the
    # world and plan also differing in one pair): the same world, plan and recipe with the 7.5 m rule
    grid += [collect(f"{LAMPS_DATA}_target75", "perturb", 7.5),
             train("teacher_lamps75_s0", "transfuser", 0, f"{LAMPS_DATA}_target75"),
             evaluate("transfuser_lamps75_mini_s0", "transfuser", "teacher_lamps75_s0", 0, "mini")]
    return grid


def committed_manifests(name: str, folder: Path = REPO / "docs" / "data") -> list[Path]:
    """The committed manifests of a collection: NAME.csv and one NAME.LABEL.csv per other machine's
    re-collection that runs trained on (each CPU's float rounding drives a few routes otherwise)."""
    return sorted(p for p in folder.glob(f"{name}*.csv") if p.name == f"{name}.csv" or p.name.startswith(f"{name}."))


def resume_files(run: Path) -> tuple[dict, list[Path]]:
    """What a training run needs to resume from its newest epoch: its last.json (read once, as a
    dict), and the weights and optimizer state that names, the best checkpoint and the loss logs
    (not the older epochs' weights)."""
    last = json.loads((run / "last.json").read_text())
    files = [run / last["weights"], run / last["optimizer"]]
    return last, files + [f for f in (run / "best.safetensors", run / "epochs.csv", run / "steps.csv") if f.exists()]


def copy_run(run: Path, dest: Path, tries: int = 3) -> tuple[int, int]:
    """Copy a run's resume files into `dest`, whole or not at all (a temporary folder, then renamed),
    while the run may still be training: between reading its last.json and copying, the trainer may
    finish an epoch and delete the optimizer state named there, so read again and retry. The
    last.json written is the one read, so it names the files copied. Returns (epoch, bytes)."""
    for attempt in range(tries):
        tmp = dest.with_name(dest.name + ".tmp")
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.mkdir(parents=True)
        try:
            last, files = resume_files(run)
            for f in files:
                shutil.copy2(f, tmp / f.name)
        except FileNotFoundError:
            if attempt == tries - 1:
                raise
            time.sleep(1.0)
            continue
        (tmp / "last.json").write_text(json.dumps(last, indent=1))
        shutil.rmtree(dest, ignore_errors=True)
        tmp.rename(dest)
        return last["epoch"], sum(f.stat().st_size for f in files)
    raise AssertionError("unreachable")


def copy_evaluation(run: Path, dest: Path) -> int:
    """Copy an evaluation's run.json and its finished routes (record and trace each) into `dest`,
    whole or not at all, while it may still be driving: the records first, then only their traces
    (a route's trace is flushed while it drives, its record written when it ends), and a record
    whose trace is not there is left out, so that route drives again on resume. Returns the routes."""
    tmp = dest.with_name(dest.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    (tmp / "records").mkdir(parents=True)
    (tmp / "traces").mkdir()
    shutil.copy2(run / "run.json", tmp / "run.json")
    for record in sorted((run / "records").glob("*.json")):
        shutil.copy2(record, tmp / "records" / record.name)
    kept = 0
    for record in sorted((tmp / "records").glob("*.json")):
        trace = run / "traces" / f"{record.stem}.npz"
        if trace.exists():
            shutil.copy2(trace, tmp / "traces" / trace.name)
            kept += 1
        else:
            record.unlink()
    shutil.rmtree(dest, ignore_errors=True)
    tmp.rename(dest)
    return kept


def park(todo: list[Job], root: Path, parked: Path = PARKED, parked_runs: Path = PARKED_RUNS) -> list[str]:
    """Keep each unfinished training run's resume files under `parked/RUN`, and each unfinished
    evaluation's finished routes under `parked_runs/JOB` (to be committed), and drop the parked
    copy of a job that has finished since. Returns what it did, a line each."""
    done = []
    for job in (j for j in todo if j.kind in ("train", "evaluate")):
        run, kept = root / job.output, (parked if job.kind == "train" else parked_runs) / job.name
        if job.done(root):
            if kept.exists():
                shutil.rmtree(kept)
                done.append(f"{job.name}: finished, its parked copy removed")
        elif job.kind == "train" and (run / "last.json").exists():
            epoch, size = copy_run(run, kept)
            done.append(f"{job.name}: epoch {epoch} parked in {kept} ({size / 1e6:.1f} MB)")
        elif job.kind == "evaluate" and any((run / "records").glob("*.json")):
            routes = copy_evaluation(run, kept)
            size = sum(f.stat().st_size for f in kept.rglob("*") if f.is_file())
            done.append(f"{job.name}: {routes} finished routes parked in {kept} ({size / 1e6:.1f} MB)")
    return done


def unpark(job: Job, root: Path, parked: Path = PARKED, parked_runs: Path = PARKED_RUNS) -> bool:
    """Put a parked run back where its job writes, unless that folder already holds a run (a run on
    this machine is newer than any parked copy of it). An evaluation resumes on the parked routes'
    records; the routes it drives here run on this machine's CPU (one route's outcome does not
    depend on another's, as with seeds run in different sessions)."""
    run = root / job.output
    if job.kind == "train":
        kept = parked / job.name
        if not (kept / "last.json").exists() or (run / "last.json").exists():
            return False
        run.parent.mkdir(parents=True, exist_ok=True)
        copy_run(kept, run)                 # what a run without a finished epoch wrote is replaced
        return True
    kept = parked_runs / job.name
    if job.kind != "evaluate" or not (kept / "run.json").exists() or any((run / "records").glob("*.json")):
        return False
    shutil.rmtree(run, ignore_errors=True)
    shutil.copytree(kept, run)
    return True


def ready(job: Job) -> bool:
    """Whether every checkpoint an evaluation reads is there (committed, or trained on this machine)."""
    argv = job.argv
    return all(Path(argv[i + 1]).exists() for i, a in enumerate(argv) if a == "--checkpoint")


def next_job(todo: list[Job], root: Path) -> Job | None:
    """The first unfinished job in the grid's order, skipping a collection no later job needs or one
    `deferred` behind a training run that does not read it. When that
    is a collection, the evaluations listed after it, before the next unfinished training run, whose
    weights are already here go first: they need no data, and an evaluation cannot be parked, so one left
    behind a 40-60 min collection and a training run is the one a session's end cuts off."""
    pending = [(i, j) for i, j in enumerate(todo) if not j.done(root)]
    pending = [(i, j) for i, j in pending if j.kind != "collect" or needed_later(j, todo[i + 1:], root)]
    pending = [(i, j) for i, j in pending if j.kind != "collect" or not deferred(j, todo[i + 1:], root)]
    if not pending:
        return None
    first = pending[0][1]
    if first.kind == "collect":
        for _, j in pending[1:]:
            if j.kind == "train":
                break
            if j.kind == "evaluate" and ready(j):
                return j
    return first


def deferred(collect: Job, later: list[Job], root: Path) -> bool:
    """Whether an unfinished training run that does not read this data comes before the first job that
    does: the data waits for it, so that a collection listed early for a run far down the grid (a DAgger
    folder a later recipe reads again) is not made on a machine that will not live to that run."""
    folder = str(root / collect.output)
    for job in later:
        if job.done(root):
            continue
        if folder in job.argv:
            return False
        if job.kind == "train":
            return True
    return False


def needed_later(collect: Job, later: list[Job], root: Path) -> bool:
    """Whether an unfinished job reads this data (on a new machine the data of finished runs is gone,
    and collecting it again only for them would cost the grid its longest step for nothing)."""
    folder = str(root / collect.output)
    return any(folder in job.argv and not job.done(root) for job in later)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--root", type=Path, default=REPO, help="where data/, checkpoints/ and runs/ live")
    p.add_argument("--only", default=None, help="comma-separated job names")
    p.add_argument("--pipeline", type=int, default=None, metavar="SEED",
                   help="instead of the grid, the pipeline from an empty folder (collect -> teacher -> curriculum "
                        "student) with training seed SEED, each stage timed; issue 13's 3 h (docs/training.md)")
    p.add_argument("--list", action="store_true", help="print the jobs and whether each is done")
    p.add_argument("--park", action="store_true",
                   help=f"copy each unfinished training run's resume files into {PARKED.relative_to(REPO)}/RUN, and "
                        f"each unfinished evaluation's finished routes into {PARKED_RUNS.relative_to(REPO)}/JOB, to commit")
    args = p.parse_args()
    root = args.root.resolve()
    todo = jobs(root) if args.pipeline is None else pipeline(root, args.pipeline)
    if args.only:
        names = set(args.only.split(","))
        todo = [j for j in todo if j.name in names]
    if args.list:
        for j in todo:
            print(f"{'done' if j.done(root) else 'todo':4}  {j.name:32} drivebench {' '.join(j.argv)}")
        return
    if args.park:
        for line in park(todo, root) or ["no training run or evaluation to park"]:
            print(line)
        print(f"commit them: git add {PARKED.relative_to(REPO)} {PARKED_RUNS.relative_to(REPO)}")
        return
    logs = root / "runs" / "grid_logs"
    logs.mkdir(parents=True, exist_ok=True)
    began = time.time()
    while (j := next_job(todo, root)) is not None:
        start = time.time()
        if unpark(j, root):
            kept = (PARKED if j.kind == "train" else PARKED_RUNS) / j.name
            print(f"{time.strftime('%H:%M:%S')} {j.name}: resumes from its parked copy in {kept}", flush=True)
        print(f"{time.strftime('%H:%M:%S')} start {j.name}", flush=True)
        with (logs / f"{j.name}.log").open("a") as log:
            rc = subprocess.call([sys.executable, "-m", "drivebench.cli", *j.argv], cwd=REPO, stdout=log,
                                 stderr=subprocess.STDOUT)
        print(f"{time.strftime('%H:%M:%S')} {j.name}: exit {rc} after {(time.time() - start) / 60:.1f} min",
              flush=True)
        if rc != 0:
            sys.exit(f"{j.name} failed (exit {rc}); its log: {logs / f'{j.name}.log'}")
        if j.kind == "collect":                         # the same frames as the runs trained on before?
            for manifest in committed_manifests(j.name):
                print(f"against {manifest.relative_to(REPO)}:", flush=True)
                subprocess.call([sys.executable, str(REPO / "benchmarks" / "data_manifest.py"),
                                 str(root / j.output), "--check", str(manifest)], cwd=REPO,
                                env={**os.environ, "PYTHONPATH": str(REPO)})   # this checkout's code, as the jobs'
    print(f"{time.strftime('%H:%M:%S')} nothing left to run; this call ran {(time.time() - began) / 60:.1f} min",
          flush=True)


if __name__ == "__main__":
    main()
