"""``outer = mesh3d`` (3D GeneralContact against the triangle band) is refused; these fast press
tests (static solves) pin down the measured reasons, see ``multibody.band_contact``. If Exudyn's
GeneralContact changes so that one of them fails, mesh3d is worth revisiting (prototype on branch
``mesh3d-prototype``)."""

from __future__ import annotations

import numpy as np
import pytest

from cases import CaseError, builtin_case
from multibody import MultibodySettings
from multibody.band_contact import band_press_test
from multibody.model import calibration_loads_n
from cases.static import static_equilibrium

NARROW_M = 0.08e-3
"""The band width at which the area penalty is closest to Hertz (line-contact regime)."""


@pytest.fixture(scope="module")
def case():
    return builtin_case("healthy")


@pytest.fixture(scope="module")
def loads(case):
    return np.geomspace(*calibration_loads_n(static_equilibrium(case), MultibodySettings()), 5)


def test_mesh3d_is_refused_with_the_reason():
    with pytest.raises(CaseError, match=r"outer: 'mesh3d' is not available \(.*press test"):
        MultibodySettings(outer="mesh3d")


def test_a_band_covering_the_contact_is_a_winkler_foundation_not_hertz(case, loads):
    """The default band (0.505 mm, the Hertz semi-major axis at 100 N; the contact's is 0.40 mm at
    the largest ball load) with a linear penalty per unit area: F ∝ δ^2, so no stiffness gets within
    3 % of K_o δ^1.5 over the load range (measured: exponent 2.06, ±44 % with the best k_A)."""
    test = band_press_test(case.geometry, case.outer_constant_n_m15, loads, 1e15, shrink=1e-4)
    assert test.log_slope > 1.8
    assert test.best_single_constant_error > 0.3


def test_general_contact_drops_penetrated_triangles_of_a_connected_band(case, loads):
    """With shared vertices GeneralContact keeps fewer contacts than triangles penetrated (either
    value of excludeOverlappingTrigSphereContacts), so the penalty is not the sum over them."""
    for exclude in (True, False):
        test = band_press_test(case.geometry, case.outer_constant_n_m15, loads, 1e15, NARROW_M,
                               exclude_overlapping=exclude)
        assert np.all(test.active_contacts < test.penetrated_triangles), exclude


def test_a_narrow_band_depends_on_the_ball_position_beyond_3_percent(case, loads):
    """±0.08 mm, 20 µm triangles: F / (K_o δ^1.5) at positions a fraction of a column apart
    spreads beyond what one k_A can bring within 3 % (measured ±4-7.5 %)."""
    column = 20e-6 / case.geometry.outer_raceway_radius_m
    ratios = np.array([
        band_press_test(case.geometry, case.outer_constant_n_m15, loads, 1e15, NARROW_M,
                        angle_rad=2.5 + fraction * column, shrink=shrink).force_n
        / (case.outer_constant_n_m15 * ((loads / case.outer_constant_n_m15) ** (2.0 / 3.0)) ** 1.5)
        for fraction in (0.0, 0.5, 1.0) for shrink in (0.0, 1e-4)])
    for shrink in (0, 1):
        spread = ratios[shrink::2]
        assert (spread.max() - spread.min()) / (spread.max() + spread.min()) > 0.03, (shrink, spread)


@pytest.mark.parametrize(("centre", "exclude_duplicated", "share"), [
    ((3e-5, 3e-5), False, 1.0),   # face contact: the full linear penalty
    ((5e-5, -2e-5), False, 0.5),  # edge contact: half of it (the neighbour is assumed to report the rest)
    ((-2e-5, -2e-5), False, 0.5),  # vertex contact
    ((5e-5, -2e-5), True, 1.0),
])
def test_general_contact_counts_edge_and_vertex_contacts_half(centre, exclude_duplicated, share):
    """One sphere (r = 1 mm) 1 µm below the plane of one triangle (legs 0.1 mm, normal +z): the
    force against k (r - d), d the distance to the triangle's closest point."""
    from multibody.engine import exudyn as exu
    from multibody.engine import items

    radius, stiffness = 1e-3, 1e6
    corners = np.array([[0.0, 0.0, 0.0], [1e-4, 0.0, 0.0], [0.0, 1e-4, 0.0]])
    position = np.array([centre[0], centre[1], radius - 1e-6])
    mbs = exu.SystemContainer().AddSystem()
    ground = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=mbs.AddObject(items.ObjectGround())))
    node = mbs.AddNode(items.NodePoint(referenceCoordinates=position.tolist()))
    body = mbs.AddObject(items.MassPoint(mass=1e-3, nodeNumber=node))
    contact = mbs.AddGeneralContact()
    contact.verboseMode = 0
    contact.excludeDuplicatedTrigSphereContactPoints = exclude_duplicated
    contact.SetFrictionPairings(np.zeros((1, 1)))
    contact.AddTrianglesRigidBodyBased(rigidBodyMarkerIndex=ground, contactStiffness=stiffness, contactDamping=0.0,
                                       frictionMaterialIndex=0, pointList=corners, triangleList=np.array([[0, 1, 2]]),
                                       staticTriangles=True)
    contact.AddSphereWithMarker(mbs.AddMarker(items.MarkerNodePosition(nodeNumber=node)), radius=radius,
                                contactStiffness=1e20, contactDamping=0.0, frictionMaterialIndex=0)
    contact.SetSearchTreeCellSize(numberOfCells=[4, 4, 4])
    contact.SetSearchTreeBox(pMin=[-2e-3] * 3, pMax=[2e-3] * 3)
    constraints = [mbs.CreateCoordinateConstraint(itemNumbers=[body, None], coordinates=[k, None]) for k in range(3)]
    mbs.Assemble()
    simulation = exu.SimulationSettings()
    simulation.staticSolver.verboseMode = 0
    simulation.solution.file.write = False
    mbs.SolveStatic(simulation)
    force = np.linalg.norm([float(mbs.GetObjectOutput(c, exu.OutputVariableType.Force)) for c in constraints])
    closest = np.clip(position[:2], 0.0, None)
    if closest.sum() > 1e-4:  # beyond the hypotenuse
        closest = closest - 0.5 * (closest.sum() - 1e-4)
    distance = np.linalg.norm(np.array([*closest, 0.0]) - position)
    assert force == pytest.approx(share * stiffness * (radius - distance), rel=1e-3)
