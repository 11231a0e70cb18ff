"""The housing (``cases.housing``) in the lumped kernel: its linear motion integrated exactly, in modal coordinates.

The housing's state y = (q, q̇) obeys ẏ = A y + B F(t), A = [[0, I], [-M⁻¹K, -M⁻¹C]] and F the
balls' force on the outer ring, (f_x, f_y) = Σ_j Q_j (cos θ_j, sin θ_j), acting on the pedestal. A
resonator at 15 kHz is 0.94 rad per 1e-5 s step, so RK4 would lose 0.5 % of its energy per step;
instead A = V Λ V⁻¹ is diagonalised once and each modal coordinate z = V⁻¹ y advanced by
exponential time differencing (Cox and Matthews 2002, ETDRK4): exact for the free housing (with
damping off |e^{λh}| = 1 to rounding, so its energy is conserved) and for a force constant over a
step, fourth order in the force's variation, and with λ = 0 it is the classical RK4 the shaft uses,
so shaft and housing advance as one scheme with the same four stages. Of each conjugate pair of
modes one is kept (weight 2, y = Σ w Re(V_m z_m)); a real mode has weight 1.

ETDRK4 per mode with z = λh, φ_k the φ-functions (φ_0 = e^z, φ_k(z) = Σ_j z^j / (j + k)!):
a = E u + Q N(u), b = E u + Q N(a), c = E a + Q (2 N(b) - N(u)),
u' = E² u + f_1 N(u) + f_2 (N(a) + N(b)) + f_3 N(c), with E = e^{z/2}, Q = h/2 φ_1(z/2),
f_1 = h (φ_1 - 3 φ_2 + 4 φ_3), f_2 = h (2 φ_2 - 4 φ_3), f_3 = h (4 φ_3 - φ_2) (at z).
"""

from __future__ import annotations

import cmath
from typing import NamedTuple

import numpy as np
from numba import njit

from cases.errors import CaseError
from cases.housing import Housing

# rows of HousingModes.coefficients (per mode, complex), set for each step length h by ``set_step``:
# E² and f_k V⁻¹B_j (k = 1, 2, 3; j = x, y) for the advance, w o_i E and w o_i E² (i = x, y) for the free motion
E_FULL, F1_X, F1_Y, F2_X, F2_Y, F3_X, F3_Y, OX_E, OY_E, OX_E2, OY_E2 = range(11)
_COEFFICIENT_ROWS = 11
_TAYLOR_TERMS = 20  # |z| < 1: truncation below 1/21! = 2e-20
_CONDITION_LIMIT = 1e8


class HousingModes(NamedTuple):
    """The housing's modes for the kernel; every array made here, in Python (no modes: no housing).

    ``eigenvalues`` λ_m (1/s) of the kept modes; ``force_x``/``force_y``: V⁻¹ B of a unit force on the
    pedestal along x/y; ``pedestal`` (2 x modes): w_m times the pedestal's p_x, p_y (which the balls see)
    as linear forms of z; ``observe`` (rows x modes): the recorded linear forms of y as forms of z
    (y = Σ_m Re(w_m V_m z_m)); ``state``: z, advanced in place; ``observed`` (rows x samples): the recorded
    forms at every output time. Work arrays of the current step: ``coefficients`` (rows above x modes) and
    ``gains`` (2 x 2 x 2): the pedestal's displacement i per unit force j through Q (row 0) and through
    E Q - Q (row 1)."""

    eigenvalues: np.ndarray
    force_x: np.ndarray
    force_y: np.ndarray
    pedestal: np.ndarray
    observe: np.ndarray
    state: np.ndarray
    observed: np.ndarray
    coefficients: np.ndarray
    gains: np.ndarray


def state_matrix(housing: Housing) -> np.ndarray:
    """A of ẏ = A y + B F (1/s, 1/s²)."""
    mass, damping, stiffness = housing.matrices()
    n = housing.coordinate_count
    inverse_mass = np.linalg.inv(mass)
    matrix = np.zeros((2 * n, 2 * n))
    matrix[:n, n:] = np.eye(n)
    matrix[n:, :n] = -inverse_mass @ stiffness
    matrix[n:, n:] = -inverse_mass @ damping
    return matrix


def _modes(housing: Housing) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(λ, V columns, V⁻¹ rows, w) of the kept modes: one of each conjugate pair (w 2) and every real one (w 1)."""
    eigenvalues, vectors = np.linalg.eig(state_matrix(housing))
    condition = np.linalg.cond(vectors)
    if not condition < _CONDITION_LIMIT:
        raise CaseError(f"housing: its modes are (nearly) defective (eigenvector condition number {condition:.3g}, "
                        f"allowed below {_CONDITION_LIMIT:g}); change one damping value slightly")
    kept = np.flatnonzero(eigenvalues.imag >= 0.0)
    weights = np.where(eigenvalues[kept].imag > 0.0, 2.0, 1.0)
    return eigenvalues[kept], vectors[:, kept], np.linalg.inv(vectors)[kept], weights


def sensor_velocity_form(housing: Housing) -> np.ndarray:
    """The sensor's velocity as a linear form of y = (q, q̇) (1 x 2n): ``Housing.sensor_row`` on q̇."""
    n = housing.coordinate_count
    form = np.zeros((1, 2 * n))
    form[0, n:] = housing.sensor_row()
    return form


def housing_modes(housing: Housing | None, samples: int, initial_state: np.ndarray | None = None,
                  forms: np.ndarray | None = None) -> HousingModes:
    """The kernel's view of ``housing`` (None: no modes, the outer ring fixed) for ``samples`` outputs, starting
    from ``initial_state`` y(0) = (q, q̇) (default: at rest in its static equilibrium), recording the linear
    forms ``forms`` (rows x 2n) of y (default: :func:`sensor_velocity_form`)."""
    if housing is None:
        empty = np.zeros(0, dtype=complex)
        return HousingModes(empty, empty, empty, np.zeros((2, 0), dtype=complex), np.zeros((0, 0), dtype=complex),
                            empty.copy(), np.zeros((0, samples)), np.zeros((_COEFFICIENT_ROWS, 0), dtype=complex),
                            np.zeros((2, 2, 2)))
    eigenvalues, columns, rows, weights = _modes(housing)
    n = housing.coordinate_count
    start = np.zeros(2 * n) if initial_state is None else np.asarray(initial_state, dtype=float)
    forms = sensor_velocity_form(housing) if forms is None else np.asarray(forms, dtype=float)
    return HousingModes(
        eigenvalues=eigenvalues.copy(),
        force_x=rows[:, n] / housing.pedestal_mass_kg,
        force_y=rows[:, n + 1] / housing.pedestal_mass_kg,
        pedestal=np.ascontiguousarray(weights * columns[:2]),
        observe=np.ascontiguousarray(forms @ (weights * columns)),
        state=rows @ start.astype(complex),
        observed=np.zeros((len(forms), samples)),
        coefficients=np.zeros((_COEFFICIENT_ROWS, len(eigenvalues)), dtype=complex),
        gains=np.zeros((2, 2, 2)),
    )


_KERNEL = dict(cache=True, error_model="numpy", fastmath={"contract"})


@njit(**_KERNEL)
def _phi(z):
    """(φ_0, φ_1, φ_2, φ_3)(z): the Taylor series of φ_3 for |z| < 1 and φ_{k-1} = z φ_k + 1/(k-1)!, else closed forms."""
    if abs(z) < 1.0:
        nested = 1.0 + 0.0j  # φ_3 = (1 + z/4 (1 + z/5 (1 + ...))) / 3!
        for j in range(_TAYLOR_TERMS, 0, -1):
            nested = 1.0 + z * nested / (j + 3.0)
        phi3 = nested / 6.0
        phi2 = z * phi3 + 0.5
        phi1 = z * phi2 + 1.0
        return z * phi1 + 1.0, phi1, phi2, phi3
    exponential = cmath.exp(z)
    phi1 = (exponential - 1.0) / z
    phi2 = (phi1 - 1.0) / z
    return exponential, phi1, phi2, (phi2 - 0.5) / z


@njit(**_KERNEL)
def set_step(modes, h):
    """The ETDRK4 coefficients and the pedestal's gains of every mode for the step length ``h`` (s)."""
    c = modes.coefficients
    for i in range(2):
        for j in range(2):
            modes.gains[0, i, j] = 0.0
            modes.gains[1, i, j] = 0.0
    for m in range(modes.eigenvalues.shape[0]):
        z = modes.eigenvalues[m] * h
        e_half, phi1_half, _, _ = _phi(0.5 * z)
        e_full, phi1, phi2, phi3 = _phi(z)
        q_half = 0.5 * h * phi1_half
        f1 = h * (phi1 - 3.0 * phi2 + 4.0 * phi3)
        f2 = h * (2.0 * phi2 - 4.0 * phi3)
        f3 = h * (4.0 * phi3 - phi2)
        bx, by = modes.force_x[m], modes.force_y[m]
        ox, oy = modes.pedestal[0, m], modes.pedestal[1, m]
        c[E_FULL, m] = e_full
        c[F1_X, m], c[F1_Y, m] = f1 * bx, f1 * by
        c[F2_X, m], c[F2_Y, m] = f2 * bx, f2 * by
        c[F3_X, m], c[F3_Y, m] = f3 * bx, f3 * by
        c[OX_E, m], c[OY_E, m] = ox * e_half, oy * e_half
        c[OX_E2, m], c[OY_E2, m] = ox * e_full, oy * e_full
        for i, o in enumerate((ox, oy)):
            for j, b in enumerate((bx, by)):
                modes.gains[0, i, j] += (o * q_half * b).real
                modes.gains[1, i, j] += (o * (e_half - 1.0) * q_half * b).real


@njit(inline="always", **_KERNEL)
def free_motion(modes):
    """(p_x, p_y) of u, E u and E² u: the pedestal at the stages without this step's force (zeros: no housing)."""
    x0 = y0 = x1 = y1 = x2 = y2 = 0.0
    c = modes.coefficients
    for m in range(modes.eigenvalues.shape[0]):
        u = modes.state[m]
        x0 += (modes.pedestal[0, m] * u).real
        y0 += (modes.pedestal[1, m] * u).real
        x1 += (c[OX_E, m] * u).real
        y1 += (c[OY_E, m] * u).real
        x2 += (c[OX_E2, m] * u).real
        y2 += (c[OY_E2, m] * u).real
    return x0, y0, x1, y1, x2, y2


@njit(inline="always", **_KERNEL)
def pedestal_at_stage(modes, stage, free, fx0, fy0, fx1, fy1, fx2, fy2):
    """(p_x, p_y) of the pedestal at RK stage ``stage`` from :func:`free_motion` and the earlier stages' forces:
    u, a = E u + Q N(u), b = E u + Q N(a), c = E a + Q (2 N(b) - N(u)) = E² u + (E Q - Q) N(u) + 2 Q N(b)."""
    g = modes.gains
    if stage == 0:
        return free[0], free[1]
    if stage == 1:
        return free[2] + g[0, 0, 0] * fx0 + g[0, 0, 1] * fy0, free[3] + g[0, 1, 0] * fx0 + g[0, 1, 1] * fy0
    if stage == 2:
        return free[2] + g[0, 0, 0] * fx1 + g[0, 0, 1] * fy1, free[3] + g[0, 1, 0] * fx1 + g[0, 1, 1] * fy1
    return (free[4] + g[1, 0, 0] * fx0 + g[1, 0, 1] * fy0 + 2.0 * (g[0, 0, 0] * fx2 + g[0, 0, 1] * fy2),
            free[5] + g[1, 1, 0] * fx0 + g[1, 1, 1] * fy0 + 2.0 * (g[0, 1, 0] * fx2 + g[0, 1, 1] * fy2))


@njit(inline="always", **_KERNEL)
def advance(modes, fx0, fy0, fx_middle, fy_middle, fx3, fy3):
    """u' = E² u + f_1 N(u) + f_2 (N(a) + N(b)) + f_3 N(c); ``*_middle``: the forces of stages a and b summed."""
    c = modes.coefficients
    for m in range(modes.eigenvalues.shape[0]):
        modes.state[m] = (c[E_FULL, m] * modes.state[m] + c[F1_X, m] * fx0 + c[F1_Y, m] * fy0
                          + c[F2_X, m] * fx_middle + c[F2_Y, m] * fy_middle + c[F3_X, m] * fx3 + c[F3_Y, m] * fy3)


@njit(inline="always", **_KERNEL)
def record(modes, sample):
    """Every recorded form at output ``sample`` into ``modes.observed``."""
    for row in range(modes.observe.shape[0]):
        total = 0.0
        for m in range(modes.eigenvalues.shape[0]):
            total += (modes.observe[row, m] * modes.state[m]).real
        modes.observed[row, sample] = total
