"""Combined radial and axial static equilibrium of a ball bearing (Jones; Harris & Kotzalas ch. 7).

The inner ring's centre moves by (x, y, z) from the centred position (frame of ``cases``, z the
bearing axis, m); the outer ring is fixed. For ball j at azimuth θ_j, with u_j = x cos θ_j +
y sin θ_j and the radial clearance c = P_d / 2 + e (``Case.radial_clearance_m``), the two groove
curvature centres are r_j = A - c + u_j apart radially and z apart axially, A = (f_i + f_o - 1) D_b:

    s_j = sqrt(r_j² + z²),   δ_j = s_j - A,   Q_j = K δ_j^{3/2},   tan α_j = z / r_j,

the load acting along the line of centres (n_j = (cos α_j cos θ_j, cos α_j sin θ_j, sin α_j)).
δ_j is evaluated as (u_j - c) + z² / (s_j + r_j), free of the cancellation in s_j - A, so that
z = 0 gives the radial model's δ_j = u_j - c bit for bit. Under a pure axial load with c = P_d / 2
every ball has cos α = A cos α_0 / s, α_0 the free contact angle of cos α_0 = 1 - P_d / (2 A).
Centrifugal and gyroscopic ball forces are neglected (quasi-static, as the lumped model).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from cases.errors import CaseError
from cases.hertz import hertz_deflection_m

if TYPE_CHECKING:  # Case imports this module: only its type here
    from cases.case import Case

_SCALE_M = 1e-6
"""The solver's unknowns are in micrometres: the displacements are of that order."""


@dataclass(frozen=True)
class LoadState:
    """The inner ring's displacement (m) and every ball's approach δ_j (m), load Q_j (N) and contact
    angle α_j (rad, the line of centres; also for an unloaded ball) at azimuth θ_j (rad)."""

    x_m: float
    y_m: float
    z_m: float
    ball_angle_rad: np.ndarray
    deflection_m: np.ndarray
    ball_load_n: np.ndarray
    contact_angle_rad: np.ndarray

    @property
    def max_ball_load_n(self) -> float:
        return float(self.ball_load_n.max())

    @property
    def mean_contact_angle_rad(self) -> float:
        """Σ Q_j α_j / Σ Q_j: the loaded balls drive the cage, so their load-weighted angle sets its speed
        (an assumption: each ball would roll at its own α_j; the cage makes them share one speed)."""
        total = float(self.ball_load_n.sum())
        return float(self.ball_load_n @ self.contact_angle_rad / total) if total > 0.0 else 0.0


def ball_contacts(centre_distance_m: float, clearance_m: float, x_m: float, y_m: float, z_m: float,
                  ball_angle_rad: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(δ_j, r_j, s_j, u_j) of every ball for the inner ring at (x, y, z): see the module docstring."""
    radial = x_m * np.cos(ball_angle_rad) + y_m * np.sin(ball_angle_rad)
    separation = centre_distance_m - clearance_m + radial
    distance = np.hypot(separation, z_m)
    with np.errstate(invalid="ignore", divide="ignore"):
        deflection = np.where(separation > 0.0, (radial - clearance_m) + z_m * z_m / (distance + separation),
                              distance - centre_distance_m)
    return deflection, separation, distance, radial


def load_state_at(centre_distance_m: float, clearance_m: float, constant_n_m15: float, x_m: float, y_m: float,
                  z_m: float, ball_angle_rad: np.ndarray) -> LoadState:
    """Every ball's δ_j, Q_j = K δ_j^{3/2} and α_j for the inner ring held at (x, y, z)."""
    deflection, separation, _, _ = ball_contacts(centre_distance_m, clearance_m, x_m, y_m, z_m, ball_angle_rad)
    loads = constant_n_m15 * np.clip(deflection, 0.0, None) ** 1.5
    return LoadState(float(x_m), float(y_m), float(z_m), ball_angle_rad, deflection, loads,
                     np.arctan2(z_m, separation))


def _forces_and_jacobian(centre_distance_m: float, clearance_m: float, constant: float, position_m: np.ndarray,
                         angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Σ_j Q_j n_j (N) and its derivative by (x, y, z) (N/m): J = Σ_j [Q'_j n_j n_jᵀ + Q_j (P_j - n_j n_jᵀ) / s_j],
    P_j = d(r_j g_j, z)/d(x, y, z) with g_j = (cos θ_j, sin θ_j)."""
    deflection, separation, distance, _ = ball_contacts(centre_distance_m, clearance_m, *position_m, angles)
    approach = np.clip(deflection, 0.0, None)
    load = constant * approach**1.5
    stiffness = 1.5 * constant * np.sqrt(approach)
    safe = np.where(distance > 0.0, distance, 1.0)
    cos_a, sin_a = separation / safe, position_m[2] / safe
    normal = np.stack([cos_a * np.cos(angles), cos_a * np.sin(angles), sin_a])  # 3 x Z
    radial = np.stack([np.cos(angles), np.sin(angles), np.zeros_like(angles)])
    projector = np.einsum("iz,jz->zij", radial, radial)
    projector[:, 2, 2] = 1.0
    outer = np.einsum("iz,jz->zij", normal, normal)
    jacobian = np.einsum("z,zij->ij", stiffness, outer) + np.einsum("z,zij->ij", load / safe, projector - outer)
    return normal @ load, jacobian


def pure_axial_offset_m(centre_distance_m: float, clearance_m: float, constant_n_m15: float, ball_count: int,
                        axial_load_n: float) -> float:
    """z of the inner ring under a pure axial load: Z K δ^{3/2} sin α = F_a on every ball alike (brentq in z)."""
    separation = centre_distance_m - clearance_m

    def excess(z_m: float) -> float:
        distance = math.hypot(separation, z_m)
        approach = max((-clearance_m) + z_m * z_m / (distance + separation), 0.0)
        return ball_count * constant_n_m15 * approach**1.5 * z_m / distance - axial_load_n

    first_contact_m = math.sqrt(max(centre_distance_m**2 - separation**2, 0.0))  # A sin α_0
    high = first_contact_m + 1e-3 * centre_distance_m
    while excess(high) < 0.0:
        high = first_contact_m + 2.0 * (high - first_contact_m)
        if high > 2.0 * centre_distance_m:
            raise CaseError(f"operating.axial_load_n: {axial_load_n:g} N cannot be carried by the raceway grooves "
                            f"(no axial position below 2 A = {2e3 * centre_distance_m:.4g} mm balances it)")
    from scipy.optimize import brentq  # scipy loads when a load state is solved, not with ``cases``

    return brentq(excess, 0.0, high, xtol=1e-18, rtol=1e-15)


def solve_load_state(centre_distance_m: float, clearance_m: float, constant_n_m15: float,
                     load_n: tuple[float, float, float], ball_angle_rad: np.ndarray) -> LoadState:
    """The (x, y, z) at which the balls carry ``load_n`` = (F_x, F_y, F_z) on the inner ring (N).

    F_z = 0 keeps z = 0 (the grooves are symmetric). The equilibrium is the minimum of the potential
    V = Σ_j (2/5) K max(δ_j, 0)^{5/2} - F · (x, y, z), convex because each δ_j is the length of an
    affine function of the displacement minus A; its gradient is the force residual and its Hessian
    the contact stiffness. A trust-region Newton method (``trust-exact``) therefore converges from
    any start, also where a clearance leaves one ball, or none, loaded at the start (the Hessian is
    singular there); it starts from the pure axial solution and Stribeck's radial estimate, and
    ``least_squares`` (Levenberg-Marquardt) polishes the root. The residual (1e-9 of the load, 1e-9 N
    at least), not the solvers' flags, decides; a CaseError gives the loads and the residual otherwise.
    """
    from scipy.optimize import least_squares, minimize  # loaded when solved, not with ``cases``

    external = np.asarray(load_n, dtype=float)
    ball_count = len(ball_angle_rad)
    radial_n = float(np.hypot(external[0], external[1]))
    tolerance_n = 1e-9 * max(float(np.linalg.norm(external)), 1.0)
    axial_m = (pure_axial_offset_m(centre_distance_m, clearance_m, constant_n_m15, ball_count, external[2])
               if external[2] > 0.0 else 0.0)
    free = 3 if external[2] > 0.0 else 2

    def full(position_um: np.ndarray) -> np.ndarray:
        position = np.zeros(3)
        position[:free] = position_um * _SCALE_M
        return position

    def potential(position_um: np.ndarray) -> float:  # N µm
        deflection, *_ = ball_contacts(centre_distance_m, clearance_m, *full(position_um), ball_angle_rad)
        energy = 0.4 * constant_n_m15 * np.sum(np.clip(deflection, 0.0, None) ** 2.5) / _SCALE_M
        return float(energy - external[:free] @ position_um)

    def residual(position_um: np.ndarray) -> np.ndarray:
        forces, _ = _forces_and_jacobian(centre_distance_m, clearance_m, constant_n_m15, full(position_um), ball_angle_rad)
        return (forces - external)[:free]

    def jacobian(position_um: np.ndarray) -> np.ndarray:
        _, matrix = _forces_and_jacobian(centre_distance_m, clearance_m, constant_n_m15, full(position_um), ball_angle_rad)
        return matrix[:free, :free] * _SCALE_M

    direction = external[:2] / radial_n if radial_n > 0.0 else np.zeros(2)
    stribeck_m = hertz_deflection_m(4.37 * radial_n / ball_count, constant_n_m15) + max(clearance_m, 0.0)
    start = np.append(direction * stribeck_m, axial_m)[:free] / _SCALE_M
    minimum = minimize(potential, start, jac=residual, hess=jacobian, method="trust-exact",
                       options={"gtol": 0.1 * tolerance_n, "maxiter": 500})
    polished = least_squares(residual, minimum.x, jac=jacobian, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15,
                             max_nfev=100)
    position = min((minimum.x, polished.x), key=lambda p: float(np.max(np.abs(residual(p)))))
    worst = float(np.max(np.abs(residual(position))))
    if worst > tolerance_n:
        raise CaseError(
            f"operating: no static equilibrium for the loads F = ({external[0]:g}, {external[1]:g}, {external[2]:g}) N "
            f"with the radial clearance {clearance_m * 1e6:g} µm (largest force residual {worst:.3g} N)"
        )
    x, y, z = full(position)
    return load_state_at(centre_distance_m, clearance_m, constant_n_m15, x, y, z, ball_angle_rad)


def bearing_load_state(case: Case) -> LoadState:
    """The healthy bearing's combined equilibrium under the case's loads at rest: F_r on +x, the
    weight m g on -y, F_a on +z (the eccentric load turns and is left out, as in ``cases.static``);
    ball 1 at the first ball angle. Refuses a contact that reaches a groove's land."""
    geometry, operating = case.geometry, case.operating
    angles = case.simulation.first_ball_angle_rad + geometry.ball_spacing_rad * np.arange(geometry.ball_count)
    loads = (operating.radial_load_n, -operating.mass_kg * operating.gravity_m_s2, operating.axial_load_n)
    state = solve_load_state(geometry.curvature_centre_distance_m, case.radial_clearance_m,
                             case.combined_constant_n_m15, loads, angles)
    land_rad = min(math.acos(1.0 - geometry.shoulder_height_m / radius)
                   for radius in (geometry.inner_groove_radius_m, geometry.outer_groove_radius_m))
    steepest = float(np.max(state.contact_angle_rad[state.ball_load_n > 0.0], initial=0.0))
    if steepest > land_rad:
        raise CaseError(
            f"operating.axial_load_n: {operating.axial_load_n:g} is outside the allowed range for this bearing: "
            f"it turns the contact to {math.degrees(steepest):.3g} deg, beyond the groove's land at "
            f"{math.degrees(land_rad):.3g} deg"
        )
    return state
