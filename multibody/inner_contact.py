"""The spatial model's inner contact: every ball against the inner ring's groove torus, Hertz-exact off its
plane too, and, for a notched inner ring, against its height field in the ring's rotating frame.

Exudyn's ObjectContactSphereTorus gives the Hertz force only for a ball in the torus plane (off it,
1.11 x at 2 deg, 3.1 x at 8 deg and a sideways part: ``tests/test_multibody_axial.py``), so a case
with an axial load or with inner-race defects (issue 19) uses this contact instead: one
ObjectGenericODE2 over the ring's and the balls' nodes (numba force and Jacobian, one Python call per
evaluation for all balls) and one sensor of the balls' forces. The law is
``multibody.inner_raceway.connector_force_n``: on the intact torus -(K_i δ^1.5 + d_c δ̇) n on the ball
(δ the exact torus penetration, n the contact normal; no friction), over a defect the strips of the
contact that the field leaves without material drop out. Compiled per process (``cache=False``, as
``multibody.outer_contact``): numba's cache of a caller keys on its own file only, so a cached caller would
keep an edited ``multibody.inner_raceway``'s old kernel.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from cases import Case
from multibody.ball_surface import PIT_COLUMNS, global_pits
from multibody.inner_raceway import FIELD_EXIT, RING_ROTATION, InnerContactLaw, inner_contact_law, pitted_connector_force_n


@numba.njit(cache=False)
def _ball_from_ring(reference_m, q, q_t, ball, displacement, velocity) -> None:
    """Fill ``displacement`` (m) and ``velocity`` (m/s) with ball ``ball``'s centre relative to the ring's."""
    for k in range(3):
        displacement[k] = reference_m[ball, k] + q[6 * ball + k] - reference_m[0, k] - q[k]
        velocity[k] = q_t[6 * ball + k] - q_t[k]


@numba.njit(cache=False)
def rings_balls_force(parameters, grid_m, step_fraction, rough_prefix, reference_m, q, q_t, magnitudes_n,
                      pit_table) -> np.ndarray:
    """Generalized forces on the ring's and the balls' coordinates (6 per node, the ring first; the
    rotations get none); ``reference_m`` (1 + balls, 3) the nodes' reference positions, the ring's rotation
    about z its coordinate RING_ROTATION; each ball's force magnitude goes to ``magnitudes_n``; ``pit_table`` the
    balls' pits in their body frames (``multibody.ball_surface``), turned by each ball node's rotation."""
    nodes = reference_m.shape[0]
    forces = np.zeros(6 * nodes)
    pits = global_pits(pit_table, q[6:])
    displacement, velocity = np.empty(3), np.empty(3)
    for ball in range(1, nodes):
        _ball_from_ring(reference_m, q, q_t, ball, displacement, velocity)
        force = pitted_connector_force_n(parameters, grid_m, step_fraction, rough_prefix, displacement, velocity,
                                         q[RING_ROTATION], pits[ball - 1])
        for k in range(3):
            forces[6 * ball + k] -= force[k]
            forces[k] += force[k]
        magnitudes_n[ball - 1] = math.sqrt(force[0] ** 2 + force[1] ** 2 + force[2] ** 2)
    return forces


@numba.njit(cache=False)
def rings_balls_jacobian(parameters, grid_m, step_fraction, rough_prefix, reference_m, q, q_t, factor_q,
                         factor_q_t, pit_table) -> np.ndarray:
    """-(f_q dF/dq + f_q_t dF/dq_t) by forward differences of each ball's force in its displacement and
    velocity from the ring (the ring's and the ball's blocks with opposite signs; the ring's prescribed
    rotation and the pits' turning with the balls' are left out)."""
    nodes = reference_m.shape[0]
    pits = global_pits(pit_table, q[6:])
    jacobian = np.zeros((6 * nodes, 6 * nodes))
    displacement, velocity = np.empty(3), np.empty(3)
    step_q, step_v = 1e-10, 1e-5
    angle = q[RING_ROTATION]
    for ball in range(1, nodes):
        _ball_from_ring(reference_m, q, q_t, ball, displacement, velocity)
        base = pitted_connector_force_n(parameters, grid_m, step_fraction, rough_prefix, displacement, velocity, angle,
                                        pits[ball - 1])
        for k in range(3):
            for kind in range(2):
                if kind == 0:
                    displacement[k] += step_q
                else:
                    velocity[k] += step_v
                bumped = pitted_connector_force_n(parameters, grid_m, step_fraction, rough_prefix, displacement, velocity,
                                                  angle, pits[ball - 1])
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
                             ball_nodes: list[int], ball_positions_m: list[np.ndarray],
                             law: InnerContactLaw | None = None, refusal: dict[str, str] | None = None,
                             pit_table: np.ndarray | None = None) -> int:
    """The inner contacts of ``ball_nodes`` with the ring as one ObjectGenericODE2 (numba force and
    Jacobian; ``law`` the notched ring's, default the intact torus of ``case``); returns a sensor recording
    every ball's contact force magnitude (N) at the converged step (one Python call per step: a sensor per
    ball cost 15 % of the run). A converged step whose contact left the law's field fills ``refusal``
    (``reason``, ``remedy``) and stops the run at the next step (the solver raises SolverError from it)."""
    from multibody.engine import items

    law = law or inner_contact_law(case, damping_n_s_m)
    pits = np.zeros((len(ball_nodes), PIT_COLUMNS)) if pit_table is None else pit_table  # the balls' (ball_surface)
    parameters, grid, steps, rough = law.parameters, law.grid_m, law.step_fraction, law.rough_prefix
    reference = np.ascontiguousarray([ring_position_m, *ball_positions_m], dtype=float)
    magnitudes = np.zeros(len(ball_nodes))
    watch = {"t": math.nan, "exit_n": 0.0}

    def force(mbs_, t, item, q, q_t):
        if t != watch["t"]:  # a new step: the previous one's last evaluation was its converged state
            if watch["exit_n"] > 0.0 and refusal is not None:
                refusal["reason"], refusal["remedy"] = law.field_exit_reason(watch["exit_n"]).rsplit("; ", 1)
                raise RuntimeError(refusal["reason"])
            watch["t"] = t
        parameters[FIELD_EXIT] = 0.0
        forces = rings_balls_force(parameters, grid, steps, rough, reference, np.asarray(q), np.asarray(q_t), magnitudes,
                                   pits)
        watch["exit_n"] = parameters[FIELD_EXIT]
        return forces

    def jacobian(mbs_, t, item, q, q_t, factor_q, factor_q_t):
        return rings_balls_jacobian(parameters, grid, steps, rough, reference, np.asarray(q), np.asarray(q_t),
                                    factor_q, factor_q_t, pits)

    mbs.AddObject(items.ObjectGenericODE2(nodeNumbers=[ring_node, *ball_nodes], forceUserFunction=force,
                                          jacobianUserFunction=jacobian, visualization=items.VObjectGenericODE2(show=False)))

    def sensor(mbs_, t, sensors, factors, configuration) -> np.ndarray:
        return magnitudes.copy()

    return mbs.AddSensor(items.SensorUserFunction(sensorUserFunction=sensor, storeInternal=True))
