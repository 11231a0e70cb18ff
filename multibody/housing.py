"""The housing (``cases.housing``) under mesh3d: the outer ring on the pedestal, its linear motion integrated exactly.

Frame of ``cases`` (x, y in the bearing's plane; SI). The housing's state y = (q, q̇), q = (p_x, p_y, s_1, ...,
s_R), obeys ẏ = A y + B F(t), F = (f_x, f_y) the balls' force on the outer ring, which rides on the pedestal
(the ring does not rotate, and it does not move along z). Exudyn's generalized-alpha balances the forces
at the step ends; over the step [t_n, t_n + h] the force is taken as the parabola through F_{n-1}, F_n and
F_{n+1} (at t_n - h_prev, t_n, t_n + h; the line through F_n, F_{n+1} on the first step), F(t_n + s h) =
F_n + a_1 s + a_2 s², and the housing advanced exactly for it (Van Loan's block exponential gives
E = e^{Ah}, P_1 = h φ_1(Ah) B, P_2 = h φ_2(Ah) B, P_3 = 2 h φ_3(Ah) B):

    y_{n+1} = E y_n + P_1 F_n + P_2 a_1 + P_3 a_2,

a third-order hold: a line alone (the first-order hold) would take a force at f as sinc²(f h), 2.1 % low at
3.94 kHz and 2e-5 s, where the parabola is 9.8e-4 low (tests/test_multibody_housing.py). The resonators at
a few kHz thus keep their frequency and damping at the model's step (what still moves with the step in the
2-5 kHz band is the bearing's own response under generalized-alpha), and with damping off the free housing
keeps its energy (|e^{iωh}| = 1 to rounding). a_1 and a_2 are affine in F_{n+1}, so the pedestal's
end-of-step displacement is too, p = p_free + G F_{n+1} (G the top 2 x 2 of Γ_1 = ∂y_{n+1}/∂F_{n+1}), and
so is its velocity, ṗ = v_free + G_v F_{n+1}. In the Exudyn system the ring is a massless node with the
coordinates p (``NodeGenericODE2``, appended to the outer contact's ``ObjectGenericODE2``): its equation is
the balance R(q, p) - G⁻¹ (p - p_free) = 0, R the balls' force on it, solved by the same Newton iteration as
the balls; the contact reads each ball's position relative to p and its velocity relative to ṗ. After a step
is accepted, F_{n+1} = G⁻¹ (p - p_free) (what the balance held) closes it. A step Newton fails on is retried
from the same start (``begin_step`` tells a retry from a new step by its end time).

The housing starts at rest in its static equilibrium under its own weight (as in ``lumped.housing``); the
bearing's load then deflects the pedestal during the transient.
"""

from __future__ import annotations

from collections.abc import Callable

import numba
import numpy as np
from scipy.linalg import expm

from cases.housing import Housing
from multibody.engine import exudyn as exu
from multibody.engine import items

RING_COORDINATES = 2
"""The ring node's coordinates: the pedestal's p_x, p_y (m)."""
FIXED_RING = (np.zeros(3), np.zeros(3))
"""The ring's position and velocity (m, m/s) when it is fixed: the outer contact reads absolute positions."""


def hold_maps(housing: Housing, step_s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(E, P_1, P_2, P_3) over ``step_s`` (s): the exponential of h [[A, B, 0, 0], [0, 0, I/h, 0], [0, 0, 0, I/h],
    [0, 0, 0, 0]] holds E, h φ_1 B, h φ_2 B and h φ_3 B in its first block row (P_3 = 2 h φ_3 B: a force
    (t/h)² over the step)."""
    mass, damping, stiffness = housing.matrices()
    n = housing.coordinate_count
    inverse_mass = np.linalg.inv(mass)
    size = 2 * n
    block = np.zeros((size + 6, size + 6))
    block[:n, n:size] = np.eye(n) * step_s
    block[n:size, :n] = -inverse_mass @ stiffness * step_s
    block[n:size, n:size] = -inverse_mass @ damping * step_s
    block[n:size, size:size + 2] = inverse_mass[:, :2] * step_s  # B: a force on the pedestal
    block[size:size + 2, size + 2:size + 4] = block[size + 2:size + 4, size + 4:] = np.eye(2)
    top = expm(block)[:size]
    return top[:, :size], top[:, size:size + 2], top[:, size + 2:size + 4], 2.0 * top[:, size + 4:]


class MountedRing:
    """The outer ring on the pedestal of ``housing``: its Exudyn node, its equation in the outer contact's
    object (the last ``RING_COORDINATES`` coordinates after ``ball_count`` 6-DOF ball nodes) and the
    housing's state, advanced once per accepted step; ``records`` rows (t, y) at every accepted step end."""

    def __init__(self, mbs: exu.MainSystem, housing: Housing, ball_count: int) -> None:
        self.housing = housing
        self.node = mbs.AddNode(items.NodeGenericODE2(referenceCoordinates=[0.0, 0.0], initialCoordinates=[0.0, 0.0],
                                                      initialCoordinates_t=[0.0, 0.0],
                                                      numberOfODE2Coordinates=RING_COORDINATES))
        self.first = 6 * ball_count
        self._maps: dict[float, tuple[np.ndarray, ...]] = {}
        self._gains: dict[tuple[float, float], tuple[np.ndarray, ...]] = {}
        self.state = np.zeros(2 * housing.coordinate_count)  # y at the last accepted step end
        self.force_n = np.zeros(2)  # F there
        self.time_s = 0.0
        self.previous: tuple[np.ndarray, float] | None = None  # (F_{n-1}, h_prev), None before the first step
        self.pending: tuple[float, np.ndarray, np.ndarray] | None = None  # (end time, p_free's y, Γ_1)
        self.free = np.zeros(2 * housing.coordinate_count)  # p_free's y: E y_n + the hold's known part
        self.stiffness = np.eye(2)  # G⁻¹ (N/m)
        self.coupling = np.zeros(12)  # p_free, v_free, G⁻¹ and G_v G⁻¹ (row by row): what the kernels read
        self.position_m, self.velocity_m_s = np.zeros(3), np.zeros(3)  # the ring's, at the last ``motion``
        self.bearing_force_n = np.zeros(2)  # R at the last evaluation
        self.records: list[np.ndarray] = [np.concatenate(([0.0], self.state))]

    def start(self, evaluate: Callable[[], object]) -> None:
        """F_0: the balls' force on the ring at the initial state (``evaluate()`` calls :meth:`forces` there)."""
        evaluate()
        self.force_n = self.bearing_force_n.copy()

    def _hold(self, step_s: float, ratio: float) -> tuple[np.ndarray, ...]:
        """(E, P_1, P_2, P_3, Γ_1, G⁻¹, G_v) for the step ``step_s`` (s) after one ``ratio`` x as long (0: none)."""
        key = (round(step_s, 15), round(ratio, 12))
        if key not in self._gains:
            if key[0] not in self._maps:
                self._maps[key[0]] = hold_maps(self.housing, step_s)
            e, p1, p2, p3 = self._maps[key[0]]
            gain = p2 if ratio == 0.0 else (ratio * p2 + p3) / (1.0 + ratio)  # ∂a_1, ∂a_2 / ∂F_{n+1}: r/(1+r), 1/(1+r)
            n = self.housing.coordinate_count
            self._gains[key] = (e, p1, p2, p3, gain, np.linalg.inv(gain[:2]), gain[n:n + 2])
        return self._gains[key]

    def begin_step(self, mbs: exu.MainSystem, end_s: float) -> None:
        """Before the step ending at ``end_s``: close the previous step if it was accepted (the new step ends
        later than it did; a retry from the same start ends earlier), then set p_free, G for this one."""
        if self.pending is not None and end_s > self.pending[0] + 1e-12:
            self._close(mbs)
        step_s = end_s - self.time_s
        ratio = 0.0 if self.previous is None else self.previous[1] / step_s
        e, p1, p2, p3, gain, stiffness, velocity_gain = self._hold(step_s, ratio)
        force = self.force_n
        if self.previous is None:  # the line through F_n and F_{n+1}: a_1 = F_{n+1} - F_n, a_2 = 0
            self.free = e @ self.state + (p1 - p2) @ force
        else:  # the parabola's a_2 = (F_{n-1} - (1 + r) F_n + r F_{n+1}) / (r (1 + r)), a_1 = F_{n+1} - F_n - a_2
            constant_a2 = (self.previous[0] - (1.0 + ratio) * force) / (ratio * (1.0 + ratio))
            self.free = e @ self.state + p1 @ force - p2 @ (force + constant_a2) + p3 @ constant_a2
        n = self.housing.coordinate_count
        self.stiffness = stiffness
        self.coupling[:] = (*self.free[:2], *self.free[n:n + 2], *stiffness.ravel(), *(velocity_gain @ stiffness).ravel())
        self.pending = (end_s, self.free, gain)

    def _close(self, mbs: exu.MainSystem) -> None:
        end_s, free, g1 = self.pending
        position = np.asarray(mbs.GetNodeOutput(self.node, exu.OutputVariableType.Coordinates))[:2]
        self.previous = (self.force_n, end_s - self.time_s)
        self.force_n = self.stiffness @ (position - free[:2])
        self.state = free + g1 @ self.force_n
        self.time_s = end_s
        self.pending = None
        self.records.append(np.concatenate(([end_s], self.state)))

    def finish(self, mbs: exu.MainSystem) -> None:
        """Close the last step (no step start follows it)."""
        if self.pending is not None:
            self._close(mbs)

    def motion(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The ring's position and velocity (m, m/s; z = 0) at the trial coordinates ``q`` of the contact object:
        p from the node, ṗ = v_free + G_v G⁻¹ (p - p_free) (the housing's exact velocity for that p)."""
        _ring_motion(q, self.first, self.coupling, self.position_m, self.velocity_m_s)
        return self.position_m, self.velocity_m_s

    def forces(self, ball_forces: np.ndarray, q: np.ndarray) -> np.ndarray:
        """The contact object's generalized forces: the balls' (``ball_forces``, 6 per ball), then on the ring
        R - G⁻¹ (p - p_free), R = -Σ_j f_j the balls' reaction on it (N)."""
        out = np.empty(self.first + RING_COORDINATES)
        _ring_balance(ball_forces, q, self.first, self.coupling, out, self.bearing_force_n)
        return out

    def jacobian(self, ball_jacobian: np.ndarray, factor_q: float) -> np.ndarray:
        """The balls' block-diagonal Jacobian (-dF/dq, 3 x 3 per ball) extended by the ring's rows and
        columns: a ball's force depends on its position relative to p (its velocity's part through ṗ is
        left out: modified Newton needs no exact Jacobian), the ring's on the sum, plus G⁻¹."""
        return _ring_jacobian(ball_jacobian, self.first, self.coupling, factor_q)

    def recorded(self, time_step_s: float, steps: int) -> np.ndarray | None:
        """y (samples x 2n) at t = k dt, k = 0..steps, or None if a grid time is missing."""
        rows = np.array(self.records)
        index = rows[:, 0] / time_step_s
        rows = rows[np.abs(index - np.round(index)) < 1e-3]
        if len(rows) != steps + 1:
            return None
        return rows[:, 1:]

    def sensor_velocity_m_s(self, states: np.ndarray) -> np.ndarray:
        """The sensor's velocity along its angle (m/s) from the recorded states: ``Housing.sensor_row`` on q̇."""
        n = self.housing.coordinate_count
        return states[:, n:] @ self.housing.sensor_row()


def ring_start_forces(mbs: exu.MainSystem, contacts: int, force: Callable[..., np.ndarray]) -> np.ndarray:
    """The contact object's ``force`` user function at the assembled system's initial state (t = 0)."""
    indices = mbs.systemData.GetObjectLTGODE2(contacts)
    q = np.asarray(mbs.systemData.GetODE2Coordinates(exu.ConfigurationType.Initial))[indices]
    q_t = np.asarray(mbs.systemData.GetODE2Coordinates_t(exu.ConfigurationType.Initial))[indices]
    return force(mbs, 0.0, contacts, q, q_t)


@numba.njit(cache=False)
def _ring_motion(q, first, coupling, position, velocity):
    """p = q[first:first + 2] and ṗ = v_free + G_v G⁻¹ (p - p_free) into ``position``, ``velocity`` (z = 0)."""
    dx, dy = q[first] - coupling[0], q[first + 1] - coupling[1]
    position[0], position[1] = q[first], q[first + 1]
    velocity[0] = coupling[2] + coupling[8] * dx + coupling[9] * dy
    velocity[1] = coupling[3] + coupling[10] * dx + coupling[11] * dy


@numba.njit(cache=False)
def _ring_balance(ball_forces, q, first, coupling, out, bearing):
    """``out``: the balls' forces, then R - G⁻¹ (p - p_free); R = -Σ_j (f_jx, f_jy) also into ``bearing``."""
    out[:first] = ball_forces
    bearing[0] = bearing[1] = 0.0
    for ball in range(first // 6):
        bearing[0] -= ball_forces[6 * ball]
        bearing[1] -= ball_forces[6 * ball + 1]
    dx, dy = q[first] - coupling[0], q[first + 1] - coupling[1]
    out[first] = bearing[0] - (coupling[4] * dx + coupling[5] * dy)
    out[first + 1] = bearing[1] - (coupling[6] * dx + coupling[7] * dy)


@numba.njit(cache=False)
def _ring_jacobian(ball_jacobian, first, coupling, factor_q):
    """-d(forces)/dq with the ring: ball j's block B_j (3 x 3) at (j, j), -B_j[:, :2] at (j, ring),
    -B_j[:2, :] at (ring, j), Σ_j B_j[:2, :2] + f_q G⁻¹ at (ring, ring)."""
    full = np.zeros((first + 2, first + 2))
    full[:first, :first] = ball_jacobian
    for row in range(2):
        for column in range(2):
            full[first + row, first + column] = factor_q * coupling[4 + 2 * row + column]
    for ball in range(first // 6):
        base = 6 * ball
        for row in range(3):
            for column in range(2):
                full[base + row, first + column] = -ball_jacobian[base + row, base + column]
        for row in range(2):
            for column in range(3):
                full[first + row, base + column] = -ball_jacobian[base + row, base + column]
            for column in range(2):
                full[first + row, first + column] += ball_jacobian[base + row, base + column]
    return full

