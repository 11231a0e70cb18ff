"""Compiled right-hand side of Li et al. eqs (14)-(16) and an RK4 that lands on every defect edge.

State (x, y, z, v_x, v_y, v_z) of the shaft centre in the frame of ``cases`` (m, m/s); z, the
axial displacement, is held at 0 in the paper's 2-DOF model and free in the 3-DOF variant
(``KernelParameters.axial_free``), whose balls act along their contact angle (``cases.load_state``).
With a housing (``cases.housing``, ``lumped.housing``) the outer ring rides on the pedestal: the balls see
the shaft relative to it and push it back; the housing's modes advance by ETDRK4 in the same stages.
Numba caches ``integrate`` by this file's time stamp only: after editing ``lumped/housing.py`` or
``lumped/defect_table.py`` (whose functions it inlines), touch this file or clear ``lumped/__pycache__``.
Defects on the inner race and the balls (issue 19, ``lumped.part_deviation``) are rows of the same table
followed by their phase (``lumped.defect_table.phase_rad``); an outer-race case takes the branches it took before.
The cage angle ω_c t + θ_1 enters through its cosine and sine, advanced by exact rotations
(re-anchored every few hundred steps), so neither a right-hand side nor a step costs a
trigonometric call.

Compilation is the first-run cost (numba, cached beside the module afterwards). The kernel
therefore uses only what numba lowers directly (scalar arithmetic, ``math``, element access):
every array is made in Python (:func:`workspace`), no slice assignment (its shape check alone
compiles numba's string formatting, 5 s), no ``min``/``max``/``np.zeros`` overloads, and no
exception paths (``error_model="numpy"``). Multiply-adds may fuse (``fastmath={"contract"}``: one
rounding instead of two, 13 % faster; no reassociation, NaN and infinities kept). Compiled on
first use, for the one set of argument types ``lumped.simulate`` passes. The right-hand side is inlined into the step loop
(``inline="always"``; as a call, its two structures of arguments cost 15 % of the run time), at
one call site (the RK4 stages are a loop), so it is compiled once.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from lumped.defect_table import BALL, CENTRE_RAD, HALF_SPAN_RAD, _deviation_m, is_moving, moving_deviation_m, phase_rad
from lumped.defect_table import DEFECT_COLUMNS as DEFECT_COLUMNS  # re-exported: callers build the table from here
from lumped.defect_table import defect_table as defect_table
from lumped.defect_table import geometric_deviation_m as geometric_deviation_m
from lumped.housing import advance, free_motion, pedestal_at_stage, record, set_step

_REANCHOR_STEPS = 256
# rows of Workspace.contacts: ball j's direction, r_j, 1 / s_j, δ_j and sqrt(δ_j) (3-DOF)
COS_BALL, SIN_BALL, SEPARATION, INVERSE_DISTANCE, DEFLECTION, ROOT_DEFLECTION = range(6)
_CONTACT_ROWS = 6


class KernelParameters(NamedTuple):
    """Scalars of eq. (15) (SI): cage speed ω_c, θ_1, contact law Q = k δ^p, the radial clearance c
    (eq. 4's e plus P_d / 2), m, c, F_r, F_e, g, ω_i; for the 3-DOF variant (``axial_free`` 1.0, else
    0.0) the curvature centres' distance A and the axial load F_a on +z."""

    cage_speed_rad_s: float
    first_ball_angle_rad: float
    contact_stiffness: float  # k, N / m^p
    contact_exponent: float  # p: 1.5 Hertz, 1 linear, any other > 0
    radial_clearance_m: float  # c = P_d / 2 + e: the deflection every ball loses (Case.radial_clearance_m)
    mass_kg: float
    damping_n_s_m: float
    radial_load_n: float
    eccentric_load_n: float
    gravity_m_s2: float
    shaft_speed_rad_s: float
    axial_free: float = 0.0
    centre_distance_m: float = 0.0
    axial_load_n: float = 0.0


class Workspace(NamedTuple):
    """Per-ball arrays of the kernel (length Z), made in Python by :func:`workspace`.

    ``angle0_rad`` / ``cos0`` / ``sin0``: ball j's angle 2π(j-1)/Z from ball 1 and its cosine
    and sine; ``active_ball`` / ``active_defect``: the balls inside a defect and which one
    (first ``count`` entries); ``deviation_m``: λ_jk of each ball (0 outside a defect);
    ``load_n``: the last evaluated ball loads Q_j; ``contacts`` (rows named above x Z): the 3-DOF
    variant's per-ball terms between its two loops.
    """

    angle0_rad: np.ndarray
    cos0: np.ndarray
    sin0: np.ndarray
    active_ball: np.ndarray
    active_defect: np.ndarray
    deviation_m: np.ndarray
    load_n: np.ndarray
    contacts: np.ndarray


def workspace(ball_count: int) -> Workspace:
    """Fresh per-ball arrays for ``ball_count`` balls."""
    angle0 = 2.0 * math.pi * np.arange(ball_count) / ball_count
    return Workspace(
        angle0, np.cos(angle0), np.sin(angle0), np.zeros(ball_count, dtype=np.int64),
        np.zeros(ball_count, dtype=np.int64), np.zeros(ball_count), np.zeros(ball_count),
        np.zeros((_CONTACT_ROWS, ball_count)),
    )


_KERNEL = dict(cache=True, error_model="numpy", fastmath={"contract"})


@njit(**_KERNEL)
def _half_step_rotation(angle_rad):
    """(cos, sin) of the cage's turn over half a step; Taylor series below 0.01 rad (terms to
    a^7: truncation < 3e-21, below the rounding of a double), so that the step, which differs in
    its last bits from one output interval to the next, costs no trigonometric call."""
    if abs(angle_rad) >= 0.01:
        return math.cos(angle_rad), math.sin(angle_rad)
    a2 = angle_rad * angle_rad
    cos_a = 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0))
    sin_a = angle_rad * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0)))
    return cos_a, sin_a


@njit(**_KERNEL)
def _set_ball_angles(balls, slip_angles, interval):
    """With random slip, the balls' angles from ball 1's nominal angle in this interval."""
    if slip_angles.shape[0] == 0:
        return
    for j in range(balls.angle0_rad.shape[0]):
        angle = slip_angles[interval, j]
        if angle != balls.angle0_rad[j]:
            balls.angle0_rad[j] = angle
            balls.cos0[j] = math.cos(angle)
            balls.sin0[j] = math.sin(angle)


@njit(**_KERNEL)
def _find_active_defects(t, params, defects, balls):
    """β_jk (eq. 17) at time t into ``balls.active_*``; returns how many balls are in a defect.

    Zeroes ``balls.deviation_m`` (the active balls' λ_jk are set at every evaluation).
    """
    two_pi = 2.0 * math.pi
    count = 0
    for j in range(balls.angle0_rad.shape[0]):
        balls.deviation_m[j] = 0.0
        theta = params.cage_speed_rad_s * t + balls.angle0_rad[j] + params.first_ball_angle_rad
        for k in range(defects.shape[0]):
            if is_moving(defects, k):  # inner race, ball: by its phase, a ball defect on its own ball only
                if defects[k, BALL] >= 0.0 and defects[k, BALL] != j:
                    continue
                offset = phase_rad(defects, k, balls.angle0_rad[j] + params.first_ball_angle_rad, t)
            else:
                offset = (theta - defects[k, CENTRE_RAD] + math.pi) % two_pi - math.pi
            if abs(offset) < defects[k, HALF_SPAN_RAD]:
                balls.active_ball[count] = j
                balls.active_defect[count] = k
                count += 1
                break
    return count


@njit(inline="always", **_KERNEL)
def _contact_load(deflection, stiffness, exponent):
    """Q = k δ^p of a ball in contact (δ > 0)."""
    if exponent == 1.5:  # Hertz: δ^{3/2} = δ sqrt(δ), exact and cheaper than a power
        return stiffness * deflection * math.sqrt(deflection)
    if exponent == 1.0:
        return stiffness * deflection
    return stiffness * deflection**exponent


@njit(inline="always", **_KERNEL)
def _accelerations(t, c, s, x, y, z, vx, vy, vz, params, defects, balls, active_count):
    """(a_x, a_y, a_z) of eq. (15) with the contact sums of eq. (14), and the balls' force (f_x, f_y) on the outer
    ring; ball loads Q_j into ``balls.load_n``. (x, y): the shaft centre relative to the outer ring (the pedestal
    of ``lumped.housing``, or the fixed ring); (v_x, v_y): absolute, the paper's damping c acting on them.

    (c, s) = cos, sin of the cage angle ω_c t + θ_1; ball j's direction θ_j is that angle turned
    by 2π(j-1)/Z, u_j = x cos θ_j + y sin θ_j - c_r. 2-DOF (eqs 1, 4, 16): δ_j = u_j - λ_jk along θ_j,
    a_z = 0. 3-DOF: the curvature centres are r_j = A + u_j apart radially and z axially, s_j =
    sqrt(r_j² + z²) apart, and δ_j = s_j - (A + λ_jk) (the defect's deviation taken along the contact
    normal), Q_j acting along (r_j cos θ_j, r_j sin θ_j, z) / s_j. Contact is decided without a square
    root from s_j² - (A + λ_jk)² = (u_j - λ_jk)(r_j + A + λ_jk) + z² > 0 (free of cancellation); δ_j
    rounds at 1 ulp of A (5e-20 m), so z = 0 gives the 2-DOF numbers to rounding (test). Q_j = k δ_j^p in both.

    Cost (lumped/NOTES.md, Speed): the 3-DOF branch takes every ball's s_j, 1 / s_j and sqrt(δ_j) in a loop
    without branches, calls or sums, which LLVM vectorises (four balls per packed square root and division;
    a ball out of contact gets δ_j = 0), then sums in ball order: the same roundings as one loop with a branch
    per ball, bit for bit. Each variant's loops run for the other with 0 iterations instead of under a
    branch: a branch around them kept numba from pruning the reference counts of ``balls``, which then cost
    two atomic operations per array per evaluation (both variants 3-4 x slower).
    """
    for a in range(active_count):
        j = balls.active_ball[a]
        k = balls.active_defect[a]
        if is_moving(defects, k):
            balls.deviation_m[j] = moving_deviation_m(
                defects, k, phase_rad(defects, k, balls.angle0_rad[j] + params.first_ball_angle_rad, t))
        else:
            balls.deviation_m[j] = _deviation_m(defects, k, c * balls.cos0[j] - s * balls.sin0[j],
                                                s * balls.cos0[j] + c * balls.sin0[j])
    offset = params.radial_clearance_m
    stiffness = params.contact_stiffness
    exponent = params.contact_exponent
    axial = params.axial_free != 0.0
    reach = params.centre_distance_m
    z_squared = z * z
    fx = 0.0
    fy = 0.0
    fz = 0.0
    ball_count = balls.cos0.shape[0]
    for j in range(0 if axial else ball_count):  # 2-DOF
        cos_ball = c * balls.cos0[j] - s * balls.sin0[j]
        sin_ball = s * balls.cos0[j] + c * balls.sin0[j]
        gap = x * cos_ball + y * sin_ball - offset - balls.deviation_m[j]
        load = 0.0
        if gap > 0.0:
            load = _contact_load(gap, stiffness, exponent)
            fx += load * cos_ball
            fy += load * sin_ball
        balls.load_n[j] = load
    axial_count = ball_count if axial else 0  # 3-DOF: every ball's roots in packed (SIMD) instructions, then the sums
    contacts = balls.contacts
    for j in range(axial_count):  # no branch, no call, no sum: the loop vectorises
        cos_ball = c * balls.cos0[j] - s * balls.sin0[j]
        sin_ball = s * balls.cos0[j] + c * balls.sin0[j]
        radial = x * cos_ball + y * sin_ball - offset
        separation = reach + radial
        contact = reach + balls.deviation_m[j]
        distance = math.sqrt(separation * separation + z_squared)
        deflection = distance - contact
        in_contact = (radial - balls.deviation_m[j]) * (separation + contact) + z_squared > 0.0
        deflection = deflection if in_contact and deflection > 0.0 else 0.0  # > 0.0: rounding
        contacts[COS_BALL, j] = cos_ball
        contacts[SIN_BALL, j] = sin_ball
        contacts[SEPARATION, j] = separation
        contacts[INVERSE_DISTANCE, j] = 1.0 / distance
        contacts[DEFLECTION, j] = deflection
        contacts[ROOT_DEFLECTION, j] = math.sqrt(deflection)
    hertz = exponent == 1.5
    for j in range(axial_count):  # in ball order, the sums rounded as before
        deflection = contacts[DEFLECTION, j]
        load = (stiffness * deflection * contacts[ROOT_DEFLECTION, j] if hertz
                else _contact_load(deflection, stiffness, exponent))
        per_distance = load * contacts[INVERSE_DISTANCE, j]  # Q_j / s_j
        fx += per_distance * contacts[SEPARATION, j] * contacts[COS_BALL, j]
        fy += per_distance * contacts[SEPARATION, j] * contacts[SIN_BALL, j]
        fz += per_distance * z
        balls.load_n[j] = load
    mass = params.mass_kg
    ext_x = params.radial_load_n
    ext_y = -mass * params.gravity_m_s2
    if params.eccentric_load_n != 0.0:
        ext_x += params.eccentric_load_n * math.cos(params.shaft_speed_rad_s * t)
        ext_y += params.eccentric_load_n * math.sin(params.shaft_speed_rad_s * t)
    inverse_mass = 1.0 / mass  # hoisted out of the step loop once inlined
    damping = params.damping_n_s_m
    az = (params.axial_load_n - damping * vz - fz) * inverse_mass if axial else 0.0
    return (ext_x - damping * vx - fx) * inverse_mass, (ext_y - damping * vy - fy) * inverse_mass, az, fx, fy


@njit(**_KERNEL)
def integrate(output_times, breakpoints, max_step, params, defects, balls, state0, max_displacement_m,
              states, forces, slip_angles, housing):
    """Fixed-step RK4 over the union of output times and breakpoints (defect-edge crossings).

    Between two consecutive stops the step is the largest h <= max_step that divides the
    interval evenly; the defect membership β_jk is frozen per interval (evaluated at its
    midpoint), so every RK4 stage sees the smooth right-hand side of that interval.
    Writes the state (x, y, v_x, v_y) at every output time into ``states[:4, n]`` (and z, v_z into rows
    4 and 5 if ``states`` has 6 rows; ``state0`` likewise holds 4 or 6 values) and, if
    ``forces`` has n rows (else 0), every ball's load there. Stops at the first output sample
    whose state is not finite or whose displacement exceeds ``max_displacement_m`` (a diverging
    run). Returns the number of samples written.
    ``slip_angles`` (random slip, ``cases.slip``): empty (0 rows), or row i = every ball's angle from
    ball 1's nominal angle, 2π(j-1)/Z + ε_j, from breakpoint i-1 to breakpoint i (rows: breakpoints + 1).
    ``housing`` (``lumped.housing.HousingModes``, empty: the outer ring fixed): the pedestal and resonators,
    advanced by ETDRK4 in the same four stages (classical RK4 is its λ = 0 case), their modal state
    written into ``housing.history`` at every output time.
    """
    n_out = output_times.shape[0]
    want_forces = forces.shape[0] == n_out
    omega = params.cage_speed_rad_s
    last_span = -1.0
    steps = 1
    h = ch = sh = housing_step = 0.0
    x, y, vx, vy = state0[0], state0[1], state0[2], state0[3]
    z, vz = (state0[4], state0[5]) if state0.shape[0] == 6 else (0.0, 0.0)
    want_axial = states.shape[0] == 6
    t = output_times[0]
    t_end = output_times[n_out - 1]
    n_bp = breakpoints.shape[0]
    bp = 0
    while bp < n_bp and breakpoints[bp] <= t:
        bp += 1
    interval_end = breakpoints[bp] if bp < n_bp else np.inf
    _set_ball_angles(balls, slip_angles, bp)
    active = _find_active_defects(0.5 * (t + (interval_end if interval_end < t_end else t_end)), params,
                                  defects, balls)
    c = math.cos(omega * t + params.first_ball_angle_rad)
    s = math.sin(omega * t + params.first_ball_angle_rad)
    since_anchor = 0
    i = 0
    while True:
        if t == output_times[i]:
            states[0, i] = x
            states[1, i] = y
            states[2, i] = vx
            states[3, i] = vy
            if want_axial:
                states[4, i] = z
                states[5, i] = vz
            if not (abs(x) <= max_displacement_m and abs(y) <= max_displacement_m and abs(z) <= max_displacement_m
                    and abs(vx) < np.inf and abs(vy) < np.inf and abs(vz) < np.inf):
                return i + 1
            record(housing, i)
            if want_forces:
                px, py, _, _, _, _ = free_motion(housing)
                _accelerations(t, c, s, x - px, y - py, z, vx, vy, vz, params, defects, balls, active)
                for j in range(forces.shape[1]):
                    forces[i, j] = balls.load_n[j]
            i += 1
            if i == n_out:
                return n_out
        if t == interval_end:
            bp += 1
            interval_end = breakpoints[bp] if bp < n_bp else np.inf
            _set_ball_angles(balls, slip_angles, bp)
            active = _find_active_defects(0.5 * (t + (interval_end if interval_end < t_end else t_end)), params,
                                          defects, balls)
        stop = output_times[i] if output_times[i] < interval_end else interval_end
        span = stop - t
        if abs(span - last_span) > 1e-12 * span:  # else: the last interval's steps, to round-off
            last_span = span
            steps = math.ceil(span / max_step - 1e-9)
            if steps < 1:
                steps = 1
            h = span / steps
            ch, sh = _half_step_rotation(0.5 * omega * h)
            if abs(h - housing_step) > 1e-9 * h:  # output spans differ in their last bits: the housing's
                housing_step = h  # coefficients are kept within 1e-9 of h (phase error < 1e-14 s per step)
                set_step(housing, h)
        t_start = t
        for step in range(steps):
            # classical RK4; stage k evaluates at t0 + a_k h from the state advanced by a_k h
            # along stage k-1's derivative, (a_k) = (0, 1/2, 1/2, 1), weights (1, 2, 2, 1) / 6
            t0 = t_start + step * h
            cm = c * ch - s * sh
            sm = s * ch + c * sh
            ce = cm * ch - sm * sh
            se = sm * ch + cm * sh
            sum_vx = sum_vy = sum_vz = sum_ax = sum_ay = sum_az = 0.0
            free = free_motion(housing)
            fx0 = fy0 = fx1 = fy1 = fx2 = fy2 = 0.0
            vx_k, vy_k, vz_k, ax_k, ay_k, az_k = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
            for stage in range(4):
                a = 0.0 if stage == 0 else (1.0 if stage == 3 else 0.5)
                weight = 1.0 if stage == 0 or stage == 3 else 2.0
                c_k = c if stage == 0 else (ce if stage == 3 else cm)
                s_k = s if stage == 0 else (se if stage == 3 else sm)
                x_k = x + a * h * vx_k
                y_k = y + a * h * vy_k
                z_k = z + a * h * vz_k
                vx_k, vy_k, vz_k = vx + a * h * ax_k, vy + a * h * ay_k, vz + a * h * az_k
                px, py = pedestal_at_stage(housing, stage, free, fx0, fy0, fx1, fy1, fx2, fy2)
                ax_k, ay_k, az_k, ring_fx, ring_fy = _accelerations(t0 + a * h, c_k, s_k, x_k - px, y_k - py, z_k, vx_k,
                                                                    vy_k, vz_k, params, defects, balls, active)
                if stage == 0:
                    fx0, fy0 = ring_fx, ring_fy
                elif stage == 1:
                    fx1, fy1 = ring_fx, ring_fy
                elif stage == 2:
                    fx2, fy2 = ring_fx, ring_fy
                sum_vx += weight * vx_k
                sum_vy += weight * vy_k
                sum_vz += weight * vz_k
                sum_ax += weight * ax_k
                sum_ay += weight * ay_k
                sum_az += weight * az_k
            x += h / 6.0 * sum_vx
            y += h / 6.0 * sum_vy
            z += h / 6.0 * sum_vz
            vx += h / 6.0 * sum_ax
            vy += h / 6.0 * sum_ay
            vz += h / 6.0 * sum_az
            advance(housing, fx0, fy0, fx1 + fx2, fy1 + fy2, ring_fx, ring_fy)
            c = ce
            s = se
        t = stop
        since_anchor += steps
        if since_anchor >= _REANCHOR_STEPS:
            since_anchor = 0
            c = math.cos(omega * t + params.first_ball_angle_rad)
            s = math.sin(omega * t + params.first_ball_angle_rad)
