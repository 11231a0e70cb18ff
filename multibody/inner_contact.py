"""The spatial model's inner contact at a contact angle: a ball in the inner ring's groove torus, Hertz-exact.

Exudyn's ObjectContactSphereTorus gives the Hertz force only for a ball in the torus plane (off it,
1.11 x at 2 deg, 3.1 x at 8 deg and a sideways part: ``tests/test_multibody_axial.py``), so a case
with an axial load uses this law instead, as the force user function of an
ObjectConnectorCartesianSpringDamper between the ring's centre (marker 0) and the ball's (marker 1).

Frame of ``cases``, SI. With the ring's tilts held its groove-centre circle has radius R_c = R_i +
r_gi - c (c = P_d / 2 + e) about the ring's centre in a plane normal to z. For the ball at d = c_ball
- c_ring: P the circle's point nearest to it, w = d - P, n = w / |w|, δ = |w| + r - r_gi (as
``multibody.outer_contact`` for the outer torus), and the force on the ball is -(K_i δ^1.5 + d_c δ̇) n
for δ > 0 (d_c the linear contact damping, δ̇ = n · ḋ), 0 otherwise; no friction.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from cases import Case


@numba.njit(cache=True)
def inner_spring_force_n(displacement_m: np.ndarray, velocity_m_s: np.ndarray, centre_radius_m: float,
                         groove_radius_m: float, ball_radius_m: float, constant_n_m15: float,
                         damping_n_s_m: float) -> np.ndarray:
    """The connector's force (N): +(K δ^1.5 + d_c δ̇) n, so that the ball (marker 1) gets -(...) n."""
    dx, dy, dz = displacement_m[0], displacement_m[1], displacement_m[2]
    rho = math.hypot(dx, dy)
    wx, wy, wz = dx - centre_radius_m * dx / rho, dy - centre_radius_m * dy / rho, dz
    length = math.sqrt(wx * wx + wy * wy + wz * wz)
    overlap = length + ball_radius_m - groove_radius_m
    force = np.zeros(3)
    if overlap <= 0.0:
        return force
    nx, ny, nz = wx / length, wy / length, wz / length
    rate = nx * velocity_m_s[0] + ny * velocity_m_s[1] + nz * velocity_m_s[2]
    magnitude = constant_n_m15 * overlap ** 1.5 + damping_n_s_m * rate
    force[0], force[1], force[2] = magnitude * nx, magnitude * ny, magnitude * nz
    return force


def inner_torus_user_function(case: Case, damping_n_s_m: float):
    """The ObjectConnectorCartesianSpringDamper force user function of ``case``'s inner groove torus."""
    geometry = case.geometry
    parameters = (geometry.inner_raceway_radius_m - case.radial_clearance_m + geometry.inner_groove_radius_m,
                  geometry.inner_groove_radius_m, geometry.ball_radius_m, case.inner_constant_n_m15, damping_n_s_m)

    def force(mbs, t, item, displacement, velocity, stiffness, damping, offset) -> np.ndarray:
        return inner_spring_force_n(np.asarray(displacement), np.asarray(velocity), *parameters)

    return force
