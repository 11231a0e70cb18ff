"""The lumped model's 3-DOF variant (``degrees_of_freedom = 3``: the inner ring's axial z free).

CI, 0.4 s cases; about 2 s together once the kernel is compiled (measured 1.6 s).
"""

import dataclasses
import math

import numpy as np
import pytest

from cases import CaseError, builtin_case
from cases.lines import line_amplitudes
from cases.static import combined_equilibrium
from lumped import LumpedSettings, simulate

THREE = LumpedSettings(degrees_of_freedom=3)


def with_loads(case, axial_load_n, clearance_m=0.0):
    geometry = dataclasses.replace(case.geometry, diametral_clearance_m=clearance_m)
    return dataclasses.replace(case, geometry=geometry,
                               operating=dataclasses.replace(case.operating, axial_load_n=axial_load_n))


@pytest.mark.parametrize("name", ["two-defects-20deg", "three-defects-13.33deg"])
def test_without_axial_load_and_clearance_it_is_the_papers_2dof_model(name):
    """z stays 0 and every signal equals the 2-DOF run to 5e-13 of its largest value. Measured worst
    1.08e-13 (a_y on two-defects-20deg, 9.6e-14 on three-defects; 4e-15 on x), 1.4e-13 in an earlier
    run: δ = s - (A + λ) rounds at 1 ulp of A (5e-20 m) where the 2-DOF model subtracts nothing; 5e-13
    is 3.6-4.6 x that (the issue's bound was 1e-12). The f_o..3f_o acceleration lines (what
    ``assumptions``' "3-DOF, no axial load" row reports) move by at most 6.0e-12 % (measured, a_x
    3f_o on two-defects-20deg; 5.5e-12 % on three-defects): held at 2e-11 % (3.3 x; the assumptions rows,
    computed on the variants' cases, measure 2.3e-11 %: tests/test_cwru_load_state.py)."""
    case = builtin_case(name)
    planar, spatial = simulate(case), simulate(case, THREE)
    assert spatial.settings["axial_displacement_mean_m"] == 0.0
    for signal in ("x_m", "y_m", "vx_m_s", "vy_m_s", "ax_m_s2", "ay_m_s2"):
        reference = getattr(planar, signal)
        assert np.max(np.abs(getattr(spatial, signal) - reference)) <= 5e-13 * np.max(np.abs(reference)), signal
    for signal in ("ax_m_s2", "ay_m_s2"):
        planar_lines, spatial_lines = (
            line_amplitudes(getattr(r, signal), case.simulation.sampling_rate_hz, case.outer_race_frequency_hz,
                            (1, 2, 3), case.simulation.transient_s).amplitudes for r in (planar, spatial))
        assert np.max(np.abs(100.0 * (spatial_lines / planar_lines - 1.0))) < 2e-11, signal


def test_the_2dof_model_refuses_an_axial_load():
    case = with_loads(builtin_case("single-defect"), 20.0)
    with pytest.raises(CaseError, match=r"operating\.axial_load_n: 20 is outside the allowed range \[0, 0\] of the "
                                        r"2-DOF lumped model .* use --degrees-of-freedom 3"):
        simulate(case)
    for wrong in (4, True, 2.0):
        with pytest.raises(CaseError, match=r"lumped\.degrees_of_freedom: .* is not one of \[2, 3\]"):
            LumpedSettings(degrees_of_freedom=wrong)


def test_healthy_bearing_settles_at_the_combined_equilibrium():
    """F_r = 100 N, F_a = 50 N, weight: the mean of x, y, z after the transient is ``cases.static``'s
    combined equilibrium (a different solver, Newton on the force balance). Measured: x 9e-9, y 7e-8
    (y is 3 % of x), z 2.3e-10 relative; the healthy ring's varying compliance ripples x by 1.9e-8 of it
    and the axial start-up decays as exp(-c t / 2m) (e^-30 by the transient's end)."""
    case = with_loads(builtin_case("healthy"), 50.0)
    response = simulate(case, THREE)
    rest = combined_equilibrium(case)
    after = response.t_s >= case.simulation.transient_s
    assert np.mean(response.x_m[after]) == pytest.approx(rest.x_m, rel=5e-8)
    assert np.mean(response.y_m[after]) == pytest.approx(rest.y_m, rel=3e-7)
    assert response.settings["axial_displacement_mean_m"] == pytest.approx(rest.z_m, rel=1e-9)


def test_an_axial_load_makes_a_notch_outside_the_radial_load_zone_visible():
    """A notch at 90 deg (3 o'clock) meets only unloaded balls under a radial load: its lines are the
    healthy bearing's (measured 7.5e-11 apart: the RK4 steps between its edges differ). 50 N axial loads
    every ball (the healthy lines drop to 4e-9 m/s² and below: the load is shared evenly) and the notch
    gives lines of 1.2e-4 to 1.9e-3 m/s² (measured), over 4e5 times the healthy ones."""
    single = builtin_case("single-defect")
    at_90 = single.with_defects((dataclasses.replace(single.defects[0], angle_rad=math.pi / 2),), name="notch-90")
    healthy = single.with_defects((), name="healthy-single")

    def lines(case, settings):
        response = simulate(case, settings)
        return line_amplitudes(response.ax_m_s2, case.simulation.sampling_rate_hz, case.outer_race_frequency_hz,
                               (1, 2, 3), case.simulation.transient_s).amplitudes

    radial_notch, radial_healthy = lines(at_90, LumpedSettings()), lines(healthy, LumpedSettings())
    assert np.max(np.abs(radial_notch - radial_healthy)) <= 1e-9 * np.max(radial_healthy)
    axial_notch, axial_healthy = lines(with_loads(at_90, 50.0), THREE), lines(with_loads(healthy, 50.0), THREE)
    assert np.max(axial_notch) > 1e5 * np.max(axial_healthy)
