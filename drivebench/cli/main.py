"""`drivebench` command line: each subcommand parses its arguments and dispatches."""
from __future__ import annotations

import argparse
import shlex
import sys
import time
from pathlib import Path

from drivebench.cli.training_flags import add_distill_flags, add_training_flags, training_settings
from drivebench.world.contact_models import CONTACT_MODELS, DEFAULT_CONTACT_MODEL
from drivebench.world.ego import DEFAULT_EGO_MODEL, EGO_MODELS


def _town(args: argparse.Namespace) -> int:
    from drivebench.render.town_map import draw_town, save_png
    from drivebench.world.towns import load_town
    town = load_town(args.name)
    img, _ = draw_town(town, scale=args.scale)
    save_png(args.png, img)
    print(f"{town.name}: {len(town.lanes)} lanes, {len(town.junctions)} junctions, {len(town.lights)} lights, "
          f"{len(town.stop_signs)} stop signs, {len(town.crosswalks)} crosswalks -> {args.png}")
    return 0


def _routes(args: argparse.Namespace) -> int:
    from drivebench.reports.route_table import route_table
    from drivebench.routing.scenario_file import read_scenarios
    from drivebench.routing.suites import load_suite, scenario_file, select_routes
    routes = select_routes(load_suite(args.suite), args.routes, source=args.suite)
    path = scenario_file(args.scenarios, args.suite)
    triggers = read_scenarios(path) if path else None
    table = route_table(routes, triggers, args.seed)
    print(table.to_string(index=False))
    print(f"\n{len(table)} routes, {table.length_m.sum() / 1000:.1f} km, "
          f"mean {table.length_m.mean():.0f} m (min {table.length_m.min():.0f}, max {table.length_m.max():.0f})")
    if triggers is not None:
        print(f"scenarios ({path}, seed {args.seed}): {int(table.scenarios.sum())} on {len(table)} routes, "
              f"{table.scenarios.sum() / (table.length_m.sum() / 1000):.1f} per km")
    return 0


def _evaluate(args: argparse.Namespace) -> int:
    from drivebench.reports.tables import load_run, per_route_text, summary_text
    from drivebench.runner.evaluate import RunConfig, evaluate
    cfg = RunConfig(agent=args.agent, suite=args.suite, routes=args.routes, repetitions=args.repetitions,
                    seed=args.seed, workers=args.workers, shard=args.shard, out=args.out, resume=args.resume,
                    video=args.video, checkpoint=args.checkpoint, agent_options=tuple(args.agent_option),
                    penalties=args.penalties, scenarios=args.scenarios,
                    traffic=args.traffic, contact_model=args.contact_model, ego_model=args.ego_model,
                    step_timeout=args.step_timeout,
                    startup_timeout=args.startup_timeout, retries=args.retries,
                    executor=args.executor, address=args.address)
    try:
        evaluate(cfg, progress=not args.quiet)
    except KeyboardInterrupt:
        saved = len(list(Path(args.out, "records").glob("*.json")))
        again = shlex.join(["drivebench", *(args.argv or sys.argv[1:])])
        again += "" if args.resume else " --resume"
        print(f"\ninterrupted: {saved} finished route(s) are saved in {args.out}; continue with:\n  {again}",
              file=sys.stderr)
        return 130
    results, run, records = load_run(args.out)
    print(per_route_text(records))
    print(summary_text(results, run, records))
    if cfg.scenarios != "none":
        from drivebench.reports.scenario_table import scenario_text
        print(scenario_text(records))
    print(f"results: {args.out}/results.json, {args.out}/routes.csv, traces in {args.out}/traces/")
    return 0


def _collect(args: argparse.Namespace) -> int:
    from agents.training.collect import CollectConfig, collect
    cfg = CollectConfig(suite=args.suite, out=args.out, preset=args.preset, workers=args.workers, hz=args.hz,
                        resume=args.resume, routes=args.routes, seed=args.seed, recovery=args.recovery,
                        scenarios=args.scenarios, traffic=args.traffic, contact_model=args.contact_model,
                        ego_model=args.ego_model, executor=args.executor,
                        address=args.address, target_min_distance=args.target_min_distance,
                        target_plan=args.target_plan, driver=args.driver, takeover=args.takeover,
                        view_shift=args.view_shift)
    try:
        totals = collect(cfg, progress=not args.quiet)
    except KeyboardInterrupt:
        again = shlex.join(["drivebench", *(args.argv or sys.argv[1:])]) + ("" if args.resume else " --resume")
        print(f"\ninterrupted: finished routes are saved in {args.out}; continue with:\n  {again}", file=sys.stderr)
        return 130
    print(f"{totals['routes']} routes, {totals['frames']} frames, {totals['hours']:.2f} h driven, "
          f"{totals['gigabytes']:.3f} GB in {totals['out']} (index: {totals['out']}/index.parquet)")
    return 0


def _epoch_printer():
    """Training progress: a line per finished epoch, and one every 10 s within an epoch."""
    last = [0.0]

    def progress(text: str) -> None:
        now = time.monotonic()
        if ": train" in text or now - last[0] > 10:
            print(text, flush=True)
            last[0] = now
    return progress


def _train(args: argparse.Namespace) -> int:
    from agents.training.train import TrainConfig, train
    cfg = TrainConfig(**training_settings(args))
    result = train(cfg, _epoch_printer())
    print(f"trained {result['epochs']} epochs; best validation waypoint loss {result['best_val_waypoints']:.4f}; "
          f"checkpoints and loss logs in {result['out']}")
    return 0


def _distill(args: argparse.Namespace) -> int:
    from agents.training.distill import DistillConfig, distill
    cfg = DistillConfig(**training_settings(args), teacher=args.teacher, regime=args.regime)
    result = distill(cfg, _epoch_printer())
    print(f"distilled {result['epochs']} epochs ({args.regime}); best validation waypoint loss "
          f"{result['best_val_waypoints']:.4f}; checkpoints and loss logs in {result['out']}")
    return 0


def _open_loop(args: argparse.Namespace) -> int:
    from agents.training.open_loop import OpenLoopConfig, open_loop
    from drivebench.scoring.records import write_csv_atomic
    table = open_loop(args.checkpoints, OpenLoopConfig(args.data, args.split, args.frames, args.seed,
                                                          brake_probability=args.brake_probability, views=args.views,
                                                          by_input=args.by_input))
    if args.views:
        print("Recovery on shifted views of straight driving: the plan's lateral offset 1 s ahead toward the driven "
              "line against the label's (gain: network / label; 0: the offset ignored):")
    else:
        print("The networks' last waypoint against the expert's, by what the expert did (gain: network / expert, "
              "signed toward the turn; curvature does not shrink with a slower plan):")
    print(table.to_string(index=False))
    if args.csv:
        write_csv_atomic(args.csv, table)
        print(f"wrote {args.csv}")
    return 0


def _plot_training(args: argparse.Namespace) -> int:
    from agents.training.figures import plot_training
    print(f"wrote {plot_training(args.runs, args.out)}")
    return 0


def _report(args: argparse.Namespace) -> int:
    from drivebench.reports.tables import load_run, per_route_text, summary_text
    from drivebench.reports.scenario_table import scenario_text
    from drivebench.reports.road_exit import road_exit_frame, road_exit_text
    from drivebench.reports.collision import collision_frame, collision_text, lane_time_frame, off_route_text
    from drivebench.reports.route_end import route_end_frame, route_end_text
    from drivebench.scoring.records import write_csv_atomic
    results, run, records = load_run(args.results)
    print(per_route_text(records))
    print(summary_text(results, run, records))
    if any(r.scenarios for r in records):
        print(scenario_text(records))
    folder = Path(args.results).parent if Path(args.results).is_file() else Path(args.results)
    hits = collision_frame(folder, run, records)
    lane_time = lane_time_frame(folder, run, records) if args.lane_time or not hits.empty else None
    for frame, text, csv in ((route_end_frame(folder, records), route_end_text, args.route_ends),
                             (road_exit_frame(folder, run, records), road_exit_text, args.road_exits),
                             (hits, collision_text, args.collisions), (lane_time, None, args.lane_time)):
        if frame is None:
            continue
        if text and not frame.empty:
            print(text(frame))
        if csv:                  # written even when empty: its header says "none" rather than nothing
            write_csv_atomic(csv, frame)
            print(f"wrote {csv}")
    if not hits.empty:
        print(off_route_text(hits, lane_time))
    if args.png:
        from drivebench.reports.plots import write_plots, write_scenario_plot
        for path in write_plots(records, args.png) + [write_scenario_plot(records, args.png)]:
            if path is not None:
                print(f"wrote {path}")
    return 0


def _compare(args: argparse.Namespace) -> int:
    from drivebench.reports.compare import compare
    print(compare(args.results, args.png))
    return 0


def _regress(args: argparse.Namespace) -> int:
    from drivebench.reports.regress import regress
    result = regress(args.baseline, args.results, args.max_ds_drop, args.max_route_drop, args.allow_missing,
                     args.noise, args.noise_alpha, args.max_rc_drop)
    print(result.report)
    return 0 if result.ok else 1


def _rescore(args: argparse.Namespace) -> int:
    from drivebench.reports.tables import load_run, summary_text
    from drivebench.runner.rescore import rescore
    rescore(args.results, args.out, args.penalties)
    print(summary_text(*load_run(args.out)))
    print(f"re-scored: {args.out}")
    return 0


def _merge(args: argparse.Namespace) -> int:
    from drivebench.reports.tables import load_run, summary_text
    from drivebench.runner.merge import merge
    merge(args.out, args.folders)
    print(summary_text(*load_run(args.out)))
    return 0


def _profile(args: argparse.Namespace) -> int:
    import os
    os.environ.setdefault("KINETO_LOG_LEVEL", "5")  # keep the CPU memory profiler quiet
    import torch
    from agents.models.builders import build_model
    from agents.profiling import format_onnx, format_table, profile_models
    if args.threads:
        torch.set_num_threads(args.threads)
    elif args.device == "cpu":  # one core: per-core figures, IQRs of ~3 % instead of ~20 % on two threads here
        torch.set_num_threads(1)
    names = (args.models.split(",") if args.models else
             ["transfuser", "lightfuser"] if args.compare else [args.model])
    models = []
    for name in names:
        torch.manual_seed(0)
        models.append((name, build_model(name, args.preset)))
    profiles = profile_models(models, args.preset, args.device, args.runs, heads=args.heads)
    onnx = {}
    if args.onnx:  # the runtime the learned agents drive with (agents/driving/runtime.py), same threads
        from agents.export import profile_onnx
        onnx = profile_onnx(names, args.preset, args.runs, heads=args.heads, threads=torch.get_num_threads())
    print(f"preset {args.preset}, device {args.device}, heads {args.heads}, {args.runs} runs after warm-up, batch 1, "
          f"torch {torch.__version__}, {torch.get_num_threads()} threads")
    print(format_table(profiles))
    if onnx:
        print(format_onnx(onnx))
    if args.json:
        from dataclasses import asdict
        from drivebench.scoring.records import write_json_atomic
        write_json_atomic(args.json, {"profiles": [dict(asdict(p), onnx_ms=onnx.get(p.model)) for p in profiles]})
    return 0


def _export(args: argparse.Namespace) -> int:
    from agents.export import export_onnx
    report = export_onnx(args.model, args.preset, args.onnx, heads=args.heads)
    print(report)
    return 0


def _render(args: argparse.Namespace) -> int:
    from drivebench.cli.render_sensors import render_route
    for path in render_route(args.suite, args.route, args.step, args.out, args.seed):
        print(f"wrote {path}")
    return 0


def agent_option(text: str) -> tuple[str, str]:
    """--agent-option KEY=VALUE -> (KEY, VALUE)."""
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"{text!r}: expected KEY=VALUE, e.g. runtime=torch")
    return key, value


def _add_heads(p: argparse.ArgumentParser) -> None:
    p.add_argument("--heads", default="driving", choices=("driving", "all"),
                   help="driving: the inference pipeline (waypoints + detection); all: with the auxiliary decoders")


def _add_executor(p: argparse.ArgumentParser) -> None:
    """The flags `evaluate` and `collect` share: where the routes run."""
    p.add_argument("--executor", default="local", choices=("local", "ray"),
                   help="local (default): one process per route | ray: one Ray task per route (pip install -e '.[ray]')")
    p.add_argument("--address", default=None,
                   help="--executor ray: the cluster to join (e.g. ray://head:10001 or auto); default a local Ray "
                        "with --workers CPUs")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="drivebench", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("town", help="draw a town top-down to a PNG")
    p.add_argument("name", help="Town01 .. Town06")
    p.add_argument("--png", required=True, help="output PNG path")
    p.add_argument("--scale", type=float, default=None, help="pixels per metre (default: fit 2400 px)")
    p.set_defaults(run=_town)

    p = sub.add_parser("routes", help="list the routes of a suite")
    p.add_argument("--suite", default="longest6-like", help="longest6-like | mini | training | PATH.xml")
    p.add_argument("--routes", default=None, help="route ids, e.g. 0,3-5")
    p.add_argument("--scenarios", default="suite",
                   help="scenario file: suite (the suite's own), none, or a leaderboard-1.0 scenario JSON path")
    p.add_argument("--seed", type=int, default=0, help="seed of the per-position scenario draw")
    p.set_defaults(run=_routes)

    p = sub.add_parser("evaluate", help="drive a suite with an agent and score it like the CARLA leaderboard")
    p.add_argument("--agent", required=True, help="registered name (expert, ...) or package.module:Class")
    p.add_argument("--suite", default="longest6-like", help="longest6-like | mini | training | PATH.xml")
    p.add_argument("--routes", default=None, help="route ids, e.g. 0,3-5 (default: all)")
    p.add_argument("--repetitions", type=int, default=1, help="runs of every route, each with its own seed")
    p.add_argument("--seed", type=int, default=0, help="base seed; per-route seeds derive from it")
    p.add_argument("--workers", type=int, default=1, help="routes run in parallel (one process each)")
    p.add_argument("--shard", default=None, help="i/n: run every n-th job starting at i (merge with `merge`)")
    p.add_argument("--out", default="runs/latest", help="results folder")
    p.add_argument("--resume", action="store_true", help="skip finished routes of the run in --out")
    p.add_argument("--video", action="store_true", help="write an MP4 per route")
    p.add_argument("--checkpoint", default=None, help="model weights for learned agents")
    p.add_argument("--agent-option", type=agent_option, action="append", default=[], metavar="KEY=VALUE",
                   help="passed to the agent's setup, e.g. runtime=torch for a learned agent (repeatable)")
    p.add_argument("--penalties", default="longest6", help="penalty preset: longest6 | leaderboard-1.0")
    p.add_argument("--scenarios", default="suite",
                   help="suite (default: the suite's scenario file) | none | PATH.json (leaderboard 1.0)")
    p.add_argument("--traffic", default="carla", choices=("carla", "orderly"),
                   help="NPC behaviour: carla (default: finite reaction, cut-ins, denser) | orderly (docs/world.md)")
    p.add_argument("--contact-model", default=DEFAULT_CONTACT_MODEL, choices=CONTACT_MODELS,
                   help=f"the ego against what it touches (default {DEFAULT_CONTACT_MODEL}): pin (held while in "
                        "contact) | slide (impact once, then slides along it; docs/world.md)")
    p.add_argument("--ego-model", default=DEFAULT_EGO_MODEL, choices=tuple(EGO_MODELS),
                   help=f"how far a steer command turns the ego (default {DEFAULT_EGO_MODEL}): bicycle (35 degree "
                        "wheel lock) | carla-fit (CARLA's vehicle as World on Rails fitted it; docs/world.md)")
    p.add_argument("--step-timeout", type=float, default=120.0, help="[s] watchdog for a hung agent")
    p.add_argument("--startup-timeout", type=float, default=600.0,
                   help="[s] watchdog before a worker's first message (imports and weights on a loaded machine)")
    p.add_argument("--retries", type=int, default=2, help="re-runs of a route whose worker died")
    _add_executor(p)
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=_evaluate)

    p = sub.add_parser("collect", help="drive a suite with the expert and save sensor frames with labels")
    p.add_argument("--suite", default="training", help="training | longest6-like | mini | PATH.xml")
    p.add_argument("--out", required=True, help="dataset folder, e.g. data/NAME")
    p.add_argument("--preset", default="compact", help="model preset whose input sizes the sensors use")
    p.add_argument("--workers", type=int, default=1, help="routes collected in parallel (one process each)")
    p.add_argument("--hz", type=float, default=2.0, help="kept frames per second of driving")
    p.add_argument("--resume", action="store_true", help="skip routes already in --out")
    p.add_argument("--routes", default=None, help="route ids, e.g. 0,3-5 (default: all)")
    p.add_argument("--seed", type=int, default=0, help="base seed; per-route world seeds derive from it")
    p.add_argument("--recovery", default="perturb", choices=("perturb", "none"),
                   help="perturb (default): steering-noise bursts, frames after them show the expert recovering")
    p.add_argument("--scenarios", default="suite", help="suite (default) | none | PATH.json")
    p.add_argument("--traffic", default="carla", choices=("carla", "orderly"))
    p.add_argument("--contact-model", default=DEFAULT_CONTACT_MODEL, choices=CONTACT_MODELS,
                   help="the ego against what it touches (as evaluate's)")
    p.add_argument("--ego-model", default=DEFAULT_EGO_MODEL, choices=tuple(EGO_MODELS),
                   help="how far a steer command turns the ego (as evaluate's)")
    p.add_argument("--target-min-distance", type=float, default=4.0,  # env.TARGET_MIN_DISTANCE (lazy imports)
                   help="[m] route points closer are skipped for the target point (7.5: data before the option)")
    p.add_argument("--driver", default=None,
                   help="DAgger: this learned agent's checkpoint drives and the expert labels each frame with its plan "
                        "(with --recovery none; agents/training/dagger.py)")
    p.add_argument("--takeover", type=float, default=2.5,
                   help="[m] with --driver: the expert drives where the ego is farther than this from its route")
    p.add_argument("--target-plan", default="leaderboard", choices=("leaderboard", "route"),
                   help="the points targets are taken from: the leaderboard's global plan (default) or the route "
                        "file's waypoints (data before the option)")
    p.add_argument("--view-shift", action="store_true",
                   help="also keep each frame's view from a pose up to 1.5 m aside and 10 degrees turned, its labels "
                        "seen from there (recovery data; agents/training/view_shift.py)")
    _add_executor(p)
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=_collect)

    p = sub.add_parser("train", help="supervised multi-task training on a collected folder")
    add_training_flags(p, "transfuser")
    p.set_defaults(run=_train)

    p = sub.add_parser("distill", help="distil a student from a trained teacher (curriculum KD, Eq. 1-3)")
    add_distill_flags(p)
    p.set_defaults(run=_distill)

    p = sub.add_parser("open-loop", help="networks' waypoints against the expert's, per kind of frame (turning, straight)")
    p.add_argument("checkpoints", nargs="+", help="weights (.safetensors) to compare on the same frames")
    p.add_argument("--data", required=True, help="a collected folder (`drivebench collect --out`)")
    p.add_argument("--split", default="val", choices=("val", "train", "all"), help="route-wise split, as training's")
    p.add_argument("--frames", type=int, default=1000, help="at most this many frames of each kind")
    p.add_argument("--seed", type=int, default=0, help="which frames are drawn")
    p.add_argument("--brake-probability", type=float, default=1.0,
                   help="a path plan's stop rule, as --agent-option brake_probability (1.0: the expectation)")
    p.add_argument("--views", action="store_true",
                   help="read the frames' shifted views (a folder from collect --view-shift): the recovery table")
    p.add_argument("--by-input", action="store_true",
                   help="with --views: also the gain from the view's sensors alone (the driven frame's target point) "
                        "and from its target point alone (the driven frame's sensors)")
    p.add_argument("--csv", default=None, help="also write the table to this CSV")
    p.set_defaults(run=_open_loop)

    p = sub.add_parser("plot-training", help="Figure 5 and every loss term from training/distillation logs")
    p.add_argument("runs", nargs="+", help="checkpoint folders of `drivebench train` / `distill` runs")
    p.add_argument("--out", required=True, help="output PNG")
    p.set_defaults(run=_plot_training)

    p = sub.add_parser("report", help="summary and per-route table of a results folder")
    p.add_argument("results", help="results folder (or its results.json)")
    p.add_argument("--png", default=None, help="folder for town maps with infractions, a bar chart and the scenario heat map")
    p.add_argument("--route-ends", default=None, metavar="CSV",
                   help="also write how each blocked or timed-out route ended (from the traces) to this CSV")
    p.add_argument("--road-exits", default=None, metavar="CSV",
                   help="also write where the ego left the road (from the traces and the route's map) to this CSV")
    p.add_argument("--collisions", default=None, metavar="CSV",
                   help="also write each counted collision with both sides' state (who ran into whom) to this CSV")
    p.add_argument("--lane-time", default=None, metavar="CSV",
                   help="also write, per route, the seconds the ego moved and how many of them off its route")
    p.set_defaults(run=_report)

    p = sub.add_parser("compare", help="per-route DS/RC/IS and infractions of several runs side by side")
    p.add_argument("results", nargs="+", help="results folders A B ...")
    p.add_argument("--png", default=None, help="folder for the runs' scenario x infraction heat maps")
    p.set_defaults(run=_compare)

    p = sub.add_parser("regress", help="exit 1 when the driving score regressed (a CI gate)")
    p.add_argument("--baseline", required=True, help="results folder of the reference run")
    p.add_argument("--results", required=True, help="results folder of the new run")
    p.add_argument("--max-ds-drop", type=float, required=True, help="allowed drop of the global DS")
    p.add_argument("--max-route-drop", type=float, default=None, help="allowed DS drop of any one route")
    p.add_argument("--max-rc-drop", type=float, default=None,
                   help="allowed drop of the route completion [points], of the suite and of any one route")
    p.add_argument("--allow-missing", action="store_true",
                   help="gate even when routes are missing or extra (a missing route scores 0)")
    p.add_argument("--noise", nargs="+", default=[], metavar="RUN",
                   help="the baseline's command re-run with --agent-option jitter_seed=K: the allowed drops "
                        "become at least the prediction bound of a new run from the scores over them")
    p.add_argument("--noise-alpha", type=float, default=0.001,
                   help="probability that a run with nothing changed falls below the bound (per route and suite)")
    p.set_defaults(run=_regress)

    p = sub.add_parser("rescore", help="score a finished run again by today's rules, from its records and traces")
    p.add_argument("results", help="results folder of `drivebench evaluate` (with its traces/)")
    p.add_argument("--out", required=True, help="folder for the re-scored run (the run itself is left as it was)")
    p.add_argument("--penalties", default=None, help="penalty preset to score by (default: the run's)")
    p.set_defaults(run=_rescore)

    p = sub.add_parser("merge", help="merge shard folders into one suite result")
    p.add_argument("folders", nargs="+", help="folders written by evaluate --shard i/n")
    p.add_argument("--out", required=True, help="merged results folder")
    p.set_defaults(run=_merge)

    p = sub.add_parser("profile", help="per-component latency, parameters, MACs and memory of a model")
    p.add_argument("--model", default="lightfuser", help="transfuser | lightfuser | latefusion | geometricfusion")
    p.add_argument("--models", default=None, help="several side by side, e.g. transfuser,lightfuser,geometricfusion")
    p.add_argument("--preset", default="paper", help="paper | compact | tiny | PATH.yaml")
    p.add_argument("--device", default="cpu", help="cpu | cuda")
    p.add_argument("--runs", type=int, default=20, help="timed runs after 3 warm-up runs")
    p.add_argument("--compare", action="store_true", help="teacher and student side by side (Table 6)")
    _add_heads(p)
    p.add_argument("--onnx", action="store_true", help="also time the exported model in onnxruntime")
    p.add_argument("--threads", type=int, default=None,
                   help="torch CPU threads (default on the CPU: 1, per-core figures; torch's own default on CUDA)")
    p.add_argument("--json", default=None, help="write the figures to this JSON file")
    p.set_defaults(run=_profile)

    p = sub.add_parser("export", help="export a model to ONNX and check it against PyTorch in onnxruntime")
    p.add_argument("--model", default="lightfuser")
    p.add_argument("--preset", default="compact")
    p.add_argument("--onnx", required=True, help="output .onnx path")
    _add_heads(p)
    p.set_defaults(run=_export)

    p = sub.add_parser("render", help="write what the sensors see at one step of a route as PNGs")
    p.add_argument("--suite", default="longest6-like")
    p.add_argument("--route", default="12", help="route id")
    p.add_argument("--step", type=int, default=50, help="agent steps driven by the expert first")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, help="output folder")
    p.set_defaults(run=_render)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    args.argv = argv
    try:
        return args.run(args)
    except (ValueError, KeyError, FileNotFoundError, OSError) as err:  # bad input: one clear line, no traceback
        print(f"drivebench {args.command}: error: {err}", file=sys.stderr)
        return 2

