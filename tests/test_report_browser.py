"""The HTML report opens in a real headless browser (Debian's chromium) with every figure decoded.

chromium is a system prerequisite of the test suite (README; .ci/run installs it); without it
this test fails and says so, it does not skip.
"""

import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from comparisons.cli.commands import main

PROBE = """
<script>
window.addEventListener('error', e => document.body.setAttribute('data-errors', 'yes'));
window.addEventListener('load', () => {
  const images = Array.from(document.images);
  document.body.setAttribute('data-images', images.length);
  document.body.setAttribute('data-decoded', images.filter(i => i.complete && i.naturalWidth > 100).length);
});
</script>
"""


def chromium() -> str:
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    assert found, "chromium is needed for this test: apt-get install chromium (see README)"
    return found


def test_report_html_opens_with_every_figure_decoded(tmp_path):
    out = tmp_path / "report"
    assert main(["compare", "two-defects-20deg", "--out", str(out), "--models", "lumped"]) == 0
    html = (out / "report.html").read_text()
    figures = [p for p in (out / "figures").iterdir() if p.suffix == ".png"]
    assert html.count("data:image/png;base64,") == len(figures) >= 4
    probe = tmp_path / "probe.html"
    probe.write_text(html.replace("</body>", PROBE + "</body>"))
    with tempfile.TemporaryDirectory() as profile:
        result = subprocess.run(
            [chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={profile}", "--virtual-time-budget=5000", "--dump-dom", probe.as_uri()],
            capture_output=True, text=True, timeout=120, check=False,
        )
    assert result.returncode == 0, result.stderr[-2000:]
    body = re.search(r"<body([^>]*)>", result.stdout).group(1)
    assert f'data-images="{len(figures)}"' in body
    assert f'data-decoded="{len(figures)}"' in body
    assert "data-errors" not in body
    assert Path(out / "report.md").read_text().count("![") == len(figures)
