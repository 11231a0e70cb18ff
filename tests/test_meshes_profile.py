"""The exact raceway profile, and its agreement with a plane section of the notched ring (issue 3)."""

import math

import numpy as np
import pytest

from cases import Defect, builtin_case, span_rad
from meshes import build_outer_ring, distance_to_polyline, outer_raceway_profile, polyline_distance_m, raceway_loop

CASE = builtin_case("three-defects-13.33deg")
GEOMETRY = CASE.geometry
R_O = GEOMETRY.outer_raceway_radius_m
AGREEMENT_M = 0.1e-6


@pytest.fixture(scope="module")
def profile():
    return outer_raceway_profile(GEOMETRY, CASE.defects)


def test_segments_are_uniform(profile):
    lengths = profile.segment_lengths_m
    assert np.abs(lengths / profile.segment_m - 1.0).max() < 0.01
    assert len(profile.points_m) == pytest.approx(2 * math.pi * R_O / 10e-6 + 3 * 2 * 10, rel=0.01)


def test_notch_edges_and_corners_are_exact_nodes(profile):
    for row, index in zip(profile.notch_corners, profile.defect_indices):
        defect = CASE.defects[index]
        half = 0.5 * span_rad(defect, R_O)
        corners = profile.points_m[row]
        angles = np.arctan2(corners[:, 1], corners[:, 0])
        expected = defect.angle_rad + np.array([-half, -half, half, half])
        assert np.allclose(np.remainder(angles - expected + math.pi, 2 * math.pi) - math.pi, 0.0, atol=1e-12)
        radii = np.linalg.norm(corners, axis=1)
        assert np.allclose(radii, R_O + np.array([0, 1, 1, 0]) * defect.depth_m, rtol=0, atol=1e-12)
        chord = np.linalg.norm(corners[3] - corners[0])
        assert chord == pytest.approx(defect.width_m, rel=1e-12)


def test_a_notch_is_a_cut_with_radial_walls_and_a_bottom_at_full_depth(profile):
    radii = np.linalg.norm(profile.points_m, axis=1)
    for row, index in zip(profile.notch_corners, profile.defect_indices):
        depth = CASE.defects[index].depth_m
        wall = profile.points_m[row[0] : row[1] + 1]
        cross = wall[0, 0] * wall[:, 1] - wall[0, 1] * wall[:, 0]
        assert np.allclose(cross, 0.0, atol=1e-15)  # radial: every wall node on one ray from the axis
        assert np.allclose(radii[row[1] : row[2] + 1], R_O + depth, atol=1e-12)
    outside = np.ones(len(radii), bool)
    for row in profile.notch_corners:
        outside[row[0] + 1 : row[3]] = False
    assert np.allclose(radii[outside], R_O, rtol=0, atol=1e-12)


def test_the_profile_runs_counterclockwise_without_folding_back(profile):
    angles = np.unwrap(np.arctan2(profile.points_m[:, 1], profile.points_m[:, 0]))
    steps = np.diff(angles)
    assert steps.min() >= -1e-15  # wall nodes share an angle; nothing goes backwards
    closing = angles[0] + 2 * math.pi - angles[-1]
    assert 0.0 < closing < 1.01 * profile.segment_m / R_O  # one segment closes the turn


def test_a_notch_straddling_zero_is_one_notch():
    profile = outer_raceway_profile(GEOMETRY, (Defect(math.radians(359.9), 0.2e-3, 0.1e-3),))
    assert profile.notch_corners.shape == (1, 4)
    corners = profile.points_m[profile.notch_corners[0]]
    angles = np.degrees(np.arctan2(corners[:, 1], corners[:, 0]))
    assert angles[0] < 0.0 < angles[3]


def test_sections_of_the_default_ring_lie_on_the_profile(profile):
    """Default facets (1 µm chord tolerance): every section vertex is on the profile within 0.1 µm,
    the notch corners coincide, and the profile is off the section only by the facets' chords."""
    loop = raceway_loop(build_outer_ring(GEOMETRY, CASE.defects))
    assert distance_to_polyline(loop, profile.points_m).max() <= AGREEMENT_M
    corners = profile.points_m[profile.notch_corners.ravel()]
    assert np.linalg.norm(loop[None, :, :] - corners[:, None, :], axis=2).min(axis=1).max() <= AGREEMENT_M
    assert distance_to_polyline(profile.points_m, loop).max() <= 1e-6 + AGREEMENT_M


def test_a_finely_faceted_ring_and_the_profile_agree_within_0_1_um(profile):
    """Facets fine enough (0.08 µm chords) that the section itself is within 0.1 µm of the circle:
    the symmetric distance between section and profile is then below 0.1 µm everywhere."""
    ring = build_outer_ring(GEOMETRY, CASE.defects, chord_tolerance_m=0.08e-6)
    assert polyline_distance_m(raceway_loop(ring), profile.points_m) <= AGREEMENT_M
