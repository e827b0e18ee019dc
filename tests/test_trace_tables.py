"""A report table comes from the traces when a run has them, else from the committed CSV."""
import pandas as pd

from drivebench.reports.trace_tables import saved_table, table_of


def test_traces_win_over_the_committed_csv(tmp_path):
    (tmp_path / "traces").mkdir()
    pd.DataFrame({"route": ["01"], "n": [1]}).to_csv(tmp_path / "t.csv", index=False)
    fresh = pd.DataFrame({"route": ["02"], "n": [2]})
    assert table_of(tmp_path, "t.csv", lambda: fresh) is fresh


def test_without_traces_the_committed_csv_keeps_route_ids_as_text(tmp_path):
    pd.DataFrame({"route": ["01", "10"], "n": [1, 2]}).to_csv(tmp_path / "t.csv", index=False)
    frame = table_of(tmp_path, "t.csv", lambda: (_ for _ in ()).throw(AssertionError("no traces here")))
    assert list(frame["route"]) == ["01", "10"]


def test_neither_gives_none(tmp_path):
    assert saved_table(tmp_path, "t.csv") is None
    assert table_of(tmp_path, "t.csv", lambda: pd.DataFrame()) is None
