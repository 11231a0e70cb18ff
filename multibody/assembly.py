"""Parts of the Exudyn system that the planar and the spatial bearing share: the empty system on
the healthy static estimate, the inner ring's inertia, loads and damping, the balls' start states
with their gravity and inner Hertz contacts, the outer torus contacts (healthy reference or the
free cage's traction) and the slipping pockets (frame of ``cases``, SI)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from cases import Case, CaseError
from cases.hertz import hertz_deflection_m
from cases.static import StaticEquilibrium, static_equilibrium
from multibody.ball_surface import has_ball_defects
from multibody.engine import exudyn as exu
from multibody.engine import items
from multibody.inner_field import has_inner_defects
from multibody.settings import HEALTHY_OUTER, OUTER_CHOICES, MultibodySettings
from multibody.slip import PocketSlip, SlippingPockets, pocket_slip

TRACTION_FRACTION = 1e-3
"""Normal stiffness of the free cage's outer traction contact, as a fraction of K_o (see
``add_outer_torus_contacts``)."""
CAGE_MASS_KG = 0.01
"""A light cage (the 6205's steel cage is a few grams); its inertia is that mass at the pitch radius."""


@dataclass(frozen=True)
class SystemStart:
    """A new system with its ground: the rigid ground marker, a ground coordinate for dampers,
    the healthy static equilibrium the run starts from, and the raceway friction coefficient
    (0 for the kinematic cage)."""

    container: exu.SystemContainer
    mbs: exu.MainSystem
    static: StaticEquilibrium
    ground: int
    ground_marker: int
    ground_coordinate: int
    friction: float


def start_system(case: Case, settings: MultibodySettings) -> SystemStart:
    """The empty system for ``case``; a healthy reference outer raceway refuses defects."""
    if settings.outer in HEALTHY_OUTER and case.defects:
        allowed = [outer for outer in OUTER_CHOICES if outer not in HEALTHY_OUTER]
        raise CaseError(f"outer: {settings.outer!r} is the healthy reference and cannot hold the {len(case.defects)} "
                        f"defect(s) of case {case.name!r}; allowed for defects: {allowed}")
    container = exu.SystemContainer()
    mbs = container.AddSystem()
    ground = mbs.AddObject(items.ObjectGround())
    ground_marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=ground, localPosition=[0.0, 0.0, 0.0]))
    ground_coordinate = mbs.AddMarker(items.MarkerNodeCoordinate(nodeNumber=mbs.AddNode(items.NodePointGround()),
                                                                 coordinate=0))
    friction = settings.friction_coefficient if settings.cage == "free" else 0.0
    return SystemStart(container, mbs, static_equilibrium(case), ground, ground_marker, ground_coordinate, friction)


def carries_axial_load(case: Case) -> bool:
    """True if the case loads the inner ring along +z: the spatial model then frees the ring's z."""
    return case.operating.axial_load_n > 0.0


def load_and_damp_ring(mbs: exu.MainSystem, case: Case, ring_node: int, ring_marker: int, ground_coordinate: int,
                       damped: tuple[int, ...] = (0, 1)) -> None:
    """The radial load along +x, gravity on -y and the axial load along +z, the eccentric load turning
    with the shaft (eq. 15), and the case's damping to ground on the ring's ``damped`` coordinates."""
    operating = case.operating
    mbs.AddLoad(items.LoadForceVector(markerNumber=ring_marker,
                                      loadVector=[operating.radial_load_n, -operating.mass_kg * operating.gravity_m_s2,
                                                  operating.axial_load_n]))
    if operating.eccentric_load_n > 0.0:
        amplitude, speed = operating.eccentric_load_n, operating.shaft_speed_rad_s

        def eccentric(mbs_: exu.MainSystem, t: float, load: list[float]) -> list[float]:
            return [amplitude * math.cos(speed * t), amplitude * math.sin(speed * t), 0.0]

        mbs.AddLoad(items.LoadForceVector(markerNumber=ring_marker, loadVector=[0.0, 0.0, 0.0],
                                          loadVectorUserFunction=eccentric))
    for coordinate in damped:
        ring_coordinate = mbs.AddMarker(items.MarkerNodeCoordinate(nodeNumber=ring_node, coordinate=coordinate))
        mbs.AddObject(items.ObjectConnectorCoordinateSpringDamper(markerNumbers=[ground_coordinate, ring_coordinate],
                                                                  stiffness=0.0, damping=operating.damping_n_s_m))


def bearing_sensors(mbs: exu.MainSystem, ring_node: int, cage_node: int, inner_contacts: list[int],
                    ball_nodes: list[int], ball_force_sensor: int | None = None) -> dict[str, list[int]]:
    """The sensors every bearing records (stored internally): ring coordinates and their rates,
    the cage's rates, each ball's inner contact force (of its contact object; or, if given, one sensor of
    every ball's force magnitude, flagged by ``ball_force_magnitudes``) and each ball's position."""

    def node_sensor(node: int, output: exu.OutputVariableType) -> int:
        return mbs.AddSensor(items.SensorNode(nodeNumber=node, outputVariableType=output, storeInternal=True,
                                              writeToFile=False))

    return {
        "ring_position": [node_sensor(ring_node, exu.OutputVariableType.Coordinates)],
        "ring_velocity": [node_sensor(ring_node, exu.OutputVariableType.Coordinates_t)],
        "cage_velocity": [node_sensor(cage_node, exu.OutputVariableType.Coordinates_t)],
        "ball_force": [ball_force_sensor] if ball_force_sensor is not None else [
            mbs.AddSensor(items.SensorObject(objectNumber=contact, outputVariableType=exu.OutputVariableType.Force,
                                             storeInternal=True, writeToFile=False)) for contact in inner_contacts],
        "ball_force_magnitudes": [] if ball_force_sensor is None else [ball_force_sensor],
        "ball_position": [node_sensor(node, exu.OutputVariableType.Position) for node in ball_nodes],
    }


def ring_inertia_kg_m2(case: Case) -> float:
    """Polar inertia of the inner ring (kg m^2): the case's mass as a thick ring from the bore to the raceway."""
    geometry = case.geometry
    return 0.5 * case.operating.mass_kg * ((0.5 * geometry.bore_diameter_m) ** 2 + geometry.inner_raceway_radius_m ** 2)


def pitch_radius_m(case: Case) -> float:
    """Radius of the ball centres' circle (m): the inner raceway radius plus the ball radius."""
    return case.geometry.inner_raceway_radius_m + case.geometry.ball_radius_m


def hertz_torus_contact(mbs: exu.MainSystem, ball_marker: int, ring_marker: int, radius_m: float, major_m: float,
                        minor_m: float, constant: float, damping: float, friction: float, zone: float) -> int:
    """Hertz contact (exponent 1.5, constant N/m^1.5) of a ball inside a torus about z on ``ring_marker``."""
    data = mbs.AddNode(items.NodeGenericData(initialCoordinates=[0.0] * 4, numberOfDataCoordinates=4))
    return mbs.AddObject(items.ObjectContactSphereTorus(
        markerNumbers=[ball_marker, ring_marker], nodeNumber=data, sphereRadius=radius_m,
        torusMajorRadius=major_m, torusMinorRadius=minor_m, torusAxis=[0.0, 0.0, 1.0],
        contactStiffness=constant, contactStiffnessExponent=1.5, contactDamping=damping,
        dynamicFriction=friction, frictionProportionalZone=zone,
        visualization=items.VObjectContactSphereTorus(show=False)))


@dataclass(frozen=True)
class BallStart:
    """Ball j at t = 0: its pocket angle θ_j + ε_j (rad) and unit radial vector (cos, sin) there,
    its centre and velocity in the x-y plane (m, m/s; where its static load Q_j and contact angle α_j
    put it: its outer deflection (Q_j / K_o)^(2/3) beyond the groove radius from the outer groove's
    curvature centre along α_j, on the pitch circle moved out by that deflection at α_j = 0, rolling
    with the cage), its centre's axial offset (m, 0 without an axial load), its spin about z (rad/s,
    rolling on the fixed outer ring), mass (kg) and solid-sphere inertia (kg m^2)."""

    angle_rad: float
    radial: np.ndarray
    centre_m: np.ndarray
    velocity_m_s: np.ndarray
    spin_rad_s: float
    mass_kg: float
    inertia_kg_m2: float
    axial_m: float = 0.0


def start_contacts(case: Case, static: StaticEquilibrium) -> tuple[np.ndarray, np.ndarray]:
    """Every ball's start load Q_j (N) and contact angle α_j (rad): the combined radial and axial
    equilibrium's (``Case.load_state``) with an axial load, else the radial one's at α_j = 0."""
    if carries_axial_load(case):
        state = case.load_state
        return state.ball_load_n, state.contact_angle_rad
    return static.ball_load_n, np.zeros_like(static.ball_load_n)


@dataclass(frozen=True)
class Balls:
    """The balls' nodes and markers, and each ball's inner contact object (its force is recorded)."""

    nodes: list[int]
    markers: list[int]
    inner_contacts: list[int]


@dataclass(frozen=True)
class PocketStart:
    """The case's slip realisation for the pockets (None without slip) and the offsets ε_j(0) (rad)."""

    slip: PocketSlip | None
    offsets_rad: np.ndarray

    def moving(self, static: StaticEquilibrium, place: Callable[[Any, int, float], None]) -> SlippingPockets | None:
        """The pockets that follow ε_j(t) before every step (``place(mbs, ball, angle_rad)``), None without slip."""
        return None if self.slip is None else SlippingPockets(self.slip, static.ball_angle_rad, place, self.offsets_rad)


def pocket_start(case: Case, settings: MultibodySettings) -> PocketStart:
    """The pockets' slip (``multibody.slip``) and where they start."""
    slip = pocket_slip(case, settings.cage)
    return PocketStart(slip, np.zeros(case.geometry.ball_count) if slip is None else slip.offsets_at(0.0))


def add_balls(mbs: exu.MainSystem, case: Case, settings: MultibodySettings, start: SystemStart, ring_marker: int,
              offsets_rad: np.ndarray, add_body: Callable[[BallStart], tuple[int, int]]) -> Balls:
    """Every ball: its body and pocket joint (``add_body(ball) -> (node, marker)``, planar or spatial), its
    weight on -y and its inner Hertz contact (K_i, the clearance c = P_d / 2 + e enlarging every ball's gap;
    Exudyn's sphere-torus contact; with an axial load none: the caller adds ``multibody.inner_contact``)."""
    geometry, cage_speed = case.geometry, case.cage_speed_rad_s
    radius, pitch_radius = geometry.ball_radius_m, pitch_radius_m(case)
    mass = geometry.ball_mass_kg
    inner_groove, groove_gap = geometry.inner_groove_radius_m, geometry.outer_groove_radius_m - radius
    loads_n, contact_angles = start_contacts(case, start.static)
    axial = carries_axial_load(case)
    outer_deflection_m = hertz_deflection_m(loads_n, case.outer_constant_n_m15)  # Q = K_o δ_o^1.5
    nodes, markers, inner_contacts = [], [], []
    for angle, outer_deflection, alpha in zip(start.static.ball_angle_rad + offsets_rad, outer_deflection_m,
                                              contact_angles):
        radial = np.array([math.cos(angle), math.sin(angle)])
        tangent = np.array([-radial[1], radial[0]])
        cos_a = math.cos(alpha)
        centre = pitch_radius + groove_gap * (cos_a - 1.0) + outer_deflection * cos_a  # R_o - r_go + (r_go - r + δ_o) cos α
        node, marker = add_body(BallStart(angle, radial, centre * radial, cage_speed * pitch_radius * tangent,
                                          -cage_speed * pitch_radius / (radius * cos_a),  # rolling on the fixed outer ring
                                          mass, 0.4 * mass * radius ** 2,
                                          (groove_gap + outer_deflection) * math.sin(alpha)))
        mbs.AddLoad(items.LoadForceVector(markerNumber=marker, loadVector=[0.0, -mass * case.operating.gravity_m_s2, 0.0]))
        nodes.append(node)
        markers.append(marker)
        if axial or has_inner_defects(case) or has_ball_defects(case):  # the caller adds ``multibody.inner_contact``
            # (Exudyn's holds only in the plane; a notched inner ring's field contact, a ball's pit: issue 19)
            continue
        inner_contacts.append(hertz_torus_contact(
            mbs, marker, ring_marker, radius, geometry.inner_raceway_radius_m - case.radial_clearance_m + inner_groove,
            inner_groove, case.inner_constant_n_m15, settings.inner_damping_n_s_m, start.friction, settings.friction_zone_m_s))
    return Balls(nodes, markers, inner_contacts)


def add_outer_torus_contacts(mbs: exu.MainSystem, case: Case, settings: MultibodySettings, start: SystemStart,
                             ball_markers: list[int]) -> None:
    """The outer raceway as the healthy Hertz torus with K_o (``torus``, ``torus3d``), or, for the notched
    raceways with the free cage, a traction contact only.

    The notched contacts (polyline, sliced height field) have no rolling friction: the free cage's
    outer traction comes from a healthy torus contact of TRACTION_FRACTION x K_o with friction
    μ / fraction, i.e. μ times the healthy Hertz load, adding 0.1 % to the normal stiffness (so
    traction does not vanish inside a notch).
    """
    geometry, friction = case.geometry, start.friction
    major, minor = geometry.outer_raceway_radius_m - geometry.outer_groove_radius_m, geometry.outer_groove_radius_m
    if settings.outer in HEALTHY_OUTER:
        for marker in ball_markers:
            hertz_torus_contact(mbs, marker, start.ground_marker, geometry.ball_radius_m, major, minor,
                                case.outer_constant_n_m15, settings.inner_damping_n_s_m, friction, settings.friction_zone_m_s)
    elif friction > 0.0:
        for marker in ball_markers:
            hertz_torus_contact(mbs, marker, start.ground_marker, geometry.ball_radius_m, major, minor,
                                TRACTION_FRACTION * case.outer_constant_n_m15, 0.0, friction / TRACTION_FRACTION,
                                settings.friction_zone_m_s)
