"""The contact laws against the elastic half-space across a notch edge, and ``bearing-xcheck contact`` (issue 12).

(Named without the ``test_contact`` prefix: that prefix is for the contact package's own tests,
which may not import ``comparisons``, tests/test_architecture.py.)
"""

import json
from functools import cache

import numpy as np
import pytest

from cases import builtin_case
from cases.errors import CaseError
from cases.static import static_equilibrium
from comparisons.cli import main
from comparisons.cli.contact_command import load_from_option
from comparisons.studies.contact_laws import (
    HALF_SPACE,
    PIT_GRID,
    REFERENCE_UNCERTAINTY,
    compare_case,
    compare_contact_laws,
    contact_law_rows,
    sweep_defects,
)
from comparisons.studies.contact_report import hertz_checks, write_contact_report
from comparisons.studies.law_probes import LUMPED_LAWS
from contact import GridSettings, hertz_check
from contact.gap import raceway_curvature, rigid_overlap_semi_axes_m

CASE = builtin_case("single-defect")  # one 0.2 mm x 0.1 mm through notch at 0 deg
NOTCH = CASE.defects[0]
COARSE = GridSettings(rolling_cells=128, axial_cells=32, extent=1.05)
STATIC_LOAD_N = static_equilibrium(CASE).max_ball_load_n


@cache
def _coarse():
    return compare_contact_laws(CASE, NOTCH, COARSE)


def _far_from_the_notch(comparison) -> np.ndarray:
    """Positions more than a contact width beyond either edge's neighbourhood: where the ball's
    half-space footprint (half-width b) and every lumped span (the literal law's ΔΦ on R_i, the
    widest, is 0.169 mm at R_o) are clear of the notch."""
    entry, exit_ = comparison.half_space.edges_m
    reach = max(0.5 * comparison.half_space.contact_width_m, 0.17e-3 - exit_) + 1e-6
    return (comparison.positions_m < entry - reach) | (comparison.positions_m > exit_ + reach)


def test_every_law_is_swept_at_the_same_positions():
    comparison = _coarse()
    assert set(comparison.curves) == {*(f"lumped-{law}" for law in LUMPED_LAWS), "multibody-planar",
                                      "multibody-mesh3d-rigid", "multibody-mesh3d-hertz"}
    assert not comparison.left_out
    assert all(curve.shape == comparison.positions_m.shape == (100,) for curve in comparison.curves.values())
    assert comparison.footprints["rigid"] == 1.0


def test_hertz_footprint_ratio_is_the_half_space_contact_half_width_over_the_rigid_overlap():
    # Independent of multibody's formula (Hertz's elliptic integrals, multibody.outer_contact):
    # the half-space solution at the static ball load, its measured half-length along the rolling
    # direction over the rigid-overlap half-width sqrt(2 δ / ρ_x) at its own approach. Measured
    # 0.556083 against mesh3d's 0.556356 (4.9e-4 apart, the half-space's own semi-minor error against
    # Hertz on this grid, 5.0e-4: tests/test_contact_hertz.py); held at 1.5e-3 (3 x).
    check = hertz_check(CASE, "outer", STATIC_LOAD_N)
    rigid_half_width_m, _ = rigid_overlap_semi_axes_m(raceway_curvature(CASE.geometry, "outer"),
                                                       check.approach_m.half_space)
    half_space_ratio = check.semi_minor_m.half_space / rigid_half_width_m
    assert _coarse().footprints["hertz"] == pytest.approx(half_space_ratio, rel=1.5e-3)


def test_each_lumped_law_gives_the_healthy_load_far_from_the_notch():
    # Outside every span λ = 0, so Q = K_o δ_o^1.5 = the static equilibrium's largest ball load
    # (cases.static, independent of the laws) to round-off; the half-space carries it within its 1 % gate.
    comparison = _coarse()
    far = _far_from_the_notch(comparison)
    assert far.sum() >= 6
    for law in LUMPED_LAWS:
        curve = comparison.curves[f"lumped-{law}"]
        assert np.allclose(curve[far], STATIC_LOAD_N, rtol=1e-9), law
        assert comparison.healthy_load_n[f"lumped-{law}"] == pytest.approx(STATIC_LOAD_N, rel=1e-9)
        assert curve.min() < 0.5 * STATIC_LOAD_N  # and each law does see the notch
    assert np.allclose(comparison.half_space.load_n[far], STATIC_LOAD_N, rtol=0.01)


def test_multibody_laws_carry_the_healthy_load_on_the_intact_raceway():
    # The polyline's penalty is fitted to Hertz with K_o within ±0.9 % over its calibration range
    # (README); mesh3d normalises its slices to K_o δ^1.5 exactly on the unnotched torus.
    comparison = _coarse()
    assert comparison.healthy_load_n["multibody-planar"] == pytest.approx(STATIC_LOAD_N, rel=0.009)
    for name in ("rigid", "hertz"):
        assert comparison.healthy_load_n[f"multibody-mesh3d-{name}"] == pytest.approx(STATIC_LOAD_N, rel=1e-9)


def test_half_space_curve_is_smooth_and_below_the_rectangular_law_before_the_edge():
    # Smooth: the elastic contact feels the edge gradually, no neighbouring positions differ by more
    # than 10 % of the healthy load (the rectangular law steps by 79 % at each edge). Just before
    # the entry edge (its centre within b/2 of it, the footprint's half-width b already over it)
    # the rectangular law still gives the healthy load and the half-space less.
    comparison = _coarse()
    reference = comparison.half_space
    rectangular = comparison.curves["lumped-rectangular"]
    assert np.abs(np.diff(reference.load_n)).max() < 0.10 * reference.healthy_load_n
    assert np.abs(np.diff(rectangular)).max() > 0.5 * reference.healthy_load_n
    entry, _ = reference.edges_m
    before = (comparison.positions_m > entry - 0.25 * reference.contact_width_m) & (comparison.positions_m < entry)
    assert before.sum() >= 4
    assert (reference.load_n[before] < rectangular[before]).all()


def test_differences_are_measured_against_the_half_space_curve():
    comparison = _coarse()
    reference = comparison.half_space
    for difference in comparison.differences:
        curve = comparison.curves[difference.law]
        gap = np.abs(curve - reference.load_n)
        assert difference.peak_abs_difference_n == pytest.approx(gap.max())
        # the integral lies between the trapezoid's bounds: 0 and peak x swept length
        assert 0.0 < difference.integral_abs_difference_n_m <= gap.max() * np.ptp(comparison.positions_m)
        assert difference.law in difference.verdict() and difference.grade in difference.verdict()
    rows = contact_law_rows([comparison])
    assert rows[0].law == HALF_SPACE and rows[0].integral_abs_difference_n_m == 0.0
    assert [row.law for row in rows[1:]] == [d.law for d in comparison.differences]


def test_the_half_space_supports_the_rigid_footprint_by_its_smaller_peak_error():
    # The two footprints lose the same load (∫|ΔQ| ds 4.745 and 4.747 N mm on this grid, 0.0019 N mm
    # apart, far inside the tie band REFERENCE_UNCERTAINTY x the half-space's 5.00 N mm loss = 0.25
    # N mm), so the peak decides: rigid 17.69 N against hertz 23.80 N (full grid 17.77 / 23.89 N).
    # Either footprint could win, and the integrals could stop being tied: this fails if either changes.
    decision = _coarse().footprint_decision()
    integrals, peaks = decision["integral_abs_difference_n_m"], decision["peak_abs_difference_n"]
    assert abs(integrals["rigid"] - integrals["hertz"]) < REFERENCE_UNCERTAINTY * _coarse().half_space.load_loss_integral_n_m
    assert decision["decided_by"] == "peak_abs_difference_n"
    assert decision["supported"] == "rigid" and decision["footprint_ratio"] == 1.0
    assert peaks["hertz"] - peaks["rigid"] > 0.2 * peaks["rigid"]  # measured 6.11 N, 35 % of the rigid peak


# The README's figures for `bearing-xcheck contact single-defect` (Contact-mechanics reference), as
# measured 2026-12-18 on the default 512 x 32 sweep grid. Each law's own load loss ∫(Q_h - Q) ds does
# not depend on the half-space grid (the laws are evaluated at the same 100 positions whatever the
# grid), so CI checks it on the coarse comparison; the ∫|ΔQ| fractions and peaks do (the reference
# curve moves with the grid) and are checked fully under slow in tests/test_study_contact_laws.py.
README_LAW_LOSS_N_MM = {  # README figure: measured
    "lumped-geometric": 2.80,  # 2.798955
    "lumped-asymptotic": 7.35,  # 7.346259
    "lumped-rectangular": 7.76,  # 7.763061
    "lumped-literal": 10.55,  # 10.552809
    "multibody-planar": 9.43,  # 9.425450
    "multibody-mesh3d-rigid": 9.74,  # 9.742196
    "multibody-mesh3d-hertz": 9.74,  # 9.744098
}
README_ROUNDING_N_MM = 0.005
"""Half a unit of the README's last printed digit: the law's loss must round to the printed figure
(measured distances 0.0010-0.0046 N mm; a 0.05-0.2 % band, far inside the 10 x regressions issue 16
asks to catch). These are the code's own outputs, recorded in the README, not independent references:
the independent check is the half-space's (tests/test_contact_sweep.py, OUTSIDE_CHECK)."""
README_FRACTION_PERCENT = {"lumped-geometric": 44, "lumped-asymptotic": 59, "lumped-rectangular": 67,
                           "lumped-literal": 112, "multibody-planar": 93, "multibody-mesh3d-rigid": 96,
                           "multibody-mesh3d-hertz": 96}
"""∫|ΔQ| ds as a percentage of the half-space's load loss (README; measured 43.73, 58.79, 67.16, 112.39,
93.28, 95.82, 95.86 % on the 512-cell grid)."""
README_PEAK_N = {"multibody-mesh3d-rigid": 17.8, "multibody-mesh3d-hertz": 23.9}
"""Peak |ΔQ| of the mesh3d footprints (README; measured 17.768 and 23.895 N on the 512-cell grid)."""


def test_each_law_loses_the_readme_load():
    differences = {d.law: d for d in _coarse().differences}
    for law, figure in README_LAW_LOSS_N_MM.items():
        assert differences[law].load_loss_integral_n_m * 1e3 == pytest.approx(figure, abs=README_ROUNDING_N_MM), law


def test_coarse_grid_fractions_and_peaks_are_near_the_readme_figures():
    # The 128-cell reference (this module's coarse grid) against the README's 512-cell figures: the
    # fractions within 2 percentage points (measured at most 1.14: 94.86 % against the README's 96 %;
    # the reference's load loss is 5.00 against 4.98 N mm at first order in the cell), the mesh3d
    # peaks within 1 % (measured -0.44 % and -0.40 %). The exact figures: slow, full grid.
    differences = {d.law: d for d in _coarse().differences}
    for law, percent in README_FRACTION_PERCENT.items():
        assert 100 * differences[law].integral_fraction == pytest.approx(percent, abs=2.0), law
    for law, peak in README_PEAK_N.items():
        assert differences[law].peak_abs_difference_n == pytest.approx(peak, rel=0.01), law


def test_contact_json_has_the_issues_layout(tmp_path):
    comparison = _coarse()
    written = write_contact_report(CASE, hertz_checks(CASE, 30.0), [comparison], tmp_path / "out")
    names = {path.name for path in written}
    assert {"contact.json", "contact.md", "contact.html", "pressure-healthy.png", "pressure-notch-edge.png",
            "load-vs-position-notch.png"} <= names
    summary = json.loads((tmp_path / "out" / "contact.json").read_text())
    assert summary["case"] == CASE.name
    assert {(entry["contact"], entry["load_n"]) for entry in summary["hertz"]} == {
        (contact, load) for contact in ("outer", "inner") for load in (5.0, 20.0, 30.0, 49.0, 60.0)}
    for entry in summary["hertz"]:
        for key in ("approach_m", "semi_major_m", "semi_minor_m", "peak_pressure_pa"):
            assert set(entry[key]) == {"half_space", "hertz"}
            assert entry[key]["half_space"] == pytest.approx(entry[key]["hertz"], rel=0.01)  # the Hertz gate
    edge = summary["edge"]
    assert len(edge["position_m"]) == 100
    assert set(edge["load_n"]) == {HALF_SPACE, *comparison.curves}
    assert all(len(curve) == 100 for curve in edge["load_n"].values())
    assert {d["law"] for d in edge["differences"]} == set(comparison.curves)
    assert "pit_edge" not in summary


@pytest.mark.parametrize(("value", "shown"), [("-5", "-5"), ("0", "0"), ("abc", "'abc'"), ("nan", "nan"), ("2e4", "20000")])
def test_cli_refuses_a_bad_load_with_exit_2_naming_the_option(tmp_path, capsys, value, shown):
    out = tmp_path / "out"
    assert main(["contact", "single-defect", "--out", str(out), f"--load-n={value}"]) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and f"--load-n: {shown}" in error[0]
    assert not out.exists()
    with pytest.raises(CaseError, match=r"^--load-n: "):
        load_from_option(value)


def test_a_case_with_a_pit_sweeps_a_notch_and_the_pit():
    case = builtin_case("cwru-or007-6")
    notch, pit = sweep_defects(case)
    assert notch.is_through and notch.width_m == pytest.approx(0.2e-3) and notch.depth_m == pytest.approx(0.1e-3)
    assert pit.shape_name == "pit"
    assert sweep_defects(CASE) == [NOTCH]


def test_a_pit_is_swept_by_the_laws_that_can_hold_it():
    # CWRU's 0.1778 mm pit (coarse 64 x 32 grid): the polyline refuses it naming the defect's key, mesh3d
    # reads it from the ring's height field like the half-space does, the
    # lumped laws see it as a notch of its width on the ball path and lose several times what the
    # bridging half-space loses (256 x 64, on the height field: 3.77 against 0.449 N mm for the asymptotic law).
    case = builtin_case("cwru-or007-6")
    pit = sweep_defects(case)[1]
    comparison = compare_contact_laws(case, pit, GridSettings(rolling_cells=64, axial_cells=32, extent=1.05))
    assert "defects[0].shape: 'pit'" in comparison.left_out["multibody-planar"]
    assert set(comparison.curves) >= {*(f"lumped-{law}" for law in LUMPED_LAWS), "multibody-mesh3d-rigid"}
    assert comparison.raceway_source.startswith("the ring's height field")
    loss = {d.law: d.load_loss_integral_n_m for d in comparison.differences}
    assert 0.0 < comparison.half_space.load_loss_integral_n_m < 0.5 * loss["lumped-asymptotic"]


@pytest.mark.slow
def test_full_sweeps_of_a_notch_and_a_pit():
    # The default grids (512 x 32 for the notch, 256 x 64 for the pit): every law present except the
    # polyline on the pit (it holds through notches only, named in left_out); the half-space curve
    # symmetric about the defect centre; the pit loses far less than the notch (the ball bridges it).
    notch, pit = compare_case(builtin_case("cwru-or007-6"))
    assert pit.grid == PIT_GRID
    assert set(notch.curves) >= {"lumped-asymptotic", "multibody-planar", "multibody-mesh3d-hertz"}
    assert "defects[0].shape" in pit.left_out["multibody-planar"]
    for comparison in (notch, pit):
        reference = comparison.half_space
        assert np.allclose(reference.load_n, reference.load_n[::-1], rtol=5e-3)
        assert reference.gap_residual < 1e-6
        assert all(np.isfinite(d.integral_abs_difference_n_m) for d in comparison.differences)
    assert pit.half_space.load_loss_integral_n_m < 0.2 * notch.half_space.load_loss_integral_n_m
    decision = notch.footprint_decision()
    assert decision["supported"] == "rigid" and decision["decided_by"] == "peak_abs_difference_n"
