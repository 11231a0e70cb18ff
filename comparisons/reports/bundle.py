"""The one writer of a report folder: figures, ``<stem>.md``, ``<stem>.html`` and a JSON summary,
staged beside the folder and moved in only when whole (shared by the cross-check report, the
studies and the assumptions report)."""

from __future__ import annotations

import json
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from matplotlib.figure import Figure

from cases.atomic_io import staged_folder, write_text_atomic
from comparisons.reports.document import Document
from comparisons.reports.figures import save_figure


@dataclass
class Bundle:
    """A report being written: its document, its staging folder and its JSON summary.

    ``figure()`` saves a figure under ``figures/`` and adds it to a document; ``files`` lists
    further files (relative paths) a caller wrote into ``stage`` itself.
    """

    stage: Path
    document: Document
    summary: Any = None
    files: list[Path] = field(default_factory=list)
    written: list[Path] = field(default_factory=list)

    def figure(self, name: str, figure: Figure, caption: str, document: Document | None = None) -> Path:
        """Save ``figure`` as ``figures/<name>.png`` and show it in ``document`` (default: the report)."""
        relative = Path("figures") / f"{name}.png"
        save_figure(figure, self.stage / relative)
        (document or self.document).image(relative, caption)
        return relative


@contextmanager
def report_bundle(out_dir: Path, title: str, stem: str, summary_name: str | None = None) -> Iterator[Bundle]:
    """Yield a :class:`Bundle`; on success write ``<stem>.md``, ``<stem>.html`` and the summary
    (``summary_name``, default ``<stem>.json``) and move everything into ``out_dir``.

    A failure anywhere leaves ``out_dir`` exactly as it was. After the block, ``bundle.written``
    lists the files written (paths in ``out_dir``).
    """
    out_dir = Path(out_dir)
    summary_name = summary_name or f"{stem}.json"
    with staged_folder(out_dir) as stage:
        bundle = Bundle(stage, Document(title))
        yield bundle
        write_text_atomic(stage / f"{stem}.md", bundle.document.to_markdown())
        write_text_atomic(stage / f"{stem}.html", bundle.document.to_html(stage))
        write_text_atomic(stage / summary_name, json.dumps(bundle.summary, indent=2) + "\n")
        names = [*bundle.document.images(), *bundle.files, f"{stem}.md", f"{stem}.html", summary_name]
    bundle.written = [out_dir / name for name in names]
