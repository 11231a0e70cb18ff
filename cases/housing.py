"""The bearing's housing: the outer ring on a pedestal, resonators on the pedestal, and the sensor.

After Sawalhi and Randall 2008 (MSSP 22, 1924-1951, the pedestal and one high-frequency
resonator standing for the housing's resonance near the sensor). Frame of ``cases`` (angles from
+x, the load direction, 6 o'clock on CWRU; positive with the cage). SI inside; degrees only in
case files (``[housing]``) and ``describe``.

Coordinates of the linear system, each measured from its static equilibrium under its own weight
(the housing is linear, so its weight only shifts it and changes no force; it is left out):
q = (p_x, p_y, s_1, ..., s_R): the pedestal (which carries the outer ring) in x and y, and each
resonator r's displacement s_r along its direction n_r = (cos φ_r, sin φ_r). The pedestal has one
mass M and a spring k_x, k_y and a damper c_x, c_y to ground in x and y; resonator r (mass m_r,
frequency f_r, damping ratio ζ_r: k_r = m_r (2π f_r)², c_r = 2 ζ_r m_r 2π f_r) is a spring and a
damper between s_r and the pedestal's motion along n_r, n_r · p. The sensor reads along n_s
(angle ψ): n_s · p + Σ_r (n_r · n_s)(s_r - n_r · p), the pedestal plus each resonator's own
motion seen along n_s (a resonator along n_s gives its own s_r, the sensor on the resonator
mass of Sawalhi and Randall). The lumped model carries it (``lumped.housing``); the multibody model
refuses a case with a housing for now (its outer ring is fixed).

Case-file table (every key checked; ``sources`` optional, per key)::

    [housing]
    pedestal_mass_kg = 6.638
    pedestal_stiffness_x_n_m = 1.51e7
    pedestal_stiffness_y_n_m = 1.51e7
    pedestal_damping_x_n_s_m = 2210.7
    pedestal_damping_y_n_s_m = 2210.7
    sensor_angle_deg = 180.0            # CWRU: 12 o'clock
    sources = { pedestal_mass_kg = "Sawalhi and Randall 2008" }
    [[housing.resonators]]
    frequency_hz = 15000.0
    damping_ratio = 0.05
    mass_kg = 1.0
    angle_deg = 180.0
    sources = { frequency_hz = "fitted to normal_0_97.mat" }
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cases.errors import CaseError
from cases.validation import require_range

SAWALHI_RANDALL = "Sawalhi and Randall 2008, MSSP 22, 1924-1951 (values of a public implementation of the model)"
GIVEN = "given in the case file"

_PEDESTAL_KEYS = {  # key -> (field, low, high, low inclusive)
    "pedestal_mass_kg": ("pedestal_mass_kg", 0.0, 1e4, False),
    "pedestal_stiffness_x_n_m": ("stiffness_x_n_m", 0.0, 1e14, False),
    "pedestal_stiffness_y_n_m": ("stiffness_y_n_m", 0.0, 1e14, False),
    "pedestal_damping_x_n_s_m": ("damping_x_n_s_m", 0.0, 1e8, True),
    "pedestal_damping_y_n_s_m": ("damping_y_n_s_m", 0.0, 1e8, True),
}
_RESONATOR_KEYS = {
    "frequency_hz": ("frequency_hz", 0.0, 1e6, False),
    "damping_ratio": ("damping_ratio", 0.0, 1.0, True),
    "mass_kg": ("mass_kg", 0.0, 1e4, False),
}
_ANGLE_LIMIT_DEG = 360.0


def _sources(field_name: str, given: object, keys: set[str]) -> dict[str, str]:
    if not isinstance(given, Mapping):
        raise CaseError(f"{field_name}: expected a table of strings, got {given!r}")
    unknown = sorted(set(given) - keys)
    if unknown:
        raise CaseError(f"{field_name}.{unknown[0]}: unknown key; allowed: {sorted(keys)}")
    for key, text in given.items():
        if not isinstance(text, str) or not text.strip():
            raise CaseError(f"{field_name}.{key}: expected a non-empty string, got {text!r}")
    return {key: given.get(key, GIVEN) for key in sorted(keys)}


def _angle_rad(field_name: str, value: object) -> float:
    degrees = require_range(field_name, value, low=-_ANGLE_LIMIT_DEG, high=_ANGLE_LIMIT_DEG)
    return math.radians(degrees)


@dataclass(frozen=True)
class Resonator:
    """A mass on a spring and a damper on the pedestal, moving along angle ``angle_rad``."""

    frequency_hz: float
    damping_ratio: float
    mass_kg: float
    angle_rad: float
    sources: dict[str, str] = field(default_factory=dict)

    def check(self, field_name: str) -> None:
        for key, (attribute, low, high, low_inclusive) in _RESONATOR_KEYS.items():
            require_range(f"{field_name}.{key}", getattr(self, attribute), low=low, high=high,
                          low_inclusive=low_inclusive, high_inclusive=key != "damping_ratio")
        require_range(f"{field_name}.angle_deg", self.angle_rad, low=-2 * math.pi, high=2 * math.pi,
                      to_file=180.0 / math.pi)

    @property
    def stiffness_n_m(self) -> float:
        """k_r = m_r (2π f_r)²."""
        return self.mass_kg * (2.0 * math.pi * self.frequency_hz) ** 2

    @property
    def damping_n_s_m(self) -> float:
        """c_r = 2 ζ_r m_r 2π f_r."""
        return 2.0 * self.damping_ratio * self.mass_kg * 2.0 * math.pi * self.frequency_hz

    @property
    def direction(self) -> np.ndarray:
        return np.array([math.cos(self.angle_rad), math.sin(self.angle_rad)])

    def describe(self) -> dict[str, Any]:
        return {"frequency_hz": self.frequency_hz, "damping_ratio": self.damping_ratio, "mass_kg": self.mass_kg,
                "angle_deg": math.degrees(self.angle_rad), "sources": dict(self.sources)}


@dataclass(frozen=True)
class Housing:
    """The pedestal (one mass, a spring and a damper to ground in x and y), its resonators and the sensor."""

    pedestal_mass_kg: float
    stiffness_x_n_m: float
    stiffness_y_n_m: float
    damping_x_n_s_m: float
    damping_y_n_s_m: float
    sensor_angle_rad: float
    resonators: tuple[Resonator, ...] = ()
    sources: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "resonators", tuple(self.resonators))
        for key, (attribute, low, high, low_inclusive) in _PEDESTAL_KEYS.items():
            require_range(f"housing.{key}", getattr(self, attribute), low=low, high=high, low_inclusive=low_inclusive)
        require_range("housing.sensor_angle_deg", self.sensor_angle_rad, low=-2 * math.pi, high=2 * math.pi,
                      to_file=180.0 / math.pi)
        for index, resonator in enumerate(self.resonators):
            resonator.check(f"housing.resonators[{index}]")

    @property
    def coordinate_count(self) -> int:
        """2 + R: p_x, p_y and one s_r per resonator."""
        return 2 + len(self.resonators)

    def matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M, C, K) of the coordinates q = (p_x, p_y, s_1, ..., s_R) (kg, N s/m, N/m)."""
        n = self.coordinate_count
        mass, damping, stiffness = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        mass[0, 0] = mass[1, 1] = self.pedestal_mass_kg
        stiffness[0, 0], stiffness[1, 1] = self.stiffness_x_n_m, self.stiffness_y_n_m
        damping[0, 0], damping[1, 1] = self.damping_x_n_s_m, self.damping_y_n_s_m
        for r, resonator in enumerate(self.resonators, start=2):
            mass[r, r] = resonator.mass_kg
            coupling = np.zeros(n)  # s_r - n_r . p
            coupling[r], coupling[:2] = 1.0, -resonator.direction
            stiffness += resonator.stiffness_n_m * np.outer(coupling, coupling)
            damping += resonator.damping_n_s_m * np.outer(coupling, coupling)
        return mass, damping, stiffness

    def sensor_row(self) -> np.ndarray:
        """The sensor's reading as a linear form of q: n_s . p + Σ_r (n_r . n_s)(s_r - n_r . p)."""
        sensor = np.array([math.cos(self.sensor_angle_rad), math.sin(self.sensor_angle_rad)])
        row = np.zeros(self.coordinate_count)
        row[:2] = sensor
        for r, resonator in enumerate(self.resonators, start=2):
            seen = float(resonator.direction @ sensor)
            row[r] += seen
            row[:2] -= seen * resonator.direction
        return row

    def sensor_accelerance(self, frequencies_hz: np.ndarray, force_angle_rad: float = 0.0) -> np.ndarray:
        """The sensor's acceleration per unit force on the pedestal along ``force_angle_rad`` ((m/s²)/N, complex):
        -ω² s (K - ω² M + iω C)⁻¹ e_F, s = :meth:`sensor_row`."""
        mass, damping, stiffness = self.matrices()
        force = np.zeros(self.coordinate_count)
        force[:2] = math.cos(force_angle_rad), math.sin(force_angle_rad)
        omega = 2.0 * math.pi * np.asarray(frequencies_hz, dtype=float)
        dynamic = stiffness[None] - omega[:, None, None] ** 2 * mass[None] + 1j * omega[:, None, None] * damping[None]
        displacement = np.linalg.solve(dynamic, np.broadcast_to(force, (len(omega), len(force)))[..., None])[..., 0]
        return -(omega**2) * (displacement @ self.sensor_row())

    def describe(self) -> dict[str, Any]:
        """The housing in its case-file keys and units."""
        pedestal = {key: getattr(self, attribute) for key, (attribute, *_) in _PEDESTAL_KEYS.items()}
        return {**pedestal, "sensor_angle_deg": math.degrees(self.sensor_angle_rad),
                "resonators": [r.describe() for r in self.resonators], "sources": dict(self.sources)}


def _number(table: Mapping[str, Any], key: str, field_name: str) -> float:
    if key not in table:
        raise CaseError(f"{field_name}.{key}: missing key")
    return table[key]


def resonator_from_file(table: object, field_name: str) -> Resonator:
    """One ``[[housing.resonators]]`` table."""
    if not isinstance(table, Mapping):
        raise CaseError(f"{field_name}: expected a table, got {table!r}")
    keys = {*_RESONATOR_KEYS, "angle_deg"}
    unknown = sorted(set(table) - keys - {"sources"})
    if unknown:
        raise CaseError(f"{field_name}.{unknown[0]}: unknown key; allowed: {sorted(keys | {'sources'})}")
    values = {attribute: _number(table, key, field_name) for key, (attribute, *_) in _RESONATOR_KEYS.items()}
    resonator = Resonator(**values, angle_rad=_angle_rad(f"{field_name}.angle_deg", _number(table, "angle_deg", field_name)),
                          sources=_sources(f"{field_name}.sources", table.get("sources", {}), keys))
    resonator.check(field_name)
    return resonator


def housing_from_file(table: object) -> Housing:
    """The ``[housing]`` table of a case file (SI keys, angles in degrees); CaseError naming key, value and range."""
    if not isinstance(table, Mapping):
        raise CaseError(f"housing: expected a table [housing], got {type(table).__name__}")
    keys = {*_PEDESTAL_KEYS, "sensor_angle_deg"}
    unknown = sorted(set(table) - keys - {"sources", "resonators"})
    if unknown:
        raise CaseError(f"housing.{unknown[0]}: unknown key; allowed: {sorted(keys | {'sources', 'resonators'})}")
    raw = table.get("resonators", [])
    if not isinstance(raw, list):
        raise CaseError(f"housing.resonators: expected an array of tables [[housing.resonators]], got {raw!r}")
    for key in _PEDESTAL_KEYS:
        require_range(f"housing.{key}", _number(table, key, "housing"))
    return Housing(
        **{attribute: float(table[key]) for key, (attribute, *_) in _PEDESTAL_KEYS.items()},
        sensor_angle_rad=_angle_rad("housing.sensor_angle_deg", _number(table, "sensor_angle_deg", "housing")),
        resonators=tuple(resonator_from_file(entry, f"housing.resonators[{i}]") for i, entry in enumerate(raw)),
        sources=_sources("housing.sources", table.get("sources", {}), keys),
    )


def housing_toml(housing: Housing) -> str:
    """The ``[housing]`` table of ``housing`` as TOML text (what ``housing_from_file`` reads back)."""

    def text(value: object) -> str:
        return repr(float(value)) if not isinstance(value, str) else json.dumps(value, ensure_ascii=False)

    def inline(sources: dict[str, str]) -> str:
        return "{ " + ", ".join(f"{key} = {text(value)}" for key, value in sources.items()) + " }"

    described = housing.describe()
    lines = ["[housing]"]
    lines += [f"{key} = {text(described[key])}" for key in (*_PEDESTAL_KEYS, "sensor_angle_deg")]
    lines.append(f"sources = {inline(housing.sources)}")
    for resonator in described["resonators"]:
        lines.append("\n[[housing.resonators]]")
        lines += [f"{key} = {text(resonator[key])}" for key in (*_RESONATOR_KEYS, "angle_deg")]
        lines.append(f"sources = {inline(resonator['sources'])}")
    return "\n".join(lines) + "\n"


def sawalhi_randall_housing(sensor_angle_deg: float = 180.0) -> Housing:
    """The anchor: pedestal 6.638 kg, 1.51e7 N/m, 2210.7 N s/m in x and y; one 1 kg resonator at 15 kHz,
    5 % (8.8826e9 N/m, 9424.8 N s/m) along the sensor, which sits at ``sensor_angle_deg``."""
    angle = math.radians(sensor_angle_deg)
    keys = {*_PEDESTAL_KEYS, "sensor_angle_deg"}
    sources = {key: SAWALHI_RANDALL for key in keys} | {"sensor_angle_deg": "chosen: CWRU's 12 o'clock"}
    resonator_sources = {key: SAWALHI_RANDALL for key in (*_RESONATOR_KEYS, "angle_deg")}
    resonator = Resonator(15_000.0, 0.05, 1.0, angle, dict(sorted(resonator_sources.items())))
    return Housing(6.638, 1.51e7, 1.51e7, 2210.7, 2210.7, angle, (resonator,), dict(sorted(sources.items())))


CWRU_FIT = "identified by `bearing-xcheck housing-fit normal_0_97.mat` (healthy, 48 kHz, DE; 2000-5500 Hz, rms 2.46 dB)"
CWRU_RESONATORS = ((2759.072360187907, 0.041645077532067275), (3192.7755771489747, 0.0574329609089233),
                   (3944.662869837403, 0.05790954336896395))
"""(f_r, ζ_r) of the three resonators identified on CWRU's healthy recording (``tests/test_housing_fit.py``
reruns the fit and holds these to it); masses 0.1 kg (chosen, see ``comparisons.studies.housing_fit``)."""


def cwru_housing() -> Housing:
    """The CWRU drive-end housing: the anchor's pedestal, the three identified resonators and the sensor,
    all along 180 deg (12 o'clock)."""
    base = sawalhi_randall_housing(180.0)
    sources = {"frequency_hz": CWRU_FIT, "damping_ratio": CWRU_FIT, "angle_deg": "chosen: along the sensor",
               "mass_kg": "chosen: 0.1 kg, light against the pedestal (not identifiable from an output-only spectrum)"}
    resonators = tuple(Resonator(f, zeta, 0.1, math.pi, dict(sorted(sources.items()))) for f, zeta in CWRU_RESONATORS)
    return Housing(base.pedestal_mass_kg, base.stiffness_x_n_m, base.stiffness_y_n_m, base.damping_x_n_s_m,
                   base.damping_y_n_s_m, math.pi, resonators, base.sources)
