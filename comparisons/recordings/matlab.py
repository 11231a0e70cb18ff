"""Matlab files: the CWRU layout (channels DE/FE/BA in g, rpm in the file) and a generic one.

CWRU files (https://engineering.case.edu/bearingdatacenter) hold ``X<nnn>_DE_time``,
``X<nnn>_FE_time``, ``X<nnn>_BA_time`` (g) and ``X<nnn>RPM``; they do not store the sampling
rate, which the file name's prefix gives ('12k_' -> 12 kHz, '48k_' -> 48 kHz; 'normal_*' files
are 48 kHz). Some files hold variables of two recordings (e.g. X097 and X098): the one whose
number ends the file name wins. A generic file holds the signal in a variable the user names
(``--measured-variable``), at a rate the user gives (``--measured-rate-hz``).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import scipy.io

from cases.errors import CaseError
from comparisons.recordings.recording import RawChannel, RecordingOptions, option_name

CWRU_CHANNELS = ("DE", "FE", "BA")
CWRU_UNIT = "g"
_CWRU_VARIABLE = re.compile(r"^X(\d+)_(DE|FE|BA)_time$")
_CWRU_RPM = re.compile(r"^X(\d+)RPM$")
_CWRU_RATE_PREFIX = re.compile(r"^(\d+)k_", re.IGNORECASE)
_CWRU_NORMAL_RATE_HZ = 48_000.0


def matlab_variables(path: Path) -> dict[str, tuple[int, ...]]:
    """Names and shapes of the variables of a Matlab file, without loading them."""
    try:
        return {name: tuple(shape) for name, shape, _ in scipy.io.whosmat(path)}
    except Exception as error:  # noqa: BLE001 - scipy raises many kinds (MatReadError, ValueError, ...) on a damaged file
        raise CaseError(f"--measured: {str(path)!r} is not a readable Matlab file ({error})") from None


def _load(path: Path, names: list[str]) -> dict[str, np.ndarray]:
    try:
        return scipy.io.loadmat(path, variable_names=names)
    except Exception as error:  # noqa: BLE001 - as above
        raise CaseError(f"--measured: {str(path)!r} is not a readable Matlab file ({error})") from None


def cwru_channels(variables: dict[str, tuple[int, ...]]) -> dict[str, list[str]]:
    """Recording numbers per CWRU channel ('DE' -> ['130'], ...) among the variable names."""
    channels: dict[str, list[str]] = {}
    for name in variables:
        match = _CWRU_VARIABLE.match(name)
        if match:
            channels.setdefault(match.group(2), []).append(match.group(1))
    return channels


def is_cwru(path: Path) -> bool:
    """True if the Matlab file holds CWRU channel variables (``X<nnn>_DE_time``, ...)."""
    return bool(cwru_channels(matlab_variables(path)))


def read_cwru(path: Path, options: RecordingOptions) -> RawChannel:
    """One CWRU channel (default DE) in g; rate from the name, speed from ``X<nnn>RPM``, either
    overridden by the options."""
    variables = matlab_variables(path)
    channels = cwru_channels(variables)
    wanted = (options.channel or "DE").upper()
    if not channels:
        raise CaseError(
            f"{option_name('kind')}: 'cwru' but {path.name} holds no CWRU channel (X<nnn>_DE_time, ...); "
            f"allowed for it: mat (with {option_name('variable')}) or auto"
        )
    if wanted not in channels:
        raise CaseError(
            f"{option_name('channel')}: {options.channel!r} is not in {path.name}; allowed: {sorted(channels)} "
            f"(CWRU channels are {list(CWRU_CHANNELS)})"
        )
    number = _recording_number(path, wanted, sorted(channels[wanted]))
    speeds = {m.group(1): name for name in variables if (m := _CWRU_RPM.match(name))}
    speed_variable = speeds.get(number) or (next(iter(speeds.values())) if len(speeds) == 1 else None)
    loaded = _load(path, [f"X{number}_{wanted}_time", *([speed_variable] if speed_variable else [])])
    return RawChannel(
        samples=np.asarray(loaded[f"X{number}_{wanted}_time"], dtype=float).ravel(),
        sampling_rate_hz=options.sampling_rate_hz or _cwru_rate_hz(path),
        shaft_speed_rpm=options.shaft_speed_rpm or _cwru_speed_rpm(path, loaded, speed_variable, number),
        channel=wanted,
        unit=CWRU_UNIT,
    )


def _recording_number(path: Path, channel: str, numbers: list[str]) -> str:
    match = re.search(r"(\d+)$", path.stem)
    matching = [n for n in numbers if match is not None and int(n) == int(match.group(1))]
    if matching:
        return matching[0]
    if len(numbers) == 1:
        return numbers[0]
    raise CaseError(
        f"{option_name('channel')}: {path.name} holds several {channel} recordings "
        f"{[f'X{n}_{channel}_time' for n in numbers]} and its name does not say which one"
    )


def _cwru_rate_hz(path: Path) -> float:
    match = _CWRU_RATE_PREFIX.match(path.name)
    if match:
        return 1000.0 * int(match.group(1))
    if path.name.lower().startswith("normal_"):
        return _CWRU_NORMAL_RATE_HZ
    raise CaseError(
        f"{option_name('sampling_rate_hz')}: not stored in {path.name} and its name has no '12k_'/'48k_' prefix; "
        "give the rate in Hz (> 0)"
    )


def _cwru_speed_rpm(path: Path, loaded: dict[str, np.ndarray], speed_variable: str | None, number: str) -> float:
    if speed_variable is None:
        raise CaseError(
            f"{option_name('shaft_speed_rpm')}: {path.name} has no X{number}RPM variable; give the speed in rpm (> 0)"
        )
    return float(np.asarray(loaded[speed_variable], dtype=float).ravel()[0])


def read_matlab(path: Path, options: RecordingOptions) -> RawChannel:
    """The vector ``options.variable`` of any Matlab file, at ``options.sampling_rate_hz`` and
    ``options.shaft_speed_rpm`` (both required: a generic file stores neither)."""
    variables = matlab_variables(path)
    vectors = sorted(name for name, shape in variables.items() if len(shape) == 2 and min(shape) == 1 and max(shape) > 1)
    if options.variable is None:
        hint = " (it holds CWRU channels: use --measured-kind cwru or auto)" if cwru_channels(variables) else ""
        raise CaseError(
            f"{option_name('variable')}: {path.name} is not a CWRU file; name its signal variable, one of {vectors}{hint}"
        )
    if options.variable not in variables:
        raise CaseError(f"{option_name('variable')}: {options.variable!r} is not in {path.name}; allowed: {vectors}")
    if options.variable not in vectors:
        raise CaseError(
            f"{option_name('variable')}: {options.variable!r} in {path.name} has shape {variables[options.variable]}; "
            f"a recording is one vector (N x 1 or 1 x N), allowed: {vectors}"
        )
    for name, unit_text in (("sampling_rate_hz", "Hz"), ("shaft_speed_rpm", "rpm")):
        if getattr(options, name) is None:
            raise CaseError(
                f"{option_name(name)}: a generic Matlab file ({path.name}) does not store it; give it in {unit_text} (> 0)"
            )
    samples = _load(path, [options.variable])[options.variable]
    if not (np.issubdtype(np.asarray(samples).dtype, np.number) and np.isrealobj(samples)):
        raise CaseError(f"{option_name('variable')}: {options.variable!r} in {path.name} is not a real numeric vector")
    return RawChannel(
        samples=np.asarray(samples, dtype=float).ravel(),
        sampling_rate_hz=options.sampling_rate_hz,
        shaft_speed_rpm=options.shaft_speed_rpm,
        channel=options.variable,
    )
