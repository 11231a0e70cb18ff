"""Small checks that turn a bad number into a CaseError naming the field and the range."""

from __future__ import annotations

import math

from cases.errors import CaseError


def _is_number(value: object) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def require_number(field: str, value: object) -> float:
    """Return ``value`` as float, refusing non-numbers, NaN and infinities."""
    if not _is_number(value):
        raise CaseError(f"{field}: expected a number, got {value!r} ({type(value).__name__})")
    number = float(value)  # type: ignore[arg-type]
    if not math.isfinite(number):
        raise CaseError(f"{field}: must be a finite number, got {number!r}")
    return number


def require_range(
    field: str,
    value: object,
    *,
    low: float | None = None,
    high: float | None = None,
    low_inclusive: bool = True,
    high_inclusive: bool = True,
) -> float:
    """Return ``value`` if it lies in the stated interval, else raise a CaseError saying which."""
    number = require_number(field, value)
    too_low = low is not None and (number < low if low_inclusive else number <= low)
    too_high = high is not None and (number > high if high_inclusive else number >= high)
    if too_low or too_high:
        left = "-inf" if low is None else f"{low:g}"
        right = "inf" if high is None else f"{high:g}"
        bracket_l = "[" if (low is not None and low_inclusive) else "("
        bracket_r = "]" if (high is not None and high_inclusive) else ")"
        raise CaseError(
            f"{field}: {number:g} is outside the allowed range {bracket_l}{left}, {right}{bracket_r}"
        )
    return number


def require_int(field: str, value: object, *, low: int, high: int) -> int:
    """Return ``value`` if it is an integer in [low, high], else raise a CaseError."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise CaseError(f"{field}: expected an integer, got {value!r} ({type(value).__name__})")
    if not low <= value <= high:
        raise CaseError(f"{field}: {value} is outside the allowed range [{low}, {high}]")
    return value
