"""Band amplitudes around n f_o (cases.band_lines) and their use when random slip is on.

References: Parseval (a sinusoid's band amplitude is its amplitude), and the coherent share of a
harmonic under Gaussian timing jitter (tests/test_lumped_slip.py) for what slip does to a line.
"""

import dataclasses

import numpy as np
import pytest

from cases import builtin_case
from cases.band_lines import band_amplitudes, band_half_widths_hz
from cases.lines import line_amplitudes
from comparisons.agreement.crosscheck import evaluate
from lumped import simulate

RATE_HZ = 50_000.0
F_O_HZ = 107.3


def test_a_sinusoid_reads_its_amplitude_in_any_band():
    t_s = np.arange(int(1.0 * RATE_HZ)) / RATE_HZ
    signal = 0.7 * np.cos(2 * np.pi * F_O_HZ * t_s + 0.3) + 0.2 * np.cos(2 * np.pi * 3 * F_O_HZ * t_s)
    for jitter in (0.0, 0.01, 0.05):
        amplitudes = band_amplitudes(signal, RATE_HZ, F_O_HZ, (1, 2, 3), 0.1, jitter).amplitudes
        # Parseval with the main lobe inside the band; 1e-8 allows the window's side lobes (< -93 dB)
        np.testing.assert_allclose(amplitudes, [0.7, 0.0, 0.2], atol=1e-8)


def test_the_band_widens_with_the_order_and_the_jitter_but_never_below_the_main_lobe():
    widths = band_half_widths_hz(F_O_HZ, (1, 2, 3), 0.02, 2.0)
    np.testing.assert_allclose(widths, [3 * 0.02 * F_O_HZ * n for n in (1, 2, 3)])
    assert np.all(band_half_widths_hz(F_O_HZ, (1, 2, 3), 0.0, 2.0) == 2.0)  # 4 bins of 1/T = 0.5 Hz


def slipped(name, jitter, seed, duration_s=2.1):
    case = builtin_case(name)
    return dataclasses.replace(case, operating=dataclasses.replace(case.operating, slip_jitter=jitter),
                               simulation=dataclasses.replace(case.simulation, duration_s=duration_s, seed=seed))


def lines(case, band):
    response = simulate(case)
    estimate = band_amplitudes if band else line_amplitudes
    extra = (case.operating.slip_jitter,) if band else ()
    return estimate(response.ax_m_s2, response.sampling_rate_hz, case.outer_race_frequency_hz, (1, 2, 3),
                    case.simulation.transient_s, *extra).amplitudes


def test_one_defect_keeps_its_line_power_in_the_bands_while_the_exact_lines_fall():
    """1 % slip (interval jitter; σ_t = 0.71 % of T_o per ball): the coherent share at 3 f_o is
    exp(-(3 ω_o σ_t)²/2) = 0.99 in amplitude; the band powers stay within 5 % of the periodic line
    powers (measured: -0.2/-0.3/-1.0 %, seed 2 -0.1/-0.3/-0.8 %)."""
    periodic = lines(slipped("single-defect", 0.0, 0), band=False)
    case = slipped("single-defect", 0.01, 1)
    band, exact = lines(case, band=True), lines(case, band=False)
    np.testing.assert_allclose((band / periodic) ** 2, 1.0, atol=0.05)
    assert exact[2] < periodic[2] * 0.995


def test_two_defects_half_a_spacing_apart_lose_their_cancellation_under_slip():
    """The 2-defect case's f_o and 3 f_o lines are residues of two notches 20 deg apart (half a ball
    spacing) cancelling; slip breaks the cancellation, so these lines grow (measured with 1 % slip:
    band power +7.2 to +7.5 % at f_o and +31 to +33 % at 3 f_o over two seeds) while 2 f_o keeps its
    power (+1.0 to +1.1 %)."""
    periodic = lines(slipped("two-defects-20deg", 0.0, 0), band=False)
    band = lines(slipped("two-defects-20deg", 0.01, 1), band=True)
    ratio = (band / periodic) ** 2
    assert ratio[1] == pytest.approx(1.0, abs=0.05)
    assert ratio[2] > 1.2


def test_with_slip_the_cross_check_compares_band_amplitudes_and_keeps_the_exact_lines():
    case = slipped("single-defect", 0.01, 1, duration_s=0.6)
    check = evaluate(case, {"lumped": simulate(case)})
    source = check.processed[0]
    assert set(source.exact_lines) == {"x", "y"}
    assert not np.array_equal(source.lines["x"].amplitudes, source.exact_lines["x"].amplitudes)
    steady = slipped("single-defect", 0.0, 0, duration_s=0.6)
    periodic = evaluate(steady, {"lumped": simulate(steady)})
    assert periodic.processed[0].exact_lines == {}
