"""Build the spatial (3D) Exudyn model of a case: ``outer = mesh3d`` and its healthy reference ``torus3d``.

Frame of ``cases`` (x along the radial load, angles from +x positive in the direction of cage
rotation, counterclockwise seen from +z, gravity on -y); SI units. All bodies are 6-DOF rigid
bodies (NodeRigidBodyRxyz: x, y, z and Tait-Bryan angles; the balls spin about z, far from the
second angle's singularity).

- Inner ring: the case's mass, free in x and y with the case's damping to ground, rotation about z
  prescribed at the shaft speed; radial load, eccentric load, gravity. With an axial load its z is
  free too (damped like x and y), loaded along +z, and the run starts from the combined equilibrium
  (``Case.load_state``: the ring's x, y, z, each ball at its contact angle); without one z is held
  (the symmetric grooves push the ring neither way). Its tilts are held, as in the 3-DOF reference
  ``cases.static.combined_equilibrium``: under a centred axial load alone every ball pushes alike
  and the ring feels no moment; with a radial load the load zone's larger axial forces make one,
  which the shaft, carried by two bearings, reacts.
- Cage: centre and tilts held; rotation prescribed at eq. (3) (``kinematic``) or free (``free``).
- Balls: steel mass and solid-sphere inertia, gravity. Each is held on its pocket's radial plane
  (ObjectJointGeneric constraining only the displacement along the pocket's tangent, in the
  cage's frame): free radially, axially and in rotation. With random slip the pockets turn by
  the case's offsets ε_j (``multibody.slip``).
- Inner contact: ObjectContactSphereTorus, Hertz exponent 1.5 with K_i (as the planar model); with an
  axial load ``multibody.inner_contact`` (the same law, exact off the torus plane, where Exudyn's is not),
  with an inner-race or a ball defect too (``multibody.inner_raceway``, ``multibody.ball_surface``).
- Outer contact: ``mesh3d``: one ObjectGenericODE2 over all ball nodes whose force and Jacobian
  user functions run the sliced Hertz-exact law of ``multibody.outer_contact`` against the
  ring's height field (``meshes.heightfield``); ``torus3d``: ObjectContactSphereTorus with K_o.
- Friction (``cage = free`` only): regularised Coulomb at the inner contact; at the outer one a
  healthy-torus traction contact of TRACTION_FRACTION x K_o (the sliced contact has no friction),
  as in the planar model (``multibody.assembly`` holds the parts the two models share).
"""

from __future__ import annotations

import math

import numpy as np

from cases import Case
from cases.static import static_equilibrium
from meshes.heightfield import HeightFieldSettings, ring_height_field
from multibody.assembly import (
    CAGE_MASS_KG,
    BallStart,
    add_balls,
    add_outer_torus_contacts,
    bearing_sensors,
    carries_axial_load,
    load_and_damp_ring,
    pitch_radius_m,
    pocket_start,
    ring_inertia_kg_m2,
    start_system,
)
from multibody.ball_surface import ball_pit_table, has_ball_defects
from multibody.engine import exudyn as exu
from multibody.engine import items
from multibody.housing import FIXED_RING, MountedRing, ring_start_forces
from multibody.inner_contact import add_inner_torus_contacts
from multibody.inner_field import has_inner_defects, inner_ring_law
from multibody.model import BearingModel, periodic_time_step_s
from multibody.outer_contact import (
    FIELD_EXIT,
    OuterContactLaw,
    balls_on_ring_force,
    balls_on_ring_jacobian,
    hertz_footprint_ratio,
)
from multibody.settings import MultibodySettings

ROTATION_Z = 5
"""Index of the rotation about z among a NodeRigidBodyRxyz's coordinates."""


def _rigid_3d(mbs: exu.MainSystem, mass: float, inertia_xyz: tuple[float, float, float], position: np.ndarray,
              offset: tuple[float, float, float] = (0.0, 0.0, 0.0),
              velocity: tuple[float, float, float] = (0.0, 0.0, 0.0),
              spin_rad_s: float = 0.0) -> tuple[int, int, int]:
    """A rigid body at ``position`` (m) + ``offset`` (x, y, z), velocity (m/s) and spin about z (rad/s)."""
    node = mbs.AddNode(items.NodeRigidBodyRxyz(referenceCoordinates=[position[0], position[1], position[2], 0.0, 0.0, 0.0],
                                               initialCoordinates=[*offset, 0.0, 0.0, 0.0],
                                               initialVelocities=[*velocity, 0.0, 0.0, spin_rad_s]))
    body = mbs.AddObject(items.ObjectRigidBody(mass=mass, inertia=[*inertia_xyz, 0.0, 0.0, 0.0], nodeNumber=node))
    marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=body, localPosition=[0.0, 0.0, 0.0]))
    return node, body, marker


def _hold(mbs: exu.MainSystem, body: int, coordinates: tuple[int, ...]) -> None:
    for coordinate in coordinates:
        mbs.CreateCoordinateConstraint(itemNumbers=[body, None], coordinates=[coordinate, None])


def _pocket_rotation(angle_rad: float) -> list[list[float]]:
    """Rotation about z by the pocket angle: the joint frame's x is radial, y the pocket's tangent."""
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]


def _pocket_frame(angle_rad: float, pitch_radius_m: float) -> np.ndarray:
    """The pocket's frame in the cage's: rotated by the pocket angle, origin on the pitch circle (m)."""
    radial = np.array([math.cos(angle_rad), math.sin(angle_rad), 0.0])
    return exu.HT(rotation=np.array(_pocket_rotation(angle_rad)), translation=pitch_radius_m * radial)


def outer_contact_law(case: Case, settings: MultibodySettings) -> OuterContactLaw:
    """The sliced contact law of ``case``'s ring (height field from the cache or built)."""
    field = ring_height_field(case, HeightFieldSettings(around_step_m=settings.height_field_step_m,
                                                        across_points=settings.height_field_across_points,
                                                        load_margin=settings.height_field_load_margin))
    across = 0.0 if field.uniform_across() and not has_ball_defects(case) else settings.across_slice_m  # a ball pit: cells
    ratio = 1.0 if settings.footprint == "rigid" else hertz_footprint_ratio(case.geometry,
                                                                             static_equilibrium(case).max_ball_load_n)
    return OuterContactLaw(field, case.geometry.ball_radius_m, case.outer_constant_n_m15, settings.slice_spacing_m,
                           ratio, settings.outer_hunt_crossley_s_m, across)


def build_spatial_model(case: Case, settings: MultibodySettings) -> BearingModel:
    """Create and assemble the 3D model of ``case`` at the healthy static equilibrium, rolling at eq. (3)."""
    operating = case.operating
    start = start_system(case, settings)
    container, mbs, static = start.container, start.mbs, start.static

    # inner ring
    ring_inertia = ring_inertia_kg_m2(case)
    axial = carries_axial_load(case)
    state = case.load_state if axial else None
    offset = (state.x_m, state.y_m, state.z_m) if state is not None else (static.x_m, static.y_m, 0.0)
    ring_node, ring_body, ring_marker = _rigid_3d(mbs, operating.mass_kg, (0.5 * ring_inertia, 0.5 * ring_inertia, ring_inertia),
                                                  np.zeros(3), offset, spin_rad_s=operating.shaft_speed_rad_s)
    load_and_damp_ring(mbs, case, ring_node, ring_marker, start.ground_coordinate, (0, 1, 2) if axial else (0, 1))
    _hold(mbs, ring_body, (3, 4) if axial else (2, 3, 4))
    mbs.CreateCoordinateConstraint(itemNumbers=[ring_body, None], coordinates=[ROTATION_Z, None], velocityLevel=True,
                                   offset=-operating.shaft_speed_rad_s)

    # cage
    cage_speed = case.cage_speed_rad_s
    pitch_radius = pitch_radius_m(case)
    cage_inertia = CAGE_MASS_KG * pitch_radius ** 2
    cage_node, cage_body, _ = _rigid_3d(mbs, CAGE_MASS_KG, (0.5 * cage_inertia, 0.5 * cage_inertia, cage_inertia),
                                        np.zeros(3), spin_rad_s=cage_speed)
    _hold(mbs, cage_body, (0, 1, 2, 3, 4))
    if settings.cage == "kinematic":
        mbs.CreateCoordinateConstraint(itemNumbers=[cage_body, None], coordinates=[ROTATION_Z, None],
                                       velocityLevel=True, offset=-cage_speed)

    # balls, each held on its pocket's radial plane
    references, pockets = [], []
    pocket_offsets = pocket_start(case, settings)

    def add_body(ball: BallStart) -> tuple[int, int]:
        position = np.array([ball.centre_m[0], ball.centre_m[1], ball.axial_m])
        node, _, marker = _rigid_3d(mbs, ball.mass_kg, (ball.inertia_kg_m2,) * 3, position,
                                    velocity=(ball.velocity_m_s[0], ball.velocity_m_s[1], 0.0), spin_rad_s=ball.spin_rad_s)
        # the pocket's frame on the cage: x radial, y along the pocket's tangent; only y is constrained
        pocket = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=cage_body, localHT=_pocket_frame(ball.angle_rad, pitch_radius)))
        pockets.append(pocket)
        mbs.AddObject(items.ObjectJointGeneric(markerNumbers=[pocket, marker], constrainedAxes=[0, 1, 0, 0, 0, 0],
                                               visualization=items.VObjectJointGeneric(show=False)))
        references.append(position)
        return node, marker

    balls = add_balls(mbs, case, settings, start, ring_marker, pocket_offsets.offsets_rad, add_body)

    # outer raceway
    add_outer_torus_contacts(mbs, case, settings, start, balls.markers)
    refusal: dict[str, str] = {}  # why the force function stopped the run, for the solver's SolverError
    final_check = None
    ring = None  # the outer ring on the case's pedestal (multibody.housing), or fixed
    if settings.outer != "torus3d":
        ring = None if case.housing is None else MountedRing(mbs, case.housing, len(balls.nodes))
        law = outer_contact_law(case, settings)
        parameters, grid, steps, rough = law.parameters, law.field.grid_m, law.field.step_fraction, law.rough_prefix
        reference = np.ascontiguousarray(references)
        pit_table = ball_pit_table(case)  # the balls' pits in their body frames (multibody.ball_surface)

        watch = {"t": math.nan, "exit_n": 0.0}

        def force(mbs_: exu.MainSystem, t: float, item: int, q: list[float], q_t: list[float]) -> np.ndarray:
            if t != watch["t"]:  # a new step: the previous one's last evaluation was its converged state
                if watch["exit_n"] > 0.0:  # (Newton's trial states may leave the field; a solution may not)
                    refusal["reason"], refusal["remedy"] = law.field_exit_reason(watch["exit_n"]).rsplit("; ", 1)
                    raise RuntimeError(refusal["reason"])  # the solver raises SolverError from ``refusal`` (exit 3)
                watch["t"] = t
            parameters[FIELD_EXIT] = 0.0
            q = np.asarray(q)
            position, velocity = FIXED_RING if ring is None else ring.motion(q)
            forces = balls_on_ring_force(parameters, grid, steps, rough, reference, q, np.asarray(q_t), position, velocity,
                                         pit_table)
            watch["exit_n"] = parameters[FIELD_EXIT]
            return forces if ring is None else ring.forces(forces, q)

        def final_check() -> None:  # the last step's converged state, which no later step start checks
            if watch["exit_n"] > 0.0:
                refusal["reason"], refusal["remedy"] = law.field_exit_reason(watch["exit_n"]).rsplit("; ", 1)

        def jacobian(mbs_: exu.MainSystem, t: float, item: int, q: list[float], q_t: list[float],
                     factor_q: float, factor_q_t: float) -> np.ndarray:
            q = np.asarray(q)
            position, velocity = FIXED_RING if ring is None else ring.motion(q)
            matrix = balls_on_ring_jacobian(parameters, grid, steps, rough, reference, q, np.asarray(q_t), position,
                                            velocity, factor_q, factor_q_t, pit_table)
            return matrix if ring is None else ring.jacobian(matrix, factor_q)

        contacts = mbs.AddObject(items.ObjectGenericODE2(nodeNumbers=balls.nodes + ([] if ring is None else [ring.node]),
                                                         forceUserFunction=force,
                                                         jacobianUserFunction=jacobian,
                                                         visualization=items.VObjectGenericODE2(show=False)))

    inner_sensor = (add_inner_torus_contacts(mbs, case, settings.inner_damping_n_s_m, ring_node, np.zeros(3),
                                             balls.nodes, references, inner_ring_law(case, settings), refusal,
                                             ball_pit_table(case))
                    if axial or has_inner_defects(case) or has_ball_defects(case)
                    else None)  # the exact torus, a notched inner ring, a ball's pit (issue 19)
    sensors = bearing_sensors(mbs, ring_node, cage_node, balls.inner_contacts, balls.nodes, inner_sensor)
    mbs.Assemble()
    if ring is not None:
        ring.start(lambda: ring_start_forces(mbs, contacts, force))

    def place(mbs_: exu.MainSystem, ball: int, angle_rad: float) -> None:
        mbs_.SetMarkerParameter(pockets[ball], "localHT", _pocket_frame(angle_rad, pitch_radius))

    return BearingModel(container, mbs, case, settings, periodic_time_step_s(case, settings.target_time_step_s),
                        static, ring_node, cage_node, balls.nodes, sensors, None, None, 0, rotation_coordinate=ROTATION_Z,
                        pockets=pocket_offsets.moving(static, place), refusal=refusal,
                        final_check=final_check, housing=ring)
