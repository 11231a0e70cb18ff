"""Operating conditions of the bearing and settings of a simulation run."""

from __future__ import annotations

import math
from dataclasses import dataclass

from cases.validation import file_keys_by_attribute, require_file_range, require_int

SLIP_CLIP_SIGMAS = 4.0
"""Each ball's slip offset is clipped at this many standard deviations (``cases.slip``)."""
MAX_SLIP_JITTER = 0.15
"""The largest ball-pass interval jitter: clipped offsets of two neighbours differ by at most
2 x 4 σ = 4√2 jitter ball spacings (σ = jitter (2π/Z) / √2), 0.85 of a spacing here, so no two
balls can swap order (they could from 1 / (4√2) = 0.177 on). A case also refuses a jitter at
which neighbours could touch (``cases.slip.contact_free_jitter``, 0.073 for the 6205)."""

_RPM_TO_RAD_S = 2.0 * math.pi / 60.0

OPERATING_KEYS_TO_SI: dict[str, tuple[str, float]] = {
    "shaft_speed_rpm": ("shaft_speed_rad_s", _RPM_TO_RAD_S),
    "radial_load_n": ("radial_load_n", 1.0),
    "axial_load_n": ("axial_load_n", 1.0),
    "eccentric_load_n": ("eccentric_load_n", 1.0),
    "eccentricity_mm": ("eccentricity_m", 1e-3),
    "gravity_m_s2": ("gravity_m_s2", 1.0),
    "damping_n_s_m": ("damping_n_s_m", 1.0),
    "mass_kg": ("mass_kg", 1.0),
    "slip_jitter": ("slip_jitter", 1.0),
    "slip_correlation": ("slip_correlation", 1.0),
}
"""Case-file key of ``[operating]`` -> (OperatingConditions field, factor from the key's unit to SI)."""

SIMULATION_KEYS_TO_SI: dict[str, tuple[str, float]] = {
    "duration_s": ("duration_s", 1.0),
    "transient_s": ("transient_s", 1.0),
    "sampling_rate_hz": ("sampling_rate_hz", 1.0),
    "first_ball_angle_deg": ("first_ball_angle_rad", math.pi / 180.0),
    "seed": ("seed", 1),
}
"""Case-file key of ``[simulation]`` -> (SimulationSettings field, factor from the key's unit to SI)."""

_OPERATING_KEY_OF = file_keys_by_attribute(OPERATING_KEYS_TO_SI)
_SIMULATION_KEY_OF = file_keys_by_attribute(SIMULATION_KEYS_TO_SI)


@dataclass(frozen=True)
class OperatingConditions:
    """Loads, speed and the lumped parameters of Li et al. eq. (15).

    Frame: x along the radial load (the centre of the load zone), y 90 deg further in the
    direction of cage rotation; gravity acts on -y. ``eccentricity_m`` is e of eq. (4):
    a positive value removes that much deflection from every ball (a radial clearance),
    a negative one adds it (a preload). ``slip_jitter``: random slip of the balls, the standard
    deviation of the ball-pass interval (between two impacts at a point of the outer race) as a
    fraction of its mean (0: the periodic model; Randall and Antoni 2011 report 0.01-0.02); each
    ball's angle error per pass has σ = slip_jitter / √2 ball spacings, ``slip_correlation`` its
    correlation between consecutive passes (``cases.slip``). ``axial_load_n``: F_a on the inner
    ring along +z (the bearing axis); with it every ball carries load and the contact angle follows
    from the loads (``cases.load_state``). e adds to half the geometry's diametral clearance P_d:
    both remove deflection from every ball (``Case.radial_clearance_m`` = P_d / 2 + e).
    """

    shaft_speed_rad_s: float
    radial_load_n: float
    eccentric_load_n: float = 0.0
    eccentricity_m: float = 0.0
    gravity_m_s2: float = 9.81
    damping_n_s_m: float = 200.0
    mass_kg: float = 0.33
    slip_jitter: float = 0.0
    slip_correlation: float = 0.0
    axial_load_n: float = 0.0

    def __post_init__(self) -> None:
        """Check every field; messages name the ``[operating]`` key of a case file and its unit."""

        def check(attribute: str, **bounds: object) -> None:
            require_file_range("operating", attribute, getattr(self, attribute), _OPERATING_KEY_OF, **bounds)

        check("shaft_speed_rad_s", low=0.0, low_inclusive=False)
        check("radial_load_n", low=0.0)
        check("eccentric_load_n", low=0.0)
        check("eccentricity_m", low=-1e-4, high=1e-4)
        check("gravity_m_s2", low=0.0)
        check("damping_n_s_m", low=0.0)
        check("mass_kg", low=0.0, low_inclusive=False)
        check("slip_jitter", low=0.0, high=MAX_SLIP_JITTER,
              note="of the ball-pass interval; offsets clipped at 4 σ then keep neighbouring balls in order")
        check("slip_correlation", low=0.0, high=1.0, high_inclusive=False)
        check("axial_load_n", low=0.0, high=1e5, note="along +z; a load on -z is the same case mirrored")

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
    ``first_ball_angle_rad`` (θ_1 of eq. 2). ``seed``: the seed of the random slip (the same
    realisation in every model, ``cases.slip``).
    """

    duration_s: float = 0.4
    transient_s: float = 0.1
    sampling_rate_hz: float = 100_000.0
    first_ball_angle_rad: float = 0.0
    seed: int = 0

    def __post_init__(self) -> None:
        """Check every field; messages name the ``[simulation]`` key of a case file and its unit."""

        def check(attribute: str, **bounds: object) -> None:
            require_file_range("simulation", attribute, getattr(self, attribute), _SIMULATION_KEY_OF, **bounds)

        check("duration_s", low=0.0, high=100.0, low_inclusive=False)
        check("transient_s", low=0.0, high=self.duration_s, high_inclusive=False, note="shorter than duration_s")
        check("sampling_rate_hz", low=1_000.0, high=10_000_000.0)
        check("first_ball_angle_rad")
        require_int("simulation.seed", self.seed, low=0, high=2**63 - 1)

    @property
    def analysed_s(self) -> float:
        """Length of the steady-state part after the transient."""
        return self.duration_s - self.transient_s
