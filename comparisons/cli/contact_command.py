"""``bearing-xcheck contact CASE_OR_FILE --out DIR [--load-n N] [--half-space-only]``: the elastic references.

The half-space and, for a through notch, the FE walls' reference (issue 20) side by side with every law.

Writes ``contact.json`` (Hertz checks of the half-space solver, the edge sweep of every contact
law and their differences; see ``comparisons.studies.contact_report``), ``contact.md``,
``contact.html`` and the figures (pressure fields healthy and on the notch edge, load against
position), staged: a failure leaves the folder as it was. A bad ``--load-n`` is a one-line
``CaseError`` naming it (exit 2, nothing written).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from cases.errors import CaseError
from cases.toml_io import resolve_case
from cases.validation import require_range
from comparisons.runs.progress import ProgressBar

LOAD_LIMIT_N = 1e4
"""Upper bound of ``--load-n`` (N): far above any single-ball load of a bearing this size (the
6205's basic static load rating, 7.85 kN, is the whole bearing's)."""
SWEEP_POSITIONS = 100


def load_from_option(text: str | None) -> float | None:
    """``--load-n`` as newtons, refused with one line naming the option."""
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        raise CaseError(f"--load-n: {text!r} is not a number; allowed range (0, {LOAD_LIMIT_N:g}] N") from None
    if not math.isfinite(value):
        raise CaseError(f"--load-n: {text} is outside the allowed range (0, {LOAD_LIMIT_N:g}]")
    return require_range("--load-n", value, low=0.0, low_inclusive=False, high=LOAD_LIMIT_N)


def _command_contact(arguments: argparse.Namespace) -> int:
    from comparisons.studies.contact_laws import compare_case, reference_positions
    from comparisons.studies.contact_report import hertz_checks, write_contact_report
    from contact.fe_walls import FeSettings

    extra_load = load_from_option(arguments.load_n)
    case = resolve_case(arguments.case)
    fe = None if arguments.half_space_only else FeSettings()
    checks = hertz_checks(case, extra_load)
    bar = ProgressBar(reference_positions(case, SWEEP_POSITIONS, fe), "contact edge sweeps", " positions")
    bar.update(0)
    comparisons = compare_case(case, count=SWEEP_POSITIONS, progress=bar.update, fe=fe)
    written = write_contact_report(case, checks, comparisons, Path(arguments.out))
    worst = max(abs(pair.relative_difference) for check in checks for pair in check.pairs.values())
    print(f"contact: {case.name}: half-space vs Hertz within {100 * worst:.2f} % ({len(checks)} contacts)")
    for comparison in comparisons:
        reference = comparison.half_space
        print(f"{comparison.defect.label()}: half-space on {reference.grid.rolling_cells} x {reference.grid.axial_cells} "
              f"cells loses {reference.load_loss_integral_n_m * 1e3:.3g} N mm")
        if comparison.fe_walls is not None:
            print(f"{comparison.defect.label()}: FE walls on the same cells lose "
                  f"{comparison.fe_walls.load_loss_integral_n_m * 1e3:.3g} N mm")
        for difference in (*comparison.differences, *comparison.fe_differences):
            print(f"  {difference.verdict()}")
        for law, reason in comparison.left_out.items():
            print(f"  {law} left out: {reason}")
        decision = comparison.footprint_decision()
        if decision is not None:
            print(f"  {decision['sentence']}")
    for path in written:
        print(f"  wrote {path}")
    return 0


def add_contact_command(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Add ``contact`` to the CLI's subcommands (``build_parser`` calls this)."""
    parser = subparsers.add_parser("contact", help="the elastic half-space reference: Hertz checks and every "
                                                   "contact law across a notch edge")
    parser.add_argument("case", metavar="CASE_OR_FILE", help="a built-in case name or a TOML case file")
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--load-n", default=None, metavar="N",
                        help="one more ball load (N) for the Hertz checks (beside 5, 20, 49 and 60 N)")
    parser.add_argument("--half-space-only", action="store_true",
                        help="leave out the FE walls' reference (its FE model takes a few minutes once per notch, "
                             "then comes from the cache)")
    parser.set_defaults(handler=_command_contact)
    return parser
