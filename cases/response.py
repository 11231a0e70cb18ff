"""The result both fidelities return: the shaft centre's motion and any further named channels, sampled uniformly."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from cases.atomic_io import write_with_atomic


def interval_mean_acceleration_m_s2(velocity_m_s: np.ndarray, sampling_rate_hz: float) -> np.ndarray:
    """Mean acceleration over [t_(k-1), t_(k+1)] from uniformly sampled velocity: (v_(k+1) - v_(k-1)) / 2Δt.

    A model's acceleration jumps where a ball meets a notch edge, so point samples of it alias
    badly (at 12.8 kHz the f_o line of the 2-defect case comes out 228 x too large). The interval
    mean is the exact integral of the model's acceleration over a 2Δt box, an anti-alias filter
    whose gain at the ball-pass lines is 1 - O((π f 2Δt)²/6) (< 1e-4 at 3 f_o and 100 kHz).
    One-sided differences at the two ends.
    """
    return np.gradient(np.asarray(velocity_m_s, dtype=float), 1.0 / sampling_rate_hz)


_REQUIRED_ARRAYS = ("t_s", "x_m", "y_m", "vx_m_s", "vy_m_s", "ax_m_s2", "ay_m_s2")
SHAFT = "shaft"
"""The channel of the shaft centre's acceleration (``ax_m_s2``, ``ay_m_s2``; directions x and y)."""
SENSOR = "sensor"
"""The channel of the housing's accelerometer (``cases.housing``), present when the case has a housing."""


@dataclass(frozen=True)
class Response:
    """Shaft-centre displacement, velocity and acceleration in the frame of ``cases``.

    Models report the acceleration as :func:`interval_mean_acceleration_m_s2` of their
    velocity, so that every source is anti-aliased the same way before it is sampled.
    All arrays share the uniform time base ``t_s`` (s, from the start of the run, transient
    included). ``ball_force_n`` (samples x balls, N) and ``cage_speed_rad_s`` are optional.
    ``settings`` records the model's own settings (step, law, representation, ...).
    Named channels: ``shaft`` (the arrays above) and, in ``channels``, further accelerations (m/s², the same
    interval mean), each along the angle ``channel_angles_deg[name]`` from +x: ``sensor`` (the housing's
    accelerometer) when the case has a housing.
    """

    t_s: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    vx_m_s: np.ndarray
    vy_m_s: np.ndarray
    ax_m_s2: np.ndarray
    ay_m_s2: np.ndarray
    case_name: str
    model: str
    settings: dict[str, Any] = field(default_factory=dict)
    wall_time_s: float = float("nan")
    ball_force_n: np.ndarray | None = None
    cage_speed_rad_s: np.ndarray | None = None
    channels: dict[str, np.ndarray] = field(default_factory=dict)
    channel_angles_deg: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        n = len(self.t_s)
        for name in _REQUIRED_ARRAYS:
            if np.shape(getattr(self, name)) != (n,):
                raise ValueError(f"Response.{name}: expected shape ({n},), got {np.shape(getattr(self, name))}")
        for name, values in self.channels.items():
            if name == SHAFT or np.shape(values) != (n,) or name not in self.channel_angles_deg:
                raise ValueError(f"Response.channels[{name!r}]: expected shape ({n},), a name other than "
                                 f"{SHAFT!r} and its angle in channel_angles_deg")
        if n < 2:
            raise ValueError("Response.t_s: at least two samples are needed")
        steps = np.diff(self.t_s)
        if not np.allclose(steps, steps[0], rtol=1e-6, atol=0.0):
            raise ValueError("Response.t_s: samples must be uniformly spaced")

    @property
    def sampling_rate_hz(self) -> float:
        return 1.0 / float(self.t_s[1] - self.t_s[0])

    def acceleration_m_s2(self, direction: str) -> np.ndarray:
        """Acceleration along ``direction`` ('x' or 'y')."""
        if direction not in ("x", "y"):
            raise ValueError(f"direction: expected 'x' or 'y', got {direction!r}")
        return self.ax_m_s2 if direction == "x" else self.ay_m_s2

    @property
    def channel_names(self) -> tuple[str, ...]:
        """``shaft`` and every further channel."""
        return (SHAFT, *self.channels)

    def channel_acceleration_m_s2(self, channel: str, direction: str = "x") -> np.ndarray:
        """The acceleration of ``channel``: the shaft's along ``direction``, any other along its own angle."""
        if channel == SHAFT:
            return self.acceleration_m_s2(direction)
        if channel not in self.channels:
            raise ValueError(f"channel: {channel!r} is not one of {list(self.channel_names)}")
        return self.channels[channel]

    def save_npz(self, path: Path | str) -> Path:
        """Write an uncompressed ``.npz`` any numpy user can read (float noise barely compresses, and
        zlib made a 0.3 s run 16 x slower to save); metadata goes in a JSON string array."""
        arrays: dict[str, np.ndarray] = {name: np.asarray(getattr(self, name)) for name in _REQUIRED_ARRAYS}
        if self.ball_force_n is not None:
            arrays["ball_force_n"] = np.asarray(self.ball_force_n)
        if self.cage_speed_rad_s is not None:
            arrays["cage_speed_rad_s"] = np.asarray(self.cage_speed_rad_s)
        for name, values in self.channels.items():
            arrays[f"channel_{name}_m_s2"] = np.asarray(values)
        metadata = {
            "case": self.case_name,
            "model": self.model,
            "settings": self.settings,
            "wall_time_s": self.wall_time_s,
            **({"channel_angles_deg": self.channel_angles_deg} if self.channels else {}),
        }
        arrays["metadata_json"] = np.array(json.dumps(metadata))

        def write(temporary: Path) -> None:
            with open(temporary, "wb") as handle:
                np.savez(handle, **arrays)

        return write_with_atomic(path, write)

    @classmethod
    def load_npz(cls, path: Path | str) -> Response:
        """Read a file written by :meth:`save_npz`."""
        with np.load(path, allow_pickle=False) as data:
            metadata = json.loads(str(data["metadata_json"]))
            optional = {
                name: data[name] for name in ("ball_force_n", "cage_speed_rad_s") if name in data.files
            }
            angles = metadata.get("channel_angles_deg", {})
            if angles:
                optional["channels"] = {name: data[f"channel_{name}_m_s2"] for name in angles}
                optional["channel_angles_deg"] = angles
            return cls(
                **{name: data[name] for name in _REQUIRED_ARRAYS},
                case_name=metadata["case"],
                model=metadata["model"],
                settings=metadata.get("settings", {}),
                wall_time_s=metadata.get("wall_time_s", float("nan")),
                **optional,
            )
