"""Write the measured part of docs/results.md, and docs/results_by_run.md beside it, from committed
result folders; the hand-written analysis below docs/results.md's marker line is kept as it is.

    python benchmarks/write_results_doc.py --spec docs/results/groups.json   # how docs/results.md is made

    python benchmarks/write_results_doc.py \
        --group "expert, scenarios + CARLA-like traffic=docs/results/expert_carla_s0,docs/results/expert_carla_s1,..." \
        --group "expert, --traffic orderly --scenarios none=docs/results/expert_orderly_s0,..." \
        --command "expert, scenarios + CARLA-like traffic=drivebench evaluate --agent expert --suite longest6-like --seed S --workers 2" \
        --command "..." \
        --pair "TransFuser teacher|LightFuser (curriculum)"

Per group: DS, RC, IS and every infraction per km as mean +- std across seeds (each seed's value is
its leaderboard global record), the scenario x infraction table summed over seeds, and the DS of
every route per seed; with `--pair A|B`, a paired bootstrap interval on DS(A) - DS(B).

The page opens with the paper's tables over the current world (the spec's `tables`): each row is a
group, or a row not measured yet with the reason, so that what is missing is as plain as what is
there; a row with a `target` shows its DS as a fraction of another row's and whether the issue's
target is met. Then Table 6 (latency), the bootstrap pairs, and an overview of every group ever run,
newest world first. The long part, teacher and student route by route and each group's own tables, goes
to the run-by-run page (`--runs-out`), so that the results page stays one a reader can scroll.
"""
from __future__ import annotations

import argparse
import functools
import json
from pathlib import Path

import pandas as pd

from agents.profiling import format_onnx, format_table, read_onnx_ms, read_profiles
from drivebench.reports.bootstrap import ds_matrix, paired_bootstrap
from drivebench.reports.road_exit import exit_counts, saved_road_exits
from drivebench.reports.collision import LANE_TIME, collision_counts, off_route_text, saved_collisions
from drivebench.reports.route_end import cause_counts, saved_route_ends
from drivebench.reports.scenario_table import scenario_table, side_by_side, summed
from drivebench.reports.tables import INFRACTION_SHORT, load_run, markdown_table
from drivebench.runner.jobs import file_digest
from drivebench.scoring.records import LABELS, STATUS_COMPLETED, write_text_atomic
from drivebench.world.contact_models import BEFORE_CONTACT_MODELS
from drivebench.world.ego import BEFORE_EGO_MODELS
from drivebench.scoring.statistics import route_frame

@functools.lru_cache(maxsize=None)
def load_folder(folder: str) -> tuple[dict, dict, list]:
    """`load_run` once per folder: the sections read the same result folders again and again, and
    only read them."""
    return load_run(folder)


MARKER = "<!-- everything above is written by benchmarks/write_results_doc.py; hand-written analysis below -->"


def group_tables(folders: list[str]) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """(summary mean +- std across seeds, scenario table summed, per-route DS per seed)."""
    values, scenarios, routes = [], [], {}
    for folder, key in zip(folders, folder_seeds(folders)):
        results, _, records = load_folder(folder)
        name = f"seed {key[0]}, training seed {key[1]}" if isinstance(key, tuple) else f"seed {key}"
        values.append(pd.Series([float(v) for v in results["values"]], index=LABELS, name=name))
        scenarios.append(scenario_table(records))
        frame = route_frame(records).set_index("route")
        routes[name] = frame["DS"]
    table = pd.concat(values, axis=1)
    summary = pd.DataFrame({"metric": LABELS,
                            "mean": table.mean(axis=1).round(3).values,
                            "std across seeds": table.std(axis=1, ddof=0).round(3).values,
                            **{c: table[c].round(3).values for c in table.columns}})
    scen_sum = summed(scenarios)
    scen_sum = scen_sum.reset_index() if not scen_sum.empty else scen_sum
    per_route = pd.DataFrame(routes)
    per_route.index = per_route.index.astype(int)
    per_route = per_route.sort_index()
    per_route["min"] = per_route.min(axis=1)
    return summary, scen_sum, per_route.round(1).reset_index()


# what makes two runs of one world and one score: (run.json key, value of runs without it, how two
# differ, where the version lives); the overview shows them, a bootstrap pair must share them
VERSIONS = (("scoring_rules", 1, "scored by different rules", "drivebench/scoring/criteria.py SCORING_RULES"),
            ("contact_model", BEFORE_CONTACT_MODELS, "driven in different contact models",
             "drivebench/world/contact_models.py"),
            ("ego_model", BEFORE_EGO_MODELS, "driven with different ego models", "drivebench/world/ego.py EGO_MODELS"))

SHORT = ["DS", "RC", "IS", "Ped", "Veh", "Lay", "Red", "Stop", "Off", "Dev", "TO", "Block"]


def group_values(folders: list[str]) -> tuple[pd.DataFrame, dict[str, str]]:
    """Each seed's global figures (a row per seed), and the versions the runs share ("1,2" where
    they differ)."""
    runs = [load_folder(f)[:2] for f in folders]
    values = pd.DataFrame([[float(v) for v in res["values"]] for res, _ in runs], columns=SHORT)
    versions = {key: ",".join(map(str, sorted({run.get(key, default) for _, run in runs})))
                for key, default, _, _ in VERSIONS}
    return values, versions


WEIGHTS = Path(__file__).resolve().parents[1] / "agents" / "weights"


@functools.lru_cache(maxsize=None)
def committed_cards(weights: Path = WEIGHTS) -> dict[str, dict]:
    """The card of every committed weights file (shipped and candidates), by the file's digest as a
    run's `agent_provenance.weights_sha256` records it: a run names its weights by content, so a
    run driven from a checkpoint folder finds the card of the same file committed later."""
    files = [*weights.glob("*.safetensors"), *(weights / "candidates").glob("*.safetensors")]
    return {file_digest(w): json.loads(w.with_suffix(".json").read_text())
            for w in sorted(files) if w.with_suffix(".json").exists()}


def open_loop_waypoints(folders: list[str]) -> str:
    """The validation waypoint loss of the weights a group drove (their card's best epoch, on their
    own data's validation routes): beside DS, the open-loop figure the checkpoint was chosen by.
    Blank for a rule-based agent, for runs of different weights, or for weights not committed."""
    digests = {load_folder(f)[1].get("agent_provenance", {}).get("weights_sha256") for f in folders}
    card = committed_cards().get(digests.pop()) if len(digests) == 1 else None
    return f"{card['val']['waypoints']:.3f}" if card and "waypoints" in card.get("val", {}) else ""


def route_ends(folders: list[str]) -> pd.DataFrame | None:
    """Routes per (status, cause of the last stand) over a group's seeds, when every folder has its
    `route_ends.csv` (the traces it is made from are not committed)."""
    frames = [saved_route_ends(f) for f in folders]
    return None if any(f is None for f in frames) else cause_counts(frames)


def road_exits(folders: list[str]) -> pd.DataFrame | None:
    """Road exits per (place, side) over a group's seeds, when every folder has its `road_exits.csv`."""
    frames = [saved_road_exits(f) for f in folders]
    return None if any(f is None for f in frames) else exit_counts(frames)


def collision_table(folders: list[str]) -> pd.DataFrame | None:
    """Collisions per (other, side, who) over a group's seeds, when every folder has its `collisions.csv`."""
    frames = [saved_collisions(f) for f in folders]
    return None if any(f is None for f in frames) else collision_counts(frames)


def seed_list(folders: list[str]) -> str:
    """The evaluation seeds a group's runs drove ("0, 1, 2"), as their run.json records them; for a
    group of one evaluation seed driven by several trainings, their training seeds too."""
    keys = folder_seeds(folders) if all("seed" in load_folder(f)[1] for f in folders) else []
    if keys and isinstance(keys[0], tuple):
        return f"{keys[0][0]} (training seeds {', '.join(str(t) for _, t in keys)})"
    return ", ".join(str(load_folder(f)[1].get("seed", "?")) for f in folders)


CTRL_LEGEND = ("`ctrl`: the version of TransFuser's controller a learned driver's plans went through "
               "(agents/driving/controller.py; 1: its creep's LiDAR safety check never fired, every run before "
               "session 34; blank: a driver without it).")


def controller_versions(folders: list[str]) -> str:
    """The versions of TransFuser's controller a group's runs drove through ("1", "1,2"), as their
    run.json's agent provenance records them (learned runs before it was named read 1; "" for drivers
    without that controller, or runs of `expert-waypoints` from before it was named)."""
    seen = {load_folder(f)[1].get("agent_provenance", {}).get("controller") for f in folders}
    return ",".join(str(v) for v in sorted(v for v in seen if v is not None))


def mean_std(values: pd.Series) -> str:
    return f"{values.mean():.2f} +- {values.std(ddof=0):.2f}" if len(values) > 1 else f"{values.mean():.2f}"


def overview_table(groups: dict[str, list[str]]) -> pd.DataFrame:
    """One row per group, as the paper's Table 4: every global figure as mean +- std across seeds."""
    rows = []
    for title, folders in groups.items():
        values, versions = group_values(folders)
        rows.append({"agent": title, "seeds": seed_list(folders), "rules": versions["scoring_rules"],
                     "contact": versions["contact_model"], "ctrl": controller_versions(folders),
                     **{c: mean_std(values[c]) for c in SHORT}})
    return pd.DataFrame(rows)


def paper_table(table: dict, groups: dict[str, list[str]], commands: dict[str, str]) -> list[str]:
    """One of the paper's tables over one world: a row per agent from its group (mean +- std across
    seeds), or the reason it is not measured yet; a row with a target gets its DS as a fraction of
    another row's mean DS, and whether that meets the target (`target_verdict`)."""
    measured = {row["label"]: group_values(groups[row["group"]]) for row in table["rows"] if "group" in row}
    groups_of = {row["label"]: row["group"] for row in table["rows"] if "group" in row}
    worlds = {tuple(sorted(versions.items())) for _, versions in measured.values()}
    if len(worlds) > 1:
        raise SystemExit(f"table {table['title']!r}: its rows were driven or scored in different versions "
                         f"({sorted(worlds)}); a table holds one world")
    rows, notes = [], []
    for row in table["rows"]:
        label = row["label"]
        if "missing" in row:
            rows.append({"agent": label, "seeds": "", "ctrl": "", **{c: "not measured" if c == "DS" else "" for c in SHORT},
                         "val wp": "", "DS ratio": "", "target": ""})
            notes.append(f"- {label}: not measured yet: {row['missing']}")
            continue
        values, _ = measured[label]
        ratio = target = ""
        if "target" in row:
            of, at_least = row["target"]["of"], float(row["target"]["at_least"])
            fraction = values["DS"].mean() / measured[of][0]["DS"].mean()
            ratio = f"{fraction:.3f} of {of}"
            target = target_verdict(fraction, at_least, groups_of[of], row["group"], groups)
        elif "ratio" in row:             # a reference read with no bar (e.g. a baseline against its teacher)
            of = row["ratio"]["of"]
            fraction = values["DS"].mean() / measured[of][0]["DS"].mean()
            ratio = f"{fraction:.3f} of {of}"
            paper = f"; the paper's {float(row['ratio']['paper']):.3f}" if "paper" in row["ratio"] else ""
            read = ratio_interval(groups_of[of], row["group"], groups)
            target = f"no bar {read[1] if read else '(point estimate, no paired interval)'}{paper}"
        rows.append({"agent": label, "seeds": seed_list(groups[row["group"]]), "ctrl": controller_versions(groups[row["group"]]),
                     **{c: mean_std(values[c]) for c in SHORT},
                     "val wp": open_loop_waypoints(groups[row["group"]]), "DS ratio": ratio, "target": target})
        command = commands.get(row["group"])
        notes.append(f"- {label}: group \"{row['group']}\"" + (f"; `{command}`" if command else ""))
    (versions,) = worlds or {()}
    world = ", ".join(f"{key} {value}" for key, value in versions)
    frame = pd.DataFrame(rows)
    open_loop = frame["val wp"].ne("").any()
    if not open_loop:
        frame = frame.drop(columns="val wp")
    legend = " ".join(text for text in (
        CTRL_LEGEND,
        open_loop and ("`val wp`: the validation waypoint loss (Smooth L1) of the weights the row drove, at the best "
                       "epoch their card records (agents/weights), on their own data's validation routes.")) if text)
    head = [f"## {table['title']}", ""] + [line for text in (table.get("caption"), world and f"World: {world}.", legend)
                                            if text for line in (text, "")]
    return head + [markdown_table(frame), "", "Rows:", "", *notes, ""]


class PairRefused(ValueError):
    """Two groups that cannot be paired: other versions, routes or seeds."""


def bootstrap_pair(a: str, b: str, groups: dict[str, list[str]]):
    """The paired bootstrap (over routes and seeds) of two groups' DS, seed by seed, refused
    (PairRefused) across versions or where they cover different routes or seeds; computed once per
    pair of folder lists."""
    return _bootstrap(a, b, tuple(groups[a]), tuple(groups[b]))


def training_seed(folder: str) -> int | None:
    """The training seed of the committed weights a result folder drove (their card's train_config);
    None for a rule-based agent or weights not committed."""
    digest = load_folder(folder)[1].get("agent_provenance", {}).get("weights_sha256")
    seed = (committed_cards().get(digest) or {}).get("train_config", {}).get("seed") if digest else None
    return None if seed is None else int(seed)


def folder_seeds(folders: list[str] | tuple[str, ...]) -> list:
    """What pairs each result folder with another group's, in the folders' order: its evaluation seed
    (its run.json); in a group that drove one evaluation seed with several trainings of a recipe (the
    spread training seeds make), (evaluation seed, training seed), so that two such groups pair
    training seed by training seed."""
    seeds = [int(load_folder(folder)[1]["seed"]) for folder in folders]
    if len(set(seeds)) == len(seeds):
        return seeds
    keyed = [(seed, training_seed(folder)) for seed, folder in zip(seeds, folders)]
    return keyed if all(t is not None for _, t in keyed) else seeds


def by_seed(folders: list[str] | tuple[str, ...]) -> list[str]:
    """The folders in the order of their seeds (stable), so that two groups pair seed by seed."""
    return [f for _, f in sorted(zip(folder_seeds(folders), folders), key=lambda x: x[0])]


def on_common_seeds(a: str, b: str, groups: dict[str, list[str]]) -> tuple[dict[str, list[str]], list[int]]:
    """The two groups cut to the seeds both drove, once each (a row of three seeds against one of two
    so far is paired on those two), and those seeds; PairRefused where they share none or a group
    drove a seed twice."""
    seeds = {t: folder_seeds(groups[t]) for t in (a, b)}
    if any(len(set(s)) != len(s) for s in seeds.values()):
        raise PairRefused(f"--pair {a}|{b}: a group drove one seed twice ({seeds[a]} against {seeds[b]})")
    common = sorted(set(seeds[a]) & set(seeds[b]))
    if not common:
        raise PairRefused(f"--pair {a}|{b}: the groups share no seed ({seeds[a]} against {seeds[b]})")
    cut = {t: [f for f, seed in zip(groups[t], seeds[t]) if seed in common] for t in (a, b)}
    return cut, common


@functools.lru_cache(maxsize=None)
def _bootstrap(a: str, b: str, folders_a: tuple[str, ...], folders_b: tuple[str, ...]):
    if sorted(folder_seeds(folders_a)) != sorted(folder_seeds(folders_b)):
        raise PairRefused(f"--pair {a}|{b}: the groups drove different seeds ({folder_seeds(folders_a)} against "
                          f"{folder_seeds(folders_b)}); pair them on the seeds both drove")
    folders_a, folders_b = by_seed(folders_a), by_seed(folders_b)
    runs = {a: [load_folder(f) for f in folders_a], b: [load_folder(f) for f in folders_b]}
    for key, default, differ, home in VERSIONS:
        seen = {t: {run.get(key, default) for _, run, _ in runs[t]} for t in (a, b)}
        if seen[a] != seen[b] or len(seen[a]) > 1:
            raise PairRefused(f"--pair {a}|{b}: {differ} ({seen[a]} against {seen[b]}; {home}); pair runs of one "
                              "version")
    frames = {t: [route_frame(records) for _, _, records in runs[t]] for t in (a, b)}
    ma, routes = ds_matrix(frames[a])
    mb, routes_b = ds_matrix(frames[b])
    if routes != routes_b or ma.shape != mb.shape:
        raise PairRefused(f"--pair {a}|{b}: the groups cover different routes or seeds")
    return paired_bootstrap(ma, mb)


def seed_kind(folders: list[str]) -> str:
    """What a group's runs differ by: evaluation seeds, or training seeds at one evaluation seed."""
    keys = folder_seeds(folders)
    return f"training seeds (evaluation seed {keys[0][0]} each)" if keys and isinstance(keys[0], tuple) else "seeds"


def pair_section(a: str, b: str, groups: dict[str, list[str]]) -> list[str]:
    """A paired bootstrap (over routes and seeds) of the DS difference of two groups."""
    try:
        res = bootstrap_pair(a, b, groups)
    except PairRefused as refused:
        raise SystemExit(str(refused)) from None
    return [f"## DS({a}) - DS({b}): paired bootstrap", "",
            f"Over {res.seeds} {seed_kind(groups[a])} x {res.routes} routes, {res.resamples} replicates drawing seeds and routes "
            f"with replacement (`drivebench/reports/bootstrap.py`), {res.level:.0%} percentile intervals:", "",
            "| | estimate | interval |", "| --- | --- | --- |",
            f"| DS({a}) | {res.mean_a:.2f} | |", f"| DS({b}) | {res.mean_b:.2f} | |",
            f"| DS({a}) - DS({b}) | {res.difference:.2f} | [{res.difference_interval[0]:.2f}, "
            f"{res.difference_interval[1]:.2f}] |",
            f"| DS({b}) / DS({a}) | {res.ratio:.3f} | [{res.ratio_interval[0]:.3f}, {res.ratio_interval[1]:.3f}] |", ""]


def target_verdict(fraction: float, at_least: float, of_group: str, group: str, groups: dict[str, list[str]]) -> str:
    """Whether a row's DS ratio meets its target, from the paired bootstrap's interval on the ratio
    where the two groups drove the same routes and seeds: met when the whole interval is at or above
    it, missed when the whole interval is below, not shown when it straddles the target."""
    read = ratio_interval(of_group, group, groups)
    if read is None:                     # other routes or seeds: only the point estimate can be given
        return f">= {at_least:g}: {'met' if fraction >= at_least else 'missed'} (point estimate, no paired interval)"
    (low, high), text = read
    verdict = "met" if low >= at_least else "missed" if high < at_least else "not shown"
    return f">= {at_least:g}: {verdict} {text}"


def ratio_interval(of_group: str, group: str, groups: dict[str, list[str]]) -> tuple[tuple[float, float], str] | None:
    """The paired bootstrap's interval on DS(group) / DS(of_group) over the seeds both drove, and that
    interval as the table prints it (naming those seeds where they are fewer than the rows drove);
    None where the two drove other routes or no seed in common."""
    try:
        cut, common = on_common_seeds(of_group, group, groups)
        res = bootstrap_pair(of_group, group, cut)
    except PairRefused:
        return None
    low, high = res.ratio_interval
    where = "" if all(len(cut[t]) == len(groups[t]) for t in cut) else \
        f" on seed{'s' if len(common) > 1 else ''} {', '.join(map(str, common))}, those both rows drove"
    return (low, high), f"({res.level:.0%} interval [{low:.3f}, {high:.3f}]{where})"


def compare_section(a: str, b: str, groups: dict[str, list[str]]) -> list[str]:
    """`drivebench compare` over seeds: per route the mean DS of each group and the infractions summed
    over seeds, side by side, then the scenario table of each, summed over seeds."""
    labels = {a: "A", b: "B"}
    routes, scenarios = [], {}
    for title, name in labels.items():
        frames, scen = [], []
        for folder in groups[title]:
            _, _, records = load_folder(folder)
            frames.append(route_frame(records))
            scen.append(scenario_table(records))
        frame = pd.concat(frames)
        per_route = frame.groupby(["route", "town"]).agg(
            DS=("DS", "mean"), **{short: (key, "sum") for key, short in INFRACTION_SHORT.items()},
            finished=("status", lambda st: int(sum(x == STATUS_COMPLETED for x in st))))
        routes.append(per_route.round(1).add_prefix(f"{name}."))
        scenarios[name] = summed(scen)
    table = pd.concat(routes, axis=1).reset_index()
    table["route"] = table["route"].astype(int)
    table = table.sort_values("route")
    table["B-A.DS"] = (table["B.DS"] - table["A.DS"]).round(1)
    seeds = len(groups[a])
    lines = ["## Route by route: A against B", "", f"A: {a}.", "", f"B: {b}.", "",
             f"`drivebench compare` over {seeds} {seed_kind(groups[a]) if seeds > 1 else 'seed'}: per route the mean DS across seeds, the infractions "
             "summed over seeds (ped, veh, lay: collisions; red, stop; dev: route deviations; tout: timeouts; "
             "blk: blocked) and how many seeds completed the route:", "", markdown_table(table), ""]
    scen = side_by_side(scenarios)
    if not scen.empty:
        lines += ["Scenarios met, triggered and with an infraction within 15 s of the trigger, summed over seeds:",
                  "", markdown_table(scen.reset_index()), ""]
    return lines


def latency_section(entries: list[dict]) -> list[str]:
    """Table 6 analogue: per-component latency of teacher and student, side by side, from the
    committed `drivebench profile --json` files."""
    lines = ["## Per-component latency, teacher and student side by side (Table 6 analogue)", "",
             "Architecture latency (weights do not change it): each table is one `drivebench profile "
             "--compare` run, the two models alternating in one process (docs/performance.md says how "
             "it is measured).", ""]
    for e in entries:
        lines += [f"### {e['title']}", "", f"Command: `{e['command']}` (file `{e['profile']}`)", "",
                  format_table(read_profiles(e["profile"])), ""]
        onnx = read_onnx_ms(e["profile"])
        if onnx:  # the runtime the learned agents drive with
            lines += ["```", format_onnx(onnx), "```", ""]
    return lines


def read_spec(path: str) -> dict:
    """The groups and pairs of a results document, checked so that a typo names the file and the entry."""
    spec = json.loads(Path(path).read_text())
    for k, g in enumerate(spec.get("groups", [])):
        missing = [key for key in ("title", "folders") if key not in g]
        if missing:
            raise SystemExit(f"{path}: groups[{k}] lacks {', '.join(missing)}")
        for folder in g["folders"]:
            if not (Path(folder) / "results.json").exists():
                raise SystemExit(f"{path}: groups[{k}] ({g['title']}): {folder} holds no results.json")
    titles = {g["title"] for g in spec.get("groups", [])}
    for k, t in enumerate(spec.get("tables", [])):
        if "title" not in t or "rows" not in t:
            raise SystemExit(f"{path}: tables[{k}] needs a title and rows")
        labels = {row.get("label") for row in t["rows"] if "group" in row}
        for j, row in enumerate(t["rows"]):
            where = f"{path}: tables[{k}] ({t['title']}) rows[{j}]"
            if "label" not in row or ("group" in row) == ("missing" in row):
                raise SystemExit(f"{where}: give a label and one of group (a group's title) or missing (why not yet)")
            if "group" in row and row["group"] not in titles:
                raise SystemExit(f"{where}: no group titled {row['group']!r}")
            for key in ("target", "ratio"):
                if key in row and row[key].get("of") not in labels - {row["label"]}:
                    raise SystemExit(f"{where}: {key}.of must be the label of another measured row of this table")
            if "target" in row and "ratio" in row:
                raise SystemExit(f"{where}: give target (a ratio with a bar) or ratio (without one), not both")
    for k, e in enumerate(spec.get("latency", [])):
        missing = [key for key in ("title", "command", "profile") if key not in e]
        if missing:
            raise SystemExit(f"{path}: latency[{k}] lacks {', '.join(missing)}")
        if not Path(e["profile"]).exists():
            raise SystemExit(f"{path}: latency[{k}] ({e['title']}): no file {e['profile']}")
    return spec


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--spec", default=None, help="a JSON file: {tables: [{title, caption, rows: [{label, group | missing, target: {of, at_least} | ratio: {of, paper}}]}], "
                        "groups: [{title, folders, command}], pairs: [[A, B]] (bootstrap), compare: [[A, B]] (route by "
                        "route), latency: [{title, command, profile}]}")
    p.add_argument("--group", action="append", default=[], help="TITLE=folder,folder,...")
    p.add_argument("--command", action="append", default=[], help="TITLE=the command that made the group")
    p.add_argument("--pair", action="append", default=[],
                   help="A|B: a paired bootstrap interval on DS(A) - DS(B) and DS(B) / DS(A), A and B group titles")
    p.add_argument("--out", default="docs/results.md")
    p.add_argument("--runs-out", default=None,
                   help="the run-by-run page (route-by-route pairs, each group's own tables); default: beside --out, "
                        "named OUT_by_run.md (docs/results_by_run.md)")
    args = p.parse_args()
    commands = dict(c.split("=", 1) for c in args.command)
    groups = {spec.split("=", 1)[0]: spec.split("=", 1)[1].split(",") for spec in args.group}
    pairs = [tuple(spec.split("|", 1)) for spec in args.pair]
    compares: list[tuple[str, str]] = []
    if args.spec:
        spec = read_spec(args.spec)
        groups.update({g["title"]: g["folders"] for g in spec["groups"]})
        commands.update({g["title"]: g["command"] for g in spec["groups"] if g.get("command")})
        pairs += [tuple(pair) for pair in spec.get("pairs", [])]
        compares = [tuple(pair) for pair in spec.get("compare", [])]
    if not groups:
        p.error("give --spec FILE or at least one --group")
    for a, b in pairs + compares:
        for t in (a, b):
            if t not in groups:
                p.error(f"pair {a!r} | {b!r}: no group titled {t!r}")
    runs_path = Path(args.runs_out) if args.runs_out else Path(args.out).with_name(Path(args.out).stem + "_by_run.md")
    lines = ["# Results", "",
             "Machine: the project's 2-core x86-64 machine, no GPU. Each seed's figures are its leaderboard "
             "global record (DS, RC, IS; infractions per km; off-road as % of the distance); mean and "
             "std are across seeds.", "",
             "Columns: DS, RC, IS; then infractions per km: pedestrian, vehicle and layout collisions, red "
             "lights, stop signs, off-road (% of distance), route deviations, timeouts, blocked.", ""]
    tables = spec.get("tables", []) if args.spec else []
    if tables:
        lines += ["Contents: " + "; ".join(t["title"] for t in tables) + "; Table 6 (latency); the bootstrap "
                  "pairs; every run (an overview); the analysis of each session. Teacher and student route by "
                  f"route (A against B) and each group's own tables (scenarios, route ends, road exits, collisions, "
                  f"DS per route) are in [{runs_path.name}]({runs_path.name}).", ""]
    for table in tables:
        lines += paper_table(table, groups, commands)
    if args.spec and spec.get("latency"):
        lines += latency_section(spec["latency"])
    for a, b in pairs:
        lines += pair_section(a, b, groups)
    lines += ["## Every run", "",
              "Every group, as it was measured; each group's own tables, under its title, are in "
              f"[{runs_path.name}]({runs_path.name}). `rules`: the scoring rules' version the runs were scored by "
              "(docs/scoring.md; 1: sidewalk contacts counted as layout collisions, 2: as the leaderboard, not); "
              "`contact`: the world's contact model the runs drove in (docs/world.md; pin: every run before "
              "session 13). " + CTRL_LEGEND + " Groups of different versions are not comparable:", "",
              markdown_table(overview_table(groups)), ""]
    by_run = ["# Results run by run", "",
              f"Written with [{Path(args.out).name}]({Path(args.out).name}) by `benchmarks/write_results_doc.py` from the same "
              "result folders: first teacher and student route by route (the `compare` pairs), then every group "
              "with its command, its summary, scenarios, how its unfinished routes ended, its road exits and "
              "collisions, and its DS per route and seed. Columns as in the results page.", ""]
    for a, b in compares:
        by_run += compare_section(a, b, groups)
    for title, folders in groups.items():
        by_run += group_section(title, folders, commands.get(title))
    path = Path(args.out)
    kept = path.read_text().split(MARKER, 1)[1] if path.exists() and MARKER in path.read_text() else "\n"
    write_text_atomic(path, "\n".join(lines) + "\n" + MARKER + kept)
    write_text_atomic(runs_path, "\n".join(by_run) + "\n")
    print(f"wrote {path} and {runs_path}")


def saved_table(table: pd.DataFrame | None, when_empty: str, caption: str) -> list[str]:
    """A table read from CSVs the folders may hold: nothing where they do not (runs before the report)."""
    if table is None:
        return []
    return [caption, "", markdown_table(table) if not table.empty else when_empty, ""]


def group_section(title: str, folders: list[str], command: str | None) -> list[str]:
    """One group's own tables: its summary, scenarios, route ends, road exits, collisions and DS per route."""
    summary, scen, per_route = group_tables(folders)
    lines = [f"## {title}", ""]
    if command:
        lines += [f"Command: `{command}`", ""]
    lines += ["Result folders: " + ", ".join(f"`{f}`" for f in folders) + ".", "",
              markdown_table(summary), ""]
    if not scen.empty:
        lines += ["Scenarios met (summed over seeds) and the infractions within 15 s of their trigger:", "",
                  markdown_table(scen), ""]
    lines += saved_table(route_ends(folders), "No blocked or timed-out routes.",
                         "How the blocked and timed-out routes ended, summed over seeds (`route_ends.csv` in the folders, "
                         "written from the run's traces by `drivebench report RUN --route-ends CSV`; pushing: the "
                         "agent asked to move during its last stand while touching what it names):")
    lines += saved_table(road_exits(folders), "No road exits.",
                         "Where the ego's centre left the road for 1 s or more, summed over seeds (`road_exits.csv` in the "
                         "folders, from `drivebench report RUN --road-exits CSV`; a turn is a junction's, a bend a "
                         "corner of the road; side: of the turn, else of the route):")
    hits = collision_table(folders)
    lines += saved_table(hits, "No collisions.",
                         "The collisions the rules counted, summed over seeds (`collisions.csv` in the folders, from "
                         "`drivebench report RUN --collisions CSV`; where: the other's centre around the ego; by: who "
                         "closed the gap, `unknown` for traces written before session 22 kept the other's state; plan "
                         "stop: the agent's plan asked to stop 1 s before):")
    if hits is not None:
        lane_time = [Path(f) / LANE_TIME for f in folders]
        if all(path.exists() for path in lane_time):
            frames = [saved_collisions(f) for f in folders]
            text = off_route_text(pd.concat(frames), pd.concat([pd.read_csv(path) for path in lane_time]))
            lines += ["Off its route (`lane_time.csv`: moving seconds per route, how many of them the ego's "
                      "centre was more than 1.75 m off its route, and in tables written since session 35 how many "
                      "it touched a sidewalk):", "", *[f"- {line.strip()}" for line in text.splitlines()], ""]
    lines += ["DS per route and seed (`min`: the route's worst seed):", "", markdown_table(per_route), ""]
    return lines


if __name__ == "__main__":
    main()
