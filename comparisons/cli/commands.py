"""Command line: ``bearing-xcheck`` (same as ``python -m comparisons``).

Bad input (case file, option, recording) prints one line naming the field and the allowed range
and exits with code 2; a run that diverges or a solver that fails prints one line naming the
case, the model, the simulated time and the setting to change, and exits with code 3. ``check``
exits 1 when a metric fails or a line drifted from the baseline.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from cases.builtin import BUILTIN_CASES, VALIDATION_CASES, builtin_case
from cases.errors import CaseError, SolverError
from cases.registry import registered_models
from cases.toml_io import resolve_case
from comparisons.cli.contact_command import add_contact_command
from comparisons.cli.model_options import add_model_options, single_spec, specs_from_arguments
from comparisons.cli.recording_options import add_recording_options, recording_options
from comparisons.runs.progress import ProgressBar
from comparisons.studies.housing_fit import add_housing_fit_command

DEFAULT_REPORT_DIR = Path("xcheck-report")
MEASURED_AGAINST = "single-defect"


def _command_cases(_: argparse.Namespace) -> int:
    width = max(len(name) for name in BUILTIN_CASES)
    for name, entry in BUILTIN_CASES.items():
        defects = "; ".join(d.label() for d in entry.case.defects) or "healthy"
        print(f"{name:<{width}}  {entry.series:<13}  {defects}")
    return 0


def _command_model(arguments: argparse.Namespace) -> int:
    """``bearing-xcheck MODEL CASE --out DIR [settings]``: one registered model on one case."""
    from comparisons.reports.model_outputs import write_model_outputs
    from comparisons.runs.specs import run_model

    case = resolve_case(arguments.case)
    spec = single_spec(arguments.model, arguments)
    bar = ProgressBar(case.simulation.duration_s, spec.label, " s simulated")
    response = run_model(spec, case, bar.update)
    written = write_model_outputs(response, case, Path(arguments.out))
    print(f"{spec.label}: {case.name} simulated {case.simulation.duration_s:g} s in {response.wall_time_s:.2f} s")
    for path in written:
        print(f"  wrote {path}")
    return 0


def _command_mesh(arguments: argparse.Namespace) -> int:
    from meshes import export_bearing

    case = resolve_case(arguments.case)
    for path in export_bearing(case, Path(arguments.out)):
        print(f"  wrote {path}")
    return 0


def _recordings(arguments: argparse.Namespace, case_names: Sequence[str]):
    if not arguments.measured:
        return {}
    from comparisons.recordings.readers import read_recording

    recording = read_recording(arguments.measured, recording_options(arguments))
    return {name: recording for name in case_names}


def _cross_check(cases, arguments, recordings, channel: str = "shaft"):
    from comparisons.agreement.crosscheck import run_cross_checks

    specs = specs_from_arguments(arguments)
    bar = ProgressBar(len(cases) * len(specs), "cross-check", " runs")
    bar.update(0)
    cache = Path(arguments.cache) if getattr(arguments, "cache", None) else None
    return run_cross_checks(cases, specs, recordings, workers=arguments.workers,
                            progress=lambda done, _: bar.update(done), cache_dir=cache,
                            envelope_band_hz=arguments.envelope_band, channel=channel)


def _write_report(checks, out: Path, started: float) -> None:
    from comparisons.reports.crosscheck_report import write_cross_check_report

    written = write_cross_check_report(checks, out, time.perf_counter() - started)
    print(f"report written to {(out / 'report.html').resolve()} (and report.md, summary.json; {len(written)} files)")


def _command_run(arguments: argparse.Namespace) -> int:
    if arguments.cwru:
        return _command_run_cwru(arguments)
    from comparisons.studies.cwru_housing import housing_option, with_housing

    started = time.perf_counter()
    names = list(VALIDATION_CASES)
    if arguments.measured:
        names.append(MEASURED_AGAINST)
    housing = housing_option(arguments.housing)  # with a housing the models are compared on its sensor
    cases = with_housing([builtin_case(name) for name in names], housing)
    checks = _cross_check(cases, arguments, _recordings(arguments, [MEASURED_AGAINST]),
                          "shaft" if housing is None else "sensor")
    _write_report(checks, Path(arguments.out), started)
    return 0


def _command_run_cwru(arguments: argparse.Namespace) -> int:
    from comparisons.studies.cwru import run_cwru
    from comparisons.studies.cwru_housing import housing_option

    if arguments.measured:
        raise CaseError("--measured: not with --cwru, whose cases bring their own recordings")

    bar = ProgressBar(1, "cwru", " runs")
    written = run_cwru(Path(arguments.out), specs_from_arguments(arguments), arguments.workers,
                       progress=lambda done, total: (setattr(bar, "total", total), bar.update(done)),
                       cache_dir=None, envelope_band_hz=arguments.envelope_band,
                       housing=housing_option(arguments.housing))
    print(f"CWRU report written to {(Path(arguments.out) / 'cwru.html').resolve()} ({len(written)} files)")
    return 0


def _command_compare(arguments: argparse.Namespace) -> int:
    started = time.perf_counter()
    cases = [resolve_case(name) for name in arguments.cases]
    checks = _cross_check(cases, arguments, _recordings(arguments, [c.name for c in cases]))
    _write_report(checks, Path(arguments.out), started)
    return 0


def _command_check(arguments: argparse.Namespace) -> int:
    from comparisons.agreement.baseline import drift_metrics, read_baseline, write_baseline

    if arguments.update_baseline and not arguments.baseline:
        raise CaseError("--update-baseline: needs --baseline FILE to write")
    cases = [resolve_case(name) for name in arguments.cases]
    baseline = read_baseline(Path(arguments.baseline)) if arguments.baseline and not arguments.update_baseline else None
    checks = _cross_check(cases, arguments, _recordings(arguments, [c.name for c in cases]))
    metrics = [m for check in checks for m in check.metrics]
    if baseline is not None:
        metrics += drift_metrics(checks, baseline)
    if arguments.update_baseline:
        print(f"baseline written to {write_baseline(Path(arguments.baseline), checks)}")
    failures = [m for m in metrics if m.passed is False]
    for failure in failures:
        print(f"FAIL {failure.describe()}")
    checked = sum(m.passed is not None for m in metrics)
    print(f"check: {checked - len(failures)} of {checked} metrics passed" + ("" if failures else " - all agree"))
    return 1 if failures else 0


def _command_study(arguments: argparse.Namespace) -> int:
    from comparisons.studies.series import run_study, write_study_report

    out = Path(arguments.out)
    cache = Path(arguments.cache) if arguments.cache else out / "cache"
    specs = specs_from_arguments(arguments)
    bar = ProgressBar(1, f"study {arguments.name}", " runs")
    rows = run_study(arguments.name, specs, cache, arguments.workers, arguments.scheduler,
                     progress=lambda done, total: (setattr(bar, "total", total), bar.update(done)))
    written = write_study_report(arguments.name, rows, out)
    print(f"study written to {(out / 'study.html').resolve()} ({len(written)} files)")
    return 0


def _command_assumptions(arguments: argparse.Namespace) -> int:
    from comparisons.studies.assumptions import run_assumptions, write_assumptions_report

    out = Path(arguments.out)
    case = resolve_case(arguments.case)
    bar = ProgressBar(1, "assumptions", " runs")
    rows, reference = run_assumptions(case, not arguments.lumped_only,
                                      Path(arguments.cache) if arguments.cache else out / "cache",
                                      arguments.workers, arguments.scheduler,
                                      progress=lambda done, total: (setattr(bar, "total", total), bar.update(done)))
    written = write_assumptions_report(case, rows, reference, out)
    print(f"assumptions written to {(out / 'assumptions.html').resolve()} ({len(written)} files)")
    return 0


def _command_sweep(arguments: argparse.Namespace) -> int:
    import json

    from cases.atomic_io import write_text_atomic
    from comparisons.runs.executor import run_jobs
    from comparisons.signals.response_lines import response_lines
    from comparisons.studies.sweep import load_sweep_file

    out = Path(arguments.out)
    cases = load_sweep_file(arguments.file)
    specs = specs_from_arguments(arguments)
    jobs = [(spec, case) for case in cases for spec in specs]
    bar = ProgressBar(len(jobs), "sweep", " runs")
    batch = run_jobs(jobs, Path(arguments.cache) if arguments.cache else out / "cache", arguments.workers,
                     arguments.scheduler, progress=lambda done, _: bar.update(done))
    rows = []
    for (spec, case), response in zip(jobs, batch.responses):
        lines = response_lines(response, case)
        rows.append({"case": case.name, "model": spec.label,
                     "amplitude_m_s2": {d: [float(a) for a in found.amplitudes] for d, found in lines.items()}})
    path = write_text_atomic(out / "sweep.json", json.dumps(rows, indent=2) + "\n")
    print(f"sweep: {len(jobs)} runs, {batch.computed} computed, {len(jobs) - batch.computed} from the cache; wrote {path}")
    return 0


def _worker_count(text: str) -> int:
    """--workers: an integer >= 1 (argparse reports anything else and exits 2)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"workers: expected an integer >= 1, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"workers: {value} is outside the allowed range [1, inf)")
    return value


def _add_run_options(parser: argparse.ArgumentParser) -> None:
    """Models and their settings, the measured source, and the worker count."""
    add_model_options(parser)
    add_recording_options(parser)
    _add_workers(parser)


def _add_workers(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--workers", type=_worker_count, default=None, help="parallel processes (default: all cores)")


def _add_sweep_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--cache", default=None, help="run cache folder (default OUT/cache)")
    parser.add_argument("--scheduler", default=None, help="address of a Dask distributed scheduler")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="bearing-xcheck",
        description="Cross-check rolling-bearing defect models across fidelities (Li et al. 2022).",
    )
    commands = parser.add_subparsers(dest="command")

    run = commands.add_parser("run", help="the main job: the paper's validation cases through every model")
    run.add_argument("--out", default=str(DEFAULT_REPORT_DIR), help="report folder (default ./xcheck-report)")
    run.add_argument("--cwru", action="store_true",
                     help="instead: the CWRU cases (outer race, inner race, ball; as built and under the identified "
                          "load state) with their real pits against their recordings (../shared/data/cwru)")
    run.add_argument("--housing", default="none", metavar="none|cwru|FILE",
                     help="every case's housing: none (as built), cwru (identified on normal_0_97.mat) or a TOML file "
                          "with a [housing] table; with one the models are compared on its sensor channel")
    _add_run_options(run)
    run.set_defaults(handler=_command_run)

    compare = commands.add_parser("compare", help="cross-check cases between the models (and a recording)")
    compare.add_argument("cases", nargs="+", metavar="CASE_OR_FILE")
    compare.add_argument("--out", required=True, help="report folder")
    compare.add_argument("--cache", default=None, help="run cache folder (default: none)")
    _add_run_options(compare)
    compare.set_defaults(handler=_command_compare)

    check = commands.add_parser("check", help="regression check: exit 0 if every metric passes, 1 otherwise")
    check.add_argument("cases", nargs="+", metavar="CASE_OR_FILE")
    check.add_argument("--baseline", metavar="FILE", help="baseline file of lines to compare against")
    check.add_argument("--update-baseline", action="store_true", help="write the baseline from this run")
    check.add_argument("--cache", default=None, help="run cache folder (default: none)")
    _add_run_options(check)
    check.set_defaults(handler=_command_check)

    study = commands.add_parser("study", help="one of the paper's Section 4 series through every model")
    study.add_argument("name", choices=("defect-number", "distribution", "interval", "width"))
    _add_sweep_options(study)
    add_model_options(study)
    _add_workers(study)
    study.set_defaults(handler=_command_study)

    assumptions = commands.add_parser("assumptions", help="one case through each contact-model assumption")
    assumptions.add_argument("case", metavar="CASE_OR_FILE")
    assumptions.add_argument("--lumped-only", action="store_true", help="lumped variants only (no other model)")
    _add_workers(assumptions)
    _add_sweep_options(assumptions)
    assumptions.set_defaults(handler=_command_assumptions)

    sweep = commands.add_parser("sweep", help="a case file's [[sweep]] grid through every model")
    sweep.add_argument("file", metavar="SWEEP_FILE")
    _add_sweep_options(sweep)
    add_model_options(sweep)
    _add_workers(sweep)
    sweep.set_defaults(handler=_command_sweep)

    listing = commands.add_parser("cases", help="list the built-in cases")
    listing.set_defaults(handler=_command_cases)

    for name, entry in registered_models().items():
        single = commands.add_parser(name, help=f"run one model on one case: {entry.description or name}")
        single.add_argument("case", metavar="CASE_OR_FILE", help="a built-in case name or a TOML case file")
        single.add_argument("--out", required=True, help="output folder")
        add_model_options(single, models=[name], select=False)
        single.set_defaults(handler=_command_model, model=name)

    mesh = commands.add_parser("mesh", help="write the bearing's meshes (STL, GLB) and pictures")
    mesh.add_argument("case", metavar="CASE_OR_FILE", help="a built-in case name or a TOML case file")
    mesh.add_argument("--out", required=True, help="output folder")
    mesh.set_defaults(handler=_command_mesh)
    add_contact_command(commands)
    add_housing_fit_command(commands)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the console script; returns the exit code."""
    arguments = build_parser().parse_args(list(sys.argv[1:] if argv is None else argv))
    if arguments.command is None:
        arguments = build_parser().parse_args(["run"])
    try:
        return arguments.handler(arguments)
    except CaseError as error:
        print(f"bearing-xcheck: error: {error}", file=sys.stderr)
        return 2
    except SolverError as error:
        print(f"bearing-xcheck: run failed: {error}", file=sys.stderr)
        return 3
    except BrokenPipeError:  # output piped into a reader that stopped early (e.g. head)
        sys.stderr.close()
        return 0
    except OSError as error:  # e.g. an output folder that cannot be created or written
        print(f"bearing-xcheck: error: {error.filename or ''}: {error.strerror or error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
