"""One writer per results folder: a lock file holding the writer's pid and host.

A second `evaluate --resume` into a folder that a live run is writing would drive the
same routes again and race on the results files; it is refused instead. A lock left by
a process that no longer exists on this host (killed with SIGKILL) is taken over.
"""
from __future__ import annotations

import json
import os
import socket
import time
from pathlib import Path

LOCK_FILE = ".lock"


class FolderLocked(ValueError):
    """Another live process writes this folder."""


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


class RunLock:
    """`with RunLock(folder):` holds the folder for this process."""

    def __init__(self, folder: str | Path) -> None:
        self.path = Path(folder) / LOCK_FILE
        self.held = False

    def acquire(self) -> None:
        me = {"pid": os.getpid(), "host": socket.gethostname(), "since": time.strftime("%Y-%m-%d %H:%M:%S")}
        for _ in range(2):
            try:
                fd = os.open(self.path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            except FileExistsError:
                holder = self._holder()
                if holder is not None and (holder.get("host") != me["host"] or _alive(int(holder.get("pid", -1)))):
                    raise FolderLocked(f"{self.path.parent} is being written by another drivebench (pid "
                                       f"{holder.get('pid')} on {holder.get('host')}, since {holder.get('since')}); "
                                       f"wait for it to finish or stop it, or choose another --out") from None
                self.path.unlink(missing_ok=True)  # stale: its writer is gone
                continue
            with os.fdopen(fd, "w") as f:
                json.dump(me, f)
            self.held = True
            return
        raise FolderLocked(f"{self.path}: could not take the lock; remove the file if no run is writing there")

    def _holder(self) -> dict | None:
        try:
            return json.loads(self.path.read_text())
        except (OSError, ValueError):
            return None  # half-written or vanished: treat as stale

    def release(self) -> None:
        if self.held:
            self.path.unlink(missing_ok=True)
            self.held = False

    def __enter__(self) -> "RunLock":
        self.acquire()
        return self

    def __exit__(self, *exc) -> None:
        self.release()
