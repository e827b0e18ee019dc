"""The paired bootstrap on DS(A) - DS(B) over routes and seeds, on hand-made cases."""
import numpy as np
import pandas as pd
import pytest

from drivebench.reports.bootstrap import ds_matrix, paired_bootstrap


def test_a_constant_offset_and_a_constant_ratio_have_no_spread():
    rng = np.random.default_rng(1)
    a = rng.uniform(20, 100, size=(3, 36))
    res = paired_bootstrap(a, a - 5.0, resamples=2000)
    assert res.difference == pytest.approx(5.0) and res.difference_interval == pytest.approx((5.0, 5.0))
    res = paired_bootstrap(a, 0.9 * a, resamples=2000)
    assert res.ratio == pytest.approx(0.9) and res.ratio_interval == pytest.approx((0.9, 0.9))


def test_noisy_differences_give_an_interval_around_the_estimate_that_narrows_with_more_routes():
    rng = np.random.default_rng(2)
    widths = []
    for routes in (12, 120):
        a = rng.uniform(40, 100, size=(3, routes))
        b = a - 10 + rng.normal(0, 15, size=a.shape)
        res = paired_bootstrap(a, b, resamples=4000)
        low, high = res.difference_interval
        assert low < res.difference < high
        widths.append(high - low)
    assert widths[1] < widths[0] / 2
    assert paired_bootstrap(a, b, resamples=500, seed=3) == paired_bootstrap(a, b, resamples=500, seed=3)


def test_runs_that_do_not_pair_are_refused():
    with pytest.raises(ValueError, match="one shape"):
        paired_bootstrap(np.ones((3, 5)), np.ones((2, 5)))
    one = pd.DataFrame({"route": ["0", "1", "2"], "DS": [10.0, 20.0, 30.0]})
    m, routes = ds_matrix([one, one.assign(DS=[1.0, 2.0, 3.0])])
    assert routes == ["0", "1", "2"] and m.tolist() == [[10, 20, 30], [1, 2, 3]]
    with pytest.raises(ValueError, match="different routes"):
        ds_matrix([one, one.iloc[:2]])


def test_the_results_document_is_made_from_its_committed_spec(tmp_path):
    """docs/results.md and docs/results_by_run.md regenerate from docs/results/groups.json (the measured
    part, byte for byte, written atomically),
    and a spec naming a folder without results is refused by file and entry."""
    import json
    import subprocess
    import sys
    from pathlib import Path
    root = Path(__file__).resolve().parents[1]
    out = tmp_path / "results.md"
    out.write_text((root / "docs" / "results.md").read_text())
    script = [sys.executable, "benchmarks/write_results_doc.py"]
    done = subprocess.run([*script, "--spec", "docs/results/groups.json", "--out", str(out)], cwd=root,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert out.read_text() == (root / "docs" / "results.md").read_text()
    assert (tmp_path / "results_by_run.md").read_text() == (root / "docs" / "results_by_run.md").read_text()
    assert not list(tmp_path.glob(".*.tmp"))   # written via a temporary file, then renamed
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"groups": [{"title": "x", "folders": [str(tmp_path / "none")]}]}))
    done = subprocess.run([*script, "--spec", str(bad), "--out", str(out)], cwd=root, capture_output=True, text=True)
    assert done.returncode != 0 and f"{bad}: groups[0] (x)" in done.stderr and "no results.json" in done.stderr


def test_a_pair_across_scoring_rules_or_contact_models_is_refused(tmp_path):
    """A bootstrap pair compares two agents in one world: runs scored by other rules or driven in
    another contact model are refused by name, with where the version lives."""
    import json
    import shutil
    import subprocess
    import sys
    from pathlib import Path
    root = Path(__file__).resolve().parents[1]
    base = root / "docs" / "results" / "lightfuser_compact_mini_seed0_pin"
    script = [sys.executable, "benchmarks/write_results_doc.py"]
    for key, other, message in (("contact_model", "slide", "different contact models"),
                                ("ego_model", "carla-fit", "different ego models"),
                                ("scoring_rules", 1, "different rules")):
        changed = tmp_path / key
        shutil.copytree(base, changed)
        run = json.loads((changed / "run.json").read_text())
        run[key] = other
        (changed / "run.json").write_text(json.dumps(run))
        spec = tmp_path / f"{key}.json"
        spec.write_text(json.dumps({"groups": [{"title": "a", "folders": [str(base)]},
                                               {"title": "b", "folders": [str(changed)]}], "pairs": [["a", "b"]]}))
        done = subprocess.run([*script, "--spec", str(spec), "--out", str(tmp_path / "r.md")], cwd=root,
                              capture_output=True, text=True)
        assert done.returncode != 0 and message in done.stderr, done.stderr
