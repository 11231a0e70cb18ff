"""Benchmark of contact/ (issue 12): one 256 x 256 half-space solve and the 100-position edge sweep.

Run: python benchmarks/contact_speed.py [--runs N] [--laws-only] [--smoke]. One core (BLAS and FFT threads pinned to 1).
Prints the median wall time over N runs of: the healthy outer contact of the 6205 at 49 N on a
256 x 256 grid, influence coefficients included (target <= 2 s); the edge sweep of the
single-defect case's notch at the static approach, 100 positions on the default sweep grid,
with the exact notch shape and with the ring's height field (target <= 60 s each; the height
field is built or read from its cache before timing); then the law comparison of issue 12: each
other contact law's curve at the same 100 positions (the four lumped laws, the planar polyline's
Exudyn static solves, mesh3d per footprint) and the whole ``compare_contact_laws`` (target <= 60 s).
``--smoke``: one run on tiny grids at 5 positions (the CI smoke test: the script runs to its end).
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

import numpy as np  # noqa: E402

from cases import builtin_case  # noqa: E402
from cases.case import Case  # noqa: E402
from cases.defects import DefectShape  # noqa: E402
from comparisons.studies.contact_laws import compare_contact_laws  # noqa: E402
from comparisons.studies.law_probes import (  # noqa: E402
    LUMPED_LAWS,
    lumped_loads_n,
    mesh3d_laws,
    mesh3d_loads_n,
    polyline_loads_n,
)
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
SMOKE_SOLVE_GRID, SMOKE_SWEEP_GRID, SMOKE_POSITIONS = GridSettings(32, 32, 1.1), GridSettings(64, 8, 1.05), 5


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
    parser.add_argument("--laws-only", action="store_true", help="only the law comparison")
    parser.add_argument("--smoke", action="store_true", help="tiny size for the CI smoke test")
    arguments = parser.parse_args()
    runs = 1 if arguments.smoke else arguments.runs
    solve_grid, grid = (SMOKE_SOLVE_GRID, SMOKE_SWEEP_GRID) if arguments.smoke else (SOLVE_GRID, SWEEP_GRID)
    count = SMOKE_POSITIONS if arguments.smoke else 100
    case = builtin_case("single-defect")
    notch = case.defects[0]
    approach = static_outer_approach_m(case)
    positions = sweep_positions_m(case, notch, approach, count)
    if arguments.laws_only:
        _law_comparison(case, notch, positions, approach, runs, grid)
        return

    t_solve, solution = _median_time(lambda: healthy_solution(case, "outer", 49.0, solve_grid), runs)
    print(f"{solve_grid.rolling_cells} x {solve_grid.axial_cells} solve, outer 49 N: {t_solve:.3f} s {_verdict(t_solve, 2.0)}, "
          f"{solution.iterations} CG iterations, pressure change {solution.pressure_change:.1e}, "
          f"gap residual {solution.gap_residual:.1e}")

    field = ring_height_field(case)
    print(f"edge sweep: {positions.size} positions, grid {grid.rolling_cells} x {grid.axial_cells}, "
          f"approach {approach * 1e6:.4f} um, median of {runs}")
    for label, deviation in (
        ("exact shape", shape_deviation(case.geometry, [notch])),
        ("height field", height_field_deviation(field)),
    ):
        t_sweep, sweep = _median_time(lambda deviation=deviation: edge_sweep(case, notch, deviation, positions, approach, grid),
                                      runs)
        print(f"  {label:12s} {t_sweep:7.2f} s {_verdict(t_sweep, 60.0)}; healthy {sweep.healthy_load_n:.3f} N, "
              f"centre {sweep.load_at_centre_n:.3f} N, min {sweep.min_load_n:.3f} N, "
              f"loss integral {sweep.load_loss_integral_n_m * 1e3:.4f} N mm, "
              f"CG iterations median {int(statistics.median(sweep.iterations))} max {sweep.iterations.max()}")

    _law_comparison(case, notch, positions, approach, runs, grid)


def _law_comparison(case: Case, notch: DefectShape, positions: np.ndarray, approach: float, runs: int,
                    grid: GridSettings) -> None:
    """Each other law's curve at the sweep's positions (comparisons.studies.law_probes), then the whole
    comparison (half-space sweep on the height field plus every law, compare_contact_laws)."""
    angles = notch.angle_rad + positions / case.geometry.outer_raceway_radius_m
    print(f"law comparison: {positions.size} positions, median of {runs}")
    probes = {f"lumped-{law}": (lambda law=law: lumped_loads_n(case, law, angles, approach)) for law in LUMPED_LAWS}
    probes["multibody-planar"] = lambda: polyline_loads_n(case, angles, approach)
    for name, law in mesh3d_laws(case).items():  # the height field from its cache
        probes[f"multibody-mesh3d-{name}"] = lambda law=law: mesh3d_loads_n(law, case, angles, approach)
    for name, probe in probes.items():
        probe()  # compile / warm up
        t_probe, _ = _median_time(probe, runs)
        print(f"  {name:24s} {t_probe:8.4f} s")
    t_all, comparison = _median_time(lambda: compare_contact_laws(case, notch, grid, positions.size), runs)
    print(f"  whole comparison (half-space + {len(comparison.curves)} laws) {t_all:.2f} s {_verdict(t_all, 60.0)}")


if __name__ == "__main__":
    main()
