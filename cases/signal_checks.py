"""Checks of a uniformly sampled signal shared by line estimation and spectra (first sample at t = 0 s)."""

from __future__ import annotations

import math

import numpy as np

from cases.errors import CaseError
from cases.validation import require_range


def checked_signal(signal: np.ndarray, sampling_rate_hz: float, start_s: float = 0.0) -> np.ndarray:
    """``signal`` as a 1-D float array after checking it, the rate (Hz) and the start time (s).

    The first sample is at t = 0 s; ``start_s`` must lie before the last sample. A signal that
    ends before ``start_s`` is refused saying how long it is and how long it must be.
    """
    values = np.asarray(signal, dtype=float)
    if values.ndim != 1:
        raise CaseError(f"signal: expected a 1-D array, got shape {values.shape}")
    if not np.all(np.isfinite(values)):
        raise CaseError("signal: contains NaN or infinite samples")
    if len(values) < 2:
        raise CaseError(f"signal: at least two samples are needed, got {len(values)}")
    rate_hz = require_range("sampling_rate_hz", sampling_rate_hz, low=0.0, low_inclusive=False)
    require_range("start_s", start_s, low=0.0)
    length_s = (len(values) - 1) / rate_hz
    if start_s >= length_s:
        raise CaseError(
            f"start_s: {start_s:g} s skips the whole signal: it is {length_s:.6g} s long "
            f"({len(values)} samples at {rate_hz:g} Hz) and must be longer than {start_s:g} s"
        )
    return values


def first_sample_at(start_s: float, sampling_rate_hz: float) -> int:
    """Index of the first sample at or after ``start_s`` (s), the first sample being at t = 0 s."""
    return math.ceil(start_s * sampling_rate_hz - 1e-9)
