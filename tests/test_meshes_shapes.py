"""Pits and partial-width notches in the outer-ring mesh (issue 11): cut with manifold3d, checked
watertight, and measured back from the mesh alone within the issue's tolerances (angle 0.02 deg;
extent along the raceway, across it and depth 2 %). The measurer takes from the specification only
where to look; the depth the mesh shows at any (angle, z) must be ``DefectShape.depth_at``."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from cases import CaseError, paper_6205
from cases.defects import Notch, Pit
from cases.toml_io import case_from_mapping
from meshes import (
    build_outer_ring,
    export_bearing,
    measure_defect,
    measure_profile_notches,
    meridian_section,
    outer_raceway_band,
    outer_raceway_profile,
    rolling_radius_m,
)

GEOMETRY = paper_6205().geometry
R_O = GEOMETRY.outer_raceway_radius_m
ANGLE_TOLERANCE_DEG = 0.02
SIZE_TOLERANCE = 0.02
REFERENCE_ANGLE_RAD = math.radians(300.0)  # free of every defect below
# the CWRU pits (0.007 in, 0.021 in, 0.011 in deep), one off-centre, and partial notches (one
# straddling 0 deg, one off-centre, one as wide as the groove), with a through notch beside them
DEFECTS = (
    Pit(math.radians(90.0), 0.1778e-3, 0.2794e-3),
    Pit(math.radians(200.0), 0.5334e-3, 0.2794e-3, axial_offset_m=-0.3e-3),
    Notch(math.radians(-0.1), 0.2e-3, 0.1e-3, axial_width_m=1.0e-3),
    Notch(math.radians(45.0), 0.3e-3, 0.2e-3, axial_width_m=2.0e-3, axial_offset_m=1.2e-3),
    Notch(math.radians(130.0), 0.2e-3, 0.1e-3, axial_width_m=2.0 * GEOMETRY.outer_groove_half_width_m),
    Notch(math.radians(250.0), 0.2e-3, 0.1e-3),
)


@pytest.fixture(scope="module")
def ring():
    return build_outer_ring(GEOMETRY, DEFECTS)


def test_the_ring_is_a_checked_solid_that_lost_each_defect_volume(ring):
    healthy = build_outer_ring(GEOMETRY, ())
    assert ring.is_watertight and ring.is_winding_consistent and ring.body_count == 1
    # footprint area x depth, to 3 %: the pits are 24-gons inscribed in their circles (-1.1 % area)
    # and every bottom follows the groove, whose radius falls off the centre plane
    expected = sum(
        (math.pi * d.radius_m**2 if isinstance(d, Pit) else d.width_m * d.axial_width_m) * d.depth_m
        for d in DEFECTS if not d.is_through
    )
    through = DEFECTS[-1]
    removed = healthy.volume - ring.volume - (healthy.volume - build_outer_ring(GEOMETRY, (through,)).volume)
    assert removed == pytest.approx(expected, rel=0.03)


@pytest.mark.parametrize("index", range(len(DEFECTS)))
def test_each_defect_is_measured_back_from_the_mesh(ring, index):
    defect = DEFECTS[index]
    measured = measure_defect(ring, defect, REFERENCE_ANGLE_RAD, index)
    assert abs(math.degrees(math.remainder(measured.angle_rad - defect.angle_rad, 2 * math.pi))) < ANGLE_TOLERANCE_DEG
    assert measured.along_m == pytest.approx(2.0 * defect.half_width_m, rel=SIZE_TOLERANCE)
    assert measured.depth_m == pytest.approx(defect.depth_m, rel=SIZE_TOLERANCE)
    if defect.is_through:
        assert measured.axial_extent_m is None  # the cut reaches both faces of the ring
        return
    low, high = measured.axial_extent_m
    spec_low, spec_high = defect.axial_extent_m
    assert high - low == pytest.approx(spec_high - spec_low, rel=SIZE_TOLERANCE)
    assert 0.5 * (low + high) == pytest.approx(defect.axial_offset_m, abs=SIZE_TOLERANCE * (spec_high - spec_low))


def test_the_mesh_shows_depth_at_everywhere_off_the_walls(ring):
    """Meridian sections through and beside each pit and partial notch: the rolling surface lies
    depth_at(θ, z) outside the defect-free meridian, to 1.5 µm (facet sag of the 1 µm chord
    tolerance), except within 5 µm of a wall."""
    reference = meridian_section(ring, REFERENCE_ANGLE_RAD)
    checked = 0
    for defect in DEFECTS[:4]:
        half = defect.half_span_rad(R_O)
        for fraction in (-0.8, -0.3, 0.0, 0.5, 0.9, 1.3):
            angle = defect.angle_rad + fraction * half
            low, high = defect.axial_extent_m
            z = np.linspace(low - 0.5 * (high - low), high + 0.5 * (high - low), 301)
            excess = rolling_radius_m(meridian_section(ring, angle), z) - rolling_radius_m(reference, z)
            expected = defect.depth_at(np.full(z.shape, angle), z, R_O)
            near_wall = (np.abs(defect.depth_at(np.full(z.shape, angle), z + 5e-6, R_O) - expected) > 0) | (
                np.abs(defect.depth_at(np.full(z.shape, angle), z - 5e-6, R_O) - expected) > 0)
            t = R_O * math.sin(fraction * half)
            if isinstance(defect, Pit):  # within 5 µm of the circular wall in t as well
                near_wall |= np.abs(np.hypot(t, z - defect.axial_offset_m) - defect.radius_m) < 5e-6
            else:
                near_wall |= abs(abs(t) - defect.half_width_m) < 5e-6
            assert np.abs(excess - expected)[~near_wall].max() < 1.5e-6, (defect.label(), fraction)
            checked += int((~near_wall).sum())
    assert checked > 5000


def test_the_profile_holds_the_section_of_each_defect_at_z_0():
    """The z = 0 polyline: a centred pit as its diameter, a partial notch away from z = 0 absent."""
    defects = (DEFECTS[0], DEFECTS[2], DEFECTS[3])
    found = measure_profile_notches(outer_raceway_profile(GEOMETRY, defects, 2.5e-6))
    assert len(found) == 2
    pit, notch = sorted(found, key=lambda n: abs(math.remainder(n.angle_rad - DEFECTS[0].angle_rad, 2 * math.pi)))
    assert pit.width_m == pytest.approx(DEFECTS[0].diameter_m, rel=1e-6)  # the profile's walls are radial
    assert notch.width_m == pytest.approx(DEFECTS[2].width_m, rel=1e-6)


def test_the_band_refuses_what_its_rows_cannot_hold():
    with pytest.raises(CaseError, match=r"^defects\[0\].shape: 'pit' is not a through-width notch; the triangle band"):
        outer_raceway_band(GEOMETRY, DEFECTS[:1], half_width_m=0.1e-3)


def test_export_pictures_and_measures_every_shape(tmp_path):
    document = {
        "name": "cwru-like", "base": "paper-6205",
        "defects": [
            {"shape": "pit", "angle_deg": 90.0, "diameter_mm": 0.5334, "depth_mm": 0.2794},
            {"angle_deg": 200.0, "width_mm": 0.2, "depth_mm": 0.1, "axial_width_mm": 1.0, "axial_offset_mm": 0.5},
            {"angle_deg": 0.0, "width_mm": 0.2, "depth_mm": 0.1},
        ],
    }
    names = sorted(p.name for p in export_bearing(case_from_mapping(document), tmp_path))
    assert names == ["balls.stl", "bearing.glb", "bearing.png", "cage.stl", "inner_ring.stl", "notch_2.png",
                     "notch_3.png", "notches.json", "outer_ring.stl", "pit_1.png"]
    assert (tmp_path / "pit_1.png").stat().st_size > 20_000
    rows = json.loads((tmp_path / "notches.json").read_text())["notches"]
    assert [row["spec"] for row in rows] == [{"shape": "notch", **d} if "shape" not in d else d for d in document["defects"]]
    pit, partial, through = (row["measured"] for row in rows)
    assert pit["diameter_mm"] == pytest.approx(0.5334, rel=SIZE_TOLERANCE)
    assert pit["axial_width_mm"] == pytest.approx(0.5334, rel=SIZE_TOLERANCE)
    assert partial["axial_width_mm"] == pytest.approx(1.0, rel=SIZE_TOLERANCE)
    assert partial["axial_offset_mm"] == pytest.approx(0.5, abs=0.02)
    assert "axial_width_mm" not in through
    for row in rows:
        assert row["measured"]["depth_mm"] == pytest.approx(row["spec"]["depth_mm"], rel=SIZE_TOLERANCE)
        assert abs(math.remainder(row["measured"]["angle_deg"] - row["spec"]["angle_deg"], 360.0)) < ANGLE_TOLERANCE_DEG


def test_the_rolling_surface_holds_every_shape_for_readers_of_the_band_width():
    """``ring_rolling_surface``: the ring's surface within ±h of z = 0 with the pits cut in, open,
    facing the balls, and showing depth_at through the pit's centre."""
    from meshes import ring_rolling_surface

    h = 0.3e-3
    pit = DEFECTS[0]
    surface = ring_rolling_surface(GEOMETRY, (pit, DEFECTS[-1]), half_width_m=h)
    assert np.abs(surface.vertices[:, 2]).max() == pytest.approx(h, abs=1e-10)
    centres = surface.triangles_center
    radial = centres[:, :2] / np.linalg.norm(centres[:, :2], axis=1)[:, None]
    facing = np.einsum("ij,ij->i", surface.face_normals[:, :2], radial)
    assert np.all((facing < -0.5) | (np.abs(facing) < 0.05))  # toward the axis, or a wall
    z = np.linspace(-0.2e-3, 0.2e-3, 81)
    excess = rolling_radius_m(meridian_section(surface, pit.angle_rad), z) - rolling_radius_m(
        meridian_section(surface, REFERENCE_ANGLE_RAD), z)
    expected = pit.depth_at(np.full(z.shape, pit.angle_rad), z, R_O)
    off_wall = np.abs(np.abs(z) - pit.radius_m) > 5e-6
    assert np.abs(excess - expected)[off_wall].max() < 1.5e-6
