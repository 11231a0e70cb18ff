"""The spatial model's inner contact at a contact angle: a ball in the inner ring's groove torus, Hertz-exact.

Exudyn's ObjectContactSphereTorus gives the Hertz force only for a ball in the torus plane (off it,
1.11 x at 2 deg, 3.1 x at 8 deg and a sideways part: ``tests/test_multibody_axial.py``), so a case
with an axial load uses this law instead: one ObjectGenericODE2 over the ring's and the balls' nodes
(numba force and Jacobian, one Python call per evaluation for all balls) and one sensor of the
balls' forces.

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


@numba.njit(cache=True)
def _ball_from_ring(reference_m, q, q_t, ball, displacement, velocity) -> None:
    """Fill ``displacement`` (m) and ``velocity`` (m/s) with ball ``ball``'s centre relative to the ring's."""
    for k in range(3):
        displacement[k] = reference_m[ball, k] + q[6 * ball + k] - reference_m[0, k] - q[k]
        velocity[k] = q_t[6 * ball + k] - q_t[k]


@numba.njit(cache=True)
def _spring_force_n(parameters, displacement, velocity) -> np.ndarray:
    """``inner_spring_force_n`` with the law's five parameters from ``parameters``."""
    return inner_spring_force_n(displacement, velocity, parameters[0], parameters[1], parameters[2],
                                parameters[3], parameters[4])


@numba.njit(cache=True)
def rings_balls_force(parameters, reference_m, q, q_t, magnitudes_n) -> np.ndarray:
    """Generalized forces on the ring's and the balls' coordinates (6 per node, the ring first; the
    rotations get none); ``reference_m`` (1 + balls, 3) the nodes' reference positions; each ball's
    force magnitude goes to ``magnitudes_n``."""
    nodes = reference_m.shape[0]
    forces = np.zeros(6 * nodes)
    displacement, velocity = np.empty(3), np.empty(3)
    for ball in range(1, nodes):
        _ball_from_ring(reference_m, q, q_t, ball, displacement, velocity)
        force = _spring_force_n(parameters, displacement, velocity)
        for k in range(3):
            forces[6 * ball + k] -= force[k]
            forces[k] += force[k]
        magnitudes_n[ball - 1] = math.sqrt(force[0] ** 2 + force[1] ** 2 + force[2] ** 2)
    return forces


@numba.njit(cache=True)
def rings_balls_jacobian(parameters, reference_m, q, q_t, factor_q, factor_q_t) -> np.ndarray:
    """-(f_q dF/dq + f_q_t dF/dq_t) by forward differences of each ball's force in its displacement and
    velocity from the ring (the ring's and the ball's blocks with opposite signs)."""
    nodes = reference_m.shape[0]
    jacobian = np.zeros((6 * nodes, 6 * nodes))
    displacement, velocity = np.empty(3), np.empty(3)
    step_q, step_v = 1e-10, 1e-5
    for ball in range(1, nodes):
        _ball_from_ring(reference_m, q, q_t, ball, displacement, velocity)
        base = _spring_force_n(parameters, displacement, velocity)
        for k in range(3):
            for kind in range(2):
                if kind == 0:
                    displacement[k] += step_q
                else:
                    velocity[k] += step_v
                bumped = _spring_force_n(parameters, displacement, velocity)
                if kind == 0:
                    displacement[k] -= step_q
                    weight = factor_q / step_q
                else:
                    velocity[k] -= step_v
                    weight = factor_q_t / step_v
                for row in range(3):
                    derivative = weight * (bumped[row] - base[row])  # d(connector force) / d(ball - ring)
                    jacobian[6 * ball + row, 6 * ball + k] += derivative  # ball: -force
                    jacobian[6 * ball + row, k] -= derivative
                    jacobian[row, 6 * ball + k] -= derivative  # ring: +force
                    jacobian[row, k] += derivative
    return jacobian


def add_inner_torus_contacts(mbs, case: Case, damping_n_s_m: float, ring_node: int, ring_position_m: np.ndarray,
                             ball_nodes: list[int], ball_positions_m: list[np.ndarray]) -> int:
    """The inner contacts of ``ball_nodes`` with the ring as one ObjectGenericODE2 (numba force and
    Jacobian); returns a sensor recording every ball's contact force magnitude (N) at the converged step
    (one Python call per step: a sensor per ball cost 15 % of the run)."""
    from multibody.engine import items

    geometry = case.geometry
    parameters = np.array([geometry.inner_raceway_radius_m - case.radial_clearance_m + geometry.inner_groove_radius_m,
                           geometry.inner_groove_radius_m, geometry.ball_radius_m, case.inner_constant_n_m15,
                           damping_n_s_m])
    reference = np.ascontiguousarray([ring_position_m, *ball_positions_m], dtype=float)
    magnitudes = np.zeros(len(ball_nodes))

    def force(mbs_, t, item, q, q_t):
        return rings_balls_force(parameters, reference, np.asarray(q), np.asarray(q_t), magnitudes)

    def jacobian(mbs_, t, item, q, q_t, factor_q, factor_q_t):
        return rings_balls_jacobian(parameters, reference, np.asarray(q), np.asarray(q_t), factor_q, factor_q_t)

    mbs.AddObject(items.ObjectGenericODE2(nodeNumbers=[ring_node, *ball_nodes], forceUserFunction=force,
                                          jacobianUserFunction=jacobian, visualization=items.VObjectGenericODE2(show=False)))

    def sensor(mbs_, t, sensors, factors, configuration) -> np.ndarray:
        return magnitudes.copy()

    return mbs.AddSensor(items.SensorUserFunction(sensorUserFunction=sensor, storeInternal=True))
