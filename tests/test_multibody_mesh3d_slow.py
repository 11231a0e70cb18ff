"""Long mesh3d gates (``-m slow``): the 2-notch case over the case's own 0.4 s against planar and
under step and height-field grid halving, and the free cage over a full run. Short versions run in
CI (tests/test_multibody_mesh3d.py). One run at a time (one core)."""

from __future__ import annotations

import numpy as np
import pytest

from cases import builtin_case
from cases.lines import dominant_order, line_amplitudes
from multibody import MultibodySettings, simulate

pytestmark = pytest.mark.slow
CASE = "two-defects-20deg"


def lines(response, orders=(1, 2, 3, 4)) -> np.ndarray:
    case = builtin_case(response.case_name)
    return line_amplitudes(response.ax_m_s2, response.sampling_rate_hz, case.outer_race_frequency_hz, orders,
                           case.simulation.transient_s).amplitudes


@pytest.fixture(scope="module")
def default_run():
    return simulate(builtin_case(CASE), MultibodySettings(outer="mesh3d"))


def test_mesh3d_signature_agrees_with_planar_over_the_full_case(default_run):
    """Normalised acceleration signature against planar over the case's 0.4 s: measured 0.0022 / 0 /
    0.0024 (as the CI's 0.14 s runs: the response is periodic after the transient); tolerance 0.008."""
    mesh = lines(default_run, (1, 2, 3))
    planar = lines(simulate(builtin_case(CASE), MultibodySettings(outer="planar")), (1, 2, 3))
    assert np.all(np.abs(mesh / mesh.max() - planar / planar.max()) <= 0.008), (mesh, planar)
    assert int(np.argmax(mesh)) == 1


@pytest.mark.parametrize(("refined", "tolerance"), [({"target_time_step_s": 1e-5}, 0.02),
                                                    ({"height_field_step_m": 1e-6, "height_field_across_points": 97},
                                                     2e-6)])
def test_halving_step_or_grid_barely_moves_the_full_case_lines(default_run, refined, tolerance):
    """Lines at f_o..4f_o over the full case. Measured: step -0.41 / -0.50 / -0.90 / -0.04 %, tolerance
    2 % (x 2.2); grid at most 4.4e-7, tolerance 2e-6 (x 4.5)."""
    other = lines(simulate(builtin_case(CASE), MultibodySettings(outer="mesh3d", **refined)))
    base = lines(default_run)
    assert np.all(np.abs(other / base - 1.0) < tolerance), (refined, base, other)


def test_three_notches_give_3fo_over_the_full_case():
    response = simulate(builtin_case("three-defects-13.33deg"), MultibodySettings(outer="mesh3d"))
    case = builtin_case("three-defects-13.33deg")
    measured = line_amplitudes(response.ax_m_s2, response.sampling_rate_hz, case.outer_race_frequency_hz,
                               (1, 2, 3), case.simulation.transient_s)
    assert dominant_order(measured) == 3


def test_free_cage_runs_at_the_eq3_speed_over_a_full_run():
    """2 notches, free cage over the case's 0.4 s: mean speed -1.11e-4 from eq. 3 (the loaded balls'
    deflected rolling radii, tests/test_multibody_mesh3d.py); tolerance 4e-4 (x 3.6)."""
    case = builtin_case("two-defects-20deg")
    response = simulate(case, MultibodySettings(outer="mesh3d", cage="free"))
    after = response.t_s >= case.simulation.transient_s
    assert response.cage_speed_rad_s[after].mean() == pytest.approx(case.cage_speed_rad_s, rel=4e-4)
