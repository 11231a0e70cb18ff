"""Static equilibrium of the healthy bearing at rest: shaft deflection and ball loads.

Shared by both fidelities: the lumped model starts from it, the multibody model builds its
initial state from it (the multibody model's own rest position is an Exudyn result checked
against it). Frame of ``cases``; SI units. ``static_equilibrium`` is the radial one (x, y; the
paper's planar model, the axial load left out); ``combined_equilibrium`` adds the axial
displacement z and each ball's contact angle (``cases.load_state``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import fsolve

from cases.case import Case
from cases.errors import CaseError
from cases.hertz import hertz_deflection_m
from cases.load_state import LoadState


@dataclass(frozen=True)
class StaticEquilibrium:
    """Shaft-centre deflection (m) and the Hertz load of every ball (N) at θ_1 = first ball angle."""

    x_m: float
    y_m: float
    ball_angle_rad: np.ndarray
    ball_load_n: np.ndarray

    @property
    def max_ball_load_n(self) -> float:
        return float(self.ball_load_n.max())


def ball_loads_n(case: Case, x_m: float, y_m: float, ball_angle_rad: np.ndarray) -> np.ndarray:
    """Q_j = K δ_j^{3/2} with δ_j = x cos θ_j + y sin θ_j - c (eqs 1, 4, 11; c = P_d / 2 + e), no defect."""
    deflection = x_m * np.cos(ball_angle_rad) + y_m * np.sin(ball_angle_rad) - case.radial_clearance_m
    return case.combined_constant_n_m15 * np.clip(deflection, 0.0, None) ** 1.5


def static_equilibrium(case: Case) -> StaticEquilibrium:
    """Solve Q_x = F_r, Q_y = -m g (eq. 15 at rest, F_e = 0) for the healthy bearing, radial only (z = 0)."""
    geometry = case.geometry
    angles = case.simulation.first_ball_angle_rad + 2.0 * math.pi * np.arange(geometry.ball_count) / geometry.ball_count
    external = np.array([case.operating.radial_load_n, -case.operating.mass_kg * case.operating.gravity_m_s2])
    scale = 1e-6

    def residual(position_um: np.ndarray) -> np.ndarray:
        loads = ball_loads_n(case, position_um[0] * scale, position_um[1] * scale, angles)
        return np.array([loads @ np.cos(angles), loads @ np.sin(angles)]) - external

    load_n = float(np.hypot(*external))
    guess = hertz_deflection_m(4.37 * max(load_n, 1e-9) / geometry.ball_count, case.combined_constant_n_m15) / scale
    direction = external / max(load_n, 1e-12)
    start = guess * direction + case.radial_clearance_m / scale * direction
    solution, _, converged, message = fsolve(residual, start, full_output=True, xtol=1e-12)
    # fsolve may stop on "not making good progress" at a root it already holds (e.g. no gravity,
    # y = 0 by symmetry): the residual, not its flag, decides (1e-9 of the load, 1e-9 N at least).
    balanced = float(np.max(np.abs(residual(solution)))) <= 1e-9 * max(load_n, 1.0)
    if converged != 1 and not balanced:
        raise CaseError(f"case {case.name!r}: no static equilibrium of the healthy bearing found ({message.strip()})")
    x, y = solution * scale
    return StaticEquilibrium(float(x), float(y), angles, ball_loads_n(case, x, y, angles))


def combined_equilibrium(case: Case) -> LoadState:
    """The inner ring's (x, y, z), every ball's δ_j, Q_j and contact angle α_j under F_r (+x), m g (-y) and
    F_a (+z) at rest (Jones/Harris, ``cases.load_state``); computed once per case (``Case.load_state``).
    Without an axial load z = 0 and it equals ``static_equilibrium`` (test)."""
    return case.load_state
