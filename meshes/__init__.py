"""Bearing geometry as checked trimesh meshes, with a notched outer ring (issue 3).

Metres and radians inside, frame of ``cases``: z is the bearing axis, z = 0 the plane of the
ball centres, angles from +x, positive in the direction of cage rotation (counterclockwise
seen from +z). Imports only ``cases`` from this toolkit.
"""
