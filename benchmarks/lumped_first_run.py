"""First lumped run in a fresh environment: how long until the first ``lumped.simulate`` returns.

    .venv/bin/python benchmarks/lumped_first_run.py [--repeats 3] [--project DIR [DIR ...]] [--no-venv] [--smoke]

Creates a new virtual environment in a temporary folder, installs the project there
(``pip install DIR``, a regular, non-editable install from pip's cache and wheels, so no
compiled kernel comes along), and times, in a new process each, the first ``lumped.simulate``
of the 2-defect validation case (0.4 s simulated at the case's defaults). The first process runs
as a user's would; every further one gets an empty ``NUMBA_CACHE_DIR``, so that it compiles
again as in a fresh environment. A last process with the cache the first one wrote gives the
warm start. ``--no-venv`` skips the venv and uses this interpreter with an empty
``NUMBA_CACHE_DIR`` each time (the compile time without the install). ``--project`` installs
other checkouts (e.g. an older commit from ``git archive``) for a before/after comparison: one
venv each, their processes interleaved so that all see the same load.
Prints each process's wall time (interpreter start to the first result), its import time and the
first call's time, and their medians. CPU time of the child is printed too: the machine is shared.
``--smoke``: ``--no-venv --repeats 1``, nothing installed (the CI smoke test: the script runs to its end).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

PROJECT = Path(__file__).resolve().parents[1]

CHILD = r"""
import json, os, resource, time
started = time.perf_counter()
from cases import builtin_case
import lumped
imported = time.perf_counter()
lumped.simulate(builtin_case("two-defects-20deg"))
done = time.perf_counter()
usage = resource.getrusage(resource.RUSAGE_SELF)
print(json.dumps({"import_s": imported - started, "first_call_s": done - imported,
                  "cpu_s": usage.ru_utime + usage.ru_stime, "module": lumped.__file__}))
"""


def fresh_venv(folder: Path, project: Path) -> tuple[Path, float]:
    """A new venv in ``folder`` with ``project`` installed; (its python, seconds the install took)."""
    started = time.perf_counter()
    subprocess.run([sys.executable, "-m", "venv", str(folder)], check=True)
    python = folder / "bin" / "python"
    subprocess.run([str(python), "-m", "pip", "install", "--quiet", str(project)], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return python, time.perf_counter() - started


def first_call(python: Path, cache_dir: Path | None, workdir: Path) -> dict:
    """One new process: wall time to its first result, with its own import and call times."""
    environment = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "PYTHONPATH")}
    environment["OPENBLAS_NUM_THREADS"] = "1"
    if cache_dir is not None:
        environment["NUMBA_CACHE_DIR"] = str(cache_dir)
    started = time.perf_counter()
    result = subprocess.run([str(python), "-c", CHILD], check=True, capture_output=True, text=True, env=environment,
                            cwd=workdir)
    measured = json.loads(result.stdout.strip().splitlines()[-1])
    measured["process_s"] = time.perf_counter() - started
    return measured


def report(project: Path, where: str, cold: list[dict], warm: dict, fresh: bool) -> None:
    print(f"first lumped.simulate of two-defects-20deg, {where}, project {project}")
    print(f"imported from {cold[0]['module']}")
    print(f"{'process':24s} {'wall to result (s)':>19s} {'import (s)':>11s} {'first call (s)':>15s} {'CPU (s)':>8s}")
    for index, run in enumerate(cold):
        label = "first, as installed" if index == 0 and fresh else "cold (empty numba cache)"
        print(f"{label:24s} {run['process_s']:19.2f} {run['import_s']:11.2f} {run['first_call_s']:15.2f} {run['cpu_s']:8.2f}")
    print(f"{'warm (cache written)':24s} {warm['process_s']:19.2f} {warm['import_s']:11.2f} {warm['first_call_s']:15.2f} "
          f"{warm['cpu_s']:8.2f}")
    print(f"median of the cold processes: wall {statistics.median(r['process_s'] for r in cold):.2f} s, first call "
          f"{statistics.median(r['first_call_s'] for r in cold):.2f} s, CPU {statistics.median(r['cpu_s'] for r in cold):.2f} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="cold processes (the first in the fresh venv as is)")
    parser.add_argument("--project", type=Path, nargs="+", default=[PROJECT], help="the checkouts to install")
    parser.add_argument("--no-venv", action="store_true", help="use this interpreter, empty NUMBA_CACHE_DIR each time")
    parser.add_argument("--smoke", action="store_true", help="tiny size for the CI smoke test")
    arguments = parser.parse_args()
    if arguments.smoke:
        arguments.no_venv, arguments.repeats = True, 1
    if arguments.no_venv and arguments.project != [PROJECT]:
        raise SystemExit("--project needs a venv (drop --no-venv)")
    fresh = not arguments.no_venv
    with tempfile.TemporaryDirectory(prefix="lumped-first-run-") as temporary:
        root = Path(temporary)
        if fresh:
            workdir = root / "work"  # not a checkout: the installed package is what gets imported
            workdir.mkdir()
            installs = [fresh_venv(root / f"venv{index}", project) for index, project in enumerate(arguments.project)]
        else:
            workdir = PROJECT
            installs = [(Path(sys.executable), float("nan"))]
        cold: list[list[dict]] = [[] for _ in installs]
        for index in range(arguments.repeats):
            for which, (python, _) in enumerate(installs):
                cache = None if index == 0 and fresh else Path(tempfile.mkdtemp(dir=root, prefix="numba-cache-"))
                cold[which].append(first_call(python, cache, workdir))
        if fresh:  # warm: the cache the first process wrote into the venv
            warm = [first_call(python, None, workdir) for python, _ in installs]
        else:  # warm: the cache the last cold process wrote
            warm = [first_call(installs[0][0], cache, workdir)]
    for project, (_, install_s), runs, warm_run in zip(arguments.project, installs, cold, warm):
        where = f"fresh venv (install {install_s:.0f} s)" if fresh else "this interpreter, empty NUMBA_CACHE_DIR"
        report(project, where, runs, warm_run, fresh)


if __name__ == "__main__":
    main()
