"""Press test: one ball pushed radially into the unnotched polyline, force against Hertz with K_o.

The ball's three planar coordinates are prescribed (coordinate constraints) and Exudyn's static
solver returns the constraint force, i.e. the contact force of ObjectContactCurveCircles with the
same segments, arcs and penalty the dynamic model uses. Frame of ``cases``, SI units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cases import BearingGeometry
from cases.hertz import hertz_deflection_m
from multibody.engine import exudyn as exu
from multibody.engine import items
from multibody.raceway import raceway_segments

PRESS_WINDOW_RAD = math.radians(2.0)
"""The press test keeps the arcs within this angle of the ball (its contact lens spans < 0.4 deg)."""


@dataclass(frozen=True)
class PressTest:
    """Deflections (m) of the ball into the raceway, measured contact forces (N), Hertz K_o δ^1.5 (N)."""

    deflection_m: np.ndarray
    force_n: np.ndarray
    hertz_n: np.ndarray

    @property
    def relative_error(self) -> np.ndarray:
        return self.force_n / self.hertz_n - 1.0


def press_test(geometry: BearingGeometry, outer_constant_n_m15: float, penalty_n_m2: float, segment_m: float,
               loads_n: np.ndarray, angle_rad: float = 0.0, arc_count: int = 36) -> PressTest:
    """Press a ball at ``angle_rad`` to the Hertz deflections (Q / K_o)^(2/3) of ``loads_n``."""
    segments = raceway_segments(geometry, (), segment_m, arc_count)
    near = np.vstack([segments.arc(arc) for arc in sorted(segments.arcs_near(angle_rad, PRESS_WINDOW_RAD))])
    container = exu.SystemContainer()
    mbs = container.AddSystem()
    ground = mbs.AddObject(items.ObjectGround())
    ground_marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=ground, localPosition=[0.0, 0.0, 0.0]))
    direction = np.array([math.cos(angle_rad), math.sin(angle_rad)])
    start = (geometry.outer_raceway_radius_m - geometry.ball_radius_m) * direction  # just touching
    mass = geometry.ball_mass_kg
    node = mbs.AddNode(items.NodeRigidBody2D(referenceCoordinates=[start[0], start[1], 0.0]))
    body = mbs.AddObject(items.ObjectRigidBody2D(mass=mass, inertia=0.4 * mass * geometry.ball_radius_m ** 2,
                                                 nodeNumber=node))
    marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=body, localPosition=[0.0, 0.0, 0.0]))
    data = mbs.AddNode(items.NodeGenericData(initialCoordinates=[-1.0, 0.0, 0.0] * len(near),
                                             numberOfDataCoordinates=3 * len(near)))
    mbs.AddObject(items.ObjectContactCurveCircles(
        markerNumbers=[ground_marker, marker], nodeNumber=data, circlesRadii=[geometry.ball_radius_m],
        segmentsData=exu.MatrixContainer(near), contactStiffness=penalty_n_m2, contactModel=0,
        visualization=items.VObjectContactCurveCircles(show=False)))
    return pressed(mbs, body, 3, direction, loads_n, outer_constant_n_m15)


def pressed(mbs: exu.MainSystem, body: int, coordinate_count: int, direction: np.ndarray, loads_n: np.ndarray,
            outer_constant_n_m15: float) -> PressTest:
    """Hold the body's ``coordinate_count`` coordinates by constraints (q = -offset), move it along
    the unit ``direction`` (its first len(direction) coordinates) to each Hertz deflection
    (Q / K_o)^(2/3) of ``loads_n``, solve statically and read the constraint force."""
    constraints = [mbs.CreateCoordinateConstraint(itemNumbers=[body, None], coordinates=[k, None], offset=0.0)
                   for k in range(coordinate_count)]
    mbs.Assemble()
    simulation = exu.SimulationSettings()
    simulation.staticSolver.newton.relativeTolerance = 1e-10
    simulation.staticSolver.newton.absoluteTolerance = 1e-12
    simulation.staticSolver.verboseMode = 0
    simulation.solution.file.write = False
    deflection = hertz_deflection_m(np.asarray(loads_n, dtype=float), outer_constant_n_m15)
    force = np.empty_like(deflection)
    for index, delta in enumerate(deflection):
        for k, component in enumerate(direction):
            mbs.SetObjectParameter(constraints[k], "offset", -delta * component)
        mbs.SolveStatic(simulation)
        force[index] = float(np.linalg.norm([mbs.GetObjectOutput(constraints[k], exu.OutputVariableType.Force)
                                             for k in range(len(direction))]))
    return PressTest(deflection, force, outer_constant_n_m15 * deflection ** 1.5)
