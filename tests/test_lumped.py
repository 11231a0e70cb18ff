"""lumped: the paper's stated results, convergence, periodicity and static equilibrium."""

import dataclasses
import math

import numpy as np
import pytest
from scipy.interpolate import CubicSpline
from test_lumped_kernel import quasi_static_deflections  # tests/ is on sys.path (pytest's rootdir-less test dir)

from cases import builtin_case, series_cases
from cases.lines import line_amplitudes
from cases.static import static_equilibrium
from lumped import LumpedSettings, deviation_shapes, simulate, simulate_many
from lumped.schedule import edge_crossing_times_s


def lines_x(response, case, orders=(1, 2, 3)):
    return line_amplitudes(
        response.ax_m_s2, response.sampling_rate_hz, case.outer_race_frequency_hz, orders, case.simulation.transient_s
    ).amplitudes


@pytest.fixture(scope="module")
def validation_lines():
    found = {}
    for name in ("two-defects-20deg", "three-defects-13.33deg", "healthy", "single-defect"):
        case = builtin_case(name)
        found[name] = lines_x(simulate(case), case)
    return found


def test_two_defects_20deg_apart_make_2fo_dominant_along_x(validation_lines):
    # Paper, Fig. 4: "2f_o is visible when the interval angle between the two defects is 20 deg".
    assert int(np.argmax(validation_lines["two-defects-20deg"])) + 1 == 2


def test_three_defects_13_33deg_apart_make_3fo_dominant_along_x(validation_lines):
    # Paper, Fig. 5: "only 3f_o can be detected".
    assert int(np.argmax(validation_lines["three-defects-13.33deg"])) + 1 == 3


def test_defect_raises_lines_above_the_healthy_bearing(validation_lines):
    healthy = validation_lines["healthy"]
    single = validation_lines["single-defect"]
    assert healthy[0] > 1e-3  # varying compliance already puts a line at Z x cage frequency = f_o
    assert np.all(single[1:] > 5 * healthy[1:])


def test_2fo_grows_strictly_with_defect_width():
    # Paper, Fig. 37: "as the width increases, the amplitude of the primary frequency increases".
    amplitudes = [lines_x(simulate(case), case)[1] for case in series_cases("width")]
    assert np.all(np.diff(amplitudes) > 0), amplitudes


def test_steady_state_repeats_with_the_ball_pass_period():
    case = builtin_case("single-defect")
    response = simulate(case)
    period_s = 1.0 / case.outer_race_frequency_hz
    spline = CubicSpline(response.t_s, response.x_m)
    t = np.linspace(0.15, 0.3, 2000)
    swing = np.ptp(spline(t))
    # Cubic-spline interpolation of a 100 kHz record of a ~2 kHz ringing is accurate to ~1e-5 of
    # the swing; 1e-3 leaves room for it and would still catch a period error of 0.1 %.
    assert np.max(np.abs(spline(t + period_s) - spline(t))) < 1e-3 * swing
    # ...and it does not repeat with another period (the test can fail):
    assert np.max(np.abs(spline(t + 0.5 * period_s) - spline(t))) > 0.1 * swing


@pytest.mark.parametrize("name", ["two-defects-20deg", "three-defects-13.33deg"])
def test_halving_the_default_step_changes_every_line_by_less_than_1e_5(name):
    # The README's figure for both validation cases: measured largest relative change over n = 1..5
    # 4.0e-6 (2 defects, at 2 f_o) and 6.4e-6 (3 defects, at 2 f_o); held to the README's 1e-5
    # (2.5 x and 1.6 x; the code is deterministic, so only a change of the integrator moves it).
    case = builtin_case(name)
    orders = (1, 2, 3, 4, 5)
    default = lines_x(simulate(case), case, orders)
    halved = lines_x(simulate(case, LumpedSettings(max_step_s=LumpedSettings().max_step_s / 2)), case, orders)
    assert np.max(np.abs(halved - default) / halved) < 1e-5


def test_integrator_converges_at_high_order():
    # Error against a fine reference drops by > 8x per halving (RK4 would give 16x; the
    # ball leaving the load zone, where δ^1.5 is only C^1, costs some of it).
    case = dataclasses.replace(builtin_case("two-defects-20deg"))
    case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, sampling_rate_hz=25_000.0, duration_s=0.25))

    def final_state(step):
        response = simulate(case, LumpedSettings(max_step_s=step))
        return np.array([response.x_m[-1], response.vx_m_s[-1]])

    reference = final_state(2.5e-6)
    errors = [np.abs(final_state(step) - reference)[1] for step in (4e-5, 2e-5)]
    assert errors[0] / errors[1] > 8


def test_mean_deflection_matches_static_equilibrium_and_stribeck():
    case = builtin_case("healthy")
    static = static_equilibrium(case)
    response = simulate(case)
    steady = response.t_s >= case.simulation.transient_s
    # Varying compliance, closed form (Stribeck's summation over the cage angle, quasi-static): the
    # mean lies 0.2296 % below the rest deflection with a ball at 0 deg and x swings by 0.4263 % of
    # it; the model: 0.2241 % and 0.4322 % (gravity's 3.2 N across the load, dynamics). Held to
    # 0.02 % of x (measured 0.0055 %) and 5 % of the swing (measured 1.4 %).
    closed = quasi_static_deflections(1.5, 1.0, case.geometry.ball_count)
    mean_x = np.mean(response.x_m[steady])
    assert mean_x / static.x_m - 1.0 == pytest.approx(closed.mean() / closed[0] - 1.0, abs=2e-4)
    assert np.ptp(response.x_m[steady]) / mean_x == pytest.approx(np.ptp(closed) / closed.mean(), rel=0.05)
    # Stribeck: F_r = Q_max Σ cos^2.5 ψ_j over the loaded balls (0, ±40, ±80 deg): Q_max = F_r / 2.0524
    # = 4.385 F_r / Z, 0.35 % above his 4.37 F_r / Z for many balls. Measured: 0.023 % below the sum
    # (gravity's 3.2 N across the load) and 0.32 % above 4.37; held to 0.1 % and 0.5 %.
    loaded = np.cos(static.ball_angle_rad)[np.cos(static.ball_angle_rad) > 0]
    radial_n = case.operating.radial_load_n
    assert static.max_ball_load_n == pytest.approx(radial_n / np.sum(loaded**2.5), rel=1e-3)
    assert static.max_ball_load_n == pytest.approx(4.37 * radial_n / case.geometry.ball_count, rel=5e-3)
    assert np.sum(static.ball_load_n * np.cos(static.ball_angle_rad)) == pytest.approx(case.operating.radial_load_n, rel=1e-9)


def test_ball_forces_sum_to_the_bearing_reaction():
    case = builtin_case("two-defects-20deg")
    response = simulate(case, LumpedSettings(ball_forces=True))
    angles = case.cage_speed_rad_s * response.t_s[:, None] + 2 * math.pi * np.arange(9)[None, :] / 9
    qx = np.sum(response.ball_force_n * np.cos(angles), axis=1)
    mass, damping = case.operating.mass_kg, case.operating.damping_n_s_m
    steady = response.t_s > 0.2
    # m a + c v + Q_x = F_r (eq. 15); a is the 2Δt interval mean, so compare on the mean.
    balance = mass * response.ax_m_s2 + damping * response.vx_m_s + qx - case.operating.radial_load_n
    assert abs(np.mean(balance[steady])) < 1e-3 * case.operating.radial_load_n


def test_edge_schedule_marks_every_change_of_defect_membership():
    case = builtin_case("three-defects-13.33deg")
    shapes = deviation_shapes(case)
    times = edge_crossing_times_s(shapes, 9, case.cage_speed_rad_s, 0.0, 0.05)
    centres = np.array([s.centre_rad for s in shapes])
    half = np.array([s.half_span_rad for s in shapes])

    def inside(t):
        theta = case.cage_speed_rad_s * t + 2 * math.pi * np.arange(9) / 9
        offset = (theta[:, None] - centres[None, :] + math.pi) % (2 * math.pi) - math.pi
        return np.abs(offset) < half[None, :]

    # 3 defects x 2 edges x 9 balls per cage revolution
    expected = 3 * 2 * 9 * 0.05 * case.cage_speed_rad_s / (2 * math.pi)
    assert abs(len(times) - expected) <= 6
    midpoints = 0.5 * (times[:-1] + times[1:])
    for left, middle, right in zip(times[:-1], midpoints, times[1:]):
        quarter = 0.25 * (right - left)
        assert np.array_equal(inside(left + quarter), inside(middle))
        assert np.array_equal(inside(right - quarter), inside(middle))
    assert not np.array_equal(inside(times[0] - 1e-9), inside(times[0] + 1e-9))


def test_deviation_laws_differ_as_documented():
    case = builtin_case("single-defect")
    asymptotic, literal, rectangular = (deviation_shapes(case, law)[0] for law in ("asymptotic", "literal", "rectangular"))
    g = case.geometry
    assert asymptotic.half_span_rad == pytest.approx(math.asin(0.1e-3 / g.outer_raceway_radius_m))
    assert literal.half_span_rad == pytest.approx(math.asin(0.1e-3 / g.inner_raceway_radius_m))
    # λ_max = C_dr - C_do (eqs 8-10) for b = 0.1 mm: 1.2594 µm - 0.2129 µm
    expected = (3.97e-3 - math.sqrt(3.97e-3**2 - 0.1e-3**2)) - (23.49e-3 - math.sqrt(23.49e-3**2 - 0.1e-3**2))
    assert asymptotic.max_deviation_m == pytest.approx(expected, rel=1e-12)
    assert rectangular.curvature_radius_m == 0.0
    responses = [simulate(case, LumpedSettings(deviation_law=law)) for law in ("asymptotic", "rectangular")]
    lines = [lines_x(r, case) for r in responses]
    assert lines[1][1] > lines[0][1]  # the full step of the transient model excites more


def test_batch_runs_match_single_runs():
    cases = [builtin_case("healthy"), builtin_case("two-defects-20deg")]
    batch = simulate_many(cases, workers=2)
    for case, response in zip(cases, batch):
        np.testing.assert_allclose(response.x_m, simulate(case).x_m, rtol=0, atol=1e-15)


def test_lines_of_the_model_agree_at_two_sampling_rates():
    # The model reports the ±1-sample mean acceleration (anti-aliased before sampling), so its
    # lines barely depend on the output rate: 100 kHz vs 50 kHz (step 2e-5 s) measured 0.028 %,
    # 0.0055 % and 0.25 % at f_o, 2 f_o, 3 f_o (the README's 51.2 kHz: up to 0.31 %); held to 0.6 %.
    case = builtin_case("two-defects-20deg")
    slower = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, sampling_rate_hz=50_000.0))
    fast = lines_x(simulate(case), case)
    slow = lines_x(simulate(slower, LumpedSettings(max_step_s=2e-5)), slower)
    assert np.max(np.abs(slow - fast) / fast) < 6e-3


def _at_rate(case, rate_hz):
    return dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, sampling_rate_hz=rate_hz))


def test_lines_move_with_the_output_rate_by_the_readme_figures():
    """README (Lumped): against the 100 kHz default output, the lines f_o..5 f_o of the validation
    cases move at 51.2 kHz by up to 0.31 %, at 25.6 kHz by up to 7 % and at 12.8 kHz by up to 364 %
    (the ±1-sample mean is a weak anti-alias filter). Measured 2026-12-18 at the default step (the
    worst line, two-defects-20deg / three-defects-13.33deg; 2e-5 s steps change these by < 0.02 %):
    51.2 kHz 0.057 / 0.313 % (three: 2 f_o), 25.6 kHz 0.64 / 6.97 % (three: 2 f_o), 12.8 kHz 188.6 /
    364.4 % (two: 3 f_o; three: 2 f_o). Held: the worst at 51.2 kHz 0.31 % abs 0.03 % and at 25.6 kHz
    7 % abs 0.5 % (a tenth of the figure; the measured values lie 0.003 and 0.03 % off the README's), at
    12.8 kHz a lower bound, > 300 % (and the 2-defect case > 150 %, benchmarks/lumped_speed.py's 189 %).
    Eight 0.4 s runs, about 0.1 s once compiled."""
    worst = {}
    for name in ("two-defects-20deg", "three-defects-13.33deg"):
        case = builtin_case(name)
        reference = lines_x(simulate(case), case, (1, 2, 3, 4, 5))
        for rate_hz in (51_200.0, 25_600.0, 12_800.0):
            moved = _at_rate(case, rate_hz)
            change = np.max(np.abs(lines_x(simulate(moved), moved, (1, 2, 3, 4, 5)) / reference - 1.0))
            worst[name, rate_hz] = 100.0 * change
    assert max(worst[n, 51_200.0] for n in ("two-defects-20deg", "three-defects-13.33deg")) == pytest.approx(0.31, abs=0.03)
    assert max(worst[n, 25_600.0] for n in ("two-defects-20deg", "three-defects-13.33deg")) == pytest.approx(7.0, abs=0.5)
    assert worst["three-defects-13.33deg", 12_800.0] > 300.0 and worst["two-defects-20deg", 12_800.0] > 150.0, worst


def test_point_samples_of_the_acceleration_alias_the_weak_line():
    """README (How the lines are measured): point samples of the acceleration at 12.8 kHz put the
    2-defect case's f_o line (a residue of two notches half a ball spacing apart cancelling, 0.0037
    m/s² against 0.036 at 2 f_o) far off; the ±1-sample mean at 12.8 kHz only 1.5 x. Point samples
    here: every 32nd sample of a 409.6 kHz run (a ±2.4 us mean, the point limit to 0.6 %: 64 x gives
    229.1), against the 100 kHz line. Measured 2026-12-18: 227.8 x (samples at t = k/12.8 kHz; 131 x
    a quarter sample later), interval mean 1.503 x. Held: 228 rel 3 % (5 x the 0.6 % to the limit)
    and 1.50 abs 0.01 (the 12.8 kHz row of the rate test). Three 0.4 s runs, about 0.1 s."""
    case = builtin_case("two-defects-20deg")
    reference = lines_x(simulate(case), case, (1,))[0]
    fine = _at_rate(case, 32 * 12_800.0)
    point = line_amplitudes(simulate(fine).ax_m_s2[::32], 12_800.0, case.outer_race_frequency_hz, (1,),
                            case.simulation.transient_s).amplitudes[0]
    coarse = _at_rate(case, 12_800.0)
    assert point / reference == pytest.approx(228.0, rel=0.03)
    assert lines_x(simulate(coarse), coarse, (1,))[0] / reference == pytest.approx(1.50, abs=0.01)
