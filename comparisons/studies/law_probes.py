"""Each model's outer-contact law evaluated for one ball held at a given angle and approach.

A probe returns the normal load Q (N) of a ball whose centre sits on its pocket's radial line at
angle θ_b (frame of ``cases``: from +x, positive with the cage) and approach δ (m) to the healthy
outer raceway, i.e. at radius R_o - r + δ from the bearing axis, computed by the model's own code:

- ``lumped_loads_n``: the lumped model's λ_jk at θ_b (``lumped.deviation`` shapes, evaluated by
  the kernel's own β_jk test and λ_jk function) and Q = K_o (δ - λ)^1.5 with the outer constant
  K_o alone (not the combined K of the lumped model: like with like);
- ``polyline_loads_n``: Exudyn's ObjectContactCurveCircles on the notched polyline of the planar
  multibody model (its segments, contact model and calibrated penalty k_c), the ball's position
  prescribed and the force read from the constraints (a static solve per position);
- ``mesh3d_loads_n``: the sliced height-field contact of ``outer = "mesh3d"``
  (``multibody.outer_contact``) under one footprint setting (``mesh3d_laws``).

The multibody loads are the force's component along the ball's outward radial line (the normal
of the healthy raceway under the ball), which is what the half-space solution carries.
"""

from __future__ import annotations

import math
from dataclasses import fields
from typing import TYPE_CHECKING

import numpy as np

from cases.case import Case
from cases.static import static_equilibrium
from lumped import deviation_at
from lumped.deviation import DEVIATION_LAWS
from multibody.engine import exudyn as exu
from multibody.engine import items
from multibody.model import calibration_loads_n
from multibody.raceway import calibrated_penalty_n_m2, raceway_segments
from multibody.settings import MultibodySettings

if TYPE_CHECKING:  # imported where used: the mesh3d contact is the newest part of multibody
    from multibody.outer_contact import OuterContactLaw

LUMPED_LAWS = tuple(DEVIATION_LAWS)
"""The lumped deviation laws, in the lumped model's order (asymptotic, literal, rectangular, geometric)."""
NEWTON_TOLERANCES = (1e-10, 1e-12)
"""Relative and absolute Newton tolerances of the polyline's static solves (those of the press test)."""


def ball_centres_m(case: Case, angles_rad: np.ndarray, approach_m: float) -> np.ndarray:
    """Ball centres (m, shape (n, 2)) at θ_b and approach δ: radius R_o - r + δ."""
    radius = case.geometry.outer_raceway_radius_m - case.geometry.ball_radius_m + approach_m
    return radius * np.column_stack((np.cos(angles_rad), np.sin(angles_rad)))


def lumped_loads_n(case: Case, law: str, angles_rad: np.ndarray, approach_m: float) -> np.ndarray:
    """Q = K_o (δ - λ)^1.5 (N) with the lumped ``law``'s λ at each θ_b."""
    overlap = np.clip(approach_m - deviation_at(case, angles_rad, law), 0.0, None)
    return case.outer_constant_n_m15 * overlap**1.5


def polyline_loads_n(
    case: Case, angles_rad: np.ndarray, approach_m: float, settings: MultibodySettings = MultibodySettings()
) -> np.ndarray:
    """The planar model's outer contact load (N) of a ball held at each θ_b, approach δ.

    A defect the polyline cannot hold (a pit, a partial-width notch) is a ``CaseError`` from
    ``multibody.raceway`` naming its key.
    """
    geometry = case.geometry
    angles = np.asarray(angles_rad, dtype=float)
    segments = raceway_segments(geometry, case.defects, settings.segment_m, settings.arc_count)
    first, _ = segments.window(np.asarray(angles.min()), settings.contact_margin_rad)
    _, last = segments.window(np.asarray(angles.max()), settings.contact_margin_rad)
    near = np.vstack([segments.arc(arc) for arc in sorted(segments.arcs_between(first, last))])
    penalty = calibrated_penalty_n_m2(geometry, case.outer_constant_n_m15, settings.segment_m,
                                      calibration_loads_n(static_equilibrium(case), settings))
    container = exu.SystemContainer()
    mbs = container.AddSystem()
    ground = mbs.AddObject(items.ObjectGround())
    ground_marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=ground, localPosition=[0.0, 0.0, 0.0]))
    reference = ball_centres_m(case, angles[:1], 0.0)[0]
    mass, radius = geometry.ball_mass_kg, geometry.ball_radius_m
    node = mbs.AddNode(items.NodeRigidBody2D(referenceCoordinates=[reference[0], reference[1], 0.0]))
    body = mbs.AddObject(items.ObjectRigidBody2D(mass=mass, inertia=0.4 * mass * radius**2, nodeNumber=node))
    marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=body, localPosition=[0.0, 0.0, 0.0]))
    data = mbs.AddNode(items.NodeGenericData(initialCoordinates=[-1.0, 0.0, 0.0] * len(near),
                                             numberOfDataCoordinates=3 * len(near)))
    mbs.AddObject(items.ObjectContactCurveCircles(
        markerNumbers=[ground_marker, marker], nodeNumber=data, circlesRadii=[radius],
        segmentsData=exu.MatrixContainer(near), contactStiffness=penalty, contactModel=0,
        visualization=items.VObjectContactCurveCircles(show=False)))
    constraints = [mbs.CreateCoordinateConstraint(itemNumbers=[body, None], coordinates=[k, None], offset=0.0)
                   for k in range(3)]  # the constraint holds q = -offset
    mbs.Assemble()
    simulation = exu.SimulationSettings()
    simulation.staticSolver.newton.relativeTolerance, simulation.staticSolver.newton.absoluteTolerance = NEWTON_TOLERANCES
    simulation.staticSolver.verboseMode = 0
    simulation.solution.file.write = False
    loads = np.empty(angles.size)
    for index, (angle, centre) in enumerate(zip(angles, ball_centres_m(case, angles, approach_m))):
        for k in (0, 1):
            mbs.SetObjectParameter(constraints[k], "offset", -(centre[k] - reference[k]))
        mbs.SolveStatic(simulation)
        force = [float(mbs.GetObjectOutput(constraints[k], exu.OutputVariableType.Force)) for k in (0, 1)]
        loads[index] = -(force[0] * math.cos(angle) + force[1] * math.sin(angle))
    return loads


def mesh3d_laws(case: Case) -> dict[str, OuterContactLaw]:
    """The ``mesh3d`` contact law of ``case``'s ring under each ``footprint`` choice of the
    multibody settings (``rigid``: λ = 1, the rigid overlap; ``hertz``: λ = b_Hertz / b_0)."""
    from multibody.spatial import outer_contact_law

    choices = {setting.name: setting for setting in fields(MultibodySettings)}["footprint"].metadata["choices"]
    return {choice: outer_contact_law(case, MultibodySettings(outer="mesh3d", footprint=choice)) for choice in choices}


def mesh3d_loads_n(law: OuterContactLaw, case: Case, angles_rad: np.ndarray, approach_m: float) -> np.ndarray:
    """The ``mesh3d`` outer contact load (N) of a ball held at rest at each θ_b (z = 0), approach δ."""
    from multibody.outer_contact import single_ball_force_n

    angles = np.asarray(angles_rad, dtype=float)
    loads = np.empty(angles.size)
    for index, (angle, centre) in enumerate(zip(angles, ball_centres_m(case, angles, approach_m))):
        force = single_ball_force_n(law, np.array([centre[0], centre[1], 0.0]))
        loads[index] = -(force[0] * math.cos(angle) + force[1] * math.sin(angle))
    return loads
