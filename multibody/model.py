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
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from cases import Case
from cases.static import StaticEquilibrium
from multibody.assembly import bearing_sensors, load_and_damp_ring, start_system
from multibody.engine import exudyn as exu
from multibody.engine import items
from multibody.raceway import RacewaySegments, calibrated_penalty_n_m2, raceway_segments
from multibody.settings import MultibodySettings
from multibody.slip import SlippingPockets, pocket_slip

TRACTION_FRACTION = 1e-3
"""Normal stiffness of the free cage's outer traction contact, as a fraction of K_o (see below)."""
NO_CONTACT_DATA = (-1.0, 0.0, 0.0)
"""ObjectContactCurveCircles' data per segment (circle number, gap, tangential velocity) for no contact."""
CAGE_MASS_KG = 0.01
"""A light cage (the 6205's steel cage is a few grams); its inertia is that mass at the pitch radius."""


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


def _hertz_contact(mbs: exu.MainSystem, ball_marker: int, ring_marker: int, radius_m: float, major_m: float,
                   minor_m: float, constant: float, damping: float, friction: float, zone: float) -> int:
    """Hertz contact (exponent 1.5, constant N/m^1.5) of a ball inside a torus about z on ``ring_marker``."""
    data = mbs.AddNode(items.NodeGenericData(initialCoordinates=[0.0] * 4, numberOfDataCoordinates=4))
    return mbs.AddObject(items.ObjectContactSphereTorus(
        markerNumbers=[ball_marker, ring_marker], nodeNumber=data, sphereRadius=radius_m,
        torusMajorRadius=major_m, torusMinorRadius=minor_m, torusAxis=[0.0, 0.0, 1.0],
        contactStiffness=constant, contactStiffnessExponent=1.5, contactDamping=damping,
        dynamicFriction=friction, frictionProportionalZone=zone,
        visualization=items.VObjectContactSphereTorus(show=False)))


def build_planar_model(case: Case, settings: MultibodySettings) -> BearingModel:
    """Create and assemble the model of ``case`` at the healthy static equilibrium of
    ``cases.static``, rolling at eq. (3)."""
    geometry, operating = case.geometry, case.operating
    start = start_system(case, settings)
    container, mbs, static = start.container, start.mbs, start.static
    ground_marker, ground_coordinate, friction = start.ground_marker, start.ground_coordinate, start.friction
    gravity = operating.gravity_m_s2

    # inner ring
    ring_inertia = 0.5 * operating.mass_kg * ((0.5 * geometry.bore_diameter_m) ** 2 + geometry.inner_raceway_radius_m ** 2)
    ring_node, ring_body, ring_marker = _rigid_2d(mbs, operating.mass_kg, ring_inertia, np.zeros(2),
                                                  (static.x_m, static.y_m), (0.0, 0.0, operating.shaft_speed_rad_s))
    load_and_damp_ring(mbs, case, ring_node, ring_marker, ground_coordinate)
    # the constraint reads factor * q_ground_t - q_ring_t = offset, so offset = -ω turns the ring at +ω
    mbs.CreateCoordinateConstraint(itemNumbers=[ring_body, None], coordinates=[2, None], velocityLevel=True,
                                   offset=-operating.shaft_speed_rad_s)

    # cage
    cage_speed = case.cage_speed_rad_s
    pitch_radius = geometry.inner_raceway_radius_m + geometry.ball_radius_m
    cage_node, cage_body, _ = _rigid_2d(mbs, CAGE_MASS_KG, CAGE_MASS_KG * pitch_radius ** 2, np.zeros(2),
                                        velocity=(0.0, 0.0, cage_speed))
    for coordinate in (0, 1):
        mbs.CreateCoordinateConstraint(itemNumbers=[cage_body, None], coordinates=[coordinate, None])
    if settings.cage == "kinematic":
        mbs.CreateCoordinateConstraint(itemNumbers=[cage_body, None], coordinates=[2, None], velocityLevel=True,
                                       offset=-cage_speed)

    # balls
    radius = geometry.ball_radius_m
    ball_mass = geometry.ball_mass_kg
    ball_inertia = 0.4 * ball_mass * radius ** 2
    spin = -cage_speed * pitch_radius / radius  # rolling on the fixed outer ring
    inner_groove = geometry.inner_groove_radius_m
    ball_nodes, ball_markers, inner_contacts, pockets, joints = [], [], [], [], []
    outer_deflection_m = (static.ball_load_n / case.outer_constant_n_m15) ** (2.0 / 3.0)  # Q = K_o δ_o^1.5
    slip = pocket_slip(case, settings.cage)
    start_offsets = np.zeros(geometry.ball_count) if slip is None else slip.offsets_at(0.0)
    for angle, outer_deflection in zip(static.ball_angle_rad + start_offsets, outer_deflection_m):
        radial = np.array([math.cos(angle), math.sin(angle)])
        tangent = np.array([-radial[1], radial[0]])
        velocity = cage_speed * pitch_radius * tangent
        node, _, marker = _rigid_2d(mbs, ball_mass, ball_inertia, (pitch_radius + outer_deflection) * radial,
                                    velocity=(velocity[0], velocity[1], spin))
        mbs.AddLoad(items.LoadForceVector(markerNumber=marker, loadVector=[0.0, -ball_mass * gravity, 0.0]))
        pocket = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=cage_body, localPosition=[*(pitch_radius * radial), 0.0]))
        # (p_pocket - p_ball) . (A_cage n) = 0 with n in the pocket's (marker 1's) frame: the ball stays on the radial line
        joints.append(mbs.AddObject(items.ObjectJointPrismatic2D(
            markerNumbers=[marker, pocket], axisMarker0=[1.0, 0.0, 0.0], normalMarker1=[tangent[0], tangent[1], 0.0],
            constrainRotation=False, visualization=items.VObjectJointPrismatic2D(show=False))))
        pockets.append(pocket)
        inner_contacts.append(_hertz_contact(
            mbs, marker, ring_marker, radius, geometry.inner_raceway_radius_m - operating.eccentricity_m + inner_groove,
            inner_groove, case.inner_constant_n_m15, settings.inner_damping_n_s_m, friction, settings.friction_zone_m_s))
        ball_nodes.append(node)
        ball_markers.append(marker)

    # outer raceway
    slots, penalty, segment_count = None, None, 0
    outer_groove = geometry.outer_groove_radius_m
    if settings.outer == "torus":
        for marker in ball_markers:
            _hertz_contact(mbs, marker, ground_marker, radius, geometry.outer_raceway_radius_m - outer_groove,
                           outer_groove, case.outer_constant_n_m15, settings.inner_damping_n_s_m, friction,
                           settings.friction_zone_m_s)
    else:
        if friction > 0.0:
            # ObjectContactCurveCircles has no rolling friction (it brakes the ball centre): the outer traction
            # comes from a healthy torus contact of TRACTION_FRACTION x K_o with friction μ / fraction,
            # i.e. μ times the healthy Hertz load, adding 0.1 % to the normal stiffness
            for marker in ball_markers:
                _hertz_contact(mbs, marker, ground_marker, radius, geometry.outer_raceway_radius_m - outer_groove,
                               outer_groove, TRACTION_FRACTION * case.outer_constant_n_m15, 0.0,
                               friction / TRACTION_FRACTION, settings.friction_zone_m_s)
        segments = raceway_segments(geometry, case.defects, settings.segment_m, settings.arc_count)
        segment_count = len(segments.segments_m)
        penalty = calibrated_penalty_n_m2(geometry, case.outer_constant_n_m15, settings.segment_m,
                                          calibration_loads_n(static, settings))
        slot_count = segments.slots_needed(settings.contact_margin_rad)
        shape = (geometry.ball_count, slot_count)
        objects = np.zeros(shape, dtype=int)
        for ball, marker in enumerate(ball_markers):
            for slot in range(slot_count):  # empty and inactive; ContactSlots.update fills them
                data = mbs.AddNode(items.NodeGenericData(
                    initialCoordinates=list(NO_CONTACT_DATA) * segments.segments_per_arc,
                    numberOfDataCoordinates=3 * segments.segments_per_arc))
                objects[ball, slot] = mbs.AddObject(items.ObjectContactCurveCircles(
                    markerNumbers=[ground_marker, marker], nodeNumber=data, circlesRadii=[radius],
                    segmentsData=exu.MatrixContainer(segments.padded_arcs[0]), contactStiffness=penalty,
                    contactDamping=settings.outer_damping_n_s_m2, contactModel=0, activeConnector=False,
                    visualization=items.VObjectContactCurveCircles(show=False)))
        slots = ContactSlots(segments, settings.contact_margin_rad, objects, np.full(shape, -1), np.zeros(shape, bool))

    sensors = bearing_sensors(mbs, ring_node, cage_node, inner_contacts, ball_nodes)
    mbs.Assemble()
    if slots is not None:
        slots.update(mbs, static.ball_angle_rad + start_offsets)  # the balls' start positions
    moving = None
    if slip is not None:
        def place(mbs_: exu.MainSystem, ball: int, angle_rad: float) -> None:
            c, s = math.cos(angle_rad), math.sin(angle_rad)
            mbs_.SetMarkerParameter(pockets[ball], "localPosition", [pitch_radius * c, pitch_radius * s, 0.0])
            mbs_.SetObjectParameter(joints[ball], "normalMarker1", [-s, c, 0.0])

        moving = SlippingPockets(slip, static.ball_angle_rad, place, start_offsets)
    return BearingModel(container, mbs, case, settings, periodic_time_step_s(case, settings.target_time_step_s),
                        static, ring_node, cage_node, ball_nodes, sensors, slots, penalty, segment_count, pockets=moving)
