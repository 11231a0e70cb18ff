"""Random slip (cases.slip) and its use in the lumped model: seeded, stationary, applied to θ_j."""

import dataclasses
import math

import numpy as np
import pytest

from cases import builtin_case
from cases.conditions import MAX_SLIP_JITTER, SLIP_CLIP_SIGMAS
from cases.errors import CaseError
from cases.lines import line_amplitudes
from cases.slip import ball_slip_offsets_rad, pass_start_deflection_m, pass_start_times_s, passes_needed
from lumped import deviation_shapes, simulate
from lumped.schedule import slip_schedule

CASE = builtin_case("two-defects-20deg")


def test_offsets_are_seeded_stationary_and_have_the_stated_spread_and_correlation():
    spacing = 2 * math.pi / 9
    first = ball_slip_offsets_rad(0.01, 7, 9, 20000, correlation=0.5)
    assert np.array_equal(first, ball_slip_offsets_rad(0.01, 7, 9, 20000, correlation=0.5))
    assert not np.array_equal(first, ball_slip_offsets_rad(0.01, 8, 9, 20000, correlation=0.5))
    # 180000 draws: the sample std is within 1 % of σ = jitter x spacing / √2 and the lag-1
    # correlation within 0.02 of ρ (standard errors 0.17 % and 0.006)
    assert np.std(first) == pytest.approx(0.01 * spacing / math.sqrt(2.0), rel=0.01)
    assert np.std(first[:100]) == pytest.approx(np.std(first[-100:]), rel=0.2)  # stationary from pass 0
    lag1 = np.mean([np.corrcoef(first[:-1, j], first[1:, j])[0, 1] for j in range(9)])
    assert lag1 == pytest.approx(0.5, abs=0.02)
    independent = ball_slip_offsets_rad(0.01, 7, 9, 20000)
    assert abs(np.corrcoef(independent[:-1, 0], independent[1:, 0])[0, 1]) < 0.03
    # the first passes do not depend on how many passes are asked for (one fixed drawing order)
    assert np.array_equal(ball_slip_offsets_rad(0.01, 7, 9, 5), ball_slip_offsets_rad(0.01, 7, 9, 50)[:5])
    assert not np.any(ball_slip_offsets_rad(0.0, 7, 9, 5))


def test_slip_input_is_checked():
    with pytest.raises(CaseError, match=r"operating.slip_jitter: 0.3 is outside the allowed range \[0, 0.15\]"):
        ball_slip_offsets_rad(0.3, 1, 9, 5)
    with pytest.raises(CaseError, match="simulation.seed"):
        ball_slip_offsets_rad(0.01, -1, 9, 5)
    with pytest.raises(CaseError, match=r"operating.slip_jitter: -0.01 is outside the allowed range"):
        dataclasses.replace(CASE.operating, slip_jitter=-0.01)
    with pytest.raises(CaseError, match="simulation.seed"):
        dataclasses.replace(CASE.simulation, seed=1.5)


def with_slip(case, jitter, seed):
    """The case with random slip set as a case file would (``[operating] slip_jitter``, ``[simulation] seed``)."""
    return dataclasses.replace(case, operating=dataclasses.replace(case.operating, slip_jitter=jitter),
                               simulation=dataclasses.replace(case.simulation, seed=seed))


def test_passes_start_where_each_ball_crosses_the_top():
    omega = CASE.cage_speed_rad_s
    starts = pass_start_times_s(9, omega, 0.1, 1.0)
    for j, times in enumerate(starts):
        angles = omega * times + 2 * math.pi * j / 9 + 0.1
        assert np.allclose(np.cos(angles), -1.0, atol=1e-12) and np.all(np.diff(times) > 0)
        assert len(times) + 1 <= passes_needed(omega, 1.0)


def test_zero_jitter_is_the_periodic_model_exactly():
    periodic = simulate(CASE)
    zero = simulate(with_slip(CASE, 0.0, 5))
    assert np.array_equal(periodic.x_m, zero.x_m) and np.array_equal(periodic.ay_m_s2, zero.ay_m_s2)


def test_slip_schedule_marks_every_change_of_the_slipped_defect_membership():
    shapes = deviation_shapes(CASE)
    omega, duration = CASE.cage_speed_rad_s, 0.3
    offsets = ball_slip_offsets_rad(0.02, 3, 9, passes_needed(omega, duration))
    breakpoints, angles = slip_schedule(shapes, omega, 0.0, duration, offsets)
    starts = pass_start_times_s(9, omega, 0.0, duration)
    centres = np.array([s.centre_rad for s in shapes])
    half = np.array([s.half_span_rad for s in shapes])

    def slipped_angles(t):
        passes = [np.searchsorted(starts[j], t, side="right") for j in range(9)]
        return np.array([omega * t + 2 * math.pi * j / 9 + offsets[passes[j], j] for j in range(9)])

    def inside(t):
        offset = (slipped_angles(t)[:, None] - centres[None, :] + math.pi) % (2 * math.pi) - math.pi
        return np.abs(offset) < half[None, :]

    bounds = np.concatenate(([0.0], breakpoints, [duration]))
    for row, (left, right) in enumerate(zip(bounds[:-1], bounds[1:])):
        middle = 0.5 * (left + right)
        quarter = 0.25 * (right - left)
        assert np.array_equal(inside(left + quarter), inside(middle))
        assert np.array_equal(inside(right - quarter), inside(middle))
        # the kernel's angles in this interval are the slipped ones
        assert np.allclose(omega * middle + angles[row], slipped_angles(middle), atol=1e-12)
    # 2 defects x 2 edges x 9 balls per revolution, plus 9 pass starts per revolution
    expected = (2 * 2 * 9 + 9) * duration * omega / (2 * math.pi)
    assert abs(len(breakpoints) - expected) <= 2 * 9


def test_slip_keeps_the_coherent_share_of_each_line_the_gaussian_characteristic_function_predicts():
    # Ball j meets the notch ε_j,n / ω_c early in pass n. For independent Gaussian ε (std σ) the
    # coherent (exact-line) part of the n-th harmonic keeps E[exp(-i n ω_o ε / ω_c)] =
    # exp(-(n ω_o σ / ω_c)² / 2) of its periodic amplitude: 0.99 at f_o, 0.82 at 5 f_o for σ = 2 %
    # of the ball spacing, an interval jitter of 2 √2 = 2.8 % (the 4 σ clipping moves none of these draws).
    case = builtin_case("single-defect")
    case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=2.1,
                                                                     sampling_rate_hz=25_600.0))
    orders = np.arange(1, 6)

    def lines(slipped_case):
        response = simulate(slipped_case)
        return line_amplitudes(response.ax_m_s2, response.sampling_rate_hz, case.outer_race_frequency_hz,
                               tuple(orders), case.simulation.transient_s).amplitudes

    periodic = lines(case)
    jitter = 0.02 * math.sqrt(2.0)
    kept = np.mean([lines(with_slip(case, jitter, seed)) / periodic for seed in (1, 2, 3)], axis=0)
    sigma_s = 0.02 * (2 * math.pi / 9) / case.cage_speed_rad_s
    expected = np.exp(-0.5 * (orders * 2 * math.pi * case.outer_race_frequency_hz * sigma_s) ** 2)
    # 3 seeds x ~215 impacts: the incoherent remainder scatters the mean by ~2.5 % at 5 f_o
    np.testing.assert_allclose(kept, expected, rtol=0.04)
    assert np.all(np.diff(kept) < 0)


def impact_times_s(offsets: np.ndarray, omega: float, defect_angle_rad: float = 0.0) -> np.ndarray:
    """Every time a slipped ball θ_j = ω t + 2π(j-1)/Z + ε_j,n crosses a point of the outer race, sorted.

    The crossing at 0 rad lies half a revolution from the pass starts at π, so it stays inside the
    pass whose offset moves it (|ε| << π)."""
    passes, balls = offsets.shape
    revolutions = passes - 2
    starts = pass_start_times_s(balls, omega, 0.0, revolutions * 2 * math.pi / omega)
    times = []
    for j in range(balls):
        nominal = ((defect_angle_rad - 2 * math.pi * j / balls) % (2 * math.pi)
                   + 2 * math.pi * np.arange(revolutions)) / omega
        times.append(nominal - offsets[np.searchsorted(starts[j], nominal, side="right"), j] / omega)
    return np.sort(np.concatenate(times))


@pytest.mark.parametrize("correlation", [0.0, 0.5])
def test_slip_jitter_is_the_std_of_the_ball_pass_interval_over_its_mean(correlation):
    """Randall and Antoni's 1-2 % is the jitter of the interval between impacts: measured on the
    realisation (impacts at 0 deg, 9 balls x 20000 passes), std/mean of the interval equals
    slip_jitter whatever ρ (consecutive impacts come from two balls, independent of each other),
    while one ball's own revolution interval has std σ √(2 (1 - ρ)) (AR(1): Var(ε_n+1 - ε_n) = 2σ²(1-ρ))."""
    jitter, balls, omega = 0.02, 9, 1.0
    offsets = ball_slip_offsets_rad(jitter, 11, balls, 20002, correlation)
    times = impact_times_s(offsets, omega)
    intervals = np.diff(times)
    measured = np.std(intervals) / np.mean(intervals)
    # Sampling error of a std from N correlated Gaussian intervals: relative SE = sqrt(Σ_h r_h² / (2N)),
    # r_h the intervals' autocorrelation: -1/2 at lag 1 (a shared ball), ρ^m at lag mZ and -ρ^m/2 at
    # mZ ± 1, so Σ r_h² = 1.5 (1 + ρ²) / (1 - ρ²): 0.20 % (ρ = 0) and 0.26 % (ρ = 0.5) for N = 180000.
    # Held to 4 SE (the 4 σ clipping lowers the std by 6e-5 of itself, far below that).
    spread = 1.5 * (1 + correlation**2) / (1 - correlation**2)
    standard_error = math.sqrt(spread / (2 * len(intervals)))
    assert abs(measured / jitter - 1.0) < 4 * standard_error
    sigma = jitter * (2 * math.pi / balls) / math.sqrt(2.0)
    assert np.std(offsets) == pytest.approx(sigma, rel=0.01)  # the per-ball σ is jitter / √2 spacings (SE 0.17 %)
    revolution = np.diff(offsets, axis=0).ravel()  # one ball's revolution interval minus 2π/ω, x -ω
    # r_h = -ρ^(h-1) (1 - ρ) / 2: Σ r_h² = 1 + (1 - ρ) / (2 (1 + ρ)); SE 0.20 % / 0.18 %, held to 4 SE
    revolution_error = math.sqrt((1 + (1 - correlation) / (2 * (1 + correlation))) / (2 * revolution.size))
    assert np.std(revolution) / (sigma * math.sqrt(2 * (1 - correlation))) == pytest.approx(1.0,
                                                                                         abs=4 * revolution_error)


def test_offsets_are_clipped_at_four_sigma_so_neighbours_keep_their_order_up_to_the_largest_jitter():
    """At MAX_SLIP_JITTER (0.15) unclipped Gaussian offsets of 1.8 million draws would reach about
    5 σ; clipped at 4 σ the largest is exactly 4 σ (expected 6.3e-5 of the draws clipped: 114, held
    within 5 Poisson SDs), so two neighbours' offsets differ by at most 8 σ = 4√2 x 0.15 = 0.85 of a
    spacing: every ball stays between its neighbours."""
    assert 2 * SLIP_CLIP_SIGMAS / math.sqrt(2.0) * MAX_SLIP_JITTER < 1.0  # the bound's stated reason
    balls = 9
    offsets = ball_slip_offsets_rad(MAX_SLIP_JITTER, 5, balls, 200_000)
    sigma = MAX_SLIP_JITTER * (2 * math.pi / balls) / math.sqrt(2.0)
    assert np.max(np.abs(offsets)) == 4 * sigma
    clipped = int(np.sum(np.abs(offsets) == 4 * sigma))
    expected = offsets.size * math.erfc(4 / math.sqrt(2.0))  # P(|z| > 4) = 6.33e-5
    assert abs(clipped - expected) < 5 * math.sqrt(expected)
    angles = 2 * math.pi * np.arange(balls) / balls + offsets
    gaps = np.diff(np.concatenate((angles, angles[:, :1] + 2 * math.pi), axis=1), axis=1)
    assert np.min(gaps) >= (1 - 8 * sigma / (2 * math.pi / balls)) * (2 * math.pi / balls) - 1e-15 > 0.0


def test_a_jitter_at_which_neighbouring_balls_could_touch_is_refused():
    """Two 6205 balls (7.94 mm on a 39.04 mm pitch circle) touch 2 asin(7.94 / 39.04) = 23.47 deg apart,
    16.53 deg closer than their 40 deg spacing: clipped offsets (8 σ = 4√2 jitter spacings apart at
    most) reach that at jitter 16.53 / 40 / (4√2) = 0.0731."""
    geometry = CASE.geometry
    touching = 2 * math.asin(geometry.ball_diameter_m / geometry.pitch_diameter_m)
    chord = geometry.pitch_diameter_m * math.sin(touching / 2)  # centre distance at that angle: one diameter
    assert chord == pytest.approx(geometry.ball_diameter_m, rel=1e-12)
    limit = (1 - touching / (2 * math.pi / 9)) / (4 * math.sqrt(2.0))
    assert limit == pytest.approx(0.0731, abs=5e-5)
    assert with_slip(CASE, 0.99 * limit, 1).operating.slip_jitter == 0.99 * limit
    with pytest.raises(CaseError, match=r"^operating\.slip_jitter: 0\.074 is outside the allowed range \[0, 0\.0731\] "
                                        r"for this bearing .*neighbouring balls touch"):
        with_slip(CASE, 0.074, 1)


def loaded(case, **operating):
    return dataclasses.replace(case, operating=dataclasses.replace(case.operating, **operating))


def test_a_loaded_pass_start_is_refused_naming_the_keys():
    """The offsets change at the pass start (θ = 180-190 deg), which must carry no load. At rest the
    two-defect case (100 N along +x, 3.2 N weight on -y: x = 3.18 µm, y = -0.09 µm) keeps the whole
    window, widened by the 4 σ clipping, 3.10 µm clear (at its far end, 191.1 deg, the weight's side);
    a preload eccentricity of -1 µm leaves it clear, -5 µm presses it in; an axial load loads every
    ball; an eccentric load of 3 x the radial load turns the load zone to the top once per shaft
    revolution, one of 0.1 x does not."""
    case = with_slip(CASE, 0.01, 1)
    state = case.load_state
    reach = 4 * 0.01 * (2 * math.pi / 9) / math.sqrt(2.0)
    window = np.linspace(math.pi - reach, math.pi + math.radians(10.0) + reach, 100_001)
    reference = np.max(state.x_m * np.cos(window) + state.y_m * np.sin(window))  # δ = u - c, c = 0, z = 0
    # the exact maximum against a 100001-point grid of the same sinusoid (grid error < 1e-15 m)
    assert pass_start_deflection_m(case) == pytest.approx(reference, abs=1e-15)
    assert reference == pytest.approx(-3.10e-6, abs=0.01e-6)
    loaded(case, eccentricity_m=-1e-6)
    with pytest.raises(CaseError, match=r"^operating\.slip_jitter: 0\.01 needs unloaded balls where a pass starts.*"
                                        r"operating\.eccentricity_mm = -0\.005"):
        loaded(case, eccentricity_m=-5e-6)
    with pytest.raises(CaseError, match=r"operating\.axial_load_n = 50"):
        loaded(case, axial_load_n=50.0)
    loaded(case, eccentric_load_n=10.0)
    with pytest.raises(CaseError, match=r"operating\.eccentric_load_n = 300"):
        loaded(case, eccentric_load_n=300.0)
    # without slip nothing changes at the top: the same loads are accepted
    assert loaded(CASE, eccentricity_m=-5e-6, axial_load_n=50.0).operating.slip_jitter == 0.0
