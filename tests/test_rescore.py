"""Re-scoring a finished run from its traces gives what a live run scores; refusals name the file."""
import json
import shutil

import pytest

from drivebench.reports.tables import load_run
from drivebench.runner.evaluate import RunError
from drivebench.runner.rescore import rescore
from drivebench.runner.trace import load_trace
from tests.test_runner import run, short_suite  # noqa: F401 - the fixture


@pytest.fixture(scope="module")
def kerb_run(short_suite, tmp_path_factory):  # noqa: F811
    """The expert pulled to the right on the urban route: onto the sidewalk and into what is behind it."""
    out = tmp_path_factory.mktemp("kerb") / "run"
    run(short_suite, out, agent="tests.fake_agents:KerbAgent", routes="2")
    return out


def test_replaying_the_trace_scores_what_the_live_run_scored(kerb_run, tmp_path):
    trace = load_trace(kerb_run / "traces" / "route_2_rep0.npz")
    kinds = {c["other_kind"] for e in trace["events"] for c in e["contacts"]}
    _, _, live = load_run(kerb_run)
    assert "sidewalk" in kinds and live[0].count("collisions_layout") > 0   # both rules had work to do
    rescore(kerb_run, tmp_path / "again")
    res, run_json, again = load_run(tmp_path / "again")
    assert [r.to_json() for r in again] == [r.to_json() for r in live]
    assert run_json["rescored_from"]["folder"] == str(kerb_run)


def test_a_run_scored_by_the_old_rule_counts_fewer_collisions_by_todays(kerb_run, tmp_path):
    old = tmp_path / "old"
    shutil.copytree(kerb_run, old)
    record = old / "records" / "route_2_rep0.json"
    data = json.loads(record.read_text())
    data["infractions"].append({"key": "collisions_layout", "position": [0.0, 0.0], "time": 0.5,
                                "message": "Agent collided against object with type=static.sidewalk and id=3 at "
                                           "(x=0.000, y=0.000, z=0.000)"})   # what rule 1 also counted
    record.write_text(json.dumps(data))
    rescore(old, tmp_path / "new")
    _, _, new = load_run(tmp_path / "new")
    _, _, live = load_run(kerb_run)
    assert sum(i["key"] == "collisions_layout" for i in data["infractions"]) == live[0].count("collisions_layout") + 1
    assert new[0].count("collisions_layout") == live[0].count("collisions_layout")
    assert new[0].score_penalty == live[0].score_penalty


def test_collisions_without_a_trace_are_refused_by_name(kerb_run, tmp_path):
    bare = tmp_path / "bare"
    shutil.copytree(kerb_run, bare)
    shutil.rmtree(bare / "traces")
    with pytest.raises(RunError, match="route_2_rep0.json.*no trace"):
        rescore(bare, tmp_path / "out")
    assert not (tmp_path / "out").exists()
    with pytest.raises(RunError, match="the run itself"):
        rescore(kerb_run, kerb_run)
