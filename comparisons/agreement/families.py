"""Agreement over a defect's line family (issue 19): the envelope lines of every source on the family
of the case's defect part, and each metric with its number, tolerance and verdict.

Families (``cases.kinematics.line_family_hz`` at the case's own contact angle and shaft speed): outer
n f_o; inner m BPFI + k f_r; ball 2 n BSF + k FTF. Every source goes through the comparison's
envelope (``comparisons.agreement.sources``: resampled to the slowest source's rate, band-passed,
magnitude of the analytic signal, mean removed); a model's lines are taken at its kinematic carrier,
a recording's at its own carrier searched within ± the slip allowance (the harmonic sum over the
carriers m = 1..3, as a recording's f_o is: ``effective_fundamental_hz``), with the file's f_r or FTF
for the sidebands. Every source's searched carrier is kept: for a model it is where its lines sit.

Metrics of a source against a reference (``family_agreement``):
1. ``family_dominant_line``: the family's largest line is the same (m, k);
2. ``family_signature_difference``: each line over the family's largest differs by <= the case's
   ``signature_tolerance`` (0.25, today's);
3. ``sideband_ratio_factor``: each sideband over its carrier, max(ours / theirs, theirs / ours) <= 2
   (issue 19's goal for the -/+ f_r and -/+ 2 f_r sidebands against a recording);
4. ``carrier_offset``: |searched carrier / the reference's - 1| <= 0.5 % (issue 19's goal: a model's
   BPFI within 0.5 % of a recording's).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np

from cases.case import Case
from cases.errors import CaseError
from cases.kinematics import line_family_hz
from comparisons.agreement.metrics import normalised_signature
from comparisons.agreement.sources import MEASURED_SLIP_FRACTION, Source, common_rate_hz, effective_fundamental_hz
from comparisons.signals.family_lines import Family, FamilyLines, family_lines
from comparisons.signals.spectra import DEFAULT_ENVELOPE_BAND_HZ, Spectrum, amplitude_spectrum, envelope_signal, resample_near

FAMILY_ORDERS = (1, 2, 3)
FAMILY_SIDEBANDS = {"outer": (0,), "inner": (-2, -1, 0, 1, 2), "ball": (-2, -1, 0, 1, 2)}
SIDEBAND_RATIO_FACTOR = 2.0  # issue 19: a sideband's ratio to its carrier within a factor of 2 of the recording's
CARRIER_TOLERANCE = 0.005  # issue 19: a model's BPFI within 0.5 % of a recording's


def case_part(case: Case) -> str:
    """The part every defect of ``case`` sits on (a CaseError for none or several)."""
    parts = sorted({defect.part for defect in case.defects})
    if len(parts) != 1:
        raise CaseError(f"defects: a line family needs defects on one part; case {case.name} has {parts or 'none'}")
    return parts[0]


def case_family(case: Case, orders: Sequence[int] = FAMILY_ORDERS, sidebands: Sequence[int] | None = None,
                shaft_speed_hz: float | None = None) -> Family:
    """The kinematic family of the case's defect part at its contact angle and shaft speed (or ``shaft_speed_hz``)."""
    part = case_part(case)
    shaft_hz = case.operating.shaft_speed_hz if shaft_speed_hz is None else shaft_speed_hz
    first = line_family_hz(part, case.geometry, shaft_hz, (1,), (0,) if part == "outer" else (0, 1),
                           case.contact_angle_rad)
    carrier_hz = first[(1, 0)]
    modulation_hz = first[(1, 1)] - carrier_hz if part != "outer" else 0.0
    chosen = tuple(FAMILY_SIDEBANDS[part] if sidebands is None else sidebands)
    return Family(part, carrier_hz, carrier_hz, modulation_hz, tuple(orders), chosen)


@dataclass(frozen=True)
class SourceFamily:
    """One source's envelope on the family: its lines, its searched carrier (Hz) and its display spectrum."""

    name: str
    measured: bool
    lines: FamilyLines
    searched_carrier_hz: float
    spectrum: Spectrum


def envelope_families(sources: Sequence[Source], family: Family, direction: str, start_s: float,
                      band_hz: tuple[float, float] = DEFAULT_ENVELOPE_BAND_HZ,
                      slip_fraction: float = MEASURED_SLIP_FRACTION) -> list[SourceFamily]:
    """Every source's envelope (along ``direction``, from ``start_s`` s) on ``family``; a measured
    source's carrier searched within ± ``slip_fraction``, its modulation the family's (the file's speed)."""
    rate_hz = common_rate_hz(sources)
    found = []
    for source in sources:
        signal, own_rate_hz = resample_near(source.accelerations_m_s2[direction], source.sampling_rate_hz, rate_hz)
        envelope = envelope_signal(signal, own_rate_hz, band_hz)
        envelope = envelope - envelope.mean()
        searched_hz = effective_fundamental_hz(envelope, own_rate_hz, family.kinematic_carrier_hz, family.orders,
                                               start_s, slip_fraction)
        taken = Family(family.part, searched_hz if source.measured else family.kinematic_carrier_hz,
                       family.kinematic_carrier_hz, family.modulation_hz, family.orders, family.sidebands)
        found.append(SourceFamily(source.name, source.measured, family_lines(envelope, own_rate_hz, taken, start_s),
                                  searched_hz, amplitude_spectrum(envelope, own_rate_hz, start_s)))
    return found


@dataclass(frozen=True)
class FamilyMetric:
    """One family metric of ``source`` against ``reference``; ``line`` names the family's line (or None)."""

    case: str
    source: str
    reference: str
    line: str | None
    metric: str
    value: float
    reference_value: float | None
    tolerance: float | None
    passed: bool | None

    def describe(self) -> str:
        """One line for a terminal: where, what, the numbers and the verdict."""
        verdict = {True: "pass", False: "FAIL", None: "reported"}[self.passed]
        reference = "" if self.reference_value is None else f" (reference {self.reference_value:.4g})"
        tolerance = "" if self.tolerance is None else f", tolerance {self.tolerance:.4g}"
        return (f"{self.case} | {self.source} vs {self.reference} | {self.line or 'family'} | "
                f"{self.metric} = {self.value:.4g}{reference}{tolerance}: {verdict}")

    def as_dict(self) -> dict:
        return asdict(self)


def dominant_line(lines: FamilyLines) -> tuple[int, int]:
    """The family's largest line (the first on a tie)."""
    return lines.family.lines[int(np.argmax(lines.amplitudes))]


def ratio_factor(ours: float, theirs: float) -> float:
    """max(ours / theirs, theirs / ours) of two ratios (inf when one is 0 or not finite)."""
    if not (ours > 0.0 and theirs > 0.0 and math.isfinite(ours) and math.isfinite(theirs)):
        return math.inf
    return max(ours / theirs, theirs / ours)


def family_agreement(case: str, reference: SourceFamily, source: SourceFamily,
                     signature_tolerance: float) -> list[FamilyMetric]:
    """Metrics 1-4 of the module docstring of ``source`` against ``reference`` (same family lines)."""
    ours, theirs = source.lines, reference.lines
    if ours.family.lines != theirs.family.lines:
        raise CaseError(f"family: {source.name} holds lines {ours.family.lines}, {reference.name} {theirs.family.lines}")
    family = ours.family
    names = (case, source.name, reference.name)
    ours_dominant, theirs_dominant = dominant_line(ours), dominant_line(theirs)
    results = [FamilyMetric(*names, None, "family_dominant_line", family.lines.index(ours_dominant),
                            family.lines.index(theirs_dominant), None, ours_dominant == theirs_dominant)]
    for line, a, b in zip(family.lines, normalised_signature(ours.amplitudes), normalised_signature(theirs.amplitudes)):
        difference = float(abs(a - b))
        results.append(FamilyMetric(*names, family.label(line), "family_signature_difference", difference, None,
                                    signature_tolerance, difference <= signature_tolerance))
    for line in family.lines:
        if line[1] == 0:
            continue
        factor = ratio_factor(ours.sideband_ratio(line), theirs.sideband_ratio(line))
        results.append(FamilyMetric(*names, family.label(line), "sideband_ratio_factor", factor,
                                    theirs.sideband_ratio(line), SIDEBAND_RATIO_FACTOR, factor <= SIDEBAND_RATIO_FACTOR))
    offset = abs(source.searched_carrier_hz / reference.searched_carrier_hz - 1.0)
    results.append(FamilyMetric(*names, family.label((1, 0)), "carrier_offset", offset, reference.searched_carrier_hz,
                                CARRIER_TOLERANCE, offset <= CARRIER_TOLERANCE))
    return results
