"""Wall time of ``bearing-xcheck lumped`` per simulated second, its output files included (issue 16).

    .venv/bin/python benchmarks/cli_outputs_speed.py [--repeats 5] [--long 10.3] [--short 0.3]
        [--command PATH ...] [--smoke]

Runs the command (a new process each time, as a user does) on the 2-defect validation case with
``duration_s`` set to ``--long`` and to ``--short`` simulated seconds (0.1 s transient), the two
lengths taking turns ``--repeats`` times, and prints per command the median wall time of each
length and the difference quotient (long - short) / (long - short duration): the cost per
simulated second of the model and of everything it writes (response.npz, lines.json, the two
figures), with the fixed start cost (interpreter, imports, numba cache, figure layout) removed.
Target <= 50 ms per simulated second, goal 30 ms. Several ``--command`` paths (e.g. the
``bearing-xcheck`` of an older checkout's venv) are interleaved run by run so that all see the
same load; the machine is shared, so the CPU time of each child is printed too. Last, in this
process and for this checkout only, the CPU time per simulated second of the model
(``lumped.simulate``) and of its outputs (``write_model_outputs``) apart, same lengths and
repeats (what a loaded machine blurs least). ``--smoke``:
one repeat of 0.35 and 0.3 s, no untimed run (the CI smoke test: the script runs to its end).
"""

from __future__ import annotations

import argparse
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

DEFAULT_COMMAND = Path(sys.executable).with_name("bearing-xcheck")
CASE = """name = "two-defects-20deg-{duration_s:g}s"
base = "paper-6205"
[[defects]]
angle_deg = 0.0
width_mm = 0.2
depth_mm = 0.1
[[defects]]
angle_deg = 20.0
width_mm = 0.2
depth_mm = 0.1
[simulation]
duration_s = {duration_s!r}
transient_s = 0.1
"""


def timed_run(command: Path, case_file: Path, out_dir: Path) -> tuple[float, float]:
    """(wall s, CPU s of the child) of one ``command lumped case_file --out out_dir``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    subprocess.run([str(command), "lumped", str(case_file), "--out", str(out_dir)], check=True,
                   stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)


def in_process_split(cases: dict[float, Path], repeats: int, folder: Path) -> tuple[float, float]:
    """Median CPU s of ``lumped.simulate`` and of ``write_model_outputs`` for each case file, in this process."""
    import lumped
    from cases.toml_io import resolve_case
    from comparisons.reports.model_outputs import write_model_outputs

    loaded = {d: resolve_case(str(path)) for d, path in cases.items()}
    lumped.simulate(min(loaded.items())[1])  # the numba cache
    model: dict[float, list[float]] = {d: [] for d in loaded}
    outputs: dict[float, list[float]] = {d: [] for d in loaded}
    for _ in range(repeats):
        for duration_s, case in loaded.items():
            started = time.process_time()
            response = lumped.simulate(case)
            model[duration_s].append(time.process_time() - started)
            started = time.process_time()
            write_model_outputs(response, case, folder / "split")
            outputs[duration_s].append(time.process_time() - started)
            shutil.rmtree(folder / "split")
    (long_s, short_s) = sorted(loaded, reverse=True)
    return tuple((statistics.median(times[long_s]) - statistics.median(times[short_s])) / (long_s - short_s)
                 for times in (model, outputs))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--long", type=float, default=10.3, help="simulated seconds of the long run (s)")
    parser.add_argument("--short", type=float, default=0.3, help="simulated seconds of the short run (s)")
    parser.add_argument("--command", type=Path, nargs="+", default=[DEFAULT_COMMAND],
                        help="bearing-xcheck executables to compare")
    parser.add_argument("--smoke", action="store_true", help="tiny size for the CI smoke test")
    arguments = parser.parse_args()
    if arguments.smoke:
        arguments.repeats, arguments.long, arguments.short = 1, 0.35, 0.3
    lengths = (arguments.long, arguments.short)
    walls = {(c, d): [] for c in arguments.command for d in lengths}
    cpus = {(c, d): [] for c in arguments.command for d in lengths}
    with tempfile.TemporaryDirectory(prefix="cli-outputs-") as scratch:
        folder = Path(scratch)
        cases = {d: folder / f"case-{d:g}.toml" for d in lengths}
        for duration_s, path in cases.items():
            path.write_text(CASE.format(duration_s=duration_s))
        for command in [] if arguments.smoke else arguments.command:  # untimed: each checkout's numba cache
            timed_run(command, cases[arguments.short], folder / "warm")
        for _ in range(arguments.repeats):
            for duration_s in lengths:
                for index, command in enumerate(arguments.command):
                    wall, cpu = timed_run(command, cases[duration_s], folder / f"out-{index}-{duration_s:g}")
                    walls[command, duration_s].append(wall)
                    cpus[command, duration_s].append(cpu)
        sizes = {c: (folder / f"out-{i}-{arguments.long:g}" / "response.npz").stat().st_size
                 for i, c in enumerate(arguments.command)}
        model_s, outputs_s = in_process_split(cases, arguments.repeats, folder)
    span_s = arguments.long - arguments.short
    print(f"bearing-xcheck lumped, two-defects-20deg at {arguments.long:g} s and {arguments.short:g} s simulated, "
          f"median of {arguments.repeats}, interleaved")
    print(f"{'command':60s} {'long wall s':>11s} {'short wall s':>12s} {'ms / sim. s':>11s} {'CPU ms / sim. s':>15s} "
          f"{'npz MB':>7s}")
    for command in arguments.command:
        long_wall, short_wall = (statistics.median(walls[command, d]) for d in lengths)
        long_cpu, short_cpu = (statistics.median(cpus[command, d]) for d in lengths)
        print(f"{str(command):60s} {long_wall:11.2f} {short_wall:12.2f} {1e3 * (long_wall - short_wall) / span_s:11.1f} "
              f"{1e3 * (long_cpu - short_cpu) / span_s:15.1f} {sizes[command] / 1e6:7.1f}")
    print("target <= 50 ms per simulated second (goal 30 ms), wall time")
    print(f"this checkout in this process, CPU per simulated second: model {1e3 * model_s:.1f} ms, "
          f"outputs {1e3 * outputs_s:.1f} ms")


if __name__ == "__main__":
    main()
