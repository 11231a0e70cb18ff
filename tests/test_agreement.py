"""comparisons: agreement metrics on synthetic signals with known lines."""

import numpy as np
import pytest

from cases import AgreementTolerances
from comparisons.agreement.metrics import agreement, all_passed
from comparisons.agreement.sources import Source, process_sources

F_O = 107.54
RATE = 50_000.0
HALF_WIDTH = 0.4 * F_O / 9


def lines_signal(amplitudes, rate=RATE, duration=0.4, frequency_scale=1.0, seed=0):
    t = np.arange(int(duration * rate)) / rate
    signal = sum(a * np.cos(2 * np.pi * (n + 1) * F_O * frequency_scale * t + 0.3 * n) for n, a in enumerate(amplitudes))
    resonance = 0.5 * np.sin(2 * np.pi * 2100.0 * t)  # off-line content that must not matter
    noise = 0.01 * np.random.default_rng(seed).standard_normal(len(t))
    return signal + resonance + noise


def source(name, amplitudes, rate=RATE, **kwargs):
    return Source(name, {"x": lines_signal(amplitudes, rate, **kwargs)}, rate, F_O, HALF_WIDTH)


def run(*sources, tolerances=AgreementTolerances()):
    return agreement("synthetic", process_sources(sources, tolerances.orders, 0.1), tolerances)


def failing(results):
    return [(r.metric, r.order) for r in results if r.passed is False]


def test_similar_signatures_pass_every_metric():
    results = run(source("a", [0.2, 1.0, 0.3]), source("b", [0.4, 2.2, 0.5]))
    assert all_passed(results), failing(results)
    ratio = [r.value for r in results if r.metric == "amplitude_ratio_db" and r.order == 2][0]
    assert ratio == pytest.approx(20 * np.log10(2.2), abs=0.01)


def test_identical_signal_as_two_sources_agrees_exactly():
    one = source("a", [0.2, 1.0, 0.3])
    results = run(one, Source("b", one.accelerations_m_s2, RATE, F_O, HALF_WIDTH))
    for result in results:
        if result.metric == "signature_difference":
            assert result.value == 0.0
        if result.metric == "amplitude_ratio_db":
            assert result.value == 0.0


def test_same_signal_at_two_rates_agrees_after_common_resampling():
    results = run(source("a", [0.2, 1.0, 0.3], rate=100_000.0), source("b", [0.2, 1.0, 0.3], rate=48_000.0, seed=1))
    ratios = [abs(r.value) for r in results if r.metric == "amplitude_ratio_db"]
    assert max(ratios) < 0.05  # dB: noise at 1 % of the smallest line, resampler ripple < 1e-3


def test_other_dominant_order_fails_and_is_named():
    results = run(source("a", [0.2, 1.0, 0.3]), source("b", [1.0, 0.2, 0.3]))
    assert ("dominant_order", None) in failing(results)
    assert ("signature_difference", 1) in failing(results) and ("signature_difference", 2) in failing(results)
    assert ("signature_difference", 3) not in failing(results)


def test_signature_tolerance_is_respected_both_ways():
    pair = (source("a", [0.2, 1.0, 0.3]), source("b", [0.6, 1.0, 0.3]))  # line 1 differs by 0.4
    assert ("signature_difference", 1) in failing(run(*pair))
    assert all_passed(run(*pair, tolerances=AgreementTolerances(signature_tolerance=0.45)))


def test_lines_away_from_n_fo_fail_the_peak_frequency_check():
    # A source running 2 % fast puts its lines 2.2, 4.3, 6.5 Hz away from n f_o.
    results = run(source("a", [0.2, 1.0, 0.3]), source("b", [0.2, 1.0, 0.3], frequency_scale=1.02))
    peak_failures = [(r.source, r.order) for r in results if r.metric == "peak_frequency_offset_hz" and r.passed is False]
    assert peak_failures == [("b", 1), ("b", 2), ("b", 3)]


def test_measured_source_is_allowed_its_slip():
    slipping = lines_signal([0.2, 1.0, 0.3], frequency_scale=1.005)
    measured = Source("measured", {"x": slipping}, RATE, F_O, HALF_WIDTH, measured=True)
    model = Source("model", {"x": lines_signal([0.2, 1.0, 0.3], frequency_scale=1.005)}, RATE, F_O, HALF_WIDTH)
    results = run(source("a", [0.2, 1.0, 0.3]), measured, model)
    peak_failures = [(r.source, r.order) for r in results if r.metric == "peak_frequency_offset_hz" and r.passed is False]
    # 0.5 % fast: 0.54, 1.08, 1.61 Hz off. A model is held to 1 Hz; a measured source gets 1 Hz + 1 % slip.
    assert peak_failures == [("model", 2), ("model", 3)]


def test_sources_on_nearly_equal_and_unrelated_rates_still_agree():
    # The multibody model samples at 1/dt with dt = T_o/930 (100.016 kHz): no exact ratio to 100 kHz
    # or 12 kHz exists, so each source is analysed at the exactly known rate it was brought to.
    multibody_rate = 930 * F_O
    results = run(source("a", [0.2, 1.0, 0.3], rate=100_000.0), source("b", [0.2, 1.0, 0.3], rate=multibody_rate, seed=1))
    assert max(abs(r.value) for r in results if r.metric == "amplitude_ratio_db") < 0.05
    results = run(source("a", [0.2, 1.0, 0.3], rate=12_000.0), source("b", [0.2, 1.0, 0.3], rate=multibody_rate, seed=1))
    assert max(abs(r.value) for r in results if r.metric == "amplitude_ratio_db") < 0.05


def test_measured_source_lines_are_taken_at_its_effective_fundamental():
    # A 10 s record slipping 0.3 %: held at the nominal f_o, the estimator would sit 3 bins off the
    # lines and read almost nothing; the harmonic-sum search finds them within one grid step.
    from comparisons.agreement.sources import effective_fundamental_hz

    rate = 12_000.0
    signal = lines_signal([0.2, 1.0, 0.3], rate=rate, duration=10.0, frequency_scale=1.003)
    found = effective_fundamental_hz(signal, rate, F_O, (1, 2, 3), 0.1)
    assert found == pytest.approx(1.003 * F_O, abs=0.02 * F_O / 200)
    measured = Source("measured", {"x": signal}, rate, F_O, HALF_WIDTH, measured=True)
    processed = process_sources([measured], (1, 2, 3), 0.1)[0]
    assert processed.lines["x"].amplitudes == pytest.approx([0.2, 1.0, 0.3], rel=0.02)
