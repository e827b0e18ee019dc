"""benchmarks/commit_result.py: a finished run becomes a group, its table row, pairs and comparisons."""
import json

import pytest

from tests.benchmark_scripts import load_benchmark

commit_result = load_benchmark("commit_result")

SPEC = {"tables": [{"title": "Table 5 analogue: regimes", "rows": [
            {"label": "task KD only", "group": "task"},
            {"label": "feature KD only", "missing": "grid jobs ..."}]}],
        "groups": [{"title": "task", "command": "c", "folders": ["docs/results/task"]},
                   {"title": "curriculum", "command": "c", "folders": ["docs/results/cur"]}],
        "pairs": [], "compare": []}


def test_a_run_fills_its_missing_row_and_is_paired_and_compared_without_touching_the_input():
    before = json.dumps(SPEC)
    spec = commit_result.register(SPEC, "feature", "drivebench evaluate ...", ["docs/results/feature"],
                                  "Table 5", "feature KD only", ["curriculum"], ["curriculum", "task"])
    assert json.dumps(SPEC) == before
    assert spec["tables"][0]["rows"][1] == {"label": "feature KD only", "group": "feature"}
    assert spec["groups"][-1] == {"title": "feature", "command": "drivebench evaluate ...",
                                  "folders": ["docs/results/feature"]}
    assert spec["pairs"] == [["curriculum", "feature"]]
    assert spec["compare"] == [["curriculum", "feature"], ["task", "feature"]]


@pytest.mark.parametrize("title, table, label, others, message", [
    ("task", None, None, [], "exists already"),                      # the group is there
    ("new", "Table 5", "task KD only", [], "measured row"),           # the row is measured
    ("new", "Table 9", None, [], "tables' titles"),                    # no such table
    ("new", None, None, ["nobody"], "no group titled"),               # an unknown pair
])
def test_what_would_overwrite_or_point_nowhere_is_refused(title, table, label, others, message):
    with pytest.raises(SystemExit, match=message):
        commit_result.register(SPEC, title, "c", ["f"], table, label, others, [])


def test_a_three_seed_group_replaces_a_measured_one_seed_row_when_asked():
    spec = commit_result.register(SPEC, "task, seeds 0-2", "c", ["docs/results/task", "docs/results/task_s1",
                                  "docs/results/task_s2"], "Table 5", "task KD only", [], [], replace_row=True)
    assert spec["tables"][0]["rows"][0] == {"label": "task KD only", "group": "task, seeds 0-2"}
    assert spec["groups"][-1]["folders"] == ["docs/results/task", "docs/results/task_s1", "docs/results/task_s2"]
    assert [g["title"] for g in spec["groups"]][:2] == ["task", "curriculum"]      # the one-seed group stays


def test_a_replaced_row_keeps_its_target():
    spec = json.loads(json.dumps(SPEC))
    spec["tables"][0]["rows"][0]["target"] = {"of": "feature KD only", "at_least": 0.9}
    spec = commit_result.register(spec, "task, seeds 0-1", "c", ["a", "b"], "Table 5", "task KD only", [], [],
                                  replace_row=True)
    assert spec["tables"][0]["rows"][0] == {"label": "task KD only", "group": "task, seeds 0-1",
                                            "target": {"of": "feature KD only", "at_least": 0.9}}
