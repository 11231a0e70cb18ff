"""Command line: ``bearing-xcheck`` (same as ``python -m comparisons``).

Bad input prints one line naming the field and the allowed range, and exits with code 2.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from cases.builtin import BUILTIN_CASES, VALIDATION_CASES, builtin_case
from cases.errors import CaseError
from cases.toml_io import resolve_case
from comparisons.progress import ProgressBar

DEFAULT_REPORT_DIR = Path("xcheck-report")


def _command_cases(_: argparse.Namespace) -> int:
    width = max(len(name) for name in BUILTIN_CASES)
    for name, entry in BUILTIN_CASES.items():
        defects = ", ".join(f"{d.angle_deg:.4g}" for d in entry.case.defects) or "-"
        print(f"{name:<{width}}  {entry.series:<13}  defects at [{defects}] deg")
    return 0


def _command_lumped(arguments: argparse.Namespace) -> int:
    from comparisons.models import lumped_runner
    from comparisons.outputs import write_model_outputs

    case = resolve_case(arguments.case)
    response = lumped_runner(arguments.law)(case)
    written = write_model_outputs(response, case, Path(arguments.out))
    print(f"lumped: {case.name} simulated {case.simulation.duration_s:g} s in {response.wall_time_s:.2f} s")
    for path in written:
        print(f"  wrote {path}")
    return 0


def _command_mesh(arguments: argparse.Namespace) -> int:
    from meshes import export_bearing

    case = resolve_case(arguments.case)
    for path in export_bearing(case, Path(arguments.out)):
        print(f"  wrote {path}")
    return 0


def _command_run(arguments: argparse.Namespace) -> int:
    from comparisons.models import available_models
    from comparisons.report import run_entry, write_report

    models = available_models()
    cases = [builtin_case(name) for name in VALIDATION_CASES]
    bar = ProgressBar(len(cases) * len(models), "main job", " runs")
    runs = {}
    done = 0
    for case in cases:
        runs[case.name] = []
        for runner in models.values():
            runs[case.name].append(run_entry(case, runner(case)))
            done += 1
            bar.update(done)
    report = write_report(runs, Path(arguments.out))
    print(f"report written to {report.resolve()}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="bearing-xcheck",
        description="Cross-check rolling-bearing defect models across fidelities (Li et al. 2022).",
    )
    commands = parser.add_subparsers(dest="command")

    run = commands.add_parser("run", help="the main job: the paper's validation cases through every model")
    run.add_argument("--out", default=str(DEFAULT_REPORT_DIR), help="report folder (default ./xcheck-report)")
    run.set_defaults(handler=_command_run)

    listing = commands.add_parser("cases", help="list the built-in cases")
    listing.set_defaults(handler=_command_cases)

    lumped = commands.add_parser("lumped", help="run the lumped asymptotic model on one case")
    lumped.add_argument("case", metavar="CASE_OR_FILE", help="a built-in case name or a TOML case file")
    lumped.add_argument("--out", required=True, help="output folder")
    lumped.add_argument(
        "--law", default="asymptotic", choices=("asymptotic", "literal", "rectangular"), help="deviation law"
    )
    lumped.set_defaults(handler=_command_lumped)

    mesh = commands.add_parser("mesh", help="write the bearing's meshes (STL, GLB) and pictures")
    mesh.add_argument("case", metavar="CASE_OR_FILE", help="a built-in case name or a TOML case file")
    mesh.add_argument("--out", required=True, help="output folder")
    mesh.set_defaults(handler=_command_mesh)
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


if __name__ == "__main__":
    sys.exit(main())
