"""The CWRU rig's load state identified from the three OR007 recordings (lumped 3-DOF model).

Unknowns: the diametral clearance P_d (one bearing, one mounting), the direction θ_r of the
radial load (deg from 6 o'clock towards 3 o'clock; the data set's description puts the load zone
at 3 o'clock, θ_r = 90, the recordings are strongest at 6, θ_r = 0) and per file the axial load
F_a. The radial load's magnitude stays the estimate of ``cases.builtin.CWRU_RADIAL_LOAD_N``.

Evidence, all measured on the recordings by the comparison's own pipeline
(``comparisons.agreement.sources``: 2-5 kHz envelope, lines at n f_o with the recording's f_o
searched within ± 1 %):

- each file's f_o over its shaft rate gives its loaded contact angle α_k, through
  f_o / f_r = (Z/2)(1 - (d/D) cos α); given P_d, F_a,k is the axial load whose load-weighted α
  (``Case.contact_angle_rad``) is α_k (a one-dimensional root, not a fit);
- the f_o envelope line of each file (m/s²): the ratios @3/@6 and @12/@6 are the two numbers
  (P_d, θ_r) are fitted to, least squares on their logarithms, over a grid then Nelder-Mead.

The model's line at a clock position is taken direction-blind, sqrt(x² + y²) of its f_o envelope
lines: the 12 o'clock sensor sees the 3 o'clock pit as strongly as the recordings do (0.72 of
6 o'clock) only through the housing's 2-5 kHz resonance, which a rigid ring's projection on the
sensor line (x) cannot give (a pit at 90 deg from the sensor line pushes across it); the x lines
are reported beside it. A radial load at θ_r is represented by rotating the pits by -θ_r (the
load stays along +x of ``cases``), which leaves the direction-blind line unchanged.

The pits' position across the groove is not published and is an unknown too: at the OR007 files'
contact angle every loaded outer contact runs 0.69 mm from the groove's centre plane, so a centred
pit lies outside all of them (no line in either fidelity) while the recordings show lines at every
clock position (evidence: ``cases.builtin.CwruIdentifiedState``). Every pit is therefore placed on
the OR007 files' contact track, z_p = r_o sin α (``pit_axial_offset_m``), from their f_o alone, before
the fit; one z_p for all four files (a pit is machined before the bearing is mounted: its position
cannot follow a file's load state), so OR021@6, whose own track runs at 0.51 mm, meets its larger pit
0.18 mm off the pit's centre. Both fidelities see the pits the same way there (tests/test_lumped_3dof.py).

OR021@6 is held out: its F_a comes from its own f_o with the OR007 clearance and direction, and
the check is its f_o line over OR007@6's, recordings against the model (not fitted).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import brentq, minimize

from cases.case import Case
from cases.errors import CaseError
from comparisons.agreement.crosscheck import case_for_recording
from comparisons.agreement.sources import process_source, source_from_measured
from comparisons.recordings.measured import MeasuredRecording
from comparisons.runs.specs import ModelSpec
from comparisons.signals.spectra import DEFAULT_ENVELOPE_BAND_HZ

FIT_CASES = ("cwru-or007-6", "cwru-or007-3", "cwru-or007-12")
"""The three files the load state is identified on (6 o'clock first: the ratios' reference)."""
CHECK_CASE = "cwru-or021-6"
LUMPED_3DOF = ModelSpec("lumped", (("degrees_of_freedom", 3),))
CLEARANCE_GRID_M = tuple(k * 2e-6 for k in range(1, 11))  # 2-20 µm: the 6205's normal class is 6-20 µm
DIRECTION_GRID_DEG = tuple(range(-30, 91, 15))  # 9 o'clock side to the data set's 3 o'clock
AXIAL_BRACKET_N = (1e-3, 5e3)


@dataclass(frozen=True)
class FileEvidence:
    """One recording as measured: its f_o (Hz), f_o / f_r, the contact angle α it implies (rad)
    and its f_o envelope line (m/s², along the sensor)."""

    case: str
    f_o_hz: float
    ratio: float
    contact_angle_rad: float
    f_o_line_m_s2: float


def contact_angle_from_ratio(case: Case, ratio: float) -> float:
    """α (rad) from f_o / f_r = (Z/2)(1 - (d/D) cos α) with the case's ball and pitch diameters."""
    geometry = case.geometry
    cosine = (1.0 - 2.0 * ratio / geometry.ball_count) * geometry.pitch_diameter_m / geometry.ball_diameter_m
    if not 0.0 < cosine <= 1.0:
        raise CaseError(f"f_o / f_r = {ratio:.5g} implies no contact angle (cos α = {cosine:.5g})")
    return math.acos(cosine)


def file_evidence(case: Case, recording: MeasuredRecording) -> FileEvidence:
    """The recording's f_o and f_o envelope line through the comparison's pipeline (its own rate)."""
    prepared = case_for_recording(case, recording)
    source = source_from_measured(recording, prepared)
    processed = process_source(source, recording.sampling_rate_hz, prepared.agreement.orders,
                               prepared.simulation.transient_s, DEFAULT_ENVELOPE_BAND_HZ,
                               prepared.agreement.measured_slip_fraction)
    direction = recording.direction
    f_o_hz = processed.fundamental_hz[direction]
    ratio = f_o_hz / recording.shaft_speed_hz
    return FileEvidence(case.name, f_o_hz, ratio, contact_angle_from_ratio(case, ratio),
                        float(processed.lines[direction].amplitudes[0]))


def pit_axial_offset_m(case: Case, contact_angle_rad: float) -> float:
    """z_p = r_o sin α (m): where the outer contact runs across the groove at the contact angle α
    (``lumped.deviation.contact_track_z_m`` per ball), r_o = f_o D_b the outer groove radius."""
    return case.geometry.outer_groove_radius_m * math.sin(contact_angle_rad)


def with_load_state(case: Case, clearance_m: float, axial_load_n: float, load_direction_deg: float,
                    pit_offset_m: float = 0.0) -> Case:
    """The case with P_d, F_a and its pits turned by -θ_r (the radial load at θ_r from 6 o'clock) and
    moved to ``pit_offset_m`` across the groove."""
    turn = math.radians(load_direction_deg)
    defects = tuple(replace(d, angle_rad=(d.angle_rad - turn) % (2.0 * math.pi), axial_offset_m=pit_offset_m)
                    for d in case.defects)
    return replace(case, geometry=replace(case.geometry, diametral_clearance_m=clearance_m),
                   operating=replace(case.operating, axial_load_n=axial_load_n), defects=defects)


def axial_load_for_angle(case: Case, clearance_m: float, contact_angle_rad: float) -> float:
    """F_a (N) whose load-weighted contact angle on ``case`` with clearance P_d is α."""

    def excess(axial_n: float) -> float:
        return with_load_state(case, clearance_m, axial_n, 0.0).contact_angle_rad - contact_angle_rad

    low, high = AXIAL_BRACKET_N
    if excess(low) > 0.0 or excess(high) < 0.0:
        raise CaseError(f"case {case.name}: no axial load in {AXIAL_BRACKET_N} N gives α = "
                        f"{math.degrees(contact_angle_rad):.3f} deg with P_d = {clearance_m * 1e6:.3g} µm")
    return float(brentq(excess, low, high, xtol=1e-9, rtol=1e-12))


def direction_blind_line(lines: dict[str, np.ndarray]) -> float:
    """The f_o envelope line as a direction-blind sensor sees it: sqrt(x² + y²) (m/s²)."""
    return float(math.hypot(lines["x"][0], lines["y"][0]))


@dataclass(frozen=True)
class Identification:
    """P_d (m), θ_r (deg), the OR007 files' common contact angle (rad) and the pits' axial position
    on its track (m), F_a per case (N), the evidence, the model's ratios at the fit (@3/@6, @12/@6)
    against the recordings', and the held-out case's line over OR007@6 (model, recording)."""

    clearance_m: float
    load_direction_deg: float
    fit_contact_angle_rad: float
    pit_axial_offset_m: float
    axial_load_n: dict[str, float]
    evidence: dict[str, FileEvidence]
    model_ratios: tuple[float, float]
    measured_ratios: tuple[float, float]
    check_ratio: tuple[float, float] | None
    evaluations: int


def _model_line(case: Case, clearance_m: float, axial_n: float, direction_deg: float, pit_offset_m: float) -> float:
    from comparisons.studies.cwru import model_envelope_lines

    loaded = with_load_state(case, clearance_m, axial_n, direction_deg, pit_offset_m)
    return direction_blind_line(model_envelope_lines(LUMPED_3DOF, loaded))


def identify(cases: dict[str, Case], recordings: dict[str, MeasuredRecording], refine: bool = True,
             grid_out: list[tuple[float, float, float, float]] | None = None,
             grid: tuple[Sequence[float], Sequence[float]] = (CLEARANCE_GRID_M, DIRECTION_GRID_DEG)) -> Identification:
    """(P_d, θ_r) from the OR007 line ratios, one F_a for the three OR007 files from their mean
    f_o / f_r, the held-out OR021@6's F_a from its own; ``cases``: the radial-only built-in cases
    by name. ``grid``: the start grid (P_d in m, θ_r in deg); ``grid_out`` collects (P_d µm,
    θ_r deg, @3/@6, @12/@6) of every point evaluated."""
    evidence = {name: file_evidence(cases[name], recordings[name]) for name in cases if name in recordings}
    six, three, twelve = FIT_CASES
    measured = (evidence[three].f_o_line_m_s2 / evidence[six].f_o_line_m_s2,
                evidence[twelve].f_o_line_m_s2 / evidence[six].f_o_line_m_s2)
    prepared = {name: case_for_recording(cases[name], recordings[name]) for name in evidence}
    fit_angle = contact_angle_from_ratio(prepared[six], float(np.mean([evidence[n].ratio for n in FIT_CASES])))
    pit_offset = pit_axial_offset_m(prepared[six], fit_angle)
    count = 0

    def ratios(clearance_m: float, direction_deg: float) -> tuple[float, float]:
        nonlocal count
        count += 1
        axial_n = axial_load_for_angle(prepared[six], clearance_m, fit_angle)
        line = {name: _model_line(prepared[name], clearance_m, axial_n, direction_deg, pit_offset) for name in FIT_CASES}
        return line[three] / line[six], line[twelve] / line[six]

    def cost(point: np.ndarray) -> float:
        clearance_um, direction_deg = point
        if not 0.5 <= clearance_um <= 40.0:
            return 1e3 + abs(clearance_um)
        model = ratios(clearance_um * 1e-6, direction_deg)
        if grid_out is not None:
            grid_out.append((float(clearance_um), float(direction_deg), *model))
        return float(sum(math.log(m / r) ** 2 for m, r in zip(model, measured)))

    start = [(cost(np.array([c * 1e6, d])), c * 1e6, d) for c in grid[0] for d in grid[1]]
    best = np.array(min(start)[1:])
    if refine:
        simplex = [best, best + [1.0, 0.0], best + [0.0, 5.0]]
        best = minimize(cost, best, method="Nelder-Mead",
                        options={"xatol": 0.05, "fatol": 1e-6, "initial_simplex": simplex}).x
    clearance_m, direction_deg = float(best[0]) * 1e-6, float(best[1])
    fit_axial = axial_load_for_angle(prepared[six], clearance_m, fit_angle)
    axial = {name: fit_axial for name in FIT_CASES}
    model = ratios(clearance_m, direction_deg)
    check = None
    if CHECK_CASE in evidence:
        axial[CHECK_CASE] = axial_load_for_angle(prepared[CHECK_CASE], clearance_m, evidence[CHECK_CASE].contact_angle_rad)
        lines = {six: _model_line(prepared[six], clearance_m, fit_axial, direction_deg, pit_offset),
                 CHECK_CASE: _model_line(prepared[CHECK_CASE], clearance_m, axial[CHECK_CASE], direction_deg, pit_offset)}
        check = (lines[CHECK_CASE] / lines[six], evidence[CHECK_CASE].f_o_line_m_s2 / evidence[six].f_o_line_m_s2)
    return Identification(clearance_m, direction_deg, fit_angle, pit_offset, axial, evidence, model, measured, check,
                          count)
