"""A report as a list of blocks, rendered to Markdown (figures linked) and to self-contained HTML
(figures embedded as base64), so that both carry exactly the same content."""

from __future__ import annotations

import base64
import html
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Document:
    """Blocks in order: ('h', level, text), ('p', text), ('table', header, rows), ('img', path, caption)."""

    title: str
    blocks: list[tuple] = field(default_factory=list)

    def heading(self, text: str, level: int = 2) -> None:
        self.blocks.append(("h", level, text))

    def paragraph(self, text: str) -> None:
        self.blocks.append(("p", text))

    def table(self, header: list[str], rows: list[list[str]]) -> None:
        self.blocks.append(("table", header, rows))

    def image(self, path: Path, caption: str) -> None:
        """``path`` relative to the report's folder."""
        self.blocks.append(("img", path, caption))

    def images(self) -> list[Path]:
        return [block[1] for block in self.blocks if block[0] == "img"]

    def to_markdown(self) -> str:
        out = [f"# {self.title}", ""]
        for block in self.blocks:
            if block[0] == "h":
                out += ["#" * block[1] + " " + block[2], ""]
            elif block[0] == "p":
                out += [block[1], ""]
            elif block[0] == "table":
                header, rows = block[1], block[2]
                out.append("| " + " | ".join(header) + " |")
                out.append("|" + "---|" * len(header))
                out += ["| " + " | ".join(row) + " |" for row in rows]
                out.append("")
            else:
                out += [f"![{block[2]}]({Path(block[1]).as_posix()})", ""]
        return "\n".join(out)

    def to_html(self, base_dir: Path) -> str:
        """Self-contained HTML; images are read from ``base_dir`` and embedded."""
        out = [
            "<!DOCTYPE html>",
            '<html lang="en"><head><meta charset="utf-8">',
            f"<title>{html.escape(self.title)}</title>",
            "<style>body{font-family:sans-serif;max-width:1200px;margin:auto;padding:1em}"
            "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 6px;"
            "font-size:90%}th{background:#eee}img{max-width:100%}.FAIL{color:#b00;font-weight:bold}"
            ".pass{color:#060}</style></head><body>",
            f"<h1>{html.escape(self.title)}</h1>",
        ]
        for block in self.blocks:
            if block[0] == "h":
                out.append(f"<h{block[1]}>{html.escape(block[2])}</h{block[1]}>")
            elif block[0] == "p":
                out.append(f"<p>{html.escape(block[1])}</p>")
            elif block[0] == "table":
                out.append("<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in block[1]) + "</tr>")
                for row in block[2]:
                    cells = "".join(f'<td class="{html.escape(c)}">{html.escape(c)}</td>' for c in row)
                    out.append(f"<tr>{cells}</tr>")
                out.append("</table>")
            else:
                payload = base64.b64encode((base_dir / block[1]).read_bytes()).decode("ascii")
                caption = html.escape(block[2])
                out.append(
                    f'<figure><img alt="{caption}" src="data:image/png;base64,{payload}">'
                    f"<figcaption>{caption}</figcaption></figure>"
                )
        out.append("</body></html>")
        return "\n".join(out)
