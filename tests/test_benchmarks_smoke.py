"""Every benchmark script runs to its end at a tiny size and prints its table (issue 16).

A label or API change in the code a script measures breaks the script; these runs catch that.
The scripts' numbers are not checked (speed is measured by running them in full, not here). The
scripts run as the README says (``python benchmarks/NAME.py``, a new process each, from the
repository), two at a time (the suite itself runs on one core), longest first. Measured on the
shared 2-core machine at a load average of 6-8: 100 s of CPU for all sixteen, 251 s of wall time
(multibody_speed and shape_gates about 18 s of CPU each, most of it compiling mesh3d's numba
contact, every other script 1-7 s); on two idle cores that is about 50 s.
"""

from __future__ import annotations

import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TIMEOUT_S = 600  # per script; a smoke run takes 2-30 s of CPU, the rest is waiting on a loaded machine

# script: (arguments, lines of its table that must appear: the header and one row of each part)
SMOKE = {
    "multibody_speed": (["--smoke"], ["variant", "mesh3d ", "torus3d (healthy, spatial, all C++)",
                                       "planar, dt 1e-5", "mesh3d / torus3d =", "height field of two-defects-20deg",
                                       "profile of planar: polyline contact"]),
    "shape_gates": (["--short", "--diameters-mm", "0.1778"], ["pit 0.1778 mm dia.", "lumped pit / notch",
                                                              "lumped / mesh3d pit (dB)", "signature diff. notch"]),
    "contact_speed": (["--smoke"], ["32 x 32 solve, outer 49 N", "edge sweep: 5 positions", "height field",
                                    "law comparison: 5 positions", "multibody-mesh3d-rigid",
                                    "whole comparison (half-space +"]),
    "contact_fe_speed": (["--smoke"], ["FE model of notch 0.2 x 0.1 mm", "FE model built (target <= 300 s)",
                                       "half-space sweep, 5 positions", "fe sweep, 5 positions",
                                       "fe / half-space sweep CPU ="]),
    "cwru_jitter": (["--jitters", "0", "0.01", "--seeds", "1", "--cases", "cwru-or007-6"],
                    ["band: model", "cwru-or007-6   lumped", "mean max|signature difference| over the seeds",
                     "closer"]),
    "cwru_load_sweep": (["--smoke"], ["load N case", "lumped signature", "     50 cwru-or007-3"]),
    "lumped_first_run": (["--smoke"], ["first lumped.simulate of two-defects-20deg", "cold (empty numba cache)",
                                       "warm (cache written)", "median of the cold processes"]),
    "cli_outputs_speed": (["--smoke"], ["bearing-xcheck lumped, two-defects-20deg at 0.35 s and 0.3 s",
                                        "ms / sim. s", "target <= 50 ms per simulated second",
                                        "this checkout in this process, CPU per simulated second: model"]),
    "lumped_speed": (["--smoke"], ["method", "lumped RK4, 100 kHz out", "solve_ivp RK45 rtol 1e-6",
                                   "3-DOF over 2-DOF"]),
    "cwru_clock_angles": (["--smoke"], ["recordings (envelope", "o'clock  lines", "healthy", "   90 deg"]),
    "meshes_speed": (["--smoke"], ["total", "solids (triangles, volume mm^3):", "band:",
                                   "notches measured back", "ring with 5 pits / partial notches"]),
    "general_contact_diagnostics": (["--smoke"], ["default band (+-0.505 mm): exponent",
                                                  "+-0.08 mm band, ball 0.0 column on"]),
    "cwru_load_state": (["--smoke"], ["cwru-or007-3: f_o", "OR007 common contact angle", "identified: P_d =",
                                      "ratios @3/@6, @12/@6: model", "held out: OR021@6 f_o line over OR007@6"]),
    "cwru_line_offsets": (["--smoke"], ["f_r: file", "mains 120 Hz line", "n f_o offsets", "contact angle"]),
    "cwru_kurtogram": (["--smoke"], ["| file | levels | chosen level |", "|---|", ".mat | "]),
    "cli_startup": (["--runs", "1"], ["bearing-xcheck --help, 1 new processes each", "this checkout:",
                                      "heavy packages imported:"]),
    "sweep_speed": (["--smoke"], ["step", "first run: simulate + cache", "rerun: everything from the cache",
                                  "total for the sweep with its lines"]),
}


def _run(name: str) -> subprocess.CompletedProcess:
    environment = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MPLBACKEND="Agg")
    arguments, _ = SMOKE[name]
    return subprocess.run([sys.executable, str(ROOT / "benchmarks" / f"{name}.py"), *arguments], cwd=ROOT,
                          env=environment, capture_output=True, text=True, timeout=TIMEOUT_S)


@pytest.fixture(scope="module")
def smoke_runs() -> dict[str, subprocess.CompletedProcess]:
    """Every script's smoke run, two at a time, in the order of ``SMOKE`` (longest first)."""
    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(zip(SMOKE, pool.map(_run, SMOKE)))


def test_every_benchmark_has_a_smoke_run():
    assert set(SMOKE) == {path.stem for path in (ROOT / "benchmarks").glob("*.py")}


@pytest.mark.parametrize("name", list(SMOKE))
def test_benchmark_runs_to_its_end(name: str, smoke_runs):
    result = smoke_runs[name]
    assert result.returncode == 0, f"{name} exited {result.returncode}:\n{result.stdout[-2000:]}\n{result.stderr[-4000:]}"
    missing = [line for line in SMOKE[name][1] if line not in result.stdout]
    assert not missing, f"{name} did not print {missing}:\n{result.stdout[-3000:]}"
