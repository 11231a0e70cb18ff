"""Press tests of the ``mesh3d`` contact in Exudyn, with the same ObjectGenericODE2 user contact the
dynamic model uses (frame of ``cases``, SI units).

- ``mesh3d_press_test``: one 6-DOF ball's position prescribed (coordinate constraints) at the
  Hertz deflections (Q / K_o)^(2/3) along the torus normal at (θ, ψ); the static solver returns
  the constraint forces. The law is scaled to K_o δ^1.5 on the unnotched torus, so this checks
  that scaling (and the field's being nominal there), not the law's physics.
- ``mesh3d_static_press``: a free ball between the inner ring (Hertz torus, K_i) and the mesh3d
  raceway under a load on the ring; Newton finds the equilibrium from first touch."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cases import Case
from cases.errors import SolverError
from multibody.calibration import PressTest, pressed
from multibody.engine import exudyn as exu
from multibody.engine import items
from multibody.outer_contact import OuterContactLaw, balls_force, balls_jacobian


def _add_mesh3d_contact(mbs: exu.MainSystem, law: OuterContactLaw, node: int, reference_m: np.ndarray) -> None:
    """The same ObjectGenericODE2 user contact the dynamic model uses, on one ball node at ``reference_m`` (m)."""
    parameters, grid, steps, rough = law.parameters, law.field.grid_m, law.field.step_fraction, law.rough_prefix
    reference = np.asarray(reference_m, dtype=float)[None, :].copy()
    mbs.AddObject(items.ObjectGenericODE2(
        nodeNumbers=[node],
        forceUserFunction=lambda mbs_, t, item, q, q_t: balls_force(parameters, grid, steps, rough, reference,
                                                                    np.asarray(q), np.asarray(q_t)),
        jacobianUserFunction=lambda mbs_, t, item, q, q_t, f, f_t: balls_jacobian(parameters, grid, steps, rough, reference,
                                                                                  np.asarray(q),
                                                                                  np.asarray(q_t), f, f_t),
        visualization=items.VObjectGenericODE2(show=False)))


def mesh3d_press_test(case: Case, law: OuterContactLaw, loads_n: np.ndarray, angle_rad: float,
                      across_rad: float = 0.0) -> PressTest:
    """Press a ball at (θ = ``angle_rad``, ψ = ``across_rad``) to the deflections of ``loads_n``."""
    field = law.field
    normal = np.array([math.cos(across_rad) * math.cos(angle_rad), math.cos(across_rad) * math.sin(angle_rad),
                       math.sin(across_rad)])
    groove_centre = field.groove_centre_radius_m * np.array([math.cos(angle_rad), math.sin(angle_rad), 0.0])
    touching = groove_centre + (field.groove_radius_m - law.ball_radius_m) * normal
    container = exu.SystemContainer()
    mbs = container.AddSystem()
    mass = case.geometry.ball_mass_kg
    node = mbs.AddNode(items.NodeRigidBodyRxyz(referenceCoordinates=[*touching, 0.0, 0.0, 0.0]))
    body = mbs.AddObject(items.ObjectRigidBody(mass=mass, inertia=[0.4 * mass * law.ball_radius_m ** 2] * 3 + [0.0] * 3,
                                               nodeNumber=node))
    _add_mesh3d_contact(mbs, law, node, touching)
    return pressed(mbs, body, 6, normal, loads_n, law.outer_constant_n_m15)


@dataclass(frozen=True)
class StaticPress:
    """A free ball between the inner ring and the mesh3d outer raceway at equilibrium under ``load_n``:
    the ring's displacement from first touch along the load (m), the ball's outer deflection
    (distance to the groove-centre circle beyond touching, m) and axial position (m)."""

    load_n: float
    ring_displacement_m: float
    outer_deflection_m: float
    ball_axial_m: float


def _sliding_along(mbs: exu.MainSystem, body: int, ground: int, angle_rad: float, free_axes: tuple[int, ...]) -> None:
    """Hold the body in the ground frame turned by ``angle_rad`` about z (x radial), all but ``free_axes``."""
    rotation = np.array([[math.cos(angle_rad), -math.sin(angle_rad), 0.0], [math.sin(angle_rad), math.cos(angle_rad), 0.0],
                         [0.0, 0.0, 1.0]])
    frames = [mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=number, localHT=exu.HT(rotation=rotation,
                                                                                    translation=np.zeros(3))))
              for number in (ground, body)]
    held = [0 if axis in free_axes else 1 for axis in range(6)]
    mbs.AddObject(items.ObjectJointGeneric(markerNumbers=frames, constrainedAxes=held,
                                           visualization=items.VObjectJointGeneric(show=False)))


def mesh3d_static_press(case: Case, law: OuterContactLaw, load_n: float, angle_rad: float,
                        axial_start_m: float = 10e-6) -> StaticPress:
    """Exudyn's static solver (Newton, load in 20 steps) on one ball at ``angle_rad`` between the inner ring
    (ObjectContactSphereTorus, K_i) and the mesh3d raceway: the ring free along the load's radial line,
    the ball free radially and axially (its tangential motion and rotations held, which the tori
    leave without stiffness); the start is first touch at both contacts with the ball ``axial_start_m``
    off the groove plane, nothing of the answer."""
    geometry = case.geometry
    radial = np.array([math.cos(angle_rad), math.sin(angle_rad), 0.0])
    touching = (geometry.outer_raceway_radius_m - geometry.ball_radius_m) * radial
    clearance = geometry.outer_raceway_radius_m - geometry.inner_raceway_radius_m - 2.0 * geometry.ball_radius_m
    container = exu.SystemContainer()
    mbs = container.AddSystem()
    ground = mbs.AddObject(items.ObjectGround())
    mass = case.operating.mass_kg
    ring_node = mbs.AddNode(items.NodeRigidBodyRxyz(referenceCoordinates=[*(clearance * radial), 0.0, 0.0, 0.0]))
    ring = mbs.AddObject(items.ObjectRigidBody(mass=mass, inertia=[mass * 1e-4] * 3 + [0.0] * 3, nodeNumber=ring_node))
    ring_marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=ring, localPosition=[0.0, 0.0, 0.0]))
    _sliding_along(mbs, ring, ground, angle_rad, (0,))
    mbs.AddLoad(items.LoadForceVector(markerNumber=ring_marker, loadVector=list(load_n * radial)))
    ball_mass = geometry.ball_mass_kg
    ball_node = mbs.AddNode(items.NodeRigidBodyRxyz(referenceCoordinates=[*touching, 0.0, 0.0, 0.0],
                                                    initialCoordinates=[0.0, 0.0, axial_start_m, 0.0, 0.0, 0.0]))
    ball = mbs.AddObject(items.ObjectRigidBody(mass=ball_mass, inertia=[0.4 * ball_mass * geometry.ball_radius_m ** 2] * 3
                                               + [0.0] * 3, nodeNumber=ball_node))
    ball_marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=ball, localPosition=[0.0, 0.0, 0.0]))
    _sliding_along(mbs, ball, ground, angle_rad, (0, 2))
    data = mbs.AddNode(items.NodeGenericData(initialCoordinates=[0.0] * 4, numberOfDataCoordinates=4))
    mbs.AddObject(items.ObjectContactSphereTorus(
        markerNumbers=[ball_marker, ring_marker], nodeNumber=data, sphereRadius=geometry.ball_radius_m,
        torusMajorRadius=geometry.inner_raceway_radius_m + geometry.inner_groove_radius_m,
        torusMinorRadius=geometry.inner_groove_radius_m, torusAxis=[0.0, 0.0, 1.0],
        contactStiffness=case.inner_constant_n_m15, contactStiffnessExponent=1.5,
        visualization=items.VObjectContactSphereTorus(show=False)))
    _add_mesh3d_contact(mbs, law, ball_node, touching)
    mbs.Assemble()
    simulation = exu.SimulationSettings()
    simulation.staticSolver.numberOfLoadSteps = 20
    simulation.staticSolver.stabilizerODE2term = 1e6  # a Jacobian-only term (s^-2 x mass): first touch has no stiffness (δ^1.5)
    simulation.staticSolver.newton.relativeTolerance = 1e-9  # the finite-difference Jacobian stalls near 1e-11
    simulation.staticSolver.newton.absoluteTolerance = 1e-9
    simulation.staticSolver.verboseMode = 0
    simulation.solution.file.write = False
    if not mbs.SolveStatic(simulation):
        raise SolverError(case.name, "multibody", 0.0, f"mesh3d static press at {load_n} N did not converge",
                          "check the contact law's Jacobian")
    ring_at = np.asarray(mbs.GetNodeOutput(ring_node, exu.OutputVariableType.Displacement))
    ball_at = touching + np.asarray(mbs.GetNodeOutput(ball_node, exu.OutputVariableType.Displacement))
    outer = math.hypot(math.hypot(ball_at[0], ball_at[1]) - law.field.groove_centre_radius_m, ball_at[2])
    return StaticPress(float(load_n), float(ring_at @ radial), outer - (law.field.groove_radius_m - law.ball_radius_m),
                       float(ball_at[2]))
