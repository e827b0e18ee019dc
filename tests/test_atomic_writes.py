"""Every writer of records, cards and pages goes through one write-then-rename: the old file survives a
failed write, and nothing temporary is left beside it."""
import json

import pandas as pd
import pytest

from drivebench.scoring.records import (copy_file_atomic, replace_atomically, write_csv_atomic, write_json_atomic,
                                        write_text_atomic)


def test_each_writer_replaces_the_file_whole(tmp_path):
    write_json_atomic(tmp_path / "a.json", {"b": 1, "a": [1, 2]})
    assert json.loads((tmp_path / "a.json").read_text()) == {"a": [1, 2], "b": 1}
    write_text_atomic(tmp_path / "a.txt", "page\n")
    write_csv_atomic(tmp_path / "a.csv", pd.DataFrame({"x": [1, 2]}))
    assert pd.read_csv(tmp_path / "a.csv")["x"].tolist() == [1, 2]
    copy_file_atomic(tmp_path / "a.txt", tmp_path / "b.txt")
    assert (tmp_path / "b.txt").read_text() == "page\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv", "a.json", "a.txt", "b.txt"]


def test_a_failed_write_keeps_the_old_file_and_leaves_nothing_beside_it(tmp_path):
    path = tmp_path / "results.json"
    path.write_text("old")

    def half_then_fail(tmp):
        tmp.write_text("half")
        raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        replace_atomically(path, half_then_fail)
    assert path.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["results.json"]
    with pytest.raises(FileNotFoundError):
        copy_file_atomic(tmp_path / "missing.safetensors", path)
    assert path.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["results.json"]
