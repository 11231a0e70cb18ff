"""Every source (a model's Response or a measured recording) through one identical pipeline.

Same anti-aliased uniform resampling to a common rate, same transient cut, same whole-period
line estimator, same peak search; for comparisons against a measured recording, the same
envelope (band-pass, then magnitude of the analytic signal) for every source.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np

from cases.agreement import AgreementTolerances
from cases.band_lines import band_amplitudes
from cases.case import Case
from cases.errors import CaseError
from cases.kinematics import outer_race_frequency_hz
from cases.lines import LineAmplitudes, line_amplitudes
from cases.response import SENSOR, SHAFT, Response
from cases.signal_checks import first_sample_at
from comparisons.recordings.measured import MeasuredRecording
from comparisons.signals.kurtogram import envelope_band_from_kurtogram
from comparisons.signals.spectra import (
    Spectrum,
    amplitude_spectrum,
    envelope_signal,
    peak_frequencies_hz,
    resample_near,
)

PEAK_SEARCH_FRACTION_OF_CAGE = 0.4  # a line's peak is searched within ± 0.4 x the cage frequency of n f_o,
# which keeps the cage-rate sidebands (n f_o ± f_c) of a measured spectrum out of the search


EnvelopeBand = tuple[float, float] | Literal["auto"]
"""A fixed envelope band (low, high) in Hz, or ``"auto"`` (fast kurtogram per source)."""
MEASURED_SLIP_FRACTION = AgreementTolerances.measured_slip_fraction  # a measured f_o is searched within it
SLIP_SEARCH_POINTS = 201


def effective_fundamental_hz(
    signal: np.ndarray,
    sampling_rate_hz: float,
    nominal_hz: float,
    orders: Sequence[int],
    start_s: float,
    slip_fraction: float = MEASURED_SLIP_FRACTION,
) -> float:
    """The fundamental near ``nominal_hz`` whose lines n f carry the most power (harmonic sum).

    Real balls slip: the CWRU lines sit ~0.3 % above the pure-rolling f_o, which over a 10 s
    record is several resolution bins, so an estimator held at the nominal f_o would miss them.
    The search covers ± ``slip_fraction`` on a grid of 201 points (spacing << 1/record length
    for records up to ~50 s at 1 % slip), then returns the best grid point.
    """
    candidates = nominal_hz * (1.0 + np.linspace(-slip_fraction, slip_fraction, SLIP_SEARCH_POINTS))
    power = [np.sum(line_amplitudes(signal, sampling_rate_hz, f, orders, start_s).amplitudes ** 2) for f in candidates]
    return float(candidates[int(np.argmax(power))])


def peak_search_half_width_hz(case: Case, fundamental_hz: float) -> float:
    """± search width around n f_o (Hz): 0.4 f_c = 0.4 f_o / Z."""
    return PEAK_SEARCH_FRACTION_OF_CAGE * fundamental_hz / case.geometry.ball_count


@dataclass(frozen=True)
class Source:
    """Accelerations (m/s², by direction 'x'/'y') of one source with its own f_o and rate."""

    name: str
    accelerations_m_s2: dict[str, np.ndarray]
    sampling_rate_hz: float
    fundamental_hz: float
    peak_half_width_hz: float
    measured: bool = False


@dataclass(frozen=True)
class ProcessedSource:
    """What the comparison reads of a source: lines, peak frequencies and display spectra.

    ``fundamental_hz``: per direction, the f_o its lines were taken at; ``nominal_fundamental_hz``:
    the kinematic f_o (pure rolling) of the source.
    """

    name: str
    mode: str
    lines: dict[str, LineAmplitudes]
    peak_frequencies_hz: dict[str, np.ndarray]
    spectra: dict[str, Spectrum]
    measured: bool
    fundamental_hz: dict[str, float]
    nominal_fundamental_hz: float
    envelope_band_hz: dict[str, tuple[float, float]] = field(default_factory=dict)
    exact_lines: dict[str, LineAmplitudes] = field(default_factory=dict)


def source_from_response(response: Response, case: Case) -> Source:
    """A model's shaft-centre accelerations along x and y."""
    return Source(
        response.model,
        {"x": response.ax_m_s2, "y": response.ay_m_s2},
        response.sampling_rate_hz,
        case.outer_race_frequency_hz,
        peak_search_half_width_hz(case, case.outer_race_frequency_hz),
    )


def source_from_channel(response: Response, case: Case, channel: str = SHAFT) -> Source:
    """A model on one named channel: ``shaft`` (:func:`source_from_response`, directions x and y) or a further
    channel of the response (``sensor``: the housing's accelerometer along its own angle), keyed by its name,
    its one direction. CaseError naming the channel and the response's channels if it has none of that name."""
    if channel == SHAFT:
        return source_from_response(response, case)
    if channel not in response.channels:
        raise CaseError(f"channel: {channel!r} is not a channel of {response.model} on case {case.name}; it has "
                        f"{list(response.channel_names)}" + (" (the case has no [housing])" if case.housing is None else ""))
    return replace(source_from_response(response, case), accelerations_m_s2={channel: response.channels[channel]})


def recording_channel(response: Response) -> str:
    """The channel a model is set against a recording on: ``sensor`` when it has one (a case with a housing,
    issue 18), else ``shaft``."""
    return SENSOR if SENSOR in response.channels else SHAFT


def source_for_recording(response: Response, case: Case, direction: str) -> Source:
    """A model as it is set against a recording along ``direction``: on :func:`recording_channel`, the
    sensor's signal keyed by the recording's direction, else the shaft centre (:func:`source_from_response`)."""
    source = source_from_response(response, case)
    if recording_channel(response) == SHAFT:
        return source
    return replace(source, accelerations_m_s2={direction: response.channels[SENSOR]})


def source_from_measured(recording: MeasuredRecording, case: Case) -> Source:
    """A recording as a source along its model direction (``recording.direction``, default x);
    f_o from its own shaft speed and the case's geometry at the case's (loaded) contact angle.

    The CWRU drive-end accelerometer sits at 12 o'clock on a rig loaded by gravity, i.e. along
    the load direction, which is x in the frame of ``cases``.
    """
    direction = recording.direction
    f_o = outer_race_frequency_hz(case.geometry, recording.shaft_speed_rpm / 60.0, case.contact_angle_rad)
    return Source(
        "measured",
        {direction: recording.signal_m_s2},
        recording.sampling_rate_hz,
        f_o,
        peak_search_half_width_hz(case, f_o),
        measured=True,
    )


def common_rate_hz(sources: Sequence[Source]) -> float:
    """The slowest source's rate: every source is resampled (anti-aliased) down to it, or to
    within 0.1 % of it (see :func:`comparisons.spectra.resample_near`)."""
    return min(source.sampling_rate_hz for source in sources)


def process_source(
    source: Source,
    rate_hz: float,
    orders: Sequence[int],
    start_s: float,
    envelope_band_hz: EnvelopeBand | None = None,
    slip_fraction: float = MEASURED_SLIP_FRACTION,
    slip_jitter: float = 0.0,
) -> ProcessedSource:
    """Resample, cut, optionally envelope, and measure the lines of one source.

    ``envelope_band_hz``: ``None`` (the acceleration itself), a band (low, high) in Hz, or
    ``"auto"``: the band of largest spectral kurtosis of this source's own signal after the
    transient (fast kurtogram, Antoni 2007), no narrower than the highest line searched.
    A model's lines are taken at its kinematic f_o; a measured source's at its effective f_o
    (:func:`effective_fundamental_hz`). Peaks are searched around n x the kinematic f_o.
    With random slip (``slip_jitter`` > 0) the lines compared are band amplitudes around n f_o
    (:func:`cases.band_lines.band_amplitudes`); the exact lines are kept in ``exact_lines``.
    """
    lines: dict[str, LineAmplitudes] = {}
    exact_lines: dict[str, LineAmplitudes] = {}
    peaks: dict[str, np.ndarray] = {}
    spectra: dict[str, Spectrum] = {}
    fundamentals: dict[str, float] = {}
    bands: dict[str, tuple[float, float]] = {}
    for direction, acceleration in source.accelerations_m_s2.items():
        signal, own_rate_hz = resample_near(acceleration, source.sampling_rate_hz, rate_hz)
        if envelope_band_hz is not None:
            band_hz = envelope_band_hz
            if band_hz == "auto":
                highest_hz = max(orders) * source.fundamental_hz * (1.0 + slip_fraction)
                _, band_hz = envelope_band_from_kurtogram(signal[first_sample_at(start_s, own_rate_hz):], own_rate_hz, highest_hz)
            bands[direction] = (float(band_hz[0]), float(band_hz[1]))
            signal = envelope_signal(signal, own_rate_hz, band_hz)
            signal = signal - signal.mean()
        fundamental_hz = source.fundamental_hz
        if source.measured:
            fundamental_hz = effective_fundamental_hz(signal, own_rate_hz, fundamental_hz, orders, start_s, slip_fraction)
        fundamentals[direction] = fundamental_hz
        exact_lines[direction] = line_amplitudes(signal, own_rate_hz, fundamental_hz, orders, start_s)
        lines[direction] = (band_amplitudes(signal, own_rate_hz, fundamental_hz, orders, start_s, slip_jitter)
                            if slip_jitter > 0.0 else exact_lines[direction])
        peaks[direction] = peak_frequencies_hz(signal, own_rate_hz, [n * source.fundamental_hz for n in orders],
                                               source.peak_half_width_hz, start_s)
        spectra[direction] = amplitude_spectrum(signal, own_rate_hz, start_s)
    mode = "envelope" if envelope_band_hz is not None else "acceleration"
    return ProcessedSource(
        source.name, mode, lines, peaks, spectra, source.measured, fundamentals, source.fundamental_hz, bands,
        exact_lines if slip_jitter > 0.0 else {},
    )


def process_sources(
    sources: Sequence[Source],
    orders: Sequence[int],
    start_s: float,
    envelope_band_hz: EnvelopeBand | None = None,
    slip_fraction: float = MEASURED_SLIP_FRACTION,
    slip_jitter: float = 0.0,
) -> list[ProcessedSource]:
    """All sources through the identical pipeline at their common rate; a measured source's f_o is
    searched within ± ``slip_fraction``."""
    rate_hz = common_rate_hz(sources)
    return [process_source(source, rate_hz, orders, start_s, envelope_band_hz, slip_fraction, slip_jitter)
            for source in sources]
