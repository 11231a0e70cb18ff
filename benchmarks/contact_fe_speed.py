"""Benchmark of the FE walls' reference (issue 20): the FE model of one notch and the sweep on it.

Run: python benchmarks/contact_fe_speed.py [--positions 100] [--smoke]. One core (BLAS and FFT threads
pinned to 1). Prints the wall and CPU time (the CPU time is what an idle core would take; this machine
is shared) of building the FE model of single-defect's notch from scratch
(section, assembly, one factorisation per Fourier mode and one back-substitution per load cell;
target <= 5 min), then the edge sweep at the static approach on the default sweep grid with the
exact notch shape, half-space and FE compliance in the same run, each position's solve time (median)
and the sweeps' totals and their ratio (target FE <= 2 x half-space).
``--smoke``: a coarse section, 3 modes, a 64 x 16 grid and 5 positions (the CI smoke test).
``--cached-model``: the sweeps only, on the FE model from the cache (built there if missing, untimed).
"""

from __future__ import annotations

import os

for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_variable] = "1"

import argparse  # noqa: E402
import statistics  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from cases import builtin_case  # noqa: E402
from contact import (  # noqa: E402
    SWEEP_GRID,
    GridSettings,
    edge_positions_m,
    edge_sweep,
    shape_deviation,
    static_outer_approach_m,
    sweep_positions_m,
)
from contact.fe_mesh import SectionSettings, notch_section  # noqa: E402
from contact.fe_walls import CACHE_ENV, FeSettings, default_cache_dir, walls_key, walls_model  # noqa: E402

SMOKE_SECTION = SectionSettings(edge_cell_m=5e-6, cell_m=25e-6, growth=1.6, reach_m=0.4e-3, side_m=1e-3, depth_m=1e-3)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--positions", type=int, default=100)
    parser.add_argument("--smoke", action="store_true", help="tiny sizes for the CI smoke test")
    parser.add_argument("--cached-model", action="store_true", help="time the sweeps only (the FE model from the cache)")
    arguments = parser.parse_args()
    case = builtin_case("single-defect")
    notch = case.defects[0]
    fe = FeSettings(SMOKE_SECTION, modes=3) if arguments.smoke else FeSettings()
    grid = GridSettings(64, 16, SWEEP_GRID.extent) if arguments.smoke else SWEEP_GRID
    count = 5 if arguments.smoke else arguments.positions
    edges = edge_positions_m(case, notch)
    section = notch_section(*edges, notch.depth_m, fe.section)
    with tempfile.TemporaryDirectory() as folder:
        if arguments.smoke:
            os.environ[CACHE_ENV] = folder
        if not arguments.cached_model:
            (default_cache_dir() / f"{walls_key(case, notch, edges, fe)}.npz").unlink(missing_ok=True)  # from scratch
        started, cpu = time.perf_counter(), time.process_time()
        walls_model(case, notch, edges, fe)  # built and stored in the cache the sweep reads
        build = (time.perf_counter() - started, time.process_time() - cpu)
        approach = static_outer_approach_m(case)
        positions = sweep_positions_m(case, notch, approach, count)
        deviation = shape_deviation(case.geometry, [notch])
        sweeps = {}
        for compliance in ("half-space", "fe"):
            stamps, cpu = [time.process_time()], time.perf_counter()
            sweep = edge_sweep(case, notch, deviation, positions, approach, grid, compliance=compliance, fe=fe,
                               progress=lambda _, stamps=stamps: stamps.append(time.process_time()))
            solved = np.diff(stamps)[sweep.iterations > 0]
            sweeps[compliance] = (time.perf_counter() - cpu, stamps[-1] - stamps[0],
                                  statistics.median(solved) if solved.size else 0.0, int((sweep.iterations > 0).sum()), sweep)
    print(f"FE model of {notch.label()}: {section.mesh.p.shape[1]} nodes, {section.mesh.t.shape[1]} quadratic "
          f"triangles, {int(section.cell_is_surface.sum())} load cells, modes 0..{fe.modes}")
    print(f"{'step':44s} {'wall (s)':>9s} {'CPU (s)':>9s}")
    built = "FE model from the cache (not timed)" if arguments.cached_model else "FE model built (target <= 300 s)"
    print(f"{built:44s} {build[0]:9.1f} {build[1]:9.1f}")
    for compliance, (wall_s, cpu_s, median_s, solved, sweep) in sweeps.items():
        print(f"{compliance + f' sweep, {count} positions ({solved} solved)':44s} {wall_s:9.1f} {cpu_s:9.1f}  median "
              f"solve {median_s:.3f} s CPU, loss {sweep.load_loss_integral_n_m * 1e3:.4f} N mm, min {sweep.min_load_n:.3f} N")
    ratio = sweeps["fe"][1] / sweeps["half-space"][1]
    print(f"fe / half-space sweep CPU = {ratio:.2f} x (target <= 2), grid {grid.rolling_cells} x {grid.axial_cells}")


if __name__ == "__main__":
    main()
