"""Multibody settings, contact geometry and the press-test calibration (fast, no dynamics)."""

import math

import numpy as np
import pytest

from cases import CaseError, builtin_case
from cases.static import static_equilibrium
from multibody import MultibodySettings, press_test, simulate
from multibody.model import calibration_loads_n
from multibody.raceway import calibrated_penalty_n_m2, penalty_force_n, raceway_segments


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("outer", "spline", "allowed: ['planar', 'torus', 'mesh3d', 'torus3d']"),
        ("slice_spacing_m", 1e-3, "slice_spacing_m: 0.001 is outside the allowed range"),
        ("footprint", "wide", "allowed: ['rigid', 'hertz']"),
        ("cage", "loose", "allowed: ['kinematic', 'free']"),
        ("segment_m", 1e-3, "segment_m: 0.001 is outside the allowed range"),
        ("target_time_step_s", 1e-3, "target_time_step_s"),
        ("discontinuous_iterations", 0, "discontinuous_iterations: 0 is outside the allowed range [1, 5]"),
        ("spectral_radius", float("nan"), "spectral_radius: must be a finite number"),
    ],
)
def test_invalid_settings_name_the_field_and_the_range(field, value, message):
    with pytest.raises(CaseError, match=message.replace("[", r"\[").replace("(", r"\(")):
        MultibodySettings(**{field: value})


def test_mesh3d_is_accepted():
    assert MultibodySettings(outer="mesh3d").outer == "mesh3d"


def test_spatial_torus_reference_refuses_defects():
    with pytest.raises(CaseError, match="outer: 'torus3d' is the healthy reference"):
        simulate(builtin_case("single-defect"), MultibodySettings(outer="torus3d"))


def test_torus_reference_refuses_defects():
    with pytest.raises(CaseError, match="outer: 'torus' is the healthy reference"):
        simulate(builtin_case("single-defect"), MultibodySettings(outer="torus"))


def test_segments_are_the_clockwise_meshes_profile_with_notch_edges_kept():
    case = builtin_case("two-defects-20deg")
    segments = raceway_segments(case.geometry, case.defects, 5e-6, 36)
    p0, p1 = segments.segments_m[:, :2], segments.segments_m[:, 2:]
    signed_area = 0.5 * np.sum(p0[:, 0] * p1[:, 1] - p1[:, 0] * p0[:, 1])
    assert signed_area < 0.0  # clockwise: the balls (inside) lie right of p0 -> p1
    # closed: every segment's end is another one's start (the rows are sorted by angle, not chained)
    np.testing.assert_array_equal(np.unique(p1, axis=0), np.unique(p0, axis=0))
    radius = np.hypot(p0[:, 0], p0[:, 1])
    depth = case.defects[0].depth_m
    assert math.isclose(radius.max(), case.geometry.outer_raceway_radius_m + depth, rel_tol=1e-12)
    # the notch bottoms: arc length on R_o + d' between the bottom corners = the chord angle of the width
    bottom = radius > case.geometry.outer_raceway_radius_m + 0.999 * depth
    angles = np.degrees(np.arctan2(p0[bottom, 1], p0[bottom, 0]))
    assert abs(angles[(angles > -1) & (angles < 1)].mean()) < 0.01
    assert abs(angles[(angles > 19) & (angles < 21)].mean() - 20.0) < 0.01
    # the arcs partition the polyline into runs of equal segment count; padding never touches a ball
    arcs = segments.padded_arcs
    assert segments.arc_count == 36 and {len(arc) for arc in arcs} == {segments.segments_per_arc}
    real = np.vstack([segments.arc(index) for index in range(segments.arc_count)])
    np.testing.assert_array_equal(real, segments.segments_m)
    padding = arcs[-1][len(segments.arc(segments.arc_count - 1)):]
    assert np.all(np.hypot(padding[:, 0], padding[:, 1]) < 0.1 * case.geometry.ball_radius_m)


@pytest.mark.parametrize("case_name", ["single-defect", "three-defects-13.33deg", "healthy"])
def test_contact_window_holds_every_segment_near_the_ball_and_fits_the_slots(case_name):
    """Every segment whose midpoint lies within the margin of a ball angle is in ``arcs_near``, and
    no window holds more arcs than a ball has slots, for angles all round, near notches included."""
    case = builtin_case(case_name)
    settings = MultibodySettings()
    segments = raceway_segments(case.geometry, case.defects, settings.segment_m, settings.arc_count)
    margin = settings.contact_margin_rad
    middle = 0.5 * (segments.segments_m[:, :2] + segments.segments_m[:, 2:])
    middle_angle = np.arctan2(middle[:, 1], middle[:, 0])
    arc_of_segment = np.arange(len(middle)) // segments.segments_per_arc
    notch_angles = [d.angle_rad for d in case.defects]
    angles = np.concatenate((np.linspace(-math.pi, math.pi, 3001),
                             *[a + np.linspace(-2 * margin, 2 * margin, 401) for a in notch_angles]))
    slots = segments.slots_needed(margin)
    for angle in angles:
        near = segments.arcs_near(float(angle), margin)
        assert len(near) <= slots
        within = np.abs(np.angle(np.exp(1j * (middle_angle - angle)))) <= margin
        assert set(arc_of_segment[within]) <= near


def test_contact_margin_exceeds_the_contact_extent_plus_a_step():
    """The slots' bookkeeping is exact only if an arc is out of contact when it enters or leaves a
    ball's window: the Hertz contact half-width at twice the largest static ball load, plus a
    notch's half width, plus two steps' travel (the window is set before a step), stays inside the margin."""
    case = builtin_case("two-defects-20deg")
    settings = MultibodySettings()
    geometry = case.geometry
    load_n = 2.0 * static_equilibrium(case).max_ball_load_n
    deflection_m = (load_n / case.outer_constant_n_m15) ** (2.0 / 3.0)
    curvature = 1.0 / geometry.ball_radius_m - 1.0 / geometry.outer_raceway_radius_m
    half_lens_m = math.sqrt(2.0 * deflection_m / curvature)
    notch_half_m = 0.5 * max(d.width_m for d in case.defects)
    ball_path_radius_m = geometry.outer_raceway_radius_m - geometry.ball_radius_m
    travel_m = case.cage_speed_rad_s * ball_path_radius_m * 2 * settings.target_time_step_s
    reach_rad = (max(half_lens_m, notch_half_m) + travel_m) / geometry.outer_raceway_radius_m
    assert reach_rad < settings.contact_margin_rad, (math.degrees(reach_rad), math.degrees(settings.contact_margin_rad))


def test_press_test_reproduces_hertz_with_outer_constant_within_3_percent():
    """One ball pressed into the unnotched polyline (static solve): F vs K_o δ^1.5 over the
    calibration range 0.1..1.25 x the largest static ball load, at a node and between nodes."""
    case = builtin_case("healthy")
    settings = MultibodySettings()
    loads = calibration_loads_n(static_equilibrium(case), settings)
    penalty = calibrated_penalty_n_m2(case.geometry, case.outer_constant_n_m15, settings.segment_m, loads)
    sample = np.geomspace(*loads, 7)
    for angle in (0.0, 0.5 * settings.segment_m / case.geometry.outer_raceway_radius_m, 1.234):
        test = press_test(case.geometry, case.outer_constant_n_m15, penalty, settings.segment_m, sample, angle)
        assert np.max(np.abs(test.relative_error)) < 0.03, test.relative_error
        # the measured law is the one the calibration assumes (within 0.5 %)
        predicted = penalty_force_n(case.geometry, penalty, settings.segment_m, test.deflection_m)
        np.testing.assert_allclose(test.force_n, predicted, rtol=5e-3)


def test_press_test_error_halves_with_the_segment():
    """The h δ artefact is first order in the segment length: halving h halves the error band."""
    case = builtin_case("healthy")
    loads = (5.0, 60.0)
    spread = []
    for segment in (10e-6, 5e-6):
        penalty = calibrated_penalty_n_m2(case.geometry, case.outer_constant_n_m15, segment, loads)
        test = press_test(case.geometry, case.outer_constant_n_m15, penalty, segment, np.array(loads))
        spread.append(np.ptp(test.relative_error))
    assert spread[1] == pytest.approx(0.5 * spread[0], rel=0.15)
