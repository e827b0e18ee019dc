"""`drivebench collect`: archives with the preset's sizes, labels from the driven trajectory, recovery
bursts kept out of every label, resume, determinism and clear errors."""
import json

import numpy as np
import pandas as pd
import pytest

from agents.training.collect import CollectConfig, CollectError, collect
from agents.training.frames import MEASUREMENTS, WAYPOINTS, read_archive
from drivebench.environment import environment
from drivebench.world.geometry import to_local

SHORT = dict(suite="mini", routes="0", max_steps=260)


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    out = tmp_path_factory.mktemp("data") / "d"
    totals = collect(CollectConfig(out=str(out), **SHORT), progress=False)
    return out, totals


def test_archive_holds_every_modality_at_the_presets_size(dataset):
    out, totals = dataset
    a = read_archive(out / "routes" / "route_0.npz")
    n = len(a["step"])
    assert totals["frames"] == n > 20
    assert a["rgb"].shape == (n, 48, 192, 3) and a["rgb"].dtype == np.uint8
    assert a["depth"].shape == (n, 48, 192) and a["semantics"].max() <= 6
    assert a["lidar_bev"].shape[0] == n and a["lidar_bev"].shape[2:] == (64, 64)
    assert a["bev_semantics"].shape == (n, 64, 64)
    assert a["waypoints"].shape == (n, WAYPOINTS, 2) and a["measurements"].shape == (n, len(MEASUREMENTS))
    index = pd.read_parquet(out / "index.parquet")
    assert len(index) == n and set(index.columns) >= {"route", "frame", "town", "speed", "command"}


def test_waypoint_labels_are_where_the_ego_drove_half_a_second_apart(dataset):
    out, _ = dataset
    a = read_archive(out / "routes" / "route_0.npz")
    step, m = a["step"], a["measurements"]
    pos, heading = m[:, 1:3], m[:, 3]
    checked = 0
    for i in range(len(step)):
        later = [np.flatnonzero(step == step[i] + 5 * (k + 1)) for k in range(WAYPOINTS)]
        if all(len(j) for j in later):
            expect = to_local(np.stack([pos[j[0]] for j in later]), pos[i], float(heading[i]))
            np.testing.assert_allclose(a["waypoints"][i], expect, atol=1e-3)
            checked += 1
    assert checked > 10


def test_no_kept_frame_or_its_label_window_lies_in_a_recovery_burst(dataset):
    out, _ = dataset
    meta = json.loads((out / "routes" / "route_0.json").read_text())
    assert meta["bursts"]                                          # 26 s of driving: at least one burst
    for s in read_archive(out / "routes" / "route_0.npz")["step"]:
        assert all(s + 20 < a or s > b for a, b in meta["bursts"])


def test_same_seed_same_frames_and_resume_fills_in_a_missing_route(tmp_path, dataset):
    out, _ = dataset
    again = tmp_path / "again"
    collect(CollectConfig(out=str(again), **SHORT), progress=False)
    a, b = read_archive(out / "routes" / "route_0.npz"), read_archive(again / "routes" / "route_0.npz")
    assert all(np.array_equal(a[k], b[k]) for k in a)
    (again / "routes" / "route_0.json").unlink()                  # as if killed before the route finished
    config = again / "collect.json"
    written = json.loads(config.read_text())
    other_host = {**written["environment"][0], "cpu": "another CPU"}  # the first part written on another machine
    config.write_text(json.dumps({**written, "environment": [other_host]}))
    collect(CollectConfig(out=str(again), resume=True, **SHORT), progress=False)
    assert np.array_equal(read_archive(again / "routes" / "route_0.npz")["rgb"], a["rgb"])
    assert json.loads(config.read_text())["environment"] == [other_host, environment()]   # every host that wrote


def test_an_existing_collection_is_not_overwritten_nor_resumed_with_other_settings(dataset):
    out, _ = dataset
    with pytest.raises(CollectError, match="pass --resume"):
        collect(CollectConfig(out=str(out), **SHORT), progress=False)
    with pytest.raises(CollectError, match="hz 2.0 -> 1.0"):
        collect(CollectConfig(out=str(out), resume=True, hz=1.0, **SHORT), progress=False)
    with pytest.raises(CollectError, match="--recovery"):
        CollectConfig(recovery="shift")
    assert json.loads((out / "collect.json").read_text())["ego_model"] == "bicycle"
    with pytest.raises(CollectError, match="ego_model 'bicycle' -> 'carla-fit'"):
        collect(CollectConfig(out=str(out), resume=True, ego_model="carla-fit", **SHORT), progress=False)
    with pytest.raises(CollectError, match="--ego-model 'go-kart'"):
        CollectConfig(ego_model="go-kart")


def test_a_folder_from_before_the_target_rule_option_is_not_resumed_with_the_new_rule(dataset, tmp_path):
    """Its frames were made with 7.5 m (the field is absent): resuming it with today's 4 m would mix two
    target-point rules in one dataset."""
    import json
    import shutil
    out, _ = dataset
    old = tmp_path / "old"
    shutil.copytree(out, old)
    meta = json.loads((old / "collect.json").read_text())
    assert meta["target_min_distance"] == 4.0
    del meta["target_min_distance"]
    (old / "collect.json").write_text(json.dumps(meta))
    with pytest.raises(CollectError, match="target_min_distance 7.5 -> 4.0"):
        collect(CollectConfig(out=str(old), resume=True, **SHORT), progress=False)
    meta["target_min_distance"] = 4.0        # and one from before the target plan option: the route file's points
    assert meta.pop("target_plan") == "leaderboard"
    (old / "collect.json").write_text(json.dumps(meta))
    with pytest.raises(CollectError, match="target_plan 'route' -> 'leaderboard'"):
        collect(CollectConfig(out=str(old), resume=True, **SHORT), progress=False)
    with pytest.raises(CollectError, match="--target-plan 'gps'"):
        CollectConfig(target_plan="gps")


def test_a_learned_driver_drives_and_the_expert_labels_its_states_with_its_plan(tmp_path):
    """DAgger (`--driver`): every kept frame's waypoints are the expert's plan on the driver's state,
    on the expert's path (the route here), not where the driver went; takeovers are recorded."""
    import torch
    from agents.models.builders import build_model
    from agents.training.checkpoints import save_weights
    from agents.training.dataset import DrivingDataset, path_labels_for
    from drivebench.routing.suites import load_suite
    from drivebench.routing.planner import plan_route
    from drivebench.world.geometry import to_world
    from drivebench.world.towns import load_town
    torch.manual_seed(0)
    net = build_model("transfuser", "compact")
    ckpt = tmp_path / "driver.safetensors"
    save_weights(ckpt, net, {"model": "transfuser", "preset": "compact",
                             "data": {"target_min_distance": 4.0, "target_plan": "leaderboard"}})
    with pytest.raises(CollectError, match="--recovery none"):
        CollectConfig(driver=str(ckpt))
    from agents.training.dagger import DriverError
    with pytest.raises(DriverError, match="--target-min-distance 4.0"):     # before any route starts
        collect(CollectConfig(out=str(tmp_path / "x"), driver=str(ckpt), recovery="none", target_min_distance=7.5,
                              **SHORT), progress=False)
    assert not (tmp_path / "x").exists()
    out = tmp_path / "dagger"
    collect(CollectConfig(out=str(out), driver=str(ckpt), recovery="none", takeover=1.0, **SHORT), progress=False)
    meta = json.loads((out / "routes" / "route_0.json").read_text())
    a = read_archive(out / "routes" / "route_0.npz")
    assert len(a["step"]) == 52 and meta["bursts"] == []            # every 5th step of 260, none skipped
    expert_steps = sum(b - a + 1 for a, b in meta["takeovers"])
    assert 0 < expert_steps < 200                                   # both drove (the random driver leaves its lane)
    spec = load_suite("mini")[0]
    route = plan_route(load_town(spec.town), spec.waypoints)
    m = a["measurements"]
    on_route = [float(np.min(np.linalg.norm(route.points[:, None] - to_world(a["waypoints"][i], m[i, 1:3], float(m[i, 3])),
                                            axis=-1), axis=0).max()) for i in range(len(m))]
    assert max(on_route) < 0.6                                      # on the route sampled every metre
    info = json.loads((out / "collect.json").read_text())
    assert info["driver"] == str(ckpt) and info["driver_sha256"]
    cfg = build_model("transfuser", "compact", plan="path").cfg
    with pytest.raises(ValueError, match="learned driver"):
        DrivingDataset(out, "all", augment=None, path=path_labels_for(cfg))
    with pytest.raises(CollectError, match="driver_sha256"):     # other weights do not resume it
        torch.manual_seed(1)
        save_weights(ckpt, build_model("transfuser", "compact"), {"model": "transfuser", "preset": "compact",
                                                                 "data": {"target_min_distance": 4.0}})
        collect(CollectConfig(out=str(out), driver=str(ckpt), recovery="none", takeover=1.0, resume=True, **SHORT),
                progress=False)
