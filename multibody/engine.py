"""The one place that imports Exudyn: its fast build (no range checks, ~10 % faster, same results)."""

from __future__ import annotations

import contextlib
import io
import sys

if "exudyn" not in sys.modules:
    sys.exudynFast = True  # type: ignore[attr-defined]  # read by exudyn at import time

with contextlib.redirect_stdout(io.StringIO()):  # exudyn announces the fast build on stdout
    import exudyn
import exudyn.itemInterface as items  # noqa: E402

__all__ = ["exudyn", "items"]
