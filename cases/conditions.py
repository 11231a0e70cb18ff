"""Operating conditions of the bearing and settings of a simulation run."""

from __future__ import annotations

import math
from dataclasses import dataclass

from cases.validation import require_range


@dataclass(frozen=True)
class OperatingConditions:
    """Loads, speed and the lumped parameters of Li et al. eq. (15).

    Frame: x along the radial load (the centre of the load zone), y 90 deg further in the
    direction of cage rotation; gravity acts on -y. ``eccentricity_m`` is e of eq. (4):
    a positive value removes that much deflection from every ball (a radial clearance),
    a negative one adds it (a preload).
    """

    shaft_speed_rad_s: float
    radial_load_n: float
    eccentric_load_n: float = 0.0
    eccentricity_m: float = 0.0
    gravity_m_s2: float = 9.81
    damping_n_s_m: float = 200.0
    mass_kg: float = 0.33

    def __post_init__(self) -> None:
        require_range(
            "operating.shaft_speed_rad_s", self.shaft_speed_rad_s, low=0.0, low_inclusive=False
        )
        require_range("operating.radial_load_n", self.radial_load_n, low=0.0)
        require_range("operating.eccentric_load_n", self.eccentric_load_n, low=0.0)
        require_range("operating.eccentricity_m", self.eccentricity_m, low=-1e-4, high=1e-4)
        require_range("operating.gravity_m_s2", self.gravity_m_s2, low=0.0)
        require_range("operating.damping_n_s_m", self.damping_n_s_m, low=0.0)
        require_range("operating.mass_kg", self.mass_kg, low=0.0, low_inclusive=False)

    @property
    def shaft_speed_hz(self) -> float:
        return self.shaft_speed_rad_s / (2.0 * math.pi)

    @property
    def shaft_speed_rpm(self) -> float:
        return self.shaft_speed_rad_s * 60.0 / (2.0 * math.pi)


@dataclass(frozen=True)
class SimulationSettings:
    """Duration, the start-up transient discarded before analysis, and the output rate.

    The initial state is x = y = 0, v = 0 (Li et al. Table 1); ball 1 starts at
    ``first_ball_angle_rad`` (θ_1 of eq. 2).
    """

    duration_s: float = 0.4
    transient_s: float = 0.1
    sampling_rate_hz: float = 100_000.0
    first_ball_angle_rad: float = 0.0

    def __post_init__(self) -> None:
        require_range("simulation.duration_s", self.duration_s, low=0.0, high=100.0, low_inclusive=False)
        require_range(
            "simulation.transient_s",
            self.transient_s,
            low=0.0,
            high=self.duration_s,
            high_inclusive=False,
        )
        require_range(
            "simulation.sampling_rate_hz", self.sampling_rate_hz, low=1_000.0, high=10_000_000.0
        )
        require_range("simulation.first_ball_angle_rad", self.first_ball_angle_rad)

    @property
    def analysed_s(self) -> float:
        """Length of the steady-state part after the transient."""
        return self.duration_s - self.transient_s
