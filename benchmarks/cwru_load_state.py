"""The CWRU rig's load state identified on the OR007 recordings, OR021@6 held out.

    .venv/bin/python benchmarks/cwru_load_state.py [--smoke]

Prints each file's measured f_o, f_o / f_r, contact angle and f_o envelope line, the identified
diametral clearance P_d and radial-load direction θ_r (fitted to the OR007 line ratios @3/@6 and
@12/@6, ``comparisons.studies.load_identification``), each file's axial load (from its own f_o),
the pits' axial position (on the OR007 contact track, from their f_o), the model's ratios at the
fit against the recordings', and the held-out OR021@6 line over OR007@6
(model against recording). ``cases.builtin.CWRU_LOAD_STATE`` holds the printed values.
``--smoke``: one grid point (8 µm, 0 deg), no refinement, on 2.5 s of each recording.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import time

from cases.builtin import builtin_case
from comparisons.studies.cwru import CWRU_CASES, cwru_recordings
from comparisons.studies.load_identification import CLEARANCE_GRID_M, DIRECTION_GRID_DEG, identify

SMOKE_SECONDS = 2.5


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="grid only, short recordings (the CI smoke test)")
    arguments = parser.parse_args()
    recordings = cwru_recordings(CWRU_CASES)
    if arguments.smoke:
        recordings = {name: dataclasses.replace(r, signal_m_s2=r.signal_m_s2[: round(SMOKE_SECONDS * r.sampling_rate_hz)])
                      for name, r in recordings.items()}
    started = time.perf_counter()
    grid = ((8e-6,), (0.0,)) if arguments.smoke else (CLEARANCE_GRID_M, DIRECTION_GRID_DEG)
    result = identify({name: builtin_case(name) for name in CWRU_CASES}, recordings, refine=not arguments.smoke, grid=grid)
    elapsed = time.perf_counter() - started
    for name, evidence in result.evidence.items():
        print(f"{name}: f_o {evidence.f_o_hz:.4f} Hz, f_o/f_r {evidence.ratio:.5f} "
              f"({100 * (evidence.ratio / 3.5848 - 1):+.3f} % of 3.5848), α {math.degrees(evidence.contact_angle_rad):.3f} deg, "
              f"f_o envelope line {evidence.f_o_line_m_s2:.4g} m/s², axial load {result.axial_load_n[name]:.4g} N")
    print(f"OR007 common contact angle (their mean f_o / f_r): {math.degrees(result.fit_contact_angle_rad):.3f} deg; "
          f"every pit on its track, {result.pit_axial_offset_m * 1e3:.4f} mm across the groove (r_o sin α)")
    print(f"identified: P_d = {result.clearance_m * 1e6:.3f} µm, θ_r = {result.load_direction_deg:.2f} deg "
          f"from 6 o'clock towards 3 ({result.evaluations} evaluations of the three OR007 runs, {elapsed:.1f} s)")
    print("ratios @3/@6, @12/@6: model " + ", ".join(f"{r:.4f}" for r in result.model_ratios)
          + "; recordings " + ", ".join(f"{r:.4f}" for r in result.measured_ratios))
    if result.check_ratio is not None:
        model, measured = result.check_ratio
        print(f"held out: OR021@6 f_o line over OR007@6: model {model:.4f}, recording {measured:.4f} "
              f"(model / recording {model / measured:.3f})")


if __name__ == "__main__":
    main()
