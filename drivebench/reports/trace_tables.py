"""Where a per-run report table comes from: the run's traces when it has them, else the CSV that
`benchmarks/commit_result.py` committed beside its results (committed runs keep no traces)."""
from __future__ import annotations

from pathlib import Path
from typing import Callable

import pandas as pd


def saved_table(folder: str | Path, name: str) -> pd.DataFrame | None:
    """A results folder's committed CSV `name` (route ids kept as text, "01" stays "01"), or None."""
    saved = Path(folder) / name
    return pd.read_csv(saved, dtype={"route": str}) if saved.exists() else None


def table_of(folder: str | Path, name: str, from_traces: Callable[[], pd.DataFrame]) -> pd.DataFrame | None:
    """`from_traces()` where the run has its traces, else its committed CSV `name`, else None."""
    if (Path(folder) / "traces").is_dir():
        return from_traces()
    return saved_table(folder, name)
