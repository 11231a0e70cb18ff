"""Bearing geometry as checked trimesh meshes, with the outer ring's defects cut in (issues 3, 11).

Metres and radians inside, frame of ``cases``: z is the bearing axis, z = 0 the plane of the
ball centres, angles from +x, positive in the direction of cage rotation (counterclockwise
seen from +z). Imports only ``cases`` from this toolkit.
"""

from meshes.band import REFERENCE_BALL_LOAD_N, RacewayBand, outer_raceway_band, ring_rolling_surface
from meshes.checks import MeshError
from meshes.compare import distance_to_polyline, polyline_distance_m
from meshes.contact import outer_contact_semi_major_m
from meshes.export import export_bearing
from meshes.measure import (
    MeasuredDefect,
    MeasuredNotch,
    axial_extent_m,
    measure_defect,
    measure_mesh_notches,
    measure_profile_notches,
    meridian_section,
    notches_in_polyline,
    rolling_radius_m,
)
from meshes.profile import RacewayProfile, outer_raceway_profile
from meshes.quality import TriangleQuality
from meshes.sections import raceway_loop, section_loops
from meshes.solids import BearingSolids, build_bearing, build_outer_ring

__all__ = [
    "BearingSolids",
    "MeasuredDefect",
    "MeasuredNotch",
    "MeshError",
    "REFERENCE_BALL_LOAD_N",
    "RacewayBand",
    "RacewayProfile",
    "TriangleQuality",
    "axial_extent_m",
    "build_bearing",
    "build_outer_ring",
    "distance_to_polyline",
    "export_bearing",
    "measure_defect",
    "measure_mesh_notches",
    "measure_profile_notches",
    "meridian_section",
    "notches_in_polyline",
    "outer_contact_semi_major_m",
    "outer_raceway_band",
    "outer_raceway_profile",
    "polyline_distance_m",
    "raceway_loop",
    "ring_rolling_surface",
    "rolling_radius_m",
    "section_loops",
]
