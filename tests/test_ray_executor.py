"""`--executor ray` on a local Ray with 2 CPUs: the same records as the local workers for the same
seed, the same crash isolation (a hung agent is caught by the watchdog, the suite goes on), and
collection through Ray writes the same frames."""
import json

import numpy as np
import pytest

from agents.training.collect import CollectConfig, collect
from agents.training.frames import read_archive
from drivebench.runner.ray_executor import LOCAL_RAY
from tests.test_runner import run, short_suite, strip_wall  # noqa: F401 - short_suite is a fixture

ray = pytest.importorskip("ray")


@pytest.fixture(scope="module", autouse=True)
def local_ray():
    ray.init(num_cpus=2, **LOCAL_RAY)
    yield
    ray.shutdown()


def test_ray_tasks_give_the_local_workers_records(short_suite, tmp_path):  # noqa: F811
    local = run(short_suite, tmp_path / "local", routes="0,2", workers=2)
    on_ray = run(short_suite, tmp_path / "ray", routes="0,2", workers=2, executor="ray")
    assert strip_wall(on_ray) == strip_wall(local)
    assert [r["status"] for r in on_ray["_checkpoint"]["records"]] == ["Completed"] * 2
    assert sorted(p.name for p in (tmp_path / "ray" / "traces").glob("*.npz")) == \
        ["route_0_rep0.npz", "route_2_rep0.npz"]


def test_a_hung_agent_on_ray_is_caught_and_the_suite_goes_on(short_suite, tmp_path):  # noqa: F811
    res = run(short_suite, tmp_path / "h", agent="tests.fake_agents:HangingAgent", routes="0,1", step_timeout=10.0,
              workers=2, executor="ray")      # a Ray worker's first start takes seconds on 2 busy cores
    assert [r["status"] for r in res["_checkpoint"]["records"]] == ["Failed - Agent crashed"] * 2
    rec = json.loads((tmp_path / "h" / "records" / "route_0_rep0.json").read_text())
    assert "watchdog" in rec["message"] and rec["duration_game"] == pytest.approx(0.9)  # as the local workers


def test_collection_through_ray_writes_the_same_frames(tmp_path):
    kw = dict(suite="mini", routes="0-1", max_steps=60, workers=2)
    collect(CollectConfig(out=str(tmp_path / "local"), **kw), progress=False)
    collect(CollectConfig(out=str(tmp_path / "ray"), executor="ray", **kw), progress=False)
    for name in ("route_0.npz", "route_1.npz"):
        a, b = read_archive(tmp_path / "local" / "routes" / name), read_archive(tmp_path / "ray" / "routes" / name)
        assert a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)
