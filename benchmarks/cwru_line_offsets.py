"""Why the CWRU envelope lines sit above n x 3.5848 x the file's speed: the numbers, per file.

    .venv/bin/python benchmarks/cwru_line_offsets.py [--data ../shared/data/cwru] [--smoke]

Per file (DE channel): the shaft speed the spectrum shows (the f_r line of the raw and of the
2-5 kHz envelope spectrum, and f_r from its 2nd and 3rd harmonics) against the file's rpm; the
120 Hz mains line (the sampling clock); the envelope peaks at n f_o, n = 1..5, as offsets from
n x 3.5848 x f_r(file) and as offset / n (equal for all n if the ratio is off, growing only at
3 f_o if the peak picking were); the envelope line near 12 Hz against the two things it could
be, the cage rate f_o / Z and the difference 4 f_r - f_o (in three of the five faulty files it
sits within 0.005 Hz of the latter and 0.03-0.23 Hz from the former: no independent measure of
the cage speed); the ratio
f_o / f_r and the contact angle it implies through f_o / f_r = (Z/2)(1 - (d/D) cos α). Peak
frequencies: comparisons.signals.spectra.peak_frequency_hz (Hann, 16 x zero padding, parabola
on log magnitudes). ``--smoke``: the first 2 s of the first file (the CI smoke test: the script runs to its end).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from cases.builtin import cwru_data_dir
from comparisons.recordings.measured import load_measured
from comparisons.signals.spectra import (
    DEFAULT_ENVELOPE_BAND_HZ,
    amplitude_spectrum,
    envelope_signal,
    peak_frequency_hz,
)

BALLS = 9
BALL_DIAMETER_MM = 7.94
PITCH_DIAMETER_MM = 39.04
PUBLISHED_RATIO = 3.5848
BAND_HZ = DEFAULT_ENVELOPE_BAND_HZ
SMOKE_SECONDS = 2.0


def contact_angle_deg(ratio: float) -> float:
    """α from f_o / f_r = (Z/2)(1 - (d/D) cos α)."""
    cosine = (1.0 - ratio / (BALLS / 2.0)) * PITCH_DIAMETER_MM / BALL_DIAMETER_MM
    return math.degrees(math.acos(min(cosine, 1.0)))


def height(spectrum, frequency_hz: float, half_width_hz: float = 0.5) -> float:
    """Largest bin within ± half_width_hz over the median of ± 10 Hz around it."""
    near = spectrum.band(frequency_hz - half_width_hz, frequency_hz + half_width_hz).amplitudes.max()
    return float(near / np.median(spectrum.band(frequency_hz - 10.0, frequency_hz + 10.0).amplitudes))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=None,
                        help="folder of the .mat files (default: cases.builtin.cwru_data_dir(), $BEARING_XCHECK_CWRU_DIR)")
    parser.add_argument("--smoke", action="store_true", help="tiny size for the CI smoke test")
    arguments = parser.parse_args()
    for path in sorted((arguments.data or cwru_data_dir()).glob("*.mat"))[: 1 if arguments.smoke else None]:
        recording = load_measured(path)
        signal, rate_hz, file_hz = recording.signal_m_s2, recording.sampling_rate_hz, recording.shaft_speed_hz
        if arguments.smoke:
            signal = signal[: round(SMOKE_SECONDS * rate_hz)]
        envelope = envelope_signal(signal, rate_hz, BAND_HZ)
        envelope = envelope - envelope.mean()
        raw_hz = [peak_frequency_hz(signal, rate_hz, k * file_hz, 0.3) / k for k in (1, 2, 3)]
        envelope_shaft_hz = peak_frequency_hz(envelope, rate_hz, file_hz, 0.3)
        mains_hz = peak_frequency_hz(signal, rate_hz, 120.0, 0.3)
        nominal_hz = PUBLISHED_RATIO * file_hz
        lines_hz = [peak_frequency_hz(envelope, rate_hz, n * nominal_hz, 3.0) for n in range(1, 6)]
        f_o_hz = lines_hz[2] / 3.0
        envelope_spectrum = amplitude_spectrum(envelope, rate_hz)
        cage_hz = peak_frequency_hz(envelope, rate_hz, f_o_hz / BALLS, 0.3)
        measured_shaft_hz = float(np.mean([*raw_hz, envelope_shaft_hz]))
        print(f"{path.name}: {len(signal) / rate_hz:.2f} s at {rate_hz:g} Hz (resolution {rate_hz / len(signal):.3f} Hz)")
        print(f"  f_r: file {file_hz:.4f} Hz ({recording.shaft_speed_rpm:g} rpm, ±{0.5 / 60:.4f} Hz by rounding to 1 rpm); "
              f"raw spectrum f_r, 2f_r/2, 3f_r/3 = {', '.join(f'{f:.4f}' for f in raw_hz)}; envelope f_r {envelope_shaft_hz:.4f} "
              f"(height {height(envelope_spectrum, file_hz):.0f}); mean {measured_shaft_hz:.4f} Hz = "
              f"{100 * (measured_shaft_hz / file_hz - 1):+.3f} % of the file's")
        print(f"  mains 120 Hz line at {mains_hz:.3f} Hz ({100 * (mains_hz / 120 - 1):+.3f} %)")
        print("  n f_o offsets from n x 3.5848 x f_r(file) (Hz): "
              + ", ".join(f"{f - n * nominal_hz:+.3f}" for n, f in enumerate(lines_hz, 1))
              + "; offset / n: " + ", ".join(f"{(f - n * nominal_hz) / n:+.4f}" for n, f in enumerate(lines_hz, 1)))
        print(f"  line near 12 Hz at {cage_hz:.4f} Hz (height {height(envelope_spectrum, cage_hz, 0.1):.0f}): "
              f"f_o/Z = {f_o_hz / BALLS:.4f}, 4 f_r - f_o = {4 * measured_shaft_hz - f_o_hz:.4f} Hz")
        print(f"  f_o/f_r(file) = {f_o_hz / file_hz:.4f}, f_o/f_r(spectrum) = {f_o_hz / measured_shaft_hz:.4f} "
              f"(published {PUBLISHED_RATIO}: {100 * (f_o_hz / file_hz / PUBLISHED_RATIO - 1):+.3f} %); "
              f"contact angle {contact_angle_deg(f_o_hz / file_hz):.1f} deg (file speed), "
              f"{contact_angle_deg(f_o_hz / measured_shaft_hz):.1f} deg (spectrum speed)")


if __name__ == "__main__":
    main()
