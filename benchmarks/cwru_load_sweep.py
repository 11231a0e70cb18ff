"""How much the CWRU verdicts depend on the unpublished radial load at 0 hp (lumped, all four cases).

    .venv/bin/python benchmarks/cwru_load_sweep.py [--loads 25 50 100 200 400] [--workers N] [--smoke]

For each radial load (N, along +x, gravity folded in as in cases.builtin.cwru_case) the four
built-in CWRU cases through the lumped model and their recordings with the report's envelope
comparison (comparisons.studies.cwru.cross_check_cwru, i.e. run_cross_checks): per case the
lumped dominant envelope order (the recording's in brackets), the lumped normalised signature
(2 f_o / f_o, 3 f_o / f_o), the largest |signature difference| against the recording, the
lumped f_o envelope line (m/s²); then the order of the f_o lines over 6, 3 and 12 o'clock.
The recordings are read once. About 1.5-2.5 min on one core. ``--smoke``: one case at 50 N (the
CI smoke test: the script runs to its end).

Measured 2026-12-16 (lumped, default settings; recordings' dominant order 1 in all four files):

    load N   or007-6: dominant, sig. diff   or021-6: dominant, sig. diff   or007-3 / or007-12      ordering
      25        1 (1)  0.500                   1 (1)  0.267                   no defect line          6 > 3 = 12
      50        1 (1)  0.420                   1 (1)  0.328                   no defect line          6 > 3 = 12
     100        1 (1)  0.193                   1 (1)  0.152                   no defect line          6 > 3 = 12
     200        1 (1)  0.064                   1 (1)  0.058                   no defect line          6 > 3 = 12
     400        1 (1)  0.058                   1 (1)  0.079                   no defect line          6 > 3 = 12

The dominant envelope order (f_o, as recorded) and the line-height ordering do not depend on the
load; the signature does: the 0.25 tolerance fails at <= 50 N and passes from 100 N on. The
lumped shaft resonance sqrt(k_xx / m) is 1.51, 1.70, 1.90, 2.14, 2.40 kHz at 25-400 N, below or
at the bottom of the 2-5 kHz band, so the band catches its skirt, whose harmonics fall off more
slowly at low load; the rig's 2-5 kHz band is a housing resonance the 2-DOF model does not have,
so the better match at high load is no evidence for a high load. At 3 and 12 o'clock (90 and 180
deg) the lumped lines are the healthy bearing's at every load (their dominant order, 1 or 2,
is the healthy one's).
"""

from __future__ import annotations

import argparse
from dataclasses import replace

from cases.builtin import builtin_case
from comparisons.runs.specs import ModelSpec
from comparisons.studies.cwru import CWRU_CASES, cross_check_cwru, cwru_recordings

DEFAULT_LOADS_N = (25.0, 50.0, 100.0, 200.0, 400.0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--loads", type=float, nargs="+", default=list(DEFAULT_LOADS_N), help="radial loads (N)")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--smoke", action="store_true", help="tiny size for the CI smoke test")
    arguments = parser.parse_args()
    names = CWRU_CASES[:1] if arguments.smoke else CWRU_CASES
    if arguments.smoke:
        arguments.loads = [50.0]
    recordings = cwru_recordings(names)
    print(f"{'load N':>7} {'case':<14} {'dominant':>9} {'lumped signature':>17} {'max|diff|':>9} {'lumped f_o':>11}")
    for load_n in arguments.loads:
        cases = [builtin_case(name) for name in names]
        cases = [replace(c, operating=replace(c.operating, radial_load_n=load_n)) for c in cases]
        run = cross_check_cwru(cases, [ModelSpec("lumped")], workers=arguments.workers, recordings=recordings)
        for result in run.results:
            signature = "/".join(f"{v:.2f}" for v in result.signature["lumped"][1:])
            print(f"{load_n:>7g} {result.case:<14} {result.dominant['lumped']:>4} ({result.dominant['measured']})"
                  f" {signature:>17} {result.signature_difference['lumped vs measured']:>9.3f}"
                  f" {result.envelope_lines['lumped'][0]:>11.4g}")
        for ordering in run.orderings:
            print(f"{load_n:>7g} ordering {ordering.source}: {ordering.order}"
                  f" ({'the recordings' if ordering.reproduces else 'not the recordings'})")


if __name__ == "__main__":
    main()
