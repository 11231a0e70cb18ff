"""The uniform triangle band of the outer raceway (issue 3)."""

import math

import numpy as np
import pytest

from cases import CaseError, builtin_case, span_rad
from meshes import REFERENCE_BALL_LOAD_N, outer_contact_semi_major_m, outer_raceway_band, outer_raceway_profile
from meshes.layout import bearing_layout

CASE = builtin_case("three-defects-13.33deg")
GEOMETRY = CASE.geometry
EDGE_M = 20e-6


@pytest.fixture(scope="module")
def band():
    return outer_raceway_band(GEOMETRY, CASE.defects)


def _radial_unit(points):
    return points[:, :2] / np.linalg.norm(points[:, :2], axis=1)[:, None]


def test_default_band_covers_the_contact_ellipse_at_the_reference_load(band):
    semi_major = outer_contact_semi_major_m(GEOMETRY, REFERENCE_BALL_LOAD_N)
    assert band.half_width_m == semi_major
    z = band.mesh.vertices[:, 2]
    assert z.min() == pytest.approx(-semi_major, rel=1e-12) and z.max() == pytest.approx(semi_major, rel=1e-12)
    # Hertz: a grows as Q^(1/3); at Stribeck's 4.37 F_r / Z for 100 N it is ~0.4 mm
    assert outer_contact_semi_major_m(GEOMETRY, 8 * REFERENCE_BALL_LOAD_N) == pytest.approx(2 * semi_major)
    assert 0.3e-3 < outer_contact_semi_major_m(GEOMETRY, 4.37 * 100 / 9) < 0.5e-3


def test_triangle_count_and_shape(band):
    quality = band.quality
    assert quality.count == len(band.mesh.faces) == 2 * (band.rows - 1) * band.columns
    assert 7.0e5 < quality.count < 8.5e5
    assert quality.min_angle_deg > 40.0
    assert quality.max_edge_ratio < 1.6
    assert quality.min_area_m2 > 0.4 * 0.5 * EDGE_M**2
    assert 0.9 * EDGE_M < quality.min_edge_m and quality.max_edge_m < 1.6 * EDGE_M


def test_a_band_of_0_16_mm_half_width_has_the_issues_2_4e5_triangles():
    count = outer_raceway_band(GEOMETRY, CASE.defects, half_width_m=0.16e-3).quality.count
    assert 2.2e5 < count < 2.9e5


def test_normals_point_toward_the_balls(band):
    mesh = band.mesh
    assert mesh.is_winding_consistent
    inward = -_radial_unit(mesh.triangles_center)
    facing = np.einsum("ij,ij->i", mesh.face_normals[:, :2], inward)
    on_raceway = np.abs(facing) > 0.5
    slope = math.sin(math.asin(band.half_width_m / GEOMETRY.outer_groove_radius_m))
    assert facing[on_raceway].min() > math.sqrt(1 - slope**2) - 1e-9  # groove tilt only
    # the rest are notch walls, facing into the notch's gap: +θ at the entry edge, -θ at the exit
    walls = ~on_raceway
    centres = mesh.triangles_center[walls]
    outward = _radial_unit(centres)
    theta_hat = np.column_stack((-outward[:, 1], outward[:, 0]))
    along = np.einsum("ij,ij->i", mesh.face_normals[walls, :2], theta_hat)
    angle = np.arctan2(centres[:, 1], centres[:, 0])
    from_centre = np.array([
        min((math.remainder(a - d.angle_rad, 2 * math.pi) for d in CASE.defects), key=abs) for a in angle
    ])
    assert (along * -np.sign(from_centre)).min() > 0.999
    assert walls.sum() == 3 * 2 * 2 * (band.rows - 1) * 5  # 3 notches, 2 walls, 5 segments of 0.1 mm


def test_the_band_is_close_to_the_ideal_torus(band):
    ring = bearing_layout(GEOMETRY).outer
    chord_bound = EDGE_M**2 / (8 * ring.groove_radius_m) + EDGE_M**2 / (8 * ring.raceway_radius_m)
    assert 0.0 < band.torus_deviation_max_m < 1.2 * chord_bound
    assert band.torus_deviation_rms_m <= band.torus_deviation_max_m


def test_notch_edges_are_mesh_lines(band):
    vertices, faces = band.mesh.vertices, band.mesh.faces
    angle = np.arctan2(vertices[:, 1], vertices[:, 0])
    for defect in CASE.defects:
        for edge in defect.angle_rad + np.array([-0.5, 0.5]) * span_rad(defect, GEOMETRY.outer_raceway_radius_m):
            offset = np.remainder(angle - edge + math.pi, 2 * math.pi) - math.pi
            on_line = np.abs(offset) < 1e-12
            assert on_line.sum() == band.rows * 6  # wall nodes 0, 20, ..., 100 µm in every row
            near = (np.abs(offset)[faces] < 0.01).all(axis=1)  # away from the wrap at ±π
            side = np.sign(np.where(on_line, 0.0, offset))[faces[near]]
            assert near.sum() > 1000
            assert not ((side.max(axis=1) > 0) & (side.min(axis=1) < 0)).any()  # nothing straddles it


def test_the_middle_row_is_the_profile(band):
    profile = outer_raceway_profile(GEOMETRY, CASE.defects, segment_m=EDGE_M)
    middle = band.mesh.vertices.reshape(band.rows, band.columns, 3)[band.rows // 2]
    assert np.abs(middle[:, 2]).max() < 1e-18
    assert np.abs(middle[:, :2] - profile.points_m).max() < 1e-15


def test_a_band_wider_than_the_groove_is_refused():
    with pytest.raises(CaseError, match="half_width_mm"):
        outer_raceway_band(GEOMETRY, CASE.defects, half_width_m=5e-3)
