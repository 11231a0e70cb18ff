"""Healthy static estimate used as the initial state (not a result; the dynamics start from it).

Solves Σ_j K δ_j^1.5 (cos θ_j, sin θ_j) = (F_r, -m g), δ_j = x cos θ_j + y sin θ_j - e, with the
combined constant K of eq. (12) from the same K_i and K_o the contacts use; frame of ``cases``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import fsolve

from cases import Case


@dataclass(frozen=True)
class StaticEstimate:
    """Shaft-centre deflection (m), ball angles (rad), ball loads (N) and each ball's outer-contact
    deflection (Q / K_o)^(2/3) (m)."""

    x_m: float
    y_m: float
    ball_angle_rad: np.ndarray
    ball_load_n: np.ndarray
    outer_deflection_m: np.ndarray


def healthy_static_estimate(case: Case) -> StaticEstimate:
    """The rest position of the shaft under the radial load and gravity, no defects."""
    count = case.geometry.ball_count
    angles = case.simulation.first_ball_angle_rad + 2.0 * np.pi * np.arange(count) / count
    constant = case.combined_constant_n_m15
    external = np.array([case.operating.radial_load_n, -case.operating.mass_kg * case.operating.gravity_m_s2])
    scale = 1e-6

    def loads(position_m: np.ndarray) -> np.ndarray:
        deflection = position_m[0] * np.cos(angles) + position_m[1] * np.sin(angles) - case.operating.eccentricity_m
        return constant * np.clip(deflection, 0.0, None) ** 1.5

    def residual(position_um: np.ndarray) -> np.ndarray:
        q = loads(position_um * scale)
        return (np.array([q @ np.cos(angles), q @ np.sin(angles)]) - external) / max(np.hypot(*external), 1e-9)

    norm = np.hypot(*external)
    guess_m = (4.37 * max(norm, 1e-9) / count / constant) ** (2.0 / 3.0) + max(case.operating.eccentricity_m, 0.0)
    direction = external / max(norm, 1e-12)
    solution = fsolve(residual, guess_m / scale * direction, xtol=1e-13) * scale
    ball_load = loads(solution)
    return StaticEstimate(
        float(solution[0]),
        float(solution[1]),
        angles,
        ball_load,
        (ball_load / case.outer_constant_n_m15) ** (2.0 / 3.0),
    )
