"""Benchmark of contact/ (issue 12): one 256 x 256 half-space solve and the 100-position edge sweep.

Run: python benchmarks/contact_speed.py [--runs N]. One core (BLAS and FFT threads pinned to 1).
Prints the median wall time over N runs of: the healthy outer contact of the 6205 at 49 N on a
256 x 256 grid, influence coefficients included (target <= 2 s); the edge sweep of the
single-defect case's notch at the static approach, 100 positions on the default sweep grid,
with the exact notch shape and with the ring's height field (target <= 60 s each; the height
field is built or read from its cache before timing).
"""

from __future__ import annotations

import os

for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_variable] = "1"

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402
from typing import Any  # noqa: E402

from cases import builtin_case  # noqa: E402
from contact import (  # noqa: E402
    SWEEP_GRID,
    GridSettings,
    edge_sweep,
    healthy_solution,
    height_field_deviation,
    shape_deviation,
    static_outer_approach_m,
    sweep_positions_m,
)
from meshes.heightfield import ring_height_field  # noqa: E402

SOLVE_GRID = GridSettings(256, 256, 1.1)


def _median_time(job: Callable[[], Any], runs: int) -> tuple[float, Any]:
    times, result = [], None
    for _ in range(runs):
        start = time.perf_counter()
        result = job()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def _verdict(seconds: float, target_s: float) -> str:
    return f"(target <= {target_s:g} s: {'met' if seconds <= target_s else 'MISSED'})"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    runs = parser.parse_args().runs
    case = builtin_case("single-defect")
    notch = case.defects[0]

    t_solve, solution = _median_time(lambda: healthy_solution(case, "outer", 49.0, SOLVE_GRID), runs)
    print(f"256 x 256 solve, outer 49 N: {t_solve:.3f} s {_verdict(t_solve, 2.0)}, "
          f"{solution.iterations} CG iterations, pressure change {solution.pressure_change:.1e}, "
          f"gap residual {solution.gap_residual:.1e}")

    approach = static_outer_approach_m(case)
    positions = sweep_positions_m(case, notch, approach)
    field = ring_height_field(case)
    grid = SWEEP_GRID
    print(f"edge sweep: {positions.size} positions, grid {grid.rolling_cells} x {grid.axial_cells}, "
          f"approach {approach * 1e6:.4f} um, median of {runs}")
    for label, deviation in (
        ("exact shape", shape_deviation(case.geometry, [notch])),
        ("height field", height_field_deviation(field)),
    ):
        t_sweep, sweep = _median_time(lambda: edge_sweep(case, notch, deviation, positions, approach, grid), runs)
        print(f"  {label:12s} {t_sweep:7.2f} s {_verdict(t_sweep, 60.0)}; healthy {sweep.healthy_load_n:.3f} N, "
              f"centre {sweep.load_at_centre_n:.3f} N, min {sweep.min_load_n:.3f} N, "
              f"loss integral {sweep.load_loss_integral_n_m * 1e3:.4f} N mm, "
              f"CG iterations median {int(statistics.median(sweep.iterations))} max {sweep.iterations.max()}")


if __name__ == "__main__":
    main()
