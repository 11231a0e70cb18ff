"""Start-up time of the command line: ``bearing-xcheck --help`` in a new process, and what it imports.

    .venv/bin/python benchmarks/cli_startup.py [--runs 7] [--against DIR]

Each run is a new interpreter that builds the whole parser (every registered model's generated
options) and prints the help, as ``bearing-xcheck --help`` does. Prints every run's wall and
CPU time (the child's user + system, which a shared machine's load affects less than the wall
time), their medians, and which heavy packages the start imported (the goal: none of Exudyn,
numba, scipy, matplotlib, trimesh). ``--against DIR`` times another checkout (e.g.
``git archive COMMIT | tar -x -C DIR``) in the same session, its runs interleaved with this
one's so that both see the same load, and prints the ratio of the medians.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

PROJECT = Path(__file__).resolve().parents[1]
HEAVY = ("exudyn", "numba", "scipy", "matplotlib", "trimesh", "manifold3d")

CHILD = r"""
import contextlib, io, json, resource, sys, time
started = time.perf_counter()
from comparisons.cli import main
with contextlib.redirect_stdout(io.StringIO()), contextlib.suppress(SystemExit):
    main(["--help"])
usage = resource.getrusage(resource.RUSAGE_SELF)
heavy = sorted({name.split(".")[0] for name in sys.modules} & set(sys.argv[1].split(",")))
print(json.dumps({"in_process_s": time.perf_counter() - started, "cpu_s": usage.ru_utime + usage.ru_stime,
                  "heavy": heavy, "module": sys.modules["comparisons"].__file__}))
"""


def one_run(checkout: Path) -> dict:
    """A new interpreter printing the help from ``checkout``; its wall time (s) from launch to exit."""
    environment = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    environment["PYTHONPATH"] = str(checkout)  # ahead of the editable install: this checkout is imported
    started = time.perf_counter()
    result = subprocess.run([sys.executable, "-c", CHILD, ",".join(HEAVY)], check=True, capture_output=True,
                            text=True, env=environment, cwd=checkout)
    measured = json.loads(result.stdout.strip().splitlines()[-1])
    measured["wall_s"] = time.perf_counter() - started
    return measured


def summary(label: str, runs: list[dict]) -> tuple[float, float]:
    wall = statistics.median(r["wall_s"] for r in runs)
    cpu = statistics.median(r["cpu_s"] for r in runs)
    print(f"{label}: {runs[0]['module']}")
    print("  wall (s): " + " ".join(f"{r['wall_s']:.2f}" for r in runs) + f"   median {wall:.2f}")
    print("  CPU  (s): " + " ".join(f"{r['cpu_s']:.2f}" for r in runs) + f"   median {cpu:.2f}")
    print(f"  heavy packages imported: {', '.join(runs[0]['heavy']) or 'none'}")
    return wall, cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7, help="new processes per checkout (default 7)")
    parser.add_argument("--against", type=Path, default=None, help="another checkout timed in the same session")
    arguments = parser.parse_args()
    checkouts = {"this checkout": PROJECT} | ({"against": arguments.against.resolve()} if arguments.against else {})
    runs: dict[str, list[dict]] = {label: [] for label in checkouts}
    for _ in range(arguments.runs):
        for label, checkout in checkouts.items():
            runs[label].append(one_run(checkout))
    print(f"bearing-xcheck --help, {arguments.runs} new processes each; load average (1 min) {os.getloadavg()[0]:.1f} "
          f"on {os.cpu_count()} cores at the end (wall times beyond the CPU time are waiting for a core)")
    medians = {label: summary(label, found) for label, found in runs.items()}
    if arguments.against:
        (wall, cpu), (other_wall, other_cpu) = medians["this checkout"], medians["against"]
        print(f"this checkout / against: wall {wall / other_wall:.2f}, CPU {cpu / other_cpu:.2f}")


if __name__ == "__main__":
    main()
