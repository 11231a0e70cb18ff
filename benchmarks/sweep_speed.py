"""A 1000-case lumped sweep (0.3 s simulated each) through the executor, with its cache.

    .venv/bin/python benchmarks/sweep_speed.py [--cases 1000] [--workers 2] [--smoke]

Prints the wall time of the first run (everything computed and cached), of the rerun
(everything read from the cache) and of the lines of every case. Target: <= 60 s in all.
``--smoke``: 20 cases on one worker (the CI smoke test: the script runs to its end).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from comparisons.runs.executor import run_jobs
from comparisons.runs.progress import ProgressBar
from comparisons.runs.specs import ModelSpec
from comparisons.signals.response_lines import response_lines
from comparisons.studies.sweep import sweep_cases


def sweep(count: int):
    """``count`` variants of the 2-defect validation case (0.3 s simulated): loads x widths."""
    document = {
        "name": "bench", "base": "paper-6205", "simulation": {"duration_s": 0.3},
        "defects": [{"angle_deg": 0.0, "width_mm": 0.2, "depth_mm": 0.1}, {"angle_deg": 20.0, "width_mm": 0.2, "depth_mm": 0.1}],
    }
    loads = [50.0 + 5.0 * k for k in range(count // 20)]
    widths = [0.1 + 0.01 * k for k in range(20)]
    return sweep_cases(document, [("radial_load_n", loads), ("width_mm", widths)])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=1000)
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--smoke", action="store_true", help="tiny size for the CI smoke test")
    arguments = parser.parse_args()
    if arguments.smoke:
        arguments.cases, arguments.workers = 20, 1
    cases = sweep(arguments.cases)
    jobs = [(ModelSpec("lumped"), case) for case in cases]
    with tempfile.TemporaryDirectory() as folder:
        cache = Path(folder)
        started = time.perf_counter()
        bar = ProgressBar(len(jobs), "first run", " cases")
        first = run_jobs(jobs, cache, arguments.workers, progress=lambda done, _: bar.update(done))
        computed_s = time.perf_counter() - started
        started = time.perf_counter()
        lines = [response_lines(r, c) for r, c in zip(first.responses, cases)]
        lines_s = time.perf_counter() - started
        started = time.perf_counter()
        second = run_jobs(jobs, cache, arguments.workers)
        rerun_s = time.perf_counter() - started
    print(f"{'step':36s} {'wall (s)':>9s}  computed")
    print(f"{'first run: simulate + cache':36s} {computed_s:9.1f}  {first.computed}")
    print(f"{'lines of every case (x and y)':36s} {lines_s:9.1f}  {len(lines)}")
    print(f"{'rerun: everything from the cache':36s} {rerun_s:9.1f}  {second.computed}")
    print(f"total for the sweep with its lines: {computed_s + lines_s:.1f} s for {len(jobs)} cases (target <= 60 s)")


if __name__ == "__main__":
    main()
