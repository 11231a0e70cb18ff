"""meshes.heightfield: the notched ring as a deviation from the nominal groove torus, read off the
mesh by ray casting. References: the case's own notch geometry (edges at θ_s ± arcsin(b_c / R_o),
bottom d' outward), exact ray-plane distances, and the healthy torus (d = 0)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from cases import CaseError, builtin_case
from cases.static import static_equilibrium
from meshes.contact import outer_contact_semi_major_m
from meshes.heightfield import (
    LOAD_MARGIN,
    HeightFieldSettings,
    field_half_width_m,
    height_field_key,
    rigid_half_width_across_m,
    ring_height_field,
)
from meshes.heightfield_interp import mean_overlap_m
from meshes.raycast import NO_HIT, cast_from_groove_centre


@pytest.fixture(scope="module")
def two_notches(tmp_path_factory):
    case = builtin_case("two-defects-20deg")
    return case, ring_height_field(case, cache_dir=tmp_path_factory.mktemp("hf"))


def test_ray_distances_to_a_plane_are_exact():
    """A square at x = R_c + 1 mm, normal +x: the ray at θ = 0, ψ meets it at 1 mm / cos ψ."""
    centre = 0.02
    x = centre + 1e-3
    vertices = np.array([[x, -1e-3, -1e-3], [x, 1e-3, -1e-3], [x, 1e-3, 1e-3], [x, -1e-3, 1e-3]])
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    across = np.array([-0.3, 0.0, 0.2, 0.9])
    distance = cast_from_groove_centre(vertices, faces, centre, np.array([0.0, 1.0]), across, 0.01, 0.01)
    np.testing.assert_allclose(distance[:3, 0], 1e-3 / np.cos(across[:3]), rtol=1e-12)
    assert distance[3, 0] == NO_HIT  # misses the square (z = 1 mm tan 0.9 > 1 mm)
    assert np.all(distance[:, 1] == NO_HIT)  # θ = 1 rad: nothing there


def test_healthy_ring_is_the_nominal_torus():
    case = builtin_case("healthy")
    field = ring_height_field(case, use_cache=False)
    assert np.all(field.grid_m == 0.0)
    assert field.facet_tolerance_m < 30e-9  # 2 x the 20 um band's chord sag
    geometry = case.geometry
    assert field.groove_radius_m == pytest.approx(geometry.outer_groove_radius_m)
    assert field.groove_centre_radius_m == pytest.approx(geometry.outer_raceway_radius_m - geometry.outer_groove_radius_m)
    assert field.grid_m.shape == (97, round(2 * math.pi * geometry.outer_raceway_radius_m / 2e-6))


def test_notches_come_out_where_the_case_puts_them(two_notches):
    """Edges (walls located by bisection of the ray) within 1e-3 of a grid step (2 nm) of
    θ_s ± arcsin(b_c / R_o); bottom d' outward at ψ = 0 and, across the groove, the raceway moved
    d' radially as seen along the torus normal."""
    case, field = two_notches
    radius = case.geometry.outer_raceway_radius_m
    for defect in case.defects:
        half = math.asin(defect.half_width_m / radius)
        theta = np.linspace(defect.angle_rad - 2 * half, defect.angle_rad + 2 * half, 400000)
        inside = theta[field.deviation_m(theta, 0.0) > 0.5 * defect.depth_m]
        resolution = theta[1] - theta[0]
        assert inside.min() == pytest.approx(defect.angle_rad - half, abs=1e-3 * field.around_step_rad + resolution)
        assert inside.max() == pytest.approx(defect.angle_rad + half, abs=1e-3 * field.around_step_rad + resolution)
        across = field.across_rad
        bottom = field.deviation_m(np.full_like(across, defect.angle_rad), across)
        # the ray from the groove centre at ψ meets the raceway moved d' radially at t = d' cos ψ + sqrt(r_g² - d'² sin² ψ)
        expected = (defect.depth_m * np.cos(across) + np.sqrt(field.groove_radius_m**2 - (defect.depth_m * np.sin(across)) ** 2)
                    - field.groove_radius_m)
        np.testing.assert_allclose(bottom, expected, atol=2 * field.facet_tolerance_m)
        assert bottom[len(bottom) // 2] == pytest.approx(defect.depth_m, abs=field.facet_tolerance_m)
    outside = field.deviation_m(np.radians([90.0, 180.0, 270.0]), 0.0)
    assert np.all(outside == 0.0)


def test_bilinear_reads_the_grid_and_wraps(two_notches):
    _, field = two_notches
    j, k = 24, int(np.argmax(field.grid_m[24] > 0))
    assert field.deviation_m(field.around_rad[k], field.across_rad[j]) == field.grid_m[j, k]
    assert field.deviation_m(field.around_rad[k] + 2 * math.pi, field.across_rad[j]) == pytest.approx(field.grid_m[j, k])
    middle = field.deviation_m(field.around_rad[k - 1] + 0.5 * field.around_step_rad, field.across_rad[j])
    assert middle == pytest.approx(0.5 * (field.grid_m[j, k - 1] + field.grid_m[j, k]))


def test_cache_returns_the_same_field_and_keys_follow_the_geometry(two_notches, tmp_path):
    case, field = two_notches
    first = ring_height_field(case, cache_dir=tmp_path)
    again = ring_height_field(case, cache_dir=tmp_path)
    assert again.key == first.key == field.key
    np.testing.assert_array_equal(again.grid_m, first.grid_m)
    assert len(list(tmp_path.glob("*.npz"))) == 1
    moved = case.with_defects((case.defects[0],))
    assert height_field_key(moved, HeightFieldSettings()) != field.key
    assert height_field_key(case, HeightFieldSettings(across_points=25)) != field.key


def test_mean_overlap_is_the_exact_average_across_a_wall(two_notches):
    """The strip mean of max(0, level - d) over an interval holding a notch entry wall, against a
    dense midpoint average of the interpolated field (1e6 points): same to 1e-5 of the level."""
    case, field = two_notches
    defect = case.defects[0]
    edge = defect.angle_rad - math.asin(defect.half_width_m / case.geometry.outer_raceway_radius_m)
    low, high, level = edge - 2.3 * field.around_step_rad, edge + 1.7 * field.around_step_rad, 1.6e-6
    for across in (0.0, 0.5 * field.across_step_rad + 0.01):
        exact = mean_overlap_m(field.grid_m, field.step_fraction, field.around_step_rad, field.across_first_rad,
                               field.across_step_rad, low, high, across, level)
        points = low + (np.arange(1_000_000) + 0.5) * (high - low) / 1_000_000
        dense = np.mean(np.clip(level - field.deviation_m(points, across), 0.0, None))
        assert exact == pytest.approx(dense, abs=1e-5 * level)
        assert 0.4 * level < exact < 0.7 * level  # about 2.3 of the 4 cells lie before the wall


def test_a_pit_is_read_off_the_solid_ring():
    """A CWRU pit (0.1778 mm across, 0.2794 mm deep) the band cannot draw: the field is read off the
    solid ring's rolling surface; the pit spans its diameter around and across (within one across
    sample, 12 um, and the pit cylinder's facets), is as deep as the case says, and makes the field
    vary across the groove."""
    case = builtin_case("cwru-or007-6")
    field = ring_height_field(case, use_cache=False)
    pit = case.defects[0]
    assert not field.uniform_across()
    theta = np.linspace(-0.01, 0.01, 20001)
    around = theta[field.deviation_m(theta, 0.0) > 0.5 * pit.depth_m]
    span_m = (around.max() - around.min()) * case.geometry.outer_raceway_radius_m
    assert span_m == pytest.approx(pit.diameter_m, abs=2e-6)
    across = field.across_rad[field.deviation_m(np.zeros(field.across_rad.size), field.across_rad) > 0.5 * pit.depth_m]
    step_m = field.across_step_rad * field.groove_radius_m
    assert (across.max() - across.min()) * field.groove_radius_m == pytest.approx(pit.diameter_m, abs=step_m)
    assert field.deviation_m(0.0, 0.0) == pytest.approx(pit.depth_m, rel=1e-3)
    cell_m2 = step_m * field.around_step_rad * case.geometry.outer_raceway_radius_m
    assert np.count_nonzero(field.grid_m) < 1.2 * math.pi * pit.radius_m**2 / cell_m2  # nothing but the pit


def _loaded(case, radial_load_n):
    return replace(case, operating=replace(case.operating, radial_load_n=radial_load_n))


def test_the_field_is_sized_from_the_cases_largest_ball_load(two_notches):
    """The default half-width: where an arc of 1.05 (the law's reach margin) x the rigid-overlap half-width
    across the groove, sqrt(2 δ / (1/r - 1/r_g)), ends, at LOAD_MARGIN = 3 x the largest static ball load
    (two-defects, 100 N radial: 48.7 N -> 146 N, 0.72 mm; it was 0.505 mm, the Hertz semi-major axis at
    100 N, which the 1.05 x rigid reach at the static load alone, 0.502 mm, nearly filled). Independent
    bound: the Hertz semi-major axis at 3 x the load (Harris: 0.573 mm) lies inside it. The built field
    covers it (to the 1e-9 the rays stay inside the band's edge rows), and a case at 10 x the radial
    load gets a field more than twice as wide (the reach grows as Q^(1/3), 10^(1/3) = 2.15)."""
    case, field = two_notches
    static_n = static_equilibrium(case).max_ball_load_n
    overlap_m = (LOAD_MARGIN * static_n / case.outer_constant_n_m15) ** (2.0 / 3.0)
    curvature = 1.0 / case.geometry.ball_radius_m - 1.0 / case.geometry.outer_groove_radius_m
    groove_m = case.geometry.outer_groove_radius_m
    expected_m = groove_m * math.sin(1.05 * math.sqrt(2.0 * overlap_m / curvature) / groove_m)  # the arc's end
    assert field_half_width_m(case) == pytest.approx(expected_m, rel=1e-12)
    assert field.half_width_m == pytest.approx(expected_m, rel=1e-8)
    assert outer_contact_semi_major_m(case.geometry, LOAD_MARGIN * static_n) < expected_m
    heavy = _loaded(case, 10.0 * case.operating.radial_load_n)
    load_ratio = static_equilibrium(heavy).max_ball_load_n / static_n
    assert load_ratio > 9.0
    assert field_half_width_m(heavy) > 2.0 * expected_m
    wide = ring_height_field(heavy, HeightFieldSettings(around_step_m=20e-6), use_cache=False)
    assert wide.half_width_m == pytest.approx(field_half_width_m(heavy), rel=1e-8)
    assert 1.05 * rigid_half_width_across_m(heavy, LOAD_MARGIN * static_equilibrium(heavy).max_ball_load_n) > wide.half_width_m
    assert rigid_half_width_across_m(heavy, LOAD_MARGIN * static_equilibrium(heavy).max_ball_load_n) < wide.half_width_m


def test_a_case_whose_contact_cannot_fit_the_groove_is_refused():
    """At 50 kN radial load the contact at 3 x the largest static ball load would be wider than the
    6205's groove (6.59 mm): CaseError naming the radial load, the ball load and the widths."""
    case = _loaded(builtin_case("cwru-or007-6"), 50e3)
    with pytest.raises(CaseError, match=r"radial_load_n: 50000 .* largest static ball load .* N x 3 .* wide"):
        field_half_width_m(case)
    with pytest.raises(CaseError, match="radial_load_n"):
        ring_height_field(case, use_cache=False)
