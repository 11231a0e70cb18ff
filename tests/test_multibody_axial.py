"""The multibody model and the bearing's load state (issue 17): what is in place for mesh3d's axial
freedom, and why the axial load is still refused.

- Exudyn's ObjectContactSphereTorus (mesh3d's inner contact, torus3d's outer one) gives the Hertz
  force only for a ball in the torus plane; off it the force grows far beyond Hertz and gains a
  sideways part, so a contact angle cannot be carried by it (the reason for the refusal).
- The spatial model's prepared start state with an axial load (``build_spatial_model``, reachable
  only directly while ``simulate`` refuses): the ring and every ball where the combined
  equilibrium ``cases.static.combined_equilibrium`` puts them; radial cases start as before.
- The height field covers the contacts moved across the groove by the contact angle.

No simulation runs here: models are assembled (torus3d, no height field) and a single Exudyn static
contact is evaluated; about 3 s in all.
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
    at 2 deg more than 5 % off (measured 11 %; the day Exudyn's contact is exact this fails, and the
    spatial model may use it at a contact angle)."""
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
