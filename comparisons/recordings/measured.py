"""Measured accelerometer recordings: CWRU Matlab files and plain CSV.

CWRU files (https://engineering.case.edu/bearingdatacenter) hold ``X<nnn>_DE_time``,
``X<nnn>_FE_time``, ``X<nnn>_BA_time`` (g) and ``X<nnn>RPM``; they do not store the sampling
rate, which the file name's prefix gives ('12k_' -> 12 kHz, '48k_' -> 48 kHz; 'normal_*' files
are 48 kHz). Some files hold variables of two recordings (e.g. X097 and X098): the one whose
number ends the file name wins.
"""

from __future__ import annotations

import csv
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.io

from cases.errors import CaseError
from cases.validation import require_range

STANDARD_GRAVITY_M_S2 = 9.80665
CWRU_CHANNELS = ("DE", "FE", "BA")
_CWRU_VARIABLE = re.compile(r"^X(\d+)_(DE|FE|BA)_time$")
_CWRU_RPM = re.compile(r"^X(\d+)RPM$")
_CWRU_RATE_PREFIX = re.compile(r"^(\d+)k_", re.IGNORECASE)
_CWRU_NORMAL_RATE_HZ = 48_000.0
_TIME_COLUMN = "time_s"


@dataclass(frozen=True)
class MeasuredRecording:
    """One accelerometer channel: acceleration (m/s^2) sampled uniformly, first sample at t = 0 s."""

    signal_m_s2: np.ndarray
    sampling_rate_hz: float
    shaft_speed_rpm: float
    source_path: Path
    channel: str

    def __post_init__(self) -> None:
        if not np.all(np.isfinite(self.signal_m_s2)):
            raise CaseError(f"path: {self.source_path.name} channel {self.channel!r} holds NaN or infinite samples")

    @property
    def shaft_speed_hz(self) -> float:
        return self.shaft_speed_rpm / 60.0


def _positive(field: str, value: float | None) -> float | None:
    return None if value is None else require_range(field, value, low=0.0, low_inclusive=False)


def load_measured(
    path: Path | str,
    channel: str | None = None,
    shaft_speed_rpm: float | None = None,
    sampling_rate_hz: float | None = None,
) -> MeasuredRecording:
    """Read one channel of a CWRU ``.mat`` file or a ``.csv`` file.

    ``channel``: 'DE' (the default), 'FE' or 'BA' for CWRU; a column name for CSV (default: the
    only signal column). ``shaft_speed_rpm`` and ``sampling_rate_hz``, when given, override what
    the file says; a CSV needs the speed, and the rate unless it has a ``time_s`` column. CWRU
    signals are in g and converted to m/s²; CSV signals are taken as m/s².
    """
    path = Path(path)
    shaft_speed_rpm = _positive("shaft_speed_rpm", shaft_speed_rpm)
    sampling_rate_hz = _positive("sampling_rate_hz", sampling_rate_hz)
    if not path.is_file():
        raise CaseError(f"path: measured recording {str(path)!r} does not exist or is not a file")
    suffix = path.suffix.lower()
    if suffix == ".mat":
        return _load_cwru(path, channel or "DE", shaft_speed_rpm, sampling_rate_hz)
    if suffix == ".csv":
        return _load_csv(path, channel, shaft_speed_rpm, sampling_rate_hz)
    raise CaseError(f"path: {str(path)!r} has suffix {path.suffix!r}; allowed: '.mat' (CWRU), '.csv'")


def _number_in_name(path: Path) -> str | None:
    match = re.search(r"(\d+)$", path.stem)
    return match.group(1) if match else None


def _load_cwru(
    path: Path, channel: str, shaft_speed_rpm: float | None, sampling_rate_hz: float | None
) -> MeasuredRecording:
    try:
        variables = scipy.io.loadmat(path)
    except Exception as error:  # scipy raises many kinds (MatReadError, IndexError, ...) on a damaged file
        raise CaseError(f"path: {str(path)!r} is not a readable Matlab file ({error})") from None
    channels: dict[str, list[str]] = {}
    for name in variables:
        match = _CWRU_VARIABLE.match(name)
        if match:
            channels.setdefault(match.group(2), []).append(match.group(1))
    wanted = channel.upper()
    if wanted not in channels:
        raise CaseError(
            f"channel: {channel!r} is not in {path.name}; allowed: {sorted(channels)} "
            f"(CWRU channels are {list(CWRU_CHANNELS)})"
        )
    numbers = sorted(channels[wanted])
    file_number = _number_in_name(path)
    matching = [n for n in numbers if file_number is not None and int(n) == int(file_number)]
    if matching:
        number = matching[0]
    elif len(numbers) == 1:
        number = numbers[0]
    else:
        raise CaseError(
            f"channel: {path.name} holds several {wanted} recordings "
            f"{[f'X{n}_{wanted}_time' for n in numbers]} and its name does not say which one"
        )
    signal_g = np.asarray(variables[f"X{number}_{wanted}_time"], dtype=float).ravel()
    return MeasuredRecording(
        signal_m_s2=signal_g * STANDARD_GRAVITY_M_S2,
        sampling_rate_hz=sampling_rate_hz or _cwru_rate_hz(path),
        shaft_speed_rpm=shaft_speed_rpm or _cwru_speed_rpm(path, variables, number),
        source_path=path,
        channel=wanted,
    )


def _cwru_rate_hz(path: Path) -> float:
    match = _CWRU_RATE_PREFIX.match(path.name)
    if match:
        return 1000.0 * int(match.group(1))
    if path.name.lower().startswith("normal_"):
        return _CWRU_NORMAL_RATE_HZ
    raise CaseError(
        f"sampling_rate_hz: not stored in {path.name} and its name has no '12k_'/'48k_' prefix; "
        "give sampling_rate_hz"
    )


def _cwru_speed_rpm(path: Path, variables: dict[str, object], number: str) -> float:
    speeds = {m.group(1): name for name in variables if (m := _CWRU_RPM.match(name))}
    if number in speeds:
        key = speeds[number]
    elif len(speeds) == 1:
        key = next(iter(speeds.values()))
    else:
        raise CaseError(f"shaft_speed_rpm: {path.name} has no X{number}RPM variable; give shaft_speed_rpm")
    return float(np.asarray(variables[key], dtype=float).ravel()[0])


def _load_csv(
    path: Path, channel: str | None, shaft_speed_rpm: float | None, sampling_rate_hz: float | None
) -> MeasuredRecording:
    if shaft_speed_rpm is None:
        raise CaseError(f"shaft_speed_rpm: a CSV recording ({path.name}) does not store it; give shaft_speed_rpm")
    try:
        with open(path, newline="", encoding="utf-8") as handle:
            rows = [row for row in csv.reader(handle) if row and any(cell.strip() for cell in row)]
    except (UnicodeDecodeError, csv.Error) as error:
        raise CaseError(f"path: {path.name} is not a UTF-8 CSV text file ({error.__class__.__name__})") from None
    if not rows:
        raise CaseError(f"path: {path.name} is empty")
    try:
        [float(cell) for cell in rows[0]]
        header = ["signal"] if len(rows[0]) == 1 else [_TIME_COLUMN, "signal"]
    except ValueError:
        header, rows = [cell.strip() for cell in rows[0]], rows[1:]
    try:
        table = np.array([[float(cell) for cell in row] for row in rows], dtype=float)
    except ValueError as error:
        raise CaseError(f"path: {path.name} has a non-numeric value ({error})") from error
    if table.ndim != 2 or table.shape[1] != len(header) or len(table) < 2:
        raise CaseError(f"path: {path.name} must have {len(header)} numbers on every row and >= 2 rows")
    columns = dict(zip(header, table.T))
    signal_columns = [name for name in header if name != _TIME_COLUMN]
    if channel is None:
        if len(signal_columns) != 1:
            raise CaseError(f"channel: {path.name} has several signal columns {signal_columns}; name one")
        channel = signal_columns[0]
    if channel not in signal_columns:
        raise CaseError(f"channel: {channel!r} is not a column of {path.name}; allowed: {signal_columns}")
    rate_hz = _csv_rate_hz(path, columns.get(_TIME_COLUMN), sampling_rate_hz)
    return MeasuredRecording(columns[channel], rate_hz, shaft_speed_rpm, path, channel)


def _csv_rate_hz(path: Path, time_s: np.ndarray | None, sampling_rate_hz: float | None) -> float:
    if time_s is None:
        if sampling_rate_hz is None:
            raise CaseError(f"sampling_rate_hz: {path.name} has no {_TIME_COLUMN} column; give sampling_rate_hz")
        return sampling_rate_hz
    steps = np.diff(time_s)
    if not (np.all(steps > 0) and np.allclose(steps, steps.mean(), rtol=1e-6, atol=0.0)):
        raise CaseError(f"{_TIME_COLUMN}: the time column of {path.name} is not uniformly increasing")
    from_time_hz = 1.0 / float(steps.mean())
    if sampling_rate_hz is not None and not math.isclose(from_time_hz, sampling_rate_hz, rel_tol=1e-6):
        raise CaseError(
            f"sampling_rate_hz: {sampling_rate_hz:g} Hz contradicts the {_TIME_COLUMN} column of "
            f"{path.name} ({from_time_hz:g} Hz)"
        )
    return from_time_hz
