"""The half-space edge sweep beside every other contact law, and how far each law is from it (issue 12).

One ball, the case's most loaded one at rest, held at its static outer approach δ_o
(``contact.static_outer_approach_m``) while its centre moves across one defect, 100 positions from
one contact width before the entry edge to one after the exit edge (``contact.sweep_positions_m``;
s, arc length at R_o from the defect's centre, positive with the cage). At the same positions and
the same δ_o: the elastic half-space (``contact``, on the ring's height field, the geometry the
multibody model reads), with ``fe`` for a through notch the FE walls' reference too (the same solver
with the walls' compliance, ``contact`` ``compliance="fe"``), and each other law by its model's own
code (``law_probes``). Each sweep is run on the case with that one defect only.

For each law, with Q_hs the half-space curve: ∫|Q - Q_hs| ds and max |Q - Q_hs|, and the law's own
load loss ∫(Q_healthy - Q) ds (Q_healthy: the law's load at δ_o on the intact raceway, at θ_s + π).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from cases.case import Case
from cases.defects import DefectShape, Notch, Pit
from cases.errors import CaseError
from comparisons.studies.law_probes import LUMPED_LAWS, lumped_loads_n, mesh3d_laws, mesh3d_loads_n, polyline_loads_n
from contact import (
    SWEEP_GRID,
    EdgeSweep,
    GridSettings,
    RacewayDeviation,
    edge_sweep,
    height_field_deviation,
    shape_deviation,
    static_outer_approach_m,
    sweep_positions_m,
)
from contact.fe_walls import FeSettings
from meshes.heightfield import HeightFieldSettings, ring_height_field
from multibody.settings import MultibodySettings

HALF_SPACE = "half_space"
FE_WALLS = "fe_walls"
"""The second reference (issue 20): the same solver with the notch's walls' compliance by finite
elements (``contact`` ``compliance="fe"``), swept for a through notch when asked (``fe``)."""
REFERENCE_NAMES = {HALF_SPACE: "half-space", FE_WALLS: "FE walls"}
_POSSESSIVE = {HALF_SPACE: "half-space's", FE_WALLS: "FE walls'"}
MESH3D_PREFIX = "multibody-mesh3d-"
ISSUE_NOTCH = Notch(0.0, 0.2e-3, 0.1e-3)
"""The issue's through notch (0.2 mm wide, 0.1 mm deep), swept at 0 deg when the case has no notch."""
PIT_GRID = GridSettings(rolling_cells=256, axial_cells=64, extent=1.05)
"""A pit needs cells across the groove (``contact.SWEEP_GRID``'s note): 256 x 64 (128 x 64 against
256 x 128 moves a pit's loss integral by 2.3 %, tests/test_contact_sweep.py)."""
REFERENCE_UNCERTAINTY = 0.05
"""The half-space curve's own uncertainty as a fraction of its load loss: the mesh's height field
against the exact notch shape (5 %, tests/test_contact_sweep.py); grid convergence adds < 1 %."""
AGREES_FRACTION = 2 * REFERENCE_UNCERTAINTY
"""A law agrees with the half-space when ∫|ΔQ| ds is at most this fraction of the half-space's load
loss and max |ΔQ| at most this fraction of its healthy load: twice the reference's own uncertainty."""
FAR_OFF_FRACTION = 0.5
"""A law is far off when either measure exceeds half the reference's (its error is half the effect)."""


def sweep_defects(case: Case) -> list[DefectShape]:
    """The defects swept: the case's first through notch (else the issue's 0.2 x 0.1 mm notch at
    0 deg) and its first round pit, if it has one."""
    notch = next((d for d in case.defects if isinstance(d, Notch) and d.is_through), ISSUE_NOTCH)
    pit = next((d for d in case.defects if isinstance(d, Pit)), None)
    return [notch] if pit is None else [notch, pit]


def _integral_n_m(values_n: np.ndarray, positions_m: np.ndarray) -> float:
    """Trapezoidal ∫ values ds (N m)."""
    return float(np.sum(0.5 * (values_n[1:] + values_n[:-1]) * np.diff(positions_m)))


@dataclass(frozen=True)
class CurveDifference:
    """One law's curve against the half-space curve (N, N m, m)."""

    law: str
    healthy_load_n: float
    load_loss_integral_n_m: float
    integral_abs_difference_n_m: float
    peak_abs_difference_n: float
    peak_position_m: float
    reference_loss_integral_n_m: float
    reference_healthy_load_n: float
    reference: str = HALF_SPACE

    @property
    def integral_fraction(self) -> float:
        """∫|ΔQ| ds over the half-space's load-loss integral."""
        return self.integral_abs_difference_n_m / self.reference_loss_integral_n_m

    @property
    def peak_fraction(self) -> float:
        """max |ΔQ| over the half-space's healthy load."""
        return self.peak_abs_difference_n / self.reference_healthy_load_n

    @property
    def grade(self) -> str:
        worst = max(self.integral_fraction, self.peak_fraction)
        return "agrees" if worst <= AGREES_FRACTION else "far off" if worst > FAR_OFF_FRACTION else "differs"

    def verdict(self) -> str:
        """One sentence: the grade and the numbers behind it (report units: N, mm)."""
        return (
            f"{self.law} {self.grade}: ∫|ΔQ| ds = {self.integral_abs_difference_n_m * 1e3:.3g} N mm "
            f"({self.integral_fraction:.0%} of the {_POSSESSIVE[self.reference]} load loss, "
            f"{self.reference_loss_integral_n_m * 1e3:.3g} N mm), peak |ΔQ| = {self.peak_abs_difference_n:.3g} N "
            f"({self.peak_fraction:.0%} of its {self.reference_healthy_load_n:.3g} N) at s = "
            f"{self.peak_position_m * 1e3:+.3f} mm; it loses {self.load_loss_integral_n_m * 1e3:.3g} N mm."
        )

    def as_record(self) -> dict[str, object]:
        return {
            "law": self.law,
            "reference": self.reference,
            "healthy_load_n": self.healthy_load_n,
            "load_loss_integral_n_m": self.load_loss_integral_n_m,
            "integral_abs_difference_n_m": self.integral_abs_difference_n_m,
            "peak_abs_difference_n": self.peak_abs_difference_n,
            "peak_position_m": self.peak_position_m,
            "integral_fraction_of_reference_loss": self.integral_fraction,
            "peak_fraction_of_reference_healthy": self.peak_fraction,
            "grade": self.grade,
            "verdict": self.verdict(),
        }


@dataclass(frozen=True)
class LawComparison:
    """The sweep of one defect: the half-space curve (on ``grid``, over ``raceway``, described by
    ``raceway_source``), every other law's curve (N) at its positions, each law's healthy load (N),
    the laws left out and why, the mesh3d footprint ratios compared."""

    case: Case
    defect: DefectShape
    half_space: EdgeSweep
    curves: dict[str, np.ndarray]
    healthy_load_n: dict[str, float]
    grid: GridSettings
    raceway: RacewayDeviation
    raceway_source: str
    left_out: dict[str, str] = field(default_factory=dict)
    footprints: dict[str, float] = field(default_factory=dict)
    fe_walls: EdgeSweep | None = None

    @property
    def positions_m(self) -> np.ndarray:
        return self.half_space.positions_m

    def _against(self, reference: EdgeSweep, name: str) -> list[CurveDifference]:
        found = []
        for law, load in self.curves.items():
            gap = np.abs(load - reference.load_n)
            found.append(CurveDifference(
                law=law,
                healthy_load_n=self.healthy_load_n[law],
                load_loss_integral_n_m=_integral_n_m(self.healthy_load_n[law] - load, self.positions_m),
                integral_abs_difference_n_m=_integral_n_m(gap, self.positions_m),
                peak_abs_difference_n=float(gap.max()),
                peak_position_m=float(self.positions_m[int(np.argmax(gap))]),
                reference_loss_integral_n_m=reference.load_loss_integral_n_m,
                reference_healthy_load_n=reference.healthy_load_n,
                reference=name,
            ))
        return found

    @cached_property
    def differences(self) -> list[CurveDifference]:
        """Every law against the half-space curve."""
        return self._against(self.half_space, HALF_SPACE)

    @cached_property
    def fe_differences(self) -> list[CurveDifference]:
        """Every law against the FE walls' curve (none without it)."""
        return [] if self.fe_walls is None else self._against(self.fe_walls, FE_WALLS)

    def footprint_decision(self) -> dict[str, object] | None:
        """The mesh3d footprint whose curve is closest to the half-space: the smaller ∫|ΔQ| ds, or,
        when the footprints' integrals differ by less than the reference's own uncertainty
        (``REFERENCE_UNCERTAINTY`` of its load loss), the smaller peak |ΔQ|."""
        mesh = {d.law.removeprefix(MESH3D_PREFIX): d for d in self.differences if d.law.startswith(MESH3D_PREFIX)}
        if not mesh:
            return None
        integrals = {name: d.integral_abs_difference_n_m for name, d in mesh.items()}
        peaks = {name: d.peak_abs_difference_n for name, d in mesh.items()}
        tied = max(integrals.values()) - min(integrals.values()) < REFERENCE_UNCERTAINTY * self.half_space.load_loss_integral_n_m
        measure, values, unit = ("peak |ΔQ|", peaks, "N") if tied else ("∫|ΔQ| ds", integrals, "N mm")
        best = min(values, key=values.get)
        scale = 1.0 if tied else 1e3
        listed = ", ".join(f"{name} (λ = {self.footprints[name]:.3f}) {integrals[name] * 1e3:.3g} N mm, peak {peaks[name]:.3g} N"
                           for name in mesh)
        why = ("the integrals differ by less than the reference's uncertainty, so the peak decides" if tied
               else "the integral decides")
        return {
            "supported": best,
            "footprint_ratio": self.footprints[best],
            "decided_by": "peak_abs_difference_n" if tied else "integral_abs_difference_n_m",
            "integral_abs_difference_n_m": integrals,
            "peak_abs_difference_n": peaks,
            "sentence": (f"{self.defect.label()}: the half-space supports the {best} footprint "
                         f"({measure} {values[best] * scale:.3g} {unit}; {why}): {listed}."),
        }

    def as_record(self) -> dict[str, object]:
        """``contact.json``'s ``edge`` entry: positions, one load curve per law, the differences; with
        the FE walls' reference also its curve (``load_n["fe_walls"]``), ``fe_differences`` and
        ``fe_walls`` (its sweep's own figures)."""
        record = {
            "defect": self.defect.describe(),
            "half_space_raceway": self.raceway_source,
            "position_m": self.positions_m.tolist(),
            "load_n": {HALF_SPACE: self.half_space.load_n.tolist(), **{k: v.tolist() for k, v in self.curves.items()}},
            "healthy_load_n": {HALF_SPACE: self.half_space.healthy_load_n, **self.healthy_load_n},
            "differences": [d.as_record() for d in self.differences],
            "left_out": dict(self.left_out),
            "mesh3d_footprint_ratio": dict(self.footprints),
            "footprint_decision": self.footprint_decision(),
            HALF_SPACE: _sweep_figures(self.half_space),
        }
        if self.fe_walls is not None:
            record["load_n"][FE_WALLS] = self.fe_walls.load_n.tolist()
            record["healthy_load_n"][FE_WALLS] = self.fe_walls.healthy_load_n
            record["fe_differences"] = [d.as_record() for d in self.fe_differences]
            record[FE_WALLS] = _sweep_figures(self.fe_walls)
        return record


def _sweep_figures(sweep: EdgeSweep) -> dict[str, object]:
    return {k: v for k, v in sweep.as_record().items() if k not in ("position_m", "load_n")}


def sweep_raceway(case: Case) -> tuple[RacewayDeviation, str]:
    """The half-space's raceway and its source: the height field of ``case``'s ring on the grid the
    multibody model's ``mesh3d`` contact reads (its default height-field settings), or, where
    ``meshes`` cannot build one (its band holds through-width notches only), the defects' exact shape."""
    defaults = MultibodySettings()
    settings = HeightFieldSettings(around_step_m=defaults.height_field_step_m,
                                   across_points=defaults.height_field_across_points)
    try:
        return height_field_deviation(ring_height_field(case, settings)), "the ring's height field (meshes)"
    except CaseError as error:
        return shape_deviation(case.geometry, case.defects), f"the defect's exact shape (no height field: {error})"


def probe_curves(
    case: Case, angles_rad: np.ndarray, far_rad: np.ndarray, approach_m: float
) -> tuple[dict[str, np.ndarray], dict[str, float], dict[str, str], dict[str, float]]:
    """Every other law's loads at ``angles_rad`` and at the intact angle ``far_rad`` (healthy)."""
    probes: dict[str, Callable[[np.ndarray], np.ndarray]] = {
        f"lumped-{law}": (lambda angles, law=law: lumped_loads_n(case, law, angles, approach_m)) for law in LUMPED_LAWS
    }
    probes["multibody-planar"] = lambda angles: polyline_loads_n(case, angles, approach_m)
    left_out: dict[str, str] = {}
    try:
        laws = mesh3d_laws(case)
    except ImportError as error:  # the mesh3d contact is not in this checkout
        laws = {}
        left_out["multibody-mesh3d"] = f"not available ({error})"
    except CaseError as error:  # no height field of this ring (meshes: through-width notches only)
        laws = {}
        left_out["multibody-mesh3d"] = str(error)
    for name, law in laws.items():
        probes[MESH3D_PREFIX + name] = lambda angles, law=law: mesh3d_loads_n(law, case, angles, approach_m)
    curves, healthy = {}, {}
    for name, probe in probes.items():
        try:
            curves[name], healthy[name] = probe(angles_rad), float(probe(far_rad)[0])
        except CaseError as error:  # a representation that cannot hold this defect (the polyline and a pit)
            left_out[name] = str(error)
    return curves, healthy, left_out, {name: law.footprint_ratio for name, law in laws.items()}


def fe_swept(defect: DefectShape) -> bool:
    """Whether the FE walls' reference can sweep ``defect``: a through notch (its section is the same
    across the groove, ``contact.fe_mesh``)."""
    return isinstance(defect, Notch) and defect.is_through


def compare_contact_laws(
    case: Case,
    defect: DefectShape,
    grid: GridSettings | None = None,
    count: int = 100,
    progress: Callable[[int], None] | None = None,
    fe: FeSettings | None = None,
) -> LawComparison:
    """The sweep of ``defect`` (alone on ``case``'s ring) by the half-space and every other law, and
    with ``fe`` by the FE walls' reference too (a through notch; another defect names why not).

    ``grid``: the reference grid (default ``SWEEP_GRID`` for a notch, ``PIT_GRID`` for a pit);
    ``progress(done)`` after each reference position (the half-space's, then the FE walls').
    """
    single = case.with_defects((defect,))
    approach = static_outer_approach_m(case)
    positions = sweep_positions_m(single, defect, approach, count)
    deviation, source = sweep_raceway(single)
    chosen = grid or (PIT_GRID if isinstance(defect, Pit) else SWEEP_GRID)
    reference = edge_sweep(single, defect, deviation, positions, approach, chosen, progress=progress)
    walls = None
    if fe is not None and fe_swept(defect):
        walls = edge_sweep(single, defect, deviation, positions, approach, chosen, compliance="fe", fe=fe,
                           progress=None if progress is None else (lambda k: progress(count + k)))
    radius = case.geometry.outer_raceway_radius_m
    angles = defect.angle_rad + positions / radius
    far = np.array([defect.angle_rad + math.pi])
    curves, healthy, left_out, footprints = probe_curves(single, angles, far, approach)
    if fe is not None and walls is None:
        left_out[FE_WALLS] = (f"{defect.label()} is not a through notch: the FE walls' section holds one that is the "
                              "same across the groove")
    return LawComparison(single, defect, reference, curves, healthy, chosen, deviation, source, left_out, footprints,
                         walls)


def reference_positions(case: Case, count: int, fe: FeSettings | None) -> int:
    """How many reference positions ``compare_case`` solves (for a progress bar)."""
    return sum(count * (2 if fe is not None and fe_swept(d) else 1) for d in sweep_defects(case))


def compare_case(
    case: Case, grid: GridSettings | None = None, count: int = 100, progress: Callable[[int], None] | None = None,
    fe: FeSettings | None = None,
) -> list[LawComparison]:
    """``compare_contact_laws`` for each of ``sweep_defects(case)``; ``progress(done)`` counts the
    reference positions over all sweeps."""
    found: list[LawComparison] = []
    done = 0
    for defect in sweep_defects(case):
        found.append(compare_contact_laws(case, defect, grid, count,
                                          None if progress is None else (lambda k, done=done: progress(done + k)), fe))
        done += count * (2 if found[-1].fe_walls is not None else 1)
    return found


@dataclass(frozen=True)
class ContactLawRow:
    """One row of the ``assumptions`` report's contact-law table (N m, N), against ``reference``."""

    defect: str
    law: str
    load_loss_integral_n_m: float
    integral_abs_difference_n_m: float
    peak_abs_difference_n: float
    grade: str
    reference: str = HALF_SPACE

    def as_record(self) -> dict[str, object]:
        return {"defect": self.defect, "reference": self.reference, "law": self.law,
                "load_loss_integral_n_m": self.load_loss_integral_n_m,
                "integral_abs_difference_n_m": self.integral_abs_difference_n_m,
                "peak_abs_difference_n": self.peak_abs_difference_n, "grade": self.grade}


def contact_law_reference(case: Case, grid: GridSettings | None = None, fe: FeSettings | None = FeSettings()
                          ) -> list[ContactLawRow]:
    """The ``assumptions`` report's contact-law rows of ``case``: every swept defect's comparison
    (``compare_case``, 100 positions on the default grids, both references) as ``contact_law_rows``."""
    return contact_law_rows(compare_case(case, grid, fe=fe))


def contact_law_rows(comparisons: list[LawComparison]) -> list[ContactLawRow]:
    """(law, ∫|ΔQ| ds, peak |ΔQ|) of every law against the half-space reference, per swept defect,
    the half-space itself first (its own load loss, zero difference); then, where swept, the same
    against the FE walls' reference, itself first."""
    rows = []
    for comparison in comparisons:
        label = comparison.defect.label()
        for name, sweep, differences in ((HALF_SPACE, comparison.half_space, comparison.differences),
                                         (FE_WALLS, comparison.fe_walls, comparison.fe_differences)):
            if sweep is None:
                continue
            rows.append(ContactLawRow(label, name, sweep.load_loss_integral_n_m, 0.0, 0.0, "reference", name))
            rows += [ContactLawRow(label, d.law, d.load_loss_integral_n_m, d.integral_abs_difference_n_m,
                                   d.peak_abs_difference_n, d.grade, name) for d in differences]
    return rows


CONTACT_LAW_HEADER = ["defect", "reference", "contact law", "load loss ∫(Q_h - Q) ds (N mm)",
                      "∫ abs(Q - Q_ref) ds (N mm)", "peak abs(Q - Q_ref) (N)", "verdict"]
"""(no pipes in a header: they would split a Markdown cell)"""


def contact_law_table(rows: list[ContactLawRow]) -> list[list[str]]:
    """The rows as report cells (N mm, N), under ``CONTACT_LAW_HEADER``."""
    return [[r.defect, REFERENCE_NAMES[r.reference], r.law, f"{r.load_loss_integral_n_m * 1e3:.4g}",
             f"{r.integral_abs_difference_n_m * 1e3:.4g}", f"{r.peak_abs_difference_n:.4g}", r.grade] for r in rows]
