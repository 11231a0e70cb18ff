"""Notches measured back from the meshes and the profile match their specification (issue 3)."""

import math

import numpy as np
import pytest

from cases import Defect, paper_6205
from meshes import (
    build_outer_ring,
    measure_mesh_notches,
    measure_profile_notches,
    notches_in_polyline,
    outer_raceway_band,
    outer_raceway_profile,
)

GEOMETRY = paper_6205().geometry
WIDTH_TOLERANCE = 0.02
DEPTH_TOLERANCE = 0.02
ANGLE_TOLERANCE_DEG = 0.02
BAND_HALF_WIDTH_M = 0.1e-3  # narrow band: the notch section at z = 0 is what is measured here


def _defects(*specs: tuple[float, float, float]) -> tuple[Defect, ...]:
    """(angle deg, width mm, depth mm) -> Defects."""
    return tuple(Defect(math.radians(a), w * 1e-3, d * 1e-3) for a, w, d in specs)


DEFECT_SETS = {
    "one-straddling-0": _defects((-0.1, 0.2, 0.1)),
    "two-one-at-359.9": _defects((359.9, 0.2, 0.1), (20.0, 0.3, 0.05)),
    "three-paper": _defects((0.0, 0.2, 0.1), (40.0 / 3.0, 0.2, 0.1), (80.0 / 3.0, 0.2, 0.1)),
    "five-mixed": _defects(
        (-0.1, 0.1, 0.02), (72.0, 0.2, 0.1), (144.5, 0.35, 0.3), (210.0, 0.5, 0.5), (300.0, 0.45, 1.0)
    ),
}


def _sources(defects):
    ring = build_outer_ring(GEOMETRY, defects)
    band = outer_raceway_band(GEOMETRY, defects, half_width_m=BAND_HALF_WIDTH_M)
    return {
        "ring section": measure_mesh_notches(ring),
        "band section": measure_mesh_notches(band.mesh),
        "profile": measure_profile_notches(outer_raceway_profile(GEOMETRY, defects)),
    }


@pytest.fixture(scope="module", params=sorted(DEFECT_SETS))
def measured(request):
    defects = DEFECT_SETS[request.param]
    return defects, _sources(defects)


def _nearest(notches, defect):
    return min(notches, key=lambda n: abs(math.remainder(n.angle_rad - defect.angle_rad, 2 * math.pi)))


def test_each_source_finds_every_notch_once(measured):
    defects, sources = measured
    for name, notches in sources.items():
        assert len(notches) == len(defects), name


def test_measured_notches_match_the_specification(measured):
    defects, sources = measured
    for name, notches in sources.items():
        for index, defect in enumerate(defects):
            found = _nearest(notches, defect)
            angle_error = abs(math.degrees(math.remainder(found.angle_rad - defect.angle_rad, 2 * math.pi)))
            assert angle_error <= ANGLE_TOLERANCE_DEG, (name, index, found)
            assert found.width_m == pytest.approx(defect.width_m, rel=WIDTH_TOLERANCE), (name, index)
            assert found.depth_m == pytest.approx(defect.depth_m, rel=DEPTH_TOLERANCE), (name, index)


def test_a_ring_without_defects_has_no_notch():
    sources = _sources(())
    assert sources == {"ring section": [], "band section": [], "profile": []}


def test_the_notch_runs_across_the_whole_raceway_and_lands():
    """Sections off the ball-centre plane, up to the ring's faces, show the same notch."""
    defects = DEFECT_SETS["three-paper"]
    ring = build_outer_ring(GEOMETRY, defects)
    half_width = 0.5 * GEOMETRY.ring_width_m
    for z in (-1e-3, 0.5e-3, 2.5e-3, half_width - 0.1e-3, -(half_width - 0.1e-3)):
        notches = measure_mesh_notches(ring, z_m=z)
        assert len(notches) == 3, z
        for defect in defects:
            found = _nearest(notches, defect)
            assert found.depth_m == pytest.approx(defect.depth_m, rel=DEPTH_TOLERANCE), z
            # radial walls: the chord shrinks with the local raceway radius, < 7 % at the lands
            assert 0.93 * defect.width_m < found.width_m <= defect.width_m * (1 + 1e-6), z


def test_the_measurer_reads_a_hand_made_polyline():
    """Independent of the builders: a circle with one dent drawn by hand."""
    radius, depth, half = 0.02, 50e-6, math.radians(0.3)
    theta = np.linspace(half, 2 * math.pi - half, 20000)
    arc = np.column_stack((np.cos(theta), np.sin(theta))) * radius
    bottom = np.array([[math.cos(a), math.sin(a)] for a in (-half, half)]) * (radius + depth)
    points = np.concatenate((arc, bottom))  # the arc ends at -half, the dent's entry edge
    notches = notches_in_polyline(points)
    assert len(notches) == 1
    assert notches[0].angle_rad == pytest.approx(0.0, abs=1e-9)
    assert notches[0].width_m == pytest.approx(2 * radius * math.sin(half), rel=1e-4)
    assert notches[0].depth_m == pytest.approx(depth, rel=1e-9)
