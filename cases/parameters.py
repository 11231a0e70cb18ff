"""Parameter sets: named bases a case starts from, every value with its source.

Kept apart from the models (as PyBaMM keeps parameter sets apart from its models).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cases.conditions import OperatingConditions, SimulationSettings
from cases.errors import CaseError
from cases.geometry import BearingGeometry

PAPER = "Li et al. 2022, Nonlinear Dynamic Characteristics of Rolling Bearings with Multiple Defects"


@dataclass(frozen=True)
class ParameterSet:
    """A bearing, its operating point and default simulation settings, with sources per value."""

    name: str
    geometry: BearingGeometry
    operating: OperatingConditions
    simulation: SimulationSettings
    sources: dict[str, str]


def paper_6205() -> ParameterSet:
    """The NSK 6205 of Li et al. Table 1, with the values the paper leaves unstated chosen."""
    geometry = BearingGeometry(
        ball_count=9,
        ball_diameter_m=7.94e-3,
        pitch_diameter_m=39.04e-3,
        contact_angle_rad=0.0,
        inner_groove_ratio=0.52,
        outer_groove_ratio=0.53,
        outer_ring_diameter_m=52e-3,
        bore_diameter_m=25e-3,
        ring_width_m=15e-3,
        elastic_modulus_pa=206e9,
        poisson_ratio=0.3,
        ball_density_kg_m3=7850.0,
    )
    operating = OperatingConditions(
        shaft_speed_rad_s=1800.0 * 2.0 * math.pi / 60.0,
        radial_load_n=100.0,
        eccentric_load_n=0.0,
        eccentricity_m=0.0,
        gravity_m_s2=9.81,
        damping_n_s_m=200.0,
        mass_kg=0.33,
    )
    sources = {
        "ball_count": f"{PAPER}, Table 1",
        "ball_diameter_m": f"{PAPER}, Table 1 (7.94 mm)",
        "pitch_diameter_m": f"{PAPER}, Table 1 (39.04 mm)",
        "contact_angle_rad": "chosen: 0 (deep-groove ball bearing under pure radial load)",
        "inner_groove_ratio": "chosen: 0.52, a common deep-groove value (Harris & Kotzalas 2007)",
        "outer_groove_ratio": "chosen: 0.53, a common deep-groove value (Harris & Kotzalas 2007)",
        "outer_ring_diameter_m": "catalogue 6205: 52 mm",
        "bore_diameter_m": "catalogue 6205: 25 mm",
        "ring_width_m": "catalogue 6205: 15 mm",
        "elastic_modulus_pa": f"{PAPER}, FE model section (bearing steel, 206 GPa)",
        "poisson_ratio": f"{PAPER}, FE model section (bearing steel, 0.3)",
        "ball_density_kg_m3": f"{PAPER}, FE model section (bearing steel, 7850 kg/m^3)",
        "shaft_speed_rad_s": f"{PAPER}, Table 1 (1800 rpm)",
        "radial_load_n": "chosen: 100 N along +x (eq. 15 has F_r on x; the paper states no value)",
        "eccentric_load_n": "chosen: 0 (the paper states no value)",
        "eccentricity_m": "chosen: 0 (the paper states no value; clearance is its future work)",
        "gravity_m_s2": "chosen: 9.81 on -y (eq. 15)",
        "damping_n_s_m": f"{PAPER}, Table 1 (200 N s/m)",
        "mass_kg": f"{PAPER}, Table 1 (0.33 kg)",
        "initial_state": f"{PAPER}, Table 1 (0 mm, 0 mm/s)",
        "duration_s": "chosen: 0.4 s, of which 0.1 s start-up transient is discarded",
        "sampling_rate_hz": "chosen: 100 kHz, far above the contact resonance (~2 kHz), so no aliasing",
    }
    return ParameterSet("paper-6205", geometry, operating, SimulationSettings(), sources)


PARAMETER_SETS = {"paper-6205": paper_6205}


def parameter_set(name: str) -> ParameterSet:
    """The built-in base called ``name``; a CaseError lists the known ones otherwise."""
    if name not in PARAMETER_SETS:
        raise CaseError(f"base: unknown parameter set {name!r}; allowed: {sorted(PARAMETER_SETS)}")
    return PARAMETER_SETS[name]()
