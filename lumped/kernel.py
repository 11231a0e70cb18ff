"""Compiled right-hand side of Li et al. eqs (14)-(16) and an RK4 that lands on every defect edge.

State (x, y, v_x, v_y) of the shaft centre in the frame of ``cases`` (m, m/s).
The cage angle ω_c t + θ_1 enters through its cosine and sine, advanced by exact rotations
(re-anchored every few hundred steps), so a right-hand side costs no trigonometric call.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_REANCHOR_STEPS = 256
DEFECT_COLUMNS = 14


def defect_table(shapes) -> np.ndarray:
    """One row per defect for the kernel: (θ_s, ΔΦ/2, λ_max, R_λ, form, cos θ_s, sin θ_s,
    cos and sin of the lower edge, cos and sin of the upper edge, R, r, depth)."""
    table = np.zeros((len(shapes), DEFECT_COLUMNS))
    for k, shape in enumerate(shapes):
        lower = shape.centre_rad - shape.half_span_rad
        upper = shape.centre_rad + shape.half_span_rad
        table[k] = (
            shape.centre_rad, shape.half_span_rad, shape.max_deviation_m, shape.curvature_radius_m,
            float(shape.form), math.cos(shape.centre_rad), math.sin(shape.centre_rad),
            math.cos(lower), math.sin(lower), math.cos(upper), math.sin(upper),
            shape.raceway_radius_m, shape.ball_radius_m, shape.depth_m,
        )
    return table


@njit(cache=True)
def _active_defects(t, cage_speed, first_angle, ball_count, centres, half_spans, out):
    """β_jk (eq. 17) at time t: for each ball the index of the defect it is in, or -1."""
    two_pi = 2.0 * math.pi
    for j in range(ball_count):
        theta = cage_speed * t + two_pi * j / ball_count + first_angle
        out[j] = -1
        for k in range(centres.shape[0]):
            offset = (theta - centres[k] + math.pi) % two_pi - math.pi
            if abs(offset) < half_spans[k]:
                out[j] = k
                break


@njit(cache=True)
def edge_limited_radius_m(cos_to_edge, raceway_radius, ball_radius):
    """Largest radial position of a ball centre before the ball touches one notch edge (m).

    The edge is a point of the raceway circle (radius R) at angle Δ from the ball's radial line:
    |C - E|² = ρ² + R² - 2 ρ R cos Δ = r² has the smaller root ρ = R cos Δ - sqrt(r² - R² sin² Δ).
    """
    sin_squared = max(0.0, 1.0 - cos_to_edge * cos_to_edge)
    return raceway_radius * cos_to_edge - math.sqrt(max(0.0, ball_radius**2 - raceway_radius**2 * sin_squared))


@njit(cache=True)
def geometric_deviation_m(cos_to_lower_edge, cos_to_upper_edge, raceway_radius, ball_radius, depth):
    """Radial drop of a rigid ball between the two edges of a notch, limited by its bottom (m).

    Zero when the ball sits on an edge, C_dr - C_do (eq. 8) midway, never below 0.
    """
    seated = raceway_radius - ball_radius
    limit = min(
        edge_limited_radius_m(cos_to_lower_edge, raceway_radius, ball_radius),
        edge_limited_radius_m(cos_to_upper_edge, raceway_radius, ball_radius),
        raceway_radius + depth - ball_radius,
    )
    return max(0.0, limit - seated)


@njit(cache=True)
def _accelerations(t, c, s, x, y, vx, vy, active, params, ball_cos0, ball_sin0, defects, forces):
    """(a_x, a_y) of eq. (15) with the contact sums of eq. (14); per-ball loads Q_j into ``forces``.

    (c, s) = cos, sin of the cage angle ω_c t + θ_1;
    params = (ω_c, θ_1, K, e, m, c, F_r, F_e, g, ω_i, contact exponent 1.5 or 1);
    ``defects`` rows: see :func:`defect_table`.
    """
    stiffness = params[2]
    ecc = params[3]
    mass = params[4]
    sqrt_power = params[10] == 1.5  # Hertz: δ^{3/2} = δ sqrt(δ); else linear
    fx = 0.0
    fy = 0.0
    for j in range(ball_cos0.shape[0]):
        cj = c * ball_cos0[j] - s * ball_sin0[j]
        sj = s * ball_cos0[j] + c * ball_sin0[j]
        deflection = x * cj + y * sj - ecc
        k = active[j]
        if k >= 0:
            if defects[k, 4] == 0.0:
                cos_offset = defects[k, 5] * cj + defects[k, 6] * sj
                deflection -= defects[k, 2] - defects[k, 3] * (1.0 - cos_offset)
            else:
                deflection -= geometric_deviation_m(
                    defects[k, 7] * cj + defects[k, 8] * sj, defects[k, 9] * cj + defects[k, 10] * sj,
                    defects[k, 11], defects[k, 12], defects[k, 13],
                )
        load = 0.0
        if deflection > 0.0:
            load = stiffness * deflection
            if sqrt_power:
                load *= math.sqrt(deflection)
            fx += load * cj
            fy += load * sj
        forces[j] = load
    ext_x = params[6]
    ext_y = -mass * params[8]
    if params[7] != 0.0:
        ext_x += params[7] * math.cos(params[9] * t)
        ext_y += params[7] * math.sin(params[9] * t)
    return (ext_x - params[5] * vx - fx) / mass, (ext_y - params[5] * vy - fy) / mass


@njit(cache=True)
def integrate(output_times, breakpoints, max_step, params, defects, ball_count, state0, want_forces):
    """Fixed-step RK4 over the union of output times and defect-edge crossings.

    Between two consecutive stops the step is the largest h <= max_step that divides the
    interval evenly; the defect membership β_jk is frozen per interval (evaluated at its
    midpoint), so every RK4 stage sees the smooth right-hand side of that interval.
    Returns (states[n, 4], forces[n, Z] or an empty [0, Z] array).
    """
    n_out = output_times.shape[0]
    states = np.empty((n_out, 4))
    forces_out = np.zeros((n_out if want_forces else 0, ball_count))
    ball_cos0 = np.cos(2.0 * math.pi * np.arange(ball_count) / ball_count)
    ball_sin0 = np.sin(2.0 * math.pi * np.arange(ball_count) / ball_count)
    centres = defects[:, 0].copy()
    half_spans = defects[:, 1].copy()
    active = np.empty(ball_count, dtype=np.int64)
    forces = np.empty(ball_count)
    cage_speed = params[0]
    first_angle = params[1]
    x, y, vx, vy = state0[0], state0[1], state0[2], state0[3]
    t = output_times[0]
    t_end = output_times[n_out - 1]
    n_bp = breakpoints.shape[0]
    bp = 0
    while bp < n_bp and breakpoints[bp] <= t:
        bp += 1
    interval_end = breakpoints[bp] if bp < n_bp else np.inf
    _active_defects(0.5 * (t + min(interval_end, t_end)), cage_speed, first_angle, ball_count,
                    centres, half_spans, active)
    c = math.cos(cage_speed * t + first_angle)
    s = math.sin(cage_speed * t + first_angle)
    h_rotation = -1.0
    ch = 1.0
    sh = 0.0
    since_anchor = 0
    i = 0
    while True:
        if t == output_times[i]:
            states[i, 0] = x
            states[i, 1] = y
            states[i, 2] = vx
            states[i, 3] = vy
            if want_forces:
                _accelerations(t, c, s, x, y, vx, vy, active, params, ball_cos0, ball_sin0,
                               defects, forces)
                forces_out[i, :] = forces
            i += 1
            if i == n_out:
                break
        if t == interval_end:
            bp += 1
            interval_end = breakpoints[bp] if bp < n_bp else np.inf
            _active_defects(0.5 * (t + min(interval_end, t_end)), cage_speed, first_angle,
                            ball_count, centres, half_spans, active)
        stop = min(output_times[i], interval_end)
        steps = max(1, int(math.ceil((stop - t) / max_step - 1e-9)))
        h = (stop - t) / steps
        if h != h_rotation:
            h_rotation = h
            ch = math.cos(0.5 * cage_speed * h)
            sh = math.sin(0.5 * cage_speed * h)
        t_start = t
        for step in range(steps):
            t0 = t_start + step * h
            cm = c * ch - s * sh
            sm = s * ch + c * sh
            ce = cm * ch - sm * sh
            se = sm * ch + cm * sh
            a1x, a1y = _accelerations(t0, c, s, x, y, vx, vy, active, params, ball_cos0, ball_sin0, defects, forces)
            x2 = x + 0.5 * h * vx
            y2 = y + 0.5 * h * vy
            vx2 = vx + 0.5 * h * a1x
            vy2 = vy + 0.5 * h * a1y
            a2x, a2y = _accelerations(t0 + 0.5 * h, cm, sm, x2, y2, vx2, vy2, active, params,
                                      ball_cos0, ball_sin0, defects, forces)
            x3 = x + 0.5 * h * vx2
            y3 = y + 0.5 * h * vy2
            vx3 = vx + 0.5 * h * a2x
            vy3 = vy + 0.5 * h * a2y
            a3x, a3y = _accelerations(t0 + 0.5 * h, cm, sm, x3, y3, vx3, vy3, active, params,
                                      ball_cos0, ball_sin0, defects, forces)
            x4 = x + h * vx3
            y4 = y + h * vy3
            vx4 = vx + h * a3x
            vy4 = vy + h * a3y
            a4x, a4y = _accelerations(t0 + h, ce, se, x4, y4, vx4, vy4, active, params, ball_cos0, ball_sin0, defects, forces)
            x += h / 6.0 * (vx + 2.0 * vx2 + 2.0 * vx3 + vx4)
            y += h / 6.0 * (vy + 2.0 * vy2 + 2.0 * vy3 + vy4)
            vx += h / 6.0 * (a1x + 2.0 * a2x + 2.0 * a3x + a4x)
            vy += h / 6.0 * (a1y + 2.0 * a2y + 2.0 * a3y + a4y)
            c = ce
            s = se
        t = stop
        since_anchor += steps
        if since_anchor >= _REANCHOR_STEPS:
            since_anchor = 0
            c = math.cos(cage_speed * t + first_angle)
            s = math.sin(cage_speed * t + first_angle)
    return states, forces_out
