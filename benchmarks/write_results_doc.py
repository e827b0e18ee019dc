"""Write docs/results.md from a results folder (the expert baseline, or any agent's run).

    python benchmarks/write_results_doc.py runs/l6 --command "drivebench evaluate ..." --wall 298
"""
from __future__ import annotations

import argparse
from pathlib import Path

from drivebench.reports.tables import load_run, markdown_table, summary_rows
from drivebench.scoring.statistics import route_frame, spread

COLUMNS = ["route", "town", "weather", "daylight", "status", "DS", "RC", "IS", "length_m", "duration_game_s",
           "collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light", "stop_infraction",
           "outside_pct", "route_dev", "route_timeout", "vehicle_blocked"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results")
    parser.add_argument("--command", required=True)
    parser.add_argument("--wall", type=float, required=True, help="[s] wall time of the run")
    parser.add_argument("--out", default="docs/results.md")
    args = parser.parse_args()
    results, run, records = load_run(args.results)
    s = spread(records, results["_checkpoint"]["progress"][1], run.get("repetitions", 1))
    frame = route_frame(records)
    game_h = frame["duration_game_s"].sum() / 3600
    lines = [
        "# Results", "",
        f"## {run['agent']} on {run['suite']} ({'privileged' if run['privileged'] else 'sensors only'})", "",
        f"Command: `{args.command}`", "",
        f"Machine: the project's 2-core x86-64 machine, no GPU. Wall time {args.wall / 60:.1f} min for "
        f"{len(records)} routes ({game_h:.2f} simulated hours, {game_h * 3600 / args.wall:.0f}x real time).", "",
        f"entry_status: {results['entry_status']}; eligible: {results['eligible']}.", "",
        f"DS {s['DS']['mean']:.2f} +- {s['DS']['std_routes']:.2f}, RC {s['RC']['mean']:.2f} +- "
        f"{s['RC']['std_routes']:.2f}, IS {s['IS']['mean']:.3f} +- {s['IS']['std_routes']:.3f} (std across routes; "
        f"one repetition, seed {run['seed']}).", "",
        "Summary rows (infractions per km; off-road as % of the distance driven), as the leaderboard prints them:", "",
        markdown_table(summary_rows(results)), "",
        "For reference, CARLA's autopilot on the real Longest6 (`../shared/reference/data/autopilot_longest6.json`): "
        "DS 74.49, RC 82.71, IS 0.894, mostly blocked routes.", "",
        "Per route:", "", markdown_table(frame[COLUMNS]), ""]
    Path(args.out).write_text("\n".join(lines))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
