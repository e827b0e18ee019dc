"""Which code made a result: the git commit of the checkout drivebench runs from, so that data,
weights and results name the world and expert they came from (a later world fix changes them)."""
from __future__ import annotations

import subprocess
from functools import lru_cache
from pathlib import Path

from drivebench import __version__

ROOT = Path(__file__).resolve().parents[1]


@lru_cache(maxsize=1)
def code_commit() -> str:
    """`<commit>` of the checkout, `<commit>+dirty` with uncommitted changes to tracked files, or
    `drivebench <version>` outside a git checkout (an installed copy)."""
    try:
        head = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=ROOT, capture_output=True,
                              text=True, timeout=10)
        if head.returncode != 0:
            return f"drivebench {__version__}"
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                               capture_output=True, text=True, timeout=10).stdout.strip()
        return head.stdout.strip() + ("+dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return f"drivebench {__version__}"
