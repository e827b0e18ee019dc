"""Progress of a run: a live bar on a terminal, plain timestamped lines in a log.

A redrawn bar is right for a person at a terminal and wrong for CI, `nohup` or a log
file, where every redraw becomes bytes. When the stream is not a terminal the
progress is one line per finished route and one every `period` seconds.
"""
from __future__ import annotations

import sys
import time
from typing import TextIO

from tqdm import tqdm


def _clock(seconds: float) -> str:
    m, s = divmod(int(seconds), 60)
    h, m = divmod(m, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


class RunProgress:
    """`update()` when a route finishes, `status(text)` as often as you like, `close()` at the end.
    Off a terminal, a finished route is written with the next status (so the line is current)."""

    def __init__(self, total: int, initial: int = 0, enabled: bool = True, stream: TextIO | None = None,
                 period: float = 10.0, unit: str = "route") -> None:
        self.stream = stream or sys.stderr
        self.total, self.count, self.enabled, self.period, self.unit = total, initial, enabled, period, unit
        self.text = ""
        self.pending = False  # a route finished since the last line
        self.start = self.last_line = time.monotonic()
        self.initial = initial
        interactive = enabled and hasattr(self.stream, "isatty") and self.stream.isatty()
        self.bar = tqdm(total=total, initial=initial, file=self.stream, unit=unit, dynamic_ncols=True) \
            if interactive else None

    def status(self, text: str) -> None:
        self.text = text
        if self.bar is not None:
            self.bar.set_postfix_str(text)
        elif self.enabled and (self.pending or time.monotonic() - self.last_line >= self.period):
            self._line()

    def update(self, n: int = 1) -> None:
        self.count += n
        if self.bar is not None:
            self.bar.update(n)
        else:
            self.pending = True

    def _line(self) -> None:
        now = time.monotonic()
        elapsed, finished = now - self.start, self.count - self.initial
        eta = elapsed / finished * (self.total - self.count) if finished else None
        self.stream.write(f"[{self.count}/{self.total} {self.unit}s] {_clock(elapsed)} elapsed"
                          f"{f', eta {_clock(eta)}' if eta is not None else ''}"
                          f"{f' | {self.text}' if self.text else ''}\n")
        self.stream.flush()
        self.last_line, self.pending = now, False

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
        elif self.enabled and self.pending:
            self._line()
