"""The ``mesh3d`` outer contact: a ball against the notched ring's height field, Hertz-exact (numba).

Frame of ``cases`` (metres, z the bearing axis). Nominal groove torus: groove-centre circle of
radius R_c, groove radius r_g (``meshes.heightfield``). For a ball of radius r at centre c:

- Penetration into the nominal torus, exactly: P the point of the groove-centre circle nearest
  to c, w = c - P, n_0 = w / |w|, δ = |w| + r - r_g (as ObjectContactSphereTorus computes it).
  The contact centre sits at (θ_c, ψ_c), the angles of n_0 around and across the groove.
- The contact is cut into strips along the rolling direction at fixed arc offsets s_i = i Δs from
  the contact centre (``slice_spacing_m``), those within ±1.05 λ b_0, b_0 = sqrt(2 δ / c_r) the
  rigid-overlap half-width of the paraboloid gap, c_r = 1/r - 1/(R_c + r_g cos ψ_c). The offsets
  do not move with δ, so within a step (the ball's angle held by its pocket) every slice's
  overlap is linear in δ and Newton sees no notch edge sweep across a slice. Slice i reads the torus point T_i at
  (θ_c + s_i / ρ_c, ψ_c), its exact geometric gap g_i = |T_i - c| - (r - δ) (0 at the centre) and
  the height field along its width; its overlap is the mean over the slice width of
  max(0, δ - g_i / λ² - d(θ)), exact for the field's piecewise-linear d (``multibody.field_reads``,
  zero-field strips skipped), so a notch edge crossing a slice changes its force continuously with the
  ball's position (a point sample would make the force a staircase of slice steps, which the time
  step aliases). Its effective deviation is d_i = δ - g_i / λ² - h_i.
- Where the field varies across the contact (a pit, a partial notch) the strips are cut across the
  groove too, into cells on the field's own rows (at ψ_c + ψ_j, every n-th row within the reach
  across, so at ψ_c = 0 each cell reads its row as ray cast, never a blend of two), each weighing
  the mean of h^(1/2) over its slice (a wall crossing it weighs the wetted part by its length); a
  contact whose cells would reach beyond the field is recorded (``FIELD_EXIT``) and refused by the caller.
  λ (``footprint_ratio``) sets how far the footprint spreads along the rolling direction: 1 is the
  rigid overlap (each slice's overlap is its true geometric interference); the Hertz half-width is
  λ = b_Hertz / b_0 (see ``hertz_footprint_ratio``).
- Slice force f_i = C(δ) w_i along the slice's own normal u_i (from c toward the surface point
  T_i + d_i n_i), so a notch edge pushes tangentially too. C(δ) = K_o δ^1.5 / Σ_j h0_j (u0_j · n_0)
  with h0_j the overlaps of the unnotched torus (d = 0), so the unnotched ring gives Q = K_o δ^1.5
  along n_0 exactly at every δ. Damping (Hunt-Crossley type, χ in s/m, proportional to the force,
  so it grows from zero as a slice enters): each point of a slice carries f (1 + χ ∂f/∂t), f its
  overlap and ∂f/∂t the rate at which it changes as the ball moves (the slices move with the ball,
  so rolling over the intact torus changes no overlap and costs no drag): w_i = h_i + χ ⟨f ∂f/∂t⟩_i
  (cells: h_i^p (1 + χ ḣ_i)), from the ball's approach in its meridian plane (the change of the
  nominal overlap) and the field sliding under the slice as θ_c turns, integrated by parts so that
  a wall crossing a slice hands its term on to the next one without a jump (the approach part is
  clipped at zero per slice, the sliding part is not: its terms mean something only summed). Entering a notch the
  overlaps fall and the force drops by χ d/dt ∫ f²/2 (±1.7 % of Q for the 6205 at 1.47 m/s).

Every slice force passes through the ball centre: no moment on the ball.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numba
import numpy as np

from cases import BearingGeometry
from cases.hertz import ellipticity, hertz_deflection_m, outer_contact_curvature, outer_gap_curvature_per_m
from meshes.contact import outer_contact_semi_major_m
from meshes.heightfield import REACH_MARGIN, HeightField
from meshes.heightfield_interp import contact_rows, deviation_at_m, is_nominal, rough_cell_prefix
from multibody.ball_surface import PIT_COLUMNS, global_pits, pit_near, torus_cap_fraction, with_pit
from multibody.field_reads import strip_overlap_m

FOOTPRINT_MARGIN = REACH_MARGIN  # the field's own reach (meshes.heightfield): one number
"""The slices span this times λ b_0 (the exact torus gap closes slightly beyond the paraboloid's)."""
FIELD_EXIT = 12
"""Index in ``OuterContactLaw.parameters`` where the kernel keeps the largest nominal ball load
K_o δ^1.5 (N; δ the ball's overlap with the nominal torus, larger than the load's over a defect the
ball drops into) at which a contact cut across the groove reached beyond the height field (0: never)."""


@dataclass(frozen=True)
class OuterContactLaw:
    """Everything the kernel needs, as plain numbers and the height-field grid (SI)."""

    field: HeightField
    ball_radius_m: float
    outer_constant_n_m15: float
    slice_spacing_m: float
    footprint_ratio: float
    hunt_crossley_s_m: float
    across_spacing_m: float = 0.0

    @cached_property
    def rough_prefix(self) -> np.ndarray:
        """Running count of the field's cells off the nominal torus (``meshes.heightfield_interp``)."""
        return rough_cell_prefix(self.field.grid_m, self.field.step_fraction)

    @cached_property
    def parameters(self) -> np.ndarray:
        f = self.field
        return np.array([f.groove_centre_radius_m, f.groove_radius_m, self.ball_radius_m, self.outer_constant_n_m15,
                         self.slice_spacing_m, self.footprint_ratio, self.hunt_crossley_s_m, f.around_step_rad,
                         f.across_first_rad, f.across_step_rad, float(np.min(f.grid_m)), self.across_spacing_m, 0.0])

    @property
    def field_exit_load_n(self) -> float:
        """The largest ball load (N) at which a contact cut across the groove left the field since the
        caller last set ``parameters[FIELD_EXIT]`` to 0 (0: none)."""
        return float(self.parameters[FIELD_EXIT])

    @property
    def covered_load_n(self) -> float:
        """The ball load (N) up to which a centred contact cut across the groove stays on the field: its cells
        reach FOOTPRINT_MARGIN sqrt(2 δ / (1/r - 1/r_g)) across, δ = (Q / K_o)^(2/3)."""
        f = self.field
        reach_m = f.across_limit_rad * f.groove_radius_m / FOOTPRINT_MARGIN
        overlap_m = 0.5 * reach_m**2 * (1.0 / self.ball_radius_m - 1.0 / f.groove_radius_m)
        return self.outer_constant_n_m15 * overlap_m**1.5

    def field_exit_reason(self, load_n: float) -> str:
        """Why a run whose contact at ``load_n`` (N) left the field is refused, naming the setting to change."""
        overlap_um = hertz_deflection_m(load_n, self.outer_constant_n_m15) * 1e6
        return (f"a ball {overlap_um:.3g} um into the nominal groove (a ball load of {load_n:.4g} N on the intact "
                f"ring) takes its contact across the groove beyond the height field (|z| <= "
                f"{self.field.half_width_m * 1e3:.4g} mm: the contact at height_field_load_margin x the case's "
                f"largest static ball load, at the largest loaded contact angle or centred on an off-centre defect, "
                f"meeting the groove centre up to {self.covered_load_n:.4g} N); raise height_field_load_margin")


def hertz_footprint_ratio(geometry: BearingGeometry, ball_load_n: float) -> float:
    """b_Hertz / b_0: the Hertz semi-minor axis (rolling direction, a / κ) over the rigid-overlap
    half-width sqrt(2 δ / c_r) at Q = K_o δ^1.5; independent of the load (both grow as δ^0.5)."""
    from cases.hertz import outer_constant_n_m15

    kappa = ellipticity(outer_contact_curvature(geometry).curvature_difference)
    semi_minor = outer_contact_semi_major_m(geometry, ball_load_n) / kappa
    delta = hertz_deflection_m(ball_load_n, outer_constant_n_m15(geometry))
    rolling_curvature = outer_gap_curvature_per_m(geometry)
    return semi_minor / math.sqrt(2.0 * delta / rolling_curvature)


@numba.njit(cache=False)
def _strip(parameters, grid_m, step_fraction, rough_prefix, centre_m, motion, delta, theta_c, psi, across_gap_m, exponent,
           reach_slices, nominal, n0x, n0y, n0z, pit, pitted):
    """Σ over the slices at across angle ψ of the unnotched weights h0^p (u0 · n_0) and the force weights h^p (1 + χ ḣ)₊ u
    (global); ``across_gap_m`` the torus gap at (θ_c, ψ), n_0 the contact normal, ``motion`` the ball's rates (``_motion``);
    ``pitted``: the ball's pit (``pit``, ``multibody.ball_surface``) may reach the contact (each slice loses its cap's part)."""
    centre_radius, groove_radius, ball_radius = parameters[0], parameters[1], parameters[2]
    spacing, ratio, chi = parameters[4], parameters[5], parameters[6]
    around_step, across_first, across_step, lowest = parameters[7], parameters[8], parameters[9], parameters[10]
    theta_rate, psi_rate, across_distance_rate, probe_s = motion[0], motion[1], motion[5], motion[6]
    cos_p, sin_p = math.cos(psi), math.sin(psi)
    contact_radius = centre_radius + groove_radius * cos_p
    step = spacing / contact_radius
    cos_step, sin_step = math.cos(step), math.sin(step)
    theta = theta_c - reach_slices * step
    ct, st = math.cos(theta), math.sin(theta)
    reference, fx, fy, fz = 0.0, 0.0, 0.0, 0.0
    inverse_square = 1.0 / (ratio * ratio)
    for index in range(2 * reach_slices + 1):
        nx, ny, nz = cos_p * ct, cos_p * st, sin_p  # torus normal at the slice
        tx = (centre_radius * ct + groove_radius * nx) - centre_m[0]
        ty = (centre_radius * st + groove_radius * ny) - centre_m[1]
        tz = groove_radius * nz - centre_m[2]
        to_torus = math.sqrt(tx * tx + ty * ty + tz * tz)
        gap = to_torus - (ball_radius - delta)
        overlap_nominal = delta - across_gap_m - (gap - across_gap_m) / (ratio * ratio)
        if overlap_nominal > 0.0:
            reference += overlap_nominal ** exponent * (tx * n0x + ty * n0y + tz * n0z) / to_torus
        # d/dt of the nominal overlap r - |A - c| - (|T - c| - |A - c|) / λ² (T the slice's torus point): only the
        # ball's motion in its meridian plane changes it (the torus is symmetric about z), T moving with ψ
        offset = (index - reach_slices) * spacing
        drift = offset * groove_radius * sin_p / contact_radius  # ∂T/∂ψ along the groove (its θ = θ_c + s / ρ_ψ)
        tdx = psi_rate * (-groove_radius * sin_p * ct - drift * st) - motion[2]
        tdy = psi_rate * (-groove_radius * sin_p * st + drift * ct) - motion[3]
        tdz = psi_rate * groove_radius * cos_p - motion[4]
        level_rate = (-(1.0 - inverse_square) * across_distance_rate
                      - inverse_square * (tx * tdx + ty * tdy + tz * tdz) / to_torus)
        overlap = max(overlap_nominal, 0.0)
        damping = overlap * level_rate  # the slice's mean of f ∂f/∂t (m²/s): here the nominal overlap's change
        sliding = 0.0
        if not nominal and (overlap_nominal > 0.0 or lowest < 0.0):
            low, high = theta - 0.5 * step, theta + 0.5 * step
            overlap = strip_overlap_m(grid_m, step_fraction, rough_prefix, around_step, across_first, across_step, low, high,
                                      psi, overlap_nominal, exponent, pitted)  # cells: the p-mean, a wall weighs the wetted area
            damping = overlap * level_rate
            if theta_rate != 0.0:
                # the field sliding under the slice at v = θ̇_c ρ_ψ: f ∂f/∂t = v f (∂f/∂s - L') on the wetted part,
                # integrated by parts with the level L linear across the slice (slope L' = dL/ds), so a wall
                # crossing the slice's edge hands its term on to the next slice (no jump); less the same terms
                # over the nominal torus, which the field leaves unchanged (zero wherever d = 0)
                slope = -inverse_square * (ty * ct - tx * st) / to_torus
                level_low, level_high = overlap_nominal - 0.5 * slope * spacing, overlap_nominal + 0.5 * slope * spacing
                edge_low = max(0.0, level_low - deviation_at_m(grid_m, step_fraction, around_step, across_first,
                                                               across_step, low, psi))
                edge_high = max(0.0, level_high - deviation_at_m(grid_m, step_fraction, around_step, across_first,
                                                                 across_step, high, psi))
                squares = (edge_high * edge_high - edge_low * edge_low
                           - max(0.0, level_high) ** 2 + max(0.0, level_low) ** 2)
                sliding = theta_rate * contact_radius * (0.5 * squares / spacing
                                                         - slope * (overlap - max(0.0, overlap_nominal)))
            if psi_rate != 0.0:  # the field moving across under the slice (ψ̇_c; zero under a radial load)
                later = strip_overlap_m(grid_m, step_fraction, rough_prefix, around_step, across_first, across_step, low,
                                        high, psi + psi_rate * probe_s, overlap_nominal, exponent, pitted)
                damping += overlap * (later - overlap) / probe_s
            if pitted:  # the ball's surface lies d' lower over the part of the slice inside its pit's cap
                fraction = torus_cap_fraction(pit, centre_m, contact_radius, groove_radius * sin_p, low, high)
                if fraction > 0.0:
                    inside = strip_overlap_m(grid_m, step_fraction, rough_prefix, around_step, across_first, across_step,
                                             low, high, psi, overlap_nominal - pit[0], exponent, True)
                    pitted_overlap = with_pit(overlap, inside, fraction, exponent)
                    damping += (pitted_overlap - overlap) * level_rate  # the approach part on what is left
                    overlap = pitted_overlap
        deviation = overlap_nominal - overlap  # the slice's effective deviation
        theta += step
        ct, st = ct * cos_step - st * sin_step, st * cos_step + ct * sin_step  # rotate on by one slice
        if overlap <= 0.0:
            continue
        ux, uy, uz = tx + deviation * nx, ty + deviation * ny, tz + deviation * nz
        length = math.sqrt(ux * ux + uy * uy + uz * uz)
        ux, uy, uz = ux / length, uy / length, uz / length
        # Hunt-Crossley per point, f (1 + χ ∂f/∂t), over the slice (cells: h^p (1 + χ ḣ), ḣ the mean rate)
        factor = chi * max(overlap_nominal, overlap) ** (exponent - 1.0)
        weight = max(0.0, overlap ** exponent + factor * damping) + factor * sliding
        fx -= weight * ux
        fy -= weight * uy
        fz -= weight * uz
    return reference, fx, fy, fz


_FIXED = np.zeros(3)
"""A fixed outer ring's position and velocity (m, m/s)."""
PROBE_M = 1e-9
"""The field term of a slice's overlap rate is the change of its mean overlap over the time the ball
takes to move this far (m; 1e-4 of a slice, so the one-sided difference is exact but within it of a wall)."""


@numba.njit(cache=False)
def _motion(centre_m, velocity_m_s, centre_radius):
    """[θ̇_c, ψ̇_c (rad/s), the meridian velocity v - θ̇_c e_z × c (m/s, 3), 0 (the rate of |A - c|, set per
    across angle), the probe time (s, 0 at rest)] of a ball at ``centre_m`` moving at ``velocity_m_s``."""
    x, y, z = centre_m[0], centre_m[1], centre_m[2]
    vx, vy, vz = velocity_m_s[0], velocity_m_s[1], velocity_m_s[2]
    rho_squared = x * x + y * y
    theta_rate = (x * vy - y * vx) / rho_squared
    rho = math.sqrt(rho_squared)
    radial, radial_rate = rho - centre_radius, (x * vx + y * vy) / rho
    psi_rate = (radial * vz - z * radial_rate) / (radial * radial + z * z)
    speed = math.sqrt(vx * vx + vy * vy + vz * vz)
    probe = PROBE_M / speed if speed > 0.0 else 0.0
    return np.array([theta_rate, psi_rate, vx + theta_rate * y, vy - theta_rate * x, vz, 0.0, probe])


@numba.njit(cache=False)
def ball_force_n(parameters: np.ndarray, grid_m: np.ndarray, step_fraction: np.ndarray, rough_prefix: np.ndarray,
                 centre_m: np.ndarray, velocity_m_s: np.ndarray, out_n: np.ndarray, pit: np.ndarray) -> float:
    """Add the contact force on one ball (N, global frame) to ``out_n``; return its penetration δ (m). ``pit``:
    the ball's pit row in the global frame (``multibody.ball_surface``; depth 0: none)."""
    centre_radius, groove_radius, ball_radius, constant = parameters[0], parameters[1], parameters[2], parameters[3]
    spacing, ratio = parameters[4], parameters[5]
    around_step, across_first, across_step = parameters[7], parameters[8], parameters[9]
    lowest, across_spacing = parameters[10], parameters[11]
    rho = math.hypot(centre_m[0], centre_m[1])
    theta_c = math.atan2(centre_m[1], centre_m[0])
    radial, axial = rho - centre_radius, centre_m[2]
    distance = math.hypot(radial, axial)
    delta = distance + ball_radius - groove_radius
    if delta <= 0.0 and lowest >= 0.0:
        return delta
    psi_c = math.atan2(axial, radial)
    normal_x, normal_y, normal_z = radial * math.cos(theta_c) / distance, radial * math.sin(theta_c) / distance, axial / distance
    contact_radius = centre_radius + groove_radius * math.cos(psi_c)
    reach = max(delta, 1e-9)  # a ball off the torus still meets material added inward (negative d)
    reach_slices = int(FOOTPRINT_MARGIN * ratio * math.sqrt(2.0 * reach / (1.0 / ball_radius - 1.0 / contact_radius))
                       / spacing)
    reach_angle = (reach_slices + 1) * spacing / contact_radius
    # the ball's pit within the contact's reach on the ball (along or across, whichever is wider; 10 % margin)
    reach_on_ball = max((reach_slices + 1) * spacing,
                        FOOTPRINT_MARGIN * math.sqrt(2.0 * reach / (1.0 / ball_radius - 1.0 / groove_radius)))
    pitted = pit_near(pit, normal_x, normal_y, normal_z, 1.1 * reach_on_ball / ball_radius)
    # over the nominal torus every slice's mean overlap is its nominal one (skips the field)
    nominal = (lowest >= 0.0 and not pitted
               and is_nominal(rough_prefix, around_step, theta_c - reach_angle, theta_c + reach_angle))
    exponent, cut, first_row, last_row, stride = 1.0, False, 0, 0, 1
    if across_spacing > 0.0 and not nominal:  # cells across the groove: h^0.5 per cell integrates to h per strip
        # (over the nominal torus the strips give the same Hertz force: the cells are only needed at a defect),
        # one on every stride-th row of the field (offset by ψ_c: on the rows themselves at ψ_c = 0)
        exponent, cut = 0.5, True
        reach_across = FOOTPRINT_MARGIN * math.sqrt(2.0 * reach / (1.0 / ball_radius - 1.0 / groove_radius)) / groove_radius
        stride = max(1, int(across_spacing / (across_step * groove_radius) * (1.0 + 1e-9)))
        first_row, last_row = contact_rows(grid_m.shape[0], across_first, across_step, stride, -reach_across, reach_across)
        if abs(psi_c) + reach_across > -across_first:  # the field ends inside the contact: kept for the caller to refuse
            parameters[FIELD_EXIT] = max(parameters[FIELD_EXIT], constant * max(delta, 0.0) ** 1.5)
    motion = _motion(centre_m, velocity_m_s, centre_radius)
    reference, fx, fy, fz = 0.0, 0.0, 0.0, 0.0
    for row in range(first_row, last_row + 1, stride):
        psi = psi_c + across_first + row * across_step if cut else psi_c
        # exact torus gap at (θ_c, ψ): the groove-centre point P, the torus point P + r_g n
        cos_p, sin_p = math.cos(psi), math.sin(psi)
        px, py = centre_radius * math.cos(theta_c), centre_radius * math.sin(theta_c)
        gx = px + groove_radius * cos_p * math.cos(theta_c) - centre_m[0]
        gy = py + groove_radius * cos_p * math.sin(theta_c) - centre_m[1]
        gz = groove_radius * sin_p - centre_m[2]
        across_gap = math.sqrt(gx * gx + gy * gy + gz * gz) - (ball_radius - delta)
        if across_gap >= delta and lowest >= 0.0:
            continue
        # the rate of |A - c|, A = P + r_g n moving across the groove with ψ
        across_distance = across_gap + ball_radius - delta
        motion[5] = ((motion[1] * groove_radius * (-sin_p * math.cos(theta_c) * gx - sin_p * math.sin(theta_c) * gy
                                                   + cos_p * gz)
                      - (motion[2] * gx + motion[3] * gy + motion[4] * gz)) / across_distance)
        part = _strip(parameters, grid_m, step_fraction, rough_prefix, centre_m, motion, delta, theta_c, psi, across_gap,
                      exponent, reach_slices, nominal, normal_x, normal_y, normal_z, pit, pitted)
        reference += part[0]
        fx += part[1]
        fy += part[2]
        fz += part[3]
    if reference <= 0.0:
        if fx == 0.0 and fy == 0.0 and fz == 0.0:
            return delta
        reference = 1e-12  # only inward material touches: a vanishing stiffness scale
    scale = constant * max(delta, 0.0) ** 1.5 / reference if delta > 0.0 else 0.0
    out_n[0] += scale * fx
    out_n[1] += scale * fy
    out_n[2] += scale * fz
    return delta


@numba.njit(cache=False)
def balls_force(parameters, grid_m, step_fraction, rough_prefix, reference_m, q, q_t) -> np.ndarray:
    """``balls_on_ring_force`` with the outer ring fixed."""
    return balls_on_ring_force(parameters, grid_m, step_fraction, rough_prefix, reference_m, q, q_t, _FIXED, _FIXED,
                               np.zeros((reference_m.shape[0], PIT_COLUMNS)))


@numba.njit(cache=False)
def balls_jacobian(parameters, grid_m, step_fraction, rough_prefix, reference_m, q, q_t, factor_q, factor_q_t) -> np.ndarray:
    """``balls_on_ring_jacobian`` with the outer ring fixed."""
    return balls_on_ring_jacobian(parameters, grid_m, step_fraction, rough_prefix, reference_m, q, q_t, _FIXED, _FIXED,
                                  factor_q, factor_q_t, np.zeros((reference_m.shape[0], PIT_COLUMNS)))


@numba.njit(cache=False)
def balls_on_ring_force(parameters, grid_m, step_fraction, rough_prefix, reference_m, q, q_t, ring_m,
                        ring_m_s, pit_table) -> np.ndarray:
    """Generalized forces on the ball nodes' coordinates (6 per ball: x, y, z, then three
    rotations, which get none); ``reference_m`` (balls, 3) the nodes' reference positions, ``ring_m`` and
    ``ring_m_s`` the outer ring's position and velocity (zeros when fixed; ``multibody.housing``): each ball
    meets the field at its position and velocity relative to the ring; ``pit_table`` the balls' pits in their
    body frames (``multibody.ball_surface.ball_pit_table``), turned by each node's rotation."""
    balls = reference_m.shape[0]
    forces = np.zeros(6 * balls)
    pits = global_pits(pit_table, q)
    centre = np.empty(3)
    velocity = np.empty(3)
    for ball in range(balls):
        for k in range(3):
            centre[k] = reference_m[ball, k] + q[6 * ball + k] - ring_m[k]
            velocity[k] = q_t[6 * ball + k] - ring_m_s[k]
        ball_force_n(parameters, grid_m, step_fraction, rough_prefix, centre, velocity, forces[6 * ball:6 * ball + 3],
                     pits[ball])
    return forces


@numba.njit(cache=False)
def balls_on_ring_jacobian(parameters, grid_m, step_fraction, rough_prefix, reference_m, q, q_t, ring_m, ring_m_s,
                           factor_q, factor_q_t, pit_table) -> np.ndarray:
    """-(f_q dF/dq + f_q_t dF/dq_t) by forward differences, block diagonal (3 x 3 per ball: the pit's turning
    with the ball's rotation is left out); the ring and the pits as in ``balls_on_ring_force``."""
    balls = reference_m.shape[0]
    pits = global_pits(pit_table, q)
    size = 6 * balls
    jacobian = np.zeros((size, size))
    centre = np.empty(3)
    velocity = np.empty(3)
    base = np.zeros(3)
    bumped = np.zeros(3)
    step_q, step_v = 1e-10, 1e-5
    for ball in range(balls):
        for k in range(3):
            centre[k] = reference_m[ball, k] + q[6 * ball + k] - ring_m[k]
            velocity[k] = q_t[6 * ball + k] - ring_m_s[k]
        base[:] = 0.0
        ball_force_n(parameters, grid_m, step_fraction, rough_prefix, centre, velocity, base, pits[ball])
        for k in range(3):
            for kind in range(2):
                bumped[:] = 0.0
                if kind == 0:
                    centre[k] += step_q
                    ball_force_n(parameters, grid_m, step_fraction, rough_prefix, centre, velocity, bumped, pits[ball])
                    centre[k] -= step_q
                    weight = factor_q / step_q
                else:
                    velocity[k] += step_v
                    ball_force_n(parameters, grid_m, step_fraction, rough_prefix, centre, velocity, bumped, pits[ball])
                    velocity[k] -= step_v
                    weight = factor_q_t / step_v
                for row in range(3):
                    jacobian[6 * ball + row, 6 * ball + k] -= weight * (bumped[row] - base[row])
    return jacobian


def single_ball_force_n(law: OuterContactLaw, centre_m: np.ndarray, velocity_m_s: np.ndarray | None = None,
                        pit: np.ndarray | None = None) -> np.ndarray:
    """The contact force (N, global frame) on one ball at ``centre_m`` (m) moving at ``velocity_m_s``, with
    ``pit`` its pit row in the global frame (``multibody.ball_surface``; default none)."""
    out = np.zeros(3)
    velocity = np.zeros(3) if velocity_m_s is None else np.asarray(velocity_m_s, dtype=float)
    row = np.zeros(PIT_COLUMNS) if pit is None else np.asarray(pit, dtype=float)
    ball_force_n(law.parameters, law.field.grid_m, law.field.step_fraction, law.rough_prefix,
                 np.asarray(centre_m, dtype=float), velocity, out, row)
    return out
