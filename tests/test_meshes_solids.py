"""The solid parts: checked solids of the right size, and bad input refused (issue 3)."""

import math

import numpy as np
import pytest
import trimesh
from scipy.integrate import quad

from cases import BearingGeometry, CaseError, Defect, builtin_case, span_rad
from meshes import (
    MeshError,
    build_bearing,
    build_outer_ring,
    outer_raceway_band,
    outer_raceway_profile,
    raceway_loop,
    section_loops,
)
from meshes.checks import checked_solid
from meshes.layout import bearing_layout

CASE = builtin_case("three-defects-13.33deg")
GEOMETRY = CASE.geometry


@pytest.fixture(scope="module")
def solids():
    return build_bearing(GEOMETRY, CASE.defects, CASE.simulation.first_ball_angle_rad)


def test_every_part_is_a_checked_solid(solids):
    for name, mesh in solids.parts().items():
        assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0, name


def test_ring_sizes_follow_the_geometry(solids):
    outer = np.linalg.norm(solids.outer_ring.vertices[:, :2], axis=1)
    assert outer.max() == pytest.approx(0.026, abs=1e-8)
    assert solids.outer_ring.bounds[:, 2] == pytest.approx([-0.0075, 0.0075], abs=1e-8)
    bore = np.linalg.norm(solids.inner_ring.vertices[:, :2], axis=1)
    assert bore.min() == pytest.approx(0.0125, abs=1e-8)
    loops = section_loops(solids.inner_ring)  # at z = 0: the bore and the groove bottom
    assert len(loops) == 2
    groove_bottom = max(np.linalg.norm(loop, axis=1).max() for loop in loops)
    assert groove_bottom == pytest.approx(GEOMETRY.inner_raceway_radius_m, abs=1e-8)
    outer_raceway = np.linalg.norm(raceway_loop(solids.outer_ring), axis=1)
    assert np.median(outer_raceway) == pytest.approx(GEOMETRY.outer_raceway_radius_m, abs=1e-8)


def _surface_radius(ring, z):
    """Radius of the outer ring's groove or land at height z."""
    if abs(z) >= ring.groove_half_width_m:
        return ring.land_radius_m
    return ring.groove_centre_radius_m + math.sqrt(ring.groove_radius_m**2 - z**2)


def test_notched_ring_loses_the_notch_volume(solids):
    """Each notch removes the sector between the surface and d' beyond it, across the width."""
    healthy = build_outer_ring(GEOMETRY, ())
    ring = bearing_layout(GEOMETRY).outer
    expected = 0.0
    for defect in CASE.defects:
        integrand = lambda z, d=defect.depth_m: _surface_radius(ring, z) * d + 0.5 * d**2  # noqa: E731
        breaks = [-ring.groove_half_width_m, ring.groove_half_width_m]
        area = quad(integrand, -ring.half_width_m, ring.half_width_m, points=breaks)[0]
        expected += span_rad(defect, ring.raceway_radius_m) * area
    assert healthy.volume - solids.outer_ring.volume == pytest.approx(expected, rel=0.02)


def test_balls_sit_on_the_pitch_circle_in_the_cage_pockets(solids):
    balls = solids.balls.split(only_watertight=True)
    assert len(balls) == GEOMETRY.ball_count
    centres = np.array([b.bounds.mean(axis=0) for b in balls])
    assert np.linalg.norm(centres[:, :2], axis=1) == pytest.approx(0.5 * GEOMETRY.pitch_diameter_m, abs=1e-6)
    angles = np.sort(np.degrees(np.arctan2(centres[:, 1], centres[:, 0])) % 360)
    assert angles == pytest.approx(np.arange(9) * 40.0, abs=1e-3)
    ball_volume = 4 / 3 * math.pi * GEOMETRY.ball_radius_m**3
    assert solids.balls.volume == pytest.approx(9 * ball_volume, rel=0.005)
    assert solids.cage.body_count == 1
    overlap = trimesh.boolean.intersection([solids.cage, solids.balls], engine="manifold")
    assert overlap.volume == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize(
    "defects, field, limit",
    [
        ((Defect(0.0, 0.2e-3, 2.6e-3),), "defects[0].depth_mm", "2.51"),
        (
            (Defect(0.0, 0.2e-3, 0.1e-3), Defect(math.radians(0.3), 0.2e-3, 0.1e-3)),
            "defects[1].angle_deg: 0.3 overlaps defects[0]",
            "0.4878",
        ),
        ((Defect(0.0, 15e-3, 0.1e-3),), "defects[0].width_mm", "7.94"),
    ],
    ids=["deeper-than-the-wall", "overlapping", "wider-than-the-ball-spacing"],
)
def test_bad_defects_are_refused_by_every_builder(defects, field, limit):
    for build in (build_outer_ring, outer_raceway_profile, outer_raceway_band, build_bearing):
        with pytest.raises(CaseError) as error:
            build(GEOMETRY, defects)
        assert field in str(error.value) and limit in str(error.value), build.__name__


def test_a_ring_too_narrow_for_its_groove_is_refused():
    """Refused where the geometry is made (cases), in the case file's key and unit."""
    with pytest.raises(CaseError, match=r"geometry.ring_width_mm: 5 is outside the allowed range \(6.58589, inf\)"):
        BearingGeometry(ball_count=9, ball_diameter_m=7.94e-3, pitch_diameter_m=39.04e-3, ring_width_m=5e-3)


def test_the_checker_refuses_an_open_mesh():
    open_box = trimesh.creation.box()
    open_box.update_faces(np.arange(len(open_box.faces)) != 0)
    with pytest.raises(MeshError, match="not watertight"):
        checked_solid(open_box, "box")
    inverted = trimesh.creation.box()
    inverted.invert()
    with pytest.raises(MeshError, match="volume"):
        checked_solid(inverted, "inverted box")
