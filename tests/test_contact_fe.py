"""contact.fe_*: the ring's compliance around a through notch by finite elements (issue 20), CI part.

A coarse section (20 um cells, a 1.5 mm block, modes 0..3; 3.5 s of CPU to build) checked against the
closed-form half-space and for the properties the contact solver relies on. The default model's
figures (edge load, load loss, refinement, far field) are in tests/test_contact_fe_slow.py.
"""

from functools import cache

import numpy as np
import pytest
from scipy import integrate, special

from cases import builtin_case
from cases.errors import CaseError
from cases.pit import Pit
from contact import ApproachSolver, edge_positions_m, static_outer_approach_m
from contact.fe_compliance import mode_compliance
from contact.fe_mesh import SectionSettings, graded_steps_m, notch_section
from contact.fe_walls import FeSettings

CASE = builtin_case("single-defect")
NOTCH = CASE.defects[0]
MODULUS, POISSON = CASE.geometry.elastic_modulus_pa, CASE.geometry.poisson_ratio
COARSE = SectionSettings(edge_cell_m=5e-6, cell_m=20e-6, growth=1.5, reach_m=0.25e-3, side_m=1.5e-3, depth_m=1.5e-3)
PERIOD_M = 1.0e-3


@cache
def _coarse():
    entry, exit_ = edge_positions_m(CASE, NOTCH)
    section = notch_section(entry, exit_, NOTCH.depth_m, COARSE)
    return section, mode_compliance(section, MODULUS, POISSON, PERIOD_M, 3)


def half_space_strips_m3_per_pa(low_m: float, high_m: float, other_low_m: float, other_high_m: float,
                                wavenumber: float) -> float:
    """∫_b ∫_a (2 (1 - ν²) / (π E)) K₀(k |x - x'|) dx' dx: the elastic half-space's mode-k surface
    displacement integrated over strip b under unit traction cos(k y) on strip a (the Fourier
    transform along y of Boussinesq's 1/(π r), ∫ cos(k t) / √(d² + t²) dt = 2 K₀(k d))."""
    def overlap(s: float) -> float:  # length of {x' in a: x' + s in b}
        return max(0.0, min(high_m, other_high_m + s) - max(low_m, other_low_m + s))

    lower, upper = low_m - other_high_m, high_m - other_low_m
    points = sorted({lower, upper, low_m - other_low_m, high_m - other_high_m, 0.0} & {lower, upper} | {
        p for p in (low_m - other_low_m, high_m - other_high_m, 0.0) if lower < p < upper})
    total = sum(integrate.quad(lambda s: special.k0(wavenumber * abs(s)) * overlap(s), a, b, limit=200)[0]
                for a, b in zip(points[:-1], points[1:]))
    return 2.0 * (1.0 - POISSON**2) / (np.pi * MODULUS) * total


def test_intact_ring_is_the_half_space_in_every_mode_across_the_groove():
    # The intact block's strip compliance in modes n = 1..3 (k = 6.3-19 /mm) against the closed-form
    # half-space (K₀), self, neighbour and third strip of the 20 um cells 0.15 mm from the notch
    # centre: measured within 1.03 % (self -0.6..-0.9 %, neighbour +0.5..+1.03 %, third 0.05 %; the
    # block is 1.5 mm deep, e^{-k H} <= 8e-5, so its base is not seen). Held at the 2 %
    # (2 x). n = 0 is plane strain, whose half-plane displacement is defined only up to a constant
    # (Flamant): its differences are checked below.
    section, model = _coarse()
    low, high = model.edges_m[:-1][model.surface], model.edges_m[1:][model.surface]
    b = int(np.argmin(np.abs(0.5 * (low + high) - 0.15e-3)))
    worst = 0.0
    for n in (1, 2, 3):
        k = 2.0 * np.pi * n / PERIOD_M
        for a in (b, b + 1, b + 3):
            exact = half_space_strips_m3_per_pa(low[b], high[b], low[a], high[a], k)
            worst = max(worst, abs(model.intact[n, b, a] / exact - 1.0))
    assert worst < 0.02


def test_plane_strain_mode_differences_are_flamants():
    # k = 0 (plane strain): Flamant's half-plane gives u(x₁) - u(x₂) = 2 (1 - ν²) / (π E) ln(x₂ / x₁)
    # per unit line load, defined up to a constant; for strips, the difference of the mean
    # displacement over strip b and over a strip 2 or 5 further of ∫ -ln|x - t| dt over the loaded
    # strip b (means: the constant cancels). Intact block (1.5 mm deep, 3 mm wide), strips 40 and
    # 115 um apart: measured -1.5 % and -1.2 %; held at 3 % (2 x; the finite block bends the log
    # at distances comparable to its depth, 13 x farther).
    _, model = _coarse()
    low, high = model.edges_m[:-1][model.surface], model.edges_m[1:][model.surface]
    lengths = high - low
    b = int(np.argmin(np.abs(0.5 * (low + high) - 0.12e-3)))

    def mean_log(loaded: int, read: int) -> float:
        def inner(x: float) -> float:
            inside = [x] if low[loaded] < x < high[loaded] else None
            return integrate.quad(lambda t: -np.log(abs(x - t)) if x != t else 0.0, low[loaded], high[loaded],
                                  points=inside, limit=200)[0]
        return integrate.quad(inner, low[read], high[read], limit=100)[0] / lengths[read]

    for far in (2, 5):
        exact = 2.0 * (1.0 - POISSON**2) / (np.pi * MODULUS) * (mean_log(b, b) - mean_log(b, b + far))
        fe = model.intact[0, b, b] / lengths[b] - model.intact[0, b + far, b] / lengths[b + far]
        assert fe == pytest.approx(exact, rel=0.03, abs=0.0)


def test_compliance_is_reciprocal_and_the_walls_give_way():
    # Betti's reciprocity: the strips' F_bᵀ K⁻¹ F_a is symmetric (measured 3e-15 relative: round-off),
    # and the mirror image of the notch's left side is its right (the mesh is mirrored; exact). The
    # walls add compliance: the strip beside each wall is 2.0-2.3 x as compliant notched as intact in
    # modes 0..3 (measured; held at > 1.5 x).
    _, model = _coarse()
    for stack in (model.notched, model.intact):
        for matrix in stack:
            assert np.abs(matrix - matrix.T).max() < 1e-10 * np.abs(matrix).max()
            assert np.allclose(matrix, matrix[::-1, ::-1], rtol=1e-10, atol=0.0)
    count = model.surface.sum()
    for edge in (count // 2 - 1, count // 2):  # the strips beside the entry and exit walls
        assert (model.notched[:, edge, edge] > 1.5 * model.intact[:, edge, edge]).all()


def test_section_is_graded_to_the_walls_and_split_into_cells():
    section, _ = _coarse()
    # The progression is stretched evenly to end on the reach: the cells beside the walls measured
    # 6.2 um for 5 um asked and the longest 24.9 um for 20 um (24 % with so few cells): held at 30 %.
    steps = np.diff(section.load_cell_edges_m)[section.cell_is_surface]
    assert steps.min() == pytest.approx(COARSE.edge_cell_m, rel=0.3)
    assert steps.max() <= COARSE.cell_m * 1.3
    assert graded_steps_m(1.0, 4.0, 2.0, 15.0).sum() == pytest.approx(15.0)
    assert section.notch_elements.size > 0 and not section.cell_is_surface.all()


def test_fe_compliance_refuses_what_it_cannot_model():
    approach = static_outer_approach_m(CASE)
    with pytest.raises(CaseError, match=r"contact.compliance: 'plate' is not one of"):
        ApproachSolver(CASE, approach, compliance="plate")
    with pytest.raises(CaseError, match=r"contact.compliance: 'fe' needs a through notch"):
        pit = Pit(NOTCH.angle_rad, 0.1778e-3, 0.2794e-3)
        ApproachSolver(CASE.with_defects((pit,)), approach, compliance="fe", defect=pit)
    with pytest.raises(CaseError, match=r"contact.fe.modes: 0 is outside"):
        FeSettings(modes=0)
    with pytest.raises(CaseError, match=r"contact.fe.growth"):
        SectionSettings(growth=3.0)
