"""Does random slip bring the models' envelope signatures closer to the CWRU recordings?

    .venv/bin/python benchmarks/cwru_jitter.py [--jitters 0 0.005 0.01 0.02] [--seeds 1 2 3]
        [--models lumped,multibody] [--multibody-seeds 1] [--multibody-step S] [--cases NAME ...]
        [--workers 2] [--cache DIR]

The four built-in CWRU cases (``comparisons.studies.cwru.CWRU_CASES``, each with its pit and its
recording) through ``cross_check_cwru`` (the report's envelope comparison: 12 kHz, 2-5 kHz band,
magnitude of the analytic signal, lines at n f_o along x) with ``[operating] slip_jitter`` set to
each value and ``[simulation] seed`` to each seed (jitter 0 runs once: the seed is unused). With
slip on, the comparison takes band amplitudes around n f_o (half-width 3 n f_o jitter,
``cases.band_lines``) of every source, the recording included; the exact lines at n f_o are
printed beside them. Per (case, model, jitter, seed): the model's normalised envelope signature
(2 f_o / f_o, 3 f_o / f_o), the recording's, and the largest |signature difference| over f_o..3 f_o
(the 0.25 tolerance of the report), for the band and for the exact lines; then per case and model
the mean difference over the seeds at each jitter against jitter 0 ("closer" if smaller).
multibody is the default ``mesh3d`` (about 10 s per 0.5 s case); its seeds are
``--multibody-seeds`` (default: the first seed only), its step ``--multibody-step`` (default: the
model's; a step on which Newton fails is retried at half steps, so every case runs at the default).
``slip_jitter`` is the std of the ball-pass interval over its mean (``cases.slip``).

Measured 2026-12-16 (default settings, 50 N; max |signature difference| against the recording
on the band lines, lumped the mean over seeds 1-3, mesh3d seed 1; "div.": SolverError at the
default step, the 1e-5 s column is ``--multibody-step 1e-5`` with its own jitter-0 run), with the
earlier meaning of the key: the columns are the per-ball offset σ as a fraction of the ball
spacing (0.5 / 1 / 2 % is slip_jitter 0.71 / 1.41 / 2.83 % now), before failed steps were retried:

    case (pit angle)   lumped 0 / 0.5 / 1 / 2 %        mesh3d 0 / 0.5 / 1 / 2 %        mesh3d at 1e-5 s
    or007-6  (0 deg)   0.420 0.414 0.404 0.381         0.392 0.385 0.376 0.354         -
    or021-6  (0 deg)   0.328 0.315 0.292 0.230         0.390 0.382 0.365 div.          0.385 0.377 0.361 0.303
    or007-3  (90 deg)  0.685 0.640 0.621 0.563         0.465 0.453 div.  0.370         0.441 0.437 0.434 0.374
    or007-12 (180 deg) 0.500 0.432 0.460 0.475         0.523 div.  div.  div.          0.049 0.133 0.439 0.475

Slip brings both models closer to the recordings on the two loaded-zone pits, monotonically in
the jitter but by little: at 2 % the lumped or021-6 difference falls below the 0.25 tolerance
(0.230), or007-6 stays above it (0.381 lumped, 0.354 mesh3d). It does so mostly by lowering the
models' 2 f_o and 3 f_o (lumped or007-6 0.82/0.72 -> 0.80/0.69 of f_o) while the recording's
band signature barely moves (0.58/0.30 -> 0.58/0.31): the periodic models' high orders are too
strong by more than 1-2 % slip can spread. At 90 and 180 deg the lumped lines are the healthy
bearing's (no load there), so its numbers are noise; mesh3d at 180 deg depends on the step far
more than on slip (0.523 at 2e-5 s, 0.049 at 1e-5 s without slip), so the 12 o'clock column says
nothing about slip until the mesh3d step there is converged.

Measured 2026-12-18 with the interval meaning, failed steps retried, the height field and contact
rate of that day (``--models lumped``, seeds 1-3, 6.8 min; ``--models multibody --seeds 1``,
16 mesh3d runs at the default step, none stopped, 14 min wall, 314 s CPU, on the shared machine):

    case (pit angle)   lumped 0 / 0.5 / 1 / 2 %        mesh3d 0 / 0.5 / 1 / 2 %
    or007-6  (0 deg)   0.420 0.416 0.410 0.395         0.391 0.386 0.381 0.367
    or021-6  (0 deg)   0.328 0.318 0.302 0.243         0.393 0.386 0.374 0.320
    or007-3  (90 deg)  0.685 0.670 0.610 0.535         0.530 0.495 0.476 0.430
    or007-12 (180 deg) 0.500 0.482 0.438 0.475         0.173 0.214 0.282 0.465

The loaded-zone pits move as before, by less for the same key value (its σ is 1/√2 of the old).
"""

from __future__ import annotations

import argparse
import tempfile
from collections import defaultdict
from dataclasses import replace
from pathlib import Path

import numpy as np

from cases.builtin import builtin_case
from cases.errors import CaseError
from comparisons.agreement.metrics import normalised_signature
from comparisons.runs.specs import ModelSpec
from comparisons.studies.cwru import CWRU_CASES, DIRECTION, cross_check_cwru, cwru_recordings

DEFAULT_JITTERS = (0.0, 0.005, 0.01, 0.02)


def slipped_cases(jitter: float, seed: int, names: list[str]) -> list:
    """The named CWRU cases with ``slip_jitter`` and ``seed`` set."""
    cases = [builtin_case(name) for name in names]
    return [replace(c, operating=replace(c.operating, slip_jitter=jitter), simulation=replace(c.simulation, seed=seed))
            for c in cases]


def signatures(source, exact: bool) -> np.ndarray:
    """A processed source's normalised envelope signature along x (band lines, or the exact ones)."""
    lines = source.exact_lines.get(DIRECTION) if exact and source.exact_lines else source.lines[DIRECTION]
    return normalised_signature(np.asarray(lines.amplitudes))


def run(jitter: float, seed: int, specs: list[ModelSpec], recordings, workers: int, cache: Path,
        names: list[str]) -> list[dict]:
    """One row per (case, model): signatures and differences against the recording."""
    checks = []
    for case in slipped_cases(jitter, seed, names):  # one case at a time: a model failing on one keeps the others
        try:
            result = cross_check_cwru([case], specs, workers=workers, cache_dir=cache, recordings=recordings)
        except CaseError as error:  # no model ran on this case
            print(f"jitter {100 * jitter:g} %, seed {seed}, {case.name}: {error}", flush=True)
            continue
        for note in result.notes:
            if not note.startswith("models run"):
                print(f"jitter {100 * jitter:g} %, seed {seed}, {case.name}: {note}", flush=True)
        checks += result.checks
    rows = []
    for check in checks:
        measured = next(s for s in check.envelope if s.measured)
        for source in (s for s in check.envelope if not s.measured):
            row = {"case": check.case.name, "model": source.name, "jitter": jitter, "seed": seed}
            for kind, exact in (("band", False), ("exact", True)):
                model_sig, measured_sig = signatures(source, exact), signatures(measured, exact)
                row[f"{kind}_model"], row[f"{kind}_measured"] = model_sig, measured_sig
                row[f"{kind}_diff"] = float(np.max(np.abs(model_sig - measured_sig)))
            rows.append(row)
    return rows


def _pair(signature: np.ndarray) -> str:
    return "/".join(f"{v:.2f}" for v in signature[1:])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jitters", type=float, nargs="+", default=list(DEFAULT_JITTERS))
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--models", default="lumped", help="comma-separated: lumped, multibody")
    parser.add_argument("--multibody-seeds", type=int, nargs="+", default=None)
    parser.add_argument("--cases", nargs="+", default=list(CWRU_CASES), choices=CWRU_CASES)
    parser.add_argument("--multibody-step", type=float, default=None,
                        help="multibody target_time_step_s (default: the model's)")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--cache", type=Path, default=None, help="run cache (reruns compute nothing)")
    arguments = parser.parse_args()
    models = arguments.models.split(",")
    multibody_seeds = arguments.multibody_seeds or arguments.seeds[:1]
    recordings = cwru_recordings(arguments.cases)
    rows: list[dict] = []
    with tempfile.TemporaryDirectory(prefix="cwru-jitter-") as scratch:
        cache = arguments.cache or Path(scratch)
        for jitter in arguments.jitters:
            for seed in (arguments.seeds[:1] if jitter == 0.0 else arguments.seeds):
                names = [m for m in models if m != "multibody" or seed in multibody_seeds or jitter == 0.0]
                if not names:
                    continue
                specs = [ModelSpec.of(m, target_time_step_s=arguments.multibody_step)
                         if m == "multibody" and arguments.multibody_step else ModelSpec(m) for m in names]
                rows += run(jitter, seed, specs, recordings, arguments.workers, cache, arguments.cases)
    print(f"{'case':<14} {'model':<10} {'jitter':>6} {'seed':>4}  {'band: model':>11} {'recording':>9} {'diff':>5}"
          f"  {'exact: model':>12} {'recording':>9} {'diff':>5}")
    for row in rows:
        print(f"{row['case']:<14} {row['model']:<10} {100 * row['jitter']:>5.1f}% {row['seed']:>4}"
              f"  {_pair(row['band_model']):>11} {_pair(row['band_measured']):>9} {row['band_diff']:>5.3f}"
              f"  {_pair(row['exact_model']):>12} {_pair(row['exact_measured']):>9} {row['exact_diff']:>5.3f}")
    grouped: dict[tuple[str, str, float], list[dict]] = defaultdict(list)
    for row in rows:
        grouped[(row["case"], row["model"], row["jitter"])].append(row)
    print("\nmean max|signature difference| over the seeds (band lines; exact lines in brackets), "
          "and whether it is below the jitter-0 value")
    for (case, model, jitter), group in grouped.items():
        band = float(np.mean([r["band_diff"] for r in group]))
        exact = float(np.mean([r["exact_diff"] for r in group]))
        base = grouped[(case, model, 0.0)] if (case, model, 0.0) in grouped else None
        verdict = ""
        if base is not None and jitter > 0.0:
            verdict = "closer" if band < base[0]["band_diff"] else "not closer"
        print(f"{case:<14} {model:<10} {100 * jitter:>5.1f}%  {band:.3f} ({exact:.3f}) over {len(group)} seed(s) {verdict}")


if __name__ == "__main__":
    main()
