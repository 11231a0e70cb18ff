"""A ball's pit as a depth map of the ball's own surface, read in its body frame (issue 19, ``mesh3d``).

Frame of ``cases`` (metres). A ball pit (``cases.pit.Pit`` with ``part = "ball"``) is cut by ``meshes.solids``
as a cylinder of radius b along the ball's radius through its centre, outside the sphere of radius r - d'.
Along a ray from the ball's centre in the direction u, at angle γ from the pit's axis a, the cylinder
holds the ray's surface point exactly when r sin γ <= b (and cos γ > 0), and then removes the surface
down to r - d'. So the ball's surface depth map, from the pit's exact shape, is

    e(u) = d'  if u · a >= cos β,  β = arcsin(b / r),      else 0,

a spherical cap of angular radius β and constant depth (tests/test_multibody_ball_defect.py checks it
against the meshed ball, ray cast from its centre). The axis a is fixed in the ball's body: at t = 0
it is ``cases.defect_shape.ball_defect_direction`` at the ball's start angle (the node's rotation is
zero there), at time t it is A(φ) a, A the node's Tait-Bryan rotation Rx(φ_0) Ry(φ_1) Rz(φ_2)
(NodeRigidBodyRxyz). With the kinematic cage nothing turns a ball about its centre (every contact
force passes through it, and there is no friction), so its spin stays the pure-rolling rate it starts
with, -ω_c R_m / r about z: relative to the cage -2π BSF (``cases.kinematics``), the defect's azimuth
from the outward radial ψ(t) = ψ_0 - 2π BSF t, as the kinematics prescribe. The free cage, whose
friction would turn the balls, refuses a ball defect.

A contact strip whose width crosses the cap's rim loses the part of its overlap that lies inside
(``cap_fraction``: the rim's crossing of the strip, linear between the strip's ends, so the force
changes continuously as the pit turns under it); inside, the surface lies d' lower.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from cases import Case, CaseError
from cases.defect_shape import ball_defect_direction
from cases.static import static_equilibrium
from multibody.settings import MODEL_NAME, MultibodySettings

PIT_COLUMNS = 5
"""A pit row: its depth d' (m; 0: the ball has none), cos β, its axis a (3, unit)."""


def has_ball_defects(case: Case) -> bool:
    """True if a defect of ``case`` sits on a ball."""
    return any(defect.part == "ball" for defect in case.defects)


def require_ball_defect_support(case: Case, settings: MultibodySettings) -> None:
    """Refuse, naming the key, a ball defect outside ``mesh3d`` with the kinematic cage, or a second pit on a ball."""
    seen: set[int] = set()
    for index, defect in enumerate(case.defects):
        if defect.part != "ball":
            continue
        if settings.outer != "mesh3d" or settings.cage != "kinematic":
            what = f"outer {settings.outer!r}" if settings.outer != "mesh3d" else "cage 'free' (its friction turns the balls)"
            raise CaseError(f"defects[{index}].part: 'ball' is outside the allowed values ['outer', 'inner'] of the "
                            f"{MODEL_NAME} model with {what}; use --outer mesh3d with the kinematic cage (or the lumped "
                            f"model)")
        if defect.ball_index > case.geometry.ball_count:
            raise CaseError(f"defects[{index}].ball_index: {defect.ball_index} is outside the allowed range "
                            f"[1, {case.geometry.ball_count}] (geometry.ball_count)")
        if defect.ball_index in seen:
            raise CaseError(f"defects[{index}].ball_index: {defect.ball_index} already carries a pit; the "
                            f"{MODEL_NAME} model carries at most one pit per ball")
        seen.add(defect.ball_index)


def ball_pit_table(case: Case) -> np.ndarray:
    """(Z, PIT_COLUMNS): each ball's pit in its body frame (the frame of ``cases`` at t = 0), zeros for none."""
    geometry = case.geometry
    table = np.zeros((geometry.ball_count, PIT_COLUMNS))
    angles = static_equilibrium(case).ball_angle_rad
    for defect in case.defects:
        if defect.part != "ball":
            continue
        ball = defect.ball_index - 1
        half_angle = math.asin(min(1.0, defect.half_width_m / geometry.ball_radius_m))
        table[ball, 0] = defect.depth_m
        table[ball, 1] = math.cos(half_angle)
        table[ball, 2:5] = ball_defect_direction(defect, float(angles[ball]))
    return table


def depth_map_m(row: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """e(u) (m) of a pit row at unit ``directions`` (n, 3) in the ball's body frame (module docstring)."""
    return np.where(np.asarray(directions) @ row[2:5] >= row[1], row[0], 0.0)


@numba.njit(cache=False)
def global_pits(table: np.ndarray, q: np.ndarray) -> np.ndarray:
    """The pit rows with each axis turned by its ball node's rotation (q: 6 coordinates per ball, the
    rotations Tait-Bryan x-y-z at 3..5): A a = Rx(φ_0) Ry(φ_1) Rz(φ_2) a (frame of ``cases``)."""
    pits = table.copy()
    for ball in range(table.shape[0]):
        if table[ball, 0] <= 0.0:
            continue
        c0, s0 = math.cos(q[6 * ball + 3]), math.sin(q[6 * ball + 3])
        c1, s1 = math.cos(q[6 * ball + 4]), math.sin(q[6 * ball + 4])
        c2, s2 = math.cos(q[6 * ball + 5]), math.sin(q[6 * ball + 5])
        x, y, z = table[ball, 2], table[ball, 3], table[ball, 4]
        x, y = c2 * x - s2 * y, s2 * x + c2 * y  # Rz
        x, z = c1 * x + s1 * z, -s1 * x + c1 * z  # Ry
        y, z = c0 * y - s0 * z, s0 * y + c0 * z  # Rx
        pits[ball, 2], pits[ball, 3], pits[ball, 4] = x, y, z
    return pits


@numba.njit(cache=False)
def pit_near(pit: np.ndarray, nx: float, ny: float, nz: float, reach_rad: float) -> bool:
    """True if the pit's cap comes within ``reach_rad`` (rad on the ball) of the contact normal n."""
    if pit[0] <= 0.0:
        return False
    limit = math.acos(min(1.0, pit[1])) + reach_rad
    return limit >= math.pi or pit[2] * nx + pit[3] * ny + pit[4] * nz > math.cos(limit)


@numba.njit(cache=False)
def cap_fraction(pit: np.ndarray, centre_m: np.ndarray, ax: float, ay: float, az: float, bx: float, by: float,
                 bz: float) -> float:
    """The fraction of the strip from surface point A to B (m, global) whose direction from the ball's centre
    lies in the pit's cap: u · a - cos β linear between the two ends (exact to second order in the strip)."""
    ux, uy, uz = ax - centre_m[0], ay - centre_m[1], az - centre_m[2]
    vx, vy, vz = bx - centre_m[0], by - centre_m[1], bz - centre_m[2]
    first = (ux * pit[2] + uy * pit[3] + uz * pit[4]) / math.sqrt(ux * ux + uy * uy + uz * uz) - pit[1]
    last = (vx * pit[2] + vy * pit[3] + vz * pit[4]) / math.sqrt(vx * vx + vy * vy + vz * vz) - pit[1]
    if first >= 0.0 and last >= 0.0:
        return 1.0
    if first <= 0.0 and last <= 0.0:
        return 0.0
    return max(first, last) / abs(last - first)


@numba.njit(cache=False)
def torus_cap_fraction(pit: np.ndarray, centre_m: np.ndarray, circle_radius_m: float, axial_m: float, low_rad: float,
                       high_rad: float) -> float:
    """``cap_fraction`` of the strip on the circle of radius ρ (m) at height z (m) about the bearing axis
    from angle ``low_rad`` to ``high_rad`` (a raceway strip at a fixed angle across its groove)."""
    return cap_fraction(pit, centre_m, circle_radius_m * math.cos(low_rad), circle_radius_m * math.sin(low_rad), axial_m,
                        circle_radius_m * math.cos(high_rad), circle_radius_m * math.sin(high_rad), axial_m)


@numba.njit(cache=False)
def with_pit(overlap_m: float, inside_m: float, fraction: float, exponent: float) -> float:
    """The strip's p-mean overlap when ``fraction`` of it lies in the cap (``inside_m`` its overlap there)."""
    if fraction <= 0.0:
        return overlap_m
    mean = (1.0 - fraction) * overlap_m ** exponent + fraction * inside_m ** exponent
    return mean ** (1.0 / exponent)
