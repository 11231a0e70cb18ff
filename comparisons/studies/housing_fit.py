"""Identify the housing's resonators from a healthy recording's spectrum and write the ``[housing]`` table.

``bearing-xcheck housing-fit RECORDING --out FILE [--band LOW,HIGH] [--resonators N]``. Output-only
identification (the force is not measured): a healthy bearing's excitation is taken as white over the
band, so the recording's power spectral density there is S_0 |H(f)|², H the sensor's accelerance of
the housing (``cases.housing.Housing.sensor_accelerance``, force along the load direction x). Fitted:
each resonator's frequency f_r and damping ratio ζ_r, and the level S_0, by least squares on the
spectrum in dB. Kept from Sawalhi and Randall 2008: the pedestal (6.638 kg, 1.51e7 N/m, 2210.7 N s/m).
Each resonator's mass is chosen, 0.1 kg, light against the pedestal: masses are not identifiable from an
output-only spectrum (a resonator's motion relative to the pedestal does not depend on its mass, only its
reaction does; fitted too, all three ran to their 0.01 kg bound, rms residual 2.38 dB on normal_0_97.mat,
2.46 dB at 0.1 kg, 3.08 dB at Sawalhi and Randall's 1 kg, where three of them load the pedestal).
The sensor and the resonators along 180 deg: CWRU's accelerometer sits at 12 o'clock, and 6 o'clock (the
load zone) is 0 deg in the frame of ``cases``.
The spectrum is Welch's (Hann windows of 1/12 s, half overlap) with a running median over 175 Hz,
which removes tonal lines (shaft harmonics, the drive's electrical lines) narrower than half that,
keeping the broadband resonances the impacts excite. The faulty recordings are not used.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from cases.atomic_io import write_text_atomic
from cases.errors import CaseError, SolverError
from cases.housing import Housing, Resonator, housing_toml, sawalhi_randall_housing

DEFAULT_BAND_HZ = (2000.0, 5500.0)
"""Around the fixed 2-5 kHz envelope band, below the 6 kHz Nyquist limit of the 12 kHz CWRU files."""
DEFAULT_RESONATORS = 3
MEDIAN_WIDTH_HZ = 175.0
SEGMENT_S = 1.0 / 12.0  # Welch windows: 11.7 Hz resolution at 48 kHz
MINIMUM_PEAK_SPACING_HZ = 200.0
SENSOR_ANGLE_DEG = 180.0  # CWRU: 12 o'clock, the load zone's 6 o'clock being 0 deg
RESONATOR_MASS_KG = 0.1  # light against the 6.638 kg pedestal (see the module docstring)
DAMPING_RANGE = (0.002, 0.3)


@dataclass(frozen=True)
class HousingFit:
    """The identified housing, the spectrum it was fitted to (band only) and the fit's rms residual (dB)."""

    housing: Housing
    band_hz: tuple[float, float]
    frequencies_hz: np.ndarray
    measured_db: np.ndarray
    model_db: np.ndarray
    source: str

    @property
    def residual_db(self) -> float:
        return float(np.sqrt(np.mean((self.model_db - self.measured_db) ** 2)))


def smoothed_spectrum(signal: np.ndarray, sampling_rate_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """(f, PSD) of Welch's estimate with a running median over ``MEDIAN_WIDTH_HZ`` (units of the signal² / Hz)."""
    from scipy.ndimage import median_filter
    from scipy.signal import welch

    segment = 2 ** int(round(math.log2(SEGMENT_S * sampling_rate_hz)))
    frequencies, density = welch(signal, sampling_rate_hz, nperseg=segment)
    width = max(3, int(round(MEDIAN_WIDTH_HZ / (frequencies[1] - frequencies[0]))) | 1)
    return frequencies, median_filter(density, width, mode="nearest")


def initial_peaks_hz(frequencies_hz: np.ndarray, density: np.ndarray, band_hz: tuple[float, float],
                     count: int) -> list[float]:
    """The ``count`` most prominent local maxima of the smoothed spectrum inside the band, at least
    ``MINIMUM_PEAK_SPACING_HZ`` apart."""
    from scipy.signal import find_peaks

    inside = np.flatnonzero((frequencies_hz >= band_hz[0]) & (frequencies_hz <= band_hz[1]))
    spacing = max(1, int(MINIMUM_PEAK_SPACING_HZ / (frequencies_hz[1] - frequencies_hz[0])))
    found, properties = find_peaks(10 * np.log10(density[inside]), distance=spacing, prominence=0.0)
    if len(found) == 0:
        raise CaseError(f"--band: the smoothed spectrum has no peak in {band_hz[0]:g}-{band_hz[1]:g} Hz; widen the band")
    if len(found) < count:
        raise CaseError(f"--resonators: {count} is outside the allowed range [1, {len(found)}] (the smoothed spectrum "
                        f"has {len(found)} peaks in {band_hz[0]:g}-{band_hz[1]:g} Hz)")
    best = found[np.argsort(properties["prominences"])[::-1][:count]]
    return sorted(float(frequencies_hz[inside][i]) for i in best)


def _housing(parameters: np.ndarray, count: int, sources: dict[str, str]) -> Housing:
    base = sawalhi_randall_housing(SENSOR_ANGLE_DEG)
    angle = math.radians(SENSOR_ANGLE_DEG)
    resonators = tuple(Resonator(float(math.exp(parameters[2 * r])), float(math.exp(parameters[2 * r + 1])),
                                 RESONATOR_MASS_KG, angle, sources) for r in range(count))
    return replace(base, resonators=resonators)


def fit_housing(signal: np.ndarray, sampling_rate_hz: float, band_hz: tuple[float, float] = DEFAULT_BAND_HZ,
                count: int = DEFAULT_RESONATORS, source: str = "the recording") -> HousingFit:
    """Fit ``count`` resonators (f_r, ζ_r) and a level to the smoothed spectrum of ``signal`` in ``band_hz``."""
    from scipy.optimize import least_squares

    low, high = band_hz
    if not 0.0 < low < high <= 0.5 * sampling_rate_hz:
        raise CaseError(f"--band: {low:g},{high:g} is outside the allowed range (0, {0.5 * sampling_rate_hz:g}] Hz "
                        f"(low < high, below the recording's Nyquist frequency)")
    frequencies, density = smoothed_spectrum(signal, sampling_rate_hz)
    inside = (frequencies >= low) & (frequencies <= high)
    measured_db = 10 * np.log10(density[inside])
    band_frequencies = frequencies[inside]
    keys = ("frequency_hz", "damping_ratio", "mass_kg", "angle_deg")
    fitted = (f"fitted to {source} (smoothed Welch PSD, {low:g}-{high:g} Hz, white force assumed, issue 18)")
    sources = {key: fitted for key in keys} | {"angle_deg": "chosen: along the sensor (CWRU 12 o'clock, 180 deg)",
                                              "mass_kg": "chosen: 0.1 kg, light against the pedestal (not identifiable here)"}

    def model_db(parameters: np.ndarray) -> np.ndarray:
        response = _housing(parameters, count, sources).sensor_accelerance(band_frequencies, 0.0)
        return 20 * np.log10(np.abs(response)) + parameters[-1]

    start = np.concatenate([[math.log(f), math.log(0.03)] for f in
                            initial_peaks_hz(frequencies, density, band_hz, count)] + [[0.0]])
    start[-1] = float(np.mean(measured_db - model_db(start)))
    lower = np.concatenate([[math.log(low), math.log(DAMPING_RANGE[0])]] * count + [[-np.inf]])
    upper = np.concatenate([[math.log(high), math.log(DAMPING_RANGE[1])]] * count + [[np.inf]])
    solution = least_squares(lambda p: model_db(p) - measured_db, start, bounds=(lower, upper), x_scale="jac")
    if not solution.success:
        raise SolverError(source, "housing-fit", 0.0, f"the least-squares fit did not converge ({solution.message})",
                          "try fewer --resonators or another --band")
    order = np.argsort(solution.x[:-1:2])
    parameters = np.concatenate([solution.x[2 * r: 2 * r + 2] for r in order] + [solution.x[-1:]])
    housing = _housing(parameters, count, sources)
    return HousingFit(housing, band_hz, band_frequencies, measured_db, model_db(parameters), source)


def _band(text: str) -> tuple[float, float]:
    try:
        low, high = (float(part) for part in text.split(","))
    except ValueError:
        raise CaseError(f"--band: {text!r} is not LOW,HIGH in Hz (e.g. 2000,5500)") from None
    return low, high


def _command_housing_fit(arguments: argparse.Namespace) -> int:
    from comparisons.recordings.readers import read_recording
    from comparisons.recordings.recording import RecordingOptions

    if not 1 <= arguments.resonators <= 8:
        raise CaseError(f"--resonators: {arguments.resonators} is outside the allowed range [1, 8]")
    recording = read_recording(arguments.recording, RecordingOptions(channel=arguments.channel))
    fit = fit_housing(recording.signal_m_s2, recording.sampling_rate_hz, _band(arguments.band), arguments.resonators,
                      f"{recording.source_path.name} channel {recording.channel}")
    header = (f"# [housing] identified by bearing-xcheck housing-fit from {fit.source}\n"
              f"# band {fit.band_hz[0]:g}-{fit.band_hz[1]:g} Hz, {len(fit.housing.resonators)} resonators, "
              f"rms residual {fit.residual_db:.2f} dB\n")
    path = write_text_atomic(Path(arguments.out), header + housing_toml(fit.housing))
    for resonator in fit.housing.resonators:
        print(f"resonator {resonator.frequency_hz:8.1f} Hz  ζ {resonator.damping_ratio:.4f}  {resonator.mass_kg:.3g} kg")
    print(f"rms residual {fit.residual_db:.2f} dB over {fit.band_hz[0]:g}-{fit.band_hz[1]:g} Hz; wrote {path}")
    return 0


def add_housing_fit_command(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Add ``housing-fit`` to the CLI's subcommands."""
    parser = subparsers.add_parser("housing-fit", help="identify the housing's resonators from a healthy recording "
                                                       "and write the [housing] table")
    parser.add_argument("recording", metavar="RECORDING", help="a healthy recording, e.g. CWRU normal_0_97.mat")
    parser.add_argument("--out", required=True, help="TOML file to write")
    parser.add_argument("--band", default=f"{DEFAULT_BAND_HZ[0]:g},{DEFAULT_BAND_HZ[1]:g}",
                        help="LOW,HIGH of the fitted band (Hz)")
    parser.add_argument("--resonators", type=int, default=DEFAULT_RESONATORS, help="number of resonators")
    parser.add_argument("--channel", default=None, help="CWRU channel DE, FE or BA (default DE)")
    parser.set_defaults(handler=_command_housing_fit)
    return parser
