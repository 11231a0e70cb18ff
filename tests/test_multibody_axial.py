"""The multibody model and the bearing's load state (issue 17): mesh3d's axial freedom.

- Exudyn's ObjectContactSphereTorus (mesh3d's radial inner contact, torus3d's outer one) gives the
  Hertz force only for a ball in the torus plane; off it the force grows far beyond Hertz and gains a
  sideways part, so at a contact angle mesh3d uses its own inner law and torus3d refuses.
- The spatial model's start state with an axial load: the ring and every ball where the combined
  equilibrium ``cases.static.combined_equilibrium`` puts them; radial cases start as before.
- The height field covers the contacts moved across the groove by the contact angle.
- mesh3d with an axial load (its inner contact ``multibody.inner_contact``) rests at the combined
  equilibrium: ring x, z and every ball's contact angle.

CI: models assembled, one Exudyn static contact, a torus3d run and one mesh3d run on a coarse height
field (about 15 s in all); slow: mesh3d with the clearance alone and at F_a / F_r = 0 and 5.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from cases import builtin_case
from cases.hertz import hertz_deflection_m
from cases.static import static_equilibrium
from meshes.heightfield import REACH_MARGIN, field_half_width_m, rigid_half_width_across_m
from multibody import MultibodySettings
from multibody.engine import exudyn as exu
from multibody.engine import items
from multibody.spatial import build_spatial_model


def _with_load_state(clearance_m: float, axial_load_n: float):
    case = builtin_case("healthy")
    return dataclasses.replace(case, geometry=dataclasses.replace(case.geometry, diametral_clearance_m=clearance_m),
                               operating=dataclasses.replace(case.operating, axial_load_n=axial_load_n))


def _exudyn_torus_force_n(alpha_rad: float, overlap_m: float) -> np.ndarray:
    """Force of ObjectContactSphereTorus on a ball held ``overlap_m`` into the 6205's outer groove torus
    (K = 1e10 N/m^1.5) at the contact angle ``alpha_rad`` (its centre off the torus plane)."""
    geometry = builtin_case("healthy").geometry
    major, minor, radius = (geometry.outer_raceway_radius_m - geometry.outer_groove_radius_m,
                            geometry.outer_groove_radius_m, geometry.ball_radius_m)
    container = exu.SystemContainer()
    mbs = container.AddSystem()
    ground = mbs.AddObject(items.ObjectGround())
    ground_marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=ground, localPosition=[0.0, 0.0, 0.0]))
    distance = minor - radius + overlap_m
    centre = [major + distance * math.cos(alpha_rad), 0.0, distance * math.sin(alpha_rad)]
    node = mbs.AddNode(items.NodeRigidBodyRxyz(referenceCoordinates=[*centre, 0.0, 0.0, 0.0]))
    body = mbs.AddObject(items.ObjectRigidBody(mass=2e-3, inertia=[1e-7, 1e-7, 1e-7, 0.0, 0.0, 0.0], nodeNumber=node))
    marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=body, localPosition=[0.0, 0.0, 0.0]))
    for coordinate in range(6):
        mbs.CreateCoordinateConstraint(itemNumbers=[body, None], coordinates=[coordinate, None])
    data = mbs.AddNode(items.NodeGenericData(initialCoordinates=[0.0] * 4, numberOfDataCoordinates=4))
    contact = mbs.AddObject(items.ObjectContactSphereTorus(
        markerNumbers=[marker, ground_marker], nodeNumber=data, sphereRadius=radius, torusMajorRadius=major,
        torusMinorRadius=minor, torusAxis=[0.0, 0.0, 1.0], contactStiffness=1e10, contactStiffnessExponent=1.5,
        contactDamping=0.0))
    mbs.Assemble()
    mbs.SolveStatic(exu.SimulationSettings())
    return np.asarray(mbs.GetObjectOutput(contact, exu.OutputVariableType.Force))


def test_exudyn_sphere_torus_contact_is_hertz_only_in_the_torus_plane():
    """At α = 0 the force is K δ^1.5 along the line of centres (measured to 1e-15); off the plane its
    magnitude is 1.0067 / 1.110 / 3.14 x Hertz at 0.5 / 2 / 8 deg with a sideways (y) part of 0.9 / 3.4 /
    14 % of it, whereas the exact torus gives K δ^1.5 at every angle. Asserted: in-plane within 1e-9;
    at 2 deg more than 5 % off (measured 11 %; the day Exudyn's contact is exact this fails, and
    torus3d may carry an axial load)."""
    overlap = 2e-6
    hertz = 1e10 * overlap ** 1.5
    in_plane = _exudyn_torus_force_n(0.0, overlap)
    assert np.linalg.norm(in_plane) == pytest.approx(hertz, rel=1e-9)
    assert abs(in_plane[1]) < 1e-9 * hertz and abs(in_plane[2]) < 1e-9 * hertz
    off_plane = _exudyn_torus_force_n(math.radians(2.0), overlap)
    assert np.linalg.norm(off_plane) > 1.05 * hertz, off_plane


def _start(case):
    """(ring offset x, y, z; ball centres (Z, 3); ring z held?) of the assembled spatial model at t = 0 (m)."""
    model = build_spatial_model(case, MultibodySettings(outer="torus3d"))
    mbs = model.mbs
    ring = np.asarray(mbs.GetNodeParameter(model.ring_node, "initialCoordinates"))[:3]
    balls = np.array([np.asarray(mbs.GetNodeParameter(node, "referenceCoordinates"))[:3]
                      + np.asarray(mbs.GetNodeParameter(node, "initialCoordinates"))[:3] for node in model.ball_nodes])
    return ring, balls


def test_the_axial_start_state_is_the_combined_equilibrium():
    """P_d = 8.25 µm, F_a = F_r = 100 N: the ring starts at the load state's (x, y, z) exactly, and every
    ball where both exact torus overlaps carry its load Q_j: outer (Q / K_o)^(2/3) to 1e-9 (measured
    < 1e-12: it is placed so), inner (Q / K_i)^(2/3) within 1e-4 of the load (measured up to 1.9e-5:
    the ball is placed along the load state's line of centres at its pocket's azimuth, while the inner
    groove's nearest point is offset tangentially by the ring's µm in-plane displacement; x 5)."""
    case = _with_load_state(8.25e-6, 100.0)
    state, geometry = case.load_state, case.geometry
    ring, balls = _start(case)
    assert tuple(ring) == (state.x_m, state.y_m, state.z_m)
    rho = np.hypot(balls[:, 0], balls[:, 1])
    outer_centre = geometry.outer_raceway_radius_m - geometry.outer_groove_radius_m
    outer_overlap = np.hypot(rho - outer_centre, balls[:, 2]) + geometry.ball_radius_m - geometry.outer_groove_radius_m
    np.testing.assert_allclose(outer_overlap, hertz_deflection_m(state.ball_load_n, case.outer_constant_n_m15),
                               rtol=1e-9)
    np.testing.assert_allclose(np.arctan2(balls[:, 2], rho - outer_centre), state.contact_angle_rad, rtol=1e-9)
    inner_centre = geometry.inner_raceway_radius_m + geometry.inner_groove_radius_m - case.radial_clearance_m
    relative = balls - ring
    inner_rho = np.hypot(relative[:, 0], relative[:, 1])
    inner_overlap = (np.hypot(inner_centre - inner_rho, relative[:, 2]) + geometry.ball_radius_m
                     - geometry.inner_groove_radius_m)
    inner_load = case.inner_constant_n_m15 * np.clip(inner_overlap, 0.0, None) ** 1.5
    np.testing.assert_allclose(inner_load, state.ball_load_n, rtol=1e-4)


def test_a_radial_case_starts_in_the_groove_plane_as_before():
    """No axial load: the ring at the radial static equilibrium with z = 0, each ball on its pocket's
    radius at the pitch radius + its outer Hertz deflection, z = 0 (the pre-issue-17 start, bit for bit)."""
    case = builtin_case("healthy")
    static = static_equilibrium(case)
    ring, balls = _start(case)
    assert tuple(ring) == (static.x_m, static.y_m, 0.0)
    pitch = case.geometry.inner_raceway_radius_m + case.geometry.ball_radius_m
    expected = pitch + hertz_deflection_m(static.ball_load_n, case.outer_constant_n_m15)
    assert np.array_equal(np.hypot(balls[:, 0], balls[:, 1]), np.hypot(*(expected * np.array(
        [np.cos(static.ball_angle_rad), np.sin(static.ball_angle_rad)]))))
    assert np.all(balls[:, 2] == 0.0)


def test_the_height_field_covers_the_contact_at_its_contact_angle():
    """CWRU OR007@6 with its identified load state (P_d 8.25 µm, F_a 18.8 N): the contacts sit at
    α = 9.40-9.43 deg, their centres r_g sin α = 0.687 mm across the groove, beyond the half-width the
    radial sizing gave (0.573 mm); the field now reaches r_g sin(α_max + 1.05 x the rigid half-width
    across at 3 x the largest ball load) = 1.25 mm. Radial cases keep their field (healthy 100 N:
    0.7202142619846963 mm, the value before this change, so their cached fields stay valid)."""
    case = builtin_case("cwru-or007-6-axial")
    state, groove = case.load_state, case.geometry.outer_groove_radius_m
    alpha = float(np.max(state.contact_angle_rad[state.ball_load_n > 0.0]))
    radial_only = field_half_width_m(builtin_case("cwru-or007-6"))
    assert groove * math.sin(alpha) > radial_only  # the radial sizing would miss the contact centre itself
    reach = REACH_MARGIN * rigid_half_width_across_m(case, 3.0 * state.max_ball_load_n)
    assert field_half_width_m(case) == pytest.approx(groove * math.sin(alpha + reach / groove), rel=1e-12)
    assert field_half_width_m(case) > groove * math.sin(alpha) + 0.9 * reach
    assert field_half_width_m(builtin_case("healthy")) == 0.7202142619846963e-3


def _rest(case, outer: str, periods: int) -> tuple[np.ndarray, float]:
    """(ring x, y at the ends of ball-pass periods 2..``periods`` (m), the largest ball load there (N)): at
    those instants the balls stand where they stood at t = 0, the load state's configuration."""
    from multibody.solver import solve

    model = build_spatial_model(case, MultibodySettings(outer=outer))
    period_steps = round(1.0 / (case.outer_race_frequency_hz * model.time_step_s))
    solution = solve(model, duration_s=(periods + 0.5) * period_steps * model.time_step_s)
    samples = np.arange(2, periods + 1) * period_steps
    return solution.ring_position_m[samples], float(solution.ball_force_n[samples].max())


@pytest.mark.parametrize("outer", ["torus3d", pytest.param("mesh3d", marks=pytest.mark.slow)])
def test_a_clearance_alone_rests_at_the_combined_equilibrium(outer):
    """P_d = 8.25 µm (the CWRU rig's), no axial load (F_a / F_r = 0): ring x at the ends of ball-pass
    periods 2-5 against ``cases.static.combined_equilibrium`` (measured +0.077 % both, x 6.5 within the
    issue's 0.5 %); y (gravity's -0.217 µm sag) within 0.05 µm (measured +0.022 / +0.024 µm torus3d /
    mesh3d: the unloaded balls, pressed out by their 0.23 N centrifugal force, lift the ring's top);
    largest ball load within 0.5 % (measured +0.061 / +0.058 %). torus3d in CI (about 1 s), mesh3d
    under slow (12 s with its height field's build)."""
    case = _with_load_state(8.25e-6, 0.0)
    state = case.load_state
    ring, largest = _rest(case, outer, 5)
    assert np.all(np.abs(ring[:, 0] / state.x_m - 1.0) < 5e-3), ring[:, 0] / state.x_m - 1.0
    assert np.all(np.abs(ring[:, 1] - state.y_m) < 5e-8), ring[:, 1] - state.y_m
    assert largest == pytest.approx(state.max_ball_load_n, rel=5e-3), largest / state.max_ball_load_n - 1.0


COARSE = {"height_field_step_m": 1e-5}
"""The CI runs' height field: 10 µm around (the default 2 µm) keeps its build to seconds; the healthy
ring's field is the torus at any step, and a notch's walls are still placed by bisection to 0.1 nm."""


def _axial_rest(case, periods: int = 4):
    """At the ends of ball-pass periods 2..``periods`` of mesh3d from the load state: ring (x, y, z) (m),
    each ball's outer and inner contact angle and its line-of-centres angle (rad; balls in the order of
    the load state's, which they occupy again at those instants)."""
    from multibody.solver import solve

    model = build_spatial_model(case, MultibodySettings(outer="mesh3d", **COARSE))
    period_steps = round(1.0 / (case.outer_race_frequency_hz * model.time_step_s))
    solution = solve(model, duration_s=(periods + 0.5) * period_steps * model.time_step_s)
    ring_sensor = model.mbs.GetSensorStoredData(model.sensors["ring_position"][0])
    geometry, state = case.geometry, case.load_state
    outer_centre = geometry.outer_raceway_radius_m - geometry.outer_groove_radius_m
    inner_centre = geometry.inner_raceway_radius_m + geometry.inner_groove_radius_m - case.radial_clearance_m
    rings, angles = [], []
    for sample in np.arange(2, periods + 1) * period_steps:
        ring = ring_sensor[sample, 1:4]
        balls = solution.ball_position_m[sample]
        azimuth = np.arctan2(balls[:, 1], balls[:, 0])
        order = np.argsort(np.mod(azimuth - state.ball_angle_rad[0] + 0.5 * geometry.ball_spacing_rad, 2 * math.pi))
        balls, azimuth = balls[order], azimuth[order]
        rho = np.hypot(balls[:, 0], balls[:, 1])
        relative = balls - ring
        outer = np.arctan2(balls[:, 2], rho - outer_centre)
        inner = np.arctan2(-relative[:, 2], inner_centre - np.hypot(relative[:, 0], relative[:, 1]))
        line = np.arctan2(ring[2], inner_centre - outer_centre + ring[0] * np.cos(azimuth) + ring[1] * np.sin(azimuth))
        rings.append(ring)
        angles.append(np.stack([outer, inner, line]))
    return np.array(rings), np.array(angles)


@pytest.mark.parametrize("ratio", [pytest.param(0.0, marks=pytest.mark.slow), 1.0,
                                   pytest.param(5.0, marks=pytest.mark.slow)])
def test_mesh3d_rests_at_the_combined_equilibrium(ratio):
    """P_d = 8.25 µm, F_r = 100 N, F_a / F_r = 0, 1, 5 (α up to 0, 11.2, 14.5 deg), at 1797 rpm: ring
    x and z at the ends of ball-pass periods 2-4 against ``cases.static.combined_equilibrium``,
    tolerance 0.5 % (the issue's). Measured, largest |error| at ratio 0 / 1 / 5: x 0.077 / 0.064 /
    0.044 %, z - / 0.0062 / 0.0023 % (z = 0 at F_a = 0: held). Each ball's contact angle: its line of
    centres (the load state's α_j, from the simulated ring) within 0.5 % (measured 0.0062 / 0.0023 %),
    and the mean of its inner and outer contact angles (the simulated ball between the two tori) within
    0.5 % (measured 0.11 / 0.022 %). Apart the two differ by up to -0.46 / +0.68 % (ratio 1) and
    -0.10 / +0.14 % (ratio 5): the ball's 0.23 N centrifugal force, left out of the quasi-static
    reference, turns its outer contact flatter and its inner one steeper, most on the lightly loaded
    balls. Ratio 1 in CI (about 12 s: the coarse field's build, numba's compilation, 1900 steps), 0 and 5
    under slow (15 and 23 s)."""
    case = _with_load_state(8.25e-6, ratio * 100.0)
    state = case.load_state
    rings, angles = _axial_rest(case)
    assert np.all(np.abs(rings[:, 0] / state.x_m - 1.0) < 5e-3), rings[:, 0] / state.x_m - 1.0
    if ratio == 0.0:
        assert np.all(rings[:, 2] == 0.0) and np.all(angles == 0.0)
        return
    assert np.all(np.abs(rings[:, 2] / state.z_m - 1.0) < 5e-3), rings[:, 2] / state.z_m - 1.0
    reference = state.contact_angle_rad
    assert np.all(np.abs(angles[:, 2] / reference - 1.0) < 5e-3), angles[:, 2] / reference - 1.0
    mean = 0.5 * (angles[:, 0] + angles[:, 1])
    assert np.all(np.abs(mean / reference - 1.0) < 5e-3), mean / reference - 1.0

