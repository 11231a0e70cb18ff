"""lumped: the contact exponent as a real number, divergence as a SolverError, defect numbers from cases."""

import dataclasses
import math

import numpy as np
import pytest

from cases import builtin_case
from cases.errors import CaseError, SolverError
from cases.notch import Notch
from cases.pit import Pit
from lumped import LumpedSettings, deviation_shapes, simulate
from lumped.housing import housing_modes
from lumped.kernel import DEFECT_COLUMNS, integrate, workspace
from lumped.simulate import contact_stiffness, kernel_parameters, stable_step_s

HEALTHY = builtin_case("healthy")


def quasi_static_deflections(exponent: float, stiffness: float, ball_count: int = 9, samples: int = 4000) -> np.ndarray:
    """Closed-form rest deflection x(φ) over one ball spacing of cage angle φ, in units of
    (F_r/K)^(2/3), for ball loads Q = k (x cos ψ_j)^p (p = ``exponent``, k = ``stiffness`` in units
    of K (F_r/K)^((1.5-p)/1.5)): zero clearance, radial load only, so F_r = k x^p Σ cos^(p+1) ψ_j over
    the balls with cos ψ_j > 0 (Stribeck's summation; Harris, Rolling Bearing Analysis, ch. 7). The
    rotor follows it quasi-statically (f_o = 107 Hz, far below the ~2 kHz contact resonance)."""
    cage_rad = np.arange(samples) / samples * 2 * np.pi / ball_count
    cosines = np.clip(np.cos(cage_rad[:, None] + 2 * np.pi * np.arange(ball_count)[None, :] / ball_count), 0.0, None)
    return (1.0 / (stiffness * np.sum(cosines ** (exponent + 1.0), axis=1))) ** (1.0 / exponent)


def resting_deflection_m(exponent: float, stiffness: float, settle_s: float = 0.3) -> tuple[float, float]:
    """(x, y) after ``settle_s`` of the kernel with the cage held still (ω_c = 0) and no gravity."""
    params = kernel_parameters(HEALTHY, LumpedSettings())._replace(
        cage_speed_rad_s=0.0, gravity_m_s2=0.0, contact_stiffness=stiffness, contact_exponent=exponent
    )
    times = np.arange(int(settle_s * 1e5) + 1) / 1e5
    states = np.zeros((4, len(times)))
    written = integrate(times, np.empty(0), 1e-5, params, np.zeros((0, DEFECT_COLUMNS)),
                        workspace(HEALTHY.geometry.ball_count), np.zeros(4), 1.0, states, np.zeros((0, 9)),
                        np.zeros((0, 9)), housing_modes(None, len(times)))
    assert written == len(times)
    return states[0, -1], states[1, -1]


@pytest.mark.parametrize("exponent", [1.0, 1.2, 1.5, 2.0])
def test_any_contact_exponent_settles_at_the_hand_derived_force_balance(exponent):
    # Balls at θ_j = 2π j / 9 (θ_1 = 0), loaded where cos θ_j > 0: 0, ±40, ±80 deg. With the
    # deflection δ_j = x cos θ_j (y = 0 by symmetry, no gravity), F_r = Σ k (x cos θ_j)^p cos θ_j,
    # so x = (F_r / (k Σ cos^{p+1} θ_j))^{1/p}.
    stiffness = 1e10 * 1e-6 ** (1.5 - exponent)  # a few µm for every exponent
    angles = 2 * math.pi * np.arange(9) / 9
    loaded = np.cos(angles)[np.cos(angles) > 0]
    expected = (HEALTHY.operating.radial_load_n / (stiffness * np.sum(loaded ** (exponent + 1)))) ** (1 / exponent)
    x, y = resting_deflection_m(exponent, stiffness)
    # the transient decays as exp(-c t / 2m) = exp(-91) by 0.3 s: only RK4 round-off is left
    assert x == pytest.approx(expected, rel=1e-9)
    assert abs(y) < 1e-9 * x


def test_power_law_with_exponent_1_5_is_hertz_and_keeps_the_hertz_load_at_the_static_deflection():
    case = builtin_case("two-defects-20deg")
    hertz = simulate(case)
    power = simulate(case, LumpedSettings(contact_law="power", contact_exponent=1.5))
    assert np.array_equal(hertz.x_m, power.x_m) and np.array_equal(hertz.vy_m_s, power.vy_m_s)
    constant = case.combined_constant_n_m15
    k, p = contact_stiffness(case, LumpedSettings(contact_law="power", contact_exponent=1.2))
    k_linear, _ = contact_stiffness(case, LumpedSettings(contact_law="linear"))
    deflection = (k_linear / (1.5 * constant)) ** 2  # δ_0 from the tangent stiffness 1.5 K δ_0^{1/2}
    assert p == 1.2 and k * deflection**p == pytest.approx(constant * deflection**1.5, rel=1e-12)


def test_power_law_lines_move_smoothly_with_the_exponent():
    case = builtin_case("two-defects-20deg")
    x_mean = [np.mean(simulate(case, LumpedSettings(contact_law="power", contact_exponent=p)).x_m[-20000:])
              for p in (1.2, 1.5, 1.8)]
    # Every law passes through the Hertz load at δ_0 = x(0) (k = K δ_0^(1.5 - p)); the closed-form
    # mean deflections over the cage angle move by -4.235 % (p = 1.2) and +2.660 % (p = 1.8), the
    # model by -4.100 % and +2.647 % (defects, gravity's 3.2 N across the load and dynamics):
    # x_p / x_1.5 within 0.14 % and 0.013 % of the closed form, held to 0.5 %.
    hertz = quasi_static_deflections(1.5, 1.0)
    expected = [quasi_static_deflections(p, hertz[0] ** (1.5 - p)).mean() / hertz.mean() for p in (1.2, 1.8)]
    np.testing.assert_allclose(np.array(x_mean)[[0, 2]] / x_mean[1], expected, rtol=5e-3)
    assert x_mean[0] != x_mean[1] != x_mean[2]


def test_contact_exponent_is_checked():
    with pytest.raises(CaseError, match=r"lumped.contact_exponent: 0.5 is outside the allowed range \[1, 3\]"):
        LumpedSettings(contact_law="power", contact_exponent=0.5)
    with pytest.raises(CaseError, match="only used with contact_law 'power'"):
        LumpedSettings(contact_exponent=1.2)


def test_a_diverging_run_raises_a_solver_error_whose_remedy_works():
    # A 0.1 g rotor on the 6205's contacts: its fastest rate (|λ| ≈ 1.4e6 1/s from the damping and
    # the contact stiffness) is far beyond what a 1e-5 s explicit step can follow.
    light = dataclasses.replace(HEALTHY, operating=dataclasses.replace(HEALTHY.operating, mass_kg=1e-4))
    with pytest.raises(SolverError) as raised:
        simulate(light)
    error = raised.value
    assert error.case_name == "healthy" and error.model == "lumped"
    assert 0 < error.time_s < 1e-3 and "diverged" in error.reason
    assert error.remedy.startswith("reduce max_step_s (now 1e-05 s)")
    step = stable_step_s(light, LumpedSettings())
    assert f"{step:.2g} s" in error.remedy
    settled = simulate(light, LumpedSettings(max_step_s=step))  # the remedy: the run completes
    static = simulate(HEALTHY)
    # Both rotors follow the same quasi-static compliance: measured 0.017 % apart, held to 0.05 %.
    assert np.mean(settled.x_m[-1000:]) == pytest.approx(np.mean(static.x_m[-1000:]), rel=5e-4)
    with pytest.raises(SolverError):  # and the estimate is not loose by much
        simulate(light, LumpedSettings(max_step_s=4 * step))


def test_deviation_shapes_take_span_edges_and_depth_from_the_defect_shape():
    case = builtin_case("two-defects-20deg")
    g = case.geometry
    for law, radius in (("asymptotic", g.outer_raceway_radius_m), ("literal", g.inner_raceway_radius_m)):
        for shape, defect in zip(deviation_shapes(case, law), case.defects):
            assert shape.edges_rad == defect.edges_rad(radius, 0.0)
            assert shape.half_span_rad == defect.half_span_rad(radius, 0.0)
    geometric = deviation_shapes(case, "geometric")[0]
    assert geometric.depth_m == case.defects[0].depth_m


def test_a_pit_is_seen_along_the_ball_path_and_an_off_path_defect_is_refused():
    g = HEALTHY.geometry
    pit = HEALTHY.with_defects((Pit(angle_rad=0.0, diameter_m=0.2e-3, depth_m=0.1e-3, axial_offset_m=0.06e-3),))
    shape = deviation_shapes(pit)[0]
    chord_half = math.sqrt(0.1e-3**2 - 0.06e-3**2)  # the pit's half-chord on z = 0
    assert shape.half_span_rad == pytest.approx(math.asin(chord_half / g.outer_raceway_radius_m), rel=1e-12)
    off_path = HEALTHY.with_defects((Notch(angle_rad=0.0, width_m=0.2e-3, depth_m=0.1e-3, axial_width_m=0.5e-3,
                                           axial_offset_m=0.5e-3),))
    with pytest.raises(CaseError, match=r"defects\[0\].axial_offset_mm: 0.5 puts the defect off the ball path"):
        deviation_shapes(off_path)
