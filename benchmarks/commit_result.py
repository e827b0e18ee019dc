"""Commit a finished evaluation as a results folder and register it for docs/results.md.

    python benchmarks/commit_result.py runs/JOB [runs/JOB2 ...] --title "GROUP TITLE" --command "drivebench evaluate ..."
        [--also docs/results/EARLIER_SEED] [--table "Table 5 analogue" --label "feature KD only" [--replace-row]]
        [--pair-with GROUP] [--compare-with GROUP]

Copies what the results page and later analyses read from each `runs/JOB` (records/, results.json,
routes.csv, run.json) to `docs/results/JOB`, writes its `route_ends.csv`, `road_exits.csv`,
`collisions.csv` and `lane_time.csv` from the run's traces (`drivebench report`; traces stay out of git), and adds to
`docs/results/groups.json`: the group (its title, the command, its folders: the runs', after any
committed `--also` folders, e.g. a seed run in an earlier session), the table row whose label is
`--label` in the table whose title starts with `--table` (a "missing" row of that label is
replaced; a measured one only with `--replace-row`, e.g. a one-seed row by its three-seed group,
the old group staying on the page), and a bootstrap pair and a route-by-route comparison against
other groups; the grid's parked copy of the unfinished run (docs/results/in_progress/JOB) goes. Then
`python benchmarks/write_results_doc.py --spec docs/results/groups.json --out docs/results.md`
redraws the page (and docs/results_by_run.md, each group's own tables). A group title that exists already, or a run that has not finished, is refused.
"""
from __future__ import annotations

import argparse
import copy
import json
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from drivebench.scoring.records import all_routes_done, write_text_atomic  # noqa: E402

SPEC = REPO / "docs" / "results" / "groups.json"
COPIED = ("records", "results.json", "routes.csv", "run.json")


def copy_run(run: Path, folder: Path) -> None:
    """The committed files of `run` into `folder`, then its route ends, road exits and collisions from the
    traces."""
    folder.mkdir(parents=True, exist_ok=True)
    for name in COPIED:
        src, dst = run / name, folder / name
        if src.is_dir():
            shutil.copytree(src, dst, dirs_exist_ok=True)
        else:
            shutil.copy2(src, dst)
    subprocess.run([sys.executable, "-m", "drivebench.cli", "report", str(run), "--route-ends",
                    str(folder / "route_ends.csv"), "--road-exits", str(folder / "road_exits.csv"),
                    "--collisions", str(folder / "collisions.csv"), "--lane-time", str(folder / "lane_time.csv")],
                   check=True, stdout=subprocess.DEVNULL)


def register(spec: dict, title: str, command: str, folders: list[str], table: str | None, label: str | None,
             pair_with: list[str], compare_with: list[str], replace_row: bool = False) -> dict:
    """`spec` with the group, its table row, pairs and comparisons added (a new dict)."""
    spec = copy.deepcopy(spec)
    titles = {g["title"] for g in spec["groups"]}
    if title in titles:
        raise SystemExit(f"{SPEC}: a group titled {title!r} exists already; pick another --title")
    for other in (*pair_with, *compare_with):
        if other not in titles:
            raise SystemExit(f"{SPEC}: no group titled {other!r} (--pair-with/--compare-with take a title from "
                             f"its 'groups')")
    spec["groups"].append({"title": title, "command": command, "folders": list(folders)})
    if table:
        tables = [t for t in spec["tables"] if t["title"].startswith(table)]
        if len(tables) != 1:
            raise SystemExit(f"{SPEC}: {len(tables)} tables' titles start with {table!r}; --table must name one")
        rows = tables[0]["rows"]
        row = {"label": label or title, "group": title}
        at = [i for i, r in enumerate(rows) if r["label"] == row["label"]]
        if at and "missing" not in rows[at[0]] and not replace_row:
            raise SystemExit(f"{SPEC}: table {tables[0]['title']!r} has a measured row {row['label']!r} already "
                             f"(--replace-row puts this group in its place)")
        if at:   # the row's other settings (a target) stay; only what it shows changes
            rows[at[0]] = {**{k: v for k, v in rows[at[0]].items() if k not in ("group", "missing")}, **row}
        else:
            rows.append(row)
    spec["pairs"] += [[other, title] for other in pair_with]
    spec["compare"] += [[other, title] for other in compare_with]
    return spec


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", nargs="+", help="finished evaluations' folders (runs/JOB), one per seed")
    p.add_argument("--title", required=True, help="the group's title on the results page")
    p.add_argument("--command", required=True, help="the command that made it, as the page shows it")
    p.add_argument("--table", default=None, help="the start of the title of the table to put a row in")
    p.add_argument("--label", default=None, help="the row's label (a 'missing' row of this label is replaced)")
    p.add_argument("--replace-row", action="store_true", help="replace a measured row of that label too")
    p.add_argument("--also", action="append", default=[],
                   help="a committed results folder (docs/results/...) of the same group, listed first")
    p.add_argument("--pair-with", action="append", default=[], help="a group to bootstrap DS against")
    p.add_argument("--compare-with", action="append", default=[], help="a group to compare route by route")
    args = p.parse_args()
    runs = [Path(r) for r in args.runs]
    for run in runs:
        if not all_routes_done(run / "results.json"):
            raise SystemExit(f"{run / 'results.json'}: the run has not finished (or is not there); finish it with "
                             f"its command and --resume first")
    for also in args.also:
        if not (REPO / also / "results.json").exists():
            raise SystemExit(f"--also {also}: no results.json there; name a committed folder under docs/results")
    folders = [Path("docs") / "results" / run.name for run in runs]
    spec = register(json.loads(SPEC.read_text()), args.title, args.command, [*args.also, *map(str, folders)],
                    args.table, args.label, args.pair_with, args.compare_with, args.replace_row)
    for run, folder in zip(runs, folders):
        copy_run(run, REPO / folder)
        print(f"{REPO / folder}: copied")
        parked = REPO / "docs" / "results" / "in_progress" / run.name   # benchmarks/run_grid.py --park
        if parked.exists():
            shutil.rmtree(parked)
            print(f"{parked}: the parked copy of its unfinished part removed")
    write_text_atomic(SPEC, json.dumps(spec, indent=2) + "\n")
    print(f"{SPEC}: group {args.title!r} added")


if __name__ == "__main__":
    main()
