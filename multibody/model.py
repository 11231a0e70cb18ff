"""Build the planar Exudyn model of a case: inner ring, cage, Z balls, inner and outer contacts.

Frame of ``cases``: x along the radial load, angles from +x positive in the direction of cage
rotation (counterclockwise seen from +z), gravity on -y; SI units. All bodies are planar
(NodeRigidBody2D: x, y, rotation about z).

- Inner ring: the case's mass, free in x and y with the case's damping to ground, rotation
  prescribed at the shaft speed; radial load, eccentric load (rotating with the shaft) and gravity.
- Cage: centre fixed; rotation prescribed at eq. (3) (``kinematic``) or free (``free``).
  Each ball slides on its pocket's radial line (ObjectJointPrismatic2D), so the cage keeps even spacing
  (with random slip the pockets move by the case's offsets ε_j, ``multibody.slip``).
- Balls: steel mass and solid-sphere inertia, gravity.
- Inner contact: ObjectContactSphereTorus, Hertz exponent 1.5 with K_i; a clearance e enlarges
  the gap of every ball by e.
- Outer contact: ``planar``: the notched polyline of ``meshes`` in ObjectContactCurveCircles
  (contactModel 0, calibrated penalty), split into short arcs; each ball has a few contact
  slots into which the arcs near it are loaded before every step (``ContactSlots``);
  ``torus``: ObjectContactSphereTorus with K_o (healthy reference).
- Friction (``cage = free`` only): regularised Coulomb at the inner contact; at the outer one a
  healthy-torus traction contact (the polyline contact has no rolling friction), so traction does
  not vanish inside a notch.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from cases import Case
from cases.static import StaticEquilibrium
from multibody.assembly import (
    CAGE_MASS_KG,
    BallStart,
    add_balls,
    add_outer_torus_contacts,
    bearing_sensors,
    load_and_damp_ring,
    pitch_radius_m,
    pocket_start,
    ring_inertia_kg_m2,
    start_system,
)
from multibody.engine import exudyn as exu
from multibody.engine import items
from multibody.housing import MountedRing
from multibody.raceway import RacewaySegments, calibrated_penalty_n_m2, raceway_segments
from multibody.settings import MultibodySettings
from multibody.slip import SlippingPockets

NO_CONTACT_DATA = (-1.0, 0.0, 0.0)
"""ObjectContactCurveCircles' data per segment (circle number, gap, tangential velocity) for no contact."""


@dataclass
class ContactSlots:
    """Per ball a few ObjectContactCurveCircles ``slots``, each holding one arc of the polyline.

    Before every step the arcs within the margin of each ball are made active; an arc that comes
    near a ball is loaded into one of its slots holding an arc no longer near. The slot's contact
    data (the per-segment gaps of the last discontinuous iteration) then still describe the arc it
    held, but they say "no contact", which is also true of the new arc: the margin exceeds the
    contact's angular extent plus two steps' travel, so an arc is never touching a ball on the step it
    leaves or enters the window (tests/test_multibody_settings.py checks the margin, and
    tests/test_multibody_physics.py that a 2 deg window gives the same response).
    So a contact evaluation visits only the few arcs near a ball, and the system carries the
    contact data of balls x slots arcs instead of balls x the whole polyline.
    """

    segments: RacewaySegments
    margin_rad: float
    objects: np.ndarray  # (balls, slots) object numbers
    arc_in_slot: np.ndarray  # (balls, slots) arc index held, -1 for none
    active: np.ndarray  # (balls, slots) bool
    window_first: np.ndarray | None = None  # (balls,) unwrapped first and last arc of each ball's window
    window_last: np.ndarray | None = None

    @cached_property
    def containers(self) -> tuple[exu.MatrixContainer, ...]:
        """Each arc's padded segments as Exudyn takes them."""
        return tuple(exu.MatrixContainer(rows) for rows in self.segments.padded_arcs)

    def update(self, mbs: exu.MainSystem, ball_angles_rad: np.ndarray) -> None:
        """Give every ball (centre angles in rad, frame of ``cases``) the arcs of its window, active,
        and deactivate its slots holding other arcs; balls whose window did not move cost nothing."""
        first, last = self.segments.window(ball_angles_rad, self.margin_rad)
        for ball in np.flatnonzero((first != self.window_first) | (last != self.window_last)):
            wanted = self.segments.arcs_between(first[ball], last[ball])
            held = self.arc_in_slot[ball]
            for arc in wanted.difference(held.tolist()):
                slot = next(slot for slot in range(len(held)) if held[slot] not in wanted)
                mbs.SetObjectParameter(int(self.objects[ball, slot]), "segmentsData", self.containers[arc])
                held[slot] = arc
            for slot, arc in enumerate(held):
                if (arc in wanted) != self.active[ball, slot]:
                    self.active[ball, slot] = arc in wanted
                    mbs.SetObjectParameter(int(self.objects[ball, slot]), "activeConnector", bool(arc in wanted))
        self.window_first, self.window_last = first, last


@dataclass
class BearingModel:
    """An assembled Exudyn system (planar or spatial) and the handles the solver and the response
    need; ``rotation_coordinate`` is the index of the rotation about z among a node's coordinates."""

    container: exu.SystemContainer
    mbs: exu.MainSystem
    case: Case
    settings: MultibodySettings
    time_step_s: float
    static: StaticEquilibrium
    ring_node: int
    cage_node: int
    ball_nodes: list[int]
    sensors: dict[str, list[int]]
    slots: ContactSlots | None
    penalty_n_m2: float | None
    segment_count: int = 0
    rotation_coordinate: int = 2
    pockets: SlippingPockets | None = None
    refusal: dict[str, str] = field(default_factory=dict)
    """Filled by a user function that stops the run on purpose (``reason``, ``remedy``): the solver
    raises SolverError with them instead of the engine's wrapped error and its step remedy."""
    final_check: Callable[[], None] | None = None
    """Called once after the solve: fills ``refusal`` for what the last step did (a user function sees a
    step's converged state only when the next step starts)."""
    housing: MountedRing | None = None
    """The outer ring on the case's pedestal (``multibody.housing``), None when the ring is fixed."""


def periodic_time_step_s(case: Case, target_s: float) -> float:
    """T_o / n with n = round(T_o / target): the kinematic-cage configuration repeats every T_o."""
    period_s = 1.0 / case.outer_race_frequency_hz
    return period_s / max(1, round(period_s / target_s))


def calibration_loads_n(static: StaticEquilibrium, settings: MultibodySettings) -> tuple[float, float]:
    """The ball-load range the polyline penalty is fitted over (N)."""
    if settings.calibration_loads_n is not None:
        return settings.calibration_loads_n
    peak = max(float(static.ball_load_n.max()), 1.0)
    return 0.1 * peak, 1.25 * peak


def _rigid_2d(mbs: exu.MainSystem, mass: float, inertia: float, position: np.ndarray,
              offset: tuple[float, float] = (0.0, 0.0),
              velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> tuple[int, int, int]:
    """A planar rigid body at ``position`` + ``offset`` (m) with velocity (m/s, m/s, rad/s): node, body, marker."""
    node = mbs.AddNode(items.NodeRigidBody2D(referenceCoordinates=[position[0], position[1], 0.0],
                                             initialCoordinates=[offset[0], offset[1], 0.0],
                                             initialVelocities=list(velocity)))
    body = mbs.AddObject(items.ObjectRigidBody2D(mass=mass, inertia=inertia, nodeNumber=node))
    marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=body, localPosition=[0.0, 0.0, 0.0]))
    return node, body, marker


def build_planar_model(case: Case, settings: MultibodySettings) -> BearingModel:
    """Create and assemble the model of ``case`` at the healthy static equilibrium of
    ``cases.static``, rolling at eq. (3)."""
    geometry, operating = case.geometry, case.operating
    start = start_system(case, settings)
    container, mbs, static = start.container, start.mbs, start.static

    # inner ring
    ring_node, ring_body, ring_marker = _rigid_2d(mbs, operating.mass_kg, ring_inertia_kg_m2(case), np.zeros(2),
                                                  (static.x_m, static.y_m), (0.0, 0.0, operating.shaft_speed_rad_s))
    load_and_damp_ring(mbs, case, ring_node, ring_marker, start.ground_coordinate)
    # the constraint reads factor * q_ground_t - q_ring_t = offset, so offset = -ω turns the ring at +ω
    mbs.CreateCoordinateConstraint(itemNumbers=[ring_body, None], coordinates=[2, None], velocityLevel=True,
                                   offset=-operating.shaft_speed_rad_s)

    # cage
    cage_speed = case.cage_speed_rad_s
    pitch_radius = pitch_radius_m(case)
    cage_node, cage_body, _ = _rigid_2d(mbs, CAGE_MASS_KG, CAGE_MASS_KG * pitch_radius ** 2, np.zeros(2),
                                        velocity=(0.0, 0.0, cage_speed))
    for coordinate in (0, 1):
        mbs.CreateCoordinateConstraint(itemNumbers=[cage_body, None], coordinates=[coordinate, None])
    if settings.cage == "kinematic":
        mbs.CreateCoordinateConstraint(itemNumbers=[cage_body, None], coordinates=[2, None], velocityLevel=True,
                                       offset=-cage_speed)

    # balls, each sliding on its pocket's radial line
    pockets, joints = [], []
    pocket_offsets = pocket_start(case, settings)

    def add_body(ball: BallStart) -> tuple[int, int]:
        node, _, marker = _rigid_2d(mbs, ball.mass_kg, ball.inertia_kg_m2, ball.centre_m,
                                    velocity=(ball.velocity_m_s[0], ball.velocity_m_s[1], ball.spin_rad_s))
        radial = ball.radial
        pocket = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=cage_body, localPosition=[*(pitch_radius * radial), 0.0]))
        # (p_pocket - p_ball) . (A_cage n) = 0 with n in the pocket's (marker 1's) frame: the ball stays on the radial line
        joints.append(mbs.AddObject(items.ObjectJointPrismatic2D(
            markerNumbers=[marker, pocket], axisMarker0=[1.0, 0.0, 0.0], normalMarker1=[-radial[1], radial[0], 0.0],
            constrainRotation=False, visualization=items.VObjectJointPrismatic2D(show=False))))
        pockets.append(pocket)
        return node, marker

    balls = add_balls(mbs, case, settings, start, ring_marker, pocket_offsets.offsets_rad, add_body)

    # outer raceway
    add_outer_torus_contacts(mbs, case, settings, start, balls.markers)
    slots, penalty, segment_count = None, None, 0
    if settings.outer != "torus":
        segments = raceway_segments(geometry, case.defects, settings.segment_m, settings.arc_count)
        segment_count = len(segments.segments_m)
        penalty = calibrated_penalty_n_m2(geometry, case.outer_constant_n_m15, settings.segment_m,
                                          calibration_loads_n(static, settings))
        slot_count = segments.slots_needed(settings.contact_margin_rad)
        shape = (geometry.ball_count, slot_count)
        objects = np.zeros(shape, dtype=int)
        for ball, marker in enumerate(balls.markers):
            for slot in range(slot_count):  # empty and inactive; ContactSlots.update fills them
                data = mbs.AddNode(items.NodeGenericData(
                    initialCoordinates=list(NO_CONTACT_DATA) * segments.segments_per_arc,
                    numberOfDataCoordinates=3 * segments.segments_per_arc))
                objects[ball, slot] = mbs.AddObject(items.ObjectContactCurveCircles(
                    markerNumbers=[start.ground_marker, marker], nodeNumber=data, circlesRadii=[geometry.ball_radius_m],
                    segmentsData=exu.MatrixContainer(segments.padded_arcs[0]), contactStiffness=penalty,
                    contactDamping=settings.outer_damping_n_s_m2, contactModel=0, activeConnector=False,
                    visualization=items.VObjectContactCurveCircles(show=False)))
        slots = ContactSlots(segments, settings.contact_margin_rad, objects, np.full(shape, -1), np.zeros(shape, bool))

    sensors = bearing_sensors(mbs, ring_node, cage_node, balls.inner_contacts, balls.nodes)
    mbs.Assemble()
    if slots is not None:
        slots.update(mbs, static.ball_angle_rad + pocket_offsets.offsets_rad)  # the balls' start positions

    def place(mbs_: exu.MainSystem, ball: int, angle_rad: float) -> None:
        c, s = math.cos(angle_rad), math.sin(angle_rad)
        mbs_.SetMarkerParameter(pockets[ball], "localPosition", [pitch_radius * c, pitch_radius * s, 0.0])
        mbs_.SetObjectParameter(joints[ball], "normalMarker1", [-s, c, 0.0])

    return BearingModel(container, mbs, case, settings, periodic_time_step_s(case, settings.target_time_step_s),
                        static, ring_node, cage_node, balls.nodes, sensors, slots, penalty, segment_count,
                        pockets=pocket_offsets.moving(static, place))
