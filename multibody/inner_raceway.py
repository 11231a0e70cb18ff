"""The ``mesh3d`` inner contact over the notched inner ring: a ball against the inner ring's height field,
read in the ring's rotating frame, Hertz-exact on the intact ring (numba; issue 19).

Frame of ``cases`` (metres), the ball's centre c relative to the ring's centre. The inner groove torus:
groove-centre circle of radius R_c = R_i + r_gi - c_r (c_r = P_d / 2 + e the clearance) about the
ring's centre in a plane normal to z (its tilts held), the raceway at ρ = R_c - r_gi cos ψ,
z = r_gi sin ψ (ψ across the groove, ``meshes.heightfield`` with ``part = "inner"``). The field d(θ', ψ)
(positive = material removed) is that of the ring at t = 0, so a point at angle θ around z is read
at θ' = θ - φ, φ the ring's rotation about z (its node's coordinate, prescribed at the shaft speed).

- Nominal law (the project's exact torus contact, ``multibody.inner_contact``): P the circle's point nearest to c,
  w = c - P, n_0 = w / |w|, δ = |w| + r - r_gi, force on the ball -(K_i δ^1.5 + d_c δ̇) n_0 (δ̇ = n_0 · ċ,
  ċ relative to the ring). Wherever the field is zero under the contact's reach (``is_nominal``) the
  law is exactly that: an intact ring, or the notched one away from its defect, is Hertz-exact. (The damping
  grows over the first DAMPING_ONSET_M of penetration and the force is never negative: both continuous at a
  ball's entry into and exit from contact, where Exudyn's contact iterates on its contact state instead.)
- Near a defect the contact is cut into strips along the rolling direction, Δs = ``slice_spacing_m``
  apart at the contact centre's circle, spanning REACH_MARGIN x the rigid half-width
  sqrt(2 δ / (1/r + 1/ρ_ψ)) (the inner raceway is convex around: its own curvature 1/ρ_ψ adds to the
  ball's), and, where the field varies across the groove (a pit, a partial notch), across it too into
  cells on the field's rows (as ``multibody.outer_contact``), weight exponent p = 1 for strips and 1/2
  for cells (h^(1/2) over a cell integrates across to the strip's h). Strip or cell i at the torus
  point T_i has the rigid interference L_i = r - |T_i - c| and the overlap h_i, the exact p-mean over
  its width of max(0, L_i - d) (``multibody.field_reads``); its force direction u_i
  points from the surface point T_i + (L_i - h_i) n_i to c (a wall pushes tangentially too); u0_i the
  same on the intact torus (h = L).
- Force on the ball: -(K_i δ^1.5 + d_c δ̇) [n_0 + (Σ h_i^p u_i - Σ L_i^p u0_i) / Σ L_i^p (u0_i · n_0)]:
  on the intact torus the bracket is n_0 exactly, over a defect the lost strips take their share of the
  force and of the damping with them. No Hunt-Crossley term for the field sliding under the strips
  (``multibody.outer_contact`` has one): the damping is the inner contact's linear d_c δ̇.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numba
import numpy as np

from cases import Case
from cases.hertz import hertz_deflection_m
from meshes.heightfield import REACH_MARGIN, HeightField
from meshes.heightfield_interp import contact_rows, is_nominal, rough_cell_prefix
from multibody.ball_surface import PIT_COLUMNS, pit_near, torus_cap_fraction, with_pit
from multibody.field_reads import strip_overlap_m

FIELD_EXIT = 10
"""Index in ``InnerContactLaw.parameters`` where the kernel keeps the largest nominal ball load K_i δ^1.5
(N) at which a contact cut across the groove reached beyond the inner ring's field (0: never)."""
DAMPING_ONSET_M = 10e-9
"""The damping d_c δ̇ grows linearly over the first 10 nm of penetration (a ball entering the load zone: its
force starts from 0 instead of jumping to d_c δ̇, which made the modified Newton iteration fail; loaded
contacts sit at δ ~ 1-3 µm, where the law is the full d_c δ̇), and the force never pulls (>= 0)."""
RING_ROTATION = 5
"""Index of the ring's rotation about z among its node's coordinates (NodeRigidBodyRxyz)."""


@dataclass(frozen=True)
class InnerContactLaw:
    """The inner contact's numbers (SI): the torus with the clearance, K_i, d_c and, for a notched inner
    ring, its height field (None: the intact ring, a zero field standing in) and the strip sizes."""

    centre_radius_m: float
    groove_radius_m: float
    ball_radius_m: float
    inner_constant_n_m15: float
    damping_n_s_m: float
    field: HeightField | None = None
    slice_spacing_m: float = 10e-6
    across_spacing_m: float = 0.0

    @cached_property
    def grid_m(self) -> np.ndarray:
        return np.zeros((3, 8)) if self.field is None else self.field.grid_m

    @cached_property
    def step_fraction(self) -> np.ndarray:
        return np.full((3, 8), np.nan) if self.field is None else self.field.step_fraction

    @cached_property
    def rough_prefix(self) -> np.ndarray:
        return rough_cell_prefix(self.grid_m, self.step_fraction)

    @cached_property
    def parameters(self) -> np.ndarray:
        f = self.field
        grid = (2.0 * math.pi / 8, -0.1, 0.1) if f is None else (f.around_step_rad, f.across_first_rad, f.across_step_rad)
        return np.array([self.centre_radius_m, self.groove_radius_m, self.ball_radius_m, self.inner_constant_n_m15,
                         self.damping_n_s_m, self.slice_spacing_m, *grid, self.across_spacing_m, 0.0])

    def field_exit_reason(self, load_n: float) -> str:
        """Why a run whose inner contact at ``load_n`` (N) left the field is refused, naming the setting."""
        overlap_um = hertz_deflection_m(load_n, self.inner_constant_n_m15) * 1e6
        half_width_mm = 0.0 if self.field is None else self.field.half_width_m * 1e3
        return (f"a ball {overlap_um:.3g} um into the nominal inner groove (a ball load of {load_n:.4g} N on the "
                f"intact ring) takes its contact across the groove beyond the inner ring's height field (|z| <= "
                f"{half_width_mm:.4g} mm); raise height_field_load_margin")


def inner_contact_law(case: Case, damping_n_s_m: float, field: HeightField | None = None,
                      slice_spacing_m: float = 10e-6, across_spacing_m: float = 0.0) -> InnerContactLaw:
    """``case``'s inner contact: its torus moved in by the clearance, K_i, and the notched ring's ``field``."""
    geometry = case.geometry
    return InnerContactLaw(geometry.inner_raceway_radius_m - case.radial_clearance_m + geometry.inner_groove_radius_m,
                           geometry.inner_groove_radius_m, geometry.ball_radius_m, case.inner_constant_n_m15,
                           damping_n_s_m, field, slice_spacing_m, across_spacing_m)


@numba.njit(cache=False)
def _sums(parameters, grid_m, step_fraction, rough_prefix, centre, ring_angle, delta, theta_c, psi_c, exponent,
          reach_slices, first_row, last_row, stride, cut, n0x, n0y, n0z, pit, pitted):
    """[Σ L^p (u0 · n_0), Σ L^p u0 (3), Σ h^p u (3)] over the strips (cells) of the contact (see the module);
    ``pitted``: the ball's pit (``pit``, ``multibody.ball_surface``) may reach it, each strip losing its cap's part."""
    centre_radius, groove_radius, ball_radius, spacing = parameters[0], parameters[1], parameters[2], parameters[5]
    around_step, across_first, across_step = parameters[6], parameters[7], parameters[8]
    sums = np.zeros(7)
    for row in range(first_row, last_row + 1, stride):
        psi = psi_c + across_first + row * across_step if cut else psi_c
        cos_p, sin_p = math.cos(psi), math.sin(psi)
        rolling_radius = centre_radius - groove_radius * cos_p
        step = spacing / rolling_radius
        for index in range(-reach_slices, reach_slices + 1):
            theta = theta_c + index * step
            ct, st = math.cos(theta), math.sin(theta)
            tx = rolling_radius * ct - centre[0]
            ty = rolling_radius * st - centre[1]
            tz = groove_radius * sin_p - centre[2]
            distance = math.sqrt(tx * tx + ty * ty + tz * tz)
            level = ball_radius - distance  # the rigid interference along the line to T (δ at the centre)
            if level <= 0.0:  # a defect only removes material: nothing touches here
                continue
            weight = level ** exponent
            sums[0] += weight * (tx * n0x + ty * n0y + tz * n0z) / distance
            sums[1] += weight * tx / distance
            sums[2] += weight * ty / distance
            sums[3] += weight * tz / distance
            around = theta - ring_angle
            overlap = strip_overlap_m(grid_m, step_fraction, rough_prefix, around_step, across_first, across_step,
                                      around - 0.5 * step, around + 0.5 * step, psi, level, exponent, pitted)
            if pitted:  # the ball's surface lies d' lower over the part of the strip inside its pit's cap
                fraction = torus_cap_fraction(pit, centre, rolling_radius, groove_radius * sin_p, theta - 0.5 * step,
                                              theta + 0.5 * step)
                if fraction > 0.0:
                    inside = strip_overlap_m(grid_m, step_fraction, rough_prefix, around_step, across_first, across_step,
                                             around - 0.5 * step, around + 0.5 * step, psi, level - pit[0], exponent,
                                             True)
                    overlap = with_pit(overlap, inside, fraction, exponent)
            if overlap <= 0.0:
                continue
            deviation = level - overlap
            ux = tx - deviation * cos_p * ct  # toward the surface point T + deviation n, n = (-cos ψ e_r, sin ψ)
            uy = ty - deviation * cos_p * st
            uz = tz + deviation * sin_p
            length = math.sqrt(ux * ux + uy * uy + uz * uz)
            weight = overlap ** exponent / length
            sums[4] += weight * ux
            sums[5] += weight * uy
            sums[6] += weight * uz
    return sums


_NO_PIT = np.zeros(PIT_COLUMNS)
"""A ball without a pit (``multibody.ball_surface``)."""


@numba.njit(cache=False)
def connector_force_n(parameters, grid_m, step_fraction, rough_prefix, displacement_m, velocity_m_s,
                      ring_angle_rad) -> np.ndarray:
    """The connector's force (N, global frame) for the ball at ``displacement_m`` from the ring's centre
    moving at ``velocity_m_s`` relative to it, the ring turned by ``ring_angle_rad``: the ball gets minus it."""
    return pitted_connector_force_n(parameters, grid_m, step_fraction, rough_prefix, displacement_m, velocity_m_s,
                                    ring_angle_rad, _NO_PIT)


@numba.njit(cache=False)
def pitted_connector_force_n(parameters, grid_m, step_fraction, rough_prefix, displacement_m, velocity_m_s,
                             ring_angle_rad, pit) -> np.ndarray:
    """``connector_force_n`` for a ball whose pit row in the global frame is ``pit`` (depth 0: none)."""
    centre_radius, groove_radius, ball_radius = parameters[0], parameters[1], parameters[2]
    constant, damping, spacing = parameters[3], parameters[4], parameters[5]
    around_step, across_first, across_step, across_spacing = parameters[6], parameters[7], parameters[8], parameters[9]
    force = np.zeros(3)
    dx, dy, dz = displacement_m[0], displacement_m[1], displacement_m[2]
    rho = math.hypot(dx, dy)
    wx, wy, wz = dx - centre_radius * dx / rho, dy - centre_radius * dy / rho, dz
    length = math.sqrt(wx * wx + wy * wy + wz * wz)
    delta = length + ball_radius - groove_radius
    if delta <= 0.0:  # the field only removes material: no contact off the nominal torus
        return force
    nx, ny, nz = wx / length, wy / length, wz / length
    rate = nx * velocity_m_s[0] + ny * velocity_m_s[1] + nz * velocity_m_s[2]
    magnitude = max(0.0, constant * delta ** 1.5 + damping * rate * min(1.0, delta / DAMPING_ONSET_M))
    theta_c = math.atan2(dy, dx)
    psi_c = math.atan2(dz, centre_radius - rho)
    rolling_radius = centre_radius - groove_radius * math.cos(psi_c)
    reach_slices = int(REACH_MARGIN * math.sqrt(2.0 * delta / (1.0 / ball_radius + 1.0 / rolling_radius)) / spacing)
    reach_angle = (reach_slices + 1) * spacing / (centre_radius - groove_radius)  # the widest strip step (ψ = 0)
    field_angle = theta_c - ring_angle_rad
    # the ball's contact faces n (its centre lies inside the tube, w from P towards the surface); its pit within
    # the contact's reach on the ball (10 % margin)
    reach_on_ball = max((reach_slices + 1) * spacing,
                        REACH_MARGIN * math.sqrt(2.0 * delta / (1.0 / ball_radius - 1.0 / groove_radius)))
    pitted = pit_near(pit, nx, ny, nz, 1.1 * reach_on_ball / ball_radius)
    if not pitted and is_nominal(rough_prefix, around_step, field_angle - reach_angle, field_angle + reach_angle):
        force[0], force[1], force[2] = magnitude * nx, magnitude * ny, magnitude * nz
        return force
    exponent, cut, first_row, last_row, stride = 1.0, False, 0, 0, 1
    if across_spacing > 0.0:
        exponent, cut = 0.5, True
        reach_across = REACH_MARGIN * math.sqrt(2.0 * delta / (1.0 / ball_radius - 1.0 / groove_radius)) / groove_radius
        stride = max(1, int(across_spacing / (across_step * groove_radius) * (1.0 + 1e-9)))
        first_row, last_row = contact_rows(grid_m.shape[0], across_first, across_step, stride, -reach_across, reach_across)
        if abs(psi_c) + reach_across > -across_first:  # the field ends inside the contact: kept for the caller
            parameters[FIELD_EXIT] = max(parameters[FIELD_EXIT], constant * delta ** 1.5)
    sums = _sums(parameters, grid_m, step_fraction, rough_prefix, displacement_m, ring_angle_rad, delta, theta_c, psi_c,
                 exponent, reach_slices, first_row, last_row, stride, cut, nx, ny, nz, pit, pitted)
    if sums[0] <= 0.0:  # δ at round-off: no strip's interference is positive (the centre strip's is δ itself)
        force[0], force[1], force[2] = magnitude * nx, magnitude * ny, magnitude * nz
        return force
    scale = magnitude / sums[0]
    force[0] = magnitude * nx + scale * (sums[4] - sums[1])  # the strips push the ball along -u: the connector along +u
    force[1] = magnitude * ny + scale * (sums[5] - sums[2])
    force[2] = magnitude * nz + scale * (sums[6] - sums[3])
    return force
