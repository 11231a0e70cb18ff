"""Press tests of the ``mesh3d`` outer contact that solve for the ball's position (issue 16).

tests/test_multibody_mesh3d.py's press test prescribes every coordinate and evaluates the law
once, which proves only the law's scaling to K_o δ^1.5. Here (a) Exudyn's static solver finds the
equilibrium of a free ball between the inner ring (Exudyn's Hertz torus contact, K_i) and the
mesh3d raceway by Newton from first touch, against the series law of eq. 12 (``cases.hertz``);
(b) the ball's outer deflection at that equilibrium is compared with an independent elastic
solution, the ``contact`` package's half-space (Boussinesq influence coefficients, constrained
conjugate gradient) at the same load. About 10 s in all, most of it the law's numba compile.
"""

from __future__ import annotations

import math

import pytest

from cases import builtin_case
from cases.static import static_equilibrium
from contact import GridSettings, healthy_solution
from multibody import MultibodySettings
from multibody.press3d import mesh3d_static_press
from multibody.spatial import outer_contact_law

CASE = builtin_case("two-defects-20deg")  # notches at 0 and 20 deg; the presses are far from them
LARGEST_LOAD_N = static_equilibrium(CASE).max_ball_load_n
LOADS_N = (0.1 * LARGEST_LOAD_N, LARGEST_LOAD_N, 1.25 * LARGEST_LOAD_N)


@pytest.fixture(scope="module")
def law():
    return outer_contact_law(CASE, MultibodySettings(outer="mesh3d"))


@pytest.fixture(scope="module")
def presses(law):
    return {(load, angle): mesh3d_static_press(CASE, law, load, math.radians(angle))
            for load in LOADS_N for angle in (90.0, 200.0)}


def test_newton_equilibrium_between_the_rings_is_the_series_hertz_law(presses):
    """The ring's displacement from first touch equals (Q / K)^(2/3), K = (K_i^(-2/3) + K_o^(-2/3))^(-3/2)
    (eq. 12, ``cases.hertz``), the ball's outer deflection (Q / K_o)^(2/3), and the ball returns to
    the groove plane from 10 um off it. Measured: ring 5.0e-12, outer 2.2e-12, |z| < 1e-26 m
    (Newton stops at 1e-9 relative; the finite-difference Jacobian stalls near 1e-11); at 45, 135 and
    300 deg too (not run here) up to 8.9e-12 ring, 7.7e-12 outer (2026-12-18). Tolerance 2e-11
    relative (4 x the 5.0e-12 measured here, 2.2 x the worst at the other angles: where the
    Jacobian's round-off leaves Newton) and 1e-12 m axially."""
    for (load, angle), press in presses.items():
        series = (load / CASE.combined_constant_n_m15) ** (2.0 / 3.0)
        outer = (load / CASE.outer_constant_n_m15) ** (2.0 / 3.0)
        assert press.ring_displacement_m == pytest.approx(series, rel=2e-11), (load, angle)
        assert press.outer_deflection_m == pytest.approx(outer, rel=2e-11), (load, angle)
        assert abs(press.ball_axial_m) < 1e-12, (load, angle)


def test_mesh3d_equilibrium_deflection_matches_the_elastic_half_space(presses):
    """The ball's outer deflection at the Newton equilibrium against the half-space solver's approach at
    the same load on the healthy outer raceway (64 x 64 cells over ±1.1 Hertz semi-axes, 0.1 s each):
    an elastic solution that uses no Hertz formula. Measured: -6.36e-5 at every load (64 cells;
    -1.38e-5 on 128 x 128, the discretisation's 1/h^2 convergence). Tolerance 2e-4 (x 3); a law
    scaled to the wrong constant by more than 0.02 % fails."""
    grid = GridSettings(rolling_cells=64, axial_cells=64, extent=1.1)
    for load in LOADS_N:
        approach = healthy_solution(CASE, "outer", load, grid).approach_m
        for angle in (90.0, 200.0):
            deflection = presses[(load, angle)].outer_deflection_m
            assert deflection == pytest.approx(approach, rel=2e-4), (load, angle, deflection / approach - 1.0)
