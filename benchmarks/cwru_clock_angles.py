"""Evidence for the CWRU clock-to-angle mapping (cases.builtin.clock_angle_deg), all numbers in one run.

    .venv/bin/python benchmarks/cwru_clock_angles.py [--load 50] [--smoke]

1. The recordings: per 0.007 in position (DE channel) the envelope f_o, 2 f_o, 3 f_o lines (m/s²)
   and the f_o line over the median envelope level over 10-1000 Hz, through the comparison's own
   pipeline (comparisons.studies.cwru: 2-5 kHz envelope at 12 kHz, lines at the effective f_o).
2. The lumped model: the envelope lines along x of the 0.1778 mm pit of cwru-or007-6 moved to
   θ = -90 ... 180 deg (frame of ``cases``: 0 deg the load direction), processed as against a
   12 kHz recording, and the healthy bearing's for reference. About 20 s on one core.
   ``--smoke``: one recording, two angles (the CI smoke test: the script runs to its end).

Measured 2026-12-16, 50 N: recordings f_o / median 1160 (6 o'clock), 555 (3), 139 (12); f_o lines
6.57, 4.74, 1.32 m/s². Lumped f_o / f_o(0 deg): 0.956 (15), 0.794 (30), 0.568 (45), 0.314 (60 and
-60), 0.065 (75), 0.004 (85), then 4e-7 from 90 deg on (the healthy bearing: 1.38e-6 m/s²).
With a radial preload (``--eccentricity-um``) the 180 deg line appears in x but not the 90 deg
one (a pit at 90 deg pushes the shaft along y): e = -1, -2, -5 um give 180 deg / 0 deg = 0.029,
0.67, 0.92 and 90 deg / 0 deg = 0.004, 0.0002, 0.001.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import replace

from cases.builtin import builtin_case
from comparisons.runs.specs import ModelSpec
from comparisons.studies.cwru import ORDERING_CASES, cross_check_cwru, model_envelope_lines

ANGLES_DEG = (0, 15, 30, 45, 60, -60, 75, 85, 90, -90, 95, 120, 150, 180)
SMOKE_ANGLES_DEG = (0, 90)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--load", type=float, default=None, help="radial load (N); default: the built-in cases'")
    parser.add_argument("--eccentricity-um", type=float, default=0.0,
                        help="e of eq. 4 (um); negative: a radial preload that loads balls beyond ±90 deg")
    parser.add_argument("--smoke", action="store_true", help="tiny size for the CI smoke test")
    arguments = parser.parse_args()
    base = builtin_case("cwru-or007-6")
    load_n = base.operating.radial_load_n if arguments.load is None else arguments.load
    base = replace(base, operating=replace(base.operating, radial_load_n=load_n, eccentricity_m=arguments.eccentricity_um * 1e-6))
    lumped = ModelSpec("lumped")
    names = ORDERING_CASES[:1] if arguments.smoke else ORDERING_CASES
    run = cross_check_cwru([builtin_case(name) for name in names], [lumped], workers=1)
    print("recordings (envelope, x = the sensor's line, 12 o'clock):")
    for result in run.results:
        lines = ", ".join(f"{a:.3f}" for a in result.envelope_lines["measured"])
        print(f"  {result.case:<14} {result.clock_hour:>2} o'clock  lines {lines} m/s²"
              f"  f_o / median {result.recording_height:.0f}")
    print(f"lumped, {load_n:g} N, e = {arguments.eccentricity_um:g} um, 0.1778 mm pit, envelope lines along x (m/s²),"
          " and f_o over 0 deg:")
    healthy = model_envelope_lines(lumped, base.with_defects(()))["x"]
    print(f"  healthy          {healthy[0]:.3e} {healthy[1]:.3e} {healthy[2]:.3e}")
    reference = None
    for angle_deg in SMOKE_ANGLES_DEG if arguments.smoke else ANGLES_DEG:
        pit = replace(base.defects[0], angle_rad=math.radians(angle_deg))
        lines = model_envelope_lines(lumped, base.with_defects((pit,)))["x"]
        reference = reference or lines[0]
        print(f"  {angle_deg:>5} deg        {lines[0]:.3e} {lines[1]:.3e} {lines[2]:.3e}"
              f"   f_o / f_o(0) = {lines[0] / reference:.3g}")


if __name__ == "__main__":
    main()
