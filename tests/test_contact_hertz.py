"""contact: influence coefficients, FFT convolution and the healthy contact against Hertz (issue 12)."""

import math
from functools import cache

import numpy as np
import pytest
from scipy.integrate import dblquad

from cases import paper_6205
from cases.case import Case
from cases.errors import SolverError
from cases.hertz import ContactCurvature, inner_constant_n_m15, outer_constant_n_m15, outer_contact_curvature
from cases.hertz_contact import hertz_contact
from contact import HERTZ_GRID, SolverSettings, healthy_hertz, healthy_solution, hertz_check
from contact.gap import paraboloid_gap_m, rigid_overlap_semi_axes_m
from contact.grid import ContactGrid, GridSettings, grid_around
from contact.influence import Convolver, compliance_per_pa, rectangle_influence_m_per_pa
from contact.measure import contact_semi_axes_m
from contact.solver import solve_for_approach

PARAMETERS = paper_6205()
GEOMETRY = PARAMETERS.geometry
CASE = Case("healthy-6205", GEOMETRY, PARAMETERS.operating)
ETA = compliance_per_pa(GEOMETRY)
LOADS_N = (5.0, 20.0, 49.0, 60.0)
QUANTITIES = ("approach_m", "semi_major_m", "semi_minor_m", "peak_pressure_pa")


@pytest.mark.parametrize("x, y", [(0.0, 0.0), (0.3e-6, -0.2e-6), (1e-6, 0.5e-6), (-3e-6, 2.5e-6), (0.0, 7e-6)])
def test_love_rectangle_formula_matches_quadrature_of_boussinesq(x, y):
    # Direct numerical integral of (η/π) ∬ 1/r over the cell; 1e-7 relative is the quadrature's accuracy
    # (the point may lie inside the cell, where 1/r is singular but integrable).
    c, d = 1e-6, 0.4e-6

    def integrand(zeta, xi):
        return 1.0 / math.hypot(x - xi, y - zeta)
    points = dict(epsabs=0.0, epsrel=1e-10)
    if abs(x) < c and abs(y) < d:  # split at the singular point
        total = sum(
            dblquad(integrand, xa, xb, ya, yb, **points)[0]
            for xa, xb in ((-c, x), (x, c))
            for ya, yb in ((-d, y), (y, d))
        )
    else:
        total = dblquad(integrand, -c, c, -d, d, **points)[0]
    expected = ETA / math.pi * total
    assert rectangle_influence_m_per_pa(np.array(x), np.array(y), c, d, ETA) == pytest.approx(expected, rel=1e-7)


def test_influence_far_away_is_a_point_load():
    # Boussinesq point load η F / (π r): at 200 cell sizes the finite cell differs by < 1e-5.
    c, d, r = 1e-6, 0.5e-6, 200e-6
    far = rectangle_influence_m_per_pa(np.array(r), np.array(0.0), c, d, ETA)
    assert far == pytest.approx(ETA * 4 * c * d / (math.pi * r), rel=1e-5)


def test_fft_convolution_equals_direct_sum_without_wrap_around():
    grid = ContactGrid(11, 7, 5e-6, 9e-6)
    rng = np.random.default_rng(12)
    pressure = rng.random(grid.shape)
    x, y = np.meshgrid(grid.rolling_m, grid.axial_m, indexing="ij")
    direct = np.empty(grid.shape)
    for i in range(grid.shape[0]):
        for j in range(grid.shape[1]):
            kernel = rectangle_influence_m_per_pa(x[i, j] - x, y[i, j] - y, 0.5 * grid.cell_rolling_m,
                                                  0.5 * grid.cell_axial_m, ETA)
            direct[i, j] = (kernel * pressure).sum()
    assert np.allclose(Convolver(grid, ETA)(pressure), direct, rtol=1e-12, atol=0.0)


def test_hertz_contact_reduces_to_the_sphere_on_a_flat():
    # F(ρ) -> 0: ball of radius R on a flat, a = (3 Q R η / 4)^{1/3}, δ = a² / R, p0 = 3 Q / (2 π a²)
    # (Johnson, Contact Mechanics, ch. 4); 1e-5 covers κ = 1 + O(F).
    radius, load = 4e-3, 30.0
    contact = hertz_contact(ContactCurvature(2.0 / radius, 1e-7), GEOMETRY.elastic_modulus_pa, GEOMETRY.poisson_ratio, load)
    a = (3.0 * load * radius * ETA / 4.0) ** (1.0 / 3.0)
    assert contact.semi_major_m == pytest.approx(a, rel=1e-5)
    assert contact.semi_minor_m == pytest.approx(a, rel=1e-5)
    assert contact.approach_m == pytest.approx(a**2 / radius, rel=1e-5)
    assert contact.peak_pressure_pa == pytest.approx(3.0 * load / (2.0 * math.pi * a**2), rel=1e-5)


@pytest.mark.parametrize("raceway, constant", [("outer", outer_constant_n_m15), ("inner", inner_constant_n_m15)])
def test_hertz_contact_approach_is_the_load_deflection_law_of_cases_hertz(raceway, constant):
    for load in LOADS_N:
        assert healthy_hertz(CASE, raceway, load).approach_m == pytest.approx((load / constant(GEOMETRY)) ** (2 / 3), rel=1e-12)


def test_semi_axes_measured_from_an_exact_hertz_pressure_field():
    # The measure extrapolates p² at the run ends; on the exact field it is exact to O(h²/b) (< 0.05 %).
    contact = hertz_contact(outer_contact_curvature(GEOMETRY), GEOMETRY.elastic_modulus_pa, GEOMETRY.poisson_ratio, 49.0)
    grid = grid_around(GridSettings(128, 128, 1.1), contact.semi_minor_m, contact.semi_major_m)
    x, y = np.meshgrid(grid.rolling_m, grid.axial_m, indexing="ij")
    inside = 1 - (x / contact.semi_minor_m) ** 2 - (y / contact.semi_major_m) ** 2
    pressure = contact.peak_pressure_pa * np.sqrt(np.clip(inside, 0, None))
    rolling, axial = contact_semi_axes_m(grid, pressure)
    assert rolling == pytest.approx(contact.semi_minor_m, rel=5e-4)
    assert axial == pytest.approx(contact.semi_major_m, rel=5e-4)


def test_paraboloid_differs_from_the_exact_groove_gap_as_the_gap_docstring_states():
    # contact.gap: the quartic terms of ball and groove add about 0.7 % at the 49 N semi-major axis.
    a = hertz_contact(outer_contact_curvature(GEOMETRY), GEOMETRY.elastic_modulus_pa, GEOMETRY.poisson_ratio, 49.0).semi_major_m
    ball, groove = GEOMETRY.ball_radius_m, GEOMETRY.outer_groove_radius_m
    exact = (ball - math.sqrt(ball**2 - a**2)) - (groove - math.sqrt(groove**2 - a**2))
    paraboloid = 0.5 * a**2 * (1 / ball - 1 / groove)
    assert 0.006 < exact / paraboloid - 1 < 0.008


@cache
def _check(raceway, load_n, cells):
    return hertz_check(CASE, raceway, load_n, GridSettings(cells, cells, HERTZ_GRID.extent))


HERTZ_TOLERANCE = {
    # Relative difference half-space / Hertz - 1 on the default 128² grid, worst over outer and
    # inner at 5-60 N (the grid scales with the Hertz ellipse, so the figures hardly depend on the
    # load), measured 2026-12-18 (issue 16), and the tolerance held, about 2-3 x that:
    "approach_m": 5e-5,  # measured 1.41e-5 (inner); 3.5 x
    "semi_major_m": 3e-3,  # measured 1.34e-3 (inner; README: "within 0.14 %"); 2.2 x
    "semi_minor_m": 1.5e-3,  # measured 4.97e-4 (outer); 3 x
    "peak_pressure_pa": 2e-4,  # measured 6.29e-5; 3.2 x
}
HALVING_TOLERANCE = {
    # Relative change of the half-space quantity from 128² to 256² cells, worst over the same
    # contacts and loads, measured 2026-12-18, and the tolerance held:
    "approach_m": 5e-5,  # measured 1.22e-5; 4 x
    "semi_major_m": 3e-3,  # measured 1.99e-3 (outer; README: "grid halving < 0.2 %"); 1.5 x
    "semi_minor_m": 3e-3,  # measured 1.68e-3; 1.8 x
    "peak_pressure_pa": 2e-4,  # measured 4.9e-5; 4 x
}


@pytest.mark.parametrize("raceway", ["outer", "inner"])
@pytest.mark.parametrize("load_n", LOADS_N)
def test_half_space_matches_hertz_within_the_readme_figure(raceway, load_n):
    # Approach, both semi-axes and peak pressure against Hertz (elliptic integrals,
    # cases.hertz_contact), each within HERTZ_TOLERANCE; pressure >= 0, load balance exact, CG
    # converged (the solver itself refuses a gap residual above SolverSettings.gap_tolerance).
    check = _check(raceway, load_n, HERTZ_GRID.rolling_cells)
    for name in QUANTITIES:
        pair = check.pairs[name]
        assert abs(pair.relative_difference) < HERTZ_TOLERANCE[name], (name, pair)
    solution = check.solution
    assert (solution.pressure_pa >= 0).all()
    assert solution.load_n == pytest.approx(load_n, rel=1e-12)
    # pressure_change < 1e-7 is the CG's own stopping rule (SolverSettings.tolerance; measured 6.3e-8 to
    # 9.8e-8). Gap residual (relative to δ) measured 2.5e-8 to 4.14e-8 (inner, 60 N) over these 8
    # contacts, 2026-12-18: held at 1.5e-7 (3.6 x), well inside the solver's own 1e-6 acceptance.
    assert solution.pressure_change < 1e-7 and solution.gap_residual < 1.5e-7


@pytest.mark.parametrize("raceway", ["outer", "inner"])
@pytest.mark.parametrize("load_n", LOADS_N)
def test_grid_halving_changes_the_hertz_quantities_by_the_readme_figure(raceway, load_n):
    base = _check(raceway, load_n, HERTZ_GRID.rolling_cells)
    fine = _check(raceway, load_n, 2 * HERTZ_GRID.rolling_cells)
    for name in QUANTITIES:
        change = fine.pairs[name].half_space / base.pairs[name].half_space - 1
        assert abs(change) < HALVING_TOLERANCE[name], (name, change)


def test_approach_control_returns_the_hertz_load_at_the_hertz_approach():
    # The same solver driven by δ instead of W: at Hertz's δ for 49 N it carries 49 N (measured
    # 49.0031 N, +6.4e-5 on 96² cells; held at 2e-4, 3 x).
    curvature = outer_contact_curvature(GEOMETRY)
    contact = hertz_contact(curvature, GEOMETRY.elastic_modulus_pa, GEOMETRY.poisson_ratio, 49.0)
    grid = grid_around(GridSettings(96, 96, 1.05), *rigid_overlap_semi_axes_m(curvature, contact.approach_m))
    solution = solve_for_approach(paraboloid_gap_m(grid, curvature), grid, Convolver(grid, ETA), contact.approach_m)
    assert solution.load_n == pytest.approx(49.0, rel=2e-4)
    assert (solution.pressure_pa >= 0).all()


def test_a_grid_smaller_than_the_contact_or_too_few_iterations_is_a_solver_error():
    edge_message = r"case 'healthy-6205', model contact \(half-space\): the pressed region reaches the edge of the grid"
    with pytest.raises(SolverError, match=edge_message):
        healthy_solution(CASE, "outer", 49.0, GridSettings(32, 32, 1.01))
    with pytest.raises(SolverError, match=r"not converged in 3 iterations.*raise SolverSettings.max_iterations"):
        healthy_solution(CASE, "outer", 49.0, GridSettings(32, 32, 1.1), SolverSettings(max_iterations=3))
