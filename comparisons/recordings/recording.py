"""A measured recording, the options it is read with, and the units it may be stored in.

Every reader (see :mod:`comparisons.recordings.readers`) returns a :class:`RawChannel` in the
unit of its file; :func:`finish_recording` converts it to m/s², checks it once for every kind
and attaches the model direction (x or y of the frame of ``cases``) it is compared with.
Messages name the command-line option of the field (``--measured-rate-hz``, ...), the value
and what is allowed.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from pathlib import Path

import numpy as np

from cases.errors import CaseError
from cases.lines import MIN_PERIODS, MIN_WINDOW_S
from cases.validation import require_range

STANDARD_GRAVITY_M_S2 = 9.80665  # 1 g in m/s² (CGPM 1901)
UNIT_TO_M_S2 = {"g": STANDARD_GRAVITY_M_S2, "m/s^2": 1.0}
DEFAULT_UNIT = "m/s^2"
DIRECTIONS = ("x", "y")
KINDS = ("auto", "cwru", "mat", "csv", "npy")


@dataclass(frozen=True)
class RecordingOptions:
    """How to read a recording; ``None`` means "from the file" (or the reader's default).

    Each field's ``option`` is the command-line option it is given with, and the name every
    message about it uses.
    """

    kind: str = field(default="auto", metadata={
        "option": "--measured-kind", "choices": KINDS,
        "help": "reader of the recording: auto (from its content), cwru, mat, csv or npy"})
    channel: str | None = field(default=None, metadata={
        "option": "--channel",
        "help": "CWRU channel DE, FE or BA (default DE); CSV column name; .npy column index"})
    variable: str | None = field(default=None, metadata={
        "option": "--measured-variable",
        "help": "signal variable of a non-CWRU .mat file (needs --measured-rate-hz)"})
    sampling_rate_hz: float | None = field(default=None, metadata={
        "option": "--measured-rate-hz", "help": "sampling rate of the recording (Hz), if the file does not say"})
    shaft_speed_rpm: float | None = field(default=None, metadata={
        "option": "--measured-rpm", "help": "shaft speed of the recording (rpm), if the file does not say"})
    unit: str | None = field(default=None, metadata={
        "option": "--measured-unit", "choices": tuple(UNIT_TO_M_S2),
        "help": "unit of the samples: g or m/s^2 (CWRU: g; others: default m/s^2)"})
    direction: str = field(default="x", metadata={
        "option": "--measured-direction", "choices": DIRECTIONS,
        "help": "model direction the recording is compared with (x: the radial load direction)"})

    def __post_init__(self) -> None:
        for name in ("kind", "unit", "direction"):
            value = getattr(self, name)
            choices = option_metadata(name)["choices"]
            if value is not None and value not in choices:
                raise CaseError(f"{option_name(name)}: {value!r} is not allowed; allowed: {', '.join(choices)}")
        for name in ("sampling_rate_hz", "shaft_speed_rpm"):
            if getattr(self, name) is not None:
                require_range(option_name(name), getattr(self, name), low=0.0, low_inclusive=False)


def option_metadata(name: str) -> dict:
    """The metadata (option, choices, help) of the :class:`RecordingOptions` field ``name``."""
    return dict(next(f.metadata for f in fields(RecordingOptions) if f.name == name))


def option_name(name: str) -> str:
    """The command-line option of the :class:`RecordingOptions` field ``name`` (e.g. ``--measured-rpm``)."""
    return option_metadata(name)["option"]


@dataclass(frozen=True)
class RawChannel:
    """One channel as a reader found it: samples in the file's unit (``unit``; ``None`` when the
    file does not say), rate (Hz), shaft speed (rpm) and the channel's label."""

    samples: np.ndarray
    sampling_rate_hz: float
    shaft_speed_rpm: float
    channel: str
    unit: str | None = None


@dataclass(frozen=True)
class MeasuredRecording:
    """One accelerometer channel: acceleration (m/s²) sampled uniformly, first sample at t = 0 s.

    ``unit``: the unit the file stored (converted here to m/s²); ``direction``: the model
    direction ('x' or 'y', frame of ``cases``) it is compared with; ``kind``: the reader used ('array' for one built in code).
    """

    signal_m_s2: np.ndarray
    sampling_rate_hz: float
    shaft_speed_rpm: float
    source_path: Path
    channel: str
    unit: str = DEFAULT_UNIT
    direction: str = "x"
    kind: str = "array"

    def __post_init__(self) -> None:
        if not np.all(np.isfinite(self.signal_m_s2)):
            raise CaseError(f"--measured: {self.source_path.name} channel {self.channel!r} holds NaN or infinite samples")

    @property
    def shaft_speed_hz(self) -> float:
        return self.shaft_speed_rpm / 60.0

    @property
    def duration_s(self) -> float:
        """Time from the first to the last sample (s)."""
        return (len(self.signal_m_s2) - 1) / self.sampling_rate_hz

    def describe(self) -> str:
        """One line for reports: file, channel, reader, stored unit, rate, speed and direction."""
        return (
            f"{self.source_path.name} channel {self.channel} ({self.kind}, stored in {self.unit}), "
            f"{self.sampling_rate_hz:g} Hz, {self.shaft_speed_rpm:g} rpm, {self.duration_s:.4g} s, "
            f"compared along {self.direction}"
        )


def resolved_unit(path: Path, known_unit: str | None, options: RecordingOptions) -> str:
    """The unit of the samples: the file's own if it has one (a contradicting ``--measured-unit``
    is refused), else ``--measured-unit``, else m/s²."""
    if known_unit is not None:
        if options.unit is not None and options.unit != known_unit:
            raise CaseError(
                f"{option_name('unit')}: {options.unit!r} contradicts {path.name}, whose samples are in {known_unit}; "
                f"allowed: {known_unit} (or leave it out)"
            )
        return known_unit
    return options.unit or DEFAULT_UNIT


def finish_recording(path: Path, kind: str, raw: RawChannel, options: RecordingOptions) -> MeasuredRecording:
    """The recording in m/s² along ``options.direction`` (how long it must be depends on the
    comparison: :func:`require_duration_for_lines`)."""
    samples = np.asarray(raw.samples, dtype=float).ravel()
    if len(samples) < 2:
        raise CaseError(f"--measured: {path.name} channel {raw.channel!r} holds {len(samples)} samples; at least 2 are needed")
    unit = resolved_unit(path, raw.unit, options)
    return MeasuredRecording(
        signal_m_s2=samples * UNIT_TO_M_S2[unit],
        sampling_rate_hz=float(raw.sampling_rate_hz),
        shaft_speed_rpm=float(raw.shaft_speed_rpm),
        source_path=path,
        channel=raw.channel,
        unit=unit,
        direction=options.direction,
        kind=kind,
    )


def require_duration(recording: MeasuredRecording, minimum_s: float, reason: str = "") -> None:
    """Refuse a recording shorter than ``minimum_s`` (s), saying how long it is and must be."""
    if recording.duration_s < minimum_s:
        why = f" ({reason})" if reason else ""
        raise CaseError(
            f"--measured: {recording.source_path.name} channel {recording.channel} is {recording.duration_s:.6g} s long "
            f"({len(recording.signal_m_s2)} samples at {recording.sampling_rate_hz:g} Hz) and must be at least "
            f"{minimum_s:.6g} s long{why}"
        )


def require_duration_for_lines(
    recording: MeasuredRecording, start_s: float, fundamental_hz: float, slip_fraction: float = 0.0
) -> None:
    """Refuse a recording too short for line estimation after ``start_s`` (s): it needs the
    transient plus MIN_PERIODS whole periods of the slowest fundamental searched,
    ``fundamental_hz`` x (1 - ``slip_fraction``), and at least MIN_WINDOW_S (cases.lines)."""
    slowest_hz = fundamental_hz * (1.0 - slip_fraction)
    window_s = max(MIN_PERIODS / slowest_hz, MIN_WINDOW_S)
    require_duration(
        recording,
        start_s + window_s,
        f"the {start_s:g} s transient cut plus {MIN_PERIODS} periods of f_o = {slowest_hz:.6g} Hz, at least {MIN_WINDOW_S:g} s",
    )
