"""The HTML report opens in a real headless browser (Debian's chromium) with every figure decoded.

The browser comes with the README's test command: where chromium is absent, the ``browser``
fixture installs Debian's package itself (``apt-get install chromium``, as root; the first run
takes about a minute). A browser engine from PyPI was tried and does not work on a fresh machine:
PyQt6-WebEngine's QtWebEngineProcess and Qt libraries link system libraries that a fresh Debian
python image lacks (libnss3, libasound2, libxkbcommon0, libgl1, libegl1, libgbm1, libx11-6,
libfontconfig1, libxcomposite1, libxdamage1, libxrandr2, libxtst6, ...), which is what Debian's
chromium package brings as its dependencies. Where it cannot be installed (not root, no apt-get)
this test fails and says what to install; it does not skip.
"""

import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

from comparisons.cli.commands import main

PROBE = """
<script>
window.addEventListener('error', e => document.body.setAttribute('data-errors', 'yes'));
// Decoded means: complete, wider than 100 px, and every pixel opaque once drawn (synchronously, in
// the load handler: no promise left pending when the DOM is dumped). The report's figures are
// opaque PNGs; chromium draws a truncated or corrupted PNG partially (complete, with its header's
// width) and leaves the rows it could not decode transparent.
const opaque = image => {
  const canvas = document.createElement('canvas');
  [canvas.width, canvas.height] = [image.naturalWidth, image.naturalHeight];
  const context = canvas.getContext('2d');
  context.drawImage(image, 0, 0);
  const pixels = context.getImageData(0, 0, canvas.width, canvas.height).data;
  for (let i = 3; i < pixels.length; i += 4) if (pixels[i] !== 255) return false;
  return true;
};
window.addEventListener('load', () => {
  const images = Array.from(document.images);
  const decoded = images.filter(i => i.complete && i.naturalWidth > 100 && opaque(i));
  document.body.setAttribute('data-images', images.length);
  document.body.setAttribute('data-decoded', decoded.length);
});
</script>
"""


def _installed_chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def browser() -> str:
    """Path of Debian's chromium, installed with apt-get (as root) when it is absent."""
    found = _installed_chromium()
    if found:
        return found
    if not shutil.which("apt-get") or os.geteuid() != 0:
        pytest.fail("chromium is needed for this test and could not be installed here (it needs root and apt-get): "
                    "install Debian's chromium (apt-get install chromium) or the distribution's equivalent")
    environment = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    wait_for_lock = ["-o", "DPkg::Lock::Timeout=600"]  # another apt-get (or a parallel test run) may hold the lock
    for command in (["apt-get", *wait_for_lock, "update", "-qq"],
                    ["apt-get", *wait_for_lock, "install", "-y", "-qq", "--no-install-recommends", "chromium"]):
        result = subprocess.run(command, capture_output=True, text=True, env=environment, timeout=1200, check=False)
        assert result.returncode == 0, f"{' '.join(command)} failed (chromium is needed for this test):\n{result.stderr[-2000:]}"
    found = _installed_chromium()
    assert found, "apt-get installed chromium but no chromium executable is on PATH"
    return found


def test_report_html_opens_with_every_figure_decoded(tmp_path, browser):
    out = tmp_path / "report"
    assert main(["compare", "two-defects-20deg", "--out", str(out), "--models", "lumped"]) == 0
    html = (out / "report.html").read_text()
    figures = [p for p in (out / "figures").iterdir() if p.suffix == ".png"]
    assert html.count("data:image/png;base64,") == len(figures) >= 4
    decoded = _open_and_probe(browser, html, tmp_path / "probe.html")
    assert decoded == {"images": str(len(figures)), "decoded": str(len(figures)), "errors": None}
    assert Path(out / "report.md").read_text().count("![") == len(figures)
    # Negative controls: the probe counts a figure whose PNG data is cut short (chromium draws its top
    # rows only) or is not a PNG at all as not decoded.
    start = html.index("data:image/png;base64,") + len("data:image/png;base64,")
    broken = html[:start] + html[start : start + 400] + html[html.index('"', start) :]
    garbage = html[:start] + "iVBORw0KGgoAAAANSUhEUgAA" + html[html.index('"', start) :]
    for name, damaged in (("cut", broken), ("garbage", garbage)):
        probed = _open_and_probe(browser, damaged, tmp_path / f"{name}.html")
        assert probed == {"images": str(len(figures)), "decoded": str(len(figures) - 1), "errors": None}, name


def _open_and_probe(browser: str, html: str, path: Path) -> dict[str, str | None]:
    """Load ``html`` with the probe in headless chromium; the probe's counts of images and decoded
    images and whether a script error fired, read back from the dumped DOM."""
    path.write_text(html.replace("</body>", PROBE + "</body>"))
    with tempfile.TemporaryDirectory() as profile:
        result = subprocess.run(
            [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             f"--user-data-dir={profile}", "--virtual-time-budget=5000", "--dump-dom", path.as_uri()],
            capture_output=True, text=True, timeout=120, check=False,
        )
    assert result.returncode == 0, result.stderr[-2000:]
    body = re.search(r"<body([^>]*)>", result.stdout).group(1)
    found = {key: re.search(rf'data-{key}="([^"]*)"', body) for key in ("images", "decoded", "errors")}
    return {key: match.group(1) if match else None for key, match in found.items()}
