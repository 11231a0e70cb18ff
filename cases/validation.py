"""Small checks that turn a bad number into a CaseError naming the field and the range."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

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
    to_file: float = 1.0,
    note: str = "",
) -> float:
    """Return ``value`` if it lies in the stated interval, else raise a CaseError saying which.

    ``value`` and the bounds are compared as given (SI inside); the message shows them times
    ``to_file``, the factor to the unit of ``field`` (a case file's key, e.g. 1e3 for a value in
    metres named ``..._mm``), followed by ``note`` (why the range is what it is) if given.
    """
    number = require_number(field, value)
    too_low = low is not None and (number < low if low_inclusive else number <= low)
    too_high = high is not None and (number > high if high_inclusive else number >= high)
    if too_low or too_high:
        left = "-inf" if low is None else f"{low * to_file:g}"
        right = "inf" if high is None else f"{high * to_file:g}"
        bracket_l = "[" if (low is not None and low_inclusive) else "("
        bracket_r = "]" if (high is not None and high_inclusive) else ")"
        reason = f" ({note})" if note else ""
        raise CaseError(
            f"{field}: {number * to_file:g} is outside the allowed range "
            f"{bracket_l}{left}, {right}{bracket_r}{reason}"
        )
    return number


def file_keys_by_attribute(file_keys: Mapping[str, tuple[str, float]]) -> dict[str, tuple[str, float]]:
    """Invert a table case-file key -> (field, factor to SI) into field -> (key, factor to SI)."""
    return {attribute: (key, factor) for key, (attribute, factor) in file_keys.items()}


def require_file_range(
    section: str,
    attribute: str,
    value: object,
    key_of: Mapping[str, tuple[str, float]],
    **bounds: Any,
) -> float:
    """``require_range`` on an SI field, worded in its case-file key and unit (``key_of`` from
    ``file_keys_by_attribute``): e.g. ``geometry.outer_ring_diameter_mm: 52 is outside ...``."""
    key, factor = key_of[attribute]
    return require_range(f"{section}.{key}", value, to_file=1.0 / factor, **bounds)


def require_int(field: str, value: object, *, low: int, high: int) -> int:
    """Return ``value`` if it is an integer in [low, high], else raise a CaseError."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise CaseError(f"{field}: expected an integer, got {value!r} ({type(value).__name__})")
    if not low <= value <= high:
        raise CaseError(f"{field}: {value} is outside the allowed range [{low}, {high}]")
    return value
