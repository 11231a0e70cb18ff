"""Line families per defect part (issue 19): the lines measured at m x carrier + k x modulation,
their heights, the recording's carrier search, the family metrics, McFadden and Smith's load zone.

References: closed forms (sinusoids of known amplitude; the load zone's Fourier coefficients from
the Beta function at ε = 0.5 and ε = 1), and an impulse train amplitude-modulated by the load
zone (McFadden and Smith 1984), whose lines are the modulation's Fourier coefficients by the
convolution theorem. All CI, synthetic signals only: about 7 s of CPU together (5 s of it the noise test).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import gamma

from cases import CaseError, Pit, builtin_case
from comparisons.agreement.families import (
    SourceFamily,
    case_family,
    dominant_line,
    envelope_families,
    family_agreement,
)
from comparisons.agreement.load_zone import load_distribution, load_zone_sideband_ratios
from comparisons.agreement.sources import Source
from comparisons.signals.family_lines import Family, FamilyLines, amplitudes_at, family_lines
from comparisons.signals.spectra import amplitude_spectrum

RATE_HZ = 12_000.0
SHAFT_HZ = 29.95
INNER = Family("inner", 5.4152 * SHAFT_HZ, 5.4152 * SHAFT_HZ, SHAFT_HZ, (1, 2, 3), (-2, -1, 0, 1, 2))


def _time(seconds: float, rate_hz: float = RATE_HZ) -> np.ndarray:
    return np.arange(round(seconds * rate_hz)) / rate_hz


def test_the_case_family_is_the_kinematics_of_its_part():
    """cwru-ir007's family: BPFI 5.4152 f_r (the CWRU ratio at 0 deg, rel 1e-4: the data set quotes 5 digits),
    sidebands at f_r; cwru-b007's 2 BSF 4.7135 f_r with FTF 0.39828 f_r; an outer case has no sidebands."""
    inner = case_family(builtin_case("cwru-ir007"))
    shaft_hz = builtin_case("cwru-ir007").operating.shaft_speed_hz
    assert inner.carrier_hz / shaft_hz == pytest.approx(5.4152, rel=1e-4)
    assert inner.modulation_hz == pytest.approx(shaft_hz, rel=1e-12)
    assert inner.label((2, -1)) == "2 BPFI - f_r" and inner.label((1, 2)) == "BPFI + 2 f_r"
    ball = case_family(builtin_case("cwru-b007"))
    ball_shaft_hz = builtin_case("cwru-b007").operating.shaft_speed_hz
    assert ball.carrier_hz / ball_shaft_hz == pytest.approx(4.7135, rel=1e-4)
    assert ball.modulation_hz / ball_shaft_hz == pytest.approx(0.39828, rel=1e-4)
    assert [ball.label(line) for line in ((1, 0), (2, -1), (3, 2))] == ["2 BSF", "4 BSF - FTF", "6 BSF + 2 FTF"]
    outer = case_family(builtin_case("cwru-or007-6"))
    assert outer.sidebands == (0,) and outer.carrier_hz == pytest.approx(builtin_case("cwru-or007-6").outer_race_frequency_hz)
    mixed = builtin_case("healthy").with_defects((Pit(0.0, 2e-4, 1e-4), Pit(0.0, 2e-4, 1e-4, part="inner")))
    with pytest.raises(CaseError, match=r"defects: a line family needs defects on one part; .* \['inner', 'outer'\]"):
        case_family(mixed)


def test_sinusoids_at_the_family_lines_are_measured_apart_beside_a_strong_line_off_the_family():
    """Each line of the inner family at its own amplitude (0.1-1.5), plus a line 100 x larger at f_o
    (107.4 Hz, 5.1 Hz = 9.6 bins from BPFI - 2 f_r over the 1.9 s window): that nearest line is back within
    6e-4 (measured 2.9e-4, i.e. -110 dB of the strong line, inside the window's < -93 dB), every other within
    2e-5 (measured 7.6e-6, 25 Hz away and more)."""
    t = _time(2.0)
    amplitudes = np.linspace(0.1, 1.5, len(INNER.lines))
    signal = 100.0 * np.cos(2 * math.pi * 3.5848 * SHAFT_HZ * t)
    for amplitude, frequency in zip(amplitudes, INNER.frequencies_hz()):
        signal += amplitude * np.cos(2 * math.pi * frequency * t + 0.3)
    found = family_lines(signal, RATE_HZ, INNER, start_s=0.1)
    errors = np.abs(found.amplitudes - amplitudes)
    nearest = INNER.lines.index((1, -2))
    assert errors[nearest] < 6e-4
    assert np.max(np.delete(errors, nearest)) < 2e-5
    assert found.window_s == pytest.approx((len(t) - 1) / RATE_HZ - 0.1, rel=1e-12)  # the whole record after start_s
    assert found.sideband_ratio((2, 1)) == pytest.approx(amplitudes[8] / amplitudes[7], rel=1e-6)


def test_a_window_too_short_to_hold_the_sidebands_apart_is_refused():
    """The ball family's sidebands are FTF (11.9 Hz) apart: 4.5 bins need 0.38 s; 0.3 s is refused."""
    ball = Family("ball", 141.1, 141.1, 11.93, (1, 2, 3), (-1, 0, 1))
    with pytest.raises(CaseError, match=r"signal: its 0.3 s after the start-up hold the ball family's closest lines "
                                        r"\(11.93 Hz apart\) within one window lobe; at least 0.3772 s are needed"):
        family_lines(np.ones(round(0.4 * RATE_HZ) + 1), RATE_HZ, ball, start_s=0.1)


def test_noise_alone_reads_about_one_over_its_local_median_and_a_few_after_the_carrier_search():
    """White noise at 12 kHz: at fixed family lines (10 s, seeds 0-7) the heights have a median of 1.11
    (measured over 120; the Nuttall coefficient's noise bandwidth over the Hann spectrum's, sqrt(2.0 / 1.5)
    = 1.16, times a Rayleigh median's spread) and a largest of 3.5; through the envelope with the
    recording's carrier search (the best of 201 carriers within 1 %; 4 s, seeds 0-5) the three carriers
    read a median of 2.0 and at most 3.1 (measured over 18; 2.3 and 4.9 over 10 s and seeds 0-7). So a
    recording's carrier at 2-5 x its local median is what noise alone gives: what the report says of the
    ball recordings rests on this. About 5 s."""
    fixed = np.concatenate([family_lines(_noise(seed, 10.0), RATE_HZ, INNER, 0.1).heights for seed in range(8)])
    assert np.median(fixed) == pytest.approx(1.11, abs=0.15)  # a Rayleigh ratio's median over 120 samples: +-0.1
    assert fixed.max() < 5.0
    searched = np.array([envelope_families([Source("measured", {"x": _noise(seed, 4.0)}, RATE_HZ, INNER.carrier_hz, 1.0,
                                                   True)], INNER, "x", 0.1)[0].lines.height((m, 0))
                         for seed in range(6) for m in (1, 2, 3)])
    assert np.median(searched) == pytest.approx(2.0, abs=0.6)  # 18 samples spread over 0.2-3.1
    assert 2.0 < searched.max() < 7.0


def _noise(seed: int, seconds: float) -> np.ndarray:
    return np.random.default_rng(seed).normal(size=round(seconds * RATE_HZ))


def _modulated_impulses(seconds: float, bpfi_hz: float, epsilon: float, rate_hz: float = 50_000.0,
                        pulse_s: float = 5e-5) -> np.ndarray:
    """McFadden and Smith's inner-race signal: a Gaussian pulse (σ = ``pulse_s``) at every ball meeting
    t_n = n / BPFI, scaled by the load q(θ) where the defect then is, θ = 2π f_r t_n."""
    t = _time(seconds, rate_hz)
    signal = np.zeros_like(t)
    for t_n in np.arange(0.0, seconds, 1.0 / bpfi_hz):
        load = float(load_distribution(np.array(2 * math.pi * SHAFT_HZ * t_n), epsilon))
        if load > 0.0:
            near = slice(max(0, int((t_n - 8 * pulse_s) * rate_hz)), int((t_n + 8 * pulse_s) * rate_hz) + 1)
            signal[near] += load * np.exp(-0.5 * ((t[near] - t_n) / pulse_s) ** 2)
    return signal


@pytest.mark.parametrize("epsilon", [0.5, 1.0])
def test_the_load_zone_sidebands_match_the_beta_function_and_an_impulse_train_through_the_family(epsilon):
    """|Q_k| / Q_0 of q = (1 - (1 - cos θ) / 2ε)^1.5: at ε = 0.5, q = cos^1.5 θ on ±90 deg and the
    ratios are B-function quotients (0.8225, 3/7); at ε = 1, q = cos^3(θ/2) and they are 3/5, 3/35.
    Quadrature held at 1e-9 (measured 2e-13). Through ``family_lines``, an impulse train modulated by q
    (5 s at 50 kHz) shows them at every m BPFI ± k f_r within 1e-5 (measured 1.2e-6 at ε = 0.5, 4e-9 at
    ε = 1; the Gaussian pulse's own spectrum, exp(-(2π f σ)²/2), 1.4 % lower at 3 BPFI + 2 f_r than at
    BPFI - 2 f_r, is divided out)."""
    integral = {p: math.sqrt(math.pi) * gamma((p + 1) / 2) / gamma(p / 2 + 1) for p in (1.5, 2.5, 3.5)}
    closed = {0.5: {1: integral[2.5] / integral[1.5], 2: (2 * integral[3.5] - integral[1.5]) / integral[1.5]},
              1.0: {1: 3 / 5, 2: 3 / 35}}[epsilon]
    predicted = load_zone_sideband_ratios(epsilon, (1, 2))
    assert predicted == pytest.approx(closed, rel=1e-9)
    signal = _modulated_impulses(5.0, INNER.carrier_hz, epsilon)
    found = family_lines(signal, 50_000.0, INNER, start_s=0.1)
    pulse = np.exp(-0.5 * (2 * math.pi * INNER.frequencies_hz() * 5e-5) ** 2)
    corrected = found.amplitudes / pulse
    for index, (order, sideband) in enumerate(INNER.lines):
        carrier = corrected[INNER.lines.index((order, 0))]
        expected = 1.0 if sideband == 0 else predicted[abs(sideband)]
        assert corrected[index] / carrier == pytest.approx(expected, abs=1e-5)


def _am_source(name: str, carrier_hz: float, ratios: dict[int, float], measured: bool, seconds: float = 3.0,
               seed: int | None = None) -> Source:
    """A 3.5 kHz tone amplitude-modulated by carrier lines and their f_r sidebands (in ``ratios``):
    its 2-5 kHz envelope is that modulation."""
    t = _time(seconds)
    modulation = np.full_like(t, 6.0)  # above the lines' sum (5.1): the envelope is the modulation, not rectified
    for order in (1, 2, 3):
        for sideband in (-2, -1, 0, 1, 2):
            frequency = order * carrier_hz + sideband * SHAFT_HZ
            modulation += ratios.get(abs(sideband), 1.0) / order * np.cos(2 * math.pi * frequency * t)
    signal = modulation * np.cos(2 * math.pi * 3500.0 * t)
    if seed is not None:
        signal = signal + 0.1 * np.random.default_rng(seed).normal(size=len(t))
    return Source(name, {"x": signal}, RATE_HZ, carrier_hz, 1.0, measured)


def test_the_recording_carrier_is_searched_and_the_model_taken_at_its_kinematics():
    """A recording whose lines sit 0.3 % above the kinematic BPFI (as CWRU's sit 0.2-0.3 % below) is
    found there within the search grid's 0.01 % step, and its sideband ratios read back within 3 %
    (measured 0.6 % and 1.2 % for the two held; up to 2.3 % on any sideband over seeds 1-8: white noise
    of 0.1 rms in the raw signal); the model is taken at its own."""
    shifted = INNER.carrier_hz * 1.003
    sources = [_am_source("measured", shifted, {1: 0.3, 2: 0.6}, True, seed=1),
               _am_source("model", INNER.carrier_hz, {1: 0.3, 2: 0.6}, False)]
    recording, model = envelope_families(sources, INNER, "x", 0.1)
    assert recording.searched_carrier_hz == pytest.approx(shifted, rel=1e-4)
    assert recording.lines.family.carrier_hz == recording.searched_carrier_hz
    assert model.lines.family.carrier_hz == INNER.carrier_hz
    assert model.searched_carrier_hz == pytest.approx(INNER.carrier_hz, rel=1e-4)
    assert recording.lines.sideband_ratio((1, -1)) == pytest.approx(0.3, rel=0.03)
    assert recording.lines.sideband_ratio((2, 2)) == pytest.approx(0.6, rel=0.03)
    assert dominant_line(recording.lines) == (1, 0)


def _family_of(name: str, amplitudes: np.ndarray, carrier_hz: float = INNER.carrier_hz) -> SourceFamily:
    return SourceFamily(name, name == "measured", FamilyLines(INNER, amplitudes, amplitudes, 1.0), carrier_hz,
                        amplitude_spectrum(np.zeros(16), 16.0))


def test_the_family_metrics_pass_and_fail_where_they_should():
    """Identical families pass every metric; a model with every sideband 2.2 x stronger fails exactly the
    12 sideband factors (2.2 > 2) and the signatures that moved by more than 0.25, and keeps the dominant
    line; a BPFI 0.6 % off fails the carrier offset (0.5 %) alone; a model whose 2 BPFI leads fails the
    dominant line, then BPFI's signature first."""
    base = np.array([0.4 if k else 1.0 for _, k in INNER.lines]) / np.repeat([1.0, 2.0, 3.0], 5)
    recording = _family_of("measured", base)
    same = family_agreement("c", recording, _family_of("model", 3.0 * base), 0.25)
    assert all(m.passed for m in same)
    assert {m.metric for m in same} == {"family_dominant_line", "family_signature_difference", "sideband_ratio_factor",
                                        "carrier_offset"}
    louder = np.where([k != 0 for _, k in INNER.lines], 2.2 * base, base)
    failing = [m for m in family_agreement("c", recording, _family_of("model", louder), 0.25) if not m.passed]
    assert {m.metric for m in failing} == {"sideband_ratio_factor", "family_signature_difference"}
    assert sum(m.metric == "sideband_ratio_factor" for m in failing) == 12
    assert all(m.value == pytest.approx(2.2) for m in failing if m.metric == "sideband_ratio_factor")
    off = family_agreement("c", recording, _family_of("model", base, INNER.carrier_hz * 1.006), 0.25)
    assert [m.line for m in off if not m.passed] == ["BPFI"] and off[-1].value == pytest.approx(0.006, rel=1e-9)
    second = base.copy()
    second[INNER.lines.index((2, 0))] = 2.0
    metrics = family_agreement("c", recording, _family_of("model", second), 0.25)
    assert [(m.metric, m.line) for m in metrics if not m.passed][:2] == [("family_dominant_line", None),
                                                                         ("family_signature_difference", "BPFI")]
    assert "c | model vs measured | family | family_dominant_line = 7 (reference 2): FAIL" == metrics[0].describe()


def test_amplitudes_at_is_exact_off_the_bins():
    """A line between the bins of the record (10.037 Hz over 1.9 s) reads its amplitude within 3e-7 (measured 8.9e-8:
    the leakage of its own negative-frequency image, 38 bins away)."""
    t = _time(2.0, 1000.0)
    found, _ = amplitudes_at(0.7 * np.sin(2 * math.pi * 10.037 * t), 1000.0, [10.037], start_s=0.1)
    assert found[0] == pytest.approx(0.7, rel=3e-7)
