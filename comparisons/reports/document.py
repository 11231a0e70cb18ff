"""A report as a list of blocks, rendered to Markdown (figures linked) and to self-contained HTML
(figures embedded as base64), so that both carry exactly the same content."""

from __future__ import annotations

import base64
import html
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Document:
    """Blocks in order: ('h', level, text), ('p', text), ('table', header, rows, marked), ('img', path,
    caption), ('banner', text, passed), ('details', summary, Document).

    ``marked``: the (row, column) cells of a table to flag as failing (bold and marked with ✗ in
    Markdown, red in HTML).
    """

    title: str
    blocks: list[tuple] = field(default_factory=list)

    def heading(self, text: str, level: int = 2) -> None:
        self.blocks.append(("h", level, text))

    def paragraph(self, text: str) -> None:
        self.blocks.append(("p", text))

    def table(self, header: list[str], rows: list[list[str]], marked: set[tuple[int, int]] | None = None) -> None:
        self.blocks.append(("table", header, rows, frozenset(marked or ())))

    def banner(self, text: str, passed: bool) -> None:
        """A verdict line set apart at the top (green when ``passed``, red otherwise)."""
        self.blocks.append(("banner", text, passed))

    def details(self, summary: str) -> Document:
        """A collapsible section; returns the document its content is added to."""
        inner = Document(summary)
        self.blocks.append(("details", summary, inner))
        return inner

    def image(self, path: Path, caption: str) -> None:
        """``path`` relative to the report's folder."""
        self.blocks.append(("img", path, caption))

    def images(self) -> list[Path]:
        found = []
        for block in self.blocks:
            if block[0] == "img":
                found.append(block[1])
            elif block[0] == "details":
                found += block[2].images()
        return found

    def to_markdown(self) -> str:
        return "\n".join([f"# {self.title}", "", *self._markdown_blocks()])

    def _markdown_blocks(self) -> list[str]:
        out: list[str] = []
        for block in self.blocks:
            if block[0] == "h":
                out += ["#" * block[1] + " " + block[2], ""]
            elif block[0] == "p":
                out += [block[1], ""]
            elif block[0] == "banner":
                out += [f"> **{'PASS' if block[2] else 'FAIL'}**: {block[1]}", ""]
            elif block[0] == "table":
                header, rows, marked = block[1], block[2], block[3]
                out.append("| " + " | ".join(header) + " |")
                out.append("|" + "---|" * len(header))
                for r, row in enumerate(rows):
                    cells = [f"**{c}** ✗" if (r, k) in marked else c for k, c in enumerate(row)]
                    out.append("| " + " | ".join(cells) + " |")
                out.append("")
            elif block[0] == "details":
                out += ["<details>", f"<summary>{block[1]}</summary>", "", *block[2]._markdown_blocks(), "</details>", ""]
            else:
                out += [f"![{block[2]}]({Path(block[1]).as_posix()})", ""]
        return out

    def to_html(self, base_dir: Path) -> str:
        """Self-contained HTML; images are read from ``base_dir`` and embedded."""
        out = [
            "<!DOCTYPE html>",
            '<html lang="en"><head><meta charset="utf-8">',
            f"<title>{html.escape(self.title)}</title>",
            "<style>body{font-family:sans-serif;max-width:1200px;margin:auto;padding:1em}"
            "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 6px;"
            "font-size:90%}th{background:#eee}img{max-width:100%}.FAIL{color:#b00;font-weight:bold}"
            ".pass{color:#060}td.marked{background:#fdd;color:#b00;font-weight:bold}"
            ".banner{font-size:130%;padding:0.6em 1em;border-radius:4px;margin:0.5em 0}"
            ".banner.ok{background:#e3f6e3;border:2px solid #060}.banner.bad{background:#fde3e3;border:2px solid #b00}"
            "summary{cursor:pointer;font-weight:bold;margin:0.5em 0}</style></head><body>",
            f"<h1>{html.escape(self.title)}</h1>",
        ]
        out += self._html_blocks(base_dir)
        out.append("</body></html>")
        return "\n".join(out)

    def _html_blocks(self, base_dir: Path) -> list[str]:
        out: list[str] = []
        for block in self.blocks:
            if block[0] == "h":
                out.append(f"<h{block[1]}>{html.escape(block[2])}</h{block[1]}>")
            elif block[0] == "p":
                out.append(f"<p>{html.escape(block[1])}</p>")
            elif block[0] == "banner":
                verdict = "PASS" if block[2] else "FAIL"
                out.append(f'<div class="banner {"ok" if block[2] else "bad"}"><b>{verdict}</b>: {html.escape(block[1])}</div>')
            elif block[0] == "table":
                out.append("<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in block[1]) + "</tr>")
                for r, row in enumerate(block[2]):
                    cells = "".join(
                        f'<td class="{"marked" if (r, k) in block[3] else html.escape(c)}">{html.escape(c)}</td>'
                        for k, c in enumerate(row)
                    )
                    out.append(f"<tr>{cells}</tr>")
                out.append("</table>")
            elif block[0] == "details":
                out += [f"<details><summary>{html.escape(block[1])}</summary>", *block[2]._html_blocks(base_dir), "</details>"]
            else:
                payload = base64.b64encode((base_dir / block[1]).read_bytes()).decode("ascii")
                caption = html.escape(block[2])
                out.append(
                    f'<figure><img alt="{caption}" src="data:image/png;base64,{payload}">'
                    f"<figcaption>{caption}</figcaption></figure>"
                )
        return out
