"""The fast kurtogram's band against the fixed 2-5 kHz envelope band on every CWRU file (DE channel).

    .venv/bin/python benchmarks/cwru_kurtogram.py [--data ../shared/data/cwru] [--smoke]

For each file: the kurtogram (comparisons.signals.kurtogram.envelope_band_from_kurtogram: levels
down to the narrowest band still wider than 3 f_o, so that the envelope can carry the 3rd line),
the chosen band, and the envelope line height at n f_o
(n = 1, 2, 3) in both bands. Line height as in tests/test_measured.py: the envelope spectrum's
peak within ± 3 Hz of n x 3.5848 x the file's speed over the median of the spectrum over
10-1000 Hz. The envelope is the project's (comparisons.signals.spectra.envelope_signal: 4th-order
Butterworth band-pass, zero phase, magnitude of the analytic signal), in the chosen band pulled
1 % of its width away from 0 Hz and Nyquist, as that band-pass needs. The last column tries every
band of the tree and names the one with the highest local f_o line (a choice that knows f_o):
how far the kurtosis choice is from the best the tree offers. About 2.5 min on one core.
``--smoke``: the first file's first second (the CI smoke test: the script runs to its end).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from cases.builtin import cwru_data_dir
from comparisons.recordings.measured import load_measured
from comparisons.signals.kurtogram import band_edges_hz, envelope_band_from_kurtogram, spectral_kurtosis
from comparisons.signals.spectra import DEFAULT_ENVELOPE_BAND_HZ, band_analytic_signal, envelope_spectrum

OUTER_RACE_RATIO = 3.5848
FIXED_BAND_HZ = DEFAULT_ENVELOPE_BAND_HZ
SMOKE_SECONDS = 1.0
ORDERS = (1, 2, 3)
SEARCH_HALF_WIDTH_HZ = 3.0
REFERENCE_BAND_HZ = (10.0, 1000.0)
LOCAL_HALF_WIDTH_HZ = 20.0


def line_heights(
    signal: np.ndarray, rate_hz: float, band_hz: tuple[float, float], f_o_hz: float
) -> tuple[list[float], list[float]]:
    """Peak near n f_o over the median of 10-1000 Hz (the project's), and over the local median
    of n f_o ± 20 Hz outside the ± 3 Hz search window (not biased by the band's width: the
    envelope of a band B wide holds little above B, so a narrow band has a low 10-1000 Hz median)."""
    spectrum = envelope_spectrum(signal, rate_hz, band_hz=band_hz)
    median = float(np.median(spectrum.band(*REFERENCE_BAND_HZ).amplitudes))
    global_heights, local_heights = [], []
    for order in ORDERS:
        centre_hz = order * f_o_hz
        peak = float(spectrum.band(centre_hz - SEARCH_HALF_WIDTH_HZ, centre_hz + SEARCH_HALF_WIDTH_HZ).amplitudes.max())
        around = spectrum.band(centre_hz - LOCAL_HALF_WIDTH_HZ, centre_hz + LOCAL_HALF_WIDTH_HZ)
        outside = np.abs(around.frequencies_hz - centre_hz) > SEARCH_HALF_WIDTH_HZ
        global_heights.append(peak / median)
        local_heights.append(peak / float(np.median(around.amplitudes[outside])))
    return global_heights, local_heights


def band_kurtosis(signal: np.ndarray, rate_hz: float, band_hz: tuple[float, float]) -> float:
    """Spectral kurtosis of the fixed band's complex envelope (its analytic signal, as in the kurtogram)."""
    return spectral_kurtosis(band_analytic_signal(signal, rate_hz, band_hz))


def best_tree_band_by_line(
    signal: np.ndarray, rate_hz: float, kurtogram, f_o_hz: float
) -> tuple[tuple[float, float], float, float]:
    """Of every band of the kurtogram's tree, the one whose envelope has the highest local f_o line
    (a selection that knows f_o, for comparison with the kurtosis one), its K and that height."""
    best = None
    for level, row in zip(kurtogram.levels, kurtogram.kurtosis_by_level):
        for index, kurtosis in enumerate(row):
            band_hz = usable_band(band_edges_hz(rate_hz, level, index), rate_hz)
            local_f_o = line_heights(signal, rate_hz, band_hz, f_o_hz)[1][0]
            if best is None or local_f_o > best[2]:
                best = (band_hz, float(kurtosis), local_f_o)
    return best


def usable_band(band_hz: tuple[float, float], rate_hz: float) -> tuple[float, float]:
    """A tree band pulled 1 % of its width inside (0, Nyquist), as envelope_band_from_kurtogram does."""
    margin_hz = 0.01 * (band_hz[1] - band_hz[0])
    return max(band_hz[0], margin_hz), min(band_hz[1], 0.5 * rate_hz - margin_hz)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=None,
                        help="folder of the .mat files, its outer-race ones (*_OR*.mat) read "
                             "(default: cases.builtin.cwru_data_dir(), $BEARING_XCHECK_CWRU_DIR)")
    parser.add_argument("--smoke", action="store_true", help="tiny size for the CI smoke test")
    arguments = parser.parse_args()
    paths = sorted((arguments.data or cwru_data_dir()).glob("*_OR*.mat"))[: 1 if arguments.smoke else None]  # outer race only
    print("| file | levels | chosen level | chosen band (Hz) | K chosen | K 2-5 kHz | heights 2-5 kHz | heights chosen | "
          "f_o chosen >= fixed | local heights 2-5 kHz | local heights chosen | local f_o chosen >= fixed | "
          "tree band with the highest local f_o (Hz): K, height |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for path in paths:
        recording = load_measured(path)
        signal, rate_hz = recording.signal_m_s2, recording.sampling_rate_hz
        if arguments.smoke:
            signal = signal[: round(SMOKE_SECONDS * rate_hz)]
        f_o_hz = OUTER_RACE_RATIO * recording.shaft_speed_hz
        kurtogram, chosen = envelope_band_from_kurtogram(signal, rate_hz, max(ORDERS) * f_o_hz)
        levels = round(max(kurtogram.levels))
        fixed_global, fixed_local = line_heights(signal, rate_hz, FIXED_BAND_HZ, f_o_hz)
        chosen_global, chosen_local = line_heights(signal, rate_hz, chosen, f_o_hz)
        cells = [
            path.name, str(levels), f"{kurtogram.level:.1f}", f"{chosen[0]:.0f}-{chosen[1]:.0f}",
            f"{kurtogram.kurtosis:.2f}", f"{band_kurtosis(signal, rate_hz, FIXED_BAND_HZ):.2f}",
            _joined(fixed_global), _joined(chosen_global), _verdict(chosen_global[0], fixed_global[0]),
            _joined(fixed_local), _joined(chosen_local), _verdict(chosen_local[0], fixed_local[0]),
            "{0[0]:.0f}-{0[1]:.0f}: {1:.2f}, {2:.0f}".format(*best_tree_band_by_line(signal, rate_hz, kurtogram, f_o_hz)),
        ]
        print("| " + " | ".join(cells) + " |")


def _joined(heights: list[float]) -> str:
    return ", ".join(f"{h:.0f}" for h in heights)


def _verdict(chosen: float, fixed: float) -> str:
    return "yes" if chosen >= fixed else "no"


if __name__ == "__main__":
    main()
