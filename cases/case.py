"""A named case: one bearing, its defects, its operating point and how to simulate it."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Any

from cases.agreement import AgreementTolerances
from cases.conditions import OperatingConditions, SimulationSettings
from cases.defects import PARTS, DefectShape, validate_defects
from cases.errors import CaseError
from cases.geometry import BearingGeometry
from cases.hertz import combined_constant_n_m15, inner_constant_n_m15, outer_constant_n_m15
from cases.housing import Housing
from cases.kinematics import cage_speed_rad_s, outer_race_frequency_hz
from cases.load_state import LoadState, bearing_load_state
from cases.slip import check_slip


@dataclass(frozen=True)
class Case:
    """Everything both fidelities need to simulate the same bearing the same way.

    ``agreement`` holds the cross-check tolerances a case file may set in ``[agreement]``; ``housing`` the
    pedestal, resonators and sensor of ``[housing]`` (``cases.housing``; None: the outer ring fixed, as in the paper).
    """

    name: str
    geometry: BearingGeometry
    operating: OperatingConditions
    defects: tuple[DefectShape, ...] = ()
    simulation: SimulationSettings = field(default_factory=SimulationSettings)
    agreement: AgreementTolerances = field(default_factory=AgreementTolerances)
    housing: Housing | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name.strip():
            raise CaseError(f"name: expected a non-empty string, got {self.name!r}")
        object.__setattr__(self, "defects", tuple(self.defects))
        validate_defects(self.defects, self.geometry)
        if self.geometry.contact_angle_rad != 0.0 and (self.geometry.diametral_clearance_m > 0.0
                                                       or self.operating.axial_load_n > 0.0):
            raise CaseError(
                f"geometry.contact_angle_deg: {math.degrees(self.geometry.contact_angle_rad):g} is outside the allowed "
                f"range [0, 0] with a diametral clearance or an axial load (the contact angle then follows from them)"
            )
        highest_line_hz = 5.0 * self.outer_race_frequency_hz
        if self.simulation.sampling_rate_hz < 20.0 * highest_line_hz:
            raise CaseError(
                f"simulation.sampling_rate_hz: {self.simulation.sampling_rate_hz:g} is outside the "
                f"allowed range [{20.0 * highest_line_hz:g}, 1e+07] (at least 20 x 5 f_o)"
            )
        if self.simulation.analysed_s * self.outer_race_frequency_hz < 10.0:
            raise CaseError(
                f"simulation.duration_s: {self.simulation.duration_s:g} leaves "
                f"{self.simulation.analysed_s:g} s after the transient; at least "
                f"{10.0 / self.outer_race_frequency_hz:.4g} s (10 ball-pass periods) are needed"
            )
        for index, resonator in enumerate(self.housing.resonators if self.housing else ()):
            if resonator.frequency_hz >= 0.25 * self.simulation.sampling_rate_hz:
                raise CaseError(
                    f"housing.resonators[{index}].frequency_hz: {resonator.frequency_hz:g} is outside the allowed range "
                    f"(0, {0.25 * self.simulation.sampling_rate_hz:g}) (below a quarter of simulation.sampling_rate_hz)"
                )
        check_slip(self)  # random slip: neighbours that cannot touch, an unloaded pass start (cases.slip)

    @property
    def radial_clearance_m(self) -> float:
        """c = P_d / 2 + e: the deflection every ball loses (half the diametral clearance plus eq. 4's e)."""
        return 0.5 * self.geometry.diametral_clearance_m + self.operating.eccentricity_m

    @cached_property
    def load_state(self) -> LoadState:
        """The healthy bearing's combined radial and axial equilibrium at rest (``cases.load_state``)."""
        return bearing_load_state(self)

    @property
    def contact_angle_rad(self) -> float:
        """α of the kinematics: the geometry's without an axial load, else the load-weighted α_j of ``load_state``."""
        if self.operating.axial_load_n == 0.0:
            return self.geometry.contact_angle_rad
        return self.load_state.mean_contact_angle_rad

    @property
    def cage_speed_rad_s(self) -> float:
        """ω_c of eq. (3), at the contact angle ``contact_angle_rad``."""
        return cage_speed_rad_s(self.geometry, self.operating.shaft_speed_rad_s, self.contact_angle_rad)

    @property
    def outer_race_frequency_hz(self) -> float:
        """f_o, the outer-race ball-pass frequency, at the contact angle ``contact_angle_rad``."""
        return outer_race_frequency_hz(self.geometry, self.operating.shaft_speed_hz, self.contact_angle_rad)

    @cached_property
    def inner_constant_n_m15(self) -> float:
        """K_i from Harris."""
        return inner_constant_n_m15(self.geometry)

    @cached_property
    def outer_constant_n_m15(self) -> float:
        """K_o from Harris."""
        return outer_constant_n_m15(self.geometry)

    @cached_property
    def combined_constant_n_m15(self) -> float:
        """K of eq. (12), from the same K_i and K_o the multibody model uses (each computed once per case)."""
        return combined_constant_n_m15(self.inner_constant_n_m15, self.outer_constant_n_m15)

    def defects_on(self, part: str) -> tuple[DefectShape, ...]:
        """The defects on ``part`` ("outer", "inner", "ball"; ``cases.defects.PARTS``), in file order."""
        if part not in PARTS:
            raise CaseError(f"part: {part!r} is not a part of the bearing; allowed: {list(PARTS)}")
        return tuple(defect for defect in self.defects if defect.part == part)

    def with_defects(self, defects: tuple[DefectShape, ...], name: str | None = None) -> Case:
        """The same case with other defects (and optionally another name)."""
        return replace(self, defects=tuple(defects), name=name or self.name)

    def describe(self) -> dict[str, Any]:
        """Plain numbers in report units (mm, deg, rpm) for reports and cache keys."""
        return {
            "name": self.name,
            "ball_count": self.geometry.ball_count,
            "ball_diameter_mm": self.geometry.ball_diameter_m * 1e3,
            "pitch_diameter_mm": self.geometry.pitch_diameter_m * 1e3,
            "contact_angle_deg": math.degrees(self.geometry.contact_angle_rad),
            "diametral_clearance_mm": self.geometry.diametral_clearance_m * 1e3,
            "loaded_contact_angle_deg": math.degrees(self.contact_angle_rad),
            "inner_groove_ratio": self.geometry.inner_groove_ratio,
            "outer_groove_ratio": self.geometry.outer_groove_ratio,
            "shaft_speed_rpm": self.operating.shaft_speed_rpm,
            "radial_load_n": self.operating.radial_load_n,
            "axial_load_n": self.operating.axial_load_n,
            "eccentric_load_n": self.operating.eccentric_load_n,
            "eccentricity_mm": self.operating.eccentricity_m * 1e3,
            "gravity_m_s2": self.operating.gravity_m_s2,
            "damping_n_s_m": self.operating.damping_n_s_m,
            "mass_kg": self.operating.mass_kg,
            "slip_jitter": self.operating.slip_jitter,
            "slip_correlation": self.operating.slip_correlation,
            "defects": [defect.describe() for defect in self.defects],
            "duration_s": self.simulation.duration_s,
            "transient_s": self.simulation.transient_s,
            "sampling_rate_hz": self.simulation.sampling_rate_hz,
            "seed": self.simulation.seed,
            "f_o_hz": self.outer_race_frequency_hz,
            "K_i_n_m15": self.inner_constant_n_m15,
            "K_o_n_m15": self.outer_constant_n_m15,
            "K_n_m15": self.combined_constant_n_m15,
            **({"housing": self.housing.describe()} if self.housing is not None else {}),
        }
