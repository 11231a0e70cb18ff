"""A dependency-free progress bar on stderr for runs longer than a few seconds."""

from __future__ import annotations

import sys
import time
from typing import TextIO


class ProgressBar:
    """``[#####-----] 3/6 cases  12.3 s`` redrawn in place; a plain line per update when not a TTY."""

    def __init__(self, total: float, label: str, unit: str = "", stream: TextIO | None = None, width: int = 30):
        self.total = max(float(total), 1e-12)
        self.label = label
        self.unit = unit
        self.stream = stream or sys.stderr
        self.width = width
        self.started = time.perf_counter()
        self._last_drawn = -1.0
        self._interactive = hasattr(self.stream, "isatty") and self.stream.isatty()

    def update(self, done: float) -> None:
        """Show that ``done`` of ``total`` is finished (redraws at most every 0.2 s on a TTY)."""
        now = time.perf_counter()
        final = done >= self.total
        if self._interactive and not final and now - self._last_drawn < 0.2:
            return
        if not self._interactive and not final and now - self._last_drawn < 5.0:
            return
        self._last_drawn = now
        fraction = min(done / self.total, 1.0)
        filled = int(round(fraction * self.width))
        bar = "#" * filled + "-" * (self.width - filled)
        text = f"{self.label} [{bar}] {done:.4g}/{self.total:.4g}{self.unit}  {now - self.started:.1f} s"
        end = "\n" if (final or not self._interactive) else ""
        self.stream.write(("\r" if self._interactive else "") + text + end)
        self.stream.flush()
