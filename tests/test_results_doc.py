"""The paper's tables on docs/results.md: rows from result folders, targets as ratios of another
row, rows not measured yet, and a refusal to put two worlds in one table."""
import json
import shutil
from pathlib import Path

import pytest

from tests.benchmark_scripts import load_benchmark

RESULTS = Path(__file__).resolve().parents[1] / "docs" / "results"
SLIDE = RESULTS / "lightfuser_compact_mini_seed0_session13"        # scoring rules 2, contact model slide
PIN = RESULTS / "lightfuser_compact_mini_seed0_pin"      # scoring rules 2, contact model pin


JITTER = RESULTS / "lightfuser_compact_mini_seed0_session13_jitter1"  # the same weights, other routes' DS


def halved_copy(tmp_path: Path) -> Path:
    """The slide run with its DS halved, globally and on every route (the infraction score): a second
    agent of the same world."""
    folder = tmp_path / "halved"
    shutil.copytree(SLIDE, folder)
    results = json.loads((folder / "results.json").read_text())
    results["values"][0] = f"{float(results['values'][0]) / 2:.3f}"
    (folder / "results.json").write_text(json.dumps(results))
    for path in (folder / "records").glob("*.json"):
        record = json.loads(path.read_text())
        record["score_penalty"] /= 2
        path.write_text(json.dumps(record))
    return folder


def table(rows: list[dict]) -> dict:
    return {"title": "Table 4 analogue", "caption": "test", "rows": rows}


def test_a_target_row_reports_its_ratio_and_whether_it_is_met(tmp_path):
    doc = load_benchmark("write_results_doc")
    groups = {"base": [str(SLIDE)], "half": [str(halved_copy(tmp_path))]}
    rows = [{"label": "Base", "group": "base"},
            {"label": "Half", "group": "half", "target": {"of": "Base", "at_least": 0.9}},
            {"label": "Other", "missing": "grid job other_l6_s0"}]
    text = "\n".join(doc.paper_table(table(rows), groups, {"half": "drivebench evaluate --agent half"}))
    half_row = next(line for line in text.splitlines() if line.startswith("| Half |"))
    assert half_row.startswith("| Half | 0 |")            # the seeds its runs drove, not their count
    assert "0.500 of Base" in half_row and ">= 0.9: missed (95% interval [0.500, 0.500])" in half_row
    assert "| Other |  |  | not measured |" in text and "- Other: not measured yet: grid job other_l6_s0" in text
    assert "`drivebench evaluate --agent half`" in text and "World: contact_model slide, ego_model bicycle, scoring_rules 2." in text
    rows[1]["target"]["at_least"] = 0.45
    assert ">= 0.45: met" in "\n".join(doc.paper_table(table(rows), groups, {}))



def test_a_ratio_row_reports_its_ratio_and_interval_without_a_bar(tmp_path):
    """A baseline read against its reference (Table 4's fusion rows against their teacher): the ratio
    and its interval, no verdict, and the paper's ratio beside it."""
    doc = load_benchmark("write_results_doc")
    groups = {"base": [str(SLIDE)], "half": [str(halved_copy(tmp_path))]}
    rows = [{"label": "Base", "group": "base"}, {"label": "Half", "group": "half", "ratio": {"of": "Base", "paper": 0.475}}]
    text = "\n".join(doc.paper_table(table(rows), groups, {}))
    half_row = next(line for line in text.splitlines() if line.startswith("| Half |"))
    assert "0.500 of Base" in half_row and "no bar (95% interval [0.500, 0.500]); the paper's 0.475" in half_row
    assert "met" not in half_row and "missed" not in half_row

def with_weights_digest(tmp_path: Path, digest: str, source: Path = SLIDE) -> Path:
    """A run (the slide run by default) as if driven by other weights (its run.json names them by content)."""
    folder = tmp_path / f"weights_{digest}"
    shutil.copytree(source, folder)
    run = json.loads((folder / "run.json").read_text())
    run["agent_provenance"]["weights_sha256"] = digest
    (folder / "run.json").write_text(json.dumps(run))
    return folder


def test_a_row_shows_the_open_loop_loss_of_the_weights_it_drove(tmp_path):
    """Found by the weights' digest in run.json, not by their path: the card's validation waypoint
    loss; blank for weights not committed or a group of two weights, and no column without any."""
    doc = load_benchmark("write_results_doc")
    # SLIDE was driven by the first shipped student, shipped until session 31 and a candidate since
    card = json.loads((RESULTS.parents[1] / "agents" / "weights" / "candidates" / "student_curriculum_s0.json").read_text())
    other = str(with_weights_digest(tmp_path, "0123456789abcdef"))
    assert doc.open_loop_waypoints([str(SLIDE)]) == f"{card['val']['waypoints']:.3f}"
    assert doc.open_loop_waypoints([other]) == ""
    assert doc.open_loop_waypoints([str(SLIDE), other]) == ""
    groups = {"shipped": [str(SLIDE)], "other": [other]}
    text = "\n".join(doc.paper_table(table([{"label": "Shipped", "group": "shipped"},
                                            {"label": "Other", "group": "other"}]), groups, {}))
    header = next(line for line in text.splitlines() if line.startswith("| agent |"))
    assert "| val wp |" in header and f"| {card['val']['waypoints']:.3f} |" in text
    text = "\n".join(doc.paper_table(table([{"label": "Other", "group": "other"}]), groups, {}))
    assert "val wp" not in text


def test_a_target_is_met_only_when_the_whole_bootstrap_interval_is_above_it():
    """A point estimate above the target with an interval reaching below it is 'not shown', not met
    (the shipped student against its teacher: 1.198, interval [0.598, 2.718])."""
    doc = load_benchmark("write_results_doc")
    groups = {"base": [str(SLIDE)], "other": [str(JITTER)]}
    low, high = doc.bootstrap_pair("base", "other", groups).ratio_interval
    assert low < high
    for at_least, verdict in ((low * 0.9, "met"), ((low + high) / 2, "not shown"), (high * 1.1, "missed")):
        assert doc.target_verdict(1.0, at_least, "base", "other", groups).startswith(f">= {at_least:g}: {verdict} (")
    two_seeds = {"base": [str(SLIDE)], "other": [str(JITTER), str(SLIDE)]}   # no paired interval
    assert "point estimate" in doc.target_verdict(1.2, 1.0, "base", "other", two_seeds)


def seed_copy(tmp_path: Path, source: Path, seed: int) -> Path:
    """A result folder as if driven at evaluation seed `seed` (its run.json says so)."""
    folder = tmp_path / f"{source.name}_seed{seed}"
    shutil.copytree(source, folder)
    run = json.loads((folder / "run.json").read_text())
    run["seed"] = seed
    (folder / "run.json").write_text(json.dumps(run))
    return folder


def test_a_target_is_read_on_the_seeds_both_rows_drove(tmp_path):
    """A row of seeds 0-1 against one of seed 0 so far is paired on seed 0 and says so; rows of other
    seeds are not paired at all (equal counts of runs are not the same seeds)."""
    doc = load_benchmark("write_results_doc")
    half = halved_copy(tmp_path)
    groups = {"base": [str(seed_copy(tmp_path, SLIDE, 1)), str(SLIDE)], "half": [str(half)],
              "half_seed1": [str(seed_copy(tmp_path, half, 1))]}
    assert doc.target_verdict(0.5, 0.9, "base", "half", groups) == \
        ">= 0.9: missed (95% interval [0.500, 0.500] on seed 0, those both rows drove)"
    with pytest.raises(doc.PairRefused, match="different seeds"):
        doc.bootstrap_pair("base", "half", groups)
    only_seed0 = {"base": [str(SLIDE)], "half_seed1": groups["half_seed1"]}
    with pytest.raises(doc.PairRefused, match="different seeds"):
        doc.bootstrap_pair("base", "half_seed1", only_seed0)
    assert "point estimate" in doc.target_verdict(0.5, 0.9, "base", "half_seed1", only_seed0)


def test_a_table_of_two_worlds_is_refused():
    doc = load_benchmark("write_results_doc")
    groups = {"slide": [str(SLIDE)], "pin": [str(PIN)]}
    with pytest.raises(SystemExit, match="different versions"):
        doc.paper_table(table([{"label": "A", "group": "slide"}, {"label": "B", "group": "pin"}]), groups, {})


@pytest.mark.parametrize("row, message", [
    ({"label": "A", "group": "g", "missing": "why"}, "one of group"),
    ({"label": "A"}, "one of group"),
    ({"label": "A", "group": "nobody"}, "no group titled 'nobody'"),
    ({"label": "A", "group": "g", "target": {"of": "Later", "at_least": 0.9}}, "target.of"),
    ({"label": "A", "group": "g", "ratio": {"of": "A"}}, "ratio.of"),
])
def test_a_bad_table_row_names_the_file_and_the_row(tmp_path, row, message):
    doc = load_benchmark("write_results_doc")
    spec = tmp_path / "groups.json"
    spec.write_text(json.dumps({"groups": [{"title": "g", "folders": [str(SLIDE)]}],
                                "tables": [table([row, {"label": "Later", "missing": "not yet"}])]}))
    with pytest.raises(SystemExit, match=message) as error:
        doc.read_spec(str(spec))
    assert f"{spec}: tables[0] (Table 4 analogue) rows[0]" in str(error.value)


def test_route_by_route_puts_two_groups_side_by_side_over_their_seeds(tmp_path):
    doc = load_benchmark("write_results_doc")
    groups = {"base": [str(SLIDE)], "same": [str(SLIDE)]}
    text = "\n".join(doc.compare_section("base", "same", groups))
    rows = [line for line in text.splitlines() if line.startswith("| ") and line[2].isdigit()]
    routes = len(json.loads((SLIDE / "results.json").read_text())["_checkpoint"]["records"])
    assert len(rows) == routes and "A: base." in text and "B: same." in text
    assert all(line.rstrip(" |").endswith("| 0.0") for line in rows)   # B - A: nothing differs
    assert "Scenarios met" in text


def test_a_group_shows_how_its_failed_routes_ended_when_every_folder_has_them(tmp_path):
    doc = load_benchmark("write_results_doc")
    folders = []
    for seed, cause in ((0, "pushing against layout:building"), (1, "braking")):
        folder = tmp_path / f"seed{seed}"
        shutil.copytree(SLIDE, folder)
        (folder / "route_ends.csv").write_text("route,rep,status,stood,stood_pushing,last_stand_s,asked,touching,cause\n"
                                               f"3,0,got blocked,0.8,0.5,180.1,1.0,1.0,{cause}\n"
                                               f"4,0,got blocked,0.8,0.5,180.1,1.0,1.0,pushing against layout:building\n")
        folders.append(str(folder))
    counts = doc.route_ends(folders)
    assert counts.set_index("cause")["routes"].to_dict() == {"braking": 1, "pushing against layout:building": 3}
    (tmp_path / "seed1" / "route_ends.csv").unlink()
    assert doc.route_ends(folders) is None


def test_road_exits_are_summed_over_seeds_and_a_run_without_any_counts_as_none(tmp_path):
    doc = load_benchmark("write_results_doc")
    header = "route,rep,status,step,time,speed,place,side,route_offset,heading_error,plan_lead,tracking,final,by\n"
    rows = {0: ["3,0,got blocked,10,1.0,3.0,left turn,outside,-1.9,-20.0,1.5,0.4,True,plan",
                "4,0,Completed,10,1.0,3.0,left turn,outside,-1.9,-20.0,1.5,0.4,False,plan"],
            1: ["3,0,got blocked,10,1.0,3.0,road,right,-1.9,-20.0,0.0,0.4,True,tracking"], 2: []}
    folders = []
    for seed, lines in rows.items():
        folder = tmp_path / f"seed{seed}"
        folder.mkdir()
        (folder / "road_exits.csv").write_text(header + "".join(line + "\n" for line in lines))
        folders.append(str(folder))
    counts = doc.road_exits(folders).set_index(["place", "side"])
    assert counts.loc[("left turn", "outside"), "exits"] == 2 and counts.loc[("left turn", "outside"), "route ended off the road"] == 1
    assert counts.loc[("road", "right"), "exits"] == 1 and len(counts) == 2
    assert doc.road_exits(folders[2:]).empty
    (tmp_path / "seed1" / "road_exits.csv").unlink()
    assert doc.road_exits(folders) is None


def test_the_overview_names_the_controller_version_each_learned_group_drove():
    doc = load_benchmark("write_results_doc")
    gate = RESULTS / "lightfuser_compact_mini_seed0"
    assert doc.controller_versions([str(gate)]) == "2"                                  # session 34's gate baseline
    assert doc.controller_versions([str(RESULTS / "lightfuser_compact_mini_seed0_controller1")]) == "1"  # not named: 1
    assert doc.controller_versions([str(gate), str(RESULTS / "lightfuser_compact_mini_seed0_controller1")]) == "1,2"
    assert doc.controller_versions([str(RESULTS / "expert_waypoints_l6_s0")]) == ""    # named nothing, weights none


def test_groups_of_training_seeds_at_one_evaluation_seed_pair_training_seed_by_training_seed(tmp_path, monkeypatch):
    """The spread training seeds make (issue 14): a teacher's and a student's trainings, each driven at
    evaluation seed 0, pair by the training seed their weights' cards record; a group that drove one
    seed twice with weights of no card is still refused."""
    doc = load_benchmark("write_results_doc")
    half = halved_copy(tmp_path)
    folders = {name: str(with_weights_digest(tmp_path, digest, source))
               for name, source, digest in (("t0", SLIDE, "aa"), ("t1", SLIDE, "bb"), ("s0", half, "cc"), ("s1", half, "dd"))}
    cards = {"aa": {"train_config": {"seed": 0}}, "bb": {"train_config": {"seed": 1}},
             "cc": {"train_config": {"seed": 0}}, "dd": {"train_config": {"seed": 1}}}
    monkeypatch.setattr(doc, "committed_cards", lambda: cards)
    groups = {"teachers": [folders["t1"], folders["t0"]], "students": [folders["s0"], folders["s1"]]}
    assert doc.seed_list(groups["teachers"]) == "0 (training seeds 1, 0)"
    res = doc.bootstrap_pair("teachers", "students", groups)
    assert res.seeds == 2 and res.ratio == pytest.approx(0.5, abs=1e-3)
    assert "Over 2 training seeds (evaluation seed 0 each) x" in "\n".join(doc.pair_section("teachers", "students", groups))
    cards["dd"] = {}
    with pytest.raises(doc.PairRefused):
        doc.bootstrap_pair("teachers", "students without cards", {**groups, "students without cards": groups["students"]})
