"""Parts of the Exudyn system that the planar and the spatial bearing share: the empty system on
the healthy static estimate, and the inner ring's loads and damping (frame of ``cases``, SI)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from cases import Case, CaseError
from cases.static import StaticEquilibrium, static_equilibrium
from multibody.engine import exudyn as exu
from multibody.engine import items
from multibody.settings import HEALTHY_OUTER, OUTER_CHOICES, MultibodySettings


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


def load_and_damp_ring(mbs: exu.MainSystem, case: Case, ring_node: int, ring_marker: int, ground_coordinate: int) -> None:
    """The radial load along +x and gravity on -y, the eccentric load turning with the shaft
    (eq. 15), and the case's damping to ground on the ring's x and y."""
    operating = case.operating
    mbs.AddLoad(items.LoadForceVector(markerNumber=ring_marker,
                                      loadVector=[operating.radial_load_n, -operating.mass_kg * operating.gravity_m_s2, 0.0]))
    if operating.eccentric_load_n > 0.0:
        amplitude, speed = operating.eccentric_load_n, operating.shaft_speed_rad_s

        def eccentric(mbs_: exu.MainSystem, t: float, load: list[float]) -> list[float]:
            return [amplitude * math.cos(speed * t), amplitude * math.sin(speed * t), 0.0]

        mbs.AddLoad(items.LoadForceVector(markerNumber=ring_marker, loadVector=[0.0, 0.0, 0.0],
                                          loadVectorUserFunction=eccentric))
    for coordinate in (0, 1):
        ring_coordinate = mbs.AddMarker(items.MarkerNodeCoordinate(nodeNumber=ring_node, coordinate=coordinate))
        mbs.AddObject(items.ObjectConnectorCoordinateSpringDamper(markerNumbers=[ground_coordinate, ring_coordinate],
                                                                  stiffness=0.0, damping=operating.damping_n_s_m))


def bearing_sensors(mbs: exu.MainSystem, ring_node: int, cage_node: int, inner_contacts: list[int],
                    ball_nodes: list[int]) -> dict[str, list[int]]:
    """The sensors every bearing records (stored internally): ring coordinates and their rates,
    the cage's rates, each ball's inner contact force and each ball's position."""

    def node_sensor(node: int, output: exu.OutputVariableType) -> int:
        return mbs.AddSensor(items.SensorNode(nodeNumber=node, outputVariableType=output, storeInternal=True,
                                              writeToFile=False))

    return {
        "ring_position": [node_sensor(ring_node, exu.OutputVariableType.Coordinates)],
        "ring_velocity": [node_sensor(ring_node, exu.OutputVariableType.Coordinates_t)],
        "cage_velocity": [node_sensor(cage_node, exu.OutputVariableType.Coordinates_t)],
        "ball_force": [mbs.AddSensor(items.SensorObject(objectNumber=contact, outputVariableType=exu.OutputVariableType.Force,
                                                         storeInternal=True, writeToFile=False))
                       for contact in inner_contacts],
        "ball_position": [node_sensor(node, exu.OutputVariableType.Position) for node in ball_nodes],
    }
