"""Random slip (cases.slip) and its use in the lumped model: seeded, stationary, applied to θ_j."""

import dataclasses
import math

import numpy as np
import pytest

from cases import builtin_case
from cases.errors import CaseError
from cases.lines import line_amplitudes
from cases.slip import ball_slip_offsets_rad, pass_start_times_s, passes_needed
from lumped import deviation_shapes, simulate
from lumped.schedule import slip_schedule

CASE = builtin_case("two-defects-20deg")


def test_offsets_are_seeded_stationary_and_have_the_stated_spread_and_correlation():
    spacing = 2 * math.pi / 9
    first = ball_slip_offsets_rad(0.01, 7, 9, 20000, correlation=0.5)
    assert np.array_equal(first, ball_slip_offsets_rad(0.01, 7, 9, 20000, correlation=0.5))
    assert not np.array_equal(first, ball_slip_offsets_rad(0.01, 8, 9, 20000, correlation=0.5))
    # 180000 draws: the sample std is within 1 % of σ and the lag-1 correlation within 0.02 of ρ
    # (standard errors 0.17 % and 0.006)
    assert np.std(first) == pytest.approx(0.01 * spacing, rel=0.01)
    assert np.std(first[:100]) == pytest.approx(np.std(first[-100:]), rel=0.2)  # stationary from pass 0
    lag1 = np.mean([np.corrcoef(first[:-1, j], first[1:, j])[0, 1] for j in range(9)])
    assert lag1 == pytest.approx(0.5, abs=0.02)
    independent = ball_slip_offsets_rad(0.01, 7, 9, 20000)
    assert abs(np.corrcoef(independent[:-1, 0], independent[1:, 0])[0, 1]) < 0.03
    # the first passes do not depend on how many passes are asked for (one fixed drawing order)
    assert np.array_equal(ball_slip_offsets_rad(0.01, 7, 9, 5), ball_slip_offsets_rad(0.01, 7, 9, 50)[:5])
    assert not np.any(ball_slip_offsets_rad(0.0, 7, 9, 5))


def test_slip_input_is_checked():
    with pytest.raises(CaseError, match=r"operating.slip_jitter: 0.3 is outside the allowed range \[0, 0.25\]"):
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
    # exp(-(n ω_o σ / ω_c)² / 2) of its periodic amplitude: 0.99 at f_o, 0.82 at 5 f_o for 2 %.
    case = builtin_case("single-defect")
    case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=2.1,
                                                                     sampling_rate_hz=25_600.0))
    orders = np.arange(1, 6)

    def lines(slipped_case):
        response = simulate(slipped_case)
        return line_amplitudes(response.ax_m_s2, response.sampling_rate_hz, case.outer_race_frequency_hz,
                               tuple(orders), case.simulation.transient_s).amplitudes

    periodic = lines(case)
    kept = np.mean([lines(with_slip(case, 0.02, seed)) / periodic for seed in (1, 2, 3)], axis=0)
    sigma_s = 0.02 * (2 * math.pi / 9) / case.cage_speed_rad_s
    expected = np.exp(-0.5 * (orders * 2 * math.pi * case.outer_race_frequency_hz * sigma_s) ** 2)
    # 3 seeds x ~215 impacts: the incoherent remainder scatters the mean by ~2.5 % at 5 f_o
    np.testing.assert_allclose(kept, expected, rtol=0.04)
    assert np.all(np.diff(kept) < 0)
