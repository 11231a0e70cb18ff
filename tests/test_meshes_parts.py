"""meshes: the inner ring and a ball with their defects cut in (issue 19), checked watertight and
measured back against closed forms, like the outer ring's (tests/test_meshes_shapes.py,
tests/test_meshes_solids.py). CI, about 12 s in all (each part a few hundred ms to build, the export 4.8 s)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy.integrate import quad

from cases import builtin_case, paper_6205
from cases.defect_shape import ball_defect_direction
from cases.defects import Notch, Pit
from meshes.checks import MeshError
from meshes.export import export_bearing
from meshes.layout import bearing_layout
from meshes.measure import measure_part_defect
from meshes.solids import build_ball, build_bearing, build_inner_ring, build_outer_ring

GEOMETRY = paper_6205().geometry
INNER = bearing_layout(GEOMETRY).inner
R_B = GEOMETRY.ball_radius_m
# the CWRU pits (0.007 in, 0.021 in, 0.011 in deep; one off-centre), a partial and a through notch
INNER_DEFECTS = (
    Pit(0.0, 0.1778e-3, 0.2794e-3, part="inner"),
    Pit(math.radians(200.0), 0.5334e-3, 0.2794e-3, axial_offset_m=-0.3e-3, part="inner"),
    Notch(math.radians(100.0), 0.3e-3, 0.2e-3, axial_width_m=2.0e-3, axial_offset_m=1.0e-3, part="inner"),
    Notch(math.radians(30.0), 0.2e-3, 0.1e-3, part="inner"),
)
BALL_DEFECTS = (
    Pit(0.0, 0.1778e-3, 0.2794e-3, part="ball", ball_index=1),
    Pit(1.0, 0.5334e-3, 0.2794e-3, part="ball", ball_index=1, polar_angle_rad=1.0),
)


def _inner_surface_radius_m(z: float) -> float:
    """The healthy inner ring's rolling surface at z: the groove arc, then the lands."""
    if abs(z) < INNER.groove_half_width_m:
        return INNER.groove_centre_radius_m - math.sqrt(INNER.groove_radius_m**2 - z**2)
    return INNER.land_radius_m


def _inner_closed_form_m3(defect) -> float:
    """Volume between the surface and d' inside it: a pit's disc (or a partial notch's rectangle) times d'
    (the surface's curvature across a 0.53 mm pit moves it < 0.3 %), a through notch's sector
    Δθ ∫ (r(z) d' - d'^2 / 2) dz over the ring width."""
    if isinstance(defect, Pit):
        return math.pi * defect.radius_m**2 * defect.depth_m
    if not defect.is_through:
        return defect.width_m * defect.axial_width_m * defect.depth_m
    d = defect.depth_m
    area = quad(lambda z: _inner_surface_radius_m(z) * d - 0.5 * d**2, -INNER.half_width_m, INNER.half_width_m,
                points=[-INNER.groove_half_width_m, INNER.groove_half_width_m])[0]
    entry, exit_ = defect.edges_rad(GEOMETRY.inner_raceway_radius_m)
    return (exit_ - entry) * area


def _ball_closed_form_m3(pit: Pit) -> float:
    """A cylinder of radius r along the ball's radius between the spheres r_b - d' and r_b:
    (2π/3) [(R³ - (R² - r²)^1.5) - (R'³ - (R'² - r²)^1.5)]."""
    outer, inner, r = R_B, R_B - pit.depth_m, pit.radius_m
    return 2.0 * math.pi / 3.0 * ((outer**3 - (outer**2 - r**2) ** 1.5) - (inner**3 - (inner**2 - r**2) ** 1.5))


def _first_hit_along(mesh, direction: np.ndarray) -> float:
    """Distance from the origin of the outermost point where the line through it along ``direction``
    meets the mesh (Möller-Trumbore over every triangle)."""
    a, b, c = (mesh.triangles[:, k] for k in range(3))
    edge_1, edge_2 = b - a, c - a
    p = np.cross(direction, edge_2)
    det = np.einsum("ij,ij->i", edge_1, p)
    ok = np.abs(det) > 1e-30
    s = -a[ok]
    u = np.einsum("ij,ij->i", s, p[ok]) / det[ok]
    q = np.cross(s, edge_1[ok])
    v = (q @ direction) / det[ok]
    t = np.einsum("ij,ij->i", edge_2[ok], q) / det[ok]
    hit = (u >= 0.0) & (v >= 0.0) & (u + v <= 1.0) & (t > 0.0)
    return float(t[hit].max())


@pytest.fixture(scope="module")
def healthy_inner():
    return build_inner_ring(GEOMETRY)


@pytest.mark.parametrize("index", range(len(INNER_DEFECTS)))
def test_each_inner_defect_is_cut_watertight_and_removes_its_closed_form_volume(healthy_inner, index):
    defect = INNER_DEFECTS[index]
    ring = build_inner_ring(GEOMETRY, (defect,))
    assert ring.is_watertight and ring.is_winding_consistent and ring.body_count == 1
    removed = healthy_inner.volume - ring.volume
    # measured: +1.5 % (0.1778 mm pit), -0.17 % (0.5334 mm pit), +0.38 % (partial notch), -0.51 % (through
    # notch); 3 %, the outer ring's pit tolerance (tests/test_meshes_shapes.py). The pits' cutters are inscribed
    # polygons (24 and 40 sides: -1.1 % and -0.4 % of the area), so the small pit removes about 2.6 % more than
    # its polygon: a constant 2.3e-13 m³ that the outer ring's 0.1778 mm pit shows too (+9.5 % at 0.1 mm
    # depth, +3.4 % at 0.2794 mm) (not explained yet: reported)
    assert removed == pytest.approx(_inner_closed_form_m3(defect), rel=0.03)


def test_all_inner_defects_together_remove_the_sum_of_their_volumes(healthy_inner):
    ring = build_inner_ring(GEOMETRY, INNER_DEFECTS)
    assert ring.is_watertight and ring.body_count == 1
    assert healthy_inner.volume - ring.volume == pytest.approx(sum(map(_inner_closed_form_m3, INNER_DEFECTS)), rel=0.03)


@pytest.mark.parametrize("index", range(len(BALL_DEFECTS)))
def test_a_ball_pit_is_cut_watertight_where_its_frame_puts_it_and_removes_its_closed_form_volume(index):
    pit = BALL_DEFECTS[index]
    healthy, ball = build_ball(GEOMETRY), build_ball(GEOMETRY, (pit,), ball_angle_rad=0.3)
    assert ball.is_watertight and ball.is_winding_consistent and ball.body_count == 1
    # measured -2.2 % (0.1778 mm) and -1.2 % (0.5334 mm); the cutter's inscribed polygon accounts for -1.1 %
    # and -0.4 %, the icosphere's facets (2.4 µm sag over the footprint) for most of the rest: 3 %, as above
    assert healthy.volume - ball.volume == pytest.approx(_ball_closed_form_m3(pit), rel=0.03)
    # the pit's bottom: a ray from outside along the pit's axis meets the ball at r_b - d' from its centre
    direction = ball_defect_direction(pit, 0.3)
    assert _first_hit_along(ball, direction) == pytest.approx(R_B - pit.depth_m, abs=1e-6)  # core facets: sag 0.6 µm


def test_the_ball_frame_at_t0():
    """ψ from e_r towards e_θ at the ball's angle, φ from +z: ψ = 0, φ = 90 deg faces the outer race."""
    pit = BALL_DEFECTS[0]
    assert ball_defect_direction(pit, math.pi / 2) == pytest.approx([0.0, 1.0, 0.0], abs=1e-15)
    tilted = Pit(math.pi / 2, 2e-4, 1e-4, part="ball", ball_index=1, polar_angle_rad=0.25 * math.pi)
    assert ball_defect_direction(tilted, 0.0) == pytest.approx([0.0, math.sqrt(0.5), math.sqrt(0.5)], abs=1e-15)


def test_the_bearing_puts_each_defect_on_its_part_and_a_builder_refuses_another_part():
    defects = (Pit(0.0, 0.1778e-3, 0.2794e-3), INNER_DEFECTS[0], Pit(0.0, 0.5334e-3, 0.2794e-3, part="ball", ball_index=3))
    solids = build_bearing(GEOMETRY, defects)
    plain = build_bearing(GEOMETRY, ())
    for name in ("outer_ring", "inner_ring", "balls"):
        assert solids.parts()[name].volume < plain.parts()[name].volume, name
        assert solids.parts()[name].is_watertight, name
    assert solids.balls.body_count == GEOMETRY.ball_count
    # only ball 3 lost material: the cut vertices sit near ball 3's centre
    changed = solids.balls.vertices[~np.isin(solids.balls.vertices.round(12), plain.balls.vertices.round(12)).all(axis=1)]
    centre_3 = 0.5 * GEOMETRY.pitch_diameter_m * np.array([math.cos(4 * math.pi / 9), math.sin(4 * math.pi / 9), 0.0])
    assert np.linalg.norm(changed - centre_3, axis=1).max() < R_B * 1.0001
    with pytest.raises(MeshError, match=r"defects\[0\]: the outer ring holds outer defects only, got one on part 'inner'"):
        build_outer_ring(GEOMETRY, INNER_DEFECTS[:1])
    with pytest.raises(MeshError, match=r"defects\[0\]: the inner ring holds inner defects only"):
        build_inner_ring(GEOMETRY, defects[:1])


SIZE_TOLERANCE = 0.01  # measured below at most 0.32 % and 0.37 % (2.7 x margin: facet sag varies with the defect)


@pytest.mark.parametrize("defect", INNER_DEFECTS + BALL_DEFECTS, ids=lambda d: d.label())
def test_each_defect_is_measured_back_from_its_part_alone(defect):
    """Extent along the section and depth within 2 %, centre within 1 µm of where the spec puts it.

    Measured (extent, depth): inner pits -1.6e-7 and -4.6e-7, +0.05 % and +0.22 %; inner partial notch
    +0.15 %, +0.08 %; inner through notch -0.32 % (its radial walls are 0.2 mm apart at R_i, 0.32 % closer
    at half depth) and -3.5e-6; ball pits -4.0e-7 and -0.20 %, +0.37 % and +0.27 % (the healthy reference
    is the outermost point: the facets' sag below it adds to the depth); centres within 2e-10 m."""
    if defect.part == "inner":
        measured = measure_part_defect(build_inner_ring(GEOMETRY, (defect,)), defect, GEOMETRY)
    else:
        measured = measure_part_defect(build_ball(GEOMETRY, (defect,), 0.3), defect, GEOMETRY, 0.3)
    assert measured.along_m == pytest.approx(2.0 * defect.half_width_m, rel=SIZE_TOLERANCE)
    assert measured.depth_m == pytest.approx(defect.depth_m, rel=SIZE_TOLERANCE)
    assert abs(measured.offset_m) < 1e-9  # measured at most 1.7e-10 m (6 x margin)


def test_the_mesh_command_pictures_and_measures_a_defect_on_every_part(tmp_path):
    """``export_bearing`` (the ``mesh`` command): one picture per defect and every defect measured from its
    own part in notches.json, within the same 2 % (4.8 s measured)."""
    case = builtin_case("healthy").with_defects(
        (Pit(0.5, 0.1778e-3, 0.2794e-3), INNER_DEFECTS[1], Pit(0.2, 0.5334e-3, 0.2794e-3, part="ball", ball_index=3)))
    written = {path.name for path in export_bearing(case, tmp_path)}
    assert {"pit_1.png", "pit_2.png", "pit_3.png", "notches.json", "inner_ring.stl", "balls.stl"} <= written
    rows = json.loads((tmp_path / "notches.json").read_text())["notches"]
    assert [row["spec"].get("part", "outer") for row in rows] == ["outer", "inner", "ball"]
    for row, defect in zip(rows, case.defects):
        assert row["measured"]["diameter_mm"] == pytest.approx(defect.diameter_m * 1e3, rel=SIZE_TOLERANCE)
        assert row["measured"]["depth_mm"] == pytest.approx(defect.depth_m * 1e3, rel=SIZE_TOLERANCE)
