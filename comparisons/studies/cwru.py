"""The CWRU cases with their real pits: lumped, mesh3d (where it takes pits) and the recording.

``run_cwru(out_dir, specs, workers, progress)`` is the whole job (``bearing-xcheck run --cwru``):
the four built-in outer-race ``cwru-*`` cases (``cases.builtin.CWRU_RECORDINGS``) and their ``-axial``
twins (below) through :func:`comparisons.agreement.crosscheck.run_cross_checks` with their recordings,
the cross-check report (``report.html``/``.md``, ``summary.json``) and ``cwru.html``/``cwru.md``/``cwru.json``
with, per case, each source's dominant envelope order, the signature differences between every
two sources, and whether each model puts the envelope f_o lines of the three 0.007 in positions
in the recordings' order; then the inner-race and ball cases (``cwru-ir007``, ``cwru-ir021``,
``cwru-b007``, ``cwru-b021``, both sets) on their line families (``comparisons.studies.cwru_parts``:
``cwru_parts.html``/``.md``/``.json``).

Envelope lines are the comparison's (``comparisons.agreement.sources``: every source resampled
to the recording's 12 kHz, band-passed 2-5 kHz, magnitude of the analytic signal, mean removed,
lines at exactly n f_o, the recording's f_o searched within its slip allowance), along x (the
radial load direction; the CWRU accelerometer sits at 12 o'clock, on the load line). The
recording's line height is its f_o line over the median of its envelope spectrum over
10-1000 Hz; a model's envelope has no noise floor, so the ordering across positions is judged on
the f_o line amplitudes (m/s²), which for the recordings give the same order as the heights.

Models: every spec given, except that a multibody spec whose outer raceway holds through-width
notches only (``planar``, ``torus``, ``torus3d``) is replaced by ``outer = "mesh3d"``, the only
representation meant to take a pit (``comparisons.studies.cwru_specs``). If a model refuses the pits
or fails on a case, the job runs that case without it and says why in ``cwru.md``
(``CwruRun.notes``); one that runs on no case is named once.

``run_cwru`` runs two case sets (``CASE_SETS``): the radial-only cases and their ``-axial`` twins
with the identified load state (``cases.builtin.CWRU_LOAD_STATE``: clearance, axial load, the pits on
the loaded contact track), on which a 2-DOF spec runs as its 3-DOF variant and the multibody model
as mesh3d with the kinematic cage (the multibody model that carries an axial load; a free cage or
another outer is refused and named in the notes); the clock-position table with issue 17's goal for
every model is ``comparisons.studies.cwru_positions``.
"""

from __future__ import annotations

import dataclasses
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from cases.builtin import (
    BUILTIN_CASES,
    CWRU_LOAD_STATE,
    CWRU_LOAD_STATE_CASES,
    CWRU_RADIAL_LOAD_N,
    CWRU_RECORDINGS,
    builtin_case,
    load_state_name,
    recording_path,
)
from cases.case import Case
from cases.errors import CaseError
from cases.housing import Housing
from cases.lines import dominant_order
from comparisons.agreement.crosscheck import CrossCheck, run_cross_checks
from comparisons.agreement.metrics import normalised_signature
from comparisons.agreement.sources import EnvelopeBand, ProcessedSource, process_source, source_from_response
from comparisons.recordings.measured import MeasuredRecording, load_measured
from comparisons.reports.bundle import report_bundle
from comparisons.reports.crosscheck_report import write_cross_check_report
from comparisons.reports.envelope_shape import add_envelope_shapes
from comparisons.runs.specs import ModelSpec, run_model
from comparisons.signals.spectra import DEFAULT_ENVELOPE_BAND_HZ
from comparisons.studies.cwru_housing import add_goal_section, with_housing
from comparisons.studies.cwru_parts_report import run_cwru_parts
from comparisons.studies.cwru_positions import (
    NO_LINE_FRACTION,
    POSITION_HEADER,
    PositionRow,
    order_text,
    position_rows,
    position_table,
)
from comparisons.studies.cwru_specs import cwru_specs, runnable_specs

CWRU_CASES = tuple(spec.name for spec in CWRU_RECORDINGS)
ORDERING_CASES = ("cwru-or007-6", "cwru-or007-3", "cwru-or007-12")
"""The three clock positions of the 0.007 in pit (the recordings' order of f_o lines, highest first)."""
LOAD_STATE_ORDERING_CASES = tuple(load_state_name(name) for name in ORDERING_CASES)
CASE_SETS = (("radial only", CWRU_CASES, ORDERING_CASES),
             ("identified load state", CWRU_LOAD_STATE_CASES, LOAD_STATE_ORDERING_CASES))
"""(label, every case, the three 0.007 in positions) of each set ``run --cwru`` runs."""
HEIGHT_REFERENCE_BAND_HZ = (10.0, 1000.0)
DIRECTION = "x"
RECORDING_RATE_HZ = 12_000.0  # the 12k_ files' rate: the common rate of a comparison with them


CHOICES = [
    ["clock position -> angle from the load direction", "6 o'clock 0 deg, 3 o'clock 90 deg, 12 o'clock 180 deg",
     "gravity loads the drive-end bearing at 0 hp; the recordings' f_o lines 6 > 3 > 12 "
     "(cases.builtin.clock_angle_deg, benchmarks/cwru_clock_angles.py)"],
    ["radial load", f"{CWRU_RADIAL_LOAD_N:g} N along +x, gravity 0 (folded into the load)",
     "not published; estimated share of the rotor and coupling weight (cases.builtin.cwru_case); "
     "benchmarks/cwru_load_sweep.py: dominant order and ordering independent of 25-400 N, signature not"],
    ["shaft speed", "the rpm stored in each file (X<nnn>RPM)", "tests/test_cwru_cases.py reads it back"],
    ["pits", "0.1778 or 0.5334 mm diameter, 0.2794 mm deep; centred in the groove on the radial-only cases, "
     f"{CWRU_LOAD_STATE.pit_axial_offset_m * 1e3:.4g} mm across it (on the loaded contact track) on the -axial ones",
     "the data set's fault sizes; the axial position is not published: a centred pit lies outside every loaded "
     "contact at the files' 9.4 deg, the recordings show lines at every clock position (cases.builtin.CwruIdentifiedState)"],
    ["simulation", "0.5 s (0.1 s start-up), 96 kHz", "cases.builtin.CWRU_SIMULATION"],
    ["load state (the -axial cases)",
     f"P_d {CWRU_LOAD_STATE.clearance_m * 1e6:.3g} µm, radial load at {CWRU_LOAD_STATE.load_direction_deg:.3g} deg from "
     f"6 o'clock towards 3, F_a {CWRU_LOAD_STATE.or007_axial_load_n:.3g} N (OR007), "
     f"{CWRU_LOAD_STATE.or021_axial_load_n:.3g} N (OR021)",
     "P_d and the direction fitted to the OR007 line ratios @3/@6, @12/@6; F_a from the files' f_o; OR021@6 held out "
     "(cases.builtin.CwruIdentifiedState, benchmarks/cwru_load_state.py); run by the lumped 3-DOF variant and "
     "mesh3d (kinematic cage), both meeting the pit where the loaded contact runs"],
]


@dataclass(frozen=True)
class CwruCaseResult:
    """One CWRU case: per source its envelope lines (x, orders of the case), dominant order and
    normalised signature; per pair of sources the largest |signature difference| over the lines;
    the recording's f_o line over its median envelope level."""

    case: str
    clock_hour: int
    angle_deg: float
    orders: tuple[int, ...]
    envelope_lines: dict[str, list[float]]
    dominant: dict[str, int]
    signature: dict[str, list[float]]
    signature_difference: dict[str, float]
    recording_height: float | None


@dataclass(frozen=True)
class Ordering:
    """One source's f_o lines at the three positions (in ``ORDERING_CASES`` order), its order
    highest first (``"6 > 3 > 12"``; ``=`` joins lines within ``TIE_FRACTION``) and whether that
    is the recordings' strict order."""

    source: str
    f_o_lines: dict[str, float]
    order: str
    reproduces: bool


@dataclass
class CwruRun:
    """Everything the job found: the cross-checks, their per-case results, the ordering per
    source, and notes on which models ran (and why not)."""

    checks: list[CrossCheck]
    results: list[CwruCaseResult]
    orderings: list[Ordering]
    notes: list[str] = field(default_factory=list)
    positions: list[PositionRow] = field(default_factory=list)


def cwru_recordings(names: Sequence[str] = CWRU_CASES) -> dict[str, MeasuredRecording]:
    """The recording (drive-end channel, m/s²) of each named built-in case."""
    return {name: load_measured(recording_path(name)) for name in names}


def recording_line_height(source: ProcessedSource, direction: str = DIRECTION) -> float:
    """The f_o envelope line over the median envelope level over 10-1000 Hz (dimensionless)."""
    floor = float(np.median(source.spectra[direction].band(*HEIGHT_REFERENCE_BAND_HZ).amplitudes))
    return source.lines[direction].amplitudes[0] / floor


def model_envelope_lines(spec: ModelSpec, case: Case, rate_hz: float = RECORDING_RATE_HZ) -> dict[str, np.ndarray]:
    """One model run's envelope lines (x and y, the case's orders) processed exactly as against a
    recording at ``rate_hz``, without one (for sweeps over angles and loads)."""
    source = source_from_response(run_model(spec, case), case)
    processed = process_source(source, rate_hz, case.agreement.orders, case.simulation.transient_s, DEFAULT_ENVELOPE_BAND_HZ)
    return {direction: lines.amplitudes for direction, lines in processed.lines.items()}


def case_result(check: CrossCheck) -> CwruCaseResult:
    """The envelope verdicts of one cross-check run with its recording."""
    if not check.envelope:
        raise CaseError(f"case {check.case.name}: no envelope lines (the cross-check ran without its recording)")
    orders = tuple(check.case.agreement.orders)
    lines = {s.name: [float(a) for a in s.lines[DIRECTION].amplitudes] for s in check.envelope}
    signatures = {name: [float(v) for v in normalised_signature(np.array(a))] for name, a in lines.items()}
    names = list(lines)
    differences = {
        f"{a} vs {b}": float(np.max(np.abs(np.subtract(signatures[a], signatures[b]))))
        for i, a in enumerate(names) for b in names[i + 1:]
    }
    measured = [s for s in check.envelope if s.measured]
    entry = BUILTIN_CASES[check.case.name]
    return CwruCaseResult(
        case=check.case.name,
        clock_hour=entry.clock_hour,
        angle_deg=check.case.defects[0].angle_deg,
        orders=orders,
        envelope_lines=lines,
        dominant={s.name: dominant_order(s.lines[DIRECTION], among=orders) for s in check.envelope},
        signature=signatures,
        signature_difference=differences,
        recording_height=recording_line_height(measured[0]) if measured else None,
    )


def _order_text(values: dict[str, float]) -> str:
    """``cwru_positions.order_text`` of f_o lines given by case name."""
    return order_text({BUILTIN_CASES[name].clock_hour: value for name, value in values.items()})


def line_height_orderings(results: Sequence[CwruCaseResult], positions: Sequence[str] = ORDERING_CASES) -> list[Ordering]:
    """Per source: the order of its envelope f_o lines (x) over the three 0.007 in ``positions``, and
    whether it is the recordings' (a tie is no order). Empty if a position is missing."""
    by_case = {r.case: r for r in results}
    if not all(name in by_case for name in positions):
        return []
    first = by_case[positions[0]].envelope_lines
    sources = [s for s in first if all(s in by_case[c].envelope_lines for c in positions)]
    measured_order = None
    if "measured" in sources:
        measured_order = _order_text({c: by_case[c].envelope_lines["measured"][0] for c in positions})
    orderings = []
    for source in sources:
        values = {c: by_case[c].envelope_lines[source][0] for c in positions}
        order = _order_text(values)
        orderings.append(Ordering(source, values, order, "=" not in order and order == measured_order))
    return orderings


def cross_check_cwru(
    cases: Sequence[Case],
    specs: Sequence[ModelSpec] | None = None,
    workers: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    cache_dir: Path | None = None,
    recordings: dict[str, MeasuredRecording] | None = None,
    envelope_band_hz: EnvelopeBand = DEFAULT_ENVELOPE_BAND_HZ,
) -> CwruRun:
    """The CWRU cases through the models and their recordings (``run_cross_checks``). Each model
    first runs on its own into the run cache (``cache_dir``, else a temporary one), so a model
    that refuses the pits or fails is dropped by name, with its error in the notes.
    ``envelope_band_hz``: the comparison's envelope band (Hz, or ``"auto"``: a kurtogram per source)."""
    chosen, notes = cwru_specs(specs, axial=any(case.operating.axial_load_n > 0.0 for case in cases))
    recordings = recordings if recordings is not None else cwru_recordings([c.name for c in cases])
    with tempfile.TemporaryDirectory(prefix="cwru-runs-") as scratch:
        cache = Path(cache_dir) if cache_dir is not None else Path(scratch)
        per_case, failures = runnable_specs(cases, chosen, recordings, workers, progress, cache)
        notes += failures
        chosen = [spec for spec in chosen if any(spec in kept for kept in per_case.values())]
        if not all(per_case.values()):
            raise CaseError("models: none of " + "; ".join(failures) + " ran on the CWRU cases")
        groups: dict[tuple[ModelSpec, ...], list[Case]] = {}
        for case in cases:
            groups.setdefault(tuple(per_case[case.name]), []).append(case)
        by_name = {check.case.name: check for group, members in groups.items()
                   for check in run_cross_checks(members, list(group), recordings, workers, None, cache,
                                                 envelope_band_hz=envelope_band_hz)}
        checks = [by_name[case.name] for case in cases]
    notes.append("models run: " + ", ".join(s.label for s in chosen))
    results = [case_result(check) for check in checks]
    orderings, positions = [], []
    for label, names, ordering_names in CASE_SETS:
        orderings += line_height_orderings(results, ordering_names)
        positions += position_rows(checks, label, {BUILTIN_CASES[n].clock_hour: n for n in ordering_names}, names)
    return CwruRun(checks, results, orderings, notes, positions)


def _without_defect_line(run: CwruRun) -> set[tuple[str, str]]:
    """(case, model) pairs whose f_o line is below NO_LINE_FRACTION of that model's largest over
    the cases: the defect shows nothing there, so its dominant order and signature are the
    healthy bearing's."""
    largest: dict[str, float] = {}
    for r in run.results:
        for source, lines in r.envelope_lines.items():
            largest[source] = max(largest.get(source, 0.0), lines[0])
    return {(r.case, source) for r in run.results for source, lines in r.envelope_lines.items()
            if source != "measured" and lines[0] < NO_LINE_FRACTION * largest[source]}


def _tables(run: CwruRun) -> list[tuple[str, list[str], list[list[str]]]]:
    silent = _without_defect_line(run)
    per_case = []
    for r in run.results:
        for source, lines in r.envelope_lines.items():
            height = f"{r.recording_height:.0f}" if source == "measured" and r.recording_height else ""
            note = "no defect line (healthy level)" if (r.case, source) in silent else ""
            per_case.append([r.case, f"{r.clock_hour} o'clock = {r.angle_deg:g} deg", source, *[f"{a:.4g}" for a in lines],
                             *[f"{v:.3f}" for v in r.signature[source]], f"{r.dominant[source]} f_o", height, note])
    orders = run.results[0].orders if run.results else (1, 2, 3)
    header = ["case", "position", "source", *[f"{n} f_o (m/s²)" for n in orders], *[f"{n} f_o norm." for n in orders],
              "dominant", "f_o / median", "note"]
    differences = [[r.case, pair, f"{value:.3f}"] for r in run.results for pair, value in r.signature_difference.items()]
    ordering = [[o.source, *[f"{v:.4g}" for v in o.f_o_lines.values()], o.order, "yes" if o.reproduces else "no"]
                for o in run.orderings]
    return [
        ("Envelope lines along x, per case and source", header, per_case),
        ("Largest signature difference over the lines, per pair of sources",
         ["case", "sources", "largest abs. difference"], differences),
        ("Envelope f_o line at 6, 3 and 12 o'clock (0.007 in pit) and its order",
         ["source", "6 o'clock f_o", "3 o'clock f_o", "12 o'clock f_o", "order (o'clock)", "the recordings' order"],
         ordering),
        ("The f_o line at every clock position beside the recordings' (issue 17's goal: lines at 3 and 12 o'clock, "
         "6 > 3 > 12, ratios within 2 x, f_o within 0.05 %)", POSITION_HEADER, position_table(run.positions)),
    ]


def write_cwru_summary(run: CwruRun, out_dir: Path) -> list[Path]:
    """``cwru.md``, ``cwru.html`` and ``cwru.json`` (the tables above, notes, every number)."""
    with report_bundle(out_dir, "CWRU cases: models against the recordings (envelope)", "cwru") as bundle:
        for note in run.notes:
            bundle.document.paragraph(note)
        for title, header, rows in _tables(run):
            bundle.document.heading(title, 3)
            bundle.document.table(header, rows)
        channels = add_envelope_shapes(bundle, run.checks)  # issue 18: the channel and the envelope's shape
        add_goal_section(bundle, run.checks)
        bundle.document.heading("Choices of the CWRU cases and where they are argued", 3)
        bundle.document.table(["choice", "value", "why"], CHOICES)
        bundle.summary = {
            "notes": run.notes,
            "envelope_channel": channels,
            "cases": [dataclasses.asdict(r) for r in run.results],
            "orderings": [dataclasses.asdict(o) for o in run.orderings],
            "positions": [{**dataclasses.asdict(p), "goal": p.goal} for p in run.positions],
        }
    return bundle.written


def run_cwru(
    out_dir: Path,
    specs: Sequence[ModelSpec] | None = None,
    workers: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    cache_dir: Path | None = None,
    envelope_band_hz: EnvelopeBand = DEFAULT_ENVELOPE_BAND_HZ,
    housing: Housing | None = None,
) -> list[Path]:
    """The CWRU cases through the models and their recordings: the outer-race cases' cross-check report and
    CWRU summary, then the inner-race and ball cases' part report (``comparisons.studies.cwru_parts_report``,
    both sets), in ``out_dir``; returns every file written. ``specs`` None: every available
    model; ``progress(done, total)`` counts runs; ``cache_dir`` None: a temporary run cache;
    ``housing``: every case's housing (``comparisons.studies.cwru_housing``; None: the cases as built)."""
    started = time.perf_counter()
    runs = [cross_check_cwru(with_housing([builtin_case(name) for name in names], housing), specs, workers, progress, cache_dir,
                             envelope_band_hz=envelope_band_hz) for _, names, _ in CASE_SETS]
    run = CwruRun([c for r in runs for c in r.checks], [x for r in runs for x in r.results], [], [], [])
    for (label, _, _), part in zip(CASE_SETS, runs):
        run.notes += [f"{label}: {note}" for note in part.notes]
        run.orderings += part.orderings
        run.positions += part.positions
    written = write_cross_check_report(run.checks, Path(out_dir), time.perf_counter() - started)
    written += write_cwru_summary(run, Path(out_dir))
    return written + run_cwru_parts(Path(out_dir), cwru_specs(specs), cwru_specs(specs, axial=True), workers, cache_dir,
                                    housing=housing)  # issue 19: the inner-race and ball cases, both sets

