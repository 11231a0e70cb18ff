"""What the lumped model's pit assumption changes: its lines for a round pit against mesh3d's.

    .venv/bin/python benchmarks/shape_gates.py [--short] [--diameters-mm 0.1778 0.5334]
                                               [--across-points 49] [--across-slice-um 25]

The lumped model has no axial dimension: a centred pit enters it as a through notch of the pit's
extent along the ball path (its diameter) with its depth. For each pit diameter (0.2794 mm deep,
at 0 deg, the load-zone centre, in the built-in single-defect case) this runs the pit and the
through notch of that width through both models and prints, per line f_o, 2f_o, 3f_o along x
(acceleration ax and displacement x): the amplitudes, pit / notch within each model (the lumped
one is 1 by construction), lumped / mesh3d in dB and the difference of the normalised signatures
(each line over the largest, lumped - mesh3d; the report's agreement metric, tolerance 0.25). ``--short`` uses the CI length
of tests/test_multibody_shapes.py (0.14 s, 0.035 s transient), else the case's own 0.4 s (0.1 s).
Two runs at a time; about 35-55 s at full length for both diameters on 2 cores (the short
runs give the same lines: one defect under a kinematic cage is periodic from the first pass).

Measured 2026-12-18 (default settings of both models: mesh3d's contact cut across the groove on
the height field's 97 rows, issue 16; short runs, which the full ones repeat; in brackets mesh3d
before issue 16, 49 rows with 25 um cells blended between them, whose pit lines were 3-20 % off),
lines f_o / 2f_o / 3f_o:

    0.1778 mm pit                     ax (m/s^2)                      x (nm)
      lumped pit = lumped notch       0.00634 0.0144 0.0310           13.9 7.87 7.55
      mesh3d pit                      0.00435 0.00546 0.00982         9.52 2.99 2.39
                                      [0.00456 0.00634 0.0119]        [9.98 3.47 2.89]
      mesh3d notch                    0.00925 0.0287 0.0657           20.3 15.7 16.0
      mesh3d pit / notch              0.470 0.191 0.149 [0.493 0.221 0.181]   (ax and x alike)
      lumped / mesh3d, pit (dB)       +3.3 +8.4 +10.0 [+2.9 +7.1 +8.4]        (ax and x alike)
      lumped / mesh3d, notch (dB)     -3.3 -6.0 -6.5                          (ax and x alike)
      signature diff., pit            -0.24 -0.09 0 [-0.18 -0.07 0]   0 +0.25 +0.29 [0 +0.22 +0.26]
      signature diff., notch          +0.06 +0.03 0                   0 -0.21 -0.25
    0.5334 mm pit
      mesh3d pit / notch              0.492 0.340 0.315 [0.504 0.352 0.326]   (ax and x alike)
      lumped / mesh3d, pit (dB)       +10.8 +13.0 +13.2 [+10.6 +12.7 +12.9]
      lumped / mesh3d, notch (dB)     +4.6 +3.6 +3.2
      signature diff., pit            -0.03 -0.01 0 [-0.03 -0.01 0]   -0.15 +0.08 +0.12 [-0.15 +0.07 +0.11]

What the assumption changes: mesh3d's contact bridges the pit across the groove (the contact
spans about 0.96 mm across at the largest static ball load), so its pit lines are 0.15-0.50 of
the notch's, falling with the order (the ball's drop is shallower and smoother); the lumped model
cannot see that and gives the pit the notch's lines, so its level against mesh3d moves by
+6.6 / +14.4 / +16.5 dB (0.1778 mm) and +6.2 / +9.4 / +10.0 dB (0.5334 mm) at f_o / 2f_o / 3f_o
relative to where it stands on the through notch. The normalised signature moves less: along ax
the 0.1778 mm pit differs from mesh3d by at most 0.24 (notch 0.06), along x by 0.29 at 3f_o, over
the report's 0.25 (the notch: 0.25, just inside); the dominant order of the 0.1778 mm pit is the same in both models (3f_o
along ax, f_o along x), but along x the 0.5334 mm pit peaks at f_o in mesh3d while the lumped
model (like mesh3d's through notch) peaks at 3f_o.
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace

import numpy as np

import lumped
import multibody
from cases import Case, builtin_case
from cases.defects import Notch, Pit
from cases.lines import line_amplitudes

DEPTH_M = 0.2794e-3
SIGNALS = ("ax_m_s2", "x_m")
ORDERS = (1, 2, 3)


def shape_cases(diameter_m: float, short: bool) -> dict[str, Case]:
    """The pit and the through notch of its width, 0.2794 mm deep at 0 deg."""
    base = builtin_case("single-defect")
    if short:
        base = replace(base, simulation=replace(base.simulation, duration_s=0.14, transient_s=0.035))
    return {"pit": base.with_defects((Pit(0.0, diameter_m, DEPTH_M),), name="pit"),
            "notch": base.with_defects((Notch(0.0, diameter_m, DEPTH_M),), name="notch")}


def model_lines(job: tuple[str, Case, multibody.MultibodySettings]) -> dict[str, np.ndarray]:
    """Lines of one model (``lumped``, or ``mesh3d`` with these settings) on one case, per signal."""
    model, case, settings = job
    response = lumped.simulate(case) if model == "lumped" else multibody.simulate(case, settings)
    return {signal: line_amplitudes(getattr(response, signal), response.sampling_rate_hz, case.outer_race_frequency_hz,
                                    ORDERS, case.simulation.transient_s).amplitudes for signal in SIGNALS}


def _row(label: str, values) -> str:
    return f"  {label:28s}" + "".join(f"{value:>12.4g}" for value in values)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--short", action="store_true", help="CI length: 0.14 s, 0.035 s transient")
    parser.add_argument("--diameters-mm", type=float, nargs="+", default=[0.1778, 0.5334])
    parser.add_argument("--across-points", type=int, default=multibody.MultibodySettings().height_field_across_points,
                        help="mesh3d height-field rows across the groove")
    parser.add_argument("--across-slice-um", type=float, default=multibody.MultibodySettings().across_slice_m * 1e6,
                        help="mesh3d cell size across the groove (um)")
    options = parser.parse_args()
    settings = multibody.MultibodySettings(outer="mesh3d", height_field_across_points=options.across_points,
                                           across_slice_m=options.across_slice_um * 1e-6)
    jobs = [(model, diameter, shape, case) for diameter in options.diameters_mm
            for shape, case in shape_cases(diameter * 1e-3, options.short).items() for model in ("mesh3d", "lumped")]
    with ProcessPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(model_lines, [(model, case, settings) for model, _, _, case in jobs]))
    lines = {(model, diameter, shape): result for (model, diameter, shape, _), result in zip(jobs, results)}
    header = "".join(f"{f'{order} f_o':>12s}" for order in ORDERS)
    for diameter in options.diameters_mm:
        print(f"pit {diameter:g} mm dia. x {DEPTH_M * 1e3:g} mm at 0 deg vs the through notch {diameter:g} mm wide "
              f"({'short' if options.short else 'full'} runs; mesh3d {options.across_points} rows, "
              f"{options.across_slice_um:g} um cells across)")
        for signal in SIGNALS:
            print(f" {signal}{'':27s}{header}")
            for model in ("lumped", "mesh3d"):
                for shape in ("pit", "notch"):
                    print(_row(f"{model} {shape}", lines[model, diameter, shape][signal]))
                print(_row(f"{model} pit / notch",
                           lines[model, diameter, "pit"][signal] / lines[model, diameter, "notch"][signal]))
            for shape in ("pit", "notch"):
                lumped_lines, mesh_lines = lines["lumped", diameter, shape][signal], lines["mesh3d", diameter, shape][signal]
                print(_row(f"lumped / mesh3d {shape} (dB)", 20.0 * np.log10(lumped_lines / mesh_lines)))
                print(_row(f"signature diff. {shape}", lumped_lines / lumped_lines.max() - mesh_lines / mesh_lines.max()))


if __name__ == "__main__":
    main()
