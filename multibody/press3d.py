"""Press test of the ``mesh3d`` contact: one 6-DOF ball pushed into the ring's height field, in Exudyn.

The ball's position is prescribed (coordinate constraints) at the Hertz deflections
(Q / K_o)^(2/3) along the torus normal at (θ, ψ), and Exudyn's static solver returns the
constraint forces, i.e. the force of the same ObjectGenericODE2 user contact the dynamic model
uses. Frame of ``cases``, SI units.
"""

from __future__ import annotations

import math

import numpy as np

from cases import Case
from multibody.calibration import PressTest, pressed
from multibody.engine import exudyn as exu
from multibody.engine import items
from multibody.outer_contact import OuterContactLaw, balls_force, balls_jacobian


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
    parameters, grid, steps, rough = law.parameters, field.grid_m, field.step_fraction, law.rough_prefix
    reference = touching[None, :].copy()
    mbs.AddObject(items.ObjectGenericODE2(
        nodeNumbers=[node],
        forceUserFunction=lambda mbs_, t, item, q, q_t: balls_force(parameters, grid, steps, rough, reference,
                                                                    np.asarray(q), np.asarray(q_t)),
        jacobianUserFunction=lambda mbs_, t, item, q, q_t, f, f_t: balls_jacobian(parameters, grid, steps, rough, reference,
                                                                                  np.asarray(q),
                                                                                  np.asarray(q_t), f, f_t),
        visualization=items.VObjectGenericODE2(show=False)))
    return pressed(mbs, body, 6, normal, loads_n, law.outer_constant_n_m15)
